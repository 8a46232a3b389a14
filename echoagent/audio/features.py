"""Audio features (numpy only): log-mel spectra, onset strength, onsets and beats.

The onset envelope and beat tracker follow the design librosa uses (and the paper's BA_D
and BA_G metrics rely on): a mel spectral-flux onset envelope, a tempo estimate from its
autocorrelation under a log-normal prior around 120 BPM, and the dynamic-programming beat
tracker of Ellis (2007), which trades onset strength against regular spacing. It is an
independent implementation; numbers agree with librosa's closely but not to the bit.

Frame ``t`` of every feature here is centred on sample ``t * hop`` (the signal is
zero-padded by ``n_fft // 2`` at both ends), so ``time = t * hop / sr``.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE

FloatArray = npt.NDArray[np.float32]
F64 = npt.NDArray[np.float64]

ONSET_HOP = 240  # 10 ms at 24 kHz: the onset envelope runs at 100 frames/s
ONSET_N_FFT = 1024


# --- spectra ----------------------------------------------------------------------------


def _as_mono(x: npt.ArrayLike) -> F64:
    a = np.asarray(x, dtype=np.float64)
    if a.ndim != 1:
        raise ValueError(f"expected mono (1-D) audio, got shape {a.shape}")
    return a


def power_spectrogram(x: npt.ArrayLike, n_fft: int = 1024, hop: int = 320) -> F64:
    """|STFT|^2 with a periodic Hann window, centred frames: (1 + len // hop, n_fft // 2 + 1)."""
    a = _as_mono(x)
    pad = n_fft // 2
    padded = np.pad(a, (pad, pad + n_fft))  # extra tail so the last frame is complete
    n_frames = 1 + a.size // hop
    idx = np.arange(n_frames)[:, None] * hop + np.arange(n_fft)[None, :]
    window = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(n_fft) / n_fft)
    spec = np.fft.rfft(padded[idx] * window, axis=1)
    return spec.real**2 + spec.imag**2


def hz_to_mel(f: npt.ArrayLike) -> F64:
    """Slaney's mel scale (librosa's default): linear below 1 kHz, logarithmic above."""
    f = np.asarray(f, dtype=np.float64)
    lin = f / (200.0 / 3.0)
    log = 15.0 + np.log(np.maximum(f, 1e-10) / 1000.0) / (math.log(6.4) / 27.0)
    return np.where(f >= 1000.0, log, lin)


def mel_to_hz(m: npt.ArrayLike) -> F64:
    m = np.asarray(m, dtype=np.float64)
    lin = m * (200.0 / 3.0)
    log = 1000.0 * np.exp((m - 15.0) * (math.log(6.4) / 27.0))
    return np.where(m >= 15.0, log, lin)


