"""What every sans-I/O translator shares: the safety net around ``receive``, the tool-call
ledger, and the agent-audio stream decoder. Each provider's translator keeps only what is
its own (message names, ids, quirks)."""

from __future__ import annotations

import logging
from collections.abc import Callable, Hashable
from typing import Any, Generic, TypeVar

import numpy as np
import numpy.typing as npt

from adapters._common import Malformed, loads_object
from echoagent.audio.pcm import PcmStreamDecoder
from echoagent.errors import AudioFormatError, LocalProtocolError
from echoagent.events import AgentError, AudioFormat, Event, ToolCall

log = logging.getLogger(__name__)

K = TypeVar("K", bound=Hashable)
_RAW_TEXT_LIMIT = 200


def summary(msg: dict[str, Any]) -> dict[str, Any]:
    """The message without bulky audio, for `AgentError.raw`."""
    out: dict[str, Any] = {}
    for key, val in msg.items():
        if isinstance(val, dict) and "audio_base_64" in val:
            val = {k: v for k, v in val.items() if k != "audio_base_64"}
        elif isinstance(val, str) and len(val) > _RAW_TEXT_LIMIT:  # base64 audio deltas
            val = val[:_RAW_TEXT_LIMIT] + "..."
        out[key] = val
    return out


def safe_receive(frame: str | bytes, dispatch: Callable[[dict[str, Any]], list[Event]],
                 provider: str, noun: str = "message") -> list[Event]:
    """Parse one frame and hand it to ``dispatch``. Never raises: malformed input, bad audio
    and translator bugs become `AgentError` events, so one bad frame never ends a session."""
    msg = loads_object(frame)
    if isinstance(msg, AgentError):
        return [msg]
    try:
        return dispatch(msg)
    except Malformed as exc:
        text = f"malformed {msg.get('type')!r} {noun}: {exc}"
        return [AgentError(text, code="malformed_message", raw=summary(msg))]
    except AudioFormatError as exc:
        return [AgentError(f"undecodable audio: {exc}", code="audio_format", raw=summary(msg))]
    except Exception as exc:  # the safety net: a translator bug must not kill the session
        log.exception("%s translator failed on a %r %s", provider, msg.get("type"), noun)
        return [AgentError(f"internal translator error: {exc!r}", code="translator_error",
                           raw=summary(msg))]


class ToolCallLedger:
    """Every tool call of one translator, across reconnects: each is answered exactly once.

    A call id seen again is a duplicate (not run twice); a call from a previous connection
    is stale (its conversation is gone, so it is not answered); answering twice or an id
    never received is the application's bug and raises."""

    def __init__(self) -> None:
        self.pending: dict[str, ToolCall] = {}
        self._answered: set[str] = set()
        self._stale: set[str] = set()

    def seen(self, call_id: str) -> bool:
        return call_id in self.pending or call_id in self._answered

    def add(self, call: ToolCall) -> None:
        self.pending[call.call_id] = call

    def new_connection(self) -> None:
        """A reconnect: calls still open belong to a conversation that is gone."""
        self._stale.update(self.pending)
        self.pending = {}

    def take(self, call_id: str) -> ToolCall | None:
        """The call being answered, or None for a stale one (skip it, logged)."""
        if call_id in self._answered:
            raise LocalProtocolError(f"tool call {call_id!r} was already answered")
        if call_id in self._stale:
            log.warning("not answering tool call %s: it belongs to a previous connection", call_id)
            return None
        call = self.pending.pop(call_id, None)
        if call is None:
            raise LocalProtocolError(f"unknown tool call id {call_id!r}")
        self._answered.add(call_id)
        return call


class AudioStreamDecoder(Generic[K]):
    """Agent audio of one stream at a time (an ElevenLabs turn, an OpenAI item), decoded to
    24 kHz float32. The resampler's tail belongs to the stream it came from: it is handed
    back under that stream's key when the next stream starts or the stream ends, and thrown
    away on a barge-in (nobody will hear it)."""

    def __init__(self) -> None:
        self._decoder: PcmStreamDecoder | None = None
        self._key: tuple[K] | None = None  # boxed: a stream's key may itself be None

    def is_current(self, key: K) -> bool:
        return self._key is not None and self._key[0] == key

    def switch(self, key: K) -> tuple[K, npt.NDArray[np.float32]] | None:
        """Make ``key`` the current stream; returns the previous stream's tail if any."""
        if self.is_current(key):
            return None
        tail = self.finish()
        self._key = (key,)
        return tail

    def push(self, data: bytes, fmt: AudioFormat) -> npt.NDArray[np.float32]:
        if self._decoder is None:
            self._decoder = PcmStreamDecoder(fmt)
        return self._decoder.push(data)

    def finish(self) -> tuple[K, npt.NDArray[np.float32]] | None:
        """End the current stream: its tail under its key (None when there is none)."""
        dec, self._decoder = self._decoder, None
        boxed, self._key = self._key, None
        if dec is None or boxed is None:
            return None
        tail = dec.flush()
        return (boxed[0], tail) if tail.size else None

    def new_format(self) -> None:
        """The output format changed: the next chunk starts a fresh decoder."""
        self._decoder = None

    def drop(self) -> None:
        """A barge-in: forget the stream and its unplayed tail."""
        self._decoder = None
        self._key = None


__all__ = ["AudioStreamDecoder", "ToolCallLedger", "safe_receive", "summary"]
