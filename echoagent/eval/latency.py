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

import math
import os
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from echoagent.constants import FRAMES_PER_STEP, SAMPLE_RATE, SAMPLES_PER_STEP, StepSize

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
    limits: LimitsReport | None = None
    step_frames: int = FRAMES_PER_STEP

    def to_dict(self) -> dict[str, Any]:
        return {
            "preset": self.preset, "pattern": self.pattern, "device": self.device,
            "weights": self.weights, "params": self.params, "threads": self.threads,
            "machine": self.machine,
            "memory_per_session_bytes": self.memory_per_session_bytes,
            "rss_per_session_bytes": self.rss_per_session_bytes, "mode": self.mode,
            "runs": [r.to_dict() for r in self.runs],
            "limits": None if self.limits is None else self.limits.to_dict(),
            "step_frames": self.step_frames,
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
        step_ms = StepSize(self.step_frames).seconds * 1e3
        rows.append(f"| real time (tick p99 < {step_ms:.1f} ms) | " + " | ".join(
            "yes" if r.realtime else "no" for r in self.runs) + " |")
        info = (f"preset `{self.preset}` ({self.params / 1e6:.1f}M LM parameters), pattern "
                f"`{self.pattern}`, {self.weights} weights, device `{self.device}`, "
                f"{self.threads} torch thread(s), {self.machine}; several sessions step "
                + ("as one batch" if self.mode == "batched" else "on worker threads")
                + f"; ms per {step_ms:.1f} ms step ({self.step_frames} frames), "
                f"mean ± std over {self.runs[0].steps if self.runs else 0} steps; "
                f"state per session {self.memory_per_session_bytes / 1e6:.2f} MB "
                f"(RSS growth per session {self.rss_per_session_bytes / 1e6:.1f} MB)")
        out = [info, "", *head, *rows]
        if self.limits is not None:
            out += ["", "One session, per stage against this machine's limits:", "",
                    self.limits.markdown()]
        return "\n".join(out)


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


def make_engine(preset: str, pattern: str | None, device: str, weights: str | None,
                reference: bool = False) -> tuple[Any, str]:
    """The engine to benchmark: shipped/user weights when they fit, else random init."""
    from echoagent.errors import WeightsError
    from echoagent.generator.local import build_engine, random_engine

    if preset == "tiny" and weights != "random":
        try:
            engine = build_engine(None if weights in (None, "shipped") else weights,
                                  device=device, reference=reference)
            if pattern is None or engine.lm.cfg.pattern == pattern:
                return engine, "shipped" if weights in (None, "shipped") else str(weights)
        except WeightsError:
            if weights not in (None, "shipped"):
                raise
    return random_engine(preset, pattern=pattern or "parallel", device=device,
                         reference=reference), "random init"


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
    limits: bool = False,
    reference: bool = False,
    step_frames: int = FRAMES_PER_STEP,
) -> BenchReport:
    import torch

    from echoagent.generator.base import GeneratorConfig

    if threads is not None:
        torch.set_num_threads(threads)
    if steps < 1:
        raise ValueError("steps must be >= 1")
    if mode not in BENCH_MODES:
        raise ValueError(f"mode must be one of {', '.join(BENCH_MODES)}, got {mode!r}")
    engine, source = make_engine(preset, pattern, device, weights, reference)
    step = StepSize(step_frames)
    audio = bench_audio(steps + warmup)[: (steps + warmup) * step.samples].reshape(-1, step.samples)
    report = BenchReport(
        step_frames=step_frames,
        preset=preset, pattern=engine.lm.cfg.pattern, device=device, weights=source,
        params=engine.lm.num_params(), threads=torch.get_num_threads(), machine=_machine(),
        memory_per_session_bytes=0, rss_per_session_bytes=0, mode=mode,
    )
    sync = torch.cuda.synchronize if device.startswith("cuda") else (lambda: None)
    for n in sessions:
        rss0 = _rss_bytes()
        states = [engine.new_session(GeneratorConfig(seed=i, ik=ik, face=face,
                                                     step_frames=step_frames))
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
            realtime=bool(np.percentile(tick_arr, 99) < step.seconds * 1e3),
        ))
    if limits:
        report.limits = measure_limits(engine, steps=min(steps, 30), warmup=warmup,
                                       blas_size=4096 if device.startswith("cuda") else 1024)
    return report


