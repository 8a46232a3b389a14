"""Procedural speech: seeded, speech-like babble, and real words through espeak-ng.

The babble is a small formant synthesiser. A pitch contour (phrase declination, accents
on stressed syllables, a little jitter) drives a train of glottal pulses; each pulse
excites three or four formant resonances whose frequencies follow the vowel targets of
the current syllable (overlap-added damped sinusoids, the FOF method, so the whole thing
is vectorised numpy with no per-sample loop). Consonants are bursts and bands of noise,
nasals a murmur. Syllables come at ~4-6 per second in words and phrases, with pauses.

`speak(text)` uses espeak-ng (a subprocess) when it is installed and finds syllable
nuclei from the loudness envelope; without it, it falls back to babble shaped by the
text (one syllable per vowel group, pauses at punctuation).
"""

from __future__ import annotations

import io
import re
import shutil
import subprocess
import wave
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE

F32 = npt.NDArray[np.float32]
F64 = npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class SpeechAudio:
    """Speech audio and its timing (seconds from the start of `audio`).

    syllable_times: onset of each syllable's vowel (the acoustic beat of the syllable)
    stressed:       one bool per syllable
    word_starts / word_ends: word boundaries
    pauses:         (start, end) of silent stretches between phrases
    """

    audio: F32
    sample_rate: int
    syllable_times: F64
    stressed: npt.NDArray[np.bool_]
    word_starts: F64
    word_ends: F64
    pauses: list[tuple[float, float]] = field(default_factory=list)
    text: str = ""

    @property
    def duration(self) -> float:
        return len(self.audio) / self.sample_rate


# --- phone inventory ----------------------------------------------------------------------

# Vowel formants (F1, F2, F3) in Hz, adult average; scaled per speaker.
_VOWELS: dict[str, tuple[float, float, float]] = {
    "i": (290, 2250, 2900), "ɪ": (400, 1950, 2600), "e": (450, 2000, 2650),
    "ɛ": (560, 1800, 2550), "æ": (700, 1700, 2500), "a": (780, 1250, 2500),
    "ɑ": (720, 1100, 2450), "ɔ": (580, 900, 2450), "o": (460, 850, 2400),
    "ʊ": (440, 1050, 2300), "u": (320, 900, 2250), "ʌ": (620, 1200, 2500),
    "ə": (500, 1450, 2500),
}
_VOWEL_KEYS = tuple(_VOWELS)
_STRESS_VOWELS = ("a", "æ", "ɛ", "e", "i", "o", "ɑ", "u", "ʌ", "ɔ")
# Consonant classes: (kind, noise band, duration s, level).
_CONSONANTS: dict[str, tuple[str, str, float, float]] = {
    "p": ("plosive", "broad", 0.07, 0.6), "t": ("plosive", "high", 0.07, 0.6),
    "k": ("plosive", "mid", 0.08, 0.6), "b": ("plosive", "broad", 0.05, 0.35),
    "d": ("plosive", "high", 0.05, 0.35), "g": ("plosive", "mid", 0.05, 0.35),
    "s": ("fricative", "high", 0.10, 0.35), "ʃ": ("fricative", "mid", 0.10, 0.4),
    "f": ("fricative", "broad", 0.09, 0.12), "h": ("fricative", "broad", 0.06, 0.15),
    "θ": ("fricative", "broad", 0.08, 0.08), "z": ("fricative", "high", 0.08, 0.22),
    "m": ("nasal", "", 0.07, 0.35), "n": ("nasal", "", 0.06, 0.35),
    "l": ("liquid", "", 0.06, 0.5), "r": ("liquid", "", 0.06, 0.5),
    "w": ("liquid", "", 0.05, 0.5), "j": ("liquid", "", 0.05, 0.5),
}
_ONSETS = tuple(_CONSONANTS)
_ONSET_P = np.array([3, 5, 4, 2, 3, 2, 5, 2, 2, 2, 1, 1, 4, 5, 4, 3, 2, 1], dtype=np.float64)
_ONSET_P /= _ONSET_P.sum()
_CODAS = ("n", "t", "s", "m", "k", "l", "r", "d", "z")
_LIQUID_F = {"l": (350, 1100, 2700), "r": (400, 1200, 1650), "w": (300, 700, 2300),
             "j": (280, 2200, 2950)}


