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
import struct
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from http import HTTPStatus
from typing import Any

import anyio
import numpy as np
from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.datastructures import Headers
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

from echoagent.constants import FPS, SAMPLE_RATE, step_pts
from echoagent.errors import ConfigurationError, ToolError
from echoagent.handshake import TOKEN_COOKIE, HandshakePolicy, constant_time_equal, is_loopback
from echoagent.packets import ActionStarted, Packet, describe_event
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
            return self.policy.refuse(connection, request)  # None: go on with the handshake
        if path in ("/", "/index.html"):
            return self._serve_page(connection, request)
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


class _TapSession:
    def __init__(self, tap: ViewerTap, inner: Any) -> None:
        self.tap, self.inner, self.seq = tap, inner, 0

    @property
    def steps_done(self) -> int:
        return int(self.inner.steps_done)

    async def step(self, audio: Any, control: Any = None) -> Any:
        if self.tap.current is self:
            control = self.tap._inject(control)
        chunk = await self.inner.step(audio, control)
        if self.tap.current is self:
            events = (self.tap.started_event(control.exemplar.name, self.seq)
                      if control is not None and control.exemplar is not None
                      and control.exemplar.name != self.tap.last_action else None)
            if control is not None and control.exemplar is not None:
                self.tap.last_action = control.exemplar.name
            packet = Packet(self.seq, step_pts(self.seq), np.asarray(audio, np.float32), chunk,
                            (events,) if events else ())
            await self.tap.viewer.on_packet(packet)
        self.seq += 1
        return chunk

    async def rollback(self, n_steps: int) -> None:
        await self.inner.rollback(n_steps)
        self.seq -= n_steps
        if self.tap.current is self:
            await self.tap.viewer.on_flush(self.seq)

    async def close(self) -> None:
        await self.inner.close()


class ViewerTap:
    """A `MotionGenerator` that shows what it generates in a `LiveViewer`.

    For ``echoagent serve --viewer``: the server's generator is wrapped, and the newest
    client session plays in the page (its input audio and the motion made from it).

        viewer = await LiveViewer(port=8780).start()
        server = MotionServer(ViewerTap(LocalGenerator(), viewer), port=8765)
    """

    def __init__(self, inner: Any, viewer: LiveViewer, actions: Any = None) -> None:
        self.inner = inner
        self.viewer = viewer
        self.current: _TapSession | None = None
        self.last_action: str | None = None
        self.actions = actions  # an echoagent.tools.ActionLibrary (default: the registry's)
        self._exemplars: dict[str, Any] = {}
        self._injected: tuple[Any, int | None] | None = None  # (exemplar, steps left or None)

    # -- AvatarControl, for the viewer's buttons ------------------------------------
    # The page's action buttons inject an exemplar into the newest session's next steps
    # (when its client sends no action of its own); a gesture for its duration, a posture
    # until replaced. Music is mixed by the client session, which the server never sees.

    async def send_action(self, action: str) -> dict[str, Any]:
        import math

        from echoagent.constants import STEP_SECONDS
        from echoagent.errors import ToolError
        from echoagent.motion.exemplars import load_exemplar

        if self.actions is None:
            from echoagent.tools import default_registry

            self.actions = default_registry().actions
        spec = self.actions.get(action)
        if spec is None:
            raise ToolError(f"unknown action {action!r}; known: {', '.join(self.actions.names())}")
        if action not in self._exemplars:
            self._exemplars[action] = await self.inner.encode_exemplar(action, load_exemplar(spec.exemplar))
        steps = None if spec.kind == "posture" else max(1, math.ceil(spec.duration_s / STEP_SECONDS))
        self._injected = (self._exemplars[action], steps)
        return {"status": "started", "action": action, "kind": spec.kind}

    async def play_music(self, title: str | None = None) -> dict[str, Any]:
        from echoagent.errors import ToolError

        raise ToolError("music is mixed by the client session; the motion server only hears its audio")

    async def stop_music(self) -> dict[str, Any]:
        return await self.play_music()

    def started_event(self, action: str, seq: int) -> ActionStarted:
        spec = self.actions.get(action) if self.actions is not None else None
        kind = spec.kind if spec is not None else "gesture"
        return ActionStarted(action, kind, seq)

    def _inject(self, control: Any) -> Any:
        from echoagent.generator.base import Control

        if self._injected is None or (control is not None and control.exemplar is not None):
            return control
        exemplar, left = self._injected
        if left is not None:
            self._injected = (exemplar, left - 1) if left > 1 else None
        return Control(exemplar=exemplar, reset=bool(control is not None and control.reset))

    @property
    def info(self) -> Any:
        return self.inner.info

    async def open(self, config: Any = None) -> _TapSession:
        session = _TapSession(self, await self.inner.open(config))
        self.current = session
        self.last_action = None
        await self.viewer.reset()
        return session

    async def encode_exemplar(self, name: str, clip: Any) -> Any:
        return await self.inner.encode_exemplar(name, clip)

    async def aclose(self) -> None:
        await self.inner.aclose()


__all__ = ["LiveViewer", "ViewerTap", "encode_packet_frame"]
