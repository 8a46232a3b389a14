"""Band-limited resampling between the rates voice agents use (numpy only).

A polyphase windowed-sinc (Kaiser) interpolator for exact rational ratios ``L/M``
(``dst/src`` reduced by their gcd). Output sample ``n`` is the band-limited value of the
input at time ``n * M / L`` input samples, so offline output is not delayed at all; the
filter passes up to 90 % of the lower Nyquist rate (ripple < 1e-3 dB) and stops from 100 %
of it (about 80 dB down), which keeps tones above the new Nyquist out when downsampling.

`StreamingResampler` computes exactly the same samples as `resample` for the concatenated
input (chunk sizes do not matter); it has to wait for half a kernel of input look-ahead
before it can emit an output sample, so that is its latency
(`StreamingResampler.delay_input_samples`: 51 input samples from 16 kHz, 93 from 44.1 kHz).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import numpy.typing as npt
from numpy.lib.stride_tricks import sliding_window_view

FloatArray = npt.NDArray[np.float32]

_STOPBAND_DB = 80.0
_PASS_EDGE = 0.90  # fraction of the lower Nyquist rate that passes untouched
_STOP_EDGE = 1.00  # ... and where the stopband starts


class _Filter:
    """Polyphase taps for one reduced ratio ``up/down``."""

    def __init__(self, up: int, down: int) -> None:
        self.up, self.down = up, down
        scale = min(1.0, up / down)  # lower Nyquist, as a fraction of the input Nyquist
        cutoff = 0.5 * (_PASS_EDGE + _STOP_EDGE) * scale  # fraction of input Nyquist
        transition = (_STOP_EDGE - _PASS_EDGE) * scale * math.pi  # rad / input sample
        beta = 0.1102 * (_STOPBAND_DB - 8.7)
        n_taps = (_STOPBAND_DB - 7.95) / (2.285 * transition)
        half = math.ceil(n_taps / 2)  # half-width of the kernel, in input samples
        self.half = half
        # taps of phase p apply to input samples base(n) + k, k in [-half + 1, half]
        k = np.arange(-half + 1, half + 1, dtype=np.float64)
        # output n = q * up + p lies (p * down mod up) / up of a sample past its base input
        frac = ((np.arange(up) * down) % up).astype(np.float64)[:, None] / up
        t = k[None, :] - frac  # (up, 2 * half) distance in input samples
        window = np.i0(beta * np.sqrt(np.clip(1.0 - (t / half) ** 2, 0.0, None)))
        taps = cutoff * np.sinc(cutoff * t) * window / np.i0(beta)
        taps /= taps.sum(axis=1, keepdims=True)  # exact unity gain at DC for every phase
        self.taps: npt.NDArray[np.float32] = taps.astype(np.float32)
        self.width = 2 * half
        # first input sample of output n = q * up + p is q * down + offset[p]
        self.offset = (np.arange(up) * down) // up - half + 1

    def first_input(self, n: int) -> int:
        return (n * self.down) // self.up - self.half + 1

    def compute(self, buf: FloatArray, buf_start: int, n0: int, n1: int) -> FloatArray:
        """Outputs ``n0 .. n1 - 1`` from `buf`, whose element 0 is input sample
        ``buf_start``; `buf` must cover every input those outputs need."""
        out = np.zeros(max(0, n1 - n0), dtype=np.float32)
        if n1 <= n0:
            return out
        up, down = self.up, self.down
        block = max(8192, 64 * up)
        if out.size > block:
            # bound the temporary (outputs x taps) copies the strided products make
            for b0 in range(n0, n1, block):
                b1 = min(n1, b0 + block)
                out[b0 - n0 : b1 - n0] = self.compute(buf, buf_start, b0, b1)
            return out
        if out.size < 8 * up:
            # few outputs per phase (streaming chunks with a big `up`, e.g. 22.05 kHz ->
            # 24 kHz has 160 phases): one gather beats a Python loop over the phases
            n = np.arange(n0, n1)
            starts = (n * down) // up - self.half + 1 - buf_start
            rows = buf[starts[:, None] + np.arange(self.width)[None, :]]
            return np.einsum("ij,ij->i", rows, self.taps[n % up]).astype(np.float32)
        windows = sliding_window_view(buf, self.width)  # (len - width + 1, width), no copy
        for p in range(up):
            # outputs with n % up == p in [n0, n1)
            first = n0 + ((p - n0) % up)
            if first >= n1:
                continue
            count = (n1 - 1 - first) // up + 1
            q0 = first // up
            start = q0 * down + int(self.offset[p]) - buf_start
            rows = windows[start : start + (count - 1) * down + 1 : down]
            out[first - n0 :: up] = rows @ self.taps[p]
        return out


@lru_cache(maxsize=32)
def _filter(src_rate: int, dst_rate: int) -> _Filter:
    g = math.gcd(src_rate, dst_rate)
    return _Filter(dst_rate // g, src_rate // g)


def output_length(n_in: int, src_rate: int, dst_rate: int) -> int:
    """Samples `resample` returns for `n_in` input samples: ``ceil(n_in * dst / src)``."""
    g = math.gcd(src_rate, dst_rate)
    up, down = dst_rate // g, src_rate // g
    return -((-n_in * up) // down)


def _check_rates(src_rate: int, dst_rate: int) -> None:
    if int(src_rate) != src_rate or int(dst_rate) != dst_rate or src_rate <= 0 or dst_rate <= 0:
        raise ValueError(f"sample rates must be positive integers, got {src_rate} -> {dst_rate}")


def resample(x: npt.ArrayLike, src_rate: int, dst_rate: int) -> FloatArray:
    """Resample mono audio from `src_rate` to `dst_rate` (any positive integer rates).

    Returns ``ceil(len(x) * dst / src)`` float32 samples; sample ``n`` sits at input time
    ``n * src / dst`` (no delay). The signal is taken as zero outside ``x``.
    """
    _check_rates(src_rate, dst_rate)
    a = np.asarray(x, dtype=np.float32)
    if a.ndim != 1:
        raise ValueError(f"resample expects mono (1-D) audio, got shape {a.shape}")
    if src_rate == dst_rate:
        return a.copy()
    f = _filter(int(src_rate), int(dst_rate))
    n_out = output_length(a.size, src_rate, dst_rate)
    if n_out == 0:
        return np.zeros(0, dtype=np.float32)
    lo = f.first_input(0)
    hi = f.first_input(n_out - 1) + f.width  # one past the last input needed
    buf = np.zeros(max(hi - lo, a.size - lo), dtype=np.float32)
    buf[-lo : -lo + a.size] = a
    return f.compute(buf, lo, 0, n_out)


class StreamingResampler:
    """Resample a stream chunk by chunk; ``push(...)`` outputs followed by ``flush()``
    concatenate to exactly ``resample(whole_input, src_rate, dst_rate)`` (float rounding
    aside). Output lags input by `delay_input_samples` samples of look-ahead."""

    def __init__(self, src_rate: int, dst_rate: int) -> None:
        _check_rates(src_rate, dst_rate)
        self.src_rate, self.dst_rate = int(src_rate), int(dst_rate)
        self._passthrough = self.src_rate == self.dst_rate
        self._filter = None if self._passthrough else _filter(self.src_rate, self.dst_rate)
        self.reset()

    @property
    def delay_input_samples(self) -> int:
        """Look-ahead (input samples) the filter needs before an output can be emitted."""
        return 0 if self._filter is None else self._filter.half

    @property
    def delay_seconds(self) -> float:
        return self.delay_input_samples / self.src_rate

    def reset(self) -> None:
        self._n_in = 0  # input samples pushed so far
        self._n_out = 0  # output samples emitted so far
        if self._filter is not None:
            start = self._filter.first_input(0)  # negative: the zeros before the signal
            self._buf_start = start
            self._buf = np.zeros(-start, dtype=np.float32)

    def _emit(self, n_end: int) -> FloatArray:
        f = self._filter
        assert f is not None
        out = f.compute(self._buf, self._buf_start, self._n_out, n_end)
        self._n_out = max(self._n_out, n_end)
        # keep only the input the next output still needs
        keep_from = f.first_input(self._n_out) - self._buf_start
        if keep_from > 0:
            self._buf = self._buf[keep_from:].copy()
            self._buf_start += keep_from
        return out

    def push(self, x: npt.ArrayLike) -> FloatArray:
        a = np.asarray(x, dtype=np.float32).reshape(-1)
        if self._filter is None:
            self._n_in += a.size
            return a.copy()
        f = self._filter
        self._buf = np.concatenate([self._buf, a])
        self._n_in += a.size
        # output n can be computed once input first_input(n) + width - 1 exists
        last_input = self._n_in - 1
        # largest n with floor(n * down / up) + half <= last_input
        limit = last_input - f.half
        n_end = 0 if limit < 0 else (limit * f.up + f.up - 1) // f.down + 1
        n_end = min(n_end, output_length(self._n_in, self.src_rate, self.dst_rate))
        return self._emit(max(n_end, self._n_out))

    def flush(self) -> FloatArray:
        """Emit the tail (zero look-ahead past the end) and reset for a new stream."""
        if self._filter is None:
            self.reset()
            return np.zeros(0, dtype=np.float32)
        f = self._filter
        n_total = output_length(self._n_in, self.src_rate, self.dst_rate)
        if n_total > self._n_out:
            need = f.first_input(n_total - 1) + f.width - (self._buf_start + self._buf.size)
            if need > 0:
                self._buf = np.concatenate([self._buf, np.zeros(need, dtype=np.float32)])
            out = self._emit(n_total)
        else:
            out = np.zeros(0, dtype=np.float32)
        self.reset()
        return out


__all__ = ["StreamingResampler", "output_length", "resample"]
