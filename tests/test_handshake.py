"""Who may connect, with real websockets: origin checks on the live viewer, on
``echoagent serve --viewer`` and on the motion server; tokens; TLS with a self-signed
certificate made here."""

from __future__ import annotations

import datetime
import ipaddress
import json
import os
import ssl
import subprocess
import sys
import urllib.error
import urllib.request
from pathlib import Path

import anyio
import numpy as np
import pytest
from websockets.asyncio.client import connect
from websockets.exceptions import InvalidStatus

from echoagent.errors import ConfigurationError, ConnectionError_
from echoagent.generator.remote import RemoteGenerator
from echoagent.handshake import normalize_origin
from echoagent.server import MotionServer, server_ssl_context
from echoagent.sinks.viewer import LiveViewer
from echoagent.testing import FakeGenerator

EVIL = "http://evil.example"


class _Avatar:
    """An AvatarControl that records what it was asked to do."""

    def __init__(self) -> None:
        self.actions: list[str] = []

    async def send_action(self, action: str) -> dict[str, str]:
        self.actions.append(action)
        return {"status": "started", "action": action}

    async def play_music(self, title: str | None = None) -> dict[str, str]:
        return {"status": "playing"}

    async def stop_music(self) -> dict[str, str]:
        return {"status": "stopped"}


async def _refusal(url: str, **kwargs: object) -> tuple[int, str]:
    with pytest.raises(InvalidStatus) as err:
        async with connect(url, **kwargs):  # type: ignore[arg-type]
            pass
    response = err.value.response
    return response.status_code, response.body.decode()


async def _command(ws: object, action: str) -> dict[str, object]:
    await ws.send(json.dumps({"type": "send_action", "action": action}))  # type: ignore[attr-defined]
    while True:
        msg = await ws.recv()  # type: ignore[attr-defined]
        if isinstance(msg, str) and json.loads(msg)["type"] == "result":
            return json.loads(msg)  # type: ignore[no-any-return]


def _raw_handshake(port: int, host: str, origin: str, extra_host: str | None = None) -> str:
    """A websocket handshake written by hand (any Host header); the status line back."""
    import socket

    lines = ["GET /ws HTTP/1.1", f"Host: {host}", *([f"Host: {extra_host}"] if extra_host else []),
             "Upgrade: websocket", "Connection: Upgrade", "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==",
             "Sec-WebSocket-Version: 13", f"Origin: {origin}", "", ""]
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall("\r\n".join(lines).encode())
        return s.recv(4096).decode(errors="replace").split("\r\n")[0]


# --- the live viewer ------------------------------------------------------------------


def test_viewer_refuses_a_foreign_origin_accepts_its_page_and_no_origin():
    avatar = _Avatar()

    async def go():
        viewer = await LiveViewer(port=0, avatar=avatar).start()
        ws_url = f"ws://127.0.0.1:{viewer.port}/ws"
        own = f"http://127.0.0.1:{viewer.port}"
        try:
            status, body = await _refusal(ws_url, origin=EVIL)
            assert status == 403 and "origin http://evil.example is not allowed" in body
            assert avatar.actions == []
            # DNS rebinding: evil.example resolves to 127.0.0.1, so the page's Host and
            # Origin agree with each other, but the Host is not a name of ours
            status_line = await anyio.to_thread.run_sync(
                _raw_handshake, viewer.port, f"evil.example:{viewer.port}",
                f"http://evil.example:{viewer.port}")
            assert " 403 " in status_line, status_line
            assert " 403 " in await anyio.to_thread.run_sync(  # a second Host header
                _raw_handshake, viewer.port, f"127.0.0.1:{viewer.port}", own, "evil.example")
            async with connect(ws_url, origin=own) as ws:  # the viewer's own page
                assert json.loads(await ws.recv())["type"] == "hello"
                assert (await _command(ws, "wave"))["ok"] is True
            async with connect(f"ws://localhost:{viewer.port}/ws",
                               origin=f"http://localhost:{viewer.port}") as ws:
                assert (await _command(ws, "nod"))["ok"] is True
            async with connect(ws_url) as ws:  # no Origin: a program may watch, not steer
                assert json.loads(await ws.recv())["type"] == "hello"
                reply = await _command(ws, "shrug")
                assert reply["ok"] is False and "own page" in str(reply["content"])
        finally:
            await viewer.close()

    anyio.run(go)
    assert avatar.actions == ["wave", "nod"]


