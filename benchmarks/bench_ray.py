"""The motion server on Ray Serve next to a single ``echoagent serve`` (docs/benchmarks.md).

    .venv/bin/python benchmarks/bench_ray.py --generator fake --sessions 4 --duration 60
    .venv/bin/python benchmarks/bench_ray.py --generator local --sessions 2,4 --duration 60
    .venv/bin/python benchmarks/bench_ray.py --generator fake --autoscale-only

Needs the ``ray`` extra. Starts a local Ray instance (``--cpus``, default 2) with Serve on a
free port and measures, each next to the same on one `MotionServer` in this process:

* the per-step round trip of one session, p50 / p95 (what Ray's proxy adds per step:
  the proxy actor forwards every websocket message to the replica and back);
* ``M`` concurrent real-time sessions (``MotionClient`` over ``RemoteGenerator``, speech
  fed continuously) for ``--duration`` s: packets, late steps, pts drift, audio/motion
  mismatch, reconnects (the session benchmark's numbers), on ``--replicas`` replicas;
* autoscaling (``--autoscale MIN:MAX``, fake generator): sessions are opened one by one
  and held; the report gives, per step of the ramp, the replica count Serve wanted and
  ran, and how long after the load crossed the target a new replica was running.

``--generator``: ``fake`` (the client, proxy and server machinery; microsecond steps) or
``local`` (the shipped model, one torch thread per replica and in the direct server).
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import sys
import time
from pathlib import Path
from typing import Any

import anyio
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_session import concurrent_clients, pct  # noqa: E402

from echoagent.constants import SAMPLES_PER_STEP  # noqa: E402
from echoagent.generator.base import MotionGenerator  # noqa: E402
from echoagent.generator.remote import RemoteGenerator  # noqa: E402
from echoagent.server import MotionServer, ServerLimits  # noqa: E402
from echoagent.testing import tone  # noqa: E402


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def direct_generator(kind: str) -> MotionGenerator:
    if kind == "fake":
        from echoagent.testing import FakeGenerator

        return FakeGenerator()
    from echoagent.generator.local import LocalGenerator

    gen = LocalGenerator(threads=1)
    gen.load()
    return gen


async def roundtrip(url: str, steps: int) -> dict[str, float]:
    audio = tone(steps * 0.27 + 1)
    async with RemoteGenerator(url) as remote:
        s = await remote.open()
        await s.step(audio[:SAMPLES_PER_STEP])  # warm up
        times = []
        for i in range(steps):
            t = time.perf_counter()
            await s.step(audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP])
            times.append((time.perf_counter() - t) * 1000)
        await s.close()
    return {"p50_ms": pct(times, 50), "p95_ms": pct(times, 95), "steps": steps}


async def direct(kind: str, steps: int, sessions: list[int], duration: float) -> dict[str, Any]:
    gen = direct_generator(kind)
    limits = ServerLimits(max_sessions=max(64, 2 * max(sessions)))
    async with MotionServer(gen, port=0, limits=limits) as server:
        rt = await roundtrip(server.url, steps)
        conc = [await concurrent_clients(server.url, n, duration) for n in sessions]
    return {"roundtrip": rt, "concurrency": conc}


def running_replicas(app: str) -> tuple[int, int]:
    """(target, running) replicas of the app's deployment."""
    from ray import serve

    from echoagent.serve_ray import DEPLOYMENT_NAME

    status = serve.status().applications[app].deployments[DEPLOYMENT_NAME]
    running = int(status.replica_states.get("RUNNING", 0))
    target = getattr(getattr(status, "target_capacity", None), "replicas", None)
    return int(target if target is not None else running), running


