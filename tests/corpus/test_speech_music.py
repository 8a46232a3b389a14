"""The speech and music synthesisers the corpus is built on."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from echoagent.audio import speech as speech_mod
from echoagent.audio.features import detect_onsets, power_spectrogram, track_beats
from echoagent.audio.music import GENRES, render_music
from echoagent.audio.speech import speak, synthesize_babble


def test_babble_is_seeded_exact_length_and_speech_timed() -> None:
    a = synthesize_babble(12.0, seed=4)
    b = synthesize_babble(12.0, seed=4)
    c = synthesize_babble(12.0, seed=5)
    assert np.array_equal(a.audio, b.audio) and not np.array_equal(a.audio, c.audio)
    assert len(a.audio) == 12 * 24000 and a.audio.dtype == np.float32
    assert len(a.stressed) == len(a.syllable_times) > 20
    assert 0 < a.stressed.sum() < len(a.stressed)
    speaking = float(np.sum(a.word_ends - a.word_starts))
    assert 3.5 < len(a.syllable_times) / speaking < 7.0  # syllables per second of speech
    assert np.all(np.diff(a.syllable_times) > 0.05)
    assert sum(1 for p0, p1 in a.pauses if p1 - p0 > 0.2) >= 2


def test_babble_has_a_voice_pitch_and_vowel_formants() -> None:
    s = synthesize_babble(8.0, seed=1)
    spec = power_spectrogram(s.audio, n_fft=2048, hop=480)  # (frames, bins)
    loud = spec.sum(axis=1) > np.quantile(spec.sum(axis=1), 0.7)
    mean = spec[loud].mean(axis=0)
    freqs = np.fft.rfftfreq(2048, 1 / 24000)
    # Voiced speech: most energy below 4 kHz, but real energy in the formant region.
    low = mean[freqs < 4000].sum()
    assert low / mean.sum() > 0.8
    assert mean[(freqs > 300) & (freqs < 3000)].sum() / mean.sum() > 0.4
    # A glottal pitch: the autocorrelation of a loud stretch peaks at 70-300 Hz lags.
    t = int(s.syllable_times[np.argmax(s.stressed)] * 24000) + 1200
    seg = s.audio[t : t + 2400].astype(np.float64)
    ac = np.correlate(seg, seg, "full")[len(seg) - 1 :]
    lag = np.argmax(ac[80:343]) + 80  # 300 Hz .. 70 Hz
    assert ac[lag] > 0.3 * ac[0]


def test_speak_uses_espeak_when_installed_else_text_babble(monkeypatch: pytest.MonkeyPatch) -> None:
    text = "Hello there. How are you doing today?"
    if shutil.which("espeak-ng"):
        real = speak(text, seed=1)
        assert real.text == text and real.sample_rate == 24000
        assert 1.0 < real.duration < 6.0
        assert len(real.syllable_times) >= 5
        assert len(real.word_starts) == 7
    monkeypatch.setattr(speech_mod.shutil, "which", lambda name: None)
    fake = speak(text, seed=1)
    assert fake.text == text
    assert len(fake.word_starts) == 7  # one babble word per text word
    assert len(fake.syllable_times) >= 9  # "Hel-lo there how are you do-ing to-day"
    assert any(p1 - p0 >= 0.5 for p0, p1 in fake.pauses)  # the full stop
    assert np.array_equal(fake.audio, speak(text, seed=1).audio)


@pytest.mark.parametrize("genre", sorted(GENRES))
def test_every_genre_renders_on_its_beat_grid(genre: str) -> None:
    lo, hi = GENRES[genre].bpm_range
    bpm = (lo + hi) / 2
    m = render_music(genre, bpm, 12.0, seed=2)
    assert len(m.audio) == 12 * 24000 and np.max(np.abs(m.audio)) <= 1.0
    assert np.allclose(np.diff(m.beat_times), 60.0 / bpm)
    assert set(np.round(m.downbeat_times, 6)) <= set(np.round(m.beat_times, 6))
    assert lo >= 70 and hi <= 150
    onsets = detect_onsets(m.audio)
    d = np.min(np.abs(m.beat_times[:, None] - onsets[None, :]), axis=1)
    assert np.mean(d < 0.06) > 0.6, genre


def test_tracked_tempo_matches_the_requested_bpm() -> None:
    m = render_music("house", 124.0, 16.0, seed=0)
    tempo, _ = track_beats(m.audio)
    assert min(abs(tempo - 124.0), abs(tempo - 62.0), abs(tempo - 248.0)) < 4.0


def test_genres_differ_in_feel() -> None:
    a = render_music("hiphop", 90.0, 8.0, seed=1)
    b = render_music("rock", 90.0, 8.0, seed=1)
    assert GENRES["hiphop"].swing > 0 and GENRES["rock"].swing == 0
    assert not np.allclose(a.audio, b.audio)
    with pytest.raises(ValueError, match="unknown genre"):
        render_music("polka", 100.0, 2.0, seed=0)
