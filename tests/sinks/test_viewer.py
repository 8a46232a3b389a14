"""The live viewer: a running simulation serves it; a headless chromium plays it."""

from __future__ import annotations

import json
import threading
import time
import urllib.request

import anyio
import numpy as np
import pytest
from websockets.sync.client import connect

from echoagent.sim import ScriptLine, SimulationOptions, run_simulation
from echoagent.sinks.viewer import LiveViewer


class _LiveRun:
    """`run_simulation(live=True)` in a thread; `url` once the viewer listens."""

    def __init__(self, tmp_path, script) -> None:
        self.url: str | None = None
        self.ready = threading.Event()
        self.result = None
        self.error: BaseException | None = None
        options = SimulationOptions(script=script, generator="fake", realtime=True, live=True,
                                    live_port=0, live_wait=20.0, out=tmp_path / "rec",
                                    tail_seconds=0.5)

        def on_url(url: str) -> None:
            self.url = url
            self.ready.set()

        def main() -> None:
            try:
                self.result = anyio.run(lambda: run_simulation(options, on_live_url=on_url))
            except BaseException as err:  # surfaced by join()
                self.error = err
                self.ready.set()

        self.thread = threading.Thread(target=main, daemon=True)
        self.thread.start()

    def join(self):
        self.thread.join(60)
        assert not self.thread.is_alive(), "the simulation did not end"
        if self.error is not None:
            raise self.error
        return self.result


def test_page_and_packets_over_the_websocket(tmp_path, page_urls):
    run = _LiveRun(tmp_path, [ScriptLine("ok", after=0.2)])
    assert run.ready.wait(30) and run.url
    page = urllib.request.urlopen(run.url, timeout=10).read().decode()
    assert "echoagentViewer" in page and "EchoAvatarStage" in page  # avatar3d.js inlined
    assert "var EchoThree=" in page  # the three.js bundle inlined
    assert not page_urls(page.replace(run.url, ""))
    own_page = run.url.rstrip("/")  # commands are taken only from the viewer's own page
    with connect(run.url.replace("http://", "ws://") + "ws", max_size=2**24, origin=own_page) as ws:
        hello = json.loads(ws.recv(timeout=10))
        assert hello["type"] == "hello" and hello["format"] == "echoagent-avatar-stream"
        assert len(hello["skeleton"]["joints"]) == 52 and hello["encoding"] == "binary"
        assert "raise_up_both_hands" in hello["actions"]
        ws.send(json.dumps({"type": "send_action", "action": "raise_up_both_hands"}))
        frames, result = 0, None
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and (frames < 5 or result is None):
            msg = ws.recv(timeout=10)
            if isinstance(msg, bytes):
                frames += 1
            elif json.loads(msg)["type"] == "result":
                result = json.loads(msg)
        assert frames >= 5
        assert result is not None and result["ok"], result
        ws.send(json.dumps({"type": "send_action", "action": "moonwalk"}))
        while True:
            msg = ws.recv(timeout=10)
            if isinstance(msg, str) and json.loads(msg)["type"] == "result":
                assert not json.loads(msg)["ok"] and "moonwalk" in json.loads(msg)["content"]
                break
    result = run.join()
    assert result.tool_calls == []  # the viewer's button is not an agent tool call...
    packets = (tmp_path / "rec" / "timeline.jsonl").read_text()
    assert '"action_started", "action": "raise_up_both_hands"' in packets  # ...but it acted


