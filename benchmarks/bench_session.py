"""Session and server latencies, in real time (numbers for docs/benchmarks.md).

    .venv/bin/python benchmarks/bench_session.py                      # shipped model, else fake
    .venv/bin/python benchmarks/bench_session.py --generator local-random --duration 60
    .venv/bin/python benchmarks/bench_session.py --sessions 1,2,4,8 --duration 600
    .venv/bin/python benchmarks/bench_session.py --generator local --step-frames 8,4

Measures: first agent audio -> first packet carrying it; tool call -> packet where the
action starts (and whether that is the next step); interruption -> flush and -> idle
motion; added latency audio-in -> packet-out (p50/p95) with audio fed in real-time 20 ms
chunks; server round trip per step on loopback; concurrent real-time sessions on one
server over ``--duration`` seconds, with late steps and audio/motion pts drift.

``--generator``: ``auto`` (shipped weights if present, else ``fake``), ``local`` (shipped
weights), ``local-random`` (the reference architecture, random init: real compute, not
real motion), ``fake``.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from typing import Any

import anyio
import numpy as np

from echoagent.client import MotionClient
from echoagent.client.driver import ClientStats
from echoagent.constants import SAMPLE_RATE, SAMPLES_PER_STEP, STEP_SECONDS, step_pts
from echoagent.events import AgentAudio, Interruption, ToolCall
from echoagent.generator.base import GeneratorConfig, MotionGenerator
from echoagent.generator.remote import RemoteGenerator
from echoagent.motion.clip import MotionClip
from echoagent.packets import ActionStarted
from echoagent.server import MotionServer, ServerLimits
from echoagent.session import AvatarSession
from echoagent.testing import FakeGenerator, FakeVoiceAgent, tone


def make_generator(kind: str) -> tuple[MotionGenerator, str]:
    if kind in ("auto", "local"):
        from echoagent.errors import WeightsError
        from echoagent.generator.local import LocalGenerator

        gen = LocalGenerator(threads=1)
        try:
            gen.load()
            return gen, "shipped reference model (LocalGenerator, CPU, 1 thread)"
        except WeightsError as err:
            if kind == "local":
                raise SystemExit(f"shipped weights missing: {err}") from err
            return FakeGenerator(), "FakeGenerator (shipped weights not present)"
    if kind == "local-random":
        import torch

        from echoagent.generator.local import LocalGenerator

        torch.set_num_threads(1)
        return LocalGenerator.random_init("tiny"), "reference architecture, random init (tiny, CPU, 1 thread)"
    return FakeGenerator(), "FakeGenerator"


def exemplar_loader(ref: str) -> MotionClip:
    try:
        from echoagent.motion.exemplars import load_exemplar

        return load_exemplar(ref)
    except ImportError:
        from echoagent.motion.skeleton import NUM_JOINTS

        rot = np.zeros((60, NUM_JOINTS, 4), np.float32)
        rot[..., 0] = 1.0
        return MotionClip(np.zeros((60, 3), np.float32), rot)


def frame_speeds(packet: Any) -> np.ndarray:
    """Per-frame mean joint angular speed (rad/frame) inside one packet."""
    q = packet.motion.rotations.astype(np.float64)
    dots = np.abs(np.sum(q[1:] * q[:-1], axis=-1)).clip(0.0, 1.0)
    return np.asarray(np.mean(2.0 * np.arccos(dots), axis=-1))


def rounded(values: list[float]) -> list[int | None]:
    """Whole milliseconds for the JSON report (None: never reached)."""
    return [round(x) if math.isfinite(x) else None for x in values]


pct = ClientStats.percentile


async def feed_realtime(agent: FakeVoiceAgent, audio: np.ndarray, response_id: str,
                        chunk_s: float = 0.02, item_id: str | None = None) -> None:
    n = int(chunk_s * SAMPLE_RATE)
    t0 = time.monotonic()
    for k, i in enumerate(range(0, audio.size, n)):
        agent.push(AgentAudio(audio[i : i + n], response_id=response_id, item_id=item_id))
        await anyio.sleep(max(0.0, t0 + (k + 1) * chunk_s - time.monotonic()))


async def bench_session(gen: MotionGenerator, trials: int, step_frames: int = 8) -> dict[str, Any]:
    """One realtime session: first packet, tool call, barge-in, audio latency (its steps
    ``step_frames`` long)."""
    first_ms: list[float] = []
    tool_ms: list[float] = []
    tool_steps: list[int] = []
    flush_ms: list[float] = []
    idle_ms: list[float] = []
    gesture_idle_ms: list[float] = []  # the same with a gesture running at the barge-in
    silent_ms: list[float] = []  # until the first packet generated from silence plays
    agent = FakeVoiceAgent(end=False)
    session = AvatarSession(agent, gen, realtime=True, exemplar_loader=exemplar_loader,
                            config=GeneratorConfig(step_frames=step_frames))
    step = session.client.step
    marks: dict[str, Any] = {}
    jitter = np.random.default_rng(0)
    async with session, anyio.create_task_group() as tg:
        packets = session.packets()

        async def next_packet() -> Any:
            return await packets.__anext__()

        # idle baseline
        # idle baseline: the same 1.6 s of idle motion (after 0.53 s) for any step size, so a
        # shorter step does not see a lower maximum from fewer frames
        per_8 = 8 // step.frames
        idle = [frame_speeds(await next_packet()).max() for _ in range(8 * per_8)][2 * per_8:]
        idle_level = max(idle) * 1.5 + 1e-6
        async def barge_in(rid: str) -> float:
            """Interrupt ``rid`` at a seeded point inside a step; flush and silent-packet
            times are recorded, the time to idle motion (on the playout clock) returned."""
            await anyio.sleep(float(jitter.uniform(0.0, step.seconds)))
            played_at = session.client.played_seconds()
            n_barge = len(session.barge_ins)
            agent.push(Interruption(response_id=rid))
            while len(session.barge_ins) == n_barge:
                await anyio.sleep(0.001)
            b = session.barge_ins[-1]
            flush_ms.append((b.flushed_at - b.at) * 1000)
            silent_ms.append((step.pts(b.result.from_seq) - played_at) * 1000)
            while True:  # the first frame, on the playout clock, moving no more than idle
                p = await next_packet()
                speeds = frame_speeds(p)
                calm = [i for i in range(len(speeds)) if speeds[i:].max() <= idle_level]
                if p.seq >= b.result.from_seq and calm:
                    return (p.pts + (calm[0] + 1) / 30 - played_at) * 1000
                if p.pts > step.pts(b.result.from_seq) + 10.0:
                    return math.inf

        for trial in range(trials):
            rid = f"r{trial}"
            # 1. first agent audio -> first packet carrying it (arriving anywhere in a step)
            await anyio.sleep(float(jitter.uniform(0.0, step.seconds)))
            t = time.monotonic()
            tg.start_soon(feed_realtime, agent, tone(3.0), rid, 0.02, f"item{trial}")
            while True:
                p = await next_packet()
                if np.abs(p.audio).max() > 0:
                    first_ms.append((time.monotonic() - t) * 1000)
                    break
            # 2. interruption while the agent speaks -> flush, -> idle motion
            for _ in range(3):
                await next_packet()
            idle_ms.append(await barge_in(rid))
            for _ in range(4):
                await next_packet()
            # 3. tool call -> the packet where the action starts; then an interruption
            # during the gesture (which ends it: the arms come down before the idle)
            rid = f"g{trial}"
            tg.start_soon(feed_realtime, agent, tone(3.0), rid, 0.02, f"gitem{trial}")
            call_id = f"c{trial}"
            await anyio.sleep(float(jitter.uniform(0.0, step.seconds)))
            marks["next_seq"] = session.client.next_seq
            t = time.monotonic()
            agent.push(ToolCall(call_id, "send_action", {"action": "raise_up_both_hands"}))
            while True:
                p = await next_packet()
                if any(isinstance(e, ActionStarted) for e in p.events):
                    tool_ms.append((time.monotonic() - t) * 1000)
                    tool_steps.append(p.seq - marks["next_seq"])
                    break
            for _ in range(3):
                await next_packet()
            gesture_idle_ms.append(await barge_in(rid))
            for _ in range(4):
                await next_packet()
        # 4. added latency with real-time input
        session.client.stats.audio_latency_ms.clear()
        tg.start_soon(feed_realtime, agent, tone(4.0), "lat")
        for _ in range(int(4.0 / step.seconds) + 3):
            await next_packet()
        lat = list(session.client.stats.audio_latency_ms)
        stats = session.client.stats
        tg.cancel_scope.cancel()
    return {
        "first_audio_to_first_packet_ms": statistics.median(first_ms),
        "tool_call_to_action_packet_ms_first": tool_ms[0],  # exemplar not yet tokenized
        "tool_call_to_action_packet_ms_cached": statistics.median(tool_ms[1:] or tool_ms),
        "tool_call_steps_after_next_first": tool_steps[0],
        "tool_call_steps_after_next_cached": max(tool_steps[1:] or tool_steps),
        "interruption_to_flush_ms_p50": statistics.median(flush_ms),
        "interruption_to_flush_ms_max": max(flush_ms),
        "interruption_to_idle_ms_p50": statistics.median(idle_ms),
        "interruption_to_idle_ms_p90": pct(idle_ms, 90),
        "interruption_to_idle_ms_all": rounded(idle_ms),
        "interruption_during_gesture_to_idle_ms_p50": statistics.median(gesture_idle_ms),
        "interruption_during_gesture_to_idle_ms_all": rounded(gesture_idle_ms),
        "interruption_to_silent_packet_ms_p50": statistics.median(silent_ms),
        "added_latency_ms_p50": pct(lat, 50),
        "added_latency_ms_p95": pct(lat, 95),
        "step_ms_p50": pct(list(stats.step_ms), 50),
        "late_steps": stats.late_steps,
        "trials": trials,
        "step_frames": step_frames,
    }


async def bench_roundtrip(gen: MotionGenerator, steps: int) -> dict[str, Any]:
    audio = tone(steps * STEP_SECONDS + 1)
    local = await gen.open()
    t_local = []
    for i in range(steps):
        t = time.perf_counter()
        await local.step(audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP])
        t_local.append((time.perf_counter() - t) * 1000)
    await local.close()
    async with MotionServer(gen, port=0) as server, RemoteGenerator(server.url) as remote:
        s = await remote.open()
        t_remote = []
        for i in range(steps):
            t = time.perf_counter()
            await s.step(audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP])
            t_remote.append((time.perf_counter() - t) * 1000)
        await s.close()
    return {
        "local_step_ms_p50": pct(t_local, 50),
        "remote_step_ms_p50": pct(t_remote, 50),
        "remote_step_ms_p95": pct(t_remote, 95),
        "wire_overhead_ms_p50": pct(t_remote, 50) - pct(t_local, 50),
        "steps": steps,
    }


async def bench_concurrency(gen: MotionGenerator, n: int, duration: float) -> dict[str, Any]:
    """``n`` realtime clients on one server, speech fed continuously, for ``duration`` s."""
    limits = ServerLimits(max_sessions=max(64, n))
    async with MotionServer(gen, port=0, limits=limits) as server:
        return await concurrent_clients(server.url, n, duration)


async def concurrent_clients(url: str, n: int, duration: float,
                             token: str | None = None) -> dict[str, Any]:
    """``n`` realtime `MotionClient`s over `RemoteGenerator` on the motion server at
    ``url`` (``echoagent serve`` or its Ray Serve app), speech fed continuously."""
    results: list[dict[str, Any]] = []

    async def one(k: int) -> None:
        async with RemoteGenerator(url, token=token) as remote, MotionClient(
            remote, realtime=True, exemplar_loader=exemplar_loader
        ) as client:
            speech = tone(4.0, freq=180 + 20 * k)
            t_end = time.monotonic() + duration
            drift = 0.0
            count = 0
            mismatched = 0
            async with anyio.create_task_group() as tg:

                async def feed() -> None:
                    while True:
                        client.push_audio(speech)
                        await anyio.sleep(4.0)

                tg.start_soon(feed)
                async for p in client:
                    count += 1
                    drift = max(drift, abs(p.pts - step_pts(p.seq)))
                    if p.audio.size != SAMPLES_PER_STEP or p.motion.rotations.shape[0] != 8:
                        mismatched += 1
                    if time.monotonic() >= t_end:
                        break
                tg.cancel_scope.cancel()
            s = client.stats
            results.append({"packets": count, "late": s.late_steps, "max_late_ms": s.max_late_ms,
                            "drift_s": drift, "mismatched": mismatched,
                            "reconnects": getattr(client._session, "reconnects", 0)})

    async with anyio.create_task_group() as tg:
        for k in range(n):
            tg.start_soon(one, k)
    return {
        "sessions": n,
        "duration_s": duration,
        "packets": sum(r["packets"] for r in results),
        "late_steps": sum(r["late"] for r in results),
        "max_late_ms": max(r["max_late_ms"] for r in results),
        "pts_drift_s": max(r["drift_s"] for r in results),
        "audio_motion_mismatch": sum(r["mismatched"] for r in results),
        "reconnects": sum(r["reconnects"] for r in results),
        "realtime": all(r["late"] == 0 for r in results),
    }


async def step_sizes(gen: MotionGenerator, trials: int, frames: list[int]) -> list[dict[str, Any]]:
    """The one-session measures for each step size, in turn, each session talking to the
    motion server on loopback (`RemoteGenerator` -> `MotionServer` -> ``gen``): the
    protocol carries the session's step size."""
    out = []
    async with MotionServer(gen, port=0) as server, RemoteGenerator(server.url) as remote:
        for f in frames:
            out.append(await bench_session(remote, trials, f))
    return out


