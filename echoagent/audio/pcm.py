"""PCM conversions: int16 / float32 / G.711 (μ-law, A-law) and provider format names.

Everything inside echoagent is mono float32 in [-1, 1] at 24 kHz; these functions are the
boundary where wire bytes become that. Odd byte lengths of 16-bit audio are an error for
the stateless functions (`AudioFormatError`); a stream whose frames may split a sample
across two messages should use `PcmStreamDecoder`, which carries the odd byte over.
"""

from __future__ import annotations

import re

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE
from echoagent.errors import AudioFormatError
from echoagent.events import AudioFormat

FloatArray = npt.NDArray[np.float32]

SUPPORTED_RATES: tuple[int, ...] = (8_000, 16_000, 22_050, 24_000, 44_100, 48_000)

_INT16_SCALE = 32768.0


def int16_to_float32(data: bytes | bytearray | memoryview | npt.NDArray[np.int16]) -> FloatArray:
    """Little-endian int16 PCM (bytes or an int16 array) to float32 in [-1, 1)."""
    if isinstance(data, np.ndarray):
        if data.dtype != np.int16:
            raise AudioFormatError(f"expected an int16 array, got dtype {data.dtype}")
        samples = data
    else:
        raw = bytes(data)
        if len(raw) % 2:
            raise AudioFormatError(
                f"16-bit PCM needs an even number of bytes, got {len(raw)} "
                "(use PcmStreamDecoder for streams that split samples across messages)"
            )
        samples = np.frombuffer(raw, dtype="<i2")
    return (samples.astype(np.float32) / np.float32(_INT16_SCALE)).astype(np.float32)


def float32_to_int16(x: npt.ArrayLike) -> npt.NDArray[np.int16]:
    """Float audio to int16, clipped to [-1, 1] and rounded to nearest (not truncated)."""
    a = np.asarray(x, dtype=np.float64)
    a = np.nan_to_num(a, nan=0.0, posinf=1.0, neginf=-1.0)
    scaled = np.rint(np.clip(a, -1.0, 1.0) * _INT16_SCALE)
    return np.clip(scaled, -32768, 32767).astype(np.int16)


def float32_to_pcm16_bytes(x: npt.ArrayLike) -> bytes:
    """Float audio to little-endian int16 bytes (the usual wire format)."""
    return float32_to_int16(x).astype("<i2").tobytes()


# --- G.711 ------------------------------------------------------------------------------

_ULAW_BIAS = 0x84
_ULAW_CLIP = 32635


def _ulaw_table() -> npt.NDArray[np.int16]:
    codes = ~np.arange(256, dtype=np.int32) & 0xFF
    sign = codes & 0x80
    exponent = (codes >> 4) & 0x07
    mantissa = codes & 0x0F
    magnitude = (((mantissa << 3) + _ULAW_BIAS) << exponent) - _ULAW_BIAS
    return np.where(sign != 0, -magnitude, magnitude).astype(np.int16)


def _alaw_table() -> npt.NDArray[np.int16]:
    codes = np.arange(256, dtype=np.int32) ^ 0x55
    sign = codes & 0x80
    exponent = (codes >> 4) & 0x07
    mantissa = codes & 0x0F
    magnitude = np.where(
        exponent == 0,
        (mantissa << 4) + 8,
        ((mantissa << 4) + 0x108) << np.maximum(exponent - 1, 0),
    )
    return np.where(sign != 0, magnitude, -magnitude).astype(np.int16)


ULAW_TO_INT16: npt.NDArray[np.int16] = _ulaw_table()
ALAW_TO_INT16: npt.NDArray[np.int16] = _alaw_table()


def ulaw_decode(data: bytes | bytearray | memoryview) -> FloatArray:
    """G.711 μ-law bytes to float32 in [-1, 1]."""
    codes = np.frombuffer(bytes(data), dtype=np.uint8)
    return (ULAW_TO_INT16[codes].astype(np.float32) / np.float32(_INT16_SCALE)).astype(np.float32)


def ulaw_encode(x: npt.ArrayLike) -> bytes:
    """Float audio to G.711 μ-law bytes (the standard segment encoder, bias 0x84)."""
    pcm = float32_to_int16(x).astype(np.int32)
    sign = np.where(pcm < 0, 0x80, 0)
    magnitude = np.minimum(np.abs(pcm), _ULAW_CLIP) + _ULAW_BIAS
    # exponent = position of the highest set bit above bit 7 (0..7)
    exponent = np.clip(np.floor(np.log2(magnitude)).astype(np.int32) - 7, 0, 7)
    mantissa = (magnitude >> (exponent + 3)) & 0x0F
    code = ~(sign | (exponent << 4) | mantissa) & 0xFF
    return code.astype(np.uint8).tobytes()


def alaw_decode(data: bytes | bytearray | memoryview) -> FloatArray:
    """G.711 A-law bytes to float32 in [-1, 1]."""
    codes = np.frombuffer(bytes(data), dtype=np.uint8)
    return (ALAW_TO_INT16[codes].astype(np.float32) / np.float32(_INT16_SCALE)).astype(np.float32)


# --- formats ----------------------------------------------------------------------------

