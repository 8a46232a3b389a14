from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from echoagent.audio.library import MusicLibrary, Track, normalize
from echoagent.audio.wav import write_wav
from echoagent.errors import ConfigurationError, ToolError


def test_forgiving_matching() -> None:
    lib = MusicLibrary()
    assert lib.find("Neon Drive").title == "Neon Drive"
    assert lib.find("neon DRIVE!!").title == "Neon Drive"  # case, punctuation
    assert lib.find("play some hip-hop").title == "Boom Bap Walk"  # keyword, stopwords
    assert lib.find("balad").title == "Late Night Ballad"  # typo
    assert lib.find("electornic").title == "Neon Drive"  # typo in a keyword
    assert lib.find("sals").title == "Salsa Sunset"  # partial word
    assert lib.find("rok").title == "Open Road Rock"


def test_no_title_gives_any_track_and_no_match_lists_tracks() -> None:
    lib = MusicLibrary()
    assert lib.find(None).title in lib.titles()
    assert lib.find("  ").title in lib.titles()
    with pytest.raises(ToolError) as err:
        lib.find("gregorian chant")
    for title in lib.titles():
        assert title in str(err.value)


def test_bundled_tracks_have_distinct_tempos_and_genres() -> None:
    tracks = list(MusicLibrary())
    assert len({t.genre for t in tracks}) == len(tracks) >= 4
    assert len({t.bpm for t in tracks}) == len(tracks)


def test_builtin_track_renders_once_and_is_cached() -> None:
    calls: list[tuple[str, float]] = []

    def renderer(genre: str, bpm: float, seconds: float, seed: int) -> np.ndarray:
        calls.append((genre, bpm))
        return np.full(int(seconds * 24000), 0.1, np.float32)

    lib = MusicLibrary(renderer=renderer)
    track = lib.find("rock")
    a = lib.load(track)
    b = lib.load(track)
    assert a is b and calls == [("rock", 140)]


def test_real_renderer_gives_24k_audio() -> None:
    lib = MusicLibrary(builtin=False, tracks=[Track("Tiny", "pop", 110, source="builtin:pop", seconds=1.0)])
    audio = lib.load(lib.find("tiny"))
    assert audio.dtype == np.float32 and audio.shape == (24000,)
    assert 0.01 < float(np.abs(audio).max()) <= 1.0


def test_wav_directory_is_resampled(tmp_path: Path) -> None:
    t = np.arange(16000) / 16000
    write_wav(tmp_path / "my_favourite-song.wav", 0.5 * np.sin(2 * np.pi * 440 * t), 16000)
    lib = MusicLibrary(builtin=False, directory=tmp_path)
    track = lib.find("favorite song")
    assert track.title == "My Favourite Song"
    audio = lib.load(track)
    assert abs(audio.size - 24000) <= 1
    with pytest.raises(ConfigurationError):
        MusicLibrary(directory=tmp_path / "missing")


def test_normalize() -> None:
    assert normalize("Rock'n'Roll!  ") == "rock n roll"
