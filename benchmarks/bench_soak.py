"""Soak: real-time sessions on one `echoagent serve`, for an hour (numbers for docs/benchmarks.md).

    nice -n 10 .venv/bin/python benchmarks/bench_soak.py --duration 3600 --json soak.json
    .venv/bin/python benchmarks/bench_soak.py --duration 120 --warmup 30 --generator fake \
        --cycle 3 --reconnect-every 30 --sample-every 5 --timing-advisory   # CI (.ci/run)

``--sessions`` (4) real-time `AvatarSession`s, each with its own `FakeVoiceAgent` and its own
`RemoteGenerator`, talk to one ``echoagent serve`` subprocess. Every ``--cycle`` seconds a
session gets agent speech (fed in real-time 20 ms chunks), a tool call (``send_action``)
and a barge-in. Every ``--reconnect-every`` seconds (staggered across sessions) it goes
through a reconnect, alternating the two kinds: its motion-server TCP connection is cut
(through a per-session TCP relay, so the `RemoteGenerator` reconnects as it would after a
network drop), or its voice agent drops (`Disconnect`; a fresh agent comes back through
the session's ``reconnect``), with a tool call in flight at that moment.

Measured: the server's and this process's RSS and open file descriptors every
``--sample-every`` seconds; RSS growth from the end of ``--warmup`` to the end; pts drift
(wall clock elapsed since a session's first packet minus its playout clock: what late
steps add up to); late steps; packets whose audio and motion are not one step long; every
tool call answered exactly once (counted over all the agents of a session, old and new).
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import json
import math
import os
import re
import subprocess
import sys
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import anyio
import anyio.abc

from echoagent.constants import SAMPLES_PER_STEP, step_pts
from echoagent.events import AgentAudio, Interruption, ToolCall
from echoagent.generator.remote import RemoteGenerator
from echoagent.session import AvatarSession
from echoagent.testing import Disconnect, FakeVoiceAgent, tone

ACTIONS = ("thinking", "raise_up_both_hands", "look_around", "disagree")


# --- the process under test -------------------------------------------------------------


def start_server(generator: str, max_sessions: int) -> tuple[subprocess.Popen[str], str]:
    """``echoagent serve`` on a free loopback port; returns the process and its URL."""
    exe = Path(sys.executable).with_name("echoagent")
    cmd = [str(exe) if exe.exists() else sys.executable, *([] if exe.exists() else ["-m", "echoagent.cli"]),
           "serve", "--port", "0", "--generator", generator, "--max-sessions", str(max_sessions),
           "--idle-timeout", "600"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    assert proc.stdout is not None
    deadline = time.monotonic() + 180
    for line in proc.stdout:
        m = re.search(r"(ws://\S+)", line)
        if m:
            return proc, m.group(1).rstrip("/") + "/"
        if time.monotonic() > deadline:
            break
    proc.kill()
    raise SystemExit(f"echoagent serve did not start (exit {proc.poll()})")


def rss_bytes(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    return 0


def open_fds(pid: int) -> int:
    return len(os.listdir(f"/proc/{pid}/fd"))


# --- a TCP relay we can cut -------------------------------------------------------------


class Relay:
    """Forwards loopback TCP to the server; `cut` drops every connection through it."""

    def __init__(self, target_port: int) -> None:
        self.target_port = target_port
        self.port = 0
        self.cuts = 0
        self.connections = 0
        self._streams: set[anyio.abc.SocketStream] = set()

    async def run(self, task_status: anyio.abc.TaskStatus[None] = anyio.TASK_STATUS_IGNORED) -> None:
        listener = await anyio.create_tcp_listener(local_host="127.0.0.1", local_port=0)
        self.port = int(listener.extra(anyio.abc.SocketAttribute.local_port))
        task_status.started()
        await listener.serve(self._pair)

    async def _pair(self, client: anyio.abc.SocketStream) -> None:
        try:
            server = await anyio.connect_tcp("127.0.0.1", self.target_port)
        except OSError:
            await client.aclose()
            return
        self.connections += 1
        self._streams |= {client, server}
        try:
            async with client, server, anyio.create_task_group() as tg:
                tg.start_soon(self._pipe, client, server, tg.cancel_scope)
                tg.start_soon(self._pipe, server, client, tg.cancel_scope)
        finally:
            self._streams -= {client, server}

    @staticmethod
    async def _pipe(src: anyio.abc.SocketStream, dst: anyio.abc.SocketStream,
                    scope: anyio.CancelScope) -> None:
        with contextlib.suppress(anyio.EndOfStream, anyio.BrokenResourceError,
                                 anyio.ClosedResourceError, OSError):
            async for chunk in src:
                await dst.send(chunk)
        scope.cancel()

    async def cut(self) -> None:
        self.cuts += 1
        for stream in list(self._streams):
            with contextlib.suppress(Exception):
                await stream.aclose()


# --- one session ------------------------------------------------------------------------


@dataclass
class SessionReport:
    packets: int = 0
    late_steps: int = 0
    max_late_ms: float = 0.0
    pts_drift_s: float = 0.0
    mismatched: int = 0
    tool_calls: int = 0
    answered_once: int = 0
    answered_twice_or_more: int = 0
    unanswered: list[str] = field(default_factory=list)
    barge_ins: int = 0
    relay_connections: int = 0  # motion-server connections made (first ones included)
    agent_reconnects: int = 0
    relay_cuts: int = 0


async def run_session(k: int, server_port: int, args: argparse.Namespace, t_end: float) -> SessionReport:
    relay = Relay(server_port)
    agents: list[FakeVoiceAgent] = [FakeVoiceAgent(end=False)]
    report = SessionReport()

    async def reconnect_agent() -> FakeVoiceAgent:
        agents.append(FakeVoiceAgent(end=False))
        report.agent_reconnects += 1
        return agents[-1]

    async with anyio.create_task_group() as outer:
        await outer.start(relay.run)
        remote = RemoteGenerator(f"ws://127.0.0.1:{relay.port}/", reconnect_attempts=20,
                                 reconnect_backoff=0.1)
        await remote.connect()
        session = AvatarSession(agents[0], remote, realtime=True, reconnect=reconnect_agent,
                                reconnect_backoff=0.2, end_with_agent=False)
        for name in ACTIONS:  # tokenized up front, as `echoagent simulate` does
            await session.client.exemplar_for(name)
        issued: list[str] = []
        ids = itertools.count()
        speech = tone(args.cycle * 0.5, freq=170.0 + 25 * k)
        first_packet_wall: float | None = None
        async with session, anyio.create_task_group() as tg:

            def agent() -> FakeVoiceAgent:
                return session.adapter  # type: ignore[return-value]  # always a FakeVoiceAgent

            async def speak(rid: str) -> None:
                n = int(0.02 * 24000)
                t0 = time.monotonic()
                for j, i in enumerate(range(0, speech.size, n)):
                    agent().push(AgentAudio(speech[i : i + n], response_id=rid, item_id=rid))
                    await anyio.sleep(max(0.0, t0 + (j + 1) * 0.02 - time.monotonic()))

            def call_tool() -> None:
                call_id = f"s{k}-c{next(ids)}"
                issued.append(call_id)
                action = ACTIONS[len(issued) % len(ACTIONS)]
                agent().push(ToolCall(call_id, "send_action", {"action": action}))

            async def drive() -> None:
                stagger = args.reconnect_every * k / max(1, args.sessions)
                next_reconnect = time.monotonic() + stagger + args.reconnect_every / 2
                kind = k % 2
                for cycle in itertools.count():
                    t_cycle = time.monotonic()
                    if t_cycle + args.cycle > t_end:
                        return
                    rid = f"s{k}-r{cycle}"
                    tg.start_soon(speak, rid)
                    await anyio.sleep(args.cycle * 0.15)
                    call_tool()
                    await anyio.sleep(args.cycle * 0.15)
                    agent().push(Interruption(response_id=rid))
                    if time.monotonic() >= next_reconnect:
                        next_reconnect += args.reconnect_every
                        if kind == 0:
                            await relay.cut()
                        else:  # a tool call in flight as the agent drops
                            call_tool()
                            agent().push(Disconnect("soak: agent connection dropped"))
                        kind ^= 1
                    await anyio.sleep(max(0.0, t_cycle + args.cycle - time.monotonic()))

            async def consume() -> None:
                nonlocal first_packet_wall
                async for p in session.packets():
                    if first_packet_wall is None:
                        first_packet_wall = time.monotonic()
                    report.packets += 1
                    if p.audio.size != SAMPLES_PER_STEP or p.motion.rotations.shape[0] != 8 \
                            or abs(p.pts - step_pts(p.seq)) > 1e-9:
                        report.mismatched += 1
                    if first_packet_wall is not None:
                        wall = time.monotonic() - first_packet_wall
                        report.pts_drift_s = max(report.pts_drift_s,
                                                 wall - session.client.played_seconds())

            tg.start_soon(consume)
            await drive()
            await anyio.sleep(3.0)  # the last tool calls get answered
            tg.cancel_scope.cancel()
        answers = Counter(r[0] for a in agents for r in a.tool_results)
        report.tool_calls = len(issued)
        report.answered_once = sum(1 for c in issued if answers[c] == 1)
        report.answered_twice_or_more = sum(1 for c in issued if answers[c] > 1)
        report.unanswered = [c for c in issued if answers[c] == 0]
        s = session.client.stats
        report.late_steps, report.max_late_ms = s.late_steps, s.max_late_ms
        report.barge_ins = len(session.barge_ins)
        report.relay_connections = relay.connections
        report.relay_cuts = relay.cuts
        await remote.aclose()
        outer.cancel_scope.cancel()
    return report


# --- the run ----------------------------------------------------------------------------


async def soak(args: argparse.Namespace) -> dict[str, Any]:
    proc, url = start_server(args.generator, max(64, args.sessions * 4))
    port = int(url.rsplit(":", 1)[1].strip("/"))
    samples: list[dict[str, float]] = []
    reports: list[SessionReport] = []
    t_start = time.monotonic()
    t_end = t_start + args.duration
    try:
        async with anyio.create_task_group() as tg:

            async def sample() -> None:
                while True:
                    samples.append({"t": time.monotonic() - t_start,
                                    "server_rss": rss_bytes(proc.pid), "server_fds": open_fds(proc.pid),
                                    "client_rss": rss_bytes(os.getpid()), "client_fds": open_fds(os.getpid())})
                    if args.progress:
                        s = samples[-1]
                        print(f"[soak] t={s['t']:7.0f}s server rss {s['server_rss'] / 2**20:7.1f} MiB "
                              f"fds {s['server_fds']:.0f}; client rss {s['client_rss'] / 2**20:7.1f} MiB "
                              f"fds {s['client_fds']:.0f}", file=sys.stderr, flush=True)
                    await anyio.sleep(args.sample_every)

            async def one(k: int) -> None:
                reports.append(await run_session(k, port, args, t_end))

            tg.start_soon(sample)
            async with anyio.create_task_group() as sessions:
                for k in range(args.sessions):
                    sessions.start_soon(one, k)
            await anyio.sleep(min(5.0, args.sample_every))  # the server lets the sessions go
            samples.append({"t": time.monotonic() - t_start, "server_rss": rss_bytes(proc.pid),
                            "server_fds": open_fds(proc.pid), "client_rss": rss_bytes(os.getpid()),
                            "client_fds": open_fds(os.getpid())})
            tg.cancel_scope.cancel()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
    return summarise(args, samples, reports, proc.returncode)


def growth(samples: list[dict[str, float]], key: str, warmup: float, during: list[dict[str, float]]) -> dict[str, float]:
    base = next((s[key] for s in samples if s["t"] >= warmup), samples[0][key])
    after = [s[key] for s in during if s["t"] >= warmup] or [base]
    return {"at_warmup": base, "end": after[-1], "max": max(after),
            "growth_pct": (after[-1] - base) / base * 100 if base else math.nan,
            "max_growth_pct": (max(after) - base) / base * 100 if base else math.nan}


def summarise(args: argparse.Namespace, samples: list[dict[str, float]], reports: list[SessionReport],
              server_exit: int | None) -> dict[str, Any]:
    during = samples[:-1] if len(samples) > 1 else samples  # the last one: sessions gone
    idle_before = samples[0]
    idle_after = samples[-1]
    totals = {name: sum(getattr(r, name) for r in reports) for name in (
        "packets", "late_steps", "mismatched", "tool_calls", "answered_once",
        "answered_twice_or_more", "barge_ins", "agent_reconnects", "relay_cuts",
        "relay_connections")}
    return {
        "generator": args.generator,
        "sessions": args.sessions,
        "duration_s": args.duration,
        "warmup_s": args.warmup,
        "cycle_s": args.cycle,
        "reconnect_every_s": args.reconnect_every,
        "server_rss": growth(samples, "server_rss", args.warmup, during),
        "client_rss": growth(samples, "client_rss", args.warmup, during),
        "server_fds": {**growth(samples, "server_fds", args.warmup, during),
                       "before_sessions": idle_before["server_fds"], "after_sessions": idle_after["server_fds"]},
        "client_fds": {**growth(samples, "client_fds", args.warmup, during),
                       "before_sessions": idle_before["client_fds"], "after_sessions": idle_after["client_fds"]},
        "pts_drift_s": max((r.pts_drift_s for r in reports), default=math.nan),
        "max_late_ms": max((r.max_late_ms for r in reports), default=0.0),
        **totals,
        "unanswered": [c for r in reports for c in r.unanswered],
        "server_exit": server_exit,
        "samples": samples,  # the RSS / fd curve, every --sample-every seconds
    }


TIMING_GOALS = ("pts drift 0 (< 1 ms)",)  # wall-clock goals: advisory on a shared CI runner


def verdicts(r: dict[str, Any]) -> dict[str, bool]:
    """The soak's goals (issue 14), each True when met."""
    return {
        "server RSS growth < 5 % after warm-up": r["server_rss"]["growth_pct"] < 5.0,
        "no server fd growth": r["server_fds"]["end"] <= r["server_fds"]["at_warmup"]
        and r["server_fds"]["after_sessions"] <= r["server_fds"]["before_sessions"],
        "no client fd growth": r["client_fds"]["end"] <= r["client_fds"]["at_warmup"],
        "pts drift 0 (< 1 ms)": r["pts_drift_s"] < 0.001 and r["late_steps"] == 0,
        "every tool call answered exactly once": r["tool_calls"] > 0
        and r["answered_once"] == r["tool_calls"],
        "no audio/motion mismatch": r["mismatched"] == 0,
        "reconnects happened": r["agent_reconnects"] > 0 and r["relay_cuts"] > 0,
    }


