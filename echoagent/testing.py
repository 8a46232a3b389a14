"""Shipped fakes for testing apps built on echoagent (and echoagent itself).

- `FakeGenerator`: an in-memory `MotionGenerator`. Deterministic for a seed; motion energy
  follows audio energy (it idles and settles in silence); an exemplar visibly changes the
  pose: hand actions raise the arms (left / right / both, by the action's name), any other
  action leans the chest forward; `rollback` is exact.
- `FakeVoiceAgent`: a scripted `VoiceAgent`: a queue of events (plus pauses and "wait for
  the tool result" marks) and a record of everything sent back.
- `tone`, `motion_energy`: small helpers for audio in and motion out.

    agent = FakeVoiceAgent([AgentAudio(tone(1.0)), TurnEnded()])
    async with AvatarSession(agent, FakeGenerator(), realtime=False) as session:
        async for packet in session: ...
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import AsyncIterator, Iterable
from dataclasses import dataclass, field
from typing import Any

import anyio
import numpy as np
import numpy.typing as npt

from echoagent.constants import (
    NUM_BLENDSHAPES,
    SAMPLE_RATE,
    SAMPLES_PER_FRAME,
)
from echoagent.errors import ConnectionError_, GeneratorError
from echoagent.events import Event
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    MotionChunk,
    check_step_audio,
)
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, JOINT_NAMES, NUM_JOINTS

FloatArray = npt.NDArray[np.float32]

# ARKit names, in case the face module is not importable (it is the source of truth).
_ARKIT_FALLBACK = ["eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeSquintLeft", "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight", "eyeSquintRight", "eyeWideRight", "jawForward", "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight", "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight", "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight", "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper", "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft", "mouthUpperUpRight", "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight", "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "tongueOut"]


def blendshape_names() -> tuple[str, ...]:
    try:
        from echoagent.motion.face import ARKIT_BLENDSHAPES
    except ImportError:
        return tuple(_ARKIT_FALLBACK)
    return tuple(ARKIT_BLENDSHAPES)


def tone(
    seconds: float,
    *,
    sample_rate: int = SAMPLE_RATE,
    freq: float = 220.0,
    amp: float = 0.3,
    syllable_hz: float = 4.0,
) -> FloatArray:
    """Speech-like test audio: a tone whose loudness pulses like syllables."""
    n = int(round(seconds * sample_rate))
    t = np.arange(n, dtype=np.float64) / sample_rate
    env = 0.55 + 0.45 * np.sin(2 * np.pi * syllable_hz * t)
    return (amp * env * np.sin(2 * np.pi * freq * t)).astype(np.float32)


def motion_energy(motion: MotionChunk | MotionClip) -> float:
    """Mean angular speed of the body joints in radians per frame (0 for a frozen pose).

    Computed from consecutive frames within the chunk, so one chunk is enough."""
    q = np.asarray(motion.rotations, dtype=np.float64)
    if q.shape[0] < 2:
        return 0.0
    dots = np.abs(np.sum(q[1:] * q[:-1], axis=-1)).clip(0.0, 1.0)
    return float(np.mean(2.0 * np.arccos(dots)))


def _axis_quat(axis: tuple[float, float, float], angle: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    half = angle / 2.0
    out = np.zeros(angle.shape + (4,), dtype=np.float64)
    out[..., 0] = np.cos(half)
    s = np.sin(half)
    out[..., 1] = axis[0] * s
    out[..., 2] = axis[1] * s
    out[..., 3] = axis[2] * s
    return out


@dataclass(frozen=True)
class _FakeState:
    frame: int = 0
    energy: float = 0.0
    arm_left: float = 0.0  # 0 = rest (arm down), 1 = raised
    arm_right: float = 0.0


_IDLE_ARM = -1.3  # rad about Z: the T-pose arm hangs down at rest
_RAISED_ARM = 1.35
_J = JOINT_INDEX
_SWAY_JOINTS = (
    (_J["spine"], (0.0, 1.0, 0.0), 0.8, 0.0),
    (_J["chest"], (1.0, 0.0, 0.0), 0.6, 1.3),
    (_J["neck"], (0.0, 0.0, 1.0), 0.5, 2.1),
    (_J["head"], (1.0, 0.0, 0.0), 1.0, 0.7),
    (_J["leftLowerArm"], (0.0, 1.0, 0.0), 1.2, 0.4),
    (_J["rightLowerArm"], (0.0, 1.0, 0.0), 1.2, 2.6),
    (_J["leftHand"], (1.0, 0.0, 0.0), 0.9, 1.9),
    (_J["rightHand"], (1.0, 0.0, 0.0), 0.9, 0.2),
)


class FakeGeneratorSession:
    """One fake motion stream; see `FakeGenerator`."""

    def __init__(self, config: GeneratorConfig, compute_seconds: float, blendshapes: int,
                 record: bool = True) -> None:
        self._config = config
        self._record = record
        self._compute_seconds = compute_seconds
        self._state = _FakeState()
        self._history: deque[_FakeState] = deque(maxlen=max(config.max_rollback_steps, 0))
        self._steps = 0
        self._closed = False
        self._blendshapes = blendshapes
        self.controls: list[Control | None] = []  # what each step received, for tests

    @property
    def steps_done(self) -> int:
        return self._steps

    async def step(self, audio: FloatArray, control: Control | None = None) -> MotionChunk:
        if self._closed:
            raise GeneratorError("this generator session is closed")
        a = check_step_audio(audio, self._config.step.samples)
        if self._compute_seconds > 0:
            await anyio.sleep(self._compute_seconds)
        self._history.append(self._state)
        state = _FakeState() if control is not None and control.reset else self._state
        chunk, self._state = self._generate(a, control, state)
        self._steps += 1
        if self._record:
            self.controls.append(control)
        return chunk

    def _generate(
        self, audio: FloatArray, control: Control | None, state: _FakeState
    ) -> tuple[MotionChunk, _FakeState]:
        n = audio.size // SAMPLES_PER_FRAME  # the session's frames per step
        frames = audio.reshape(n, SAMPLES_PER_FRAME).astype(np.float64)
        rms = np.sqrt(np.mean(frames**2, axis=1))
        exemplar = control.exemplar if control is not None else None
        want_left = want_right = 0.0
        lean = 0.0
        if exemplar is not None:
            name = exemplar.name.lower()
            if any(w in name for w in ("hand", "raise", "point", "wave", "both", "up")):
                want_left = 0.0 if "right" in name and "left" not in name else 1.0
                want_right = 0.0 if "left" in name and "right" not in name else 1.0
            else:  # a mood or a head gesture: the upper body leans forward instead
                lean = 0.3
        rot = np.zeros((n, NUM_JOINTS, 4), dtype=np.float64)
        rot[..., 0] = 1.0
        root = np.zeros((n, 3), dtype=np.float64)
        face = np.zeros((n, self._blendshapes), dtype=np.float64)
        energy, left, right = state.energy, state.arm_left, state.arm_right
        seed = self._config.seed
        for i in range(n):
            f = state.frame + i
            energy = 0.6 * energy + 0.4 * min(1.0, float(rms[i]) * 5.0)
            left += 0.45 * (want_left - left)
            right += 0.45 * (want_right - right)
            t = f / 30.0
            breath = 0.015 * math.sin(2 * math.pi * 0.25 * t)
            for j, axis, scale, phase in _SWAY_JOINTS:
                ph = phase + 0.37 * seed
                angle = breath + energy * 0.35 * scale * math.sin(2 * math.pi * 2.1 * t + ph)
                if j == _J["chest"]:
                    angle += lean
                rot[i, j] = _axis_quat(axis, np.array(angle))
            la = _IDLE_ARM + left * (_RAISED_ARM - _IDLE_ARM) + energy * 0.25 * math.sin(7 * t)
            ra = _IDLE_ARM + right * (_RAISED_ARM - _IDLE_ARM) + energy * 0.25 * math.sin(7 * t + 1)
            rot[i, _J["leftUpperArm"]] = _axis_quat((0.0, 0.0, 1.0), np.array(la))
            rot[i, _J["rightUpperArm"]] = _axis_quat((0.0, 0.0, -1.0), np.array(ra))
            root[i] = (0.0, HIPS_HEIGHT + 0.004 * math.sin(2 * math.pi * 0.25 * t), 0.0)
            face[i, min(17, self._blendshapes - 1)] = min(1.0, float(rms[i]) * 6.0)  # jawOpen
            if f % 120 < 4:  # a blink every 4 s
                face[i, 0] = face[i, min(7, self._blendshapes - 1)] = 1.0
        chunk = MotionChunk(
            root.astype(np.float32),
            rot.astype(np.float32),
            face.astype(np.float32),
            timings={"model": 0.0},
        )
        return chunk, _FakeState(state.frame + n, energy, left, right)

    async def rollback(self, n_steps: int) -> None:
        if n_steps < 0 or n_steps > len(self._history):
            raise GeneratorError(
                f"cannot roll back {n_steps} steps; {len(self._history)} can be undone"
            )
        for _ in range(n_steps):
            self._state = self._history.pop()
            self._steps -= 1
            if self._record:
                self.controls.pop()

    async def close(self) -> None:
        self._closed = True


class FakeGenerator:
    """A deterministic in-memory `MotionGenerator` (no torch, microseconds per step).

    compute_seconds: simulated compute time per step (to exercise late steps and jitter).
    listens: advertise `GeneratorInfo.listens` (clients then send the listening exemplar).
    record: keep every session, every step's control and every exemplar name for a test to
        inspect afterwards (``sessions``, ``controls``, ``exemplars_encoded``). That grows with
        every step, so a long-running server (``echoagent serve --generator fake``) passes
        ``record=False`` and keeps nothing once a session closes.
    """

    def __init__(self, *, compute_seconds: float = 0.0, record: bool = True,
                 listens: bool = False) -> None:
        self.compute_seconds = compute_seconds
        self.record = record
        self._info = GeneratorInfo("fake", "1", JOINT_NAMES, blendshape_names(), listens=listens)
        assert len(self._info.blendshape_names) == NUM_BLENDSHAPES
        self.exemplars_encoded: list[str] = []  # names, in call order (to check caching)
        self.sessions: list[FakeGeneratorSession] = []

    @property
    def info(self) -> GeneratorInfo:
        return self._info

    async def open(self, config: GeneratorConfig | None = None) -> FakeGeneratorSession:
        s = FakeGeneratorSession(config or GeneratorConfig(), self.compute_seconds, NUM_BLENDSHAPES,
                                 record=self.record)
        if self.record:
            self.sessions.append(s)
        return s

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        if self.record:
            self.exemplars_encoded.append(name)
        q = np.asarray(clip.rotations, dtype=np.float64)
        n_lat = max(1, math.ceil(clip.num_frames / 4))
        tokens = np.zeros((n_lat, 3), dtype=np.int64)
        for k in range(n_lat):
            window = q[4 * k : 4 * k + 4]
            for p, sl in enumerate((slice(1, 14), slice(14, 22), slice(22, None))):
                tokens[k, p] = int(abs(window[:, sl, 1:]).sum() * 1000) % 512
        return Exemplar(name, tokens)

    async def aclose(self) -> None:
        for s in self.sessions:
            await s.close()


# --- FakeVoiceAgent -------------------------------------------------------------------


@dataclass(frozen=True)
class Pause:
    """Script item: wait this many seconds before the next event."""

    seconds: float


@dataclass(frozen=True)
class AwaitToolResult:
    """Script item: wait until the session answered tool call ``call_id``."""

    call_id: str


@dataclass(frozen=True)
class Disconnect:
    """Script item: the connection drops (iteration raises `ConnectionError_`)."""

    reason: str = "connection lost"


@dataclass
class _Record:
    tool_results: list[tuple[str, bool, str | dict[str, Any]]] = field(default_factory=list)
    played: list[tuple[str | None, int]] = field(default_factory=list)
    user_audio: list[FloatArray] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)


ScriptItem = Event | Pause | AwaitToolResult | Disconnect


class FakeVoiceAgent:
    """A scripted in-memory `VoiceAgent`.

    The script is played in order; `push` adds items while it runs; `finish` ends the
    conversation after what is queued (`end=True`, the default, ends it after the script).
    Everything the session sends back is recorded: `tool_results`, `played` (report_played
    calls), `user_audio`, `texts`, `closed`.
    """

    def __init__(self, script: Iterable[ScriptItem] = (), *, end: bool = True) -> None:
        self._send, self._recv = anyio.create_memory_object_stream[ScriptItem | None](
            max_buffer_size=math.inf
        )
        for item in script:
            self._send.send_nowait(item)
        if end:
            self._send.send_nowait(None)
        self._record = _Record()
        self._result_arrived = anyio.Event()
        self.closed = False

    # record accessors
    @property
    def tool_results(self) -> list[tuple[str, bool, str | dict[str, Any]]]:
        return self._record.tool_results

    @property
    def played(self) -> list[tuple[str | None, int]]:
        return self._record.played

    @property
    def user_audio(self) -> list[FloatArray]:
        return self._record.user_audio

    @property
    def texts(self) -> list[str]:
        return self._record.texts

    def push(self, item: ScriptItem) -> None:
        self._send.send_nowait(item)

    def finish(self) -> None:
        self._send.send_nowait(None)

    def result_for(self, call_id: str) -> tuple[str, bool, str | dict[str, Any]] | None:
        for r in self._record.tool_results:
            if r[0] == call_id:
                return r
        return None

    async def _events(self) -> AsyncIterator[Event]:
        async for item in self._recv:
            if item is None:
                return
            if isinstance(item, Pause):
                await anyio.sleep(item.seconds)
            elif isinstance(item, AwaitToolResult):
                while self.result_for(item.call_id) is None:
                    await self._result_arrived.wait()
            elif isinstance(item, Disconnect):
                raise ConnectionError_(item.reason)
            else:
                yield item

    def __aiter__(self) -> AsyncIterator[Event]:
        return self._events()

    async def send_tool_result(self, call_id: str, ok: bool, payload: str | dict[str, Any]) -> None:
        self._record.tool_results.append((call_id, ok, payload))
        event, self._result_arrived = self._result_arrived, anyio.Event()
        event.set()

    async def send_user_audio(self, pcm: FloatArray, sample_rate: int = SAMPLE_RATE) -> None:
        self._record.user_audio.append(np.asarray(pcm, dtype=np.float32))

    async def send_text(self, text: str) -> None:
        self._record.texts.append(text)

    async def report_played(self, item_id: str | None, audio_end_ms: int) -> None:
        self._record.played.append((item_id, audio_end_ms))

    async def close(self) -> None:
        self.closed = True
        self._send.close()


__all__ = [
    "AwaitToolResult",
    "Disconnect",
    "FakeGenerator",
    "FakeGeneratorSession",
    "FakeVoiceAgent",
    "Pause",
    "blendshape_names",
    "motion_energy",
    "tone",
]
