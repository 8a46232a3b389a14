"""Small helpers shared by the translators and the adapter runtime (no I/O)."""

from __future__ import annotations

import base64
import binascii
import json
import os
from typing import Any

from echoagent.errors import ConfigurationError
from echoagent.events import AgentError


class Malformed(Exception):
    """A frame field has the wrong shape; the translator turns it into an AgentError."""


def loads_object(frame: str | bytes) -> dict[str, Any] | AgentError:
    """Parse a text frame into a JSON object, or describe why not."""
    try:
        data = json.loads(frame)
    except (ValueError, UnicodeDecodeError) as exc:
        return AgentError(f"frame is not valid JSON: {exc}", code="invalid_json", raw=_clip(frame))
    if not isinstance(data, dict):
        return AgentError(
            f"frame is JSON {type(data).__name__}, expected an object",
            code="malformed_message",
            raw=_clip(frame),
        )
    return data


class _ExplicitNull:
    """The type of `NULL`."""

    _instance: _ExplicitNull | None = None

    def __new__(cls) -> _ExplicitNull:
        if cls._instance is None:
            cls._instance = super().__new__(cls)
        return cls._instance

    def __repr__(self) -> str:
        return "NULL"


NULL = _ExplicitNull()
"""A JSON ``null`` that `dumps` keeps (a plain None is left out): on OpenAI's
``session.update`` a null turns server VAD off or clears ``noise_reduction``,
``transcription`` and ``tracing``."""


def dumps(obj: dict[str, Any]) -> str:
    """Compact JSON without None values (ElevenLabs asks for omitted fields rather than
    nulls, and on OpenAI a null clears a field); `NULL` is sent as ``null``."""
    return json.dumps(drop_none(obj), separators=(",", ":"), ensure_ascii=False)


def drop_none(value: Any) -> Any:
    if value is NULL:
        return None
    if isinstance(value, dict):
        return {k: drop_none(v) for k, v in value.items() if v is not None}
    if isinstance(value, list):
        return [drop_none(v) for v in value]
    return value


def explicit_nulls(value: Any) -> Any:
    """Every None in ``value`` as `NULL`: for fields the caller set to None on purpose."""
    if value is None:
        return NULL
    if isinstance(value, dict):
        return {k: explicit_nulls(v) for k, v in value.items()}
    if isinstance(value, list):
        return [explicit_nulls(v) for v in value]
    return value


def get_obj(msg: dict[str, Any], key: str) -> dict[str, Any]:
    val = msg.get(key)
    if not isinstance(val, dict):
        raise Malformed(f"{key!r} must be an object, got {type(val).__name__}")
    return val


def get_str(obj: dict[str, Any], key: str, default: str | None = None) -> str:
    val = obj.get(key, default)
    if not isinstance(val, str):
        raise Malformed(f"{key!r} must be a string, got {type(val).__name__}")
    return val


def opt_str(obj: dict[str, Any], key: str) -> str | None:
    val = obj.get(key)
    if val is None:
        return None
    if not isinstance(val, str):
        raise Malformed(f"{key!r} must be a string, got {type(val).__name__}")
    return val


def b64decode(data: Any, field: str) -> bytes:
    if not isinstance(data, str):
        raise Malformed(f"{field!r} must be a base64 string, got {type(data).__name__}")
    try:
        return base64.b64decode(data, validate=True)
    except (binascii.Error, ValueError) as exc:
        raise Malformed(f"{field!r} is not valid base64: {exc}") from exc


def b64encode(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")


def env_or(value: str | None, var: str, default: str | None = None) -> str | None:
    if value:
        return value
    return os.environ.get(var) or default


def require(value: str | None, var: str, what: str) -> str:
    if not value:
        raise ConfigurationError(
            f"{what} is missing: pass it explicitly or set the {var} environment variable"
        )
    return value


def _clip(frame: str | bytes, limit: int = 200) -> str | bytes:
    return frame[:limit]
