"""The one websocket transport every adapter runs its translator over.

It knows nothing about any provider's messages: it opens a socket (URL and headers come
from a callback, so a private ElevenLabs agent can fetch a fresh signed URL for every
attempt), sends and receives text frames, keeps the socket alive with websocket pings,
reconnects with exponential backoff and jitter when told to, and closes cleanly. Every
websockets / OS exception is turned into an ``echoagent.errors`` exception at this
boundary, with the original kept as ``__cause__``.

Each socket has its own reader task. It drains the socket into a bounded buffer that
`recv` takes from, and answers application-level keepalives (an ElevenLabs ``ping``)
itself through the ``keepalive`` hook, so a slow consumer or a tool handler that runs for
seconds never leaves a ping unanswered. When the buffer is full the reader waits (the
socket's own flow control then applies); nothing is dropped.

websockets' asyncio implementation runs fine under anyio's asyncio backend, which is what
echoagent uses; the trio backend is not supported by this transport.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Awaitable, Callable, Mapping
from dataclasses import dataclass, field
from typing import Literal, Protocol

import anyio
from websockets.asyncio.client import ClientConnection
from websockets.exceptions import (
    ConnectionClosed,
    ConnectionClosedOK,
    WebSocketException,
)

from echoagent.errors import (
    ConfigurationError,
    ConnectionError_,
    LocalProtocolError,
)
from echoagent.reconnect import ReconnectPolicy, retry
from echoagent.websocket import SUPPORTS_PROXY, open_websocket, redact_url

log = logging.getLogger(__name__)

MAX_MESSAGE_BYTES = 16 * 1024 * 1024
"""Both official SDKs raise websockets' 1 MiB default to 16 MiB (ElevenLabs PR #482)."""

KeepaliveHook = Callable[[str | bytes], str | None]
"""A frame in; the reply to send at once if it is an application keepalive, else None.
A frame the hook answers is not passed on to `recv`."""


@dataclass(frozen=True, slots=True)
class ConnectTarget:
    """Where to connect for one attempt: a ws:// or wss:// URL and handshake headers."""

    url: str
    headers: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class Closed:
    """What `WebSocketTransport.recv` returns when the socket has ended."""

    code: int | None
    reason: str
    clean: bool  # a close frame with 1000/1001, or we closed it ourselves
    by_us: bool


@dataclass(slots=True)
class TransportOptions:
    open_timeout: float = 10.0
    ping_interval: float | None = 20.0  # websocket-level keepalive
    ping_timeout: float | None = 20.0
    close_timeout: float = 5.0
    max_size: int = MAX_MESSAGE_BYTES
    reconnect: ReconnectPolicy | None = None
    # None ignores HTTP(S)_PROXY variables; True honours them; a string names a proxy.
    # Anything but None needs websockets >= 15.
    proxy: str | Literal[True] | None = None
    receive_buffer: int = 4096  # frames held while the application is busy


TargetFactory = Callable[[], Awaitable[ConnectTarget]]


class Transport(Protocol):
    """What an adapter needs from its connection; `WebSocketTransport` is the shipped one.
    Inject another (an in-memory pipe in tests, a socket through your own proxy stack) with
    the adapter's ``transport=`` factory."""

    options: TransportOptions
    keepalive: KeepaliveHook | None

    @property
    def connected(self) -> bool: ...

    async def connect(self) -> None: ...

    async def reconnect(self) -> int: ...

    async def send(self, frame: str) -> None: ...

    async def recv(self) -> str | bytes | Closed: ...

    async def close(self, code: int = 1000, reason: str = "") -> None: ...


TransportFactory = Callable[[TargetFactory, TransportOptions], Transport]
"""Builds an adapter's transport from its per-attempt target callback and its options."""


