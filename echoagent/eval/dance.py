"""Is it dancing? A dance detector, and speech that must not be danced to (issue 18, item 6).

`dance_features` of a clip's joint positions: the lower body's mean speed (legs and hips,
cm/s) and how much of the hips' vertical motion is at a dance tempo (the share of the power of the
hips' vertical velocity at 1.1-5.2 Hz: 70-150 beats a minute and its first harmonic, the
knee bounce of the corpus's dance and of people dancing; a sway or a weight shift is
slower).
`is_dancing` thresholds both (`DANCE_MIN_LOWER_CM_S`, `DANCE_MIN_PERIODICITY`), set on
held-out corpus ground truth so that it fires on its music clips and not on its speech.

`speech_variants` makes the audio that confuses a model that learnt "loud and rhythmic
means music": low-pitched slow speech, fast speech, singing-like sustained speech and
speech over quiet background music.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE

F64 = npt.NDArray[np.float64]
F32 = npt.NDArray[np.float32]

DANCE_MIN_LOWER_CM_S = 1.5
DANCE_MIN_PERIODICITY = 0.5
BEAT_HZ = (1.1, 5.2)  # 70-150 beats a minute and their first harmonic
VARIANTS = ("low and slow", "fast", "singing-like", "over quiet music")


@dataclass(frozen=True)
class DanceFeatures:
    lower_cm_s: float
    periodicity: float


def dance_features(pos: npt.ArrayLike) -> DanceFeatures:
    from echoagent.eval.geometry import joint_speeds
    from echoagent.motion.skeleton import JOINT_INDEX, LOWER_BODY_JOINTS

    p = np.asarray(pos, dtype=np.float64)
    lower = [JOINT_INDEX[n] for n in LOWER_BODY_JOINTS]
    speed = 100.0 * float(joint_speeds(p, FPS)[:, lower].mean())
    v = np.diff(p[:, JOINT_INDEX["hips"], 1])
    best = 0.0
    if v.size >= 2 * FPS:
        spec = np.abs(np.fft.rfft((v - v.mean()) * np.hanning(v.size))) ** 2
        hz = np.fft.rfftfreq(v.size, 1.0 / FPS)
        total = float(spec[hz >= 0.2].sum())
        if total > 1e-18:  # the share of the bounce at a dance tempo (70-150 bpm, x2)
            best = float(spec[(hz >= BEAT_HZ[0]) & (hz <= BEAT_HZ[1])].sum()) / total
    return DanceFeatures(speed, best)


def is_dancing(pos: npt.ArrayLike) -> bool:
    f = dance_features(pos)
    return f.lower_cm_s >= DANCE_MIN_LOWER_CM_S and f.periodicity >= DANCE_MIN_PERIODICITY


def _fit(x: F32, n: int) -> F32:
    out = np.zeros(n, dtype=np.float32)
    out[: min(n, x.size)] = x[:n]
    return out


def speech_variants(seconds: float, seed: int) -> dict[str, F32]:
    """The four confusing kinds of speech, each ``seconds`` long at 24 kHz."""
    from echoagent.audio.music import GENRES, render_music, under_voice
    from echoagent.audio.resample import resample
    from echoagent.audio.speech import synthesize_babble

    n = int(round(seconds * SAMPLE_RATE))
    rng = np.random.default_rng(np.random.SeedSequence([seed, 0xDA7CE]))
    base = synthesize_babble(seconds * 1.3 + 1.0, seed=seed).audio
    # played at 0.8x speed: a fifth lower and slower (resampled up, heard at the same rate)
    low = resample(base, SAMPLE_RATE, int(SAMPLE_RATE / 0.8))
    fast = synthesize_babble(seconds, seed=seed + 1, rate=1.7).audio
    sung = synthesize_babble(seconds, seed=seed + 2, rate=0.5).audio
    genre = str(rng.choice(sorted(GENRES)))
    bed = render_music(genre, float(rng.uniform(90, 130)), seconds, seed=seed + 3).audio
    speech = synthesize_babble(seconds, seed=seed + 4).audio
    over = under_voice(speech, bed, -20.0)
    return {name: np.clip(_fit(np.asarray(a, dtype=np.float32), n), -1.0, 1.0)
            for name, a in zip(VARIANTS, (low, fast, sung, over), strict=True)}


def confusion_rows(generate: Callable[[list[F32]], list[F64]], music: list[F64],
                   speech: list[F64], seconds: float, seeds: int) -> dict[str, float]:
    """The share of clips the detector calls dancing: the model's held-out music and
    speech clips (``music``, ``speech``: joint positions) and, generated here with
    ``generate`` (audio -> joint positions), ``seeds`` clips of each speech variant."""
    out = {"music": float(np.mean([is_dancing(p) for p in music])) if music else float("nan"),
           "speech": float(np.mean([is_dancing(p) for p in speech])) if speech else float("nan")}
    by_variant: dict[str, list[F32]] = {v: [] for v in VARIANTS}
    for k in range(seeds):
        for name, audio in speech_variants(seconds, 7_600_000 + 10 * k).items():
            by_variant[name].append(audio)
    names = [n for n in VARIANTS for _ in by_variant[n]]
    made = generate([a for n in VARIANTS for a in by_variant[n]])
    for name in VARIANTS:
        hits = [is_dancing(p) for n, p in zip(names, made, strict=True) if n == name]
        out[f"speech, {name}"] = float(np.mean(hits))
    return out
