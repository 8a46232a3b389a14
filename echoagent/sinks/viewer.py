"""`LiveViewer`: a sink that serves a page playing the session live in a browser.

    viewer = LiveViewer(port=8780, avatar=session_avatar_control, actions=[...])
    await viewer.start()          # http://127.0.0.1:8780/
    ... pass it to AvatarSession(sinks=[viewer]) ...

GET / serves the page; /ws is a websocket. The server sends a JSON ``hello`` (skeleton,
blendshape names, actions), then one binary frame per packet:

    uint32 LE header length | header JSON | pad to 4 | float32 positions (frames, J, 3)
    | float32 face (frames, 52) | int16 audio (samples)

and a JSON ``flush`` when packets are dropped after a barge-in (``reset`` when a new
stream starts from seq 0: the page restarts its clock). The page sends JSON
commands back (``send_action``, ``play_music``, ``stop_music``), which go to the
`AvatarControl` the viewer was given; the result comes back as a JSON ``result``.
"""

from __future__ import annotations

import json
import logging
import struct
from collections import deque
from http import HTTPStatus
from typing import Any

import anyio
import numpy as np
from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.errors import ToolError
from echoagent.packets import Packet, describe_event
from echoagent.sinks.replay import web_asset

log = logging.getLogger(__name__)


def encode_packet_frame(packet: Packet) -> bytes:
    """The binary frame of one packet (layout in the module docstring)."""
    from echoagent.motion.fk import forward_kinematics

    positions = forward_kinematics(packet.motion.root_pos, packet.motion.rotations)
    header = {
        "seq": packet.seq,
        "pts": packet.pts,
        "frames": int(positions.shape[0]),
        "samples": int(packet.audio.shape[0]),
        "events": [{"kind": e.type, "text": describe_event(e)} for e in packet.events],
    }
    head = json.dumps(header).encode()
    pad = b"\0" * ((4 - (4 + len(head)) % 4) % 4)
    audio = (np.clip(packet.audio, -1, 1) * 32767).round().astype("<i2")
    return b"".join([
        struct.pack("<I", len(head)), head, pad,
        np.ascontiguousarray(positions, dtype="<f4").tobytes(),
        np.ascontiguousarray(packet.motion.face, dtype="<f4").tobytes(),
        audio.tobytes(),
    ])


class LiveViewer:
    """Sink + tiny web server. Late joiners get the last few seconds of packets."""

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 8780,
        avatar: Any = None,
        actions: list[str] | None = None,
        backlog_packets: int = 8,
    ) -> None:
        self.host, self.port = host, port
        self.avatar = avatar  # an echoagent.tools AvatarControl, or None (buttons disabled)
        self.actions = list(actions or [])
        self._clients: set[ServerConnection] = set()
        self._backlog: deque[bytes] = deque(maxlen=backlog_packets)
        self._server: Server | None = None

    @property
    def url(self) -> str:
        return f"http://{self.host}:{self.port}/"

    def _hello(self) -> str:
        from echoagent.motion.face import ARKIT_BLENDSHAPES
        from echoagent.motion.skeleton import JOINT_NAMES, PARENTS

        return json.dumps({
            "type": "hello", "names": list(JOINT_NAMES), "parents": list(PARENTS),
            "blendshapes": list(ARKIT_BLENDSHAPES), "fps": FPS, "sample_rate": SAMPLE_RATE,
            "actions": self.actions,
        })

    def _page(self) -> str:
        return web_asset("viewer.html").replace("/*__AVATAR_JS__*/", web_asset("avatar.js"))

    def _http(self, connection: ServerConnection, request: Request) -> Response | None:
        path = request.path.split("?")[0]
        if path == "/ws":
            return None  # continue with the websocket handshake
        if path in ("/", "/index.html"):
            body = self._page().encode()
            headers = Headers({"Content-Type": "text/html; charset=utf-8",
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
        await ws.send(self._hello())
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
        frame = encode_packet_frame(packet)
        self._backlog.append(frame)
        await self._broadcast(frame)

    async def on_flush(self, from_seq: int) -> None:
        self._backlog.clear()
        await self._broadcast(json.dumps({"type": "flush", "from_seq": from_seq}))

    async def wait_for_client(self, timeout: float) -> bool:
        """Wait until a page is connected (True) or ``timeout`` seconds pass (False)."""
        with anyio.move_on_after(timeout):
            while not self._clients:
                await anyio.sleep(0.05)
        return bool(self._clients)

    async def reset(self) -> None:
        """A new stream starts at seq 0 (e.g. the next client of `echoagent serve`)."""
        self._backlog.clear()
        await self._broadcast(json.dumps({"type": "reset"}))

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


__all__ = ["LiveViewer", "encode_packet_frame"]
