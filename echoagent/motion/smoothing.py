"""A causal low-pass over decoded pose features, one frame at a time.

The LM draws each latent's codes (4 frames, 133 ms) on their own. Where two neighbouring
latents' sampled codes do not quite agree, the motion decoder eases into the end of the
first latent and jumps at the start of the next: on held-out dance, at the shipped
temperature, 55 % of the frames over the ground truth's 99th-percentile acceleration sit
at a latent seam (a quarter would by chance), mostly a hand (docs/results.md, round
five). Streamed, a step cannot look ahead across that seam, so the fix is causal: two
one-pole stages in series (critically damped: no overshoot) over every feature (root
velocities, root height, 6D rotations).

The state is immutable (new arrays each push), so a rollback snapshot can hold it by
reference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS

STAGES = 2


def stage_coefficient(cutoff_hz: float, fps: float = FPS) -> float:
    """The share of each new frame a one-pole stage with this cutoff takes (1: no
    smoothing, for a cutoff of 0 or none)."""
    if cutoff_hz <= 0:
        return 1.0
    return 1.0 - math.exp(-2.0 * math.pi * cutoff_hz / fps)


@dataclass(frozen=True)
class LowpassState:
    """The output of each stage after the last frame; empty before the first frame."""

    stages: tuple[npt.NDArray[np.float64], ...] = ()


class FeatureLowpass:
    """Two one-pole low-pass stages over feature frames ``(n, D)``; the first frame passes
    unchanged (the filter starts at rest on it)."""

    def __init__(self, cutoff_hz: float, fps: float = FPS) -> None:
        self.coefficient = stage_coefficient(cutoff_hz, fps)
        self._state = LowpassState()

    def push(self, features: npt.ArrayLike) -> npt.NDArray[np.floating]:
        """Filtered frames (float32); with the filter off, ``features`` as given (no copy:
        this is every step's path by default)."""
        raw = np.asarray(features)
        if raw.ndim != 2:
            raise ValueError(f"features must be (n, D), got {raw.shape}")
        if self.coefficient >= 1.0 or raw.shape[0] == 0:
            return raw
        f = raw.astype(np.float64)
        a = self.coefficient
        stages = list(self._state.stages) or [f[0].copy() for _ in range(STAGES)]
        out = np.empty_like(f)
        for t in range(f.shape[0]):
            x = f[t]
            for i in range(STAGES):
                x = stages[i] + a * (x - stages[i])  # a new array: the old state is kept intact
                stages[i] = x
            out[t] = x
        self._state = LowpassState(tuple(stages))
        return out.astype(np.float32)

    def state(self) -> LowpassState:
        return self._state

    def set_state(self, state: LowpassState) -> None:
        self._state = state


__all__ = ["STAGES", "FeatureLowpass", "LowpassState", "stage_coefficient"]
