"""Read and write WAV files with the standard library (16-bit PCM out; 8/16/24/32-bit in)."""

from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import numpy.typing as npt

from echoagent.audio.pcm import float32_to_int16
from echoagent.errors import AudioFormatError

FloatArray = npt.NDArray[np.float32]


def read_wav(path: str | Path) -> tuple[FloatArray, int]:
    """A WAV file as (mono float32 in [-1, 1], sample rate). Channels are averaged."""
    try:
        with wave.open(str(path), "rb") as w:
            channels, width, rate = w.getnchannels(), w.getsampwidth(), w.getframerate()
            raw = w.readframes(w.getnframes())
    except wave.Error as err:  # e.g. a float or compressed WAV, which `wave` cannot read
        raise AudioFormatError(f"cannot read WAV file {path}: {err}") from err
    if width == 1:  # unsigned 8-bit
        x = (np.frombuffer(raw, dtype=np.uint8).astype(np.float32) - 128.0) / 128.0
    elif width == 2:
        x = np.frombuffer(raw, dtype="<i2").astype(np.float32) / 32768.0
    elif width == 3:
        b = np.frombuffer(raw, dtype=np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        v = np.where(v >= 1 << 23, v - (1 << 24), v)
        x = v.astype(np.float32) / float(1 << 23)
    elif width == 4:
        x = np.frombuffer(raw, dtype="<i4").astype(np.float32) / float(1 << 31)
    else:
        raise AudioFormatError(f"unsupported WAV sample width {width} bytes in {path}")
    if channels > 1:
        x = x[: x.size - x.size % channels].reshape(-1, channels).mean(axis=1)
    return x.astype(np.float32), int(rate)


def write_wav(path: str | Path, x: npt.ArrayLike, sr: int) -> None:
    """Write mono float audio as a 16-bit PCM WAV (clipped to [-1, 1], rounded)."""
    a = np.asarray(x)
    if a.ndim != 1:
        raise ValueError(f"write_wav expects mono (1-D) audio, got shape {a.shape}")
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(int(sr))
        w.writeframes(float32_to_int16(a).astype("<i2").tobytes())


__all__ = ["read_wav", "write_wav"]