@dataclass
class _Syllable:
    start: float
    onset: str | None
    vowel: str
    coda: str | None
    dur: float
    stressed: bool
    f0_accent: float
    level: float


@dataclass
class _Plan:
    syllables: list[_Syllable]
    words: list[tuple[float, float]]
    pauses: list[tuple[float, float]]
    duration: float


# --- planning -----------------------------------------------------------------------------


def _syllable(rng: np.random.Generator, start: float, stressed: bool, final: bool,
              rate: float) -> _Syllable:
    onset = None if rng.random() < 0.15 else str(rng.choice(_ONSETS, p=_ONSET_P))
    coda = str(rng.choice(_CODAS)) if rng.random() < 0.35 else None
    vowel = str(rng.choice(_STRESS_VOWELS)) if stressed else str(
        rng.choice(("ə", "ɪ", "ə", "i", "ʊ", "ɛ")))
    base = (rng.uniform(0.2, 0.27) if stressed else rng.uniform(0.12, 0.18)) / rate
    if final:
        base *= 1.35
    return _Syllable(start, onset, vowel, coda, base, stressed,
                     rng.uniform(0.12, 0.3) if stressed else 0.0,
                     1.0 if stressed else rng.uniform(0.55, 0.8))


def _plan_babble(seconds: float, rng: np.random.Generator, rate: float) -> _Plan:
    syl: list[_Syllable] = []
    words: list[tuple[float, float]] = []
    pauses: list[tuple[float, float]] = []
    t = rng.uniform(0.08, 0.35)
    if t > 0.05:
        pauses.append((0.0, t))
    end = seconds - 0.15
    while t < end - 0.3:
        n_words = int(rng.integers(2, 9))
        for w in range(n_words):
            n_syl = int(rng.choice([1, 1, 1, 2, 2, 3]))
            stress_at = 0 if n_syl < 3 or rng.random() < 0.6 else 1
            content = n_syl > 1 or rng.random() < 0.45
            w0 = t
            for k in range(n_syl):
                final = (w == n_words - 1) and k == n_syl - 1
                s = _syllable(rng, t, content and k == stress_at, final, rate)
                if t + s.dur > end:
                    break
                syl.append(s)
                t += s.dur
            if t > w0:
                words.append((w0, t))
            if t >= end - 0.2:
                break
            if rng.random() < 0.12:
                t += rng.uniform(0.03, 0.08)  # a tiny hesitation between words
        gap = rng.uniform(0.25, 0.75) if rng.random() < 0.85 else rng.uniform(0.9, 1.6)
        p0 = t
        t += gap
        pauses.append((p0, min(t, seconds)))
    if not pauses or pauses[-1][1] < seconds:
        last = syl[-1].start + syl[-1].dur if syl else 0.0
        pauses.append((last, seconds))
    return _Plan(syl, words, pauses, seconds)


_VOWEL_GROUP = re.compile(r"[aeiouy]+", re.IGNORECASE)


def _plan_text(text: str, rng: np.random.Generator, rate: float) -> _Plan:
    """Babble with the text's rhythm: one syllable per vowel group, phrase breaks at
    punctuation, stress on the first syllable of longer words."""
    tokens = re.findall(r"[\w']+|[.,;:!?]", text)
    syl: list[_Syllable] = []
    words: list[tuple[float, float]] = []
    pauses: list[tuple[float, float]] = []
    t = 0.1
    pauses.append((0.0, t))
    for tok in tokens:
        if tok in ".,;:!?":
            gap = 0.55 if tok in ".!?" else 0.25
            pauses.append((t, t + gap))
            t += gap
            continue
        n = max(1, len(_VOWEL_GROUP.findall(tok)))
        if n > 1 and tok.lower().endswith("e") and not tok.lower().endswith(("ee", "le")):
            n -= 1
        w0 = t
        for k in range(n):
            s = _syllable(rng, t, (k == 0 and (len(tok) > 3 or n > 1)), False, rate)
            syl.append(s)
            t += s.dur
        words.append((w0, t))
    pauses.append((t, t + 0.3))
    return _Plan(syl, words, pauses, t + 0.3)