async def main(args: argparse.Namespace) -> dict[str, Any]:
    gen, label = make_generator(args.generator)
    out: dict[str, Any] = {"generator": label}
    if gen.__class__.__name__ != "FakeGenerator":
        s = await gen.open()  # warm up: load weights, first-step compile
        await s.step(np.zeros(SAMPLES_PER_STEP, np.float32))
        await s.close()
    if args.step_frames:
        out["step_sizes"] = await step_sizes(gen, args.trials,
                                             [int(f) for f in args.step_frames.split(",")])
        return out
    out["session"] = await bench_session(gen, args.trials)
    out["roundtrip"] = await bench_roundtrip(gen, args.steps)
    out["concurrency"] = [
        await bench_concurrency(gen, int(n), args.duration) for n in args.sessions.split(",")
    ]
    return out


STEP_SIZE_ROWS = (
    ("step_frames", "frames per step", "{:d}"),
    ("added_latency_ms_p50", "added latency audio-in -> packet-out, p50 (ms)", "{:.0f}"),
    ("added_latency_ms_p95", "added latency audio-in -> packet-out, p95 (ms)", "{:.0f}"),
    ("first_audio_to_first_packet_ms", "first agent audio -> first packet (ms)", "{:.0f}"),
    ("interruption_to_flush_ms_p50", "interruption -> flush, p50 (ms)", "{:.2f}"),
    ("interruption_to_idle_ms_p50", "interruption while speaking -> idle motion, p50 (ms)", "{:.0f}"),
    ("interruption_to_idle_ms_p90", "interruption while speaking -> idle motion, p90 (ms)", "{:.0f}"),
    ("interruption_during_gesture_to_idle_ms_p50", "interruption during a gesture -> idle, p50 (ms)",
     "{:.0f}"),
    ("tool_call_to_action_packet_ms_cached", "tool call -> action packet, cached (ms)", "{:.0f}"),
    ("step_ms_p50", "generator step through the server, p50 (ms)", "{:.1f}"),
    ("late_steps", "late steps", "{:d}"),
)


