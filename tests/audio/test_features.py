from __future__ import annotations

import numpy as np
import pytest

from echoagent.audio.features import (
    beats_from_envelope,
    detect_onsets,
    estimate_tempo,
    hz_to_mel,
    log_mel,
    mel_filterbank,
    mel_to_hz,
    onset_strength,
    track_beats,
)

SR = 24000


def _clicks(times: np.ndarray, seconds: float, seed: int = 0) -> np.ndarray:
    """Decaying noise bursts at `times`, over a faint noise floor."""
    rng = np.random.default_rng(seed)
    x = 0.003 * rng.standard_normal(int(seconds * SR))
    n = int(0.05 * SR)
    shape = np.exp(-np.arange(n) / (0.01 * SR))
    for t in times:
        i = int(round(t * SR))
        seg = 0.5 * rng.standard_normal(n) * shape
        x[i : i + n] += seg[: x.size - i]
    return x


def test_log_mel_shape_and_spectral_placement() -> None:
    t = np.arange(SR) / SR
    low = log_mel(np.sin(2 * np.pi * 200 * t))
    high = log_mel(np.sin(2 * np.pi * 6000 * t))
    assert low.shape == (1 + SR // 320, 64) and low.dtype == np.float32
    assert int(np.argmax(low[40])) < int(np.argmax(high[40]))
    # the band holding 200 Hz is the one whose centre is nearest to 200 Hz
    fb = mel_filterbank(SR, 1024, 64)
    centres = np.argmax(fb, axis=1) * SR / 1024
    assert abs(centres[int(np.argmax(low[40]))] - 200) < 60
    # silence sits at the floor
    assert np.allclose(log_mel(np.zeros(3200)), np.log(1e-6))


def test_mel_scale_roundtrip() -> None:
    f = np.array([0.0, 100.0, 999.0, 1000.0, 4000.0, 12000.0])
    assert np.allclose(mel_to_hz(hz_to_mel(f)), f)
    assert hz_to_mel(1000.0) == pytest.approx(15.0)


def test_onsets_found_at_known_times() -> None:
    truth = np.array([0.5, 1.1, 1.55, 2.3, 2.45, 3.2])
    found = detect_onsets(_clicks(truth, 3.6), SR)
    assert found.size == truth.size
    assert np.max(np.abs(found - truth)) <= 0.02


def test_onset_envelope_peaks_on_the_onset_frame() -> None:
    x = _clicks(np.array([1.0]), 2.0)
    env = onset_strength(x, SR, 240)
    assert abs(int(np.argmax(env)) * 240 / SR - 1.0) <= 0.02
    assert onset_strength(np.zeros(24000)).max() == 0.0


@pytest.mark.parametrize("bpm", [84.0, 100.0, 120.0, 137.0, 160.0])
def test_beat_tracker_recovers_tempo_and_beats(bpm: float) -> None:
    truth = np.arange(0.4, 11.0, 60.0 / bpm)
    tempo, beats = track_beats(_clicks(truth, 11.5, seed=int(bpm)), SR)
    assert tempo == pytest.approx(bpm, rel=0.02)
    # every true beat has a tracked beat close by, and no extra ones
    assert beats.size == truth.size
    assert max(np.min(np.abs(beats - t)) for t in truth) <= 0.03


def test_beat_tracker_bridges_a_missing_beat() -> None:
    # the DP keeps the pulse going through a dropped beat and ignores an off-beat click
    truth = np.arange(0.5, 9.0, 0.5)
    played = np.concatenate([np.delete(truth, 8), [4.73]])
    tempo, beats = track_beats(_clicks(played, 9.5), SR)
    assert tempo == pytest.approx(120.0, rel=0.02)
    assert np.min(np.abs(beats - truth[8])) <= 0.03
    assert np.min(np.abs(beats - 4.73)) > 0.1


def test_tempo_prior_and_envelope_helpers() -> None:
    env = np.zeros(1000)
    env[::50] = 1.0  # 100 frames/s, period 50 -> 120 BPM
    assert estimate_tempo(env, 100.0) == pytest.approx(120.0, rel=0.01)
    tempo, frames = beats_from_envelope(env, 100.0)
    assert np.array_equal(frames, np.arange(0, 1000, 50))
    assert beats_from_envelope(np.zeros(100), 100.0)[1].size == 0
    assert track_beats(np.zeros(SR))[1].size == 0


def test_cross_check_against_librosa() -> None:
    librosa = pytest.importorskip("librosa")
    truth = np.arange(0.5, 10.0, 0.5)
    x = _clicks(truth, 10.5).astype(np.float32)
    tempo, beats = track_beats(x, SR)
    lr_tempo, lr_frames = librosa.beat.beat_track(y=x, sr=SR, hop_length=240, units="frames")
    lr_beats = np.asarray(lr_frames) * 240 / SR
    assert tempo == pytest.approx(float(np.atleast_1d(lr_tempo)[0]), rel=0.03)
    common = [np.min(np.abs(lr_beats - b)) for b in beats[1:-1]]
    assert np.median(common) <= 0.03
    lr_on = librosa.onset.onset_detect(y=x, sr=SR, hop_length=240, units="time")
    ours = detect_onsets(x, SR)
    assert np.median([np.min(np.abs(ours - t)) for t in lr_on]) <= 0.03
    # same spectral-flux design: the envelopes agree frame by frame
    lr_env = librosa.onset.onset_strength(y=x, sr=SR, hop_length=240, n_fft=1024, n_mels=64)
    env = onset_strength(x, SR, 240)
    n = min(env.size, lr_env.size)
    assert np.corrcoef(env[:n], lr_env[:n])[0, 1] > 0.99
