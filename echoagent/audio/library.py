"""`MusicLibrary`: the tracks `play_music` can start, and the forgiving title search.

Bundled tracks are procedural (``echoagent.audio.music.render_music``), rendered on first
use and cached in memory; ``add_directory`` adds every WAV file in a folder (resampled to
24 kHz on load). `find` matches a request against titles, keywords and genres ignoring case
and punctuation, accepting partial words and small typos:

    lib = MusicLibrary()
    lib.find("slow balad").title   # 'Late Night Ballad'
    lib.find(None)                 # any track (the first)
    lib.find("polka")              # ToolError: no track matches 'polka'; tracks: ...
"""

from __future__ import annotations

import difflib
import re
import threading
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE
from echoagent.errors import ConfigurationError, ToolError

FloatArray = npt.NDArray[np.float32]


@dataclass(frozen=True)
class Track:
    """One playable track. ``source`` is ``builtin:<genre>`` or a WAV path."""

    title: str
    genre: str
    bpm: float
    keywords: tuple[str, ...] = ()
    source: str = ""
    seconds: float = 16.0  # length of a bundled loop (WAV files: their own length)
    seed: int = 0

    @property
    def builtin(self) -> bool:
        return self.source.startswith("builtin:")


BUILTIN_TRACKS: tuple[Track, ...] = (
    Track("Sunny Side Pop", "pop", 116, ("happy", "upbeat", "cheerful", "bright"),
          "builtin:pop", seconds=24.0, seed=1),
    Track("Neon Drive", "house", 124, ("dance", "electronic", "techno", "edm", "party", "club"),
          "builtin:house", seconds=24.0, seed=2),
    Track("Late Night Ballad", "ballad", 76, ("slow", "calm", "romantic", "soft", "sad", "relax"),
          "builtin:ballad", seconds=24.0, seed=3),
    Track("Boom Bap Walk", "hiphop", 90, ("hip hop", "rap", "beat", "groove", "chill"),
          "builtin:hiphop", seconds=24.0, seed=4),
    Track("Salsa Sunset", "latin", 100, ("salsa", "samba", "tropical", "summer", "fiesta"),
          "builtin:latin", seconds=24.0, seed=5),
    Track("Open Road Rock", "rock", 140, ("guitar", "loud", "energetic", "fast", "road trip"),
          "builtin:rock", seconds=24.0, seed=6),
)

_STOPWORDS = {"a", "an", "the", "some", "song", "track", "music", "tune", "play", "please",
              "me", "by", "of", "something", "any", "like"}


def normalize(text: str) -> str:
    """Lowercase, punctuation to spaces, single spaces (``Rock'n'Roll!`` -> ``rock n roll``)."""
    return " ".join(re.sub(r"[^0-9a-z]+", " ", text.lower()).split())


def _word_score(q: str, words: Iterable[str]) -> float:
    best = 0.0
    for w in words:
        if q == w:
            return 1.0
        if len(q) >= 3 and w.startswith(q):
            best = max(best, 0.9)  # a partial word ("jaz" for "jazz")
        elif len(q) >= 3:
            ratio = difflib.SequenceMatcher(None, q, w).ratio()
            if ratio >= (0.75 if len(q) >= 5 else 0.85):  # a small typo ("electornic", "rok")
                best = max(best, ratio * 0.85)
    return best


def match_score(query: str, track: Track) -> float:
    """How well ``query`` names ``track``, in [0, 1]."""
    q = normalize(query)
    title = normalize(track.title)
    if not q:
        return 0.0
    if q == title:
        return 1.0
    vocab = set(title.split()) | {normalize(track.genre)}
    for k in track.keywords:
        vocab |= set(normalize(k).split())
    vocab.add(title.replace(" ", ""))
    tokens = [t for t in q.split() if t not in _STOPWORDS] or q.split()
    scores = [_word_score(t, vocab) for t in tokens]
    word_part = sum(scores) / len(scores)
    whole = difflib.SequenceMatcher(None, q, title).ratio()
    return max(word_part, whole if whole >= 0.8 else 0.0)