@pytest.mark.browser
def test_live_viewer_plays_in_browser(tmp_path, browser):
    script = [ScriptLine("ok", after=0.2), ScriptLine("Wait, raise both hands!", barge_in=1.0)]
    run = _LiveRun(tmp_path, script)
    assert run.ready.wait(30) and run.url
    browser.goto(run.url)
    browser.pump(1.5)
    first = browser.evaluate("window.echoagentViewer.packets")
    browser.pump(1.5)
    later = browser.evaluate("window.echoagentViewer.packets")
    assert later > first > 0, (first, later)
    assert browser.evaluate("window.echoagentViewer.frame") > 0
    # poke the avatar by hand: the button's command reaches the session
    browser.evaluate("[...document.querySelectorAll('#actions button')]"
                     ".find(b => b.textContent === 'look around').click()")
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        browser.pump(0.5)
        events = browser.evaluate("window.echoagentViewer.events")
        if any("look_around" in e for e in events) and browser.evaluate(
                "window.echoagentViewer.flushes") >= 1:
            break
    events = browser.evaluate("window.echoagentViewer.events")
    assert any(e.startswith("ok: ") and "look_around" in e for e in events), events[-10:]
    assert browser.evaluate("window.echoagentViewer.flushes") >= 1  # the barge-in's flush
    assert browser.errors() == []
    run.join()


def test_viewer_without_avatar_is_read_only():
    async def go():
        viewer = await LiveViewer(port=0).start()
        try:
            with anyio.fail_after(10):
                return await viewer._command(json.dumps({"type": "stop_music"}), own_page=True)
        finally:
            await viewer.close()

    out = anyio.run(go)
    assert out == {"type": "result", "ok": False, "content": "this viewer is read-only"}


def test_viewer_tap_shows_a_motion_server_session():
    """`echoagent serve --viewer`: the server's generator is tapped into a LiveViewer."""
    from echoagent.generator.remote import RemoteGenerator
    from echoagent.server import MotionServer
    from echoagent.tap import ViewerTap
    from echoagent.testing import FakeGenerator

    received: list[object] = []

    async def go():
        viewer = await LiveViewer(port=0).start()
        try:
            async with MotionServer(ViewerTap(FakeGenerator(), viewer), port=0) as server:
                from websockets.asyncio.client import connect as aconnect

                async with aconnect(f"ws://127.0.0.1:{viewer.port}/ws", max_size=2**24) as ws:
                    assert json.loads(await ws.recv())["type"] == "hello"
                    remote = RemoteGenerator(server.url)
                    session = await remote.open()
                    for _ in range(4):
                        await session.step(np.full(6400, 0.2, np.float32))
                    await session.rollback(2)
                    with anyio.fail_after(10):
                        while len(received) < 6:  # reset, 4 packets, flush
                            received.append(await ws.recv())
                    await session.close()
                    await remote.aclose()
        finally:
            await viewer.close()

    anyio.run(go)
    from echoagent.avatar.stream import decode_message, validate_message

    for message in received:  # every message is a valid renderer-stream message
        validate_message(message)
    assert json.loads(received[0]) == {"type": "reset", "v": 1}
    assert all(isinstance(m, bytes) for m in received[1:5])
    assert [decode_message(m).seq for m in received[1:5]] == [0, 1, 2, 3]
    assert json.loads(received[5]) == {"type": "flush", "v": 1, "from_seq": 2}


