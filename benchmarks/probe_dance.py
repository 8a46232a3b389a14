"""The dance alone, on more clips than the report has: is a model's music FID real or
the noise of six clips? (numbers for docs/results.md, issue 18, round eight).

    .venv/bin/python benchmarks/probe_dance.py --weights A --weights B [--clips 24] [--draws 2]

The report scores its music domain on 6 held-out clips, and one model's music FID_k
moved from 45 to 74 between two draws (round seven). This streams ``--clips`` held-out
music clips (seeds the report does not use) through each model, ``--draws`` times, and
scores them against those clips' ground truth: FID_k and FID_g (features standardised
by the ground truth), joint speed, the wrists' height above the hips, and the fastest
upper-arm turn per clip (the whips). The first row is the floor: a second set of
ground-truth clips against the first, which is what a perfect model would score.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.eval import fid_g, fid_k, idleness
from echoagent.eval.domains import _space
from echoagent.eval.generator import SEED_BASE, EvalSpec, HeldOut, _positions, generate_many
from echoagent.generator.local import build_engine
from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import quat_angle
from echoagent.motion.skeleton import JOINT_NAMES

UPPER_ARMS = [JOINT_NAMES.index("leftUpperArm"), JOINT_NAMES.index("rightUpperArm")]
MUSIC_SEEDS = SEED_BASE + 200_000  # apart from the report's held-out clips
WHIP_DEG = 20.0  # an upper arm turning more than this between frames: a whip


def music_clips(n: int, seconds: float, offset: int = 0) -> list[HeldOut]:
    from echoagent.corpus import generate_clip

    out = []
    for i in range(n):
        c = generate_clip("music", MUSIC_SEEDS + offset + i, seconds=seconds)
        steps = c.motion.num_frames // 8
        out.append(HeldOut("music", c.audio[: steps * SAMPLES_PER_STEP],
                           c.motion.slice(0, steps * 8), dict(c.meta)))
    return out


def arm_turn(clip: MotionClip) -> float:
    """The fastest upper-arm turn of a clip, degrees per frame."""
    r = clip.rotations[:, UPPER_ARMS].astype(np.float64)
    return float(np.degrees(quat_angle(r[1:], r[:-1])).max())


def row(name: str, clips: list[MotionClip], gt: list[np.ndarray]) -> str:
    pos = [_positions(c) for c in clips]
    turns = [arm_turn(c) for c in clips]
    height = float(np.mean([_space(p)[0] for p in pos]))
    speed = 100.0 * float(np.mean([idleness(p) for p in pos]))
    return (f"| {name} | {fid_k(pos, gt, norm=gt):.1f} | {fid_g(pos, gt, norm=gt):.1f} | "
            f"{speed:.1f} | {height:.1f} | {np.median(turns):.0f} / {max(turns):.0f} | "
            f"{sum(t > WHIP_DEG for t in turns)} of {len(turns)} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--weights", action="append", default=[],
                    help="weights dir, repeatable (default: the shipped weights)")
    ap.add_argument("--clips", type=int, default=24)
    ap.add_argument("--draws", type=int, default=2)
    ap.add_argument("--seconds", type=float, default=12.0)
    ap.add_argument("--temperature", type=float, default=0.5)
    args = ap.parse_args()
    torch.set_num_threads(1)
    held = music_clips(args.clips, args.seconds)
    gt = [_positions(h.motion) for h in held]
    print(f"{args.clips} held-out music clips of {args.seconds:g} s, temperature "
          f"{args.temperature:g}\n")
    print("| model (draw) | FID_k | FID_g | cm/s | wrists above hips cm | upper-arm turn "
          "deg/frame: median / max | clips with a whip (> 20) |")
    print("|---|---|---|---|---|---|---|")
    floor = music_clips(args.clips, args.seconds, offset=100_000)
    print(row("ground truth, other clips (the floor)", [h.motion for h in floor], gt))
    print(row("ground truth", [h.motion for h in held], gt))
    for weights in args.weights or [None]:
        engine = build_engine(weights)
        for d in range(args.draws):
            spec = EvalSpec(temperature=args.temperature, sampling_seed=d)
            gen = generate_many(engine, [h.audio for h in held], list(range(len(held))), spec)
            print(row(f"{weights or 'shipped'} ({d})", gen, gt), flush=True)


if __name__ == "__main__":
    main()