def test_viewer_allowed_origin_may_watch_but_not_steer():
    avatar = _Avatar()

    async def go():
        viewer = await LiveViewer(port=0, avatar=avatar,
                                  allow_origins=["https://app.example"]).start()
        try:
            async with connect(f"ws://127.0.0.1:{viewer.port}/ws", origin="https://app.example") as ws:
                assert json.loads(await ws.recv())["type"] == "hello"
                assert (await _command(ws, "wave"))["ok"] is False
        finally:
            await viewer.close()

    anyio.run(go)
    assert avatar.actions == []


def test_viewer_beyond_loopback_needs_a_token_page_cookie_then_commands():
    with pytest.raises(ConfigurationError, match="without a token"):
        LiveViewer("0.0.0.0", 0)
    avatar = _Avatar()

    async def go():
        # bound to all addresses, reached on loopback: the token rules apply
        viewer = await LiveViewer("0.0.0.0", 0, avatar=avatar, token="s3cret-viewer").start()
        base = f"http://127.0.0.1:{viewer.port}"
        try:
            def get(url: str, headers: dict[str, str] | None = None) -> tuple[int, dict[str, str]]:
                try:
                    with urllib.request.urlopen(urllib.request.Request(url, headers=headers or {}),
                                                timeout=10) as r:
                        return r.status, dict(r.headers)
                except urllib.error.HTTPError as err:
                    return err.code, dict(err.headers)

            status, _ = await anyio.to_thread.run_sync(get, base + "/")
            assert status == 401
            status, headers = await anyio.to_thread.run_sync(get, base + "/?token=s3cret-viewer")
            assert status == 200
            cookie = headers["Set-Cookie"]
            assert "HttpOnly" in cookie and "SameSite=Strict" in cookie
            ws_url = f"ws://127.0.0.1:{viewer.port}/ws"
            status, _ = await _refusal(ws_url, origin=base)
            assert status == 401
            status, _ = await _refusal(ws_url, origin=base,
                                       additional_headers={"Cookie": "echoagent_token=wrong"})
            assert status == 403
            async with connect(ws_url, origin=base,
                               additional_headers={"Cookie": cookie.split(";")[0]}) as ws:
                assert (await _command(ws, "wave"))["ok"] is True
            async with connect(ws_url, additional_headers={"Authorization": "Bearer s3cret-viewer"}) as ws:
                assert json.loads(await ws.recv())["type"] == "hello"
        finally:
            await viewer.close()

    anyio.run(go)
    assert avatar.actions == ["wave"]


# --- the motion server ----------------------------------------------------------------


def test_motion_server_refuses_web_pages_unless_allowed():
    async def go():
        async with MotionServer(FakeGenerator(), port=0) as server:
            status, body = await _refusal(server.url, origin=EVIL)
            assert status == 403 and "--allow-origin" in body
            status, _ = await _refusal(server.url, origin=f"http://127.0.0.1:{server.port}")
            assert status == 403  # it serves no page of its own
            async with RemoteGenerator(server.url) as remote:  # no Origin: a program
                s = await remote.open()
                await s.step(np.zeros(6400, np.float32))
                await s.close()
        async with MotionServer(FakeGenerator(), port=0, allow_origins=["https://app.example"]) as server:
            async with connect(server.url, origin="https://app.example") as ws:
                assert json.loads(await ws.recv())["type"] == "hello"
            status, _ = await _refusal(server.url, origin=EVIL)
            assert status == 403

    anyio.run(go)


def test_origin_normalisation():
    assert normalize_origin("HTTPS://App.Example:443") == "https://app.example"
    assert normalize_origin("http://[::1]:8780") == "http://[::1]:8780"
    with pytest.raises(ValueError):
        normalize_origin("null")