# --- the machine's limit: FLOPs, bytes and kernels per stage vs BLAS / memory references --
# Which aten ops move a weight matrix (their operands' bytes are the step's matmul traffic).
_MATMUL_OPS = ("mm", "addmm", "bmm", "baddbmm", "addmv", "mv", "dot", "linear")
COMPUTE_BOUND = 0.5  # share of the BLAS reference above which a stage is compute-bound
MATMUL_BOUND = 0.5  # share of a stage's time in matmul kernels above which they bind it
COUNTED_STEPS = 3  # steps run under the counters (after the timed ones)
BIG_MATMUL_BYTES = 256 * 1024  # mean operand bytes per matmul above which weights dominate


@dataclass
class StageLimit:
    stage: str
    ms: float  # median time per step (the timed steps of the same run)
    flops: float  # per step (torch ops; numpy stages count 0)
    kernels: int  # aten kernels dispatched per step
    matmul_bytes: int  # operand + result bytes of the matmuls per step
    matmul_share: float  # of the counted step's stage time, the part inside matmul kernels
    matmul_gbps: float  # matmul bytes / time inside matmul kernels
    gflops: float  # achieved
    of_blas: float  # gflops / the BLAS reference
    gbps: float  # matmul bytes / stage time
    of_copy: float  # matmul_gbps / the copy reference
    us_per_kernel: float
    bound: str  # "compute", "bandwidth", "overhead" or "numpy"

    def to_dict(self) -> dict[str, Any]:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in self.__dict__.items()}


