"""The motion server's wire protocol, version 1 (sans-I/O: bytes and dicts, no sockets).

Documented in ``docs/protocol.md``. In short: a websocket; JSON text frames for control,
binary frames for audio and motion. Every binary frame is

    kind (4 ASCII bytes) | header length (uint32 LE) | header (UTF-8 JSON) | payload (float32 LE)

kinds: ``STEP`` (client -> server: one step of 24 kHz audio, 6400 floats, or 3200 for a
session opened with ``step_frames`` 4), ``MOTN`` (server -> client: root_pos Nx3, rotations
NxJx4, face NxB for the session's N = 8 or 4 frames per step), ``EXEM`` (client -> server:
an exemplar clip to tokenize: root_pos Tx3, rotations TxJx4).
"""

from __future__ import annotations

import json
import struct
from dataclasses import asdict, fields
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FRAMES_PER_STEP, SAMPLE_RATE, SAMPLES_PER_STEP, STEP_FRAMES
from echoagent.errors import RemoteProtocolError
from echoagent.generator.base import Control, Exemplar, GeneratorConfig, GeneratorInfo, MotionChunk
from echoagent.motion.clip import MotionClip

PROTOCOL_NAME = "echoagent.motion"
PROTOCOL_VERSION = 1
SUPPORTED_VERSIONS = (1,)

KIND_STEP = b"STEP"
KIND_MOTION = b"MOTN"
KIND_EXEMPLAR = b"EXEM"
_HEAD = struct.Struct("<4sI")

# error codes (the ``code`` of an ``error`` message)
BAD_MESSAGE = "bad_message"  # not JSON, unknown type, missing fields, bad binary frame
TOO_LARGE = "too_large"  # a frame over the per-session message limit
RATE_LIMITED = "rate_limited"  # more steps per second than the per-session limit
UNSUPPORTED_VERSION = "unsupported_version"
NOT_OPEN = "not_open"  # a step or rollback before ``open``
ALREADY_OPEN = "already_open"
BAD_STEP = "bad_step"  # wrong audio length, bad control
BAD_ROLLBACK = "bad_rollback"
GENERATOR_ERROR = "generator_error"  # the model failed on this step
IDLE_TIMEOUT = "idle_timeout"
SHUTTING_DOWN = "shutting_down"
TOO_MANY_SESSIONS = "too_many_sessions"
INTERNAL = "internal"

FloatArray = npt.NDArray[np.float32]


def encode_binary(kind: bytes, header: dict[str, Any], *arrays: npt.NDArray[Any]) -> bytes:
    head = json.dumps(header, separators=(",", ":")).encode()
    payload = b"".join(np.ascontiguousarray(a, dtype="<f4").tobytes() for a in arrays)
    return _HEAD.pack(kind, len(head)) + head + payload


def decode_binary(frame: bytes) -> tuple[bytes, dict[str, Any], FloatArray]:
    """(kind, header, payload as float32). Raises RemoteProtocolError on a malformed frame."""
    if len(frame) < _HEAD.size:
        raise RemoteProtocolError("binary frame shorter than its 8-byte prefix")
    kind, n = _HEAD.unpack_from(frame)
    if kind not in (KIND_STEP, KIND_MOTION, KIND_EXEMPLAR):
        raise RemoteProtocolError(f"unknown binary frame kind {kind!r}")
    end = _HEAD.size + n
    if end > len(frame):
        raise RemoteProtocolError("binary frame header length runs past the frame")
    try:
        header = json.loads(frame[_HEAD.size : end])
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise RemoteProtocolError(f"binary frame header is not JSON: {err}") from err
    if not isinstance(header, dict):
        raise RemoteProtocolError("binary frame header must be a JSON object")
    body = frame[end:]
    if len(body) % 4:
        raise RemoteProtocolError("binary payload is not a whole number of float32 values")
    return kind, header, np.frombuffer(body, dtype="<f4").astype(np.float32)


def encode_json(message: dict[str, Any]) -> str:
    return json.dumps(message, separators=(",", ":"))


