"""`LiveViewer`: a sink that serves a page playing the session live in a browser.

    viewer = LiveViewer(port=8780, avatar=session_avatar_control, actions=[...])
    await viewer.start()          # http://127.0.0.1:8780/
    ... pass it to AvatarSession(sinks=[viewer]) ...

GET / serves the page (three.js and the avatar renderer inlined), /avatars/default.vrm
the default avatar and /avatars/user.vrm the model given as ``avatar_model``; /ws is a
websocket carrying the renderer stream (``docs/avatar-stream.md``, binary encoding): a
``hello`` (skeleton with rest offsets, blendshape names, actions), one binary frame per
packet (hips position, local joint rotations, ARKit weights, audio, events), ``flush``
when packets are dropped after a barge-in and ``reset`` when a new stream starts from
seq 0 (the page restarts its clock). The page sends JSON commands back (``send_action``,
``play_music``, ``stop_music``), which go to the `AvatarControl` the viewer was given;
the result comes back as a JSON ``result``.

Who may connect (``echoagent.handshake``): a handshake from a web page whose origin is
neither the viewer's own page nor in ``allow_origins`` is refused (HTTP 403); a client
without ``Origin`` may watch. Commands are taken only from the viewer's own page. Bound
beyond loopback, a ``token`` is required for everything (the page gets it as an HttpOnly
cookie when opened as ``/?token=...``).

A page that stops reading cannot hold the session up: each client has a bounded queue
(``client_queue`` frames); when it is full the oldest frame is dropped and counted
(``dropped_frames``), and a client that keeps falling behind is disconnected.
"""

from __future__ import annotations

import contextlib
import json
import logging
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from http import HTTPStatus
from pathlib import Path
from typing import Any

import anyio
from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from echoagent.avatar.stream import StreamEncoder
from echoagent.constants import StepSize
from echoagent.errors import ConfigurationError, ToolError
from echoagent.handshake import TOKEN_COOKIE, HandshakePolicy, constant_time_equal, is_loopback
from echoagent.packets import Packet
from echoagent.sinks.replay import default_avatar_bytes, three_d_scripts, web_asset

log = logging.getLogger(__name__)


@dataclass
class _Client:
    """One connected page: its send queue (bounded) and what it may do."""

    ws: ServerConnection
    may_command: bool
    queue: deque[str | bytes] = field(default_factory=deque)
    ready: anyio.Event = field(default_factory=anyio.Event)
    dropped: int = 0


