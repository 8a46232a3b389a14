from __future__ import annotations

import wave
from pathlib import Path

import numpy as np
import pytest

from echoagent.audio.wav import read_wav, write_wav
from echoagent.errors import AudioFormatError


def test_wav_roundtrip(tmp_path: Path) -> None:
    x = (0.5 * np.sin(np.arange(2400) * 0.05)).astype(np.float32)
    path = tmp_path / "a.wav"
    write_wav(path, x, 24000)
    y, sr = read_wav(path)
    assert sr == 24000 and y.dtype == np.float32 and y.shape == x.shape
    assert np.max(np.abs(y - x)) <= 1 / 32768 + 1e-7


def test_read_stereo_wav_is_averaged(tmp_path: Path) -> None:
    path = tmp_path / "s.wav"
    with wave.open(str(path), "wb") as w:
        w.setnchannels(2)
        w.setsampwidth(2)
        w.setframerate(16000)
        w.writeframes(np.array([[1000, 3000]] * 4, dtype="<i2").tobytes())
    y, sr = read_wav(path)
    assert sr == 16000 and np.allclose(y, 2000 / 32768)


def test_read_garbage_raises(tmp_path: Path) -> None:
    path = tmp_path / "bad.wav"
    path.write_bytes(b"not a wav file at all")
    with pytest.raises(AudioFormatError):
        read_wav(path)
