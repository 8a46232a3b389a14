"""`RemoteGenerator`: a `MotionGenerator` served by ``echoagent serve`` over websockets.

It implements the same interface as the local model, so a session cannot tell them apart:

    async with RemoteGenerator("ws://gpu-box:8765", token="...") as generator:
        session = await generator.open(GeneratorConfig(seed=1))
        chunk = await session.step(audio_6400, control)

The token comes from the argument or ``ECHOAGENT_TOKEN``; a refused token raises
`AuthenticationError`. If the connection drops (a server restart), a session reconnects
with backoff, opens a fresh server session with the same config and goes on: the motion
resumes from idle (the server-side context is gone), and ``reconnects`` counts it.
No torch here.
"""

from __future__ import annotations

import contextlib
import logging
import os
import ssl
from typing import Any

import anyio
import numpy as np
import numpy.typing as npt
from websockets.asyncio.client import ClientConnection
from websockets.exceptions import ConnectionClosed

from echoagent import protocol as p
from echoagent.errors import (
    AuthenticationError,
    ConfigurationError,
    ConnectionError_,
    GeneratorError,
    RemoteProtocolError,
)
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    MotionChunk,
    check_step_audio,
)
from echoagent.motion.clip import MotionClip
from echoagent.reconnect import ReconnectPolicy, retry
from echoagent.websocket import open_websocket

log = logging.getLogger("echoagent.remote")
TOKEN_ENV = "ECHOAGENT_TOKEN"
CAFILE_ENV = "ECHOAGENT_CAFILE"


def client_ssl_context(cafile: str | None = None) -> ssl.SSLContext:
    """Verifies the server's certificate and host name: against the system's CAs, or only
    against ``cafile`` (PEM) for a private CA or a self-signed certificate."""
    try:
        return ssl.create_default_context(cafile=cafile)
    except (OSError, ssl.SSLError) as err:
        raise ConfigurationError(f"cannot load the CA file {cafile!r}: {err}") from err


class _Channel:
    """One websocket to the server, hello received."""

    def __init__(self, ws: ClientConnection, hello: dict[str, Any]) -> None:
        self.ws = ws
        self.hello = hello
        self.info = p.info_from_hello(hello)

    async def request(self, message: str | bytes, timeout: float) -> str | bytes:
        await self.ws.send(message)
        with anyio.fail_after(timeout):
            return await self.ws.recv()

    async def close(self) -> None:
        with contextlib.suppress(ConnectionClosed):
            await self.ws.close()


async def _connect(url: str, token: str | None, timeout: float,
                   ssl_context: ssl.SSLContext | None = None) -> _Channel:
    headers = {"Authorization": f"Bearer {token}"} if token else None
    why = "no token was sent" if not token else "the token was refused"
    ws = await open_websocket(url, headers=headers, open_timeout=timeout, peer="motion server",
                              ssl_context=ssl_context, auth_hint=f"{why}; pass token= or set {TOKEN_ENV}")
    try:
        with anyio.fail_after(timeout):
            first = await ws.recv()
    except (ConnectionClosed, TimeoutError) as err:
        await ws.close()
        raise ConnectionError_(f"motion server {url} sent no hello: {err}") from err
    if not isinstance(first, str):
        raise RemoteProtocolError("the server's first message must be a JSON hello")
    hello = p.decode_json(first)
    if hello.get("type") == "error":
        await ws.close()
        raise ConnectionError_(f"motion server {url}: {hello.get('code')}: {hello.get('message')}")
    if hello.get("type") != "hello" or p.PROTOCOL_VERSION not in hello.get("versions", []):
        await ws.close()
        raise RemoteProtocolError(
            f"motion server {url} speaks protocol versions {hello.get('versions')}, "
            f"this client speaks {p.PROTOCOL_VERSION}"
        )
    return _Channel(ws, hello)


def _raise_error(msg: dict[str, Any]) -> None:
    raise GeneratorError(f"motion server error {msg.get('code')}: {msg.get('message')}")