class LiveViewer:
    """Sink + tiny web server. Late joiners get the last few seconds of packets."""

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 8780,
        avatar: Any = None,
        actions: list[str] | None = None,
        backlog_packets: int = 8,
        avatar_model: str | Path | None = None,
        *,
        token: str | None = None,
        allow_origins: Sequence[str] = (),
        client_queue: int = 32,
        max_clients: int = 16,
    ) -> None:
        if not token and not is_loopback(host):
            raise ConfigurationError(f"refusing to serve the live viewer on {host!r} without a "
                                     "token (only loopback addresses may run without one)")
        self.host, self.port = host, port
        self.avatar = avatar  # an echoagent.tools AvatarControl, or None (buttons disabled)
        self.actions = list(actions or [])
        self.encoder = StreamEncoder("binary", self.actions)
        # A user's own model (VRM / Mixamo GLB), read once: the page says if it is unusable.
        self.avatar_model = None if avatar_model is None else Path(avatar_model).read_bytes()
        self.token = token or None
        self.policy = HandshakePolicy(host, serves_page=True, allow_origins=allow_origins,
                                      token=self.token)
        self.client_queue = client_queue
        self.max_clients = max_clients
        self.dropped_frames = 0  # frames a slow page never got (its queue was full)
        self.slow_disconnects = 0
        self._clients: dict[ServerConnection, _Client] = {}
        self._backlog: deque[bytes] = deque(maxlen=backlog_packets)
        self._server: Server | None = None

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}/"

    def _hello(self) -> str:
        return self.encoder.hello()

    def _page(self) -> str:
        user = "/avatars/user.vrm" if self.avatar_model is not None else ""
        page = three_d_scripts(web_asset("viewer.html"))
        return page.replace("__USER_AVATAR_URL__", user)

    def _model(self, path: str) -> bytes | None:
        if path == "/avatars/default.vrm":
            return default_avatar_bytes()
        if path == "/avatars/user.vrm":
            return self.avatar_model
        return None

    def _http(self, connection: ServerConnection, request: Request) -> Response | None:
        path = request.path.split("?")[0]
        if path == "/ws":
            return self.policy.refuse(connection, request)  # None: go on with the handshake
        if path in ("/", "/index.html"):
            return self._serve_page(connection, request)
        model = self._model(path)
        if model is not None:
            if not self.policy.token_ok(request):  # the page fetches it with its cookie
                return connection.respond(HTTPStatus.UNAUTHORIZED, "token required\n")
            headers = Headers({"Content-Type": "model/gltf-binary",
                               "Content-Length": str(len(model)), "Cache-Control": "no-store"})
            return Response(HTTPStatus.OK, "OK", headers, model)
        if path == "/favicon.ico":  # browsers ask; an empty answer keeps the console clean
            return Response(HTTPStatus.NO_CONTENT, "No Content", Headers({"Content-Length": "0"}), b"")
        return connection.respond(HTTPStatus.NOT_FOUND, "not found\n")

    def _serve_page(self, connection: ServerConnection, request: Request) -> Response:
        if not self.policy.token_ok(request):
            return connection.respond(HTTPStatus.UNAUTHORIZED,
                                      "open this page as /?token=<the viewer's token>\n")
        body = self._page().encode()
        headers = Headers({"Content-Type": "text/html; charset=utf-8",
                           "Content-Length": str(len(body)), "Cache-Control": "no-store",
                           "Referrer-Policy": "no-referrer"})  # the ?token= stays here
        given = self.policy.given_token(request)
        if self.token is not None and given is not None and constant_time_equal(given, self.token):
            headers["Set-Cookie"] = (f"{TOKEN_COOKIE}={self.token}; HttpOnly; SameSite=Strict; "
                                     "Path=/")
        return Response(HTTPStatus.OK, "OK", headers, body)

    async def start(self) -> LiveViewer:
        self._server = await serve(
            self._handle, self.host, self.port, process_request=self._http,
            max_size=64 * 1024,
        )
        sock = next(iter(self._server.sockets))
        self.port = sock.getsockname()[1]
        return self

    @property
    def clients(self) -> int:
        return len(self._clients)

    async def _handle(self, ws: ServerConnection) -> None:
        if len(self._clients) >= self.max_clients:
            with contextlib.suppress(ConnectionClosed):
                await ws.close(1013, "too many viewers; try again later")
            return
        assert ws.request is not None
        client = _Client(ws, may_command=self.policy.is_own_page(ws.request))
        client.queue.append(self._hello())
        client.queue.extend(self._backlog)
        client.ready.set()
        self._clients[ws] = client
        try:
            async with anyio.create_task_group() as tg:
                tg.start_soon(self._write, client, tg.cancel_scope)
                await self._read(client)
                tg.cancel_scope.cancel()
        finally:
            self._clients.pop(ws, None)

    async def _read(self, client: _Client) -> None:
        with contextlib.suppress(ConnectionClosed):
            async for message in client.ws:
                reply = await self._command(message, own_page=client.may_command)
                self._enqueue(client, json.dumps(reply))

    async def _write(self, client: _Client, scope: anyio.CancelScope) -> None:
        """Send a client's queue in order; only this client waits on its socket."""
        try:
            while True:
                await client.ready.wait()
                while client.queue:
                    await client.ws.send(client.queue.popleft())
                client.ready = anyio.Event()
        except ConnectionClosed:
            scope.cancel()

    def _enqueue(self, client: _Client, message: str | bytes) -> None:
        if len(client.queue) >= self.client_queue:
            client.queue.popleft()  # the oldest frame: the page is behind anyway
            client.dropped += 1
            self.dropped_frames += 1
            if client.dropped >= 4 * self.client_queue:  # it is not reading at all
                self.slow_disconnects += 1
                log.warning("live viewer: a page stopped reading (%d frames dropped); "
                            "disconnecting it", client.dropped)
                client.queue.clear()
                client.ws.transport.abort()  # a close handshake would wait on it too
                self._clients.pop(client.ws, None)
                return
        client.queue.append(message)
        client.ready.set()

    async def _command(self, message: str | bytes, *, own_page: bool) -> dict[str, Any]:
        if not own_page:
            return {"type": "result", "ok": False,
                    "content": "commands are taken only from the viewer's own page"}
        try:
            cmd = json.loads(message)
            kind = cmd["type"]
        except (ValueError, KeyError, TypeError):
            return {"type": "result", "ok": False, "content": "commands are JSON objects with a type"}
        if self.avatar is None:
            return {"type": "result", "ok": False, "content": "this viewer is read-only"}
        try:
            if kind == "send_action":
                out = await self.avatar.send_action(str(cmd.get("action", "")))
            elif kind == "play_music":
                out = await self.avatar.play_music(cmd.get("title"))
            elif kind == "stop_music":
                out = await self.avatar.stop_music()
            else:
                return {"type": "result", "ok": False, "content": f"unknown command {kind!r}"}
        except ToolError as err:
            return {"type": "result", "ok": False, "content": str(err)}
        return {"type": "result", "ok": True, "content": json.dumps(out, default=str)}

    async def _broadcast(self, message: str | bytes) -> None:
        """Queue ``message`` for every page; never waits on a page's socket."""
        for client in list(self._clients.values()):
            self._enqueue(client, message)

    # -- Sink protocol -------------------------------------------------------------
    async def on_packet(self, packet: Packet) -> None:
        self.encoder.step = StepSize(packet.motion.num_frames)  # the hello of later pages
        frame = self.encoder.packet(packet)
        self._backlog.append(frame)
        await self._broadcast(frame)

    async def on_flush(self, from_seq: int) -> None:
        self._backlog.clear()
        await self._broadcast(self.encoder.flush(from_seq))

    async def wait_for_client(self, timeout: float) -> bool:
        """Wait until a page is connected (True) or ``timeout`` seconds pass (False)."""
        with anyio.move_on_after(timeout):
            while not self._clients:
                await anyio.sleep(0.05)
        return bool(self._clients)

    async def reset(self) -> None:
        """A new stream starts at seq 0 (e.g. the next client of `echoagent serve`)."""
        self._backlog.clear()
        await self._broadcast(self.encoder.reset())

    async def close(self) -> None:
        if self._server is not None:
            self._server.close()
            await self._server.wait_closed()
            self._server = None


def __getattr__(name: str) -> Any:
    if name == "ViewerTap":  # moved: it wraps a generator, it is not a sink
        import warnings

        from echoagent.tap import ViewerTap

        warnings.warn("echoagent.sinks.viewer.ViewerTap moved to echoagent.tap.ViewerTap",
                      DeprecationWarning, stacklevel=2)
        return ViewerTap
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = ["LiveViewer"]
