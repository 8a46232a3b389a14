from __future__ import annotations

import time

import numpy as np
import pytest

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.motion.face import (
    ARKIT_BLENDSHAPES,
    BLENDSHAPE_INDEX,
    FROM_PASCAL_CASE,
    PASCAL_CASE,
    FaceAnimator,
)

SR = 24000
B = BLENDSHAPE_INDEX


def _vowel(seconds: float, f0: float = 130.0, formants: tuple[float, ...] = (700, 1200),
           amp: float = 0.3) -> np.ndarray:
    """A crude voiced vowel: harmonics of f0 weighted by formant resonances."""
    t = np.arange(int(seconds * SR)) / SR
    x = np.zeros_like(t)
    for h in range(1, int(5000 / f0)):
        f = h * f0
        gain = sum(1.0 / (1.0 + ((f - fm) / 120.0) ** 2) for fm in formants) + 0.02
        x += gain * np.sin(2 * np.pi * f * t)
    return (amp * x / np.max(np.abs(x))).astype(np.float32)


def _fricative(seconds: float, amp: float = 0.1) -> np.ndarray:
    rng = np.random.default_rng(3)
    n = rng.standard_normal(int(seconds * SR))
    hp = np.fft.irfft(np.fft.rfft(n) * (np.fft.rfftfreq(n.size, 1 / SR) > 4000), n.size)
    return (amp * hp / np.std(hp) / 3).astype(np.float32)


def _steps(x: np.ndarray) -> list[np.ndarray]:
    n = -(-x.size // SAMPLES_PER_STEP)
    padded = np.zeros(n * SAMPLES_PER_STEP, dtype=np.float32)
    padded[: x.size] = x
    return list(padded.reshape(n, SAMPLES_PER_STEP))


def test_names() -> None:
    assert len(ARKIT_BLENDSHAPES) == 52 == len(set(ARKIT_BLENDSHAPES))
    assert ARKIT_BLENDSHAPES[0] == "eyeBlinkLeft" and ARKIT_BLENDSHAPES[-1] == "tongueOut"
    assert {"jawOpen", "mouthFunnel", "browInnerUp", "cheekPuff"} <= set(ARKIT_BLENDSHAPES)
    assert PASCAL_CASE["jawOpen"] == "JawOpen" and FROM_PASCAL_CASE["EyeBlinkLeft"] == "eyeBlinkLeft"
    assert all(ARKIT_BLENDSHAPES[i] == n for n, i in BLENDSHAPE_INDEX.items())


def test_step_shape_range_and_bad_input() -> None:
    fa = FaceAnimator()
    out = fa.step(_vowel(SAMPLES_PER_STEP / SR))
    assert out.shape == (8, 52) and out.dtype == np.float32
    assert out.min() >= 0.0 and out.max() <= 1.0
    with pytest.raises(ValueError):
        fa.step(np.zeros(100))


def test_jaw_follows_speech_energy() -> None:
    silence = np.zeros(SR, dtype=np.float32)
    audio = np.concatenate([silence, _vowel(1.0), silence])
    face = FaceAnimator().animate(audio)
    jaw = face[:, B["jawOpen"]]
    assert jaw[5:28].max() < 0.02  # quiet before
    assert jaw[36:58].mean() > 0.3  # open while the vowel sounds
    assert jaw[-15:].max() < 0.05  # closes again after


def test_mouth_shape_follows_spectrum() -> None:
    oo = FaceAnimator().animate(_vowel(1.0, formants=(300, 700)))
    ee = FaceAnimator().animate(_vowel(1.0, formants=(300, 2600)))
    ss = FaceAnimator().animate(_fricative(1.0))
    s = slice(8, 30)
    assert oo[s, B["mouthFunnel"]].mean() > ee[s, B["mouthFunnel"]].mean() + 0.05
    assert ee[s, B["mouthStretchLeft"]].mean() > oo[s, B["mouthStretchLeft"]].mean() + 0.05
    # a fricative shows teeth with the jaw nearly shut
    assert ss[s, B["mouthUpperUpLeft"]].mean() > 0.1
    assert ss[s, B["jawOpen"]].mean() < 0.5 * oo[s, B["jawOpen"]].mean()


def test_brows_rise_on_emphasis() -> None:
    quiet = _vowel(1.0, amp=0.03)
    loud = _vowel(0.5, amp=0.5)
    face = FaceAnimator().animate(np.concatenate([quiet, loud, quiet]))
    brow = face[:, B["browInnerUp"]]
    assert brow[10:29].max() < 0.1  # steady speech: no emphasis
    assert brow[30:36].max() > 0.3  # the jump in loudness lifts the brows
    assert brow[-5:].max() < brow[30:36].max()  # and they settle


def test_blinks_at_a_natural_rate() -> None:
    face = FaceAnimator(seed=5).animate(np.zeros(20 * SR, dtype=np.float32))
    blink = face[:, B["eyeBlinkLeft"]]
    starts = np.flatnonzero((blink[1:] > 0.5) & (blink[:-1] <= 0.5))
    assert 3 <= starts.size <= 10
    assert np.array_equal(blink, face[:, B["eyeBlinkRight"]])


def test_deterministic_and_seeded() -> None:
    audio = np.concatenate([_vowel(0.7), np.zeros(SR * 6, dtype=np.float32)])
    a = FaceAnimator(seed=1).animate(audio)
    b = FaceAnimator(seed=1).animate(audio)
    c = FaceAnimator(seed=2).animate(audio)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_causal_outputs_do_not_depend_on_future_audio() -> None:
    head = _steps(_vowel(1.0))
    f1, f2 = FaceAnimator(), FaceAnimator()
    out1 = [f1.step(s) for s in head + _steps(_fricative(0.6))]
    out2 = [f2.step(s) for s in head + _steps(np.zeros(SR // 2, dtype=np.float32))]
    assert all(np.array_equal(a, b) for a, b in zip(out1[: len(head)], out2[: len(head)], strict=True))


def test_state_rollback_is_exact() -> None:
    steps = _steps(np.concatenate([_vowel(1.0), np.zeros(4 * SR, dtype=np.float32)]))
    fa = FaceAnimator(seed=3)
    for s in steps[:3]:
        fa.step(s)
    saved = fa.state()
    first = [fa.step(s) for s in steps[3:]]
    fa.set_state(saved)
    again = [fa.step(s) for s in steps[3:]]
    assert all(np.array_equal(a, b) for a, b in zip(first, again, strict=True))
    # copy() forks an independent animator with the same future
    fa.set_state(saved)
    twin = fa.copy()
    assert all(np.array_equal(fa.step(s), twin.step(s)) for s in steps[3:])


def test_step_is_cheap_enough_to_measure() -> None:
    # not a timing assertion: just that the benchmark path runs (numbers: benchmarks/)
    fa = FaceAnimator()
    t0 = time.perf_counter()
    fa.step(np.zeros(SAMPLES_PER_STEP, dtype=np.float32))
    assert time.perf_counter() >= t0


def test_two_half_steps_animate_like_one_step() -> None:
    """4-frame steps (GeneratorConfig.step_frames): frame by frame the same face."""
    audio = _vowel(2 * SAMPLES_PER_STEP / SR)
    whole, halves = FaceAnimator(seed=3), FaceAnimator(seed=3)
    a = np.concatenate([whole.step(c) for c in audio.reshape(2, -1)])
    b = np.concatenate([halves.step(c) for c in audio.reshape(4, -1)])
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="whole number"):
        whole.step(np.zeros(1000))
