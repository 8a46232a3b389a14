"""The renderer stream, version 1: `Packet`s as messages a skinned-avatar renderer plays.

Format and rationale: ``docs/avatar-stream.md``; JSON Schema: ``avatar-stream.schema.json``
next to this file. In short, a ``hello`` (skeleton, blendshape names, rates) comes first;
then one ``packet`` per step (8 frames: hips position, local joint rotations as x y z w
quaternions relative to the T-pose rest, 52 ARKit weights; the step's audio as int16;
``seq``/``pts``; events), ``flush`` after a barge-in, ``reset`` when a new session starts
at seq 0, ``end`` when it ends. Packets are JSON text, or binary frames (a JSON header and
quantised arrays) when the hello says ``"encoding": "binary"``.

    encoder = StreamEncoder("binary")
    send(encoder.hello())
    send(encoder.packet(packet))      # str for json, bytes for binary
    send(encoder.flush(from_seq))

`decode_message` reads both encodings back (tests, Python renderers); `validate_message`
checks a message against the schema.
"""

from __future__ import annotations

import base64
import json
import math
import struct
from collections.abc import Awaitable, Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE, StepSize
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_NAMES, OFFSETS, PARENTS
from echoagent.packets import AnyPacketEvent, Packet, describe_event, event_to_dict

STREAM_VERSION = 1
STREAM_FORMAT = "echoagent-avatar-stream"
BINARY_BODY = "root:f32,rot:i16,face:u16,audio:i16"
Encoding = Literal["json", "binary"]

# JSON rounding: a rotation component off by <= 5e-6 moves a fingertip (1 m of chain from
# the hips) by well under a millimetre; a face weight off by 5e-4 is invisible.
ROT_DECIMALS = 5
ROOT_DECIMALS = 4
FACE_DECIMALS = 3
# Binary quantisation: quaternion components * 32767 as int16, weights * 65535 as uint16.
QUAT_SCALE = 32767.0
FACE_SCALE = 65535.0


