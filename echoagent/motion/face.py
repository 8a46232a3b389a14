"""ARKit face blendshapes and the DSP reference face animator.

`FaceAnimator` is the DSP reference until a learned face model exists: hand-tuned signal
processing, not the paper's flow-matching face model. It turns each 266.7 ms step of
24 kHz audio into 8 frames x 52 ARKit weights in [0, 1]: the jaw and mouth shapes follow
loudness and spectral shape (open vowels, rounded vowels, spread vowels, fricatives),
the brows lift on emphasis (a sudden rise in loudness), the eyes blink at random
intervals and drift a little. It is causal (a frame depends only on audio up to its end)
and deterministic given its seed and input; `state()` / `set_state()` make rollback exact.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import (
    NUM_BLENDSHAPES,
    SAMPLE_RATE,
    SAMPLES_PER_FRAME,
    SAMPLES_PER_STEP,
)

FloatArray = npt.NDArray[np.float32]

# Apple ARKit's 52 blendshape locations, in ARKit's documented order.
ARKIT_BLENDSHAPES: tuple[str, ...] = (
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft",
    "eyeSquintLeft", "eyeWideLeft",
    "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
    "eyeSquintRight", "eyeWideRight",
    "jawForward", "jawLeft", "jawRight", "jawOpen",
    "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight",
    "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight",
    "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
    "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight",
    "mouthUpperUpLeft", "mouthUpperUpRight",
    "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight",
    "cheekPuff", "cheekSquintLeft", "cheekSquintRight",
    "noseSneerLeft", "noseSneerRight",
    "tongueOut",
)  # fmt: skip

BLENDSHAPE_INDEX: dict[str, int] = {n: i for i, n in enumerate(ARKIT_BLENDSHAPES)}
# The PascalCase spelling (Unreal Live Link, some VRM/glTF exporters): "EyeBlinkLeft".
PASCAL_CASE: dict[str, str] = {n: n[0].upper() + n[1:] for n in ARKIT_BLENDSHAPES}
FROM_PASCAL_CASE: dict[str, str] = {v: k for k, v in PASCAL_CASE.items()}

assert len(ARKIT_BLENDSHAPES) == NUM_BLENDSHAPES == len(set(ARKIT_BLENDSHAPES))

_B = BLENDSHAPE_INDEX
_ANALYSIS = 1024  # samples per spectral frame: the last 1024 samples up to the frame's end
_BLINK_CURVE = (0.55, 1.0, 0.85, 0.45, 0.15)  # weights over 5 frames (~170 ms)


@dataclass
class FaceState:
    """Everything `FaceAnimator.step` carries between steps (copy it to roll back)."""

    history: FloatArray  # the last _ANALYSIS - SAMPLES_PER_FRAME samples
    noise_db: float = -60.0  # slow floor tracker of frame loudness
    peak_db: float = -30.0  # fast-attack, slow-release loudness peak tracker
    slow_db: float = -60.0  # ~0.5 s average loudness of speech, for emphasis detection
    speech_frames: int = 0  # consecutive frames of speech so far
    jaw: float = 0.0
    funnel: float = 0.0
    stretch: float = 0.0
    teeth: float = 0.0
    brow: float = 0.0
    blink_phase: int = -1  # index into _BLINK_CURVE while blinking, else -1
    frames_to_blink: int = 90
    gaze: tuple[float, float] = (0.0, 0.0)
    gaze_target: tuple[float, float] = (0.0, 0.0)
    frames_to_saccade: int = 45
    rng_state: dict[str, Any] = field(default_factory=dict)
    frame: int = 0


class FaceAnimator:
    """DSP reference until a learned face model exists: audio steps -> ARKit weights.

    ``step(audio)`` takes one step (6400 samples of 24 kHz mono float) and returns
    ``(8, 52)`` float32 weights in [0, 1] in `ARKIT_BLENDSHAPES` order.
    """

    def __init__(self, seed: int = 0, sample_rate: int = SAMPLE_RATE) -> None:
        if sample_rate != SAMPLE_RATE:
            raise ValueError(f"FaceAnimator runs at {SAMPLE_RATE} Hz, got {sample_rate}")
        self.seed = seed
        freqs = np.fft.rfftfreq(_ANALYSIS, 1.0 / sample_rate)
        # one matrix product gives every per-frame spectral sum the animator needs:
        # band energies low / mid / upper / high, voiced energy, frequency-weighted voiced
        voiced = (freqs >= 80) & (freqs < 3500)
        self._proj = np.stack([
            (freqs >= 80) & (freqs < 500),
            (freqs >= 500) & (freqs < 2000),
            (freqs >= 2000) & (freqs < 3500),
            (freqs >= 3500) & (freqs < 10000),
            voiced,
            voiced * freqs,
        ], axis=1).astype(np.float64)
        self._window = np.hanning(_ANALYSIS).astype(np.float32)
        self.reset()

    # --- state --------------------------------------------------------------------------

    def reset(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self._s = FaceState(history=np.zeros(_ANALYSIS - SAMPLES_PER_FRAME, dtype=np.float32))
        self._s.frames_to_blink = self._next_blink_interval()

    def state(self) -> FaceState:
        """A deep copy of the animator's state, RNG included."""
        s = copy.deepcopy(self._s)
        s.rng_state = copy.deepcopy(dict(self._rng.bit_generator.state))
        return s

    def set_state(self, state: FaceState) -> None:
        """Restore a state from `state()`: the next steps repeat exactly."""
        self._s = copy.deepcopy(state)
        self._rng = np.random.default_rng(self.seed)
        self._rng.bit_generator.state = copy.deepcopy(state.rng_state)

    def copy(self) -> FaceAnimator:
        other = FaceAnimator.__new__(FaceAnimator)
        other.seed, other._proj, other._window = self.seed, self._proj, self._window
        other.set_state(self.state())
        return other

    # --- animation ----------------------------------------------------------------------

    def _next_blink_interval(self) -> int:
        # people blink every 2-6 s while talking; uniform is plenty for a reference
        return int(self._rng.integers(60, 180))

    def step(self, audio: npt.ArrayLike) -> FloatArray:
        """One step of audio (any whole number of frames: 6400 or 3200 samples) -> one row
        of blendshape weights per frame; frame by frame the same for any step size."""
        x = np.asarray(audio, dtype=np.float32).reshape(-1)
        if x.size == 0 or x.size % SAMPLES_PER_FRAME:
            raise ValueError(f"a face step takes a whole number of {SAMPLES_PER_FRAME}-sample "
                             f"frames (e.g. {SAMPLES_PER_STEP}), got {x.size}")
        n = x.size // SAMPLES_PER_FRAME
        s = self._s
        out = np.zeros((n, NUM_BLENDSHAPES), dtype=np.float32)
        buf = np.concatenate([s.history, x])
        # frame i analyses the _ANALYSIS samples ending at its own last sample (causal)
        frames = np.lib.stride_tricks.sliding_window_view(buf, _ANALYSIS)[::SAMPLES_PER_FRAME]
        spectra = np.abs(np.fft.rfft(frames * self._window, axis=1)) ** 2  # (8, 513)
        sums = spectra.astype(np.float64) @ self._proj  # (8, 6)
        recent = x.reshape(n, SAMPLES_PER_FRAME).astype(np.float64)
        power = np.mean(recent * recent, axis=1)
        for i in range(n):
            self._frame(float(power[i]), sums[i], out[i])
        s.history = buf[-(_ANALYSIS - SAMPLES_PER_FRAME) :].copy()
        np.clip(out, 0.0, 1.0, out=out)
        return out

    def animate(self, audio: npt.ArrayLike) -> FloatArray:
        """Whole-clip convenience: steps over `audio` (zero-padded to whole steps)."""
        a = np.asarray(audio, dtype=np.float32).reshape(-1)
        n_steps = max(1, math.ceil(a.size / SAMPLES_PER_STEP))
        padded = np.zeros(n_steps * SAMPLES_PER_STEP, dtype=np.float32)
        padded[: a.size] = a
        chunks = [self.step(c) for c in padded.reshape(n_steps, SAMPLES_PER_STEP)]
        return np.concatenate(chunks)

    def _frame(self, power: float, sums: npt.NDArray[np.float64], w: FloatArray) -> None:
        s = self._s
        s.frame += 1
        db = 10.0 * math.log10(power + 1e-10)

        # adaptive loudness: the floor creeps up slowly and drops fast; the peak does the reverse
        s.noise_db += (0.002 if db > s.noise_db else 0.3) * (db - s.noise_db)
        s.noise_db = min(s.noise_db, -25.0)  # speech can never become "the floor"
        s.peak_db = max(db, s.peak_db - 0.05)
        span = max(s.peak_db - s.noise_db, 20.0)
        level = min(1.0, max(0.0, (db - s.noise_db - 8.0) / (span - 8.0)))
        if db < -55.0:
            level = 0.0

        total = float(sums[:4].sum()) + 1e-12
        low, mid, upper, high = (float(v) / total for v in sums[:4])

        voiced = level * min(1.0, (low + mid) * 1.25)  # open-vowel energy
        fricative = level * min(1.0, high * 1.6)  # s, sh, f: jaw nearly closed, teeth show
        jaw_target = 0.75 * voiced * (1.0 - 0.7 * min(1.0, high * 2.0))
        # "oo", "oh": the voiced energy sits low (spectral centroid under ~800 Hz)
        centroid = float(sums[5]) / (float(sums[4]) + 1e-12)
        rounded = voiced * min(1.0, max(0.0, (850.0 - centroid) / 300.0))
        spread = voiced * min(1.0, upper * 4.0)  # "ee": strong second formant region

        def follow(current: float, target: float, attack: float, release: float) -> float:
            return current + (attack if target > current else release) * (target - current)

        s.jaw = follow(s.jaw, jaw_target, 0.65, 0.35)
        s.funnel = follow(s.funnel, rounded, 0.5, 0.3)
        s.stretch = follow(s.stretch, spread, 0.5, 0.3)
        s.teeth = follow(s.teeth, fricative, 0.6, 0.4)

        # emphasis: loudness jumps well above its recent average while clearly speaking
        # (the first syllable after a pause is not emphasis: compare against speech only)
        rise = db - s.slow_db
        if level > 0.15:
            s.speech_frames += 1
            s.slow_db += 0.07 * (db - s.slow_db) if s.speech_frames > 1 else db - s.slow_db
        else:
            s.speech_frames = 0
        if level > 0.35 and rise > 6.0 and s.speech_frames > 8:
            s.brow = max(s.brow, min(1.0, 0.35 + (rise - 6.0) / 15.0))
        else:
            s.brow *= 0.9

        # blinks
        if s.blink_phase >= 0:
            blink = _BLINK_CURVE[s.blink_phase]
            s.blink_phase += 1
            if s.blink_phase >= len(_BLINK_CURVE):
                s.blink_phase = -1
                s.frames_to_blink = self._next_blink_interval()
        else:
            blink = 0.0
            s.frames_to_blink -= 1
            if s.frames_to_blink <= 0:
                s.blink_phase = 0

        # small gaze drift: a new target every 1-3 s, approached quickly (a saccade)
        s.frames_to_saccade -= 1
        if s.frames_to_saccade <= 0:
            gx, gy = self._rng.uniform(-0.25, 0.25, size=2)
            s.gaze_target = (float(gx), float(gy) * 0.6)
            s.frames_to_saccade = int(self._rng.integers(30, 90))
        gx = s.gaze[0] + 0.5 * (s.gaze_target[0] - s.gaze[0])
        gy = s.gaze[1] + 0.5 * (s.gaze_target[1] - s.gaze[1])
        s.gaze = (gx, gy)

        w[_B["jawOpen"]] = s.jaw
        w[_B["mouthFunnel"]] = 0.8 * s.funnel
        w[_B["mouthPucker"]] = 0.5 * s.funnel
        for side in ("Left", "Right"):
            w[_B["mouthStretch" + side]] = 0.4 * s.stretch
            w[_B["mouthSmile" + side]] = 0.15 * s.stretch + 0.05
            w[_B["mouthLowerDown" + side]] = 0.35 * s.teeth + 0.2 * s.jaw
            w[_B["mouthUpperUp" + side]] = 0.3 * s.teeth
            w[_B["eyeBlink" + side]] = blink
            w[_B["eyeSquint" + side]] = 0.1 * s.brow
            w[_B["browOuterUp" + side]] = 0.55 * s.brow
        # lips press together a little when the mouth is shut (resting face)
        w[_B["mouthPressLeft"]] = w[_B["mouthPressRight"]] = 0.1 * (1.0 - min(1.0, 3 * s.jaw))
        w[_B["mouthClose"]] = 0.05 * s.jaw
        w[_B["browInnerUp"]] = 0.8 * s.brow
        # gaze: +x looks to the character's left (left eye out, right eye in)
        if gx >= 0:
            w[_B["eyeLookOutLeft"]] = w[_B["eyeLookInRight"]] = gx
        else:
            w[_B["eyeLookInLeft"]] = w[_B["eyeLookOutRight"]] = -gx
        up, down = max(gy, 0.0), max(-gy, 0.0)
        w[_B["eyeLookUpLeft"]] = w[_B["eyeLookUpRight"]] = up
        w[_B["eyeLookDownLeft"]] = w[_B["eyeLookDownRight"]] = down + 0.3 * blink


__all__ = [
    "ARKIT_BLENDSHAPES",
    "BLENDSHAPE_INDEX",
    "FROM_PASCAL_CASE",
    "PASCAL_CASE",
    "FaceAnimator",
    "FaceState",
]
