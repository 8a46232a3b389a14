"""Corpus generation speed: seconds of paired audio + motion per second of one CPU core.

    .venv/bin/python benchmarks/bench_corpus.py [--hours 0.1] [--seed 0] [--build]

1. Per kind: every clip of the default mix for `--hours`, generated in this process,
   timed in CPU seconds of this process plus its children (espeak-ng, for the share of
   speech it speaks), so other jobs on a shared machine do not inflate it; reported as
   x real time.
2. Per stage for 60 s of each: speech synthesis, music synthesis, motion (channels to
   quaternions, leg IK).
3. With `--build`: the whole `build_corpus` (generation + float16 shards + sha256), wall
   clock and CPU.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from collections import defaultdict

from echoagent.audio.music import render_music
from echoagent.audio.speech import synthesize_babble, synthesize_speech
from echoagent.corpus import build_corpus, generate_clip, plan_corpus


def _cpu() -> float:
    """CPU seconds of this process and its finished children (espeak-ng runs as one)."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def _per_kind(hours: float, seed: int) -> None:
    plan = plan_corpus(hours, seed=seed)
    cpu: dict[str, float] = defaultdict(float)
    secs: dict[str, float] = defaultdict(float)
    count: dict[str, int] = defaultdict(int)
    for kind, s, opts in plan:
        o = dict(opts)
        seconds = o.pop("seconds")
        t = _cpu()
        clip = generate_clip(kind, s, seconds, **o)
        cpu[kind] += _cpu() - t
        secs[kind] += clip.seconds
        count[kind] += 1
    print("| kind | clips | seconds | CPU s | x real time |")
    print("|---|---|---|---|---|")
    for kind in secs:
        print(f"| {kind} | {count[kind]} | {secs[kind]:.1f} | {cpu[kind]:.2f} | "
              f"{secs[kind] / cpu[kind]:.0f}x |")
    total_s, total_cpu = sum(secs.values()), sum(cpu.values())
    print(f"| **all** | {sum(count.values())} | {total_s:.1f} | {total_cpu:.2f} | "
          f"**{total_s / total_cpu:.0f}x** |")


def _stages(seed: int) -> None:
    def clock(fn: object, *args: object) -> float:
        t = _cpu()
        fn(*args)  # type: ignore[operator]
        return _cpu() - t

    rows = [
        ("speech synthesis (babble)", clock(synthesize_babble, 60.0, seed)),
        ("speech synthesis (espeak-ng)", clock(synthesize_speech, 60.0, seed, 24000, "espeak")),
        ("music synthesis (house)", clock(render_music, "house", 124.0, 60.0, seed)),
        ("music synthesis (rock)", clock(render_music, "rock", 130.0, 60.0, seed)),
    ]
    t = _cpu()
    generate_clip("idle", seed, 60.0)
    rows.append(("idle clip (room tone + motion)", _cpu() - t))
    print("\n| stage (60 s) | CPU s | x real time |")
    print("|---|---|---|")
    for name, cpu in rows:
        print(f"| {name} | {cpu:.3f} | {60.0 / cpu:.0f}x |")


def _build(hours: float, seed: int) -> None:
    with tempfile.TemporaryDirectory() as d:
        t, c = time.perf_counter(), _cpu()
        build_corpus(d, hours, seed=seed)
        wall, cpu = time.perf_counter() - t, _cpu() - c
    print(f"\nbuild_corpus({hours} h): wall {wall:.1f} s ({hours * 3600 / wall:.0f}x), "
          f"CPU {cpu:.1f} s ({hours * 3600 / cpu:.0f}x)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hours", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--build", action="store_true", help="also time build_corpus end to end")
    args = ap.parse_args()
    _per_kind(args.hours, args.seed)
    _stages(args.seed)
    if args.build:
        _build(args.hours, args.seed)


if __name__ == "__main__":
    main()
