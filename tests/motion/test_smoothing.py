from __future__ import annotations

import numpy as np
import pytest

from echoagent.constants import FPS
from echoagent.motion.smoothing import FeatureLowpass, stage_coefficient


def _second_difference_peak(x: np.ndarray) -> float:
    return float(np.abs(np.diff(x, n=2, axis=0)).max())


def test_zero_cutoff_passes_every_frame_unchanged() -> None:
    f = np.random.default_rng(0).normal(size=(12, 5))
    assert stage_coefficient(0.0) == 1.0
    np.testing.assert_allclose(FeatureLowpass(0.0).push(f), f.astype(np.float32))


def test_a_step_is_reached_without_overshoot_and_its_jolt_spread() -> None:
    f = np.zeros((40, 3))
    f[10:] = 1.0
    out = FeatureLowpass(5.75).push(f).astype(np.float64)
    np.testing.assert_allclose(out[:10], 0.0)
    assert np.all(np.diff(out[:, 0]) >= -1e-7)  # critically damped: monotonic, no ringing
    assert out.max() <= 1.0 + 1e-6 and out[-1, 0] > 0.999
    a = stage_coefficient(5.75)
    assert _second_difference_peak(out) <= a * a + 1e-6  # the raw step's peak is 1
    assert _second_difference_peak(out) < 0.5


def test_seam_pops_are_damped_and_slow_motion_passes() -> None:
    t = np.arange(120) / FPS
    slow = np.sin(2 * np.pi * 1.0 * t)[:, None]  # a 1 Hz sway
    out = FeatureLowpass(5.75).push(slow)[30:, 0]
    assert np.ptp(out) > 0.95 * np.ptp(slow[30:, 0])
    popped = slow.copy()
    popped[::4] += 0.2  # every latent's first frame jumps
    before = _second_difference_peak(popped - slow)
    after = _second_difference_peak(FeatureLowpass(5.75).push(popped) - FeatureLowpass(5.75).push(slow))
    assert after < 0.5 * before


@pytest.mark.parametrize("chunk", [1, 4, 8])
def test_streamed_in_chunks_equals_one_push(chunk: int) -> None:
    f = np.random.default_rng(1).normal(size=(32, 7))
    whole = FeatureLowpass(5.75).push(f)
    lp = FeatureLowpass(5.75)
    parts = np.concatenate([lp.push(f[i : i + chunk]) for i in range(0, 32, chunk)])
    np.testing.assert_allclose(parts, whole, atol=1e-6)


def test_a_restored_state_replays_the_same_frames() -> None:
    f = np.random.default_rng(2).normal(size=(24, 4))
    lp = FeatureLowpass(4.0)
    lp.push(f[:8])
    saved = lp.state()
    first = lp.push(f[8:16])
    lp.push(f[16:])  # frames generated, then rolled back
    lp.set_state(saved)
    np.testing.assert_array_equal(lp.push(f[8:16]), first)


def test_features_must_be_frames_by_columns() -> None:
    with pytest.raises(ValueError, match=r"\(n, D\)"):
        FeatureLowpass(5.75).push(np.zeros(5))
