"""Audio and face benchmarks: resampler speed, streaming chunk cost, features, face animator.

    .venv/bin/python benchmarks/bench_audio.py [--seconds 10] [--steps 1000]

1. Offline `resample` of `--seconds` of noise from each provider rate to 24 kHz, as
   seconds of audio per second of CPU (x real time).
2. `StreamingResampler.push` cost per 20 ms chunk (the usual wire frame).
3. `log_mel`, `onset_strength` and `track_beats` over `--seconds` of audio.
4. `FaceAnimator.step` per 6400-sample step (the budget is the 266.7 ms step; the goal
   is well under 5 ms).
Single process, numpy only; the numbers are wall-clock on whatever machine runs it.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import numpy as np

from echoagent.audio.features import log_mel, onset_strength, track_beats
from echoagent.audio.resample import StreamingResampler, resample
from echoagent.constants import SAMPLE_RATE, SAMPLES_PER_STEP
from echoagent.motion.face import FaceAnimator

RATES = (8000, 16000, 22050, 44100, 48000)


def _best_of(fn: Callable[[], object], repeats: int = 3) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_offline(seconds: float) -> list[tuple[str, float, float]]:
    rng = np.random.default_rng(0)
    rows = []
    for src in RATES:
        x = (0.1 * rng.standard_normal(int(src * seconds))).astype(np.float32)
        resample(x[:1000], src, SAMPLE_RATE)  # build the filter outside the timing
        t = _best_of(lambda x=x, src=src: resample(x, src, SAMPLE_RATE))
        rows.append((f"{src} -> 24000", t * 1000, seconds / t))
    return rows


def bench_streaming(chunks: int = 500) -> list[tuple[str, float, float]]:
    rng = np.random.default_rng(1)
    rows = []
    for src in RATES:
        n = src // 50  # 20 ms
        data = (0.1 * rng.standard_normal(n * chunks)).astype(np.float32)
        sr = StreamingResampler(src, SAMPLE_RATE)
        times = []
        for i in range(chunks):
            t0 = time.perf_counter()
            sr.push(data[i * n : (i + 1) * n])
            times.append(time.perf_counter() - t0)
        us = statistics.median(times) * 1e6
        rows.append((f"{src} -> 24000, 20 ms chunks", us, 0.02 / (us * 1e-6)))
    return rows


def bench_features(seconds: float) -> list[tuple[str, float, float]]:
    rng = np.random.default_rng(2)
    x = (0.1 * rng.standard_normal(int(SAMPLE_RATE * seconds))).astype(np.float32)
    rows = []
    for name, fn in (
        ("log_mel (1024 / 320 / 64)", lambda: log_mel(x)),
        ("onset_strength (hop 240)", lambda: onset_strength(x)),
        ("track_beats", lambda: track_beats(x)),
    ):
        t = _best_of(fn)
        rows.append((name, t * 1000, seconds / t))
    return rows


def bench_face(steps: int) -> tuple[float, float, float, float, float]:
    """(mean, median, p99) wall ms and (median, p99) CPU ms of this thread per step; the
    CPU time shows the step's own cost when other processes preempt it."""
    rng = np.random.default_rng(3)
    audio = (0.1 * rng.standard_normal((steps, SAMPLES_PER_STEP))).astype(np.float32)
    audio[::3] = 0.0  # some silent steps
    face = FaceAnimator()
    face.step(audio[0])
    wall, cpu = [], []
    for a in audio:
        t0, c0 = time.perf_counter(), time.thread_time()
        face.step(a)
        wall.append((time.perf_counter() - t0) * 1000)
        cpu.append((time.thread_time() - c0) * 1000)
    wall.sort()
    cpu.sort()
    p99 = int(0.99 * (len(wall) - 1))
    return statistics.mean(wall), wall[len(wall) // 2], wall[p99], cpu[len(cpu) // 2], cpu[p99]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--steps", type=int, default=1000)
    args = ap.parse_args()

    print("| offline resample | total ms | audio x real time |\n|---|---|---|")
    for name, ms, rt in bench_offline(args.seconds):
        print(f"| {name} ({args.seconds:g} s) | {ms:.1f} | {rt:,.0f}x |")
    print("\n| streaming resample | µs / chunk (median) | audio x real time |\n|---|---|---|")
    for name, us, rt in bench_streaming():
        print(f"| {name} | {us:.0f} | {rt:,.0f}x |")
    print("\n| features | total ms | audio x real time |\n|---|---|---|")
    for name, ms, rt in bench_features(args.seconds):
        print(f"| {name} ({args.seconds:g} s) | {ms:.1f} | {rt:,.0f}x |")
    mean, median, p99, cpu_median, cpu_p99 = bench_face(args.steps)
    print("\n| face animator | steps | wall mean ms | wall median ms | wall p99 ms "
          "| CPU median ms | CPU p99 ms |\n|---|---|---|---|---|---|---|")
    print(f"| FaceAnimator.step (6400 samples -> 8x52) | {args.steps} | {mean:.3f} | "
          f"{median:.3f} | {p99:.3f} | {cpu_median:.3f} | {cpu_p99:.3f} |")


if __name__ == "__main__":
    main()
