"""Procedural music: seeded drums, bass and chords in a handful of genres.

Each genre is a 16-step drum grid per bar, a swing amount, a bass rhythm, a chord
rhythm, a tempo range (70-150 BPM) and an instrument colour. Everything is synthesised
with numpy (one-shot drum samples placed on the grid, additive bass and chord voices), so a
minute of music takes a fraction of a second. The beat grid is exact and returned with the
audio: `beat_times` (every quarter note) and `downbeat_times` (every bar's first beat).

Used for the training corpus (dance locked to the beats) and the product's bundled tracks.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE

F32 = npt.NDArray[np.float32]
F64 = npt.NDArray[np.float64]


@dataclass(frozen=True)
class Genre:
    name: str
    bpm_range: tuple[float, float]
    swing: float  # 0 = straight 16ths; 0.33 = triplet feel on the off-16ths
    kick: str  # 16 chars per bar: "x" hit, "o" soft hit, "." rest
    snare: str
    hat: str
    open_hat: str
    bass: str  # "x" = note on (root), "5" = the fifth, "8" = octave
    chord: str  # "x" = chord stab, "-" = held
    bass_timbre: str  # "sine" | "saw" | "square"
    chord_timbre: str  # "pad" | "stab" | "organ" | "power"
    drum_gain: float = 1.0
    progression: tuple[int, ...] = (0, 5, 3, 4)  # scale degrees (I vi IV V)


GENRES: dict[str, Genre] = {
    "house": Genre("house", (118, 128), 0.0,
                   "x...x...x...x...", "....x.......x...", "x.x.x.x.x.x.x.x.",
                   "..x...x...x...x.", "x..x..x.x..x..x.", "..x...x...x...x.",
                   "saw", "stab", progression=(5, 3, 0, 4)),
    "hiphop": Genre("hiphop", (84, 98), 0.28,
                    "x.....x...x.....", "....x.......x...", "x.x.x.x.x.x.x.xx",
                    "................", "x.....x...x..x..", "x-------x-------",
                    "sine", "pad", progression=(0, 5, 1, 4)),
    "pop": Genre("pop", (100, 124), 0.0,
                 "x.......x.x.....", "....x.......x...", "x.x.x.x.x.x.x.x.",
                 "..............x.", "x.x.x.x.x.x.x.x.", "x...x...x...x...",
                 "square", "organ"),
    "ballad": Genre("ballad", (70, 84), 0.0,
                    "x.........x.....", "....o.......o...", "x...x...x...x...",
                    "................", "x.......x.......", "x-------x-------",
                    "sine", "pad", drum_gain=0.55, progression=(0, 4, 5, 3)),
    "latin": Genre("latin", (92, 104), 0.0,
                   "x...x...x...x...", "...x..x....x..x.", "x.xxx.xxx.xxx.xx",
                   "................", "x..x..x.x..x..x.", "x..x..x...x..x..",
                   "sine", "stab", progression=(5, 1, 4, 0)),
    "rock": Genre("rock", (110, 150), 0.0,
                  "x.x.....x.x.....", "....x.......x...", "x.x.x.x.x.x.x.x.",
                  "...............x", "x.x.x.x.x.x.x.x.", "x-------x-------",
                  "saw", "power", progression=(0, 3, 4, 3)),
}

_MAJOR = (0, 2, 4, 5, 7, 9, 11)


@dataclass(frozen=True, eq=False)
class MusicAudio:
    audio: F32
    sample_rate: int
    beat_times: F64
    downbeat_times: F64
    bpm: float
    genre: str

    @property
    def duration(self) -> float:
        return len(self.audio) / self.sample_rate


# --- instruments --------------------------------------------------------------------------


def _kick(sr: int, rng: np.random.Generator) -> F64:
    t = np.arange(int(0.35 * sr)) / sr
    f = 45 + 110 * np.exp(-t * 35)
    ph = 2 * np.pi * np.cumsum(f) / sr
    body = np.sin(ph) * np.exp(-t * rng.uniform(7, 11))
    click = rng.standard_normal(len(t)) * np.exp(-t * 300) * 0.3
    return body + click


def _snare(sr: int, rng: np.random.Generator) -> F64:
    t = np.arange(int(0.25 * sr)) / sr
    tone = np.sin(2 * np.pi * 190 * t) * np.exp(-t * 30) * 0.5
    n = rng.standard_normal(len(t))
    n = n - 0.6 * np.concatenate([[0.0], n[:-1]])
    return tone + n * np.exp(-t * rng.uniform(16, 24)) * 0.6


def _hat(sr: int, rng: np.random.Generator, open_: bool) -> F64:
    t = np.arange(int((0.3 if open_ else 0.06) * sr)) / sr
    n = np.diff(rng.standard_normal(len(t) + 1))
    return n * np.exp(-t * (12 if open_ else 70)) * 0.18


def _tone(freq: float, dur: float, sr: int, timbre: str) -> F64:
    t = np.arange(int(dur * sr)) / sr
    if timbre == "sine":
        x = np.sin(2 * np.pi * freq * t) + 0.25 * np.sin(4 * np.pi * freq * t)
    else:
        x = np.zeros_like(t)
        for h in range(1, 9):
            if timbre == "square" and h % 2 == 0:
                continue
            if freq * h > 5000:
                break
            x += np.sin(2 * np.pi * freq * h * t) / h
    return x


def _midi(note: float) -> float:
    return float(440.0 * 2 ** ((note - 69) / 12))


def _chord_voice(notes: Sequence[float], dur: float, sr: int, timbre: str) -> F64:
    t = np.arange(int(dur * sr)) / sr
    x = np.zeros_like(t)
    for nt in notes:
        f = _midi(nt)
        if timbre == "pad":
            for h, g in ((1, 1.0), (2, 0.3), (3, 0.12)):
                x += g * np.sin(2 * np.pi * f * h * t * (1.0 + 0.002 * h))
        elif timbre == "organ":
            for h, g in ((1, 1.0), (2, 0.5), (4, 0.25)):
                x += g * np.sin(2 * np.pi * f * h * t)
        elif timbre == "power":
            for h in range(1, 7):
                x += np.sin(2 * np.pi * f * h * t) / h
        else:  # stab
            for h, g in ((1, 1.0), (2, 0.45), (3, 0.3), (5, 0.12)):
                x += g * np.sin(2 * np.pi * f * h * t)
    if timbre == "power":
        x = np.tanh(1.8 * x)
    return x / max(1, len(notes))


def _place(out: F64, sample: F64, at: float, sr: int, gain: float) -> None:
    i = int(round(at * sr))
    if i >= len(out) or i + len(sample) <= 0:
        return
    s = sample
    if i < 0:
        s, i = s[-i:], 0
    j = min(len(out), i + len(s))
    out[i:j] += gain * s[: j - i]


# --- rendering ----------------------------------------------------------------------------


def render_music(genre: str, bpm: float, seconds: float, seed: int,
                 sr: int = SAMPLE_RATE) -> MusicAudio:
    """`seconds` of `genre` at `bpm` (exactly round(seconds * sr) samples), seeded."""
    if genre not in GENRES:
        raise ValueError(f"unknown genre {genre!r}; known: {sorted(GENRES)}")
    if not 40 <= bpm <= 220:
        raise ValueError(f"bpm must be in [40, 220], got {bpm}")
    g = GENRES[genre]
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0x3051C]))
    n = int(round(seconds * sr))
    spb = 60.0 / bpm
    step = spb / 4
    offset = rng.uniform(0.0, spb)  # where the first beat falls
    first = offset - spb * 4 * int(rng.integers(0, 2))  # sometimes start mid-bar
    first_bar = first - 4 * spb
    drums = np.zeros(n)
    bass = np.zeros(n)
    chords = np.zeros(n)
    kick, snare = _kick(sr, rng), _snare(sr, rng)
    hat, ohat = _hat(sr, rng, False), _hat(sr, rng, True)
    key = 40 + int(rng.integers(0, 12))  # bass root around E2..D#3
    minor = rng.random() < 0.5
    scale = (0, 2, 3, 5, 7, 8, 10) if minor else _MAJOR
    humanise = 0.004
    bar = 0
    t_bar = first_bar
    fill_every = int(rng.choice([4, 8]))
    # Bars repeat the same few notes: synthesise each (notes, length) voice once.
    voices: dict[tuple[tuple[int, ...], int, str], F64] = {}
    tones: dict[tuple[int, int], F64] = {}
    while t_bar < seconds:
        degree = g.progression[bar % len(g.progression)]
        root = key + scale[degree % 7]
        triad = [key + 12 + scale[(degree + k) % 7] + 12 * ((degree + k) // 7) for k in (0, 2, 4)]
        if g.chord_timbre == "power":
            triad = [root + 12, root + 19, root + 24]
        fill = (bar % fill_every) == fill_every - 1
        for s in range(16):
            at = t_bar + s * step + (g.swing * step if s % 2 == 1 else 0.0)
            jitter = rng.normal(0, humanise)
            vel = 1.0 if s % 4 == 0 else 0.8
            if g.kick[s] in "xo":
                _place(drums, kick, at + jitter, sr, vel * (1.0 if g.kick[s] == "x" else 0.6))
            sn = g.snare[s]
            if fill and s >= 12 and rng.random() < 0.7:
                sn = "x"
            if sn in "xo":
                _place(drums, snare, at + jitter, sr, 0.8 * (1.0 if sn == "x" else 0.5))
            if g.hat[s] == "x":
                _place(drums, hat, at + jitter, sr, rng.uniform(0.6, 1.0))
            if g.open_hat[s] == "x":
                _place(drums, ohat, at + jitter, sr, 0.8)
            b = g.bass[s]
            if b != ".":
                note = root + {"x": 0, "5": 7, "8": 12}.get(b, 0)
                n_dur = int(step * (1.8 if g.bass_timbre == "sine" else 0.9) * sr)
                key_t = (note, n_dur)
                if key_t not in tones:
                    tone = _tone(_midi(note), n_dur / sr, sr, g.bass_timbre)
                    tb = np.arange(len(tone)) / sr
                    decay = 3.0 if g.bass_timbre == "sine" else 6.0
                    tones[key_t] = tone * np.minimum(1.0, tb / 0.005) * np.exp(-tb * decay)
                _place(bass, tones[key_t], at, sr, 0.5)
            c = g.chord[s]
            if c == "x":
                held = 1
                while s + held < 16 and g.chord[s + held] == "-":
                    held += 1
                dur = held * step + (0.05 if g.chord_timbre == "stab" else 0.3)
                if g.chord_timbre == "stab":
                    dur = min(dur, 0.9 * step * 2)
                key_v = (tuple(triad), int(dur * sr), g.chord_timbre)
                if key_v not in voices:
                    v = _chord_voice(triad, dur, sr, g.chord_timbre)
                    tv = np.arange(len(v)) / sr
                    att = 0.004 if g.chord_timbre in ("stab", "power") else 0.08
                    env = np.minimum(1.0, tv / att) * np.minimum(1.0, (dur - tv) / 0.05).clip(0)
                    if g.chord_timbre == "stab":
                        env *= np.exp(-tv * 8)
                    voices[key_v] = v * env
                _place(chords, voices[key_v], at, sr, 0.35)
        bar += 1
        t_bar += 16 * step
    mix = drums * 0.6 * g.drum_gain + bass * 0.55 + chords * 0.45
    peak = np.max(np.abs(mix)) if n else 0.0
    if peak > 0:
        mix = np.tanh(1.2 * mix / peak) / np.tanh(1.2) * rng.uniform(0.55, 0.85)
    beats = np.arange(first, seconds, spb)
    beats = beats[beats >= 0.0]
    downbeats = np.arange(first, seconds, 4 * spb)
    downbeats = downbeats[downbeats >= 0.0]
    return MusicAudio(mix.astype(np.float32), sr, beats, downbeats, float(bpm), genre)


def under_voice(voice: F32, bed: F32, db: float) -> F32:
    """``voice`` with ``bed`` mixed in ``db`` below it (RMS against RMS; the same length)."""
    rms = float(np.sqrt(np.mean(voice.astype(np.float64) ** 2)) + 1e-9)
    bed_rms = float(np.sqrt(np.mean(bed.astype(np.float64) ** 2)) + 1e-9)
    mixed: F32 = voice + bed * (10 ** (db / 20) * rms / bed_rms)
    return mixed


__all__ = ["GENRES", "Genre", "MusicAudio", "render_music", "under_voice"]