def report_step_sizes(r: dict[str, Any]) -> str:
    runs = r["step_sizes"]
    lines = [f"Generator: {r['generator']}, one real-time session over the motion server "
             "(loopback), each step size in turn.", "",
             "| measure | " + " | ".join(f"{x['step_frames']}-frame steps" for x in runs) + " |",
             "|---|" + "---|" * len(runs)]
    for key, label, fmt in STEP_SIZE_ROWS[1:]:
        lines.append(f"| {label} | " + " | ".join(fmt.format(x[key]) for x in runs) + " |")
    return "\n".join(lines)


def report(r: dict[str, Any]) -> str:
    if "step_sizes" in r:
        return report_step_sizes(r)
    s, rt = r["session"], r["roundtrip"]
    lines = [
        f"Generator: {r['generator']}.",
        "",
        "| measure | value | goal |",
        "|---|---|---|",
        f"| first agent audio -> first packet carrying it | {s['first_audio_to_first_packet_ms']:.0f} ms | |",
        f"| tool call -> packet where the action starts, first call (tokenizes the exemplar) | "
        f"{s['tool_call_to_action_packet_ms_first']:.0f} ms; "
        f"{s['tool_call_steps_after_next_first']} steps after the next step | the next step |",
        f"| tool call -> packet where the action starts, cached exemplar | "
        f"{s['tool_call_to_action_packet_ms_cached']:.0f} ms; "
        f"{s['tool_call_steps_after_next_cached']} steps after the next step | the next step |",
        f"| interruption -> flush (p50 / max) | {s['interruption_to_flush_ms_p50']:.2f} / "
        f"{s['interruption_to_flush_ms_max']:.2f} ms | < 20 ms |",
        f"| interruption -> first packet generated from silence plays | "
        f"{s['interruption_to_silent_packet_ms_p50']:.0f} ms | |",
        f"| interruption while speaking -> idle motion (playout clock; p50 / p90) | "
        f"{s['interruption_to_idle_ms_p50']:.0f} / {s['interruption_to_idle_ms_p90']:.0f} ms | < 500 ms |",
        f"| interruption during a gesture -> idle motion (the gesture ends; p50) | "
        f"{s['interruption_during_gesture_to_idle_ms_p50']:.0f} ms | |",
        f"| added latency audio-in -> packet-out (p50 / p95) | {s['added_latency_ms_p50']:.0f} / "
        f"{s['added_latency_ms_p95']:.0f} ms | |",
        f"| generator step, local (p50) | {rt['local_step_ms_p50']:.2f} ms | |",
        f"| server round trip per step, loopback (p50 / p95) | {rt['remote_step_ms_p50']:.2f} / "
        f"{rt['remote_step_ms_p95']:.2f} ms (wire overhead {rt['wire_overhead_ms_p50']:.2f} ms) | |",
        "",
        "| concurrent real-time sessions | duration | packets | late steps | max late | pts drift | audio/motion mismatch |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in r["concurrency"]:
        lines.append(
            f"| {c['sessions']} | {c['duration_s']:g} s | {c['packets']} | {c['late_steps']} | "
            f"{c['max_late_ms']:.0f} ms | {c['pts_drift_s']:g} s | {c['audio_motion_mismatch']} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--generator", default="auto", choices=["auto", "local", "local-random", "fake"])
    ap.add_argument("--trials", type=int, default=3)
    ap.add_argument("--steps", type=int, default=60, help="steps for the round-trip timing")
    ap.add_argument("--sessions", default="1,2,4,8", help="concurrency levels to try")
    ap.add_argument("--duration", type=float, default=30.0,
                    help="seconds per concurrency level (the issue's bound: 600)")
    ap.add_argument("--step-frames", default="",
                    help="e.g. 8,4: only the one-session measures, per step size, over the "
                         "motion server (issue 19 item 4)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    a = ap.parse_args()
    result = anyio.run(main, a)
    print(json.dumps(result, indent=2, default=str) if a.json else report(result))
    sys.exit(0)