# --- rendering ----------------------------------------------------------------------------


def _noise_band(rng: np.random.Generator, n: int, band: str) -> F64:
    """n samples of noise coloured for a consonant class (cheap FIR shaping)."""
    w = rng.standard_normal(n + 2, dtype=np.float32).astype(np.float64)
    if band == "high":  # /s/, /t/: second difference, energy up high
        return (w[2:] - 2 * w[1:-1] + w[:-2]) * 0.25
    if band == "mid":  # /sh/, /k/: a peak around sr/4
        return (w[2:] - w[:-2]) * 0.35
    return w[:n] * 0.5


def _render(plan: _Plan, rng: np.random.Generator, sr: int, speaker: dict[str, float]) -> F64:
    n = int(round(plan.duration * sr))
    out = np.zeros(n)
    if not plan.syllables:
        return out
    fscale = speaker["formant_scale"]
    # Per-10ms control tracks: f0, formants, voice level.
    hop = 0.01
    m = int(np.ceil(plan.duration / hop)) + 2
    tc = np.arange(m) * hop
    f0 = np.zeros(m)
    formants = np.tile(np.array(_VOWELS["ə"], dtype=np.float64) * fscale, (m, 1))
    level = np.zeros(m)
    has_target = np.zeros(m, dtype=bool)
    noise_events: list[tuple[float, float, str, float, str]] = []

    # Phrase declination: f0 falls through each phrase, resets after a pause.
    bounds = [0.0] + [p[1] for p in plan.pauses] + [plan.duration + 1]
    base = speaker["f0"]
    for s in plan.syllables:
        onset_dur = 0.0
        if s.onset is not None:
            kind, band, cd, lvl = _CONSONANTS[s.onset]
            onset_dur = min(cd, 0.45 * s.dur)
            if kind in ("plosive", "fricative"):
                noise_events.append((s.start, onset_dur, kind, lvl * s.level, band))
        coda_dur = 0.0
        if s.coda is not None:
            coda_dur = min(_CONSONANTS[s.coda][2] * 0.8, 0.3 * s.dur)
        v0 = s.start + onset_dur
        v1 = s.start + s.dur - coda_dur
        i0, i1 = int(v0 / hop), max(int(v0 / hop) + 1, int(v1 / hop))
        tgt = np.array(_VOWELS[s.vowel]) * fscale
        formants[i0:i1] = tgt
        has_target[i0:i1] = True
        level[i0:i1] = s.level
        # Voiced onsets/codas: a weaker murmur with their own formants.
        for cons, c0, c1 in ((s.onset, s.start, v0), (s.coda, v1, s.start + s.dur)):
            if cons is None:
                continue
            kind = _CONSONANTS[cons][0]
            j0, j1 = int(c0 / hop), max(int(c0 / hop) + 1, int(c1 / hop))
            if kind == "nasal":
                formants[j0:j1] = np.array((260, 1200 if cons == "n" else 1000, 2500)) * fscale
                level[j0:j1] = 0.3 * s.level
                has_target[j0:j1] = True
            elif kind == "liquid":
                formants[j0:j1] = np.array(_LIQUID_F[cons]) * fscale
                level[j0:j1] = 0.55 * s.level
                has_target[j0:j1] = True
            elif cons in ("b", "d", "g", "z"):
                level[j0:j1] = 0.12 * s.level  # voice bar
                has_target[j0:j1] = True
            elif kind == "plosive" and cons is s.coda:
                noise_events.append((c0 + 0.4 * (c1 - c0), 0.6 * (c1 - c0), "plosive",
                                     0.3 * s.level, _CONSONANTS[cons][1]))
            elif kind == "fricative" and cons is s.coda:
                noise_events.append((c0, c1 - c0, "fricative",
                                     _CONSONANTS[cons][3] * s.level, _CONSONANTS[cons][1]))
        # Pitch: the phrase's declination plus an accent on stressed syllables.
        k = int(np.searchsorted(bounds, s.start, side="right")) - 1
        p0, p1 = bounds[k], bounds[k + 1] if k + 1 < len(bounds) else plan.duration
        prog = (s.start - p0) / max(0.5, min(p1, plan.duration) - p0)
        f = base * (1.12 - 0.22 * prog)
        j0, j1 = int(s.start / hop), int((s.start + s.dur) / hop) + 1
        u = np.linspace(0, 1, max(1, j1 - j0))
        accent = s.f0_accent * np.sin(np.pi * np.clip(u * 1.2, 0, 1))
        f0[j0:j1] = f * (1.0 + accent)

    # Smooth the control tracks (coarticulation; ~40 ms) and fill f0 through gaps.
    voiced = level > 0
    if np.any(voiced):
        idx = np.flatnonzero(voiced)
        f0 = np.interp(np.arange(m), idx, f0[idx])
    kern = np.hanning(7)
    kern /= kern.sum()
    for c in range(3):
        col = formants[:, c]
        formants[:, c] = np.convolve(np.pad(col, 3, mode="edge"), kern, mode="valid")
    lev_s = np.convolve(np.pad(level, 2, mode="edge"), np.hanning(5) / np.hanning(5).sum(),
                        mode="valid")
    f0 *= 1.0 + 0.012 * np.convolve(rng.standard_normal(m), np.ones(5) / 5, mode="same")

    # Glottal pulse instants: integrate f0 at the audio rate.
    ts = np.arange(n) / sr
    f0_s = np.interp(ts, tc, f0)
    phase = np.cumsum(f0_s / sr)
    pulses = np.flatnonzero(np.diff(np.floor(phase)) > 0) + 1
    pt = pulses / sr
    amp = np.interp(pt, tc, lev_s)
    keep = amp > 0.02
    pulses, pt, amp = pulses[keep], pt[keep], amp[keep]
    if len(pulses):
        amp = amp * (1.0 + 0.05 * rng.standard_normal(len(amp)))  # shimmer
        fr = np.stack([np.interp(pt, tc, formants[:, c]) for c in range(3)], -1)
        # A fixed fourth formant (speaker-dependent) gives the voice its upper presence.
        fr = np.concatenate([fr, np.full((len(pt), 1), 3500.0 * fscale)], -1)
        out += _fof(pulses, amp, fr, n, sr, speaker["bright"])

    # Consonant noise, generated only where it sounds.
    for t0, dur, kind, lvl, band in noise_events:
        a, b = int(t0 * sr), min(n, int((t0 + dur) * sr))
        if b <= a:
            continue
        u = np.linspace(0.0, 1.0, b - a)
        if kind == "plosive":
            # Closure (silence), a sharp burst, then a short aspiration tail.
            env = np.where(u < 0.35, 0.0, np.exp(-(u - 0.35) * 9.0))
        else:
            env = np.sin(np.pi * u) ** 0.7
        out[a:b] += _noise_band(rng, b - a, band) * env * lvl * 0.5
    return out


