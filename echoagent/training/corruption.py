"""Token corruption of the motion context (paper Sec. 3.2.1 and appendix E.1).

Without it the generator learns to continue its own motion history and ignores the
audio ("conditional collapse"; paper Table 2). Corrupting the *context* codes — never the
targets — makes the history less trustworthy than the audio.

Hierarchical corruption (eq. 26): pick a set S of exactly floor(rho * T) timesteps; for
each picked timestep draw a start layer q* ~ Uniform{0, ..., Q-1} and replace layers
q >= q* with uniform random codes. Coarse layers below q* are untouched, mimicking how
sampling errors degrade fine detail before structure. Here a timestep's stack is
``(Q, P)``: the motion parts share the start layer (the parts of one RVQ layer are one
level of the hierarchy).

Uniform corruption (eq. 25): each code independently replaced with probability rho.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


def hierarchical_corrupt(
    codes: npt.NDArray[np.int64],
    rate: float,
    codebook_size: int,
    rng: np.random.Generator,
) -> npt.NDArray[np.int64]:
    """Corrupt codes (..., T, Q, P) along T; returns a new array.

    Each leading index (each sequence of a batch) gets its own floor(rate * T) timesteps.
    """
    if not 0.0 <= rate <= 1.0:
        raise ValueError(f"corruption rate must be in [0, 1], got {rate}")
    if codes.ndim < 3:
        raise ValueError(f"codes must be (..., T, Q, P), got shape {codes.shape}")
    *lead, t, q, p = codes.shape
    flat = codes.reshape(-1, t, q, p).copy()
    n_pick = int(np.floor(rate * t))
    if n_pick == 0:
        return flat.reshape(codes.shape)
    layer = np.arange(q)[None, :, None]  # (1, Q, 1)
    for seq in flat:
        picked = rng.choice(t, size=n_pick, replace=False)  # the set S
        start = rng.integers(0, q, size=n_pick)  # q* per picked timestep
        mask = layer >= start[:, None, None]  # (n_pick, Q, 1)
        noise = rng.integers(0, codebook_size, size=(n_pick, q, p))
        seq[picked] = np.where(mask, noise, seq[picked])
    return flat.reshape(codes.shape)


def uniform_corrupt(
    codes: npt.NDArray[np.int64],
    rate: float,
    codebook_size: int,
    rng: np.random.Generator,
) -> npt.NDArray[np.int64]:
    """Replace each code independently with probability ``rate`` (eq. 25)."""
    if not 0.0 <= rate <= 1.0:
        raise ValueError(f"corruption rate must be in [0, 1], got {rate}")
    hit = rng.random(codes.shape) < rate
    noise = rng.integers(0, codebook_size, size=codes.shape)
    return np.where(hit, noise, codes).astype(codes.dtype, copy=False)
