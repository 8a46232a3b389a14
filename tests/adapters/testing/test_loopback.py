"""The fakes' loopback server: plain HTTP (with a body) and websockets on one port."""

from __future__ import annotations

import httpx
import pytest
import websockets
from websockets.asyncio.server import ServerConnection

from adapters.testing import FakeOpenAIRealtimeServer, Script
from adapters.testing._loopback import HttpRequest, HttpResponse, LoopbackServer

pytestmark = pytest.mark.anyio


async def test_http_and_websocket_share_the_port() -> None:
    seen: list[HttpRequest] = []

    async def http(req: HttpRequest) -> HttpResponse:
        seen.append(req)
        return HttpResponse(200, {"echo": req.json(), "path": req.path, "q": req.query})

    async def ws_handler(ws: ServerConnection) -> None:
        async for msg in ws:
            await ws.send(f"got {msg}")

    async with LoopbackServer(ws_handler, http) as srv:
        async with httpx.AsyncClient() as client:
            resp = await client.post(f"http://127.0.0.1:{srv.port}/a/b?x=1", json={"k": [1, 2]})
        assert resp.status_code == 200
        assert resp.json() == {"echo": {"k": [1, 2]}, "path": "/a/b", "q": {"x": "1"}}
        assert seen[0].headers["content-type"] == "application/json"
        async with websockets.connect(f"ws://127.0.0.1:{srv.port}/ws") as ws:
            await ws.send("hi")
            assert await ws.recv() == "got hi"


async def test_fake_openai_client_secret_endpoint() -> None:
    async with FakeOpenAIRealtimeServer(Script()) as fake, httpx.AsyncClient() as client:
        url = fake.base_url + "/v1/realtime/client_secrets"
        ok = await client.post(
            url,
            json={"session": {"type": "realtime"}},
            headers={"Authorization": f"Bearer {fake.api_key}"},
        )
        assert ok.status_code == 200 and ok.json()["value"].startswith("ek_")
        denied = await client.post(url, json={"session": {"type": "realtime"}})
        assert denied.status_code == 401
        missing = await client.get(fake.base_url + "/nope")
        assert missing.status_code == 404
        # a body without session.type is refused, and recorded as a violation
        bad = await client.post(
            url, json={"session": {}}, headers={"Authorization": f"Bearer {fake.api_key}"}
        )
        assert bad.status_code == 400
        assert fake.violations
        fake.violations.clear()  # expected here; do not fail the block