def _fof(pulses: npt.NDArray[np.intp], amp: F64, formants: F64, n: int, sr: int,
         bright: float) -> F64:
    """Overlap-add one damped-sinusoid grain per glottal pulse and formant."""
    length = int(0.016 * sr)
    tg = (np.arange(length) / sr).astype(np.float32)
    attack = (0.5 - 0.5 * np.cos(np.pi * np.clip(tg / 0.0015, 0, 1))).astype(np.float32)
    bws = (80.0, 110.0, 170.0, 260.0)
    gains = (1.0, 0.55 * bright, 0.28 * bright, 0.12 * bright)
    grain = np.zeros((len(pulses), length), dtype=np.float32)
    for c in range(4):
        # Each resonance rings until it has decayed by ~40 dB, no longer.
        m = min(length, int(np.ceil(4.6 / (np.pi * bws[c]) * sr)))
        decay = (np.exp(-np.pi * bws[c] * tg[:m]) * attack[:m]).astype(np.float32)
        f = formants[:, c:c + 1].astype(np.float32)
        grain[:, :m] += gains[c] * np.sin((2 * np.pi) * f * tg[None, :m]) * decay[None, :]
    grain *= amp[:, None].astype(np.float32)
    idx = pulses[:, None] + np.arange(length)[None, :]
    ok = idx < n
    return np.bincount(idx[ok], weights=grain[ok], minlength=n)[:n]


