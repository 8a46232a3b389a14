"""Seeded synthetic motion for tests and benchmarks (not meant to look natural).

``random_walk_clip`` wanders, turns through several full circles, bobs and tilts the hips
and swings every joint smoothly, so it exercises heading wrap-around, root integration
and all rotation channels.
"""

from __future__ import annotations

import numpy as np

from echoagent.constants import FPS
from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import axis_angle_to_quat, quat_mul
from echoagent.motion.skeleton import HIPS_HEIGHT, NUM_JOINTS


def _smooth_noise(rng: np.random.Generator, t: int, dims: tuple[int, ...], k: int) -> np.ndarray:
    """Band-limited noise: a random walk smoothed by a moving average of width ``k``."""
    raw = rng.normal(size=(t + k, *dims)).cumsum(axis=0) * 0.05
    kernel = np.ones(k) / k
    flat = raw.reshape(t + k, -1)
    out = np.stack([np.convolve(flat[:, i], kernel, mode="valid")[:t] for i in range(flat.shape[1])],
                   axis=-1)
    out -= out.mean(axis=0, keepdims=True)
    return out.reshape(t, *dims)


def random_walk_clip(
    num_frames: int = 300, seed: int = 0, fps: int = FPS, amplitude: float = 0.6
) -> MotionClip:
    """A smooth random motion of ``num_frames`` frames; deterministic for a given seed."""
    rng = np.random.default_rng(seed)
    t = num_frames
    # Heading: keeps turning (several full turns over a long clip) with a wobble.
    heading = np.cumsum(np.full(t, 0.02) + _smooth_noise(rng, t, (), 9) * 0.02)
    speed = 0.03 * (1.0 + 0.5 * np.sin(np.arange(t) * 0.05))
    step = np.stack([np.sin(heading) * speed, np.cos(heading) * speed], axis=-1)
    xz = np.cumsum(step, axis=0) + rng.normal(size=2)
    y = HIPS_HEIGHT + 0.03 * np.sin(np.arange(t) * 0.3) + 0.02 * _smooth_noise(rng, t, (), 9)
    root = np.stack([xz[:, 0], y, xz[:, 1]], axis=-1)
    rv = _smooth_noise(rng, t, (NUM_JOINTS, 3), 15)
    rv *= amplitude / max(1e-9, float(np.abs(rv).max()))
    rot = axis_angle_to_quat(rv)
    yaw = np.zeros((t, 4))
    yaw[:, 0] = np.cos(heading / 2)
    yaw[:, 2] = np.sin(heading / 2)
    rot[:, 0] = quat_mul(yaw, rot[:, 0])
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), fps)


__all__ = ["random_walk_clip"]


def still_clip(num_frames: int, fps: int = FPS) -> MotionClip:
    """A clip that holds the rest pose at the origin (a stand-in exemplar for tests)."""
    rot = np.zeros((num_frames, NUM_JOINTS, 4), np.float32)
    rot[..., 0] = 1.0
    return MotionClip(np.zeros((num_frames, 3), np.float32), rot, fps)
