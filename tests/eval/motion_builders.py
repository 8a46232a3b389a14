"""Synthetic poses for the eval tests, built from local rotations on the echoagent skeleton."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import axis_angle, quat_between, quat_conj, quat_mul
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, NUM_JOINTS

J = JOINT_INDEX
X, Y, Z = np.eye(3)
SIDE = {"left": 1.0, "right": -1.0}


def arm(q: np.ndarray, side: str, upper_dir, fore_dir, palm_up: bool = False) -> None:
    """Point `side`'s upper arm and forearm along global directions (spine at rest)."""
    rest = SIDE[side] * X
    g1 = quat_between(rest, np.asarray(upper_dir, float))
    g2 = quat_between(rest, np.asarray(fore_dir, float))
    q[J[f"{side}UpperArm"]] = g1
    q[J[f"{side}LowerArm"]] = quat_mul(quat_conj(g1), g2)
    if palm_up:  # twist the hand half a turn about its bone: the palm faces up
        q[J[f"{side}Hand"]] = axis_angle(rest, np.pi)


def arms_down(q: np.ndarray) -> None:
    arm(q, "left", (0.15, -1, 0), (0.1, -1, 0.1))
    arm(q, "right", (-0.15, -1, 0), (-0.1, -1, 0.1))


def fists(q: np.ndarray) -> None:
    for side in ("left", "right"):
        for finger in ("Index", "Middle", "Ring", "Little"):
            for seg in ("Proximal", "Intermediate", "Distal"):
                q[J[f"{side}{finger}{seg}"]] = axis_angle(Z, -SIDE[side] * np.radians(95))


def clip(n: int, pose: Callable[[np.ndarray, float], None], fps: int = 30,
         heading: float = 0.0) -> MotionClip:
    """`pose(q, t)` fills local rotations for time t; the whole body faces `heading`."""
    rot = np.zeros((n, NUM_JOINTS, 4))
    rot[..., 0] = 1.0
    for i in range(n):
        pose(rot[i], i / fps)
    rot[:, J["hips"]] = quat_mul(axis_angle(Y, heading), rot[:, J["hips"]])
    root = np.tile([0.3, HIPS_HEIGHT, -0.2], (n, 1))
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), fps)


def idle(q: np.ndarray, t: float) -> None:
    arms_down(q)


def beat_arms(n: int, fps: int, beats_s: np.ndarray, seed: int = 0) -> np.ndarray:
    """World positions of arms that swing and decelerate to a stop exactly on each beat."""
    from echoagent.motion.fk import forward_kinematics

    c = beat_arms_clip(n, fps, beats_s, seed)
    return forward_kinematics(c.root_pos.astype(np.float64), c.rotations.astype(np.float64))


def beat_arms_clip(n: int, fps: int, beats_s: np.ndarray, seed: int = 0) -> MotionClip:
    """The `beat_arms` motion as a clip."""
    t = np.arange(n) / fps
    # phase goes 0 -> 1 between beats with an ease-out, so speed drops to zero on beats
    edges = np.concatenate([[0.0], beats_s, [t[-1] + 1.0]])
    k = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, edges.size - 2)
    frac = (t - edges[k]) / (edges[k + 1] - edges[k])
    eased = np.sin(0.5 * np.pi * frac) ** 2  # zero speed at both ends of each interval
    direction = np.where(k % 2 == 0, eased, 1.0 - eased)
    rng = np.random.default_rng(seed)
    amp = 0.6 + 0.2 * rng.random()
    rot = np.zeros((n, NUM_JOINTS, 4))
    rot[..., 0] = 1.0
    for i in range(n):
        a = amp * direction[i]
        arm(rot[i], "left", (np.cos(a), -np.sin(a + 0.3), 0.3 * a), (1, -np.sin(a), 0.5 * a))
        arm(rot[i], "right", (-np.cos(a), -np.sin(a + 0.3), 0.3 * a), (-1, -np.sin(a), 0.5 * a))
        rot[i, J["spine"]] = axis_angle(X, 0.1 * a)
    root = np.tile([0.0, HIPS_HEIGHT, 0.0], (n, 1))
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), fps)
