"""Hierarchical token corruption exactly as the paper defines it (eq. 26)."""

from __future__ import annotations

import numpy as np
import pytest

from echoagent.training.corruption import hierarchical_corrupt, uniform_corrupt

K = 512


def clean(b: int = 1, t: int = 200, q: int = 6, p: int = 3) -> np.ndarray:
    # codes distinct from anything random would likely produce at the same place
    return np.random.default_rng(0).integers(0, K, size=(b, t, q, p))


def changed_layers(orig: np.ndarray, new: np.ndarray) -> np.ndarray:
    return (orig != new).any(-1)  # (..., T, Q)


@pytest.mark.parametrize("rate", [0.0, 0.1, 0.35, 1.0])
def test_rate_honoured_exactly(rate: float) -> None:
    x = clean(b=4)
    y = hierarchical_corrupt(x, rate, K, np.random.default_rng(1))
    for b in range(4):
        touched = changed_layers(x[b], y[b]).any(-1)  # (T,)
        # floor(rate*T) timesteps are picked; a picked step can (rarely) redraw its own codes
        assert touched.sum() <= int(np.floor(rate * 200))
        assert touched.sum() >= int(np.floor(rate * 200)) * 0.97


def test_coarse_layers_intact_and_deeper_layers_all_randomised() -> None:
    x = clean(t=500)
    y = hierarchical_corrupt(x, 0.5, K, np.random.default_rng(2))
    ch = changed_layers(x[0], y[0])  # (T, Q)
    starts = []
    for t in np.flatnonzero(ch.any(-1)):
        layers = np.flatnonzero(ch[t])
        start = layers[0]
        starts.append(start)
        # once corrupted from q*, every deeper layer differs (up to rare equal redraws)
        assert ch[t, start:].mean() > 0.6
        assert not ch[t, :start].any()  # coarse layers untouched
        # all parts of a corrupted layer are redrawn
        assert (x[0, t, start] != y[0, t, start]).sum() >= 2
    # the start layer is uniform over 0..Q-1
    counts = np.bincount(starts, minlength=6)
    assert counts.min() > 20


def test_does_not_modify_input_and_is_seeded() -> None:
    x = clean()
    x0 = x.copy()
    a = hierarchical_corrupt(x, 0.3, K, np.random.default_rng(5))
    b = hierarchical_corrupt(x, 0.3, K, np.random.default_rng(5))
    assert np.array_equal(x, x0) and np.array_equal(a, b)
    assert a.min() >= 0 and a.max() < K and a.dtype == x.dtype


def test_uniform_corruption_rate() -> None:
    x = clean(t=2000)
    y = uniform_corrupt(x, 0.2, K, np.random.default_rng(3))
    frac = float((x != y).mean())
    assert 0.18 < frac < 0.21  # 0.2 minus the 1/512 chance of redrawing the same code


def test_bad_arguments() -> None:
    with pytest.raises(ValueError):
        hierarchical_corrupt(clean(), 1.5, K, np.random.default_rng(0))
    with pytest.raises(ValueError):
        hierarchical_corrupt(np.zeros((4, 6)), 0.1, K, np.random.default_rng(0))