class RemoteGeneratorSession:
    """One remote motion stream (its own websocket)."""

    def __init__(self, gen: RemoteGenerator, config: GeneratorConfig) -> None:
        self._gen = gen
        self._config = config
        self._channel: _Channel | None = None
        self._steps = 0
        self._server_steps = 0  # steps the current server session can still roll back
        self._closed = False
        self.reconnects = 0

    @property
    def steps_done(self) -> int:
        return self._steps

    async def _open(self) -> None:
        ch = await _connect(self._gen.url, self._gen.token, self._gen.connect_timeout,
                            self._gen.ssl_context)
        reply = await ch.request(p.encode_json({"type": "open", "version": p.PROTOCOL_VERSION,
                                                "config": p.config_to_json(self._config)}),
                                 self._gen.step_timeout)
        msg = p.decode_json(reply) if isinstance(reply, str) else {}
        if msg.get("type") != "opened":
            await ch.close()
            if msg.get("type") == "error":
                _raise_error(msg)
            raise RemoteProtocolError(f"expected 'opened', got {msg.get('type')!r}")
        self._channel = ch
        self._server_steps = 0

    async def _reconnect(self, why: BaseException) -> None:
        log.warning("motion server connection lost (%s); reconnecting", why)
        if self._channel is not None:
            await self._channel.close()
            self._channel = None
        try:
            await retry(self._gen.reconnect_policy, self._open, what="motion server",
                        retry_on=(ConnectionError_, OSError))
        except AuthenticationError:
            raise
        except ConnectionError_ as err:
            raise GeneratorError(f"motion server unreachable: {err}") from err.__cause__
        self.reconnects += 1
        log.info("reconnected to the motion server; motion resumes from idle")

    async def _roundtrip(self, message: str | bytes) -> str | bytes:
        if self._closed:
            raise GeneratorError("this remote generator session is closed")
        for _ in range(2):
            if self._channel is None:
                await self._reconnect(ConnectionError_("not connected"))
            assert self._channel is not None
            try:
                return await self._channel.request(message, self._gen.step_timeout)
            except (ConnectionClosed, OSError) as err:
                await self._reconnect(err)
            except TimeoutError as err:
                raise GeneratorError(f"motion server did not answer in {self._gen.step_timeout} s") from err
        raise GeneratorError("motion server connection keeps dropping")

    async def step(self, audio: npt.NDArray[np.float32], control: Control | None = None) -> MotionChunk:
        a = check_step_audio(audio, self._config.step.samples)
        seq = self._steps
        reply = await self._roundtrip(p.encode_step(seq, a, control))
        if isinstance(reply, str):
            msg = p.decode_json(reply)
            if msg.get("type") == "error":
                _raise_error(msg)
            raise RemoteProtocolError(f"expected a MOTN frame, got {msg.get('type')!r}")
        kind, header, payload = p.decode_binary(reply)
        if kind != p.KIND_MOTION or header.get("seq") != seq:
            raise RemoteProtocolError(f"expected MOTN seq {seq}, got {kind!r} {header.get('seq')}")
        info = self._gen.info
        chunk = p.decode_motion(header, payload, len(info.joint_names), len(info.blendshape_names),
                                self._config.step_frames)
        self._steps += 1
        self._server_steps += 1
        return chunk

    async def rollback(self, n_steps: int) -> None:
        if n_steps == 0:
            return
        if n_steps > self._steps:
            raise GeneratorError(f"cannot roll back {n_steps} steps; only {self._steps} done")
        n_server = min(n_steps, self._server_steps)  # a reconnect forgot the older ones
        if n_server:
            reply = await self._roundtrip(p.encode_json({"type": "rollback", "n": n_server}))
            msg = p.decode_json(reply) if isinstance(reply, str) else {}
            if msg.get("type") == "error":
                _raise_error(msg)
            if msg.get("type") != "rolled_back":
                raise RemoteProtocolError(f"expected 'rolled_back', got {msg.get('type')!r}")
        self._steps -= n_steps
        self._server_steps -= n_server

    async def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._gen._forget(self)  # a long-lived generator keeps only its open sessions
        ch, self._channel = self._channel, None
        if ch is not None:
            try:
                with anyio.move_on_after(2.0):
                    await ch.request(p.encode_json({"type": "close"}), 2.0)
            except (ConnectionClosed, OSError):
                pass
            await ch.close()


