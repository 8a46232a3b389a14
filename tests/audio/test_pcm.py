from __future__ import annotations

import numpy as np
import pytest

from echoagent.audio.pcm import (
    ALAW_TO_INT16,
    ULAW_TO_INT16,
    PcmStreamDecoder,
    alaw_decode,
    decode_audio,
    float32_to_int16,
    float32_to_pcm16_bytes,
    int16_to_float32,
    parse_format_name,
    to_internal,
    ulaw_decode,
    ulaw_encode,
)
from echoagent.audio.resample import resample
from echoagent.errors import AudioFormatError
from echoagent.events import AudioFormat


def test_int16_float_roundtrip_is_exact() -> None:
    ints = np.arange(-32768, 32768, 7, dtype=np.int16)
    x = int16_to_float32(ints.astype("<i2").tobytes())
    assert x.dtype == np.float32
    assert np.array_equal(float32_to_int16(x), ints)
    assert np.array_equal(int16_to_float32(ints), x)


def test_float32_to_int16_clips_and_rounds() -> None:
    out = float32_to_int16(np.array([2.0, -2.0, 0.5, 1.4 / 32768, 1.6 / 32768, np.nan]))
    assert out.tolist() == [32767, -32768, 16384, 1, 2, 0]


def test_odd_byte_length_raises() -> None:
    with pytest.raises(AudioFormatError, match="even number of bytes"):
        int16_to_float32(b"\x00\x01\x02")


def test_ulaw_table_known_values_and_symmetry() -> None:
    # 0xFF and 0x7F are the two zeros; 0x00 / 0x80 the extremes of G.711 mu-law
    assert ULAW_TO_INT16[0xFF] == 0 and ULAW_TO_INT16[0x7F] == 0
    assert ULAW_TO_INT16[0x00] == -32124 and ULAW_TO_INT16[0x80] == 32124
    assert np.array_equal(ULAW_TO_INT16[:128], -ULAW_TO_INT16[128:])
    # the decoded levels are monotonic within each sign half
    assert np.all(np.diff(ULAW_TO_INT16[128:].astype(int)) < 0)


def test_ulaw_encode_decode_roundtrip() -> None:
    codes = bytes(range(256))
    x = ulaw_decode(codes)
    # every code except the redundant negative zero 0x7F survives a round trip
    back = ulaw_encode(x)
    assert [b for i, b in enumerate(back) if i != 0x7F] == [c for c in codes if c != 0x7F]
    # encoding a sine keeps it within mu-law's ~2.5 % relative quantisation error
    t = np.arange(8000) / 8000
    sine = 0.6 * np.sin(2 * np.pi * 440 * t)
    err = ulaw_decode(ulaw_encode(sine)) - sine
    assert np.sqrt(np.mean(err**2)) < 0.02 * 0.6


def test_alaw_known_values() -> None:
    assert ALAW_TO_INT16[0xD5] == 8 and ALAW_TO_INT16[0x55] == -8
    assert ALAW_TO_INT16[0xAA] == 32256 and ALAW_TO_INT16[0x2A] == -32256
    assert alaw_decode(b"\xd5").dtype == np.float32


@pytest.mark.parametrize(
    ("name", "fmt"),
    [
        ("pcm_16000", AudioFormat("pcm16", 16000)),
        ("pcm_44100", AudioFormat("pcm16", 44100)),
        ("ulaw_8000", AudioFormat("ulaw", 8000)),
        ("alaw_8000", AudioFormat("alaw", 8000)),
        ("g711_ulaw", AudioFormat("ulaw", 8000)),
        ("pcm16", AudioFormat("pcm16", 24000)),
        ("PCM_24000", AudioFormat("pcm16", 24000)),
    ],
)
def test_parse_format_name(name: str, fmt: AudioFormat) -> None:
    assert parse_format_name(name) == fmt


def test_parse_format_name_roundtrips_the_name_property() -> None:
    for name in ("pcm_8000", "pcm_22050", "ulaw_8000", "pcm_48000"):
        assert parse_format_name(name).name == name


@pytest.mark.parametrize("bad", ["mp3_44100", "pcm_12345", "pcm", "", "opus_48000_64"])
def test_parse_format_name_rejects_unknown(bad: str) -> None:
    with pytest.raises(AudioFormatError, match="format"):
        parse_format_name(bad)


def test_decode_audio_stereo_downmix_and_float32() -> None:
    stereo = np.array([[1000, 3000], [-2000, 0]], dtype="<i2").tobytes()
    x = decode_audio(stereo, AudioFormat("pcm16", 16000, channels=2))
    assert np.allclose(x, [2000 / 32768, -1000 / 32768])
    f = np.array([0.25, -0.5], dtype="<f4").tobytes()
    assert np.allclose(decode_audio(f, AudioFormat("float32", 24000)), [0.25, -0.5])
    with pytest.raises(AudioFormatError):
        decode_audio(b"\x00" * 6, AudioFormat("float32", 24000))


def test_to_internal_resamples_to_24k() -> None:
    t = np.arange(16000) / 16000
    sine = 0.5 * np.sin(2 * np.pi * 300 * t)
    x = to_internal(float32_to_pcm16_bytes(sine), AudioFormat("pcm16", 16000))
    assert x.dtype == np.float32 and x.size == 24000
    tt = np.arange(24000) / 24000
    assert np.max(np.abs(x[2000:-2000] - 0.5 * np.sin(2 * np.pi * 300 * tt[2000:-2000]))) < 1e-3
    same = to_internal(float32_to_pcm16_bytes(sine), AudioFormat("pcm16", 24000))
    assert same.size == 16000


def test_stream_decoder_carries_odd_bytes_and_matches_offline() -> None:
    rng = np.random.default_rng(1)
    sine = 0.3 * np.sin(2 * np.pi * 500 * np.arange(22050) / 22050)
    wire = float32_to_pcm16_bytes(sine)
    dec = PcmStreamDecoder(AudioFormat("pcm16", 22050))
    outs = []
    i = 0
    while i < len(wire):
        n = int(rng.integers(1, 999))  # odd sizes split samples across chunks
        outs.append(dec.push(wire[i : i + n]))
        i += n
    outs.append(dec.flush())
    streamed = np.concatenate(outs)
    offline = resample(int16_to_float32(wire), 22050, 24000)
    assert streamed.shape == offline.shape
    assert np.max(np.abs(streamed - offline)) < 1e-6
