"""The timebase every part of echoagent agrees on.

One *step* is the unit the generator works in: 8 motion frames at 30 fps, which is
exactly 6400 samples of 24 kHz audio (266.67 ms).
"""

from __future__ import annotations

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


def step_pts(seq: int) -> float:
    """Presentation time (seconds) of step `seq`; computed, never accumulated."""
    return seq * SAMPLES_PER_STEP / SAMPLE_RATE

# The generator's codebook patterns (echoagent.generator.patterns); here so the CLI can
# list them without importing numpy.
PatternName = Literal["flattened", "parallel"]
