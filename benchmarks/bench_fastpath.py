"""A/B of the one-session step: this tree's default path vs its reference path vs another
checkout ("today's" main), interleaved step by step in ONE run.

    python benchmarks/bench_fastpath.py --baseline /path/to/main/checkout --steps 60

On a shared machine absolute times drift by 2x within a minute, so each variant runs in
its own worker process (same shipped weights, same audio, same seed, one torch thread) and
the parent steps them in turn: variant A step i, variant B step i, ..., so every variant
sees the same load. Reported: the median per stage and the median of the per-step ratio
total(variant) / total(first variant). Also checks that the variants' poses agree (the
fast path must not change outputs beyond float rounding).

``--sessions N`` steps N sessions per worker as one batch (`StreamingEngine.step_batch`)
and adds the tick (the batch's wall time) and its p99.

Variants: ``baseline`` (the --baseline checkout, as it is), ``reference`` (this tree,
``reference=True``: the old motion-decoder path, LM ops and sampler) and ``fast`` (this
tree's default), all one torch thread; ``--threads N`` adds the fast path on N threads,
``--step-frames`` the fast path in 4-frame steps (two steps per 8 frames; their times
summed, so the ratio shows what shorter steps cost).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parents[1]

WORKER = r"""
import json, sys
import numpy as np, torch
kwargs = json.loads(sys.argv[1])
torch.set_num_threads(int(kwargs.pop("threads", 1)))
halves = int(kwargs.pop("step_frames", 8)) == 4  # two 4-frame steps per 8 frames of audio
from echoagent.constants import SAMPLES_PER_STEP
from echoagent.eval.latency import bench_audio
from echoagent.generator.base import GeneratorConfig
from echoagent.generator.local import build_engine
import time
engine = build_engine(**kwargs)
audio = bench_audio(int(sys.argv[2])).reshape(-1, SAMPLES_PER_STEP)
n = int(sys.argv[3])
cfg = {"step_frames": 4} if halves else {}
states = [engine.new_session(GeneratorConfig(seed=i, **cfg)) for i in range(n)]
print("ready", flush=True)

def step(a):
    return ([engine.step(states[0], a)] if n == 1
            else engine.step_batch(states, [a] * n))

for line in sys.stdin:
    i = int(line)
    t0 = time.perf_counter()
    parts = [step(a) for a in np.split(audio[i], 2)] if halves else [step(audio[i])]
    tick = (time.perf_counter() - t0) * 1e3
    timings = {k: sum(p[0].timings[k] for p in parts) for k in parts[0][0].timings}
    root = np.concatenate([p[0].root_pos for p in parts])
    print(json.dumps({"t": {**timings, "tick": tick}, "root": root.tolist()}), flush=True)
"""

STAGES = ("audio_encoder", "model", "decoder", "ik", "face", "total", "tick")


class Worker:
    def __init__(self, name: str, tree: Path, kwargs: dict[str, object], n_steps: int,
                 sessions: int = 1) -> None:
        self.name = name
        env_path = str(tree)
        self.proc = subprocess.Popen(
            [sys.executable, "-c", WORKER, json.dumps(kwargs), str(n_steps), str(sessions)],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
            env={"PYTHONPATH": env_path, "PATH": "/usr/bin:/bin",
                 "OMP_NUM_THREADS": str(kwargs.get("threads", 1))},
            cwd=str(tree),
        )
        assert self.proc.stdout is not None
        if self.proc.stdout.readline().strip() != "ready":
            raise RuntimeError(f"worker {name} ({tree}) did not start")

    def step(self, i: int) -> dict[str, object]:
        assert self.proc.stdin is not None and self.proc.stdout is not None
        self.proc.stdin.write(f"{i}\n")
        self.proc.stdin.flush()
        out: dict[str, object] = json.loads(self.proc.stdout.readline())
        return out

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        self.proc.wait(timeout=30)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--baseline", default=None, help="another checkout to compare with")
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--warmup", type=int, default=5)
    ap.add_argument("--sessions", type=int, default=1,
                    help="sessions stepped as one batch per worker (tick = the batch)")
    ap.add_argument("--threads", type=int, default=0,
                    help="also run this tree's fast path with this many torch threads")
    ap.add_argument("--step-frames", action="store_true",
                    help="also run the fast path in 4-frame steps (two per 8 frames of audio: "
                         "the per-step overhead of shorter steps, issue 19 item 4)")
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    n = args.steps + args.warmup
    specs: list[tuple[str, Path, dict[str, object]]] = []
    if args.baseline:
        specs.append(("baseline", Path(args.baseline).resolve(), {}))
    specs += [("reference", HERE, {"reference": True}), ("fast", HERE, {})]
    if args.step_frames:
        specs.append(("fast, 2 x 4-frame steps", HERE, {"step_frames": 4}))
    if args.threads > 1:
        specs.append((f"fast, {args.threads} threads", HERE, {"threads": args.threads}))
    workers = [Worker(name, tree, kw, n, args.sessions) for name, tree, kw in specs]
    rows: dict[str, list[dict[str, object]]] = {w.name: [] for w in workers}
    try:
        for i in range(n):
            order = workers if i % 2 == 0 else workers[::-1]  # alternate who goes first
            for w in order:
                r = w.step(i)
                if i >= args.warmup:
                    rows[w.name].append(r)
    finally:
        for w in workers:
            w.close()
    first = workers[0].name
    result: dict[str, object] = {"steps": args.steps, "variants": {}}
    print(f"{args.steps} steps, {args.sessions} session(s) per worker, interleaved, 1 thread "
          "each; ms per 266.7 ms step (median; tick: p99 below)\n")
    print("| stage | " + " | ".join(w.name for w in workers) + " |")
    print("|---|" + "---|" * len(workers))
    med = {w.name: {k: float(np.median([r["t"][k] for r in rows[w.name]]))  # type: ignore[index]
                    for k in STAGES} for w in workers}
    for k in STAGES:
        print(f"| {k} | " + " | ".join(f"{med[w.name][k]:.2f}" for w in workers) + " |")
    ratios = {}
    for w in workers:
        per_step = [float(b["t"]["total"]) / float(a["t"]["total"])  # type: ignore[index]
                    for a, b in zip(rows[first], rows[w.name], strict=True)]
        ratios[w.name] = float(np.median(per_step))
    print(f"| total / {first} (median of per-step ratios) | "
          + " | ".join(f"{ratios[w.name]:.2f}" for w in workers) + " |")
    print("| tick p99 | " + " | ".join(
        f"{np.percentile([r['t']['tick'] for r in rows[w.name]], 99):.2f}"  # type: ignore[index]
        for w in workers) + " |")
    drift = {w.name: float(max(np.abs(np.array(a["root"]) - np.array(b["root"])).max()
                               for a, b in zip(rows[first], rows[w.name], strict=True)))
             for w in workers}
    print("| max root-position difference vs " + first + " (m) | "
          + " | ".join(f"{drift[w.name]:.1e}" for w in workers) + " |")
    result["variants"] = {w.name: {"median_ms": med[w.name], "ratio": ratios[w.name],
                                   "max_root_diff": drift[w.name]} for w in workers}
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