def wxyz_to_xyzw(q: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """echoagent's scalar-first quaternions -> the stream's (and three.js') x y z w."""
    a = np.asarray(q, dtype=np.float64)
    return np.concatenate([a[..., 1:], a[..., :1]], axis=-1)


def xyzw_to_wxyz(q: npt.ArrayLike) -> npt.NDArray[np.float64]:
    a = np.asarray(q, dtype=np.float64)
    return np.concatenate([a[..., 3:], a[..., :3]], axis=-1)


def _jsonable(value: Any) -> Any:
    """Event data as plain JSON: tuples -> lists, non-finite floats -> None, others -> str."""
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        return _jsonable(value.item())
    return str(value)


def encode_event(event: AnyPacketEvent) -> dict[str, Any]:
    """``{"kind", "data", "text"}``: the event's type, its fields and one human line."""
    record = event_to_dict(event)
    kind = record.pop("kind")
    return {"kind": kind, "data": _jsonable(record), "text": describe_event(event)}


def _dumps(message: dict[str, Any]) -> str:
    return json.dumps(message, separators=(",", ":"), allow_nan=False)


def pcm16(audio: npt.ArrayLike) -> npt.NDArray[np.int16]:
    """float audio in [-1, 1] -> little-endian int16 (what both encodings carry)."""
    a = np.asarray(audio, dtype=np.float32)
    return (np.clip(a, -1.0, 1.0) * 32767.0).round().astype("<i2")


def hello_message(encoding: Encoding = "json", actions: Sequence[str] | None = None,
                  step: StepSize = StepSize()) -> dict[str, Any]:
    """The first message of every stream: what the packets mean (``step``: the session's)."""
    msg: dict[str, Any] = {
        "type": "hello", "v": STREAM_VERSION, "format": STREAM_FORMAT, "encoding": encoding,
        "fps": FPS, "sample_rate": SAMPLE_RATE, "frames_per_packet": step.frames,
        "samples_per_packet": step.samples, "quaternion_order": "xyzw",
        "axes": {"handedness": "right", "up": "+Y", "forward": "+Z", "left": "+X", "units": "m"},
        "skeleton": {
            "joints": list(JOINT_NAMES),
            "parents": list(PARENTS),
            "offsets": [[round(float(c), 6) for c in o] for o in OFFSETS],
            "rest_root": [0.0, HIPS_HEIGHT, 0.0],
            "rest_pose": "T",
            "bone_names": "vrm-1.0-humanoid",
        },
        "blendshapes": list(ARKIT_BLENDSHAPES),
        "audio": {"encoding": "pcm_s16le", "channels": 1},
    }
    if actions is not None:
        msg["actions"] = list(actions)
    return msg


def _packet_fields(packet: Packet) -> dict[str, Any]:
    return {
        "type": "packet", "v": STREAM_VERSION, "seq": packet.seq, "pts": round(packet.pts, 6),
        "frames": int(packet.motion.root_pos.shape[0]), "samples": int(packet.audio.shape[0]),
        "events": [encode_event(e) for e in packet.events],
    }


def packet_message(packet: Packet) -> dict[str, Any]:
    """One packet as a JSON object (the ``json`` encoding)."""
    motion = packet.motion
    rot = wxyz_to_xyzw(motion.rotations)
    face = np.clip(np.asarray(motion.face, dtype=np.float64), 0.0, 1.0)
    return {
        **_packet_fields(packet),
        "root": np.round(np.asarray(motion.root_pos, dtype=np.float64), ROOT_DECIMALS).tolist(),
        "rot": np.round(rot, ROT_DECIMALS).tolist(),
        "face": np.round(face, FACE_DECIMALS).tolist(),
        "audio": base64.b64encode(pcm16(packet.audio).tobytes()).decode("ascii"),
    }


def packet_frame(packet: Packet) -> bytes:
    """One packet as a binary frame (the ``binary`` encoding)::

        uint32 LE n | n bytes of header JSON | zero padding to a multiple of 4
        | float32 root (F, 3) | int16 rot (F, J, 4) x y z w, / 32767
        | uint16 face (F, 52), / 65535 | int16 audio (S)

    all little-endian; every array starts at a multiple of its item size.
    """
    motion = packet.motion
    frames, joints = motion.rotations.shape[:2]
    header = {**_packet_fields(packet), "joints": int(joints), "body": BINARY_BODY}
    head = _dumps(header).encode("utf-8")
    pad = b"\0" * (-(4 + len(head)) % 4)
    rot = np.clip(wxyz_to_xyzw(motion.rotations), -1.0, 1.0) * QUAT_SCALE
    face = np.clip(np.asarray(motion.face, dtype=np.float64), 0.0, 1.0) * FACE_SCALE
    return b"".join([
        struct.pack("<I", len(head)), head, pad,
        np.ascontiguousarray(motion.root_pos, dtype="<f4").tobytes(),
        rot.round().astype("<i2").tobytes(),
        face.round().astype("<u2").tobytes(),
        pcm16(packet.audio).tobytes(),
    ])


def flush_message(from_seq: int) -> dict[str, Any]:
    return {"type": "flush", "v": STREAM_VERSION, "from_seq": int(from_seq)}


def reset_message() -> dict[str, Any]:
    return {"type": "reset", "v": STREAM_VERSION}


def end_message(last_seq: int) -> dict[str, Any]:
    return {"type": "end", "v": STREAM_VERSION, "last_seq": int(last_seq)}


def result_message(ok: bool, content: str) -> dict[str, Any]:
    return {"type": "result", "v": STREAM_VERSION, "ok": bool(ok), "content": str(content)}


class StreamEncoder:
    """Messages of one stream in one encoding, ready to send (str or bytes)."""

    def __init__(self, encoding: Encoding = "json", actions: Sequence[str] | None = None,
                 step: StepSize = StepSize()) -> None:
        if encoding not in ("json", "binary"):
            raise ValueError(f"encoding must be 'json' or 'binary', got {encoding!r}")
        self.encoding: Encoding = encoding
        self.actions = None if actions is None else list(actions)
        self.step = step

    def hello(self) -> str:
        return _dumps(hello_message(self.encoding, self.actions, self.step))

    def packet(self, packet: Packet) -> str | bytes:
        return packet_frame(packet) if self.encoding == "binary" else _dumps(packet_message(packet))

    def flush(self, from_seq: int) -> str:
        return _dumps(flush_message(from_seq))

    def reset(self) -> str:
        return _dumps(reset_message())

    def end(self, last_seq: int) -> str:
        return _dumps(end_message(last_seq))

    def result(self, ok: bool, content: str) -> str:
        return _dumps(result_message(ok, content))


class AvatarStreamSink:
    """A `Sink` that turns a session into stream messages for ``send`` (a websocket, a
    data channel): hello before the first packet, then packets, flushes and an end."""

    def __init__(self, send: Callable[[str | bytes], Awaitable[None]],
                 encoding: Encoding = "json", actions: Sequence[str] | None = None) -> None:
        self.encoder = StreamEncoder(encoding, actions)
        self._send = send
        self._said_hello = False
        self._last_seq = -1
        self._closed = False

    async def _hello(self) -> None:
        if not self._said_hello:
            self._said_hello = True
            await self._send(self.encoder.hello())

    async def on_packet(self, packet: Packet) -> None:
        if not self._said_hello:  # the hello says the step size the packets have
            self.encoder.step = StepSize(packet.motion.num_frames)
        await self._hello()
        self._last_seq = packet.seq
        await self._send(self.encoder.packet(packet))

    async def on_flush(self, from_seq: int) -> None:
        await self._hello()
        self._last_seq = min(self._last_seq, from_seq - 1)
        await self._send(self.encoder.flush(from_seq))

    async def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        await self._hello()
        await self._send(self.encoder.end(self._last_seq))


# -- reading -------------------------------------------------------------------------


class StreamFormatError(ValueError):
    """A message that is not valid avatar-stream v1 (the text says where and why)."""


@dataclass(frozen=True, eq=False)
class StreamPacket:
    """A decoded packet. Arrays are float64; quaternions in the stream's x y z w."""

    seq: int
    pts: float
    root_pos: npt.NDArray[np.float64]  # (F, 3)
    rotations_xyzw: npt.NDArray[np.float64]  # (F, J, 4)
    face: npt.NDArray[np.float64]  # (F, 52)
    audio: npt.NDArray[np.float32]  # (S,) in [-1, 1]
    events: list[dict[str, Any]] = field(default_factory=list)

    @property
    def rotations(self) -> npt.NDArray[np.float64]:
        """Unit quaternions in echoagent's (w, x, y, z), ready for our FK."""
        q = xyzw_to_wxyz(self.rotations_xyzw)
        out: npt.NDArray[np.float64] = q / np.linalg.norm(q, axis=-1, keepdims=True)
        return out


@lru_cache(maxsize=1)
def stream_schema() -> dict[str, Any]:
    """The JSON Schema of stream messages (shipped with the package)."""
    text = resources.files("echoagent.avatar").joinpath("avatar-stream.schema.json").read_text("utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


@lru_cache(maxsize=2)
def _validator(definition: str | None) -> Any:
    from jsonschema import Draft202012Validator

    schema = stream_schema()
    if definition is not None:
        schema = {**schema, "oneOf": [{"$ref": f"#/$defs/{definition}"}]}
    return Draft202012Validator(schema)


def _check(obj: Any, definition: str | None) -> None:
    errors = sorted(_validator(definition).iter_errors(obj), key=lambda e: list(e.absolute_path))
    if errors:
        best = errors[0]
        # oneOf failures hide the useful reason one level down: report the deepest one.
        while best.context:
            best = max(best.context, key=lambda e: len(list(e.absolute_path)))
        where = "/".join(str(p) for p in best.absolute_path) or "(message)"
        raise StreamFormatError(f"avatar-stream message invalid at {where}: {best.message}")


def _split_frame(frame: bytes) -> tuple[dict[str, Any], memoryview]:
    if len(frame) < 4:
        raise StreamFormatError(f"binary frame of {len(frame)} bytes is too short for a header")
    (n,) = struct.unpack_from("<I", frame, 0)
    if 4 + n > len(frame):
        raise StreamFormatError(f"binary frame says its header has {n} bytes; the frame has {len(frame)}")
    try:
        header = json.loads(frame[4:4 + n].decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as err:
        raise StreamFormatError(f"binary frame header is not JSON: {err}") from None
    _check(header, "packetHeader")
    body_at = 4 + n + (-(4 + n) % 4)
    return header, memoryview(frame)[body_at:]


def validate_message(message: str | bytes | dict[str, Any]) -> dict[str, Any]:
    """Check one message (text, binary frame or parsed object); returns its JSON object
    (a binary frame's header). Raises `StreamFormatError`."""
    if isinstance(message, bytes):
        header, body = _split_frame(message)
        expected = _body_size(header)
        if len(body) != expected:
            raise StreamFormatError(f"binary packet body has {len(body)} bytes, expected {expected}")
        return header
    if isinstance(message, str):
        try:
            message = json.loads(message)
        except ValueError as err:
            raise StreamFormatError(f"message is not JSON: {err}") from None
    if not isinstance(message, dict):
        raise StreamFormatError(f"a message is a JSON object, got {type(message).__name__}")
    kind = message.get("type")
    # Validate against the one definition the type names: its errors are the readable ones.
    _check(message, kind if kind in _TEXT_TYPES else None)
    return message


_TEXT_TYPES = ("hello", "packet", "flush", "reset", "end", "result")


def _body_size(h: dict[str, Any]) -> int:
    f, j, s = int(h["frames"]), int(h["joints"]), int(h["samples"])
    return f * 3 * 4 + f * j * 4 * 2 + f * len(ARKIT_BLENDSHAPES) * 2 + s * 2


def decode_message(message: str | bytes) -> StreamPacket | dict[str, Any]:
    """A validated message: packets as `StreamPacket`, everything else as its object."""
    obj = validate_message(message)
    if obj["type"] != "packet":
        return obj
    if isinstance(message, bytes):
        _, body = _split_frame(message)
        f, j, s = obj["frames"], obj["joints"], obj["samples"]
        b = len(ARKIT_BLENDSHAPES)
        at = 0

        def take(dtype: str, count: int) -> npt.NDArray[Any]:
            nonlocal at
            out = np.frombuffer(body, dtype=dtype, count=count, offset=at)
            at += out.nbytes
            return out

        root = take("<f4", f * 3).reshape(f, 3).astype(np.float64)
        rot = take("<i2", f * j * 4).reshape(f, j, 4) / QUAT_SCALE
        face = take("<u2", f * b).reshape(f, b) / FACE_SCALE
        pcm = take("<i2", s)
    else:
        root = np.asarray(obj["root"], dtype=np.float64)
        rot = np.asarray(obj["rot"], dtype=np.float64)
        face = np.asarray(obj["face"], dtype=np.float64)
        pcm = np.frombuffer(base64.b64decode(obj["audio"], validate=True), dtype="<i2")
        f = obj["frames"]
        if root.shape != (f, 3) or rot.shape[0] != f or face.shape[0] != f:
            raise StreamFormatError(f"packet {obj['seq']}: arrays do not have {f} frames")
        if pcm.size != obj["samples"]:
            raise StreamFormatError(f"packet {obj['seq']}: {pcm.size} audio samples, header says {obj['samples']}")
    return StreamPacket(int(obj["seq"]), float(obj["pts"]), root, rot, face,
                        pcm.astype(np.float32) / 32767.0, list(obj["events"]))


__all__ = [
    "BINARY_BODY",
    "STREAM_FORMAT",
    "STREAM_VERSION",
    "AvatarStreamSink",
    "Encoding",
    "StreamEncoder",
    "StreamFormatError",
    "StreamPacket",
    "decode_message",
    "encode_event",
    "end_message",
    "flush_message",
    "hello_message",
    "packet_frame",
    "packet_message",
    "pcm16",
    "reset_message",
    "result_message",
    "stream_schema",
    "validate_message",
    "wxyz_to_xyzw",
    "xyzw_to_wxyz",
]