async def autoscale_ramp(url: str, low: int, high: int, sessions: int, delay: float,
                         hold: float) -> dict[str, Any]:
    """Open sessions one by one (each keeps stepping at real time) and record replicas."""
    timeline: list[dict[str, Any]] = []
    opened: list[Any] = []
    t0 = time.monotonic()
    crossed: dict[int, float] = {}  # replicas needed -> when the load first needed them
    reached: dict[int, float] = {}
    per_replica_target = 0.75 * sessions
    async with anyio.create_task_group() as tg:

        async def stepper(session: Any) -> None:
            while True:
                await session.step(np.zeros(SAMPLES_PER_STEP, np.float32))
                await anyio.sleep(0.267)

        for k in range(high * sessions // 2):  # connections: a generator + one session each
            gen = RemoteGenerator(url, connect_timeout=60.0)
            await gen.connect()
            session = await gen.open()
            opened.append(gen)
            tg.start_soon(stepper, session)
            connections = 2 * (k + 1)
            need = min(high, max(low, int(np.ceil(connections / per_replica_target))))
            crossed.setdefault(need, time.monotonic() - t0)
            end = time.monotonic() + hold
            while time.monotonic() < end:
                _, running = running_replicas("bench")
                reached.setdefault(running, time.monotonic() - t0)
                await anyio.sleep(0.5)
            timeline.append({"t_s": round(time.monotonic() - t0, 1), "connections": connections,
                             "replicas_needed": need, "replicas_running": running})
        tg.cancel_scope.cancel()
    for gen in opened:
        await gen.aclose()
    follow = {n: round(reached[n] - crossed[n], 1) for n in crossed if n in reached and n > low}
    return {"min": low, "max": high, "connections_per_replica": sessions,
            "target_ongoing_requests": per_replica_target, "upscale_delay_s": delay,
            "timeline": timeline, "seconds_from_need_to_running": follow}


def serve_pids() -> dict[str, int]:
    """Process ids of Serve's proxy and replicas ("proxy", "replica:<id>")."""
    import ray

    out = {}
    for entry in ray.util.list_named_actors(all_namespaces=True):
        name = entry["name"]
        kind = ("proxy" if name.startswith("SERVE_PROXY_ACTOR") else
                f"replica:{name.rsplit('#', 1)[-1]}" if name.startswith("SERVE_REPLICA::") else None)
        if kind:
            actor = ray.get_actor(name, namespace=entry["namespace"])
            out[kind] = int(ray.get(actor.__ray_call__.remote(lambda _self: os.getpid())))
    return out


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def run_ray(args: argparse.Namespace, sessions: list[int]) -> dict[str, Any]:
    import ray
    from ray import serve

    from echoagent.serve_ray import RayServeConfig, motion_app

    ray.init(num_cpus=args.cpus, include_dashboard=False, log_to_driver=False,
             configure_logging=False)
    out: dict[str, Any] = {}
    try:
        port = free_port()
        serve.start(http_options={"host": "127.0.0.1", "port": port})
        url = f"ws://127.0.0.1:{port}/"
        if args.autoscale:
            low, high = (int(x) for x in args.autoscale.split(":"))
            config = RayServeConfig(generator="fake", host="127.0.0.1", sessions=4, waiting=64,
                                    autoscale=(low, high), num_cpus=args.cpus / (high + 1),
                                    upscale_delay_s=args.upscale_delay, downscale_delay_s=600)
            serve.run(motion_app(config), name="bench", route_prefix="/")
            out["autoscale"] = anyio.run(autoscale_ramp, url, low, high, config.sessions,
                                         args.upscale_delay, args.hold)
            serve.delete("bench")
        if not args.autoscale_only:
            config = RayServeConfig(generator=args.generator, host="127.0.0.1",
                                    sessions=max(8, 2 * max(sessions)), replicas=args.replicas,
                                    num_cpus=args.cpus / args.replicas, waiting=64)
            serve.run(motion_app(config), name="bench", route_prefix="/")
            out["roundtrip"] = anyio.run(roundtrip, url, args.steps)

            async def conc() -> list[dict[str, Any]]:
                rows = []
                for n in sessions:
                    pids = serve_pids()
                    before = {k: cpu_seconds(pid) for k, pid in pids.items()}
                    row = await concurrent_clients(url, n, args.duration)
                    used = {k: cpu_seconds(pid) - before[k] for k, pid in pids.items()}
                    steps = max(1, row["packets"])
                    row["proxy_cpu_ms_per_step"] = 1000 * used["proxy"] / steps
                    row["replicas_cpu_ms_per_step"] = 1000 * sum(
                        v for k, v in used.items() if k.startswith("replica")) / steps
                    rows.append(row)
                return rows

            out["concurrency"] = anyio.run(conc)
    finally:
        serve.shutdown()
        ray.shutdown()
    return out


def report(r: dict[str, Any]) -> str:
    lines = [f"Generator: {r['generator']}; CPU: {r['cpu']}; Ray replicas: {r['replicas']}.", ""]
    if "direct" in r and "roundtrip" in r["ray"]:
        d, y = r["direct"]["roundtrip"], r["ray"]["roundtrip"]
        lines += [
            "| round trip per step | p50 | p95 |", "|---|---|---|",
            f"| echoagent serve (direct) | {d['p50_ms']:.2f} ms | {d['p95_ms']:.2f} ms |",
            f"| Ray Serve (proxy -> replica) | {y['p50_ms']:.2f} ms | {y['p95_ms']:.2f} ms |",
            f"| added by Ray | {y['p50_ms'] - d['p50_ms']:.2f} ms | "
            f"{y['p95_ms'] - d['p95_ms']:.2f} ms |", "",
            "| server | sessions | duration | packets | late steps | max late | pts drift | "
            "audio/motion mismatch | reconnects |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for name, rows in (("direct", r["direct"]["concurrency"]), ("Ray", r["ray"]["concurrency"])):
            for c in rows:
                lines.append(
                    f"| {name} | {c['sessions']} | {c['duration_s']:g} s | {c['packets']} | "
                    f"{c['late_steps']} | {c['max_late_ms']:.0f} ms | {c['pts_drift_s']:g} s | "
                    f"{c['audio_motion_mismatch']} | {c['reconnects']} |")
        lines += [""] + [
            f"Ray, {c['sessions']} sessions: CPU per step {c['proxy_cpu_ms_per_step']:.2f} ms in "
            f"the proxy, {c['replicas_cpu_ms_per_step']:.2f} ms in the replicas."
            for c in r["ray"]["concurrency"]]
    if "autoscale" in r["ray"]:
        a = r["ray"]["autoscale"]
        lines += ["", f"Autoscaling {a['min']}:{a['max']}, target {a['target_ongoing_requests']:g} "
                  f"connections per replica, upscale delay {a['upscale_delay_s']:g} s:", "",
                  "| t | connections | replicas needed | replicas running |", "|---|---|---|---|"]
        lines += [f"| {e['t_s']} s | {e['connections']} | {e['replicas_needed']} | "
                  f"{e['replicas_running']} |" for e in a["timeline"]]
        lines += ["", f"Seconds from the load needing N replicas to N running: "
                  f"{a['seconds_from_need_to_running']}"]
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--generator", default="fake", choices=["fake", "local"])
    ap.add_argument("--sessions", default="4", help="concurrency levels, e.g. 2,4")
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--steps", type=int, default=60, help="steps for the round-trip timing")
    ap.add_argument("--replicas", type=int, default=2)
    ap.add_argument("--cpus", type=int, default=2, help="CPUs of the local Ray instance")
    ap.add_argument("--autoscale", default=None, help="MIN:MAX: also run the autoscaling ramp")
    ap.add_argument("--autoscale-only", action="store_true")
    ap.add_argument("--upscale-delay", type=float, default=3.0)
    ap.add_argument("--hold", type=float, default=6.0, help="seconds per step of the ramp")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    if a.autoscale_only and not a.autoscale:
        a.autoscale = "1:3"
    sessions = [int(n) for n in a.sessions.split(",")]
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), "unknown") if os.path.exists("/proc/cpuinfo") else "unknown"
    result: dict[str, Any] = {"generator": a.generator, "cpu": f"{cpu}, {os.cpu_count()} cores",
                              "replicas": a.replicas}
    if not a.autoscale_only:
        result["direct"] = anyio.run(direct, a.generator, a.steps, sessions, a.duration)
    result["ray"] = run_ray(a, sessions)
    print(json.dumps(result, indent=2) if a.json else report(result))


if __name__ == "__main__":
    main()
