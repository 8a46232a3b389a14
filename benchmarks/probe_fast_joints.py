"""Where do the kinetic outliers come from? The fastest moments of generated held-out
clips, and the local rotations behind them (numbers for docs/results.md, issue 18,
round seven).

    .venv/bin/python benchmarks/probe_fast_joints.py [--weights DIR] [--sampling-seed 1]
    .venv/bin/python benchmarks/probe_fast_joints.py --corpus [--clips 8]

For each held-out clip (the report's `heldout_clips`, streamed as the report streams
them) whose fastest joint moves over ``--over`` m/s: that joint, the frame, and the
local joints whose rotation changes most per frame around it (degrees per frame, four
frames either side). ``--corpus`` looks at the ground truth instead: the fastest
upper-arm rotation in corpus clips of each kind (default options, causal gestures),
which shows what a model was taught is possible.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from echoagent.eval.generator import EvalSpec, _positions, generate_many, heldout_clips
from echoagent.generator.local import build_engine
from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import quat_angle
from echoagent.motion.skeleton import JOINT_NAMES

UPPER_ARMS = [JOINT_NAMES.index("leftUpperArm"), JOINT_NAMES.index("rightUpperArm")]


def turn_per_frame(clip: MotionClip) -> np.ndarray:
    """(T-1, J): each joint's local rotation change between frames, in degrees."""
    r = clip.rotations.astype(np.float64)
    return np.asarray(np.degrees(quat_angle(r[1:], r[:-1])))


def joint_speed(clip: MotionClip) -> np.ndarray:
    """(T-1, J): each joint's world speed in m/s."""
    p = _positions(clip)
    return np.asarray(np.linalg.norm(np.diff(p, axis=0), axis=-1) * clip.fps)


def outliers(weights: str | None, sampling_seed: int, over: float) -> list[str]:
    spec = EvalSpec(temperature=0.5, sampling_seed=sampling_seed)
    held = heldout_clips(spec)
    engine = build_engine(weights)
    gen = generate_many(engine, [h.audio for h in held], list(range(len(held))), spec)
    lines, n_over = [], 0
    for i, (h, clip) in enumerate(zip(held, gen, strict=True)):
        v = joint_speed(clip)
        if v.max() <= over:
            continue
        n_over += 1
        f, j = np.unravel_index(int(v.argmax()), v.shape)
        turn = turn_per_frame(clip)
        lo, hi = max(0, f - 4), f + 5
        top = np.argsort(-turn[lo:hi].max(axis=0))[:4]
        lines.append(f"clip {i} ({h.kind}), frame {f} ({f / clip.fps:.2f} s): {JOINT_NAMES[j]} "
                     f"at {v[f, j]:.1f} m/s; ground truth's fastest joint "
                     f"{joint_speed(h.motion).max():.1f} m/s")
        for k in top:
            lines.append(f"    {JOINT_NAMES[k]}: " + " ".join(f"{x:.0f}" for x in turn[lo:hi, k]))
    lines.append(f"{n_over} of {len(held)} clips over {over:g} m/s")
    return lines


def corpus_extremes(n: int) -> list[str]:
    from echoagent.corpus import generate_clip

    lines = []
    for name, kind, opts in (("speech", "speech", {}), ("music", "music", {}),
                             ("turns", "turns", {}),
                             ("turns of speech and silence", "turns",
                              {"turn_stretches": ("speech", "silence")})):
        arm, fastest = [], []
        for s in range(n):
            clip = generate_clip(kind, 777 + s, seconds=12.0, causal_gestures=True,
                                 **opts).motion
            arm.append(float(turn_per_frame(clip)[:, UPPER_ARMS].max()))
            fastest.append(float(joint_speed(clip).max()))
        lines.append(f"{name}: upper arm up to " + " ".join(f"{x:.0f}" for x in arm)
                     + " deg/frame; fastest joint " + " ".join(f"{x:.1f}" for x in fastest)
                     + " m/s")
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--weights", default=None, help="weights dir (default: shipped)")
    ap.add_argument("--sampling-seed", type=int, default=0)
    ap.add_argument("--over", type=float, default=6.0, help="m/s that counts as an outlier")
    ap.add_argument("--corpus", action="store_true", help="the corpus's own extremes")
    ap.add_argument("--clips", type=int, default=8, help="corpus clips per kind")
    args = ap.parse_args()
    torch.set_num_threads(1)
    lines = (corpus_extremes(args.clips) if args.corpus
             else outliers(args.weights, args.sampling_seed, args.over))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