def _speaker(rng: np.random.Generator) -> dict[str, float]:
    female = rng.random() < 0.5
    return {
        "f0": rng.uniform(175, 235) if female else rng.uniform(92, 135),
        "formant_scale": rng.uniform(1.08, 1.18) if female else rng.uniform(0.94, 1.04),
        "bright": rng.uniform(0.8, 1.2),
    }


def _finish(x: F64, rng: np.random.Generator, sr: int, peak: float) -> F32:
    # A gentle room: a few early reflections, and very quiet room tone.
    y = x.copy()
    for delay, g in ((0.011, 0.18), (0.023, 0.1), (0.037, 0.06)):
        d = int(delay * sr)
        y[d:] += g * x[:-d]
    m = np.max(np.abs(y)) if len(y) else 0.0
    if m > 0:
        y *= peak / m
    y += rng.standard_normal(len(y), dtype=np.float32) * 10 ** (-62 / 20)
    return np.clip(y, -1.0, 1.0).astype(np.float32)


def _to_audio(plan: _Plan, rng: np.random.Generator, sr: int, text: str) -> SpeechAudio:
    speaker = _speaker(rng)
    x = _render(plan, rng, sr, speaker)
    audio = _finish(x, rng, sr, rng.uniform(0.35, 0.8))
    times = np.array([s.start + (min(_CONSONANTS[s.onset][2], 0.45 * s.dur)
                                 if s.onset else 0.0) for s in plan.syllables])
    return SpeechAudio(
        audio=audio,
        sample_rate=sr,
        syllable_times=times,
        stressed=np.array([s.stressed for s in plan.syllables], dtype=bool),
        word_starts=np.array([w[0] for w in plan.words]),
        word_ends=np.array([w[1] for w in plan.words]),
        pauses=[(float(a), float(b)) for a, b in plan.pauses if b - a > 0.05],
        text=text,
    )


def synthesize_babble(seconds: float, seed: int, sr: int = SAMPLE_RATE,
                      rate: float = 1.0) -> SpeechAudio:
    """`seconds` of seeded speech-like babble (exactly round(seconds * sr) samples).

    `rate` scales the syllable rate (1.0 gives ~4.5 syllables/s while speaking)."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0x5EEC]))
    plan = _plan_babble(seconds, rng, rate)
    return _to_audio(plan, rng, sr, "")


def speak(text: str, seed: int = 0, sr: int = SAMPLE_RATE) -> SpeechAudio:
    """Speech for `text`: espeak-ng when it is on PATH, else babble with the text's rhythm."""
    exe = shutil.which("espeak-ng")
    if exe is not None and text.strip():
        try:
            return _espeak(exe, text, seed, sr)
        except (OSError, subprocess.SubprocessError, wave.Error, ValueError):
            pass  # fall back to babble: speech of the right rhythm beats no speech
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0x7E47]))
    return _to_audio(_plan_text(text, rng, 1.0), rng, sr, text)


def _espeak(exe: str, text: str, seed: int, sr: int) -> SpeechAudio:
    from echoagent.audio.resample import resample

    rng = np.random.default_rng(seed)
    voice = str(rng.choice(["en-us", "en-us+m3", "en-us+f3", "en-gb", "en-us+f4"]))
    proc = subprocess.run(
        [exe, "-v", voice, "-s", str(int(rng.integers(150, 185))),
         "-p", str(int(rng.integers(35, 65))), "--stdout", text],
        capture_output=True, timeout=30, check=True,
    )
    with wave.open(io.BytesIO(proc.stdout), "rb") as w:
        rate = w.getframerate()
        raw = w.readframes(w.getnframes())
        width = w.getsampwidth()
    if width != 2:
        raise ValueError(f"unexpected espeak-ng sample width {width}")
    x = np.frombuffer(raw, dtype="<i2").astype(np.float32) / 32768.0
    audio = resample(x, rate, sr) if rate != sr else x
    peak = float(np.max(np.abs(audio))) if len(audio) else 0.0
    if peak > 0:
        audio = (audio * (0.7 / peak)).astype(np.float32)
    times, stressed, pauses = analyse_syllables(audio, sr)
    words = re.findall(r"[\w']+", text)
    starts, ends = _spread_words(words, times, pauses, len(audio) / sr)
    return SpeechAudio(audio, sr, times, stressed, starts, ends, pauses, text)