def decode_json(text: str) -> dict[str, Any]:
    try:
        msg = json.loads(text)
    except json.JSONDecodeError as err:
        raise RemoteProtocolError(f"message is not JSON: {err}") from err
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise RemoteProtocolError("a message must be a JSON object with a string 'type'")
    return msg


def error(code: str, message: str, **extra: Any) -> dict[str, Any]:
    return {"type": "error", "code": code, "message": message, **extra}


# --- hello / open ---------------------------------------------------------------------


def hello(info: GeneratorInfo, server_version: str, limits: dict[str, Any]) -> dict[str, Any]:
    return {
        "type": "hello",
        "protocol": PROTOCOL_NAME,
        "versions": list(SUPPORTED_VERSIONS),
        "server": {"name": "echoagent", "version": server_version},
        "generator": {"name": info.name, "version": info.version, "listens": info.listens},
        "audio": {"encoding": "f32le", "sample_rate": SAMPLE_RATE, "channels": 1,
                  "samples_per_step": info.samples_per_step},
        # the default step; a session may open with config.step_frames from this list
        "motion": {"fps": 30, "frames_per_step": FRAMES_PER_STEP,
                   "step_frames": list(STEP_FRAMES)},
        "joint_names": list(info.joint_names),
        "blendshape_names": list(info.blendshape_names),
        "limits": limits,
    }


def info_from_hello(msg: dict[str, Any]) -> GeneratorInfo:
    try:
        return GeneratorInfo(
            name=str(msg["generator"]["name"]),
            version=str(msg["generator"]["version"]),
            joint_names=tuple(msg["joint_names"]),
            blendshape_names=tuple(msg["blendshape_names"]),
            samples_per_step=int(msg["audio"]["samples_per_step"]),
            listens=bool(msg["generator"].get("listens", False)),  # absent: an older server
        )
    except (KeyError, TypeError) as err:
        raise RemoteProtocolError(f"malformed hello: {err}") from err


def config_to_json(config: GeneratorConfig) -> dict[str, Any]:
    """The fields that differ from their defaults: a server from before a field existed
    refuses unknown fields, so a config that leaves a newer field alone still opens
    there (absent means the default on both sides)."""
    defaults = asdict(GeneratorConfig())
    return {k: v for k, v in asdict(config).items() if v != defaults[k]}


def config_from_json(data: Any) -> GeneratorConfig:
    if data is None:
        return GeneratorConfig()
    if not isinstance(data, dict):
        raise RemoteProtocolError("'config' must be an object")
    known = {f.name for f in fields(GeneratorConfig)}
    unknown = set(data) - known
    if unknown:
        raise RemoteProtocolError(f"unknown config fields: {', '.join(sorted(unknown))}")
    try:
        return GeneratorConfig(**data)
    except (TypeError, ValueError) as err:
        raise RemoteProtocolError(f"bad config: {err}") from err


# --- steps ----------------------------------------------------------------------------


def control_to_json(control: Control | None) -> dict[str, Any] | None:
    if control is None:
        return None
    ex = control.exemplar
    out: dict[str, Any] = {
        "reset": control.reset,
        "exemplar": None if ex is None else {"name": ex.name, "tokens": ex.tokens.tolist()},
    }
    if control.guidance is not None:  # absent: the session's (what older servers know)
        out["guidance"] = control.guidance
    return out


def control_from_json(data: Any) -> Control | None:
    if data is None:
        return None
    if not isinstance(data, dict):
        raise RemoteProtocolError("'control' must be an object or null")
    ex = data.get("exemplar")
    exemplar = None
    if ex is not None:
        try:
            tokens = np.asarray(ex["tokens"], dtype=np.int64)
            name = str(ex["name"])
        except (KeyError, TypeError, ValueError, OverflowError) as err:
            raise RemoteProtocolError(f"bad exemplar in control: {err}") from err
        if tokens.ndim != 2 or tokens.shape[1] != 3 or tokens.shape[0] == 0:
            raise RemoteProtocolError(f"exemplar tokens must be (T, 3), T > 0, got {tokens.shape}")
        if int(tokens.min()) < 0:
            raise RemoteProtocolError("exemplar tokens must be non-negative codes")
        exemplar = Exemplar(name, tokens)
    reset = data.get("reset", False)
    if not isinstance(reset, bool):
        raise RemoteProtocolError(f"'reset' must be true or false, got {reset!r}"[:200])
    try:
        return Control(exemplar=exemplar, reset=reset, guidance=data.get("guidance"))
    except ValueError as err:
        raise RemoteProtocolError(str(err)[:200]) from err


