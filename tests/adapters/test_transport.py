"""The shared websocket transport: URL derivation, backoff, error wrapping, clean close."""

from __future__ import annotations

import random
import socket

import pytest
from websockets.asyncio.server import ServerConnection, serve
from websockets.http11 import Request, Response

import adapters
import echoagent.websocket as websocket_module
from adapters.transport import (
    ConnectTarget,
    ReconnectPolicy,
    TransportOptions,
    WebSocketTransport,
    http_to_ws,
)
from echoagent.errors import AuthenticationError, ConfigurationError, ConnectionError_

pytestmark = pytest.mark.anyio


def test_http_to_ws() -> None:
    assert http_to_ws("https://api.openai.com/v1") == "wss://api.openai.com/v1"
    assert http_to_ws("http://127.0.0.1:8080") == "ws://127.0.0.1:8080"
    with pytest.raises(ConfigurationError):
        http_to_ws("ftp://x")


def test_backoff_is_bounded_exponential_with_jitter() -> None:
    policy = ReconnectPolicy(
        max_attempts=6, initial_delay=0.5, factor=2.0, max_delay=3.0, min_delay=0.1
    )
    delays = list(policy.delays(random.Random(1)))
    assert len(delays) == 6
    caps = [min(3.0, 0.5 * 2**i) for i in range(6)]
    assert all(0.1 <= d <= max(0.1, c) for d, c in zip(delays, caps, strict=True))
    assert list(ReconnectPolicy(max_attempts=3, jitter=False, min_delay=0).delays()) == [
        0.5,
        1.0,
        2.0,
    ]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _target(url: str, headers: dict[str, str] | None = None):  # type: ignore[no-untyped-def]
    async def factory() -> ConnectTarget:
        return ConnectTarget(url, headers or {})

    return factory


async def test_connection_refused_is_wrapped() -> None:
    t = WebSocketTransport(
        _target(f"ws://127.0.0.1:{_free_port()}/"), TransportOptions(open_timeout=2)
    )
    with pytest.raises(ConnectionError_) as info:
        await t.connect()
    assert isinstance(info.value.__cause__, OSError)


async def test_http_401_is_authentication_error_and_headers_are_sent() -> None:
    seen: list[str | None] = []

    def process_request(conn: ServerConnection, request: Request) -> Response | None:
        seen.append(request.headers.get("Authorization"))
        return conn.respond(401, "no")

    async with serve(
        lambda ws: ws.wait_closed(), "127.0.0.1", 0, process_request=process_request
    ) as server:
        port = server.sockets[0].getsockname()[1]
        t = WebSocketTransport(
            _target(f"ws://127.0.0.1:{port}/x?secret=1", {"Authorization": "Bearer k"})
        )
        with pytest.raises(AuthenticationError) as info:
            await t.connect()
    assert seen == ["Bearer k"]
    assert "secret" not in str(info.value)  # query strings (signed URLs) are redacted


async def test_clean_close_and_recv_after_close() -> None:
    async def echo(ws: ServerConnection) -> None:
        async for msg in ws:
            await ws.send(msg)

    async with serve(echo, "127.0.0.1", 0) as server:
        port = server.sockets[0].getsockname()[1]
        t = WebSocketTransport(_target(f"ws://127.0.0.1:{port}/"))
        await t.connect()
        await t.send("hello")
        assert await t.recv() == "hello"
        await t.close()
        closed = await t.recv()
        assert not isinstance(closed, str | bytes) and closed.by_us
        with pytest.raises(ConnectionError_):
            await t.send("late")


def test_adapters_are_voice_agents() -> None:
    from echoagent.agent import VoiceAgent

    el = adapters.ElevenLabsAgent(
        adapters.ElevenLabsConfig(agent_id="a", base_url="http://127.0.0.1:9")
    )
    oa = adapters.OpenAIRealtimeAgent(
        adapters.OpenAIRealtimeConfig(api_key="k", base_url="http://127.0.0.1:9/v1")
    )
    assert isinstance(el, VoiceAgent) and isinstance(oa, VoiceAgent)


def test_public_api_is_curated() -> None:
    assert adapters.__all__ == sorted(adapters.__all__)
    for name in adapters.__all__:
        assert hasattr(adapters, name)


def test_adapters_do_not_import_torch() -> None:
    import subprocess
    import sys

    code = "import sys, adapters, adapters.testing; print('torch' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_proxy_support_follows_the_installed_websockets() -> None:
    import websockets

    major = int(websockets.__version__.split(".")[0])
    assert websocket_module.SUPPORTS_PROXY is (major >= 15)


async def test_a_proxy_on_websockets_before_15_is_a_clear_error(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """websockets 13/14 have no ``proxy=``: a set proxy is refused up front (not a raw
    TypeError from inside the library); an unset one connects as usual (the run on the
    minimum versions in .ci/run exercises that path for real)."""
    monkeypatch.setattr(websocket_module, "SUPPORTS_PROXY", False)
    t = WebSocketTransport(
        _target("ws://127.0.0.1:9/"), TransportOptions(proxy="http://proxy.invalid:3128")
    )
    with pytest.raises(ConfigurationError, match="proxy needs websockets >= 15"):
        await t.connect()

    async def echo(ws: ServerConnection) -> None:
        async for msg in ws:
            await ws.send(msg)

    async with serve(echo, "127.0.0.1", 0) as server:
        port = server.sockets[0].getsockname()[1]
        t = WebSocketTransport(_target(f"ws://127.0.0.1:{port}/"))
        await t.connect()
        await t.send("through")
        assert await t.recv() == "through"
        await t.close()