class WebSocketTransport:
    """One logical connection to a voice agent, possibly over several sockets."""

    def __init__(
        self,
        target: TargetFactory,
        options: TransportOptions | None = None,
        *,
        keepalive: KeepaliveHook | None = None,
    ) -> None:
        self._target = target
        self.options = options or TransportOptions()
        self.keepalive = keepalive
        self._ws: ClientConnection | None = None
        self._inbox: asyncio.Queue[str | bytes | Closed] | None = None
        self._reader: asyncio.Task[None] | None = None
        self._receiving = False
        self._closing = False
        self.connects = 0  # successful socket opens, for observability/tests
        self.keepalives_answered = 0
        self.buffer_high_water = 0  # most frames ever waiting for `recv`

    @property
    def connected(self) -> bool:
        return self._ws is not None

    @property
    def closing(self) -> bool:
        return self._closing

    async def connect(self) -> None:
        """Open a socket once. Raises ConnectionError_, AuthenticationError or
        ConfigurationError; never a websockets/OS exception."""
        if self._closing:
            raise LocalProtocolError("transport is closed")
        target = await self._target()
        opts = self.options
        ws = await open_websocket(
            target.url, headers=target.headers, open_timeout=opts.open_timeout,
            ping_interval=opts.ping_interval, ping_timeout=opts.ping_timeout,
            close_timeout=opts.close_timeout, max_size=opts.max_size, proxy=opts.proxy)
        self._ws = ws
        inbox: asyncio.Queue[str | bytes | Closed] = asyncio.Queue(max(1, opts.receive_buffer))
        self._inbox = inbox
        self._reader = asyncio.create_task(self._read(ws, inbox), name="echoagent-ws-reader")
        self.connects += 1
        log.debug("connected to %s", redact_url(target.url))

    async def _read(self, ws: ClientConnection, inbox: asyncio.Queue[str | bytes | Closed]) -> None:
        """The socket's reader task: frames into ``inbox``, keepalives answered here, and
        a final `Closed` once the socket has ended."""
        closed: Closed
        try:
            while True:
                frame = await ws.recv()
                reply = self.keepalive(frame) if self.keepalive is not None else None
                if reply is None:
                    await inbox.put(frame)
                    self.buffer_high_water = max(self.buffer_high_water, inbox.qsize())
                    continue
                try:
                    await ws.send(reply)
                    self.keepalives_answered += 1
                except ConnectionClosed:
                    pass  # the next recv reports the close
        except ConnectionClosed as exc:
            rcvd = exc.rcvd
            code = rcvd.code if rcvd is not None else None
            reason = rcvd.reason if rcvd is not None else "connection lost without a close frame"
            clean = isinstance(exc, ConnectionClosedOK) or self._closing
            closed = Closed(code, reason, clean=clean, by_us=self._closing)
        except (OSError, WebSocketException) as exc:
            closed = Closed(None, f"receive failed: {exc}", clean=False, by_us=self._closing)
        if self._ws is ws:
            self._ws = None
        await inbox.put(closed)

    async def reconnect(self) -> int:
        """Try to open a new socket following the reconnect policy. Returns the attempt
        number that worked; raises the last ConnectionError_ when all attempts failed.
        AuthenticationError and ConfigurationError are not retried."""
        policy = self.options.reconnect
        if policy is None:
            raise ConnectionError_("reconnect is not configured")
        await self._drop_socket()
        _, attempt = await retry(policy, self.connect, retry_on=(ConnectionError_,),
                                 what="voice agent", cancelled=lambda: self._closing)
        return attempt

    async def send(self, frame: str) -> None:
        ws = self._ws
        if ws is None:
            raise ConnectionError_("not connected")
        try:
            await ws.send(frame)
        except ConnectionClosed as exc:
            raise ConnectionError_(f"connection closed while sending: {exc}") from exc
        except (OSError, WebSocketException) as exc:
            raise ConnectionError_(f"send failed: {exc}") from exc

    async def recv(self) -> str | bytes | Closed:
        """The next frame, or `Closed` once the socket has ended (never raises for a drop)."""
        inbox = self._inbox
        if inbox is None:
            return Closed(None, "not connected", clean=self._closing, by_us=self._closing)
        if self._receiving:
            raise LocalProtocolError("two tasks are reading the same adapter; iterate it from one")
        self._receiving = True
        try:
            item = await inbox.get()
        finally:
            self._receiving = False
        if isinstance(item, Closed) and self._inbox is inbox:
            self._inbox = None
        return item

    async def close(self, code: int = 1000, reason: str = "") -> None:
        """Close with a close frame and wait for the peer (bounded by close_timeout)."""
        self._closing = True
        ws, self._ws = self._ws, None
        if ws is not None:
            try:
                with anyio.move_on_after(self.options.close_timeout + 1.0):
                    await ws.close(code, reason)
            except (OSError, WebSocketException) as exc:  # closing a dead socket is not an error
                log.debug("close failed: %s", exc)
        await self._stop_reader()

    async def _drop_socket(self) -> None:
        ws, self._ws = self._ws, None
        if ws is not None:
            try:
                with anyio.move_on_after(1.0):
                    await ws.close()
            except (OSError, WebSocketException):
                pass
        await self._stop_reader()
        self._inbox = None

    async def _stop_reader(self) -> None:
        """Let the reader put its `Closed`, or cancel it when nobody drains the buffer."""
        task, self._reader = self._reader, None
        if task is None:
            return
        with anyio.move_on_after(1.0):
            await asyncio.shield(task)
        if not task.done():
            task.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await task
        inbox = self._inbox
        if inbox is not None and not inbox.full() and task.cancelled():
            inbox.put_nowait(Closed(None, "closed", clean=True, by_us=True))


def http_to_ws(base_url: str) -> str:
    """``http`` -> ``ws`` and ``https`` -> ``wss``, as the official SDKs derive it."""
    if base_url.startswith("https://"):
        return "wss://" + base_url[len("https://") :]
    if base_url.startswith("http://"):
        return "ws://" + base_url[len("http://") :]
    if base_url.startswith(("ws://", "wss://")):
        return base_url
    raise ConfigurationError(f"base URL must start with http:// or https://, got {base_url!r}")


__all__ = [
    "MAX_MESSAGE_BYTES",
    "SUPPORTS_PROXY",
    "Closed",
    "ConnectTarget",
    "KeepaliveHook",
    "ReconnectPolicy",
    "TargetFactory",
    "Transport",
    "TransportFactory",
    "TransportOptions",
    "WebSocketTransport",
    "http_to_ws",
]
