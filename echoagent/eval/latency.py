"""`echoagent bench`: the paper's Table 6 (per-stage latency per 266.7 ms step) here.

    echoagent bench                                   # tiny, shipped weights, CPU
    echoagent bench --sessions 1,4,8 --steps 60
    echoagent bench --preset paper --device cuda      # the Qwen2.5-0.5B shape on a GPU

Stages are those of `echoagent.generator.engine`: audio encoder, audio-to-motion model,
motion decoder, IK, face, total; mean ± std (and p50/p99 of the total) over ``steps``
steps after ``warmup`` steps. With several sessions, all of them step once per tick
as one batch (``mode="batched"``: one LM pass and one decoder pass for all, as
`LocalGenerator` does with concurrent calls) or each on a worker thread
(``mode="threads"``); a tick must finish within one step (266.7 ms) for every session to
stay real time. In batched mode a session's stage times are its batch's.
"""

from __future__ import annotations

import os
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from echoagent.constants import SAMPLE_RATE, SAMPLES_PER_STEP, STEP_SECONDS

STAGE_ROWS = (
    ("audio_encoder", "audio encoder"),
    ("model", "audio-to-motion model"),
    ("decoder", "motion decoder"),
    ("ik", "IK post-processing"),
    ("face", "face"),
    ("total", "total"),
)


def bench_audio(n_steps: int, seed: int = 0) -> np.ndarray:
    """Speech-like test audio: noise bursts under a syllable-rate envelope, with pauses."""
    rng = np.random.default_rng(seed)
    n = n_steps * SAMPLES_PER_STEP
    t = np.arange(n) / SAMPLE_RATE
    syll = 0.5 + 0.5 * np.sin(2 * np.pi * 4.0 * t)
    phrase = (np.sin(2 * np.pi * 0.25 * t) > -0.3).astype(np.float64)
    carrier = np.sin(2 * np.pi * 140 * t) + 0.3 * rng.standard_normal(n)
    return (0.25 * syll * phrase * carrier).astype(np.float32)


@dataclass
class RunStats:
    sessions: int
    steps: int
    stages: dict[str, tuple[float, float]]  # name -> (mean, std) ms, per session step
    total_p50: float
    total_p99: float
    tick_mean: float  # wall ms for all sessions to do one step
    tick_p99: float
    realtime: bool  # tick p99 below one step

    def to_dict(self) -> dict[str, Any]:
        return {
            "sessions": self.sessions, "steps": self.steps,
            "stages": {k: {"mean": round(m, 3), "std": round(s, 3)}
                       for k, (m, s) in self.stages.items()},
            "total_p50": round(self.total_p50, 3), "total_p99": round(self.total_p99, 3),
            "tick_mean": round(self.tick_mean, 3), "tick_p99": round(self.tick_p99, 3),
            "realtime": self.realtime,
        }


@dataclass
class BenchReport:
    preset: str
    pattern: str
    device: str
    weights: str  # "shipped", a path, or "random init"
    params: int
    threads: int
    machine: str
    memory_per_session_bytes: int
    rss_per_session_bytes: int
    mode: str = "batched"
    runs: list[RunStats] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "preset": self.preset, "pattern": self.pattern, "device": self.device,
            "weights": self.weights, "params": self.params, "threads": self.threads,
            "machine": self.machine,
            "memory_per_session_bytes": self.memory_per_session_bytes,
            "rss_per_session_bytes": self.rss_per_session_bytes, "mode": self.mode,
            "runs": [r.to_dict() for r in self.runs],
        }

    def markdown(self) -> str:
        head = ["| stage | " + " | ".join(f"{r.sessions} session{'s' * (r.sessions > 1)}"
                                          for r in self.runs) + " |",
                "|---|" + "---|" * len(self.runs)]
        rows = []
        for key, label in STAGE_ROWS:
            cells = [f"{r.stages[key][0]:.1f} ± {r.stages[key][1]:.1f}" for r in self.runs]
            rows.append(f"| {label} | " + " | ".join(cells) + " |")
        rows.append("| total p50 / p99 | " + " | ".join(
            f"{r.total_p50:.1f} / {r.total_p99:.1f}" for r in self.runs) + " |")
        rows.append("| tick (all sessions) mean / p99 | " + " | ".join(
            f"{r.tick_mean:.1f} / {r.tick_p99:.1f}" for r in self.runs) + " |")
        rows.append("| real time (tick p99 < 266.7 ms) | " + " | ".join(
            "yes" if r.realtime else "no" for r in self.runs) + " |")
        info = (f"preset `{self.preset}` ({self.params / 1e6:.1f}M LM parameters), pattern "
                f"`{self.pattern}`, {self.weights} weights, device `{self.device}`, "
                f"{self.threads} torch thread(s), {self.machine}; several sessions step "
                + ("as one batch" if self.mode == "batched" else "on worker threads")
                + "; ms per 266.7 ms step, "
                f"mean ± std over {self.runs[0].steps if self.runs else 0} steps; "
                f"state per session {self.memory_per_session_bytes / 1e6:.2f} MB "
                f"(RSS growth per session {self.rss_per_session_bytes / 1e6:.1f} MB)")
        return "\n".join([info, "", *head, *rows])


