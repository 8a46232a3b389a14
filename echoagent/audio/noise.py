"""Noise shaped like a quiet room: what the corpus's silent clips are made of and what the
streaming engine adds to digital silence (so the two stay the same kind of sound)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE


def pink_noise(num_samples: int, rng: np.random.Generator) -> npt.NDArray[np.floating]:
    """Pink noise (1/f power, shaped in the frequency domain; flat below 40 Hz) with unit
    standard deviation, float32 (the FFTs keep the input's single precision)."""
    w = rng.standard_normal(num_samples, dtype=np.float32)
    spec = np.fft.rfft(w)
    f = np.fft.rfftfreq(num_samples, 1.0 / SAMPLE_RATE)
    spec *= 1.0 / np.sqrt(np.maximum(f, 40.0))
    x = np.fft.irfft(spec, num_samples)
    x /= np.std(x) + 1e-12
    return x