class RemoteGenerator:
    """A `MotionGenerator` on an ``echoagent serve`` server.

    url:   ``ws://host:port/``, or ``wss://`` (``echoagent serve --certfile``, or a TLS proxy).
    token: bearer token; default ``ECHOAGENT_TOKEN`` from the environment. Beyond
           loopback send it only over ``wss://``: on ``ws://`` anyone on the path reads it.
    ssl / cafile: ``wss://`` always verifies the certificate and host name; ``cafile``
           (default ``ECHOAGENT_CAFILE``) trusts a private CA or self-signed certificate
           instead of the system's CAs; ``ssl`` gives a whole `ssl.SSLContext`.
    """

    def __init__(
        self,
        url: str,
        *,
        token: str | None = None,
        connect_timeout: float = 10.0,
        step_timeout: float = 30.0,
        reconnect_attempts: int = 8,
        reconnect_backoff: float = 0.2,
        ssl: ssl.SSLContext | None = None,
        cafile: str | None = None,
    ) -> None:
        if not url.startswith(("ws://", "wss://")):
            raise ConfigurationError(f"a remote generator URL starts with ws:// or wss://, got {url!r}")
        self.url = url
        cafile = cafile or os.environ.get(CAFILE_ENV) or None
        self.ssl_context = ssl or (client_ssl_context(cafile) if url.startswith("wss://") else None)
        self.token = token or os.environ.get(TOKEN_ENV) or None
        self.connect_timeout = connect_timeout
        self.step_timeout = step_timeout
        self.reconnect_attempts = reconnect_attempts
        self.reconnect_backoff = reconnect_backoff
        # A dropped socket is retried at once, then with doubling waits up to 5 s.
        self.reconnect_policy = ReconnectPolicy.doubling(
            reconnect_attempts, reconnect_backoff, max_delay=5.0, first_at_once=True)
        self._info: GeneratorInfo | None = None
        self._control: _Channel | None = None
        self._lock = anyio.Lock()
        self._req = 0
        self._sessions: list[RemoteGeneratorSession] = []

    async def __aenter__(self) -> RemoteGenerator:
        await self.connect()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.aclose()

    async def connect(self) -> RemoteGenerator:
        """Connect the control channel and read the server's hello (sets `info`)."""
        async with self._lock:
            if self._control is None:
                self._control = await _connect(self.url, self.token, self.connect_timeout,
                                               self.ssl_context)
                self._info = self._control.info
        return self

    @property
    def info(self) -> GeneratorInfo:
        if self._info is None:
            raise GeneratorError("RemoteGenerator is not connected yet: await connect() first")
        return self._info

    async def open(self, config: GeneratorConfig | None = None) -> RemoteGeneratorSession:
        await self.connect()
        session = RemoteGeneratorSession(self, config or GeneratorConfig())
        await session._open()
        self._sessions.append(session)
        return session

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        await self.connect()
        async with self._lock:
            self._req += 1
            req = self._req
            message = p.encode_exemplar_request(req, name, clip)
            for attempt in range(2):
                assert self._control is not None
                try:
                    reply = await self._control.request(message, self.step_timeout)
                    break
                except (ConnectionClosed, OSError):
                    if attempt:
                        raise
                    self._control = await _connect(self.url, self.token, self.connect_timeout,
                                               self.ssl_context)
        msg = p.decode_json(reply) if isinstance(reply, str) else {}
        if msg.get("type") == "error":
            _raise_error(msg)
        if msg.get("type") != "exemplar" or msg.get("req") != req:
            raise RemoteProtocolError(f"expected exemplar reply {req}, got {msg.get('type')!r}")
        return Exemplar(str(msg["name"]), np.asarray(msg["tokens"], dtype=np.int64).reshape(-1, 3))

    def _forget(self, session: RemoteGeneratorSession) -> None:
        with contextlib.suppress(ValueError):
            self._sessions.remove(session)

    async def aclose(self) -> None:
        for s in list(self._sessions):
            await s.close()
        self._sessions.clear()
        if self._control is not None:
            await self._control.close()
            self._control = None


__all__ = ["RemoteGenerator", "RemoteGeneratorSession"]
