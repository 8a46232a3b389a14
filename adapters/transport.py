"""The one websocket transport every adapter runs its translator over.

It knows nothing about any provider's messages: it opens a socket (URL and headers come
from a callback, so a private ElevenLabs agent can fetch a fresh signed URL for every
attempt), sends and receives text frames, keeps the socket alive with websocket pings,
reconnects with exponential backoff and jitter when told to, and closes cleanly. Every
websockets / OS exception is turned into an ``echoagent.errors`` exception at this
boundary, with the original kept as ``__cause__``.

websockets' asyncio implementation runs fine under anyio's asyncio backend, which is what
echoagent uses; the trio backend is not supported by this transport.
"""

from __future__ import annotations

import logging
from collections.abc import Awaitable, Callable, Mapping
from dataclasses import dataclass, field
from typing import Literal

import anyio
import websockets
from websockets.asyncio.client import ClientConnection
from websockets.exceptions import (
    ConcurrencyError,
    ConnectionClosed,
    ConnectionClosedOK,
    InvalidHandshake,
    InvalidStatus,
    InvalidURI,
    WebSocketException,
)

from echoagent.errors import (
    AuthenticationError,
    ConfigurationError,
    ConnectionError_,
    LocalProtocolError,
)
from echoagent.reconnect import ReconnectPolicy, retry

log = logging.getLogger(__name__)

MAX_MESSAGE_BYTES = 16 * 1024 * 1024
"""Both official SDKs raise websockets' 1 MiB default to 16 MiB (ElevenLabs PR #482)."""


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
    proxy: str | Literal[True] | None = None


TargetFactory = Callable[[], Awaitable[ConnectTarget]]


class WebSocketTransport:
    """One logical connection to a voice agent, possibly over several sockets."""

    def __init__(self, target: TargetFactory, options: TransportOptions | None = None) -> None:
        self._target = target
        self.options = options or TransportOptions()
        self._ws: ClientConnection | None = None
        self._closing = False
        self.connects = 0  # successful socket opens, for observability/tests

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
        try:
            with anyio.fail_after(opts.open_timeout + 1.0):
                ws = await websockets.connect(
                    target.url,
                    additional_headers=dict(target.headers),
                    compression=None,  # base64 PCM does not compress; SDKs turn it off too
                    max_size=opts.max_size,
                    open_timeout=opts.open_timeout,
                    ping_interval=opts.ping_interval,
                    ping_timeout=opts.ping_timeout,
                    close_timeout=opts.close_timeout,
                    proxy=opts.proxy,
                    user_agent_header="echoagent",
                )
        except InvalidStatus as exc:
            status = exc.response.status_code
            if status in (401, 403):
                raise AuthenticationError(
                    f"{_redact(target.url)} refused the credentials (HTTP {status})"
                ) from exc
            raise ConnectionError_(
                f"{_redact(target.url)} rejected the websocket (HTTP {status})"
            ) from exc
        except InvalidURI as exc:
            raise ConfigurationError(f"invalid websocket URL {_redact(target.url)!r}") from exc
        except (InvalidHandshake, WebSocketException) as exc:
            raise ConnectionError_(
                f"websocket handshake with {_redact(target.url)} failed: {exc}"
            ) from exc
        except (OSError, TimeoutError) as exc:
            raise ConnectionError_(f"could not connect to {_redact(target.url)}: {exc}") from exc
        self._ws = ws
        self.connects += 1
        log.debug("connected to %s", _redact(target.url))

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
        ws = self._ws
        if ws is None:
            return Closed(None, "not connected", clean=self._closing, by_us=self._closing)
        try:
            return await ws.recv()
        except ConcurrencyError as exc:
            raise LocalProtocolError("two tasks are reading the same adapter; iterate it from one") from exc
        except ConnectionClosed as exc:
            rcvd = exc.rcvd
            code = rcvd.code if rcvd is not None else None
            reason = rcvd.reason if rcvd is not None else "connection lost without a close frame"
            clean = isinstance(exc, ConnectionClosedOK) or self._closing
            self._ws = None
            return Closed(code, reason, clean=clean, by_us=self._closing)
        except (OSError, WebSocketException) as exc:
            self._ws = None
            return Closed(None, f"receive failed: {exc}", clean=False, by_us=self._closing)

    async def close(self, code: int = 1000, reason: str = "") -> None:
        """Close with a close frame and wait for the peer (bounded by close_timeout)."""
        self._closing = True
        ws, self._ws = self._ws, None
        if ws is None:
            return
        try:
            with anyio.move_on_after(self.options.close_timeout + 1.0):
                await ws.close(code, reason)
        except (OSError, WebSocketException) as exc:  # closing a dead socket is not an error
            log.debug("close failed: %s", exc)

    async def _drop_socket(self) -> None:
        ws, self._ws = self._ws, None
        if ws is not None:
            try:
                with anyio.move_on_after(1.0):
                    await ws.close()
            except (OSError, WebSocketException):
                pass


def _redact(url: str) -> str:
    """Hide query strings (signed URLs carry credentials) in messages and logs."""
    return url.split("?", 1)[0]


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
    "Closed",
    "ConnectTarget",
    "ReconnectPolicy",
    "TargetFactory",
    "TransportOptions",
    "WebSocketTransport",
    "http_to_ws",
]
