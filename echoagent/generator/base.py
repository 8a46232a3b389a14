"""The interface every motion generator implements.

The in-process reference model (`echoagent.generator.local.LocalGenerator`), the remote
client (`echoagent.generator.remote.RemoteGenerator`) and the test fake
(`echoagent.testing.FakeGenerator`) all implement it, so a session cannot tell them apart.

    generator = LocalGenerator()                  # or RemoteGenerator("ws://...")
    session = await generator.open(GeneratorConfig(seed=1))
    exemplar = await generator.encode_exemplar("raise_up_both_hands", clip)
    chunk = await session.step(audio_6400, Control(exemplar=exemplar))
    await session.rollback(2)                      # undo the last 2 steps (barge-in)
    await session.close()

The methods are async so a remote generator does not block the event loop; the local
model runs its compute in a worker thread.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field, fields
from typing import Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from echoagent.constants import (
    FRAMES_PER_STEP,
    NUM_BLENDSHAPES,
    SAMPLES_PER_STEP,
    STEP_FRAMES,
    StepSize,
)
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import NUM_JOINTS

MAX_ROLLBACK_STEPS = 256  # 68 s of steps: far beyond any lookahead a client needs


@dataclass(frozen=True)
class GeneratorConfig:
    seed: int = 0  # seeds sampling; same seed + same inputs = same motion
    temperature: float = 0.5  # 0 means argmax; 0.5 suits the shipped `tiny` weights (docs/results.md)
    top_k: int = 0  # 0 means no top-k filtering
    # How hard an action's exemplar steers: the exemplar summary vector is scaled by this
    # (1 = as trained). Above 1 it works like classifier-free guidance's scale: measured on
    # the shipped weights in docs/results.md.
    exemplar_strength: float = 1.0
    # Classifier-free guidance while an exemplar is active: logits = u + g * (c - u), with
    # u from a shadow context that never saw the exemplar (1 = off; costs a second LM pass
    # per step during an action only). 3 suits the shipped weights (docs/results.md).
    exemplar_guidance: float = 3.0
    # Calm in silence: on quiet stretches (a latent's audio under `quiet_dbfs` RMS, no
    # exemplar running) the temperature falls from `temperature` toward
    # `quiet_temperature`, with time constant `quiet_settle_s` (0: at once). The model
    # reads calm or expressive from its own motion context more than from what it hears,
    # so at the speech temperature it keeps moving through silence; a cooler draw lets it
    # settle (docs/results.md, round four). quiet_temperature = temperature turns it off.
    quiet_temperature: float = 0.0
    quiet_dbfs: float = -38.0
    quiet_settle_s: float = 0.4
    # Cutoff (Hz) of each of the two one-pole stages of a causal low-pass on the decoded
    # pose; 0 = off. Neighbouring latents' sampled codes can meet with a jolt the decoder
    # does not smooth (a dancing hand pops at the 133 ms seams). 6.5 Hz (0.7 frames of
    # delay) lifted beat alignment over its control from 0.09 to 0.15 and made the dance
    # jolt less, but cost FID_k +2 and slowed speech, so it is opt-in
    # (docs/results.md, round five).
    smoothing_hz: float = 0.0
    context_seconds: float = 4.0  # sliding context of the autoregressive model
    max_rollback_steps: int = 8  # how many recent steps `rollback` can undo
    ik: bool = True  # run the hand/torso penetration fix
    face: bool = True  # run the face animator
    # Frames per step: 8 (266.7 ms, two latents) or 4 (133.3 ms, one latent; the same
    # weights: the LM decodes latent by latent). Shorter steps cut the latency a step adds
    # and cost more per second of motion (docs/benchmarks.md).
    step_frames: int = FRAMES_PER_STEP

    def __post_init__(self) -> None:
        # Configs arrive over the wire too: a wrong type or range is refused here, with
        # the field's name, instead of failing somewhere inside the generator.
        for f in fields(self):
            value, default = getattr(self, f.name), f.default
            if isinstance(default, bool):
                ok, what = isinstance(value, bool), "true or false"
            elif isinstance(value, bool):  # a bool is an int to Python, not to us
                ok, what = False, "a number"
            elif isinstance(default, int):
                ok, what = isinstance(value, numbers.Integral), "an integer"
            else:
                ok = isinstance(value, numbers.Real) and math.isfinite(value)
                what = "a finite number"
            if not ok:
                raise TypeError(f"GeneratorConfig.{f.name} must be {what}, got {value!r}")
        for name in ("temperature", "top_k", "exemplar_strength", "exemplar_guidance",
                     "max_rollback_steps", "quiet_temperature", "quiet_settle_s",
                     "smoothing_hz"):
            if getattr(self, name) < 0:
                raise ValueError(f"GeneratorConfig.{name} must be >= 0, got {getattr(self, name)!r}")
        # Upper bounds too: a huge seed does not fit the samplers' 64-bit state, and the
        # rollback ring is allocated up front (a client asking for 10**9 steps of it would
        # take the server's memory).
        if not 0 <= self.seed < 2**63:
            raise ValueError(f"GeneratorConfig.seed must be in [0, 2**63), got {self.seed!r}")
        if self.max_rollback_steps > MAX_ROLLBACK_STEPS:
            raise ValueError(f"GeneratorConfig.max_rollback_steps must be <= {MAX_ROLLBACK_STEPS}, "
                             f"got {self.max_rollback_steps!r}")
        if self.context_seconds <= 0:
            raise ValueError(f"GeneratorConfig.context_seconds must be positive, got {self.context_seconds!r}")
        if self.step_frames not in STEP_FRAMES:
            raise ValueError(f"GeneratorConfig.step_frames must be one of {STEP_FRAMES}, "
                             f"got {self.step_frames!r}")

    @property
    def step(self) -> StepSize:
        return StepSize(self.step_frames)


@dataclass(frozen=True, eq=False)
class Exemplar:
    """Control tokens of a reference clip: first-RVQ-layer motion codes per body part.

    tokens: (T_latent, 3) int64, columns in `echoagent.motion.skeleton.PART_NAMES` order.
    """

    name: str
    tokens: npt.NDArray[np.int64]


@dataclass(frozen=True)
class Control:
    """Per-step control. ``exemplar`` conditions generation on a reference clip (an
    action); ``reset`` clears the generator's context (a hard cut); ``guidance`` is the
    exemplar guidance for this exemplar (None: the session's
    `GeneratorConfig.exemplar_guidance`; listening is followed at 1, actions need 3)."""

    exemplar: Exemplar | None = None
    reset: bool = False
    guidance: float | None = None

    def __post_init__(self) -> None:
        g = self.guidance
        if g is not None and (isinstance(g, bool) or not isinstance(g, numbers.Real)
                              or not math.isfinite(g) or g < 0):
            raise ValueError(f"Control.guidance must be a finite number >= 0 or None, got {g!r}")


@dataclass(frozen=True, eq=False)
class MotionChunk:
    """One step of generated motion (8 frames at 30 fps, or 4 with 4-frame steps: N below).

    root_pos:  (N, 3) float32 metres
    rotations: (N, J, 4) float32 local quaternions (w, x, y, z), skeleton joint order
    face:      (N, 52) float32 ARKit blendshape weights in [0, 1]
    timings:   per-stage milliseconds for this step (audio_encoder, model, decoder, ik, face)
    """

    root_pos: npt.NDArray[np.float32]
    rotations: npt.NDArray[np.float32]
    face: npt.NDArray[np.float32]
    timings: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = self.root_pos.shape[0]
        assert n in STEP_FRAMES, self.root_pos.shape
        assert self.root_pos.shape == (n, 3), self.root_pos.shape
        assert self.rotations.shape == (n, NUM_JOINTS, 4), self.rotations.shape
        assert self.face.shape == (n, NUM_BLENDSHAPES), self.face.shape

    @property
    def num_frames(self) -> int:
        return int(self.root_pos.shape[0])

    def to_clip(self) -> MotionClip:
        return MotionClip(self.root_pos, self.rotations)


@dataclass(frozen=True)
class GeneratorInfo:
    name: str
    version: str
    joint_names: tuple[str, ...]
    blendshape_names: tuple[str, ...]
    samples_per_step: int = SAMPLES_PER_STEP
    # Trained on the `listen` family: clients send it while the user talks
    # (`MotionClient.user_speaking`); weights without it would do something else.
    listens: bool = False


@runtime_checkable
class GeneratorSession(Protocol):
    """One stream of motion. Not safe for concurrent `step` calls."""

    @property
    def steps_done(self) -> int: ...

    async def step(self, audio: npt.NDArray[np.float32], control: Control | None = None) -> MotionChunk:
        """Generate the next step of frames (8, or the session's ``step_frames``) from one
        step of 24 kHz mono audio (6400 samples, or 800 per frame)."""
        ...

    async def rollback(self, n_steps: int) -> None:
        """Undo the last ``n_steps`` steps exactly (state as before them)."""
        ...

    async def close(self) -> None: ...


@runtime_checkable
class MotionGenerator(Protocol):
    @property
    def info(self) -> GeneratorInfo: ...

    async def open(self, config: GeneratorConfig | None = None) -> GeneratorSession: ...

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        """Tokenize a reference clip once; callers cache the result per action."""
        ...

    async def aclose(self) -> None: ...


def check_step_audio(
    audio: npt.NDArray[np.float32], samples: int = SAMPLES_PER_STEP
) -> npt.NDArray[np.float32]:
    """Validate one step of audio (``samples`` long: the session's step); returns it as
    contiguous float32."""
    a = np.ascontiguousarray(audio, dtype=np.float32)
    if a.shape != (samples,):
        raise ValueError(
            f"a generator step takes {samples} samples of 24 kHz mono audio, "
            f"got shape {a.shape}"
        )
    return a