def test_cli_serve_viewer_refuses_a_foreign_origin(tmp_path):
    """`echoagent serve --viewer`: both websockets check the origin."""
    import re
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        viewer_port = s.getsockname()[1]
    proc = subprocess.Popen(
        [sys.executable, "-m", "echoagent.cli", "serve", "--port", "0", "--generator", "fake",
         "--viewer", str(viewer_port), "--allow-origin", "https://app.example"],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        assert proc.stdout is not None
        url = None
        for line in proc.stdout:
            m = re.search(r"(ws://\S+)", line)
            if m:
                url = m.group(1)
            if "live viewer on" in line:
                break
        assert url

        async def go():
            status, _ = await _refusal(f"ws://127.0.0.1:{viewer_port}/ws", origin=EVIL)
            assert status == 403
            status, _ = await _refusal(url, origin=EVIL)
            assert status == 403
            async with connect(f"ws://127.0.0.1:{viewer_port}/ws",
                               origin=f"http://127.0.0.1:{viewer_port}") as ws:
                assert json.loads(await ws.recv())["type"] == "hello"
            async with connect(url, origin="https://app.example") as ws:
                assert json.loads(await ws.recv())["type"] == "hello"

        anyio.run(go)
    finally:
        proc.terminate()
        proc.wait(timeout=30)


# --- TLS --------------------------------------------------------------------------------


def _self_signed(tmp: Path, name: str = "localhost") -> tuple[Path, Path]:
    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    subject = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, name)])
    now = datetime.datetime.now(datetime.UTC)
    cert = (
        x509.CertificateBuilder().subject_name(subject).issuer_name(subject)
        .public_key(key.public_key()).serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5))
        .not_valid_after(now + datetime.timedelta(days=1))
        .add_extension(x509.SubjectAlternativeName([
            x509.DNSName(name), x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
        .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
        .sign(key, hashes.SHA256())
    )
    certfile, keyfile = tmp / f"{name}.pem", tmp / f"{name}.key"
    certfile.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    keyfile.write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                          serialization.PrivateFormat.PKCS8,
                                          serialization.NoEncryption()))
    return certfile, keyfile


def test_wss_with_a_self_signed_certificate_verified_against_its_ca(tmp_path):
    certfile, keyfile = _self_signed(tmp_path)
    other, _ = _self_signed(tmp_path, "other.example")

    async def go():
        context = server_ssl_context(str(certfile), str(keyfile))
        async with MotionServer(FakeGenerator(), port=0, token="tls-token", ssl=context) as server:
            assert server.url.startswith("wss://")
            url = f"wss://localhost:{server.port}/"
            # not trusted: the system CAs do not know it
            with pytest.raises(ConnectionError_, match="CERTIFICATE_VERIFY_FAILED|certificate"):
                await RemoteGenerator(url, token="tls-token").connect()
            # trusted CA file, but for another name's certificate
            with pytest.raises(ConnectionError_, match="certificate"):
                await RemoteGenerator(url, token="tls-token", cafile=str(other)).connect()
            async with RemoteGenerator(url, token="tls-token", cafile=str(certfile)) as remote:
                s = await remote.open()
                chunk = await s.step(np.full(6400, 0.1, np.float32))
                assert chunk.rotations.shape[0] == 8
                await s.close()
            # a plain ws:// client cannot talk to the TLS port
            with pytest.raises(ConnectionError_):
                await RemoteGenerator(f"ws://localhost:{server.port}/", token="tls-token",
                                      connect_timeout=3).connect()

    anyio.run(go)


def test_cafile_from_the_environment_and_a_bad_cafile(tmp_path, monkeypatch):
    certfile, _ = _self_signed(tmp_path)
    monkeypatch.setenv("ECHOAGENT_CAFILE", str(certfile))
    remote = RemoteGenerator("wss://localhost:1/")
    assert remote.ssl_context is not None and remote.ssl_context.verify_mode == ssl.CERT_REQUIRED
    assert remote.ssl_context.check_hostname
    monkeypatch.delenv("ECHOAGENT_CAFILE")
    with pytest.raises(ConfigurationError, match="CA file"):
        RemoteGenerator("wss://localhost:1/", cafile=str(tmp_path / "missing.pem"))
    with pytest.raises(ConfigurationError, match="TLS certificate"):
        server_ssl_context(str(tmp_path / "missing.pem"))


def test_cli_serve_with_certfile_serves_wss(tmp_path):
    import re

    certfile, keyfile = _self_signed(tmp_path)
    proc = subprocess.Popen(
        [sys.executable, "-m", "echoagent.cli", "serve", "--port", "0", "--generator", "fake",
         "--certfile", str(certfile), "--keyfile", str(keyfile)],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
        env={**os.environ, "ECHOAGENT_TOKEN": ""})
    try:
        assert proc.stdout is not None
        url = None
        for line in proc.stdout:
            m = re.search(r"(wss?://\S+)", line)
            if m:
                url = m.group(1)
                break
        assert url is not None and url.startswith("wss://"), url

        async def go():
            port = int(url.rstrip("/").rsplit(":", 1)[1])
            async with RemoteGenerator(f"wss://localhost:{port}/", cafile=str(certfile)) as remote:
                assert remote.info.name

        anyio.run(go)
    finally:
        proc.terminate()
        proc.wait(timeout=30)
