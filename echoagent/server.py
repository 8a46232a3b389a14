"""`MotionServer`: serve a `MotionGenerator` over websockets (``echoagent serve``).

One websocket = one generator session (plus exemplar tokenizing). The wire protocol is
``echoagent.protocol`` (documented in ``docs/protocol.md``). Per-connection limits bound
message size, step rate and idle time; a bad message gets an ``error`` frame and the
connection lives on. A bearer token (``Authorization: Bearer <token>``) is checked in
constant time during the HTTP handshake; binding to anything but loopback without a token
is refused. A handshake that carries an ``Origin`` (a web page) is refused unless that
origin is in ``allow_origins`` (``echoagent.handshake``). With ``ssl`` (an
`ssl.SSLContext`, from ``--certfile``/``--keyfile``) it serves ``wss://``. `shutdown` stops accepting, lets in-flight steps finish and closes every
connection with code 1012 (service restart) so clients reconnect.

websockets' asyncio implementation runs under anyio's asyncio backend.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import os
import ssl as _ssl
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from http import HTTPStatus
from typing import Any, Protocol

import anyio
import numpy as np
from websockets.asyncio.server import Server, ServerConnection, serve
from websockets.exceptions import ConnectionClosed
from websockets.http11 import Request, Response

import echoagent
from echoagent import protocol as p
from echoagent.constants import SAMPLES_PER_STEP
from echoagent.errors import ConfigurationError, EchoAgentError, RemoteProtocolError
from echoagent.generator.base import GeneratorSession, MotionGenerator
from echoagent.handshake import HandshakePolicy, constant_time_equal, is_loopback

log = logging.getLogger("echoagent.server")

TOKEN_ENV = "ECHOAGENT_TOKEN"


@dataclass(frozen=True)
class ServerLimits:
    max_message_bytes: int = 2 * 1024 * 1024  # larger frames get a too_large error
    max_steps_per_second: float = 60.0  # sustained; bursts up to one second's worth
    idle_timeout: float = 120.0  # seconds without a message before the server hangs up
    max_sessions: int = 64


def server_ssl_context(certfile: str, keyfile: str | None = None) -> _ssl.SSLContext:
    """A TLS server context from a PEM certificate (chain) and its key."""
    try:
        context = _ssl.create_default_context(_ssl.Purpose.CLIENT_AUTH)
        context.load_cert_chain(certfile, keyfile)
    except (OSError, _ssl.SSLError) as err:
        raise ConfigurationError(f"cannot load the TLS certificate {certfile!r} / key "
                                 f"{keyfile!r}: {err}") from err
    return context


def check_bind(host: str, token: str | None) -> None:
    """Refuse to expose the server beyond loopback without a token."""
    if not token and not is_loopback(host):
        raise ConfigurationError(
            f"refusing to listen on {host!r} without a token: pass --token or set "
            f"{TOKEN_ENV} (only loopback addresses may run without one)"
        )


def bearer_refusal(header: str, token: str | None) -> HTTPStatus | None:
    """The HTTP status that refuses a handshake with this ``Authorization`` header, or None
    when it may go on: no token configured, or ``Bearer <token>`` matching (constant time).
    A missing header is 401, a wrong one 403. Every front end of the server uses it."""
    if token is None:
        return None
    scheme, _, given = header.partition(" ")
    if scheme.lower() == "bearer" and constant_time_equal(given.strip(), token):
        return None
    return HTTPStatus.FORBIDDEN if header else HTTPStatus.UNAUTHORIZED


class Connection(Protocol):
    """What the session loop needs of an accepted websocket: websockets' own connection,
    or an adapter over another server's (``echoagent.serve_ray`` wraps Starlette's).
    ``recv`` and ``send`` raise `websockets.exceptions.ConnectionClosed` once the peer is
    gone."""

    async def recv(self) -> str | bytes: ...

    async def send(self, message: str | bytes) -> None: ...

    async def close(self, code: int = 1000, reason: str = "") -> None: ...


@dataclass
class _Conn:
    id: int
    ws: Connection
    session: GeneratorSession | None = None
    busy: bool = False
    tokens: float = 0.0
    refilled: float = 0.0
    steps: int = 0
    closing: bool = False  # the client sent "close"
    step_samples: int = SAMPLES_PER_STEP  # the open session's step (its config.step_frames)


class MotionServer:
    """Serve ``generator`` on ``ws://host:port/``. ``port=0`` picks a free port.

        async with MotionServer(LocalGenerator(), port=0) as server:
            gen = RemoteGenerator(server.url)
    """

    def __init__(
        self,
        generator: MotionGenerator,
        *,
        host: str = "127.0.0.1",
        port: int = 8765,
        token: str | None = None,
        limits: ServerLimits | None = None,
        allow_origins: Sequence[str] = (),
        ssl: _ssl.SSLContext | None = None,
    ) -> None:
        check_bind(host, token)
        self.generator = generator
        self.host = host
        self.port = port
        self.token = token or None
        self.limits = limits or ServerLimits()
        self.ssl = ssl
        self.policy = HandshakePolicy(host, serves_page=False, allow_origins=allow_origins,
                                      token=self.token)
        self._server: Server | None = None
        self._conns: dict[int, _Conn] = {}
        self._ids = itertools.count(1)
        self._draining = False
        self._done = anyio.Event()
        self.steps_served = 0
        self.errors_sent = 0

    @property
    def url(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"{'wss' if self.ssl is not None else 'ws'}://{host}:{self.port}/"

    @property
    def sessions(self) -> int:
        return len(self._conns)

    async def __aenter__(self) -> MotionServer:
        await self.start()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.shutdown()

    async def start(self) -> None:
        self._server = await serve(
            self._handle,
            self.host,
            self.port,
            process_request=self._authorize,
            max_size=self.limits.max_message_bytes * 4,  # hard cap; above the soft limit
            compression=None,
            server_header=f"echoagent/{echoagent.__version__}",
            ssl=self.ssl,
        )
        sock = next(iter(self._server.sockets))
        self.port = int(sock.getsockname()[1])
        log.info("motion server listening on %s (generator %s)", self.url, self.generator.info.name)

    async def serve_forever(self) -> None:
        await self._done.wait()

    async def shutdown(self, timeout: float = 10.0) -> None:
        """Stop accepting, finish in-flight steps, close every connection (1012)."""
        if self._server is None:
            return
        server, self._server = self._server, None
        server.close(close_connections=False)
        await self.drain(timeout)
        await server.wait_closed()
        self._done.set()

    async def drain(self, timeout: float = 10.0) -> None:
        """Refuse new connections, let in-flight steps finish and close every connection
        with 1012 (service restart) so its client reconnects elsewhere. `shutdown` does
        this after it stops listening; a front end that owns no listener (a Ray Serve
        replica going away) calls it directly."""
        self._draining = True
        for conn in list(self._conns.values()):
            if not conn.busy:
                await _close(conn.ws, 1012, "server shutting down")
        with anyio.move_on_after(timeout):
            while self._conns:
                await anyio.sleep(0.01)
        for conn in list(self._conns.values()):
            await _close(conn.ws, 1012, "server shutting down")

    # --- handshake --------------------------------------------------------------------

    def _authorize(self, connection: ServerConnection, request: Request) -> Response | None:
        refusal = self.policy.refuse(connection, request)
        if refusal is not None:
            log.info("refused a handshake from %s: %s", connection.remote_address,
                     refusal.body.decode(errors="replace").strip())
        return refusal

    # --- one connection ---------------------------------------------------------------

    async def serve_connection(self, ws: Connection) -> None:
        """Run the protocol on one accepted websocket until it ends (hello, requests,
        limits, session cleanup). The websockets listener calls it for each connection;
        another front end (``echoagent.serve_ray``) calls it after its own handshake and
        token check (`bearer_refusal`)."""
        await self._handle(ws)

    async def _handle(self, ws: Connection) -> None:
        if self._draining:
            await _close(ws, 1012, "server shutting down")
            return
        if len(self._conns) >= self.limits.max_sessions:
            await self._send_error(ws, p.TOO_MANY_SESSIONS, "the server is at its session limit")
            await _close(ws, 1013, "try again later")
            return
        now = time.monotonic()
        conn = _Conn(next(self._ids), ws, tokens=self.limits.max_steps_per_second, refilled=now)
        self._conns[conn.id] = conn
        try:
            await ws.send(p.encode_json(p.hello(self.generator.info, echoagent.__version__,
                                                asdict(self.limits))))
            while True:
                try:
                    with anyio.fail_after(self.limits.idle_timeout):
                        message = await ws.recv()
                except TimeoutError:
                    await self._send_error(ws, p.IDLE_TIMEOUT,
                                           f"no message for {self.limits.idle_timeout:g} s")
                    await _close(ws, 1000, "idle timeout")
                    break
                conn.busy = True
                try:
                    reply = await self._process(conn, message)
                    if reply is not None:
                        await ws.send(reply)
                finally:
                    conn.busy = False
                if self._draining:
                    await _close(ws, 1012, "server shutting down")
                    break
                if conn.closing:
                    await _close(ws, 1000, "closed")
                    break
        except ConnectionClosed:
            pass
        finally:
            self._conns.pop(conn.id, None)
            if conn.session is not None:
                with anyio.CancelScope(shield=True):
                    await conn.session.close()

    async def _send_error(self, ws: Connection, code: str, message: str, **extra: Any) -> None:
        self.errors_sent += 1
        with contextlib.suppress(ConnectionClosed):
            await ws.send(p.encode_json(p.error(code, message, **extra)))

    def _err(self, code: str, message: str, **extra: Any) -> str:
        self.errors_sent += 1
        log.debug("error frame %s: %s", code, message)
        return p.encode_json(p.error(code, message, **extra))

    async def _process(self, conn: _Conn, message: str | bytes) -> str | bytes | None:
        if len(message) > self.limits.max_message_bytes:
            return self._err(p.TOO_LARGE, f"message of {len(message)} bytes is over the "
                             f"{self.limits.max_message_bytes}-byte limit")
        try:
            if isinstance(message, str):
                return await self._control(conn, p.decode_json(message))
            kind, header, payload = p.decode_binary(message)
            if kind == p.KIND_STEP:
                return await self._step(conn, header, payload)
            if kind == p.KIND_EXEMPLAR:
                req, name, clip = p.decode_exemplar_request(header, payload,
                                                           len(self.generator.info.joint_names))
                ex = await self.generator.encode_exemplar(name, clip)
                return p.encode_json({"type": "exemplar", "req": req, "name": ex.name,
                                      "tokens": ex.tokens.tolist()})
            return self._err(p.BAD_MESSAGE, f"clients do not send {kind.decode()} frames")
        except RemoteProtocolError as err:
            return self._err(p.BAD_MESSAGE, str(err))
        except EchoAgentError as err:
            return self._err(p.GENERATOR_ERROR, str(err))
        except Exception as err:  # a bug in a generator must not take the server down
            log.exception("internal error on connection %d", conn.id)
            return self._err(p.INTERNAL, f"internal error: {type(err).__name__}")

    async def _control(self, conn: _Conn, msg: dict[str, Any]) -> str | None:
        kind = msg["type"]
        if kind == "open":
            version = msg.get("version", p.PROTOCOL_VERSION)
            if isinstance(version, bool) or not isinstance(version, int) \
                    or version not in p.SUPPORTED_VERSIONS:  # 1.0 and true are not 1
                return self._err(p.UNSUPPORTED_VERSION, f"protocol version {version!r} is not "
                                 f"supported; this server speaks {list(p.SUPPORTED_VERSIONS)}")
            if conn.session is not None:
                return self._err(p.ALREADY_OPEN, "this connection already has a session")
            config = p.config_from_json(msg.get("config"))
            conn.session = await self.generator.open(config)
            conn.step_samples = config.step.samples
            return p.encode_json({"type": "opened", "session": conn.id, "version": version})
        if kind == "rollback":
            if conn.session is None:
                return self._err(p.NOT_OPEN, "send 'open' first")
            n = msg.get("n")
            if isinstance(n, bool) or not isinstance(n, int) or n < 0:
                return self._err(p.BAD_ROLLBACK, "'n' must be a non-negative integer")
            try:
                await conn.session.rollback(n)
            except EchoAgentError as err:
                return self._err(p.BAD_ROLLBACK, str(err))
            return p.encode_json({"type": "rolled_back", "n": n,
                                  "steps_done": conn.session.steps_done})
        if kind == "close":
            if conn.session is not None:
                session, conn.session = conn.session, None
                await session.close()
            conn.closing = True
            return p.encode_json({"type": "closed"})
        if kind == "ping":
            return p.encode_json({"type": "pong", "t": msg.get("t")})
        return self._err(p.BAD_MESSAGE, f"unknown message type {kind!r}")

    async def _step(self, conn: _Conn, header: dict[str, Any], payload: np.ndarray) -> str | bytes:
        seq, audio, control = p.decode_step(header, payload, conn.step_samples)
        if conn.session is None:
            return self._err(p.NOT_OPEN, "send 'open' before steps", seq=seq)
        now = time.monotonic()
        rate = self.limits.max_steps_per_second
        conn.tokens = min(rate, conn.tokens + (now - conn.refilled) * rate)
        conn.refilled = now
        cost = audio.size / SAMPLES_PER_STEP  # in 8-frame steps: a 4-frame step costs half
        if conn.tokens < cost:
            return self._err(p.RATE_LIMITED, f"over {rate:g} steps per second", seq=seq)
        conn.tokens -= cost
        try:
            chunk = await conn.session.step(audio, control)
        except (EchoAgentError, ValueError) as err:
            return self._err(p.GENERATOR_ERROR, str(err), seq=seq)
        conn.steps += 1
        self.steps_served += 1
        return p.encode_motion(seq, chunk, conn.session.steps_done)


async def _close(ws: Connection, code: int, reason: str) -> None:
    with contextlib.suppress(ConnectionClosed):
        await ws.close(code, reason)


def token_from_env(token: str | None) -> str | None:
    return token or os.environ.get(TOKEN_ENV) or None


async def serve_until_signalled(
    server: MotionServer, ready: Callable[[str], None] | None = None
) -> None:
    """Run until SIGINT/SIGTERM, then shut down gracefully (the CLI's loop). ``ready`` is
    called with the URL once the server listens."""
    import signal

    await server.start()
    if ready is not None:
        ready(server.url)
    async with anyio.create_task_group() as tg:

        async def watch() -> None:
            with anyio.open_signal_receiver(signal.SIGINT, signal.SIGTERM) as signals:
                async for _ in signals:
                    log.info("shutting down (finishing in-flight steps)")
                    await server.shutdown()
                    return

        tg.start_soon(watch)
        await server.serve_forever()
        tg.cancel_scope.cancel()


__all__ = ["TOKEN_ENV", "Connection", "MotionServer", "ServerLimits", "bearer_refusal",
           "check_bind", "is_loopback", "serve_until_signalled", "server_ssl_context",
           "token_from_env"]