@dataclass
class LimitsReport:
    blas_gflops: float  # fp32 large matmul, this machine, this run, these threads
    blas_size: int
    copy_gbps: float  # large tensor copy (read + write bytes per second)
    threads: int
    stages: list[StageLimit]

    def to_dict(self) -> dict[str, Any]:
        return {"blas_gflops": round(self.blas_gflops, 2), "blas_size": self.blas_size,
                "copy_gbps": round(self.copy_gbps, 2), "threads": self.threads,
                "stages": [s.to_dict() for s in self.stages]}

    def markdown(self) -> str:
        lines = [
            f"References measured in the same run ({self.threads} thread(s)): fp32 matmul "
            f"{self.blas_size}x{self.blas_size}x{self.blas_size} **{self.blas_gflops:.1f} "
            f"GFLOP/s**; tensor copy **{self.copy_gbps:.1f} GB/s** (read + write).",
            "",
            "| stage | ms | MFLOP | GFLOP/s | of BLAS | kernels | µs / kernel | "
            "matmul MB | time in matmuls | GB/s in matmuls | of copy | bound |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for s in self.stages:
            lines.append(
                f"| {s.stage} | {s.ms:.2f} | {s.flops / 1e6:.1f} | {s.gflops:.2f} | "
                f"{100 * s.of_blas:.1f}% | {s.kernels} | {s.us_per_kernel:.1f} | "
                f"{s.matmul_bytes / 1e6:.2f} | {100 * s.matmul_share:.0f}% | "
                f"{s.matmul_gbps:.1f} | {100 * s.of_copy:.1f}% | {s.bound} |")
        return "\n".join(lines)


def _device_sync(device: str) -> None:
    import torch

    if device.startswith("cuda"):
        torch.cuda.synchronize()


def classify(gflops: float, matmul_share: float, kernels: int, blas_gflops: float,
             bytes_per_matmul: float = 0.0) -> str:
    """What limits a stage: "compute" (its FLOP rate near the BLAS reference);
    "weights" (most of its time is in matmuls of one or two rows against big weight
    matrices, ``bytes_per_matmul`` >= `BIG_MATMUL_BYTES`: reading the weights, not the
    arithmetic, sets their time); "small matmuls" (most time in matmuls too small for
    either limit: the BLAS call's own fixed cost); "overhead" (most time outside matmuls:
    Python, dispatch, elementwise kernels, allocation); "numpy" (no torch kernels)."""
    if kernels == 0:
        return "numpy"
    if gflops >= COMPUTE_BOUND * blas_gflops:
        return "compute"
    if matmul_share >= MATMUL_BOUND:
        return "weights" if bytes_per_matmul >= BIG_MATMUL_BYTES else "small matmuls"
    return "overhead"


def blas_reference(size: int = 1024, repeats: int = 3, device: str = "cpu") -> float:
    """GFLOP/s of the best of ``repeats`` fp32 (size x size) @ (size x size) matmuls."""
    import torch

    a = torch.randn(size, size, device=device)
    b = torch.randn(size, size, device=device)
    a @ b  # warm the BLAS (thread pool, packing buffers)
    _device_sync(device)
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        a @ b
        _device_sync(device)
        best = min(best, time.perf_counter() - t0)
    return 2 * size**3 / best / 1e9


def copy_reference(mbytes: int = 64, repeats: int = 3, device: str = "cpu") -> float:
    """GB/s (bytes read + written) of the best of ``repeats`` copies of a large tensor."""
    import torch

    src = torch.ones(mbytes * 2**20 // 4, device=device)
    dst = torch.empty_like(src)
    dst.copy_(src)
    _device_sync(device)
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        dst.copy_(src)
        _device_sync(device)
        best = min(best, time.perf_counter() - t0)
    return 2 * src.numel() * 4 / best / 1e9


def _counting_mode(buckets: dict[str, list[int]], current: list[str],
                   sync: Callable[[], None]) -> Any:
    """A dispatch mode adding [kernels, matmul bytes, ns inside matmuls] of every aten op
    to the bucket named by ``current[0]`` (no bucket: not counted)."""
    import torch
    from torch.utils._python_dispatch import TorchDispatchMode

    def nbytes(x: Any) -> int:
        return x.numel() * x.element_size() if isinstance(x, torch.Tensor) else 0

    class _Count(TorchDispatchMode):
        def __torch_dispatch__(self, func: Any, types: Any, args: Any = (),
                               kwargs: Any = None) -> Any:
            # Composite ops (matmul, conv1d, ...) arrive undecomposed in inference mode (the
            # engine's): count the kernels they run, as outside it.
            with self:
                decomposed = func.decompose(*args, **(kwargs or {}))
            if decomposed is not NotImplemented:
                return decomposed
            bucket = buckets.get(current[0])
            if bucket is None or func.overloadpacket.__name__ not in _MATMUL_OPS:
                out = func(*args, **(kwargs or {}))
                if bucket is not None:
                    bucket[0] += 1
                return out
            t0 = time.perf_counter_ns()
            out = func(*args, **(kwargs or {}))
            sync()
            bucket[2] += time.perf_counter_ns() - t0
            bucket[3] += 1
            bucket[0] += 1
            bucket[1] += sum(nbytes(a) for a in args) + nbytes(out)
            return out

    return _Count()


def count_step(engine: Any, state: Any, audio: np.ndarray
               ) -> dict[str, tuple[float, int, int, float, float, int]]:
    """One `engine.step` with every aten op counted per stage: stage -> (FLOPs, kernels,
    matmul bytes, ms inside matmul kernels, ms of the stage in this counted step, matmul
    calls). FLOPs
    come from `torch.utils.flop_counter` (matmuls, convolutions, attention); elementwise
    work and numpy stages (IK, face) count no FLOPs."""
    import torch
    from torch.utils.flop_counter import FlopCounterMode

    dev = str(engine.device)
    sync: Callable[[], None] = ((lambda: torch.cuda.synchronize()) if dev.startswith("cuda")
                                else (lambda: None))
    stages = [k for k, _ in STAGE_ROWS if k != "total"]
    buckets: dict[str, list[int]] = {k: [0, 0, 0, 0] for k in stages}
    flops: dict[str, float] = dict.fromkeys(stages, 0.0)
    current = [""]
    counter = FlopCounterMode(display=False)
    seen = [0.0]

    def hook(stage: str) -> None:
        total = float(counter.get_total_flops())
        if current[0] in flops:
            flops[current[0]] += total - seen[0]
        seen[0] = total
        current[0] = stage

    engine.stage_hook = hook
    try:
        with counter, _counting_mode(buckets, current, sync):
            chunk = engine.step(state, audio)
    finally:
        engine.stage_hook = None
    return {k: (flops[k], buckets[k][0], buckets[k][1], buckets[k][2] / 1e6,
                float(chunk.timings.get(k, 0.0)), buckets[k][3]) for k in stages}


def measure_limits(engine: Any, *, steps: int = 20, warmup: int = 3, seed: int = 0,
                   blas_size: int = 1024) -> LimitsReport:
    """Item "know the limit": per stage of a one-session step, FLOPs, kernels and matmul
    traffic (counted on one step) against time (median of ``steps`` timed steps), with the
    machine's BLAS and copy references measured in the same run.

    A stage is *compute-bound* when it reaches ``COMPUTE_BOUND`` of the BLAS reference,
    *weight-bound* when at least ``MATMUL_BOUND`` of its time is inside matmul kernels
    that run far below the BLAS rate (streaming weights for one or two rows), else
    *overhead-bound* (Python, dispatch, small kernels, allocation)."""
    import torch

    from echoagent.generator.base import GeneratorConfig

    dev = str(engine.device)
    blas = blas_reference(blas_size, device=dev)
    copy = copy_reference(device=dev)
    audio = bench_audio(steps + warmup + COUNTED_STEPS, seed=seed).reshape(-1, SAMPLES_PER_STEP)
    state = engine.new_session(GeneratorConfig(seed=seed))
    times: dict[str, list[float]] = {k: [] for k, _ in STAGE_ROWS}
    for i in range(steps + warmup):
        chunk = engine.step(state, audio[i])
        if i >= warmup:
            for k in times:
                times[k].append(float(chunk.timings.get(k, 0.0)))
    counted = [count_step(engine, state, audio[steps + warmup + j]) for j in range(COUNTED_STEPS)]
    # Counts are the same every step; matmul time is noisy: the least of the counted steps.
    counts = {k: (*c[:3], min(cc[k][3] for cc in counted), *c[4:]) for k, c in counted[0].items()}
    out = []
    for key, _ in STAGE_ROWS:
        ms = float(np.median(times[key]))
        best = float(np.min(times[key]))
        if key == "total":
            fl, kern, mb, mm_ms, counted_ms, calls = (
                sum(c[i] for c in counts.values()) for i in range(6))
        else:
            fl, kern, mb, mm_ms, counted_ms, calls = counts[key]
        sec = max(ms, 1e-6) / 1e3
        gflops, gbps = fl / sec / 1e9, mb / sec / 1e9
        # The counted steps are slowed by counting outside the matmuls, not inside them:
        # their least matmul time is compared with the least time of the timed steps.
        share = min(1.0, mm_ms / best) if best > 0 else 0.0
        mm_gbps = mb / (mm_ms / 1e3) / 1e9 if mm_ms > 0 else 0.0
        del counted_ms
        out.append(StageLimit(
            stage=key, ms=ms, flops=fl, kernels=int(kern), matmul_bytes=int(mb),
            matmul_share=share, matmul_gbps=mm_gbps,
            gflops=gflops, of_blas=gflops / blas, gbps=gbps, of_copy=mm_gbps / copy,
            us_per_kernel=ms * 1e3 / kern if kern else 0.0,
            bound=classify(gflops, share, int(kern), blas,
                           mb / calls if calls else 0.0)))
    return LimitsReport(blas_gflops=blas, blas_size=blas_size, copy_gbps=copy,
                        threads=torch.get_num_threads(), stages=out)