def report_markdown(r: dict[str, Any]) -> str:
    mib = 2**20
    sr, cr, sf = r["server_rss"], r["client_rss"], r["server_fds"]
    rows = [
        "| measure | value |", "|---|---|",
        f"| sessions x duration | {r['sessions']} x {r['duration_s']:g} s (generator {r['generator']}) |",
        f"| server RSS at {r['warmup_s']:g} s / end / max | {sr['at_warmup'] / mib:.1f} / {sr['end'] / mib:.1f} / "
        f"{sr['max'] / mib:.1f} MiB ({sr['growth_pct']:+.2f} %) |",
        f"| client RSS at {r['warmup_s']:g} s / end / max | {cr['at_warmup'] / mib:.1f} / {cr['end'] / mib:.1f} / "
        f"{cr['max'] / mib:.1f} MiB ({cr['growth_pct']:+.2f} %) |",
        f"| server fds before / at warm-up / end / max / after | {sf['before_sessions']:.0f} / {sf['at_warmup']:.0f} / "
        f"{sf['end']:.0f} / {sf['max']:.0f} / {sf['after_sessions']:.0f} |",
        f"| client fds before / after | {r['client_fds']['before_sessions']:.0f} / "
        f"{r['client_fds']['after_sessions']:.0f} |",
        f"| packets / late steps / max late | {r['packets']} / {r['late_steps']} / {r['max_late_ms']:.0f} ms |",
        f"| pts drift (wall - playout clock) | {r['pts_drift_s'] * 1000:.1f} ms |",
        f"| audio/motion mismatched packets | {r['mismatched']} |",
        f"| tool calls / answered exactly once / twice+ / never | {r['tool_calls']} / {r['answered_once']} / "
        f"{r['answered_twice_or_more']} / {len(r['unanswered'])} |",
        f"| barge-ins | {r['barge_ins']} |",
        f"| reconnects: motion-server connection cut / voice agent dropped | {r['relay_cuts']} / "
        f"{r['agent_reconnects']} |",
        f"| motion-server connections made (all sessions, first ones included) | {r['relay_connections']} |",
    ]
    rows += ["", *[f"- {'PASS' if ok else 'FAIL'}: {name}" for name, ok in verdicts(r).items()]]
    return "\n".join(rows)