def _machine() -> str:
    cpu = "cpu"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{os.cpu_count()} cores ({cpu})"


def _rss_bytes() -> int:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def make_engine(preset: str, pattern: str | None, device: str, weights: str | None) -> tuple[
        Any, str]:
    """The engine to benchmark: shipped/user weights when they fit, else random init."""
    from echoagent.errors import WeightsError
    from echoagent.generator.local import build_engine, random_engine

    if preset == "tiny" and weights != "random":
        try:
            engine = build_engine(None if weights in (None, "shipped") else weights,
                                  device=device)
            if pattern is None or engine.lm.cfg.pattern == pattern:
                return engine, "shipped" if weights in (None, "shipped") else str(weights)
        except WeightsError:
            if weights not in (None, "shipped"):
                raise
    return random_engine(preset, pattern=pattern or "parallel", device=device), "random init"


# How several sessions are stepped: as one batch, or each on its own worker thread.
BENCH_MODES = ("batched", "threads")


def run_bench(
    preset: str = "tiny",
    *,
    pattern: str | None = None,
    device: str = "cpu",
    steps: int = 60,
    warmup: int = 5,
    sessions: tuple[int, ...] = (1, 4),
    weights: str | None = None,
    threads: int | None = None,
    workers: int | None = None,
    ik: bool = True,
    face: bool = True,
    mode: str = "batched",
) -> BenchReport:
    import torch

    from echoagent.generator.base import GeneratorConfig

    if threads is not None:
        torch.set_num_threads(threads)
    if steps < 1:
        raise ValueError("steps must be >= 1")
    if mode not in BENCH_MODES:
        raise ValueError(f"mode must be one of {', '.join(BENCH_MODES)}, got {mode!r}")
    engine, source = make_engine(preset, pattern, device, weights)
    audio = bench_audio(steps + warmup).reshape(-1, SAMPLES_PER_STEP)
    report = BenchReport(
        preset=preset, pattern=engine.lm.cfg.pattern, device=device, weights=source,
        params=engine.lm.num_params(), threads=torch.get_num_threads(), machine=_machine(),
        memory_per_session_bytes=0, rss_per_session_bytes=0, mode=mode,
    )
    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)
    for n in sessions:
        rss0 = _rss_bytes()
        states = [engine.new_session(GeneratorConfig(seed=i, ik=ik, face=face))
                  for i in range(n)]
        per_stage: dict[str, list[float]] = {k: [] for k, _ in STAGE_ROWS}
        ticks: list[float] = []
        pool = ThreadPoolExecutor(max_workers=workers or min(n, os.cpu_count() or 1))
        try:
            for i in range(steps + warmup):
                t0 = time.perf_counter()
                if n == 1:
                    chunks = [engine.step(states[0], audio[i])]
                elif mode == "batched":
                    chunks = engine.step_batch(states, [audio[i]] * n)
                else:
                    chunks = list(pool.map(lambda s, a=audio[i]: engine.step(s, a), states))
                sync()
                tick = (time.perf_counter() - t0) * 1e3
                if i >= warmup:
                    ticks.append(tick)
                    for c in chunks:
                        for k, _ in STAGE_ROWS:
                            per_stage[k].append(float(c.timings.get(k, 0.0)))
        finally:
            pool.shutdown()
        if n == 1 or not report.memory_per_session_bytes:
            report.memory_per_session_bytes = engine.memory_bytes(states[0])
            report.rss_per_session_bytes = max(0, (_rss_bytes() - rss0) // n)
        total = np.array(per_stage["total"])
        tick_arr = np.array(ticks)
        report.runs.append(RunStats(
            sessions=n, steps=steps,
            stages={k: (float(np.mean(v)), float(np.std(v))) for k, v in per_stage.items()},
            total_p50=float(np.percentile(total, 50)), total_p99=float(np.percentile(total, 99)),
            tick_mean=float(tick_arr.mean()), tick_p99=float(np.percentile(tick_arr, 99)),
            realtime=bool(np.percentile(tick_arr, 99) < STEP_SECONDS * 1e3),
        ))
    return report
