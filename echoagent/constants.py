"""The timebase every part of echoagent agrees on.

One *step* is the unit the generator works in: 8 motion frames at 30 fps, which is
exactly 6400 samples of 24 kHz audio (266.67 ms).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

SAMPLE_RATE = 24_000  # internal audio: mono float32 in [-1, 1]
FPS = 30  # native motion frame rate
RENDER_FPS = 60  # frame rate after interpolation, for BVH files and viewers
FRAMES_PER_STEP = 8
SAMPLES_PER_FRAME = SAMPLE_RATE // FPS  # 800
SAMPLES_PER_STEP = SAMPLES_PER_FRAME * FRAMES_PER_STEP  # 6400
STEP_SECONDS = SAMPLES_PER_STEP / SAMPLE_RATE  # 0.26666...
NUM_BLENDSHAPES = 52
LATENTS_PER_STEP = 2  # the generator's token rate: one latent per 4 motion frames
FRAMES_PER_LATENT = FRAMES_PER_STEP // LATENTS_PER_STEP  # 4
LATENT_HZ = FPS / FRAMES_PER_LATENT  # 7.5


def step_pts(seq: int, frames_per_step: int = FRAMES_PER_STEP) -> float:
    """Presentation time (seconds) of step `seq`; computed, never accumulated."""
    return seq * frames_per_step * SAMPLES_PER_FRAME / SAMPLE_RATE


@dataclass(frozen=True)
class StepSize:
    """A session's step: 8 frames (266.7 ms, two motion latents, the default) or 4 frames
    (133.3 ms, one latent: lower latency, twice the steps). The constants above are the
    8-frame step's; code that serves both asks a session's `StepSize`."""

    frames: int = FRAMES_PER_STEP

    def __post_init__(self) -> None:
        if self.frames not in STEP_FRAMES:
            raise ValueError(f"a step is {' or '.join(map(str, STEP_FRAMES))} frames, "
                             f"got {self.frames!r}")

    @property
    def samples(self) -> int:
        return self.frames * SAMPLES_PER_FRAME

    @property
    def seconds(self) -> float:
        return self.samples / SAMPLE_RATE

    @property
    def latents(self) -> int:
        return self.frames // FRAMES_PER_LATENT

    def pts(self, seq: int) -> float:
        return step_pts(seq, self.frames)


STEP_FRAMES = (8, 4)  # the step sizes the generator serves (a whole number of latents)

# The generator's codebook patterns (echoagent.generator.patterns); here so the CLI can
# list them without importing numpy.
PatternName = Literal["flattened", "parallel"]

# Listening (docs/session.md): the exemplar clients send while the user talks, and the
# guidance it is followed with. Actions need the shipped exemplar guidance (3); a calm
# target under it flails (docs/results.md, round three), so listening goes without it.
LISTEN_EXEMPLAR = "builtin:listen"
LISTEN_GUIDANCE = 1.0
