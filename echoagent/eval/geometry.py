"""Positions in the character's heading frame, shared by the metrics and action detectors.

The heading frame of a frame is centred on the hips' floor projection (height kept), with
+X the character's left (from the right hip to the left hip, flattened), +Y up and +Z
forward, so a character that walks or turns still reads the same: "the right hand is far
out to -X" means "pointing to the character's right" whatever way it faces.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.motion.skeleton import JOINT_INDEX, NUM_JOINTS, UPPER_BODY_JOINTS

F64 = npt.NDArray[np.float64]

J = JOINT_INDEX
BODY_JOINTS: tuple[int, ...] = tuple(range(22))  # hips..rightToes: every non-finger joint
UPPER_JOINTS: tuple[int, ...] = tuple(J[n] for n in UPPER_BODY_JOINTS)


def as_positions(positions: npt.ArrayLike) -> F64:
    p = np.asarray(positions, dtype=np.float64)
    if p.ndim != 3 or p.shape[2] != 3 or p.shape[1] != NUM_JOINTS:
        raise ValueError(f"positions must be (T, {NUM_JOINTS}, 3), got {p.shape}")
    return p


def heading_axes(positions: npt.ArrayLike) -> tuple[F64, F64]:
    """Per frame unit (left, forward) vectors in the floor plane: (T, 3) each."""
    p = as_positions(positions)
    left = p[:, J["leftUpperLeg"]] - p[:, J["rightUpperLeg"]]
    left[:, 1] = 0.0
    norm = np.linalg.norm(left, axis=1, keepdims=True)
    left = np.where(norm > 1e-9, left / np.maximum(norm, 1e-12), np.array([1.0, 0.0, 0.0]))
    up = np.array([0.0, 1.0, 0.0])
    forward = np.cross(left, up)  # left x up = forward (X x Y = Z)
    return left, forward


def to_heading_frame(positions: npt.ArrayLike, per_frame: bool = True) -> F64:
    """Positions relative to the hips' floor point, rotated into the heading frame.

    `per_frame` False uses the first frame's heading for the whole clip (so a turn of the
    whole body stays visible, e.g. for features of travel)."""
    p = as_positions(positions)
    left, forward = heading_axes(p)
    if not per_frame:
        left = np.broadcast_to(left[:1], left.shape)
        forward = np.broadcast_to(forward[:1], forward.shape)
    origin = p[:, J["hips"]].copy()
    origin[:, 1] = 0.0
    rel = p - origin[:, None, :]
    x = np.einsum("tjc,tc->tj", rel, left)
    z = np.einsum("tjc,tc->tj", rel, forward)
    return np.stack([x, rel[..., 1], z], axis=-1)


def joint_speeds(positions: npt.ArrayLike, fps: float) -> F64:
    """Per joint speed (m/s) at each frame by central differences: (T, J)."""
    p = as_positions(positions)
    if p.shape[0] < 2:
        return np.zeros(p.shape[:2])
    return np.linalg.norm(np.gradient(p, axis=0), axis=-1) * fps


def angle_between(a: F64, b: F64) -> F64:
    """Angle (radians) between vectors along the last axis."""
    na = np.linalg.norm(a, axis=-1)
    nb = np.linalg.norm(b, axis=-1)
    cos = np.sum(a * b, axis=-1) / np.maximum(na * nb, 1e-12)
    return np.arccos(np.clip(cos, -1.0, 1.0))


__all__ = [
    "BODY_JOINTS",
    "UPPER_JOINTS",
    "angle_between",
    "as_positions",
    "heading_axes",
    "joint_speeds",
    "to_heading_frame",
]

def gesture_space(positions: npt.ArrayLike, mask: npt.ArrayLike | None = None) -> tuple[float, float]:
    """Where the hands are, in cm, over the frames where ``mask`` is true (all by default):
    the wrists' mean height above the hips and mean distance in front of the chest, in the
    body's own heading frame."""
    local = to_heading_frame(positions)
    if mask is not None:
        local = local[np.asarray(mask, dtype=bool)]
    wrists = local[:, [J["leftHand"], J["rightHand"]]]
    height = wrists[..., 1] - local[:, J["hips"], 1][:, None]
    forward = wrists[..., 2] - local[:, J["chest"], 2][:, None]
    return 100.0 * float(height.mean()), 100.0 * float(forward.mean())
