"""Slow and hostile peers next to a real-time session (numbers for docs/benchmarks.md).

    .venv/bin/python benchmarks/bench_hostile.py                 # all three, default sizes
    .venv/bin/python benchmarks/bench_hostile.py --seconds 20 --viewer-seconds 70 --idle 1000 --json

1. ``stalled-viewer``: a real-time `AvatarSession` plays into a `LiveViewer`; one page
   completes the handshake and never reads again (a tiny receive buffer), another reads
   everything. Counted: the session's late steps, frames dropped for the stalled page,
   whether it was disconnected, frames the reading page got.
1b. ``stalled-sink``: the same session into a sink of one's own whose ``on_packet`` never
   returns after 10 packets, wrapped in a `QueuedSink`. Counted: late steps, drops.
2. ``flood``: a client sends steps at 100x real time (375 per second, pipelined, never
   waiting for replies) to one `MotionServer` while real-time sessions step normally.
   Counted: the flood's motion replies and ``rate_limited`` errors, the other sessions'
   late steps and failed steps.
3. ``idle``: ``--idle`` connections that go quiet (half of them never finish the
   websocket handshake, half open a websocket and say nothing) next to a real-time
   session. Counted: its late steps, how many were turned away (session limit) and the
   server's open file descriptors before, during and after (the idle timeout).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import resource
import socket
import sys
import time
from typing import Any

import anyio
import numpy as np
from websockets.asyncio.client import connect
from websockets.exceptions import ConnectionClosed

from echoagent import protocol as p
from echoagent.client import MotionClient
from echoagent.constants import SAMPLES_PER_STEP, STEP_SECONDS
from echoagent.events import AgentAudio
from echoagent.generator.remote import RemoteGenerator
from echoagent.server import MotionServer, ServerLimits
from echoagent.session import AvatarSession
from echoagent.sinks.viewer import LiveViewer
from echoagent.testing import FakeGenerator, FakeVoiceAgent, tone


def open_fds() -> int:
    return len(os.listdir("/proc/self/fd"))


def raise_fd_limit(needed: int) -> None:
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft < needed:
        resource.setrlimit(resource.RLIMIT_NOFILE, (min(hard, max(needed, soft)), hard))


def stalled_socket(port: int, path: str = "/ws", origin: str | None = None) -> socket.socket:
    """A websocket client that finishes the handshake, then never reads again."""
    s = socket.socket()
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    s.connect(("127.0.0.1", port))
    lines = [f"GET {path} HTTP/1.1", f"Host: 127.0.0.1:{port}", "Upgrade: websocket",
             "Connection: Upgrade", "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==",
             "Sec-WebSocket-Version: 13", *([f"Origin: {origin}"] if origin else []), "", ""]
    s.sendall("\r\n".join(lines).encode())
    s.recv(1024)  # the 101 answer, then silence
    return s


async def realtime_session_into(sinks: list[Any], seconds: float) -> dict[str, Any]:
    """A real-time session with continuous agent speech for ``seconds``; its stats."""
    agent = FakeVoiceAgent(end=False)
    session = AvatarSession(agent, FakeGenerator(), realtime=True, sinks=sinks, end_with_agent=False)
    packets = 0
    async with session:
        speech = tone(seconds + 2.0)
        agent.push(AgentAudio(speech, response_id="r"))
        t_end = time.monotonic() + seconds
        async for _ in session.packets():
            packets += 1
            if time.monotonic() >= t_end:
                break
    return {"packets": packets, "late_steps": session.client.stats.late_steps,
            "max_late_ms": session.client.stats.max_late_ms}


# --- 1. a viewer page that stops reading --------------------------------------------------


async def stalled_viewer(seconds: float) -> dict[str, Any]:
    viewer = await LiveViewer(port=0, client_queue=16).start()
    got = 0
    try:
        stalled = await anyio.to_thread.run_sync(stalled_socket, viewer.port)  # the loop answers it
        async with connect(f"ws://127.0.0.1:{viewer.port}/ws", max_size=2**24) as reader, \
                anyio.create_task_group() as tg:

            async def read() -> None:
                nonlocal got
                with contextlib.suppress(ConnectionClosed):
                    async for msg in reader:
                        got += isinstance(msg, bytes)

            tg.start_soon(read)
            result = await realtime_session_into([viewer], seconds)
            await anyio.sleep(0.5)
            tg.cancel_scope.cancel()
        stalled.close()
    finally:
        await viewer.close()
    return {**result, "dropped_frames": viewer.dropped_frames,
            "stalled_page_disconnected": viewer.slow_disconnects >= 1, "reader_frames": got}


# --- 1b. a sink of one's own that stops taking packets (behind a QueuedSink) -------------


class _StopsAfter:
    """A sink whose ``on_packet`` never returns after its first ``n`` packets."""

    def __init__(self, n: int) -> None:
        self.n, self.got = n, 0

    async def on_packet(self, packet: Any) -> None:
        if self.got >= self.n:
            await anyio.sleep_forever()
        self.got += 1

    async def on_flush(self, from_seq: int) -> None:
        return None

    async def close(self) -> None:
        return None


async def stalled_sink(seconds: float) -> dict[str, Any]:
    from echoagent.sinks.queued import QueuedSink

    inner = _StopsAfter(10)
    async with QueuedSink(inner, max_queue=32, close_timeout=1.0) as queued:
        result = await realtime_session_into([queued], seconds)
    return {**result, "sink_got": inner.got, "dropped": queued.dropped, "abandoned": queued.abandoned}


# --- 2. a client that floods audio at 100x real time ---------------------------------------


async def flood(seconds: float, others: int = 3, speedup: float = 100.0) -> dict[str, Any]:
    async with MotionServer(FakeGenerator(), port=0) as server:
        counts = {"sent": 0, "motion": 0, "rate_limited": 0, "other_errors": 0}
        audio = np.zeros(SAMPLES_PER_STEP, np.float32)
        t_end = time.monotonic() + seconds

        async def flooder() -> None:
            async with connect(server.url, compression=None, max_size=None) as ws:
                await ws.recv()
                await ws.send('{"type":"open"}')
                await ws.recv()

                async def replies() -> None:
                    with contextlib.suppress(ConnectionClosed):
                        async for msg in ws:
                            if isinstance(msg, bytes):
                                counts["motion"] += 1
                            elif json.loads(msg).get("code") == p.RATE_LIMITED:
                                counts["rate_limited"] += 1
                            else:
                                counts["other_errors"] += 1

                async with anyio.create_task_group() as tg:
                    tg.start_soon(replies)
                    interval = STEP_SECONDS / speedup
                    t0 = time.monotonic()
                    while time.monotonic() < t_end:
                        await ws.send(p.encode_step(counts["sent"], audio, None))
                        counts["sent"] += 1
                        await anyio.sleep(max(0.0, t0 + counts["sent"] * interval - time.monotonic()))
                    await anyio.sleep(1.0)
                    tg.cancel_scope.cancel()

        results: list[dict[str, Any]] = []

        async def normal(k: int) -> None:
            async with RemoteGenerator(server.url) as remote, MotionClient(remote, realtime=True) as client:
                speech = tone(seconds + 2.0, freq=200.0 + 30 * k)
                client.push_audio(speech)
                n = 0
                async for _ in client:
                    n += 1
                    if time.monotonic() >= t_end:
                        break
                s = client.stats
                results.append({"packets": n, "late": s.late_steps, "max_late_ms": s.max_late_ms,
                                "errors": s.generator_errors})

        async with anyio.create_task_group() as tg:
            tg.start_soon(flooder)
            for k in range(others):
                tg.start_soon(normal, k)
    return {
        "flood_steps_sent": counts["sent"], "flood_rate_per_s": counts["sent"] / seconds,
        "flood_motion_replies": counts["motion"], "flood_rate_limited": counts["rate_limited"],
        "flood_other_errors": counts["other_errors"],
        "others": others, "others_packets": sum(r["packets"] for r in results),
        "others_late_steps": sum(r["late"] for r in results),
        "others_max_late_ms": max((r["max_late_ms"] for r in results), default=0.0),
        "others_generator_errors": sum(r["errors"] for r in results),
        "rate_limit_per_s": ServerLimits().max_steps_per_second,
    }


# --- 3. a thousand idle connections ----------------------------------------------------------


async def idle_connections(n: int, seconds: float, idle_timeout: float = 3.0) -> dict[str, Any]:
    raise_fd_limit(3 * n + 256)
    limits = ServerLimits(idle_timeout=idle_timeout, max_sessions=64)
    out: dict[str, Any] = {"connections": n}
    async with MotionServer(FakeGenerator(), port=0, limits=limits) as server:
        fds_before = open_fds()
        results: list[dict[str, Any]] = []
        held: list[Any] = []
        turned_away = 0

        async def normal() -> None:
            async with RemoteGenerator(server.url) as remote, MotionClient(remote, realtime=True) as client:
                client.push_audio(tone(seconds + 2.0))
                n_packets = 0
                t_end = time.monotonic() + seconds
                async for _ in client:
                    n_packets += 1
                    if time.monotonic() >= t_end:
                        break
                s = client.stats
                results.append({"packets": n_packets, "late": s.late_steps,
                                "max_late_ms": s.max_late_ms, "errors": s.generator_errors})

        async def idle_ws(stack: contextlib.AsyncExitStack) -> None:
            nonlocal turned_away
            try:
                ws = await stack.enter_async_context(connect(server.url, compression=None, open_timeout=30))
                with anyio.fail_after(30):
                    hello = json.loads(await ws.recv())
                if hello.get("type") == "error":
                    turned_away += 1
            except (OSError, ConnectionClosed, TimeoutError):
                turned_away += 1

        async with anyio.create_task_group() as tg, contextlib.AsyncExitStack() as stack:
            tg.start_soon(normal)
            await anyio.sleep(1.0)  # it is playing
            for i in range(n):
                if i % 2:
                    s = socket.socket()
                    s.setblocking(False)
                    with contextlib.suppress(BlockingIOError):
                        s.connect(("127.0.0.1", server.port))
                    held.append(s)
                else:
                    tg.start_soon(idle_ws, stack)
                if i % 50 == 49:
                    await anyio.sleep(0.01)
            await anyio.sleep(0.5)
            out["fds_during"] = open_fds()
            out["server_sessions_during"] = server.sessions
            while results == []:
                await anyio.sleep(0.1)
            for s in held:
                s.close()
        out["turned_away"] = turned_away
        with anyio.move_on_after(idle_timeout + 15):
            while server.sessions:
                await anyio.sleep(0.1)
        await anyio.sleep(0.5)
        out["server_sessions_after"] = server.sessions
        out["fds_before"] = fds_before
        out["fds_after"] = open_fds()
    r = results[0]
    out.update({"session_packets": r["packets"], "session_late_steps": r["late"],
                "session_max_late_ms": r["max_late_ms"], "session_generator_errors": r["errors"]})
    return out


async def main(args: argparse.Namespace) -> dict[str, Any]:
    return {
        # longer: the kernel's socket buffers take a few MB (a few hundred packets) before
        # the stalled page's own queue starts to fill
        "stalled_viewer": await stalled_viewer(args.viewer_seconds),
        "stalled_sink": await stalled_sink(args.seconds),
        "flood": await flood(args.seconds),
        "idle": await idle_connections(args.idle, args.seconds),
    }


def report(r: dict[str, Any]) -> str:
    v, k, f, i = r["stalled_viewer"], r["stalled_sink"], r["flood"], r["idle"]
    return "\n".join([
        "| case | the real-time session(s) | the hostile peer |", "|---|---|---|",
        f"| viewer page stops reading | {v['packets']} packets, {v['late_steps']} late steps "
        f"(max {v['max_late_ms']:.0f} ms); the reading page got {v['reader_frames']} frames | "
        f"{v['dropped_frames']} frames dropped for it, disconnected: {v['stalled_page_disconnected']} |",
        f"| a sink that stops taking packets (QueuedSink) | {k['packets']} packets, "
        f"{k['late_steps']} late steps (max {k['max_late_ms']:.0f} ms) | it took {k['sink_got']}, "
        f"{k['dropped']} dropped, given up on at close: {k['abandoned']} |",
        f"| client sends audio at 100x real time | {f['others']} sessions, {f['others_packets']} packets, "
        f"{f['others_late_steps']} late steps (max {f['others_max_late_ms']:.0f} ms), "
        f"{f['others_generator_errors']} failed steps | {f['flood_steps_sent']} steps sent "
        f"({f['flood_rate_per_s']:.0f}/s): {f['flood_motion_replies']} served, "
        f"{f['flood_rate_limited']} rate_limited, {f['flood_other_errors']} other errors |",
        f"| {i['connections']} idle connections | {i['session_packets']} packets, "
        f"{i['session_late_steps']} late steps (max {i['session_max_late_ms']:.0f} ms), "
        f"{i['session_generator_errors']} failed steps | {i['turned_away']} turned away at the "
        f"session limit; fds {i['fds_before']} before / {i['fds_during']} during / "
        f"{i['fds_after']} after the idle timeout |",
    ])


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--viewer-seconds", type=float, default=70.0)
    ap.add_argument("--idle", type=int, default=1000)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    import faulthandler

    faulthandler.dump_traceback_later(a.viewer_seconds + 10 * a.seconds + 120, exit=True)  # a hang
    res = anyio.run(main, a)
    print(json.dumps(res, indent=2) if a.json else report(res))
    sys.exit(0)
