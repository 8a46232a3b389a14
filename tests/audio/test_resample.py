from __future__ import annotations

import itertools

import numpy as np
import pytest

from echoagent.audio.resample import StreamingResampler, output_length, resample

RATES = (8000, 16000, 22050, 24000, 44100, 48000)
PAIRS = [(s, d) for s, d in itertools.permutations(RATES, 2)]


def _sine(freq: float, rate: int, seconds: float, amp: float = 0.5) -> np.ndarray:
    return (amp * np.sin(2 * np.pi * freq * np.arange(int(rate * seconds)) / rate)).astype(
        np.float32
    )


def _dominant_freq(x: np.ndarray, rate: int) -> float:
    w = np.hanning(x.size)
    spec = np.abs(np.fft.rfft(x * w))
    k = int(np.argmax(spec))
    # parabolic interpolation on the log magnitude for sub-bin accuracy
    a, b, c = np.log(spec[k - 1 : k + 2] + 1e-12)
    delta = 0.5 * (a - c) / (a - 2 * b + c)
    return (k + delta) * rate / x.size


@pytest.mark.parametrize(("src", "dst"), PAIRS)
def test_sine_frequency_and_level_preserved(src: int, dst: int) -> None:
    freq = 1234.5
    y = resample(_sine(freq, src, 0.5), src, dst)
    assert y.dtype == np.float32
    assert y.size == output_length(int(src * 0.5), src, dst)
    mid = y[y.size // 5 : -y.size // 5]
    assert abs(_dominant_freq(mid, dst) - freq) < 0.5
    rms = float(np.sqrt(np.mean(mid**2)))
    assert rms == pytest.approx(0.5 / np.sqrt(2), rel=2e-3)
    # and sample-accurate: resampling is band-limited interpolation of the same sine
    t = np.arange(y.size) / dst
    ref = 0.5 * np.sin(2 * np.pi * freq * t)
    assert np.max(np.abs(y - ref)[y.size // 5 : -y.size // 5]) < 1e-4


@pytest.mark.parametrize(("src", "dst"), [(p, q) for p, q in PAIRS if q < p])
def test_tone_above_new_nyquist_is_suppressed(src: int, dst: int) -> None:
    freq = 0.25 * (dst + src)  # between the new and the old Nyquist rate
    y = resample(_sine(freq, src, 0.5), src, dst)
    mid = y[y.size // 5 : -y.size // 5]
    assert float(np.sqrt(np.mean(mid**2))) < 1e-3 * 0.5  # more than 60 dB down


def test_upsampling_exact_ratio_keeps_original_samples_close() -> None:
    # 8 kHz -> 24 kHz: every third output sits on an input sample
    x = _sine(700, 8000, 0.25)
    y = resample(x, 8000, 24000)
    assert np.max(np.abs(y[::3][200:-200] - x[200:-200])) < 1e-4


@pytest.mark.parametrize(("src", "dst"), [(44100, 24000), (8000, 24000), (24000, 16000),
                                          (22050, 24000), (24000, 24000)])
def test_streaming_equals_offline(src: int, dst: int) -> None:
    rng = np.random.default_rng(7)
    x = rng.standard_normal(src // 2).astype(np.float32) * 0.1
    offline = resample(x, src, dst)
    sr = StreamingResampler(src, dst)
    outs, i = [], 0
    while i < x.size:
        n = int(rng.integers(0, 2500))
        outs.append(sr.push(x[i : i + n]))
        i += n
    outs.append(sr.flush())
    streamed = np.concatenate(outs)
    assert streamed.shape == offline.shape
    assert np.max(np.abs(streamed - offline)) < 1e-6


def test_streaming_latency_is_bounded_by_documented_delay() -> None:
    sr = StreamingResampler(16000, 24000)
    x = np.zeros(16000, dtype=np.float32)
    emitted = sum(sr.push(x[i : i + 160]).size for i in range(0, x.size, 160))
    expected_max = output_length(x.size, 16000, 24000)
    lag_out = expected_max - emitted
    assert 0 <= lag_out <= (sr.delay_input_samples + 1) * 24000 // 16000 + 1
    # flush resets: a second stream starts from scratch
    sr.flush()
    assert np.concatenate([sr.push(x[:1600]), sr.flush()]).size == 2400


def test_resample_edge_cases() -> None:
    assert resample(np.zeros(0), 16000, 24000).size == 0
    assert resample(np.ones(1), 48000, 8000).size == 1
    with pytest.raises(ValueError):
        resample(np.zeros((2, 10)), 16000, 24000)
    with pytest.raises(ValueError):
        resample(np.zeros(10), 0, 24000)


def test_dc_is_unity_gain() -> None:
    y = resample(np.full(4000, 0.25, dtype=np.float32), 22050, 24000)
    assert np.allclose(y[500:-500], 0.25, atol=1e-6)