class MusicLibrary:
    """Tracks by title; audio rendered or read on first use and cached.

    builtin:   include the bundled procedural tracks.
    directory: a folder of WAV files to add (title = file name, keywords = its words).
    renderer:  ``(genre, bpm, seconds, seed) -> 24 kHz audio`` (or an object with
               ``.audio``); default
               ``echoagent.audio.music.render_music``.
    """

    MIN_SCORE = 0.6

    def __init__(
        self,
        tracks: Iterable[Track] | None = None,
        *,
        builtin: bool = True,
        directory: str | Path | None = None,
        renderer: Callable[[str, float, float, int], Any] | None = None,
    ) -> None:
        self._tracks: dict[str, Track] = {}
        self._cache: dict[str, FloatArray] = {}
        self._lock = threading.Lock()
        self._renderer = renderer
        for t in (BUILTIN_TRACKS if builtin else ()):
            self.add(t)
        for t in tracks or ():
            self.add(t)
        if directory is not None:
            self.add_directory(directory)

    def add(self, track: Track) -> Track:
        self._tracks[track.title] = track
        return track

    def add_directory(self, directory: str | Path) -> list[Track]:
        """Add every ``*.wav`` in ``directory`` (not recursive)."""
        root = Path(directory).expanduser()
        if not root.is_dir():
            raise ConfigurationError(f"music directory {str(root)!r} does not exist")
        added = []
        for path in sorted(root.glob("*.wav")) + sorted(root.glob("*.WAV")):
            stem = path.stem.replace("_", " ").replace("-", " ")
            title = " ".join(w if w.isupper() else w.capitalize() for w in stem.split()) or path.stem
            added.append(self.add(Track(title, "user", 0.0, tuple(normalize(stem).split()),
                                        str(path), 0.0)))
        return added

    def __iter__(self) -> Iterator[Track]:
        return iter(tuple(self._tracks.values()))

    def __len__(self) -> int:
        return len(self._tracks)

    def titles(self) -> tuple[str, ...]:
        return tuple(self._tracks)

    def search(self, query: str) -> list[tuple[float, Track]]:
        """Tracks scoring at least `MIN_SCORE`, best first (ties: library order)."""
        scored = [(match_score(query, t), i, t) for i, t in enumerate(self._tracks.values())]
        scored = [s for s in scored if s[0] >= self.MIN_SCORE]
        scored.sort(key=lambda s: (-s[0], s[1]))
        return [(s, t) for s, _, t in scored]

    def find(self, query: str | None = None) -> Track:
        """The best track for ``query`` (None or empty: any track). ToolError when nothing
        matches; its message lists the tracks, for the LLM to pick again."""
        if not self._tracks:
            raise ToolError("the music library is empty")
        if query is None or not normalize(query):
            return next(iter(self._tracks.values()))
        found = self.search(query)
        if not found:
            listing = "; ".join(
                f"{t.title} ({t.genre}{', ' + str(int(t.bpm)) + ' bpm' if t.bpm else ''})"
                for t in self._tracks.values()
            )
            raise ToolError(f"no track matches {query!r}. Available tracks: {listing}")
        return found[0][1]

    def load(self, track: Track) -> FloatArray:
        """The track's audio, mono float32 at 24 kHz (cached after the first call)."""
        with self._lock:
            cached = self._cache.get(track.title)
            if cached is not None:
                return cached
            audio = self._render(track) if track.builtin else self._read(track)
            if audio.size == 0:
                raise ToolError(f"track {track.title!r} is empty")
            self._cache[track.title] = audio
            return audio

    def _render(self, track: Track) -> FloatArray:
        renderer = self._renderer
        if renderer is None:
            from echoagent.audio.music import render_music

            renderer = render_music
        genre = track.source.split(":", 1)[1]
        out = renderer(genre, track.bpm, track.seconds, track.seed)
        audio = getattr(out, "audio", out)  # render_music returns MusicAudio
        return np.asarray(audio, dtype=np.float32).reshape(-1)

    def _read(self, track: Track) -> FloatArray:
        from echoagent.audio.wav import read_wav

        try:
            audio, rate = read_wav(track.source)
        except OSError as err:
            raise ToolError(f"cannot read track {track.title!r}: {err}") from err
        if rate != SAMPLE_RATE:
            from echoagent.audio.resample import resample

            audio = resample(audio, rate, SAMPLE_RATE)
        return np.asarray(audio, dtype=np.float32)


__all__ = ["BUILTIN_TRACKS", "MusicLibrary", "Track", "match_score", "normalize"]
