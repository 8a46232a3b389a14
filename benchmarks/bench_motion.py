"""Motion-core speed: FK, features, BVH, resampling, IK.

Run: ``.venv/bin/python benchmarks/bench_motion.py`` (add ``--torch`` for the torch FK).
Prints one Markdown table row per measurement (median of several runs, 1 thread).
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from echoagent.motion.bvh import read_bvh, write_bvh  # noqa: E402
from echoagent.motion.features import (  # noqa: E402
    FeatureIntegrator,
    clip_to_features,
    features_to_clip,
)
from echoagent.motion.fk import forward_kinematics  # noqa: E402
from echoagent.motion.ik import PenetrationFix  # noqa: E402
from echoagent.motion.resample import StreamingUpsampler  # noqa: E402
from echoagent.motion.testing import random_walk_clip  # noqa: E402


def bench(fn: Callable[[], object], repeats: int = 7, warmup: int = 1) -> tuple[float, float]:
    """Median (wall, CPU) time of ``fn`` in milliseconds.

    CPU time (this process only) is the steadier number on a shared machine.
    """
    for _ in range(warmup):
        fn()
    wall, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    return statistics.median(wall), statistics.median(cpu)


def row(name: str, ms: tuple[float, float], note: str = "") -> None:
    print(f"| {name} | {ms[0]:.2f} ms | {ms[1]:.2f} ms | {note} |")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--torch", action="store_true", help="also time torch FK")
    args = parser.parse_args()
    clip = random_walk_clip(10_000, seed=0)
    root64, rot64 = clip.root_pos.astype(np.float64), clip.rotations.astype(np.float64)
    print(f"load average: {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| measurement | wall (median) | CPU (median) | note |")
    print("|---|---|---|---|")
    row("FK, 10,000 frames, float32", bench(lambda: forward_kinematics(clip.root_pos,
                                                                        clip.rotations)))
    row("FK, 10,000 frames, float64", bench(lambda: forward_kinematics(root64, rot64)))
    row("FK, one 8-frame step", bench(lambda: forward_kinematics(clip.root_pos[:8],
                                                                  clip.rotations[:8]), 50))
    feats = clip_to_features(clip)
    row("clip_to_features, 10,000 frames", bench(lambda: clip_to_features(clip), 5))
    row("features_to_clip, 10,000 frames", bench(lambda: features_to_clip(feats), 5))
    integ = FeatureIntegrator()
    row("FeatureIntegrator.push, 8 frames", bench(lambda: integ.push(feats[:8]), 50))
    up = StreamingUpsampler(2)
    row("StreamingUpsampler.push, 8 -> 16 frames",
        bench(lambda: up.push(clip.root_pos[:8], clip.rotations[:8]), 50))
    fix = PenetrationFix()
    row("PenetrationFix.apply, one 8-frame step",
        bench(lambda: fix.apply(clip.root_pos[:8], clip.rotations[:8]), 50), "3 iterations")
    row("PenetrationFix.apply, 10,000 frames",
        bench(lambda: fix.apply(clip.root_pos, clip.rotations), 3))
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.bvh"
        row("write_bvh, 10,000 frames at 30 fps", bench(lambda: write_bvh(path, clip), 3))
        row("read_bvh, 10,000 frames", bench(lambda: read_bvh(path), 3))
    if args.torch:
        import torch

        from echoagent.motion import torch_ops

        torch.set_num_threads(1)
        mats = torch_ops.quat_to_matrix(torch.from_numpy(clip.rotations))
        root = torch.from_numpy(clip.root_pos)
        row("torch FK, 10,000 frames, float32, forward",
            bench(lambda: torch_ops.forward_kinematics(root, mats)))

        def fwd_bwd() -> None:
            m = mats.clone().requires_grad_(True)
            torch_ops.forward_kinematics(root, m).square().sum().backward()

        row("torch FK, 10,000 frames, forward + backward", bench(fwd_bwd, 5))
        f = torch.from_numpy(feats).reshape(10, 1000, -1)
        row("torch features_to_positions, 10 x 1,000 frames",
            bench(lambda: torch_ops.features_to_positions(f), 5))


if __name__ == "__main__":
    main()