def test_viewer_tap_buttons_inject_actions_into_the_newest_session():
    """`serve --viewer`: an action button steers the served session for the gesture's length."""
    import pytest

    from echoagent.errors import ToolError
    from echoagent.tap import ViewerTap
    from echoagent.testing import FakeGenerator

    async def go():
        viewer = LiveViewer(port=0)  # not started: packets go to no browser
        shown = []

        async def on_packet(packet):
            shown.append(packet)

        viewer.on_packet = on_packet
        tap = ViewerTap(FakeGenerator(), viewer)
        session = await tap.open()
        quiet = np.zeros(6400, np.float32)
        await session.step(quiet)
        result = await tap.send_action("raise_up_both_hands")
        for _ in range(12):
            await session.step(quiet)
        with pytest.raises(ToolError, match="unknown action 'jump'"):
            await tap.send_action("jump")
        with pytest.raises(ToolError, match="mixed by the client"):
            await tap.play_music("anything")
        return result, shown

    result, shown = anyio.run(go)
    # the same answer and events as MotionClient.send_action (one timeline, no drift)
    assert result == {"action": "raise_up_both_hands", "kind": "gesture", "seq": 1,
                      "starts_at_pts": 0.266667, "duration_s": 2.133333}
    started = [(p.seq, e.until_seq) for p in shown for e in p.events if e.type == "action_started"]
    assert started == [(1, 9)]
    ended = [(p.seq, e.action) for p in shown for e in p.events if e.type == "action_ended"]
    assert ended == [(9, "raise_up_both_hands")]
    # the gesture runs for its duration (2 s = 8 steps), then the arms come back down
    from echoagent.motion.skeleton import JOINT_INDEX

    def arm_moved(p):  # angle between the left upper arm's rotation now and at the start
        a = shown[0].motion.rotations[-1, JOINT_INDEX["leftUpperArm"]]
        b = p.motion.rotations[-1, JOINT_INDEX["leftUpperArm"]]
        return 2 * np.arccos(min(1.0, abs(float(np.dot(a, b)))))

    assert arm_moved(shown[5]) > 0.5
    assert arm_moved(shown[-1]) < 0.1


def _stalled_page(port: int) -> object:
    """A websocket client that completes the handshake with a tiny receive buffer and
    then never reads again (a frozen tab, a page on a dead link)."""
    import socket

    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.connect(("127.0.0.1", port))
    s.sendall("\r\n".join([
        "GET /ws HTTP/1.1", f"Host: 127.0.0.1:{port}", "Upgrade: websocket", "Connection: Upgrade",
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==", "Sec-WebSocket-Version: 13", "", ""]).encode())
    assert b" 101 " in s.recv(1024)
    return s


def test_a_page_that_stops_reading_loses_frames_not_the_session():
    """Its queue is bounded: the oldest frames are dropped and counted, then it is cut
    off; a page that reads gets every frame, in order, while the stalled one hangs."""
    import struct

    from websockets.asyncio.client import connect as aconnect

    from echoagent.constants import SAMPLES_PER_STEP, step_pts
    from echoagent.packets import Packet
    from echoagent.testing import FakeGenerator

    async def go():
        viewer = await LiveViewer(port=0, client_queue=8).start()
        gen = await FakeGenerator().open()
        audio = np.full(SAMPLES_PER_STEP, 0.1, np.float32)
        try:
            stalled = await anyio.to_thread.run_sync(_stalled_page, viewer.port)  # the loop serves it
            async with aconnect(f"ws://127.0.0.1:{viewer.port}/ws", max_size=None) as reader:
                assert json.loads(await reader.recv())["type"] == "hello"
                with anyio.fail_after(30):
                    while viewer.clients < 2:
                        await anyio.sleep(0.01)
                seqs: list[int] = []
                after_cut = 0
                for seq in range(5000):  # at most: the stalled page is cut off long before
                    after_cut += bool(viewer.slow_disconnects)
                    if after_cut > 8:  # a few more once it is gone, then stop
                        break
                    packet = Packet(seq, step_pts(seq), audio, await gen.step(audio))
                    await viewer.on_packet(packet)  # queues, never waits on a socket
                    frame = await reader.recv()
                    (head,) = struct.unpack_from("<I", frame)
                    seqs.append(json.loads(frame[4 : 4 + head])["seq"])
                clients_after = viewer.clients
            stalled.close()  # type: ignore[attr-defined]
        finally:
            await viewer.close()
        return seqs, clients_after, viewer

    seqs, clients_after, viewer = anyio.run(go)
    assert seqs == list(range(len(seqs)))  # the reading page lost nothing
    assert viewer.dropped_frames >= 4 * 8  # the stalled one: counted drops ...
    assert viewer.slow_disconnects == 1  # ... then cut off
    assert clients_after == 1
