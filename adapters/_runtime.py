"""The part of an adapter that joins a sans-I/O translator to the websocket transport.

An adapter object is pulled, not pushed: ``async for event in adapter`` takes a frame,
lets the translator turn it into events, sends the translator's automatic replies (a
deferred OpenAI ``response.create``, held ElevenLabs mic audio) and yields the events.
Keepalives never wait for the application: the transport's reader task answers them
through the translator's ``keepalive_reply`` and buffers everything else (bounded) until
the application pulls it; websocket-level pings run inside the websockets library.
Commands (`send_tool_result`, ...) may be called from any task while another iterates.
"""

from __future__ import annotations

import json
import logging
import time
from collections import deque
from collections.abc import Mapping
from typing import Any, Protocol, Self

import numpy as np
import numpy.typing as npt

from adapters.transport import Closed, Transport, TransportOptions
from echoagent.errors import ConnectionError_, EchoAgentError
from echoagent.events import AgentError, Disconnected, Event, Reconnected
from echoagent.reconnect import ReconnectPolicy

log = logging.getLogger(__name__)

# Peer close codes after which trying again makes sense (drops, restarts, overload).
RETRY_CLOSE_CODES = frozenset({1001, 1006, 1011, 1012, 1013, 1014})


def payload_to_text(payload: str | Mapping[str, Any]) -> str:
    """Tool results go to the LLM as text; structured payloads are JSON-encoded."""
    if isinstance(payload, str):
        return payload
    try:
        return json.dumps(dict(payload), ensure_ascii=False, default=str)
    except (TypeError, ValueError):
        return str(payload)


class Translator(Protocol):
    """What every protocol translator offers (no I/O)."""

    provider: str

    def start(self) -> list[str]: ...

    def receive(self, frame: str | bytes) -> list[Event]: ...

    def data_to_send(self) -> list[str]: ...

    def tool_result(
        self, call_id: str, ok: bool, payload: str | Mapping[str, Any]
    ) -> list[str]: ...

    def user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = 24_000) -> list[str]: ...

    def user_text(self, text: str) -> list[str]: ...

    def played(self, item_id: str | None, audio_end_ms: int) -> list[str]: ...

    def keepalive_reply(self, frame: str | bytes) -> str | None: ...


def transport_options(options: TransportOptions | None,
                      reconnect: ReconnectPolicy | None) -> TransportOptions:
    """An adapter config's transport options, with its reconnect policy folded in."""
    options = options or TransportOptions()
    if reconnect is not None:
        options.reconnect = reconnect
    return options


class AgentRuntime:
    """Translator + transport; implements `echoagent.agent.VoiceAgent`."""

    def __init__(self, translator: Translator, transport: Transport) -> None:
        self._translator = translator
        self.transport = transport
        if transport.keepalive is None:
            transport.keepalive = translator.keepalive_reply
        self._pending: deque[Event] = deque()
        self._started = False
        self._finished = False
        self._need_reconnect = False
        self.last_frame_at: float | None = None  # perf_counter() when the latest frame arrived

    # --- lifecycle --------------------------------------------------------------------

    async def connect(self) -> None:
        """Open the socket and start the conversation. Called by the first iteration if
        you do not call it yourself. Raises echoagent errors only."""
        if self._started:
            return
        self._started = True
        try:
            await self.transport.connect()
            await self._send_frames(self._translator.start())
        except BaseException:
            self._started = False  # a later call may try again
            raise

    async def close(self) -> None:
        """Close with a normal close frame; iteration then ends with `Disconnected`."""
        await self.transport.close(1000, "client closed")

    async def __aenter__(self) -> Self:
        await self.connect()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    def _retry_close_code(self, code: int | None) -> bool:
        return code is None or code in RETRY_CLOSE_CODES

    # --- events -----------------------------------------------------------------------

    def __aiter__(self) -> Self:
        return self

    async def __anext__(self) -> Event:
        while not self._pending:
            if self._finished:
                raise StopAsyncIteration
            if not self._started:
                await self.connect()
            if self._need_reconnect:
                await self._reconnect()
                continue
            frame = await self.transport.recv()
            if isinstance(frame, Closed):
                self._on_closed(frame)
                continue
            self.last_frame_at = time.perf_counter()
            self._pending.extend(self._translator.receive(frame))
            replies = self._translator.data_to_send()
            if replies:
                await self._send_frames(replies, quiet=True)
        return self._pending.popleft()

    def _on_closed(self, closed: Closed) -> None:
        detail = f"{closed.code} {closed.reason}".strip() if closed.code else closed.reason
        can_retry = (
            not closed.by_us
            and self.transport.options.reconnect is not None
            and self._retry_close_code(closed.code)
        )
        if can_retry:
            self._need_reconnect = True
            self._pending.append(Disconnected(reason=detail, will_reconnect=True))
        else:
            self._finished = True
            self._pending.append(Disconnected(reason=detail or "closed", will_reconnect=False))

    async def _reconnect(self) -> None:
        self._need_reconnect = False
        try:
            attempt = await self.transport.reconnect()
            await self._send_frames(self._translator.start())
        except EchoAgentError as exc:
            self._finished = True
            self._pending.append(
                AgentError(f"reconnect failed: {exc}", code="reconnect_failed", fatal=True)
            )
            self._pending.append(Disconnected(reason=str(exc), will_reconnect=False))
            return
        self._pending.append(Reconnected(attempt=attempt))

    # --- commands ---------------------------------------------------------------------

    async def _send_frames(self, frames: list[str], *, quiet: bool = False) -> None:
        for frame in frames:
            try:
                await self.transport.send(frame)
            except ConnectionError_:
                if not quiet:
                    raise
                # The reader will see the close on its next recv and report it.
                log.debug("reply not sent: the connection is gone")
                return

    async def send_tool_result(self, call_id: str, ok: bool, payload: str | dict[str, Any]) -> None:
        """Answer a `ToolCall` exactly once (a second answer raises LocalProtocolError).
        If the connection is down the answer is dropped with a warning: the server side of
        that call is gone."""
        frames = self._translator.tool_result(call_id, ok, payload)
        try:
            await self._send_frames(frames)
        except ConnectionError_ as exc:
            log.warning("tool result for %s not delivered: %s", call_id, exc)

    async def send_user_audio(
        self, pcm: npt.NDArray[np.float32], sample_rate: int = 24_000
    ) -> None:
        """Microphone audio (mono float32). Dropped while disconnected, like a muted mic."""
        if not self.transport.connected:
            return
        frames = self._translator.user_audio(pcm, sample_rate)
        try:
            await self._send_frames(frames)
        except ConnectionError_:
            log.debug("user audio dropped: not connected")

    async def send_text(self, text: str) -> None:
        """A user text message, answered like speech. Raises ConnectionError_ when down."""
        await self._send_frames(self._translator.user_text(text))

    async def report_played(self, item_id: str | None, audio_end_ms: int) -> None:
        """After an interruption: how much of the agent's audio the user heard."""
        frames = self._translator.played(item_id, audio_end_ms)
        try:
            await self._send_frames(frames)
        except ConnectionError_ as exc:
            log.info("played position not reported: %s", exc)


__all__ = ["AgentRuntime", "Translator", "payload_to_text"]