@lru_cache(maxsize=16)
def mel_filterbank(
    sr: int, n_fft: int, n_mels: int, fmin: float = 0.0, fmax: float | None = None
) -> F64:
    """Triangular mel filters with Slaney area normalisation: (n_mels, n_fft // 2 + 1)."""
    fmax = sr / 2 if fmax is None else fmax
    freqs = np.arange(n_fft // 2 + 1) * sr / n_fft
    edges = mel_to_hz(np.linspace(hz_to_mel(fmin), hz_to_mel(fmax), n_mels + 2))
    lower = (freqs[None, :] - edges[:-2, None]) / (edges[1:-1] - edges[:-2])[:, None]
    upper = (edges[2:, None] - freqs[None, :]) / (edges[2:] - edges[1:-1])[:, None]
    fb = np.maximum(0.0, np.minimum(lower, upper))
    fb *= (2.0 / (edges[2:] - edges[:-2]))[:, None]  # equal area per filter
    fb.setflags(write=False)
    return fb


def mel_spectrogram(
    x: npt.ArrayLike, sr: int = SAMPLE_RATE, n_fft: int = 1024, hop: int = 320, n_mels: int = 64
) -> F64:
    """Mel power spectrogram: (frames, n_mels)."""
    return power_spectrogram(x, n_fft, hop) @ mel_filterbank(sr, n_fft, n_mels).T


def log_mel(
    x: npt.ArrayLike,
    sr: int = SAMPLE_RATE,
    n_fft: int = 1024,
    hop: int = 320,
    n_mels: int = 64,
    floor: float = 1e-6,
) -> FloatArray:
    """``log(mel_power + floor)`` as float32 (frames, n_mels); 320 hop = 75 frames/s at 24 kHz."""
    return np.log(mel_spectrogram(x, sr, n_fft, hop, n_mels) + floor).astype(np.float32)


def frame_times(n_frames: int, sr: int, hop: int) -> F64:
    return np.arange(n_frames) * hop / sr


# --- onsets -----------------------------------------------------------------------------


def onset_strength(
    x: npt.ArrayLike,
    sr: int = SAMPLE_RATE,
    hop: int = ONSET_HOP,
    n_fft: int = ONSET_N_FFT,
    n_mels: int = 64,
    top_db: float = 80.0,
) -> F64:
    """Spectral-flux onset envelope: mean over mel bands of the positive rise in dB.

    One value per frame (``1 + len(x) // hop``), frame ``t`` at ``t * hop / sr`` seconds.
    The envelope is delayed by ``n_fft // (2 * hop)`` frames because a centred window
    already "sees" an onset half a window before it happens.
    """
    mel = mel_spectrogram(x, sr, n_fft, hop, n_mels)
    db = 10.0 * np.log10(np.maximum(mel, 1e-10))
    db = np.maximum(db, db.max(initial=-100.0) - top_db)
    flux = np.maximum(0.0, np.diff(db, axis=0)).mean(axis=1)  # frame t-1 -> t
    shift = 1 + n_fft // (2 * hop)
    env = np.zeros(mel.shape[0])
    if mel.shape[0] > shift:
        env[shift:] = flux[: mel.shape[0] - shift]
    return env


def _window_frames(seconds: float, frame_rate: float) -> int:
    return max(0, int(round(seconds * frame_rate)))


def peak_pick(
    env: npt.ArrayLike,
    pre_max: int,
    post_max: int,
    pre_avg: int,
    post_avg: int,
    delta: float,
    wait: int,
) -> npt.NDArray[np.int64]:
    """Indices ``n`` where ``env[n]`` is the maximum of ``env[n - pre_max : n + post_max]``,
    exceeds the mean of ``env[n - pre_avg : n + post_avg]`` by `delta`, and comes more than
    `wait` frames after the previous peak."""
    e = np.asarray(env, dtype=np.float64)
    n = e.size
    peaks: list[int] = []
    last = -(10**9)
    # running sums for the moving average
    csum = np.concatenate([[0.0], np.cumsum(e)])
    for i in range(n):
        lo, hi = max(0, i - pre_max), min(n, i + post_max)
        if e[i] < e[lo:hi].max():
            continue
        alo, ahi = max(0, i - pre_avg), min(n, i + post_avg)
        if e[i] < (csum[ahi] - csum[alo]) / (ahi - alo) + delta:
            continue
        if i - last <= wait:
            continue
        peaks.append(i)
        last = i
    return np.asarray(peaks, dtype=np.int64)


def onsets_from_envelope(
    env: npt.ArrayLike, frame_rate: float, delta: float = 0.07, wait_s: float = 0.03
) -> npt.NDArray[np.int64]:
    """Onset frames of an onset envelope (normalised to [0, 1] first)."""
    e = np.asarray(env, dtype=np.float64)
    if e.size == 0 or e.max() - e.min() <= 1e-12:
        return np.zeros(0, dtype=np.int64)
    e = (e - e.min()) / (e.max() - e.min())
    return peak_pick(
        e,
        pre_max=_window_frames(0.03, frame_rate),
        post_max=1,
        pre_avg=_window_frames(0.10, frame_rate),
        post_avg=_window_frames(0.10, frame_rate) + 1,
        delta=delta,
        wait=_window_frames(wait_s, frame_rate),
    )


def detect_onsets(
    x: npt.ArrayLike, sr: int = SAMPLE_RATE, hop: int = ONSET_HOP, delta: float = 0.07
) -> F64:
    """Onset times (seconds) of `x`."""
    env = onset_strength(x, sr, hop)
    return onsets_from_envelope(env, sr / hop, delta=delta).astype(np.float64) * hop / sr


# --- tempo and beats --------------------------------------------------------------------


def estimate_tempo(
    env: npt.ArrayLike,
    frame_rate: float,
    start_bpm: float = 120.0,
    std_octaves: float = 1.0,
    min_bpm: float = 30.0,
    max_bpm: float = 320.0,
    window_s: float = 8.0,
) -> float:
    """Tempo (BPM) of an onset envelope: the autocorrelation peak (averaged over windows of
    `window_s`) weighted by a log-normal prior centred on `start_bpm`."""
    e = np.asarray(env, dtype=np.float64)
    # a little smoothing so a period that is not a whole number of frames still gives one
    # autocorrelation peak rather than two half-height ones (which favours the octave below)
    e = np.convolve(e, np.hanning(7)[1:-1] / np.hanning(7)[1:-1].sum(), mode="same")
    win = min(e.size, max(4, int(round(window_s * frame_rate))))
    if e.size < 4 or not np.any(e > 0):
        return 0.0
    hop = max(1, win // 4)
    acs = []
    for start in range(0, max(1, e.size - win + 1), hop):
        seg = e[start : start + win]
        seg = (seg - seg.mean()) * np.hanning(seg.size)
        spec = np.fft.rfft(seg, 2 * seg.size)
        acs.append(np.fft.irfft(np.abs(spec) ** 2)[: seg.size])
    ac = np.mean(acs, axis=0)
    if ac[0] <= 0:
        return 0.0
    ac = ac / ac[0]
    lags = np.arange(ac.size, dtype=np.float64)
    with np.errstate(divide="ignore"):
        bpm = 60.0 * frame_rate / lags
    valid = (bpm >= min_bpm) & (bpm <= max_bpm)
    if not valid.any():
        return 0.0
    prior = np.exp(-0.5 * (np.log2(np.where(valid, bpm, 1.0) / start_bpm) / std_octaves) ** 2)
    score = np.where(valid, np.maximum(ac, 0.0) * prior, -np.inf)
    k = int(np.argmax(score))
    lag = float(k)
    if 0 < k < ac.size - 1:  # sub-frame refinement on the raw autocorrelation
        a, b, c = ac[k - 1], ac[k], ac[k + 1]
        denom = a - 2 * b + c
        if denom < 0:
            lag = k + 0.5 * (a - c) / denom
    return 60.0 * frame_rate / lag


def beats_from_envelope(
    env: npt.ArrayLike,
    frame_rate: float,
    tempo: float | None = None,
    tightness: float = 100.0,
    trim: bool = True,
) -> tuple[float, npt.NDArray[np.int64]]:
    """(tempo_bpm, beat frames) by Ellis-style dynamic programming over an onset envelope.

    Each frame's cumulative score is its (smoothed, normalised) onset strength plus the
    best predecessor's score, penalised by ``tightness * log(gap / period)^2``; the best
    chain ending near the end is traced back.
    """
    e = np.asarray(env, dtype=np.float64)
    if tempo is None:
        tempo = estimate_tempo(e, frame_rate)
    if tempo <= 0 or e.size < 3 or not np.any(e > 0):
        return 0.0, np.zeros(0, dtype=np.int64)
    period = 60.0 * frame_rate / tempo
    std = e.std(ddof=1) if e.size > 1 else 1.0
    norm = e / std if std > 0 else e
    k = np.arange(-round(period), round(period) + 1, dtype=np.float64)
    kernel = np.exp(-0.5 * (k * 32.0 / period) ** 2)
    local = np.convolve(norm, kernel, mode="same")

    n = local.size
    lo_gap = max(1, int(round(period / 2)))
    hi_gap = max(lo_gap + 1, int(round(2 * period)))
    gaps = np.arange(lo_gap, hi_gap + 1)
    txcost = -tightness * np.log(gaps / period) ** 2
    cum = np.zeros(n)
    back = np.full(n, -1, dtype=np.int64)
    threshold = 0.01 * local.max()
    started = False
    for t in range(n):
        prev = t - gaps
        ok = prev >= 0
        best_score, best_prev = 0.0, -1
        if ok.any():
            cand = cum[prev[ok]] + txcost[ok]
            j = int(np.argmax(cand))
            best_score, best_prev = float(cand[j]), int(prev[ok][j])
        # a chain may also start fresh here (no predecessor) when every predecessor would
        # cost more than it brings; before the first real onset there is nothing to chain to
        if best_score <= 0.0 or (not started and local[t] < threshold):
            cum[t] = local[t]
            back[t] = -1
        else:
            cum[t] = local[t] + best_score
            back[t] = best_prev
        started = started or local[t] >= threshold

    # the chain ends at the last local maximum of the cumulative score that is high enough
    interior = np.flatnonzero((cum[1:-1] > cum[:-2]) & (cum[1:-1] >= cum[2:])) + 1
    if interior.size == 0:
        return float(tempo), np.zeros(0, dtype=np.int64)
    med = np.median(cum[interior])
    end = int(interior[cum[interior] >= 0.5 * med][-1])
    beats = [end]
    while back[beats[-1]] >= 0:
        beats.append(int(back[beats[-1]]))
    out = np.asarray(beats[::-1], dtype=np.int64)

    if trim and out.size:
        # drop weak beats at either end (silence before/after the music)
        smooth = np.convolve(local[out], np.hanning(5), mode="same")
        thresh = 0.5 * np.sqrt(np.mean(smooth**2))
        strong = np.flatnonzero(local[out] >= thresh)
        out = out[strong[0] : strong[-1] + 1] if strong.size else out[:0]
    return float(tempo), out


def track_beats(
    x: npt.ArrayLike,
    sr: int = SAMPLE_RATE,
    hop: int = ONSET_HOP,
    start_bpm: float = 120.0,
    tightness: float = 100.0,
) -> tuple[float, F64]:
    """(tempo in BPM, beat times in seconds) of `x`."""
    env = onset_strength(x, sr, hop)
    frame_rate = sr / hop
    tempo = estimate_tempo(env, frame_rate, start_bpm=start_bpm)
    tempo, frames = beats_from_envelope(env, frame_rate, tempo=tempo, tightness=tightness)
    return tempo, frames.astype(np.float64) * hop / sr


__all__ = [
    "ONSET_HOP",
    "beats_from_envelope",
    "detect_onsets",
    "estimate_tempo",
    "frame_times",
    "hz_to_mel",
    "log_mel",
    "mel_filterbank",
    "mel_spectrogram",
    "mel_to_hz",
    "onset_strength",
    "onsets_from_envelope",
    "peak_pick",
    "power_spectrogram",
    "track_beats",
]
