"""What both fake servers share: lifecycle, the record of received messages, violations."""

from __future__ import annotations

import contextlib
import json
import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import anyio
import numpy as np
from websockets.asyncio.server import ServerConnection
from websockets.exceptions import ConnectionClosed

from adapters.testing._loopback import HttpRequest, HttpResponse, LoopbackServer
from adapters.testing._script import FloatArray, ProtocolViolation, Script, Turn

log = logging.getLogger(__name__)


@dataclass(slots=True)
class SentAudio:
    """One agent audio message the fake sent, as the 24 kHz float32 it stands for."""

    connection: int
    pcm: FloatArray
    event_id: int | str | None = None
    item_id: str | None = None
    response_id: str | None = None
    stale: bool = False  # sent after the interruption: the client must drop it


@dataclass(slots=True)
class ConnState:
    """Per-socket state of a fake conversation."""

    number: int
    ws: ServerConnection
    send_inbox: Any = None
    recv_inbox: Any = None
    speaking: bool = False
    turn_scope: anyio.CancelScope | None = None
    pending_interrupt: str | None = None
    turn_index: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


class FakeServerBase:
    """Runs on loopback; ``async with`` starts it, ``base_url`` is what the adapter takes.

    Every message the client sent is in ``received`` (parsed JSON, with ``_conn`` set to
    the connection number); every protocol violation is in ``violations``, and leaving the
    ``async with`` raises `ProtocolViolation` if there is any (``check()`` does it early).
    """

    provider = ""

    def __init__(self, script: Script | None, *, chunk_ms: float, speed: float) -> None:
        self.script = script or Script()
        self.chunk_ms = float(chunk_ms)
        self.speed = float(speed)
        self.received: list[dict[str, Any]] = []
        self.violations: list[str] = []
        self.sent_audio: list[SentAudio] = []
        self.connections = 0
        self.http_requests: list[HttpRequest] = []
        self.ws_requests: list[str] = []  # path and query of every websocket handshake
        self.ws_headers: list[dict[str, str]] = []  # its headers (lower-case names)
        self._server: LoopbackServer | None = None
        self._conns: dict[int, ConnState] = {}
        self._changed = anyio.Event()

    # --- lifecycle --------------------------------------------------------------------

    async def __aenter__(self) -> FakeServerBase:
        self._server = LoopbackServer(self._ws_entry, self._http_entry)
        await self._server.__aenter__()
        return self

    async def __aexit__(self, exc_type: object, exc: object, tb: object) -> None:
        for conn in list(self._conns.values()):
            with contextlib.suppress(Exception):
                await conn.ws.close(1001, "fake server shutting down")
        assert self._server is not None
        await self._server.__aexit__(exc_type, exc, tb)
        if exc_type is None:
            self.check()

    @property
    def port(self) -> int:
        assert self._server is not None, "use the fake server inside `async with`"
        return self._server.port

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def check(self) -> None:
        if self.violations:
            raise ProtocolViolation(
                f"{self.provider} fake server saw violations:\n- " + "\n- ".join(self.violations)
            )

    def violation(self, message: str) -> None:
        log.warning("protocol violation: %s", message)
        self.violations.append(message)
        self._notify()

    def _notify(self) -> None:
        self._changed.set()
        self._changed = anyio.Event()

    async def wait_until(self, predicate: Callable[[], bool], timeout: float = 5.0) -> None:
        """Wait until ``predicate()`` holds (re-checked whenever the fake's record changes)."""
        with anyio.fail_after(timeout):
            while not predicate():
                with anyio.move_on_after(0.05):
                    await self._changed.wait()

    def received_of(self, mtype: str) -> list[dict[str, Any]]:
        return [m for m in self.received if m.get("type") == mtype]

    @property
    def active(self) -> ConnState | None:
        return self._conns[max(self._conns)] if self._conns else None

    # --- user input, from the test ----------------------------------------------------

    async def inject_user_speech(self, text: str = "wait, stop") -> None:
        """The user starts talking (barge-in if the agent is speaking); ``text`` is what
        the fake's ASR "heard", which selects the next turn."""
        conn = await self._wait_conn()
        await self._user_input(conn, text, spoken=True)

    async def inject_user_text(self, text: str) -> None:
        conn = await self._wait_conn()
        await self._user_input(conn, text, spoken=False)

    async def drop_connection(self) -> None:
        """Abort the current socket without a close frame (the client sees 1006)."""
        conn = await self._wait_conn()
        conn.ws.transport.abort()

    async def _wait_conn(self) -> ConnState:
        await self.wait_until(lambda: self.active is not None)
        conn = self.active
        assert conn is not None
        return conn

    async def _user_input(self, conn: ConnState, text: str, *, spoken: bool) -> None:
        if conn.speaking and conn.turn_scope is not None:
            conn.pending_interrupt = text
            conn.extra["interrupt_spoken"] = spoken
            conn.turn_scope.cancel()
        else:
            await self._on_user_turn(conn, text, spoken=spoken, interrupted=False)

    # --- hooks for the providers ------------------------------------------------------

    async def _http(self, req: HttpRequest) -> HttpResponse:
        return HttpResponse(404, {"detail": "not found"})

    async def _conversation(self, conn: ConnState) -> None:
        raise NotImplementedError

    async def _on_user_turn(
        self, conn: ConnState, text: str, *, spoken: bool, interrupted: bool
    ) -> None:
        raise NotImplementedError

    # --- plumbing ---------------------------------------------------------------------

    async def _http_entry(self, req: HttpRequest) -> HttpResponse:
        self.http_requests.append(req)
        return await self._http(req)

    async def _ws_entry(self, ws: ServerConnection) -> None:
        self.connections += 1
        if ws.request is not None:
            self.ws_requests.append(ws.request.path)
            self.ws_headers.append({k.lower(): v for k, v in ws.request.headers.raw_items()})
        conn = ConnState(self.connections, ws)
        self._conns[conn.number] = conn
        self._notify()
        try:
            await self._conversation(conn)
        except ConnectionClosed:
            pass
        finally:
            self._conns.pop(conn.number, None)
            self._notify()

    async def send_json(self, conn: ConnState, msg: dict[str, Any]) -> None:
        await conn.ws.send(json.dumps(msg))

    def record(self, conn: ConnState, msg: dict[str, Any]) -> None:
        msg["_conn"] = conn.number
        self.received.append(msg)
        self._notify()

    async def pace(self, ms: float) -> None:
        """Sleep for ``ms`` of audio at ``speed`` times real time."""
        await anyio.sleep(ms / 1000.0 / self.speed)

    def rechunk(self, turn: Turn) -> list[FloatArray]:
        size = max(1, int(round(self.chunk_ms * 24)))
        pieces: list[FloatArray] = []
        buf = np.zeros(0, dtype=np.float32)
        for chunk in turn.chunks():
            buf = np.concatenate([buf, chunk])
            while buf.size >= size:
                pieces.append(buf[:size])
                buf = buf[size:]
        if buf.size:
            pieces.append(buf)
        return pieces