_NAME_RE = re.compile(r"^(pcm|pcm16|ulaw|mulaw|alaw|f32|float32)_(\d+)$")
_ENCODINGS = {
    "pcm": "pcm16",
    "pcm16": "pcm16",
    "ulaw": "ulaw",
    "mulaw": "ulaw",
    "alaw": "alaw",
    "f32": "float32",
    "float32": "float32",
}
# OpenAI Realtime names its formats without a rate.
_ALIASES = {
    "pcm16": AudioFormat("pcm16", 24_000),
    "g711_ulaw": AudioFormat("ulaw", 8_000),
    "g711_alaw": AudioFormat("alaw", 8_000),
}


def parse_format_name(name: str) -> AudioFormat:
    """``"pcm_16000"``, ``"ulaw_8000"``, ``"alaw_8000"``, ``"f32_24000"``, or OpenAI's
    ``"pcm16"`` / ``"g711_ulaw"`` / ``"g711_alaw"`` to an `AudioFormat`."""
    key = name.strip().lower()
    if key in _ALIASES:
        return _ALIASES[key]
    m = _NAME_RE.match(key)
    if m is None:
        raise AudioFormatError(
            f"unknown audio format {name!r}: expected <encoding>_<rate> such as 'pcm_16000' "
            f"or 'ulaw_8000' (encodings pcm, ulaw, alaw, f32), or one of {sorted(_ALIASES)}"
        )
    rate = int(m.group(2))
    if rate not in SUPPORTED_RATES:
        raise AudioFormatError(
            f"unsupported sample rate {rate} in audio format {name!r}; supported: "
            + ", ".join(str(r) for r in SUPPORTED_RATES)
        )
    encoding = _ENCODINGS[m.group(1)]
    return AudioFormat(encoding, rate)  # type: ignore[arg-type]


def _downmix(x: FloatArray, channels: int) -> FloatArray:
    if channels == 1:
        return x
    if channels < 1:
        raise AudioFormatError(f"channel count must be positive, got {channels}")
    if x.size % channels:
        raise AudioFormatError(
            f"{x.size} samples do not split into {channels} interleaved channels"
        )
    return x.reshape(-1, channels).mean(axis=1, dtype=np.float32).astype(np.float32)


def decode_audio(data: bytes | bytearray | memoryview, fmt: AudioFormat) -> FloatArray:
    """Wire bytes in `fmt` to mono float32 at ``fmt.sample_rate`` (no resampling)."""
    if fmt.encoding == "pcm16":
        x = int16_to_float32(data)
    elif fmt.encoding == "ulaw":
        x = ulaw_decode(data)
    elif fmt.encoding == "alaw":
        x = alaw_decode(data)
    elif fmt.encoding == "float32":
        raw = bytes(data)
        if len(raw) % 4:
            raise AudioFormatError(f"float32 audio needs a multiple of 4 bytes, got {len(raw)}")
        x = np.frombuffer(raw, dtype="<f4").astype(np.float32)
    else:  # pragma: no cover - Literal guards this
        raise AudioFormatError(f"unsupported encoding {fmt.encoding!r}")
    return _downmix(x, fmt.channels)


def to_internal(data: bytes | bytearray | memoryview, fmt: AudioFormat) -> FloatArray:
    """Wire bytes in `fmt` to echoagent's internal audio: mono float32 at 24 kHz.

    Each call resamples its chunk on its own (offline, zero-padded at both ends); a
    continuous stream should keep a `StreamingResampler` instead, so chunk edges are seamless.
    """
    from echoagent.audio.resample import resample

    x = decode_audio(data, fmt)
    if fmt.sample_rate == SAMPLE_RATE:
        return x
    return resample(x, fmt.sample_rate, SAMPLE_RATE)


class PcmStreamDecoder:
    """Stateful decoder for a stream of wire chunks in one format, to 24 kHz float32.

    Carries an odd trailing byte of 16-bit audio (or a partial float32/multichannel frame)
    to the next chunk and resamples with a `StreamingResampler`, so the concatenated output
    is the same as decoding the whole stream at once (delayed by the resampler's latency;
    call `flush()` at the end of the stream).
    """

    def __init__(self, fmt: AudioFormat, dst_rate: int = SAMPLE_RATE) -> None:
        from echoagent.audio.resample import StreamingResampler

        self.fmt = fmt
        width = {"pcm16": 2, "ulaw": 1, "alaw": 1, "float32": 4}[fmt.encoding]
        self._frame_bytes = width * max(1, fmt.channels)
        self._carry = b""
        self._resampler = StreamingResampler(fmt.sample_rate, dst_rate)

    def push(self, data: bytes | bytearray | memoryview) -> FloatArray:
        raw = self._carry + bytes(data)
        usable = len(raw) - len(raw) % self._frame_bytes
        self._carry = raw[usable:]
        return self._resampler.push(decode_audio(raw[:usable], self.fmt))

    def flush(self) -> FloatArray:
        """The resampler's tail. A dangling partial sample is dropped."""
        self._carry = b""
        return self._resampler.flush()


__all__ = [
    "ALAW_TO_INT16",
    "SUPPORTED_RATES",
    "ULAW_TO_INT16",
    "PcmStreamDecoder",
    "alaw_decode",
    "decode_audio",
    "float32_to_int16",
    "float32_to_pcm16_bytes",
    "int16_to_float32",
    "parse_format_name",
    "to_internal",
    "ulaw_decode",
    "ulaw_encode",
]