def analyse_syllables(audio: F32, sr: int) -> tuple[F64, npt.NDArray[np.bool_], list[tuple[float, float]]]:
    """Syllable nuclei of real speech from its loudness envelope: the rising edge before
    each envelope peak (peaks >= 120 ms apart); the loudest ~40 % are called stressed."""
    hop = sr // 100
    n = len(audio) // hop
    if n < 3:
        return np.zeros(0), np.zeros(0, dtype=bool), []
    frames = audio[: n * hop].reshape(n, hop).astype(np.float64)
    env = np.sqrt(np.mean(frames**2, axis=1))
    k = np.hanning(7)
    env = np.convolve(env, k / k.sum(), mode="same")
    thr = 0.12 * np.max(env)
    peaks = [i for i in range(1, n - 1) if env[i] > thr and env[i] >= env[i - 1] and env[i] > env[i + 1]]
    kept: list[int] = []
    for p in peaks:
        if kept and p - kept[-1] < 12:
            if env[p] > env[kept[-1]]:
                kept[-1] = p
            continue
        kept.append(p)
    onsets = []
    for p in kept:
        j = p
        while j > 0 and env[j - 1] > 0.5 * env[p] and p - j < 10:
            j -= 1
        onsets.append(j)
    times = np.array(onsets, dtype=np.float64) / 100.0
    levels = env[kept] if kept else np.zeros(0)
    stressed = levels >= np.quantile(levels, 0.6) if len(levels) else np.zeros(0, dtype=bool)
    silent = env < 0.05 * np.max(env)
    pauses: list[tuple[float, float]] = []
    i = 0
    while i < n:
        if silent[i]:
            j = i
            while j < n and silent[j]:
                j += 1
            if j - i >= 15:
                pauses.append((i / 100.0, j / 100.0))
            i = j
        else:
            i += 1
    return times, np.asarray(stressed, dtype=bool), pauses


def _spread_words(words: list[str], times: F64, pauses: list[tuple[float, float]],
                  dur: float) -> tuple[F64, F64]:
    """Approximate word boundaries: deal the detected syllables out to the words by their
    vowel-group counts (espeak-ng gives no word timings on stdout)."""
    if not words or len(times) == 0:
        return np.zeros(0), np.zeros(0)
    counts = np.array([max(1, len(_VOWEL_GROUP.findall(w))) for w in words], dtype=np.float64)
    cum = np.concatenate([[0.0], np.cumsum(counts)]) / counts.sum() * len(times)
    idx = np.minimum(np.floor(cum).astype(int), len(times))
    ends_t = np.append(times, dur)
    starts = ends_t[np.minimum(idx[:-1], len(times) - 1)]
    ends = ends_t[np.maximum(idx[1:], idx[:-1] + 1).clip(max=len(times))]
    return starts, ends


# A small vocabulary for seeded sentences (function words, then content words).
_FUNCTION = ("the", "a", "and", "to", "of", "in", "it", "is", "that", "you", "we", "they",
             "this", "for", "on", "with", "but", "so", "not", "was", "are", "can", "be",
             "have", "just", "what", "if", "or", "my", "your", "there", "about", "then")
