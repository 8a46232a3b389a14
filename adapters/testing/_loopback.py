"""A loopback server that answers plain HTTP and websockets on one port.

websockets' HTTP parser refuses request bodies (the OpenAI client-secret call is a POST
with JSON), so a small front listener reads each request head itself: a websocket
upgrade is piped byte for byte to an inner websockets server, anything else is answered
by a JSON handler. Both run on anyio (asyncio backend).
"""

from __future__ import annotations

import contextlib
import json
import logging
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any
from urllib.parse import parse_qs, urlsplit

import anyio
import anyio.abc
from websockets.asyncio.server import Server, ServerConnection, serve

log = logging.getLogger(__name__)

MAX_HEAD = 64 * 1024
MAX_BODY = 1024 * 1024


@dataclass(slots=True)
class HttpRequest:
    method: str
    path: str
    query: dict[str, str]
    headers: dict[str, str]  # lower-case names
    body: bytes = b""

    def json(self) -> Any:
        return json.loads(self.body or b"null")


@dataclass(slots=True)
class HttpResponse:
    status: int
    body: Any = None
    headers: dict[str, str] = field(default_factory=dict)


HttpHandler = Callable[[HttpRequest], Awaitable[HttpResponse]]
WsHandler = Callable[[ServerConnection], Awaitable[None]]

_REASONS = {
    200: "OK",
    400: "Bad Request",
    401: "Unauthorized",
    403: "Forbidden",
    404: "Not Found",
    405: "Method Not Allowed",
    500: "Internal Server Error",
}


def parse_head(head: bytes) -> HttpRequest:
    lines = head.decode("latin-1").split("\r\n")
    method, target, _version = lines[0].split(" ", 2)
    headers: dict[str, str] = {}
    for line in lines[1:]:
        if ":" in line:
            name, value = line.split(":", 1)
            headers[name.strip().lower()] = value.strip()
    parts = urlsplit(target)
    query = {k: v[-1] for k, v in parse_qs(parts.query, keep_blank_values=True).items()}
    return HttpRequest(method.upper(), parts.path, query, headers)


class LoopbackServer:
    """``async with LoopbackServer(ws_handler, http_handler) as srv``: ``srv.port``."""

    def __init__(
        self, ws_handler: WsHandler, http_handler: HttpHandler, *, max_size: int = 16 * 1024 * 1024
    ) -> None:
        self._ws_handler = ws_handler
        self._http_handler = http_handler
        self._max_size = max_size
        self._stack = contextlib.AsyncExitStack()
        self.port = 0
        self.inner_port = 0
        self._inner: Server | None = None

    async def __aenter__(self) -> LoopbackServer:
        try:
            self._inner = await self._stack.enter_async_context(
                serve(
                    self._ws_handler,
                    "127.0.0.1",
                    0,
                    max_size=self._max_size,
                    compression=None,
                    ping_interval=None,
                )
            )
            self.inner_port = self._inner.sockets[0].getsockname()[1]
            listener = await anyio.create_tcp_listener(local_host="127.0.0.1", local_port=0)
            self._stack.push_async_callback(listener.aclose)
            self.port = listener.extra(anyio.abc.SocketAttribute.local_port)
            tg = await self._stack.enter_async_context(anyio.create_task_group())
            self._stack.callback(tg.cancel_scope.cancel)
            tg.start_soon(listener.serve, self._handle)
        except BaseException:
            await self._stack.aclose()
            raise
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self._stack.aclose()

    async def _handle(self, client: anyio.abc.SocketStream) -> None:
        async with client:
            buf = b""
            try:
                while b"\r\n\r\n" not in buf:
                    chunk = await client.receive()
                    buf += chunk
                    if len(buf) > MAX_HEAD:
                        return
            except (anyio.EndOfStream, anyio.BrokenResourceError, OSError):
                return
            head, _, rest = buf.partition(b"\r\n\r\n")
            try:
                req = parse_head(head)
            except ValueError:
                await client.send(
                    b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"
                )
                return
            if req.headers.get("upgrade", "").lower() == "websocket":
                await self._pipe(client, head + b"\r\n\r\n" + rest)
                return
            await self._serve_http(client, req, rest)

    async def _serve_http(
        self, client: anyio.abc.SocketStream, req: HttpRequest, rest: bytes
    ) -> None:
        try:
            length = int(req.headers.get("content-length", "0") or 0)
        except ValueError:
            length = -1
        if length < 0 or length > MAX_BODY:
            await client.send(
                b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\nConnection: close\r\n\r\n"
            )
            return
        body = rest
        try:
            while len(body) < length:
                body += await client.receive()
        except (anyio.EndOfStream, anyio.BrokenResourceError, OSError):
            return
        req.body = body[:length]
        try:
            resp = await self._http_handler(req)
        except Exception:
            log.exception("fake server HTTP handler failed")
            resp = HttpResponse(500, {"error": "fake server handler failed"})
        payload = b"" if resp.body is None else json.dumps(resp.body).encode()
        lines = [
            f"HTTP/1.1 {resp.status} {_REASONS.get(resp.status, 'Status')}",
            "Content-Type: application/json",
            f"Content-Length: {len(payload)}",
            "Connection: close",
        ]
        lines += [f"{k}: {v}" for k, v in resp.headers.items()]
        with contextlib.suppress(anyio.BrokenResourceError, OSError):
            await client.send(("\r\n".join(lines) + "\r\n\r\n").encode() + payload)

    async def _pipe(self, client: anyio.abc.SocketStream, first: bytes) -> None:
        try:
            inner = await anyio.connect_tcp("127.0.0.1", self.inner_port)
        except OSError:
            return
        async with inner:
            await inner.send(first)

            async def pump(
                src: anyio.abc.SocketStream, dst: anyio.abc.SocketStream, scope: anyio.CancelScope
            ) -> None:
                try:
                    while True:
                        await dst.send(await src.receive())
                except (
                    anyio.EndOfStream,
                    anyio.BrokenResourceError,
                    anyio.ClosedResourceError,
                    OSError,
                ):
                    pass
                finally:
                    scope.cancel()  # one side ended: end the other

            async with anyio.create_task_group() as tg:
                tg.start_soon(pump, client, inner, tg.cancel_scope)
                tg.start_soon(pump, inner, client, tg.cancel_scope)
