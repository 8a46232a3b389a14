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
"""

from __future__ import annotations

import json
import logging
from collections import deque
from http import HTTPStatus
from pathlib import Path
from typing import Any

import anyio
from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from echoagent.avatar.stream import StreamEncoder
from echoagent.errors import ToolError
from echoagent.packets import Packet
from echoagent.sinks.replay import default_avatar_bytes, three_d_scripts, web_asset

log = logging.getLogger(__name__)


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
    ) -> None:
        self.host, self.port = host, port
        self.avatar = avatar  # an echoagent.tools AvatarControl, or None (buttons disabled)
        self.actions = list(actions or [])
        self.encoder = StreamEncoder("binary", self.actions)
        # A user's own model (VRM / Mixamo GLB), read once: the page says if it is unusable.
        self.avatar_model = None if avatar_model is None else Path(avatar_model).read_bytes()
        self._clients: set[ServerConnection] = set()
        self._backlog: deque[bytes] = deque(maxlen=backlog_packets)
        self._server: Server | None = None

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}/"

    def _page(self) -> str:
        user = "/avatars/user.vrm" if self.avatar_model is not None else ""
        page = three_d_scripts(web_asset("viewer.html"))
        return page.replace("__USER_AVATAR_URL__", user)

    def _asset(self, path: str) -> tuple[bytes, str] | None:
        if path in ("/", "/index.html"):
            return self._page().encode(), "text/html; charset=utf-8"
        if path == "/avatars/default.vrm":
            return default_avatar_bytes(), "model/gltf-binary"
        if path == "/avatars/user.vrm" and self.avatar_model is not None:
            return self.avatar_model, "model/gltf-binary"
        return None

    def _http(self, connection: ServerConnection, request: Request) -> Response | None:
        path = request.path.split("?")[0]
        if path == "/ws":
            return None  # continue with the websocket handshake
        asset = self._asset(path)
        if asset is not None:
            body, content_type = asset
            headers = Headers({"Content-Type": content_type,
                               "Content-Length": str(len(body)), "Cache-Control": "no-store"})
            return Response(HTTPStatus.OK, "OK", headers, body)
        if path == "/favicon.ico":  # browsers ask; an empty answer keeps the console clean
            return Response(HTTPStatus.NO_CONTENT, "No Content", Headers({"Content-Length": "0"}), b"")
        return connection.respond(HTTPStatus.NOT_FOUND, "not found\n")

    async def start(self) -> LiveViewer:
        self._server = await serve(
            self._handle, self.host, self.port, process_request=self._http,
            max_size=64 * 1024,
        )
        sock = next(iter(self._server.sockets))
        self.port = sock.getsockname()[1]
        return self

    async def _handle(self, ws: ServerConnection) -> None:
        await ws.send(self.encoder.hello())
        for frame in list(self._backlog):
            await ws.send(frame)
        self._clients.add(ws)
        try:
            async for message in ws:
                await ws.send(json.dumps(await self._command(message)))
        except ConnectionClosed:
            pass
        finally:
            self._clients.discard(ws)

    async def _command(self, message: str | bytes) -> dict[str, Any]:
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
        for ws in list(self._clients):
            try:
                await ws.send(message)
            except ConnectionClosed:
                self._clients.discard(ws)

    # -- Sink protocol -------------------------------------------------------------
    async def on_packet(self, packet: Packet) -> None:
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