_CONTENT = ("really", "think", "know", "people", "time", "little", "great", "morning",
            "music", "weather", "problem", "answer", "question", "yesterday", "tomorrow",
            "wonderful", "probably", "actually", "remember", "together", "beautiful",
            "computer", "garden", "window", "coffee", "friends", "journey", "story",
            "important", "simple", "different", "moment", "evening", "city", "river",
            "mountain", "happy", "quickly", "maybe", "absolutely", "interesting", "light",
            "voice", "dinner", "travel", "family", "picture", "summer", "winter", "idea",
            "perfect", "nothing", "everything", "somebody", "world", "language", "party",
            "doctor", "library", "animal", "ocean", "planet", "minute", "number", "reason",
            "start", "finish", "open", "listen", "explain", "imagine", "believe", "understand")


def random_sentences(rng: np.random.Generator, n_words: int) -> str:
    """Seeded English-like sentences of about `n_words` words (for espeak-ng)."""
    out: list[str] = []
    count = 0
    while count < n_words:
        n = int(rng.integers(4, 12))
        words = [str(rng.choice(_CONTENT if rng.random() < 0.45 else _FUNCTION))
                 for _ in range(n)]
        if rng.random() < 0.3 and n > 6:
            words[n // 2] += ","
        words[0] = words[0].capitalize()
        out.append(" ".join(words) + str(rng.choice([".", ".", ".", "?", "!"])))
        count += n
    return " ".join(out)


def espeak_available() -> bool:
    return shutil.which("espeak-ng") is not None


def synthesize_speech(seconds: float, seed: int, sr: int = SAMPLE_RATE,
                      engine: str = "babble") -> SpeechAudio:
    """Exactly `seconds` of seeded speech: ``engine="babble"`` (`synthesize_babble`) or
    ``"espeak"`` (random sentences through espeak-ng, cut at a pause and padded with
    silence to the length; falls back to babble when espeak-ng is missing)."""
    if engine == "babble" or not espeak_available():
        return synthesize_babble(seconds, seed, sr)
    if engine != "espeak":
        raise ValueError(f"unknown speech engine {engine!r}; use 'babble' or 'espeak'")
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xE5E]))
    n = int(round(seconds * sr))
    lead = min(float(rng.uniform(0.1, 0.5)), 0.2 * seconds)
    text = random_sentences(rng, int(seconds * 2.9) + 4)
    spoken = speak(text, seed=seed, sr=sr)
    if spoken.sample_rate != sr or not spoken.text:
        return synthesize_babble(seconds, seed, sr)
    start = int(lead * sr)
    room = n - start
    audio = spoken.audio
    cut = len(audio)
    if cut > room:
        # Cut inside the last pause that fits, else hard at the end with a short fade.
        ends = [int(0.5 * (a + b) * sr) for a, b in spoken.pauses if 0.5 * (a + b) * sr <= room]
        cut = max(ends) if ends and max(ends) > 0.5 * room else room
    piece = audio[:cut].astype(np.float32).copy()
    fade = min(len(piece), int(0.02 * sr))
    if fade:
        piece[-fade:] *= np.linspace(1.0, 0.0, fade, dtype=np.float32)
    out = np.zeros(n, dtype=np.float32)
    out[start:start + len(piece)] = piece
    out += (rng.standard_normal(n) * 10 ** (-62 / 20)).astype(np.float32)
    end_t = cut / sr
    keep = spoken.syllable_times < end_t - 0.05
    pauses = [(0.0, lead)] + [(a + lead, min(b, end_t) + lead) for a, b in spoken.pauses
                              if a < end_t] + [(lead + end_t, seconds)]
    w_keep = spoken.word_starts < end_t
    return SpeechAudio(
        audio=np.clip(out, -1.0, 1.0),
        sample_rate=sr,
        syllable_times=spoken.syllable_times[keep] + lead,
        stressed=spoken.stressed[keep],
        word_starts=spoken.word_starts[w_keep] + lead,
        word_ends=np.minimum(spoken.word_ends[w_keep], end_t) + lead,
        pauses=[(float(a), float(b)) for a, b in pauses if b - a > 0.05],
        text=text,
    )


__all__ = [
    "SpeechAudio",
    "analyse_syllables",
    "espeak_available",
    "random_sentences",
    "speak",
    "synthesize_babble",
    "synthesize_speech",
]