def failed(r: dict[str, Any], timing_advisory: bool = False) -> list[str]:
    """The goals not met; with ``timing_advisory`` the wall-clock ones do not count."""
    return [name for name, ok in verdicts(r).items()
            if not ok and not (timing_advisory and name in TIMING_GOALS)]


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--generator", default="local", help="echoagent serve --generator (local or fake)")
    ap.add_argument("--sessions", type=int, default=4)
    ap.add_argument("--duration", type=float, default=3600.0)
    ap.add_argument("--warmup", type=float, default=300.0, help="RSS growth counts from here")
    ap.add_argument("--cycle", type=float, default=5.0, help="seconds between barge-ins / tool calls")
    ap.add_argument("--reconnect-every", type=float, default=180.0)
    ap.add_argument("--sample-every", type=float, default=10.0)
    ap.add_argument("--json", default=None, help="also write the result here")
    ap.add_argument("--progress", action="store_true", help="print each sample to stderr")
    ap.add_argument("--timing-advisory", action="store_true",
                    help="CI: report pts drift / late steps but do not fail on them (a shared "
                         "runner's scheduling is not the code's); every other goal still fails")
    return ap.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    result = anyio.run(soak, args)
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2, default=str) + "\n")
    print(report_markdown(result))
    missed = failed(result, args.timing_advisory)
    if missed:
        print("soak failed: " + "; ".join(missed), file=sys.stderr)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