def encode_step(seq: int, audio: FloatArray, control: Control | None) -> bytes:
    return encode_binary(KIND_STEP, {"seq": seq, "control": control_to_json(control)}, audio)


def decode_step(header: dict[str, Any], payload: FloatArray, samples: int = SAMPLES_PER_STEP
                ) -> tuple[int, FloatArray, Control | None]:
    """``samples``: the session's step (6400, or 3200 with 4-frame steps)."""
    seq = header.get("seq")
    if not isinstance(seq, int):
        raise RemoteProtocolError("STEP header needs an integer 'seq'")
    if payload.size != samples:
        raise RemoteProtocolError(f"STEP carries {payload.size} samples, expected {samples} "
                                  "(the session's step_frames x 800)")
    return seq, payload, control_from_json(header.get("control"))


def encode_motion(seq: int, chunk: MotionChunk, steps_done: int) -> bytes:
    header = {"seq": seq, "steps_done": steps_done,
              "timings": {k: float(v) for k, v in chunk.timings.items()}}
    return encode_binary(KIND_MOTION, header, chunk.root_pos, chunk.rotations, chunk.face)


def decode_motion(header: dict[str, Any], payload: FloatArray, n_joints: int, n_blend: int,
                  frames: int = FRAMES_PER_STEP) -> MotionChunk:
    """``frames``: the session's frames per step."""
    f = frames
    sizes = (f * 3, f * n_joints * 4, f * n_blend)
    if payload.size != sum(sizes):
        raise RemoteProtocolError(f"MOTN payload has {payload.size} floats, expected {sum(sizes)}")
    root = payload[: sizes[0]].reshape(f, 3)
    rot = payload[sizes[0] : sizes[0] + sizes[1]].reshape(f, n_joints, 4)
    face = payload[sizes[0] + sizes[1] :].reshape(f, n_blend)
    timings = header.get("timings") or {}
    return MotionChunk(root.copy(), rot.copy(), face.copy(), timings=dict(timings))


def encode_exemplar_request(req: int, name: str, clip: MotionClip) -> bytes:
    header = {"req": req, "name": name, "frames": clip.num_frames, "fps": clip.fps}
    return encode_binary(KIND_EXEMPLAR, header, clip.root_pos, clip.rotations)


def decode_exemplar_request(header: dict[str, Any], payload: FloatArray, n_joints: int) -> tuple[Any, str, MotionClip]:
    try:
        frames, fps, name = int(header["frames"]), int(header.get("fps", 30)), str(header["name"])
    except (KeyError, TypeError, ValueError) as err:
        raise RemoteProtocolError(f"EXEM header needs 'name' and 'frames': {err}") from err
    if frames <= 0 or payload.size != frames * 3 + frames * n_joints * 4:
        raise RemoteProtocolError("EXEM payload size does not match 'frames'")
    root = payload[: frames * 3].reshape(frames, 3).copy()
    rot = payload[frames * 3 :].reshape(frames, n_joints, 4).copy()
    try:
        clip = MotionClip(root, rot, fps)
    except ValueError as err:
        raise RemoteProtocolError(str(err)) from err
    return header.get("req"), name, clip


__all__ = [
    "PROTOCOL_NAME",
    "PROTOCOL_VERSION",
    "SUPPORTED_VERSIONS",
    "config_from_json",
    "config_to_json",
    "control_from_json",
    "control_to_json",
    "decode_binary",
    "decode_json",
    "decode_motion",
    "decode_step",
    "encode_binary",
    "encode_exemplar_request",
    "encode_json",
    "encode_motion",
    "encode_step",
    "error",
    "hello",
    "info_from_hello",
]
