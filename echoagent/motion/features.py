"""The paper's pose features: root motion in the heading frame plus 6D local rotations.

One feature frame (``FEATURE_DIM = 4 + 6 * 52 = 316`` float32 numbers) is::

    [0:2]  root planar velocity (x, z), metres per frame, in the heading frame of frame t
    [2]    heading angular velocity, radians per frame (about +Y, wrapped to [-pi, pi))
    [3]    root height (hips y), metres
    [4:]   6D local rotation of every joint, joint j at [4 + 6j : 10 + 6j]
           (``rotations.matrix_to_6d`` layout: matrix column 0 then column 1); the hips'
           rotation is expressed relative to the heading frame, ``Ry(-heading) * hips``.

Conventions:

* **Heading** of a frame = yaw of the hips' forward axis (+Z, the direction the
  character faces) projected on the ground: ``atan2(f.x, f.z)`` with
  ``f = hips_rot * (0, 0, 1)``; heading 0 faces +Z. The heading frame is ``Ry(heading)``.
* **Velocities are causal**: the feature at frame t is the change from t-1 to t
  (``pos[t] - pos[t-1]`` rotated by ``Ry(-heading[t])``; ``heading[t] - heading[t-1]``).
  Frame 0 has zero velocities. A streaming decoder therefore needs only the past.
* Units are *per frame*, so features are tied to the clip's frame rate (30 fps in
  echoagent); ``features_to_clip`` takes the fps to stamp on the result.
* Decoding integrates from a state that is the frame *before* frame 0, at
  ``start_position`` (x, z) with ``start_heading``; with frame 0's zero velocities that
  is frame 0 itself. ``FeatureIntegrator`` is the same integration one frame at a time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import (
    matrix_to_6d,
    quat_mul,
    quat_rotate,
    quat_to_matrix,
    sixd_to_quat,
)
from echoagent.motion.skeleton import JOINT_INDEX, NUM_JOINTS, PARTS

ROOT_FEATURES = 4
FEATURE_DIM = ROOT_FEATURES + 6 * NUM_JOINTS  # 316

# Column layout, for code that slices features by meaning.
ROOT_VEL_SLICE = slice(0, 2)
HEADING_VEL_INDEX = 2
ROOT_HEIGHT_INDEX = 3
ROT_SLICE = slice(ROOT_FEATURES, FEATURE_DIM)


def joint_feature_columns(joint: int) -> np.ndarray:
    """The 6 feature columns of joint index ``joint``."""
    start = ROOT_FEATURES + 6 * joint
    return np.arange(start, start + 6)


def _part_indices() -> dict[str, np.ndarray]:
    out: dict[str, np.ndarray] = {}
    for part, names in PARTS.items():
        cols = [joint_feature_columns(JOINT_INDEX[n]) for n in names]
        if part == "lower":
            cols.insert(0, np.arange(ROOT_FEATURES))  # root motion belongs to the legs
        out[part] = np.sort(np.concatenate(cols))
    return out


PART_FEATURE_INDICES: dict[str, np.ndarray] = _part_indices()
assert sum(len(v) for v in PART_FEATURE_INDICES.values()) == FEATURE_DIM


def wrap_angle(a: npt.ArrayLike) -> np.ndarray:
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def heading_angle(hips_rot: npt.ArrayLike) -> np.ndarray:
    """Heading (yaw, radians) of hips quaternions ``(..., 4)``; 0 faces +Z."""
    q = np.asarray(hips_rot, dtype=np.float64)
    f = quat_rotate(q, np.array([0.0, 0.0, 1.0]))
    return np.arctan2(f[..., 0], f[..., 2])


def yaw_quat(angle: npt.ArrayLike) -> np.ndarray:
    """Quaternions of rotations by ``angle`` about +Y, shape ``angle.shape + (4,)``."""
    a = np.asarray(angle, dtype=np.float64)
    q = np.zeros((*a.shape, 4))
    q[..., 0] = np.cos(0.5 * a)
    q[..., 2] = np.sin(0.5 * a)
    return q


def _to_heading_frame(vx: np.ndarray, vz: np.ndarray, heading: np.ndarray) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    return np.stack([c * vx - s * vz, s * vx + c * vz], axis=-1)  # Ry(-heading) (x, 0, z)


def _from_heading_frame(lx: np.ndarray, lz: np.ndarray, heading: np.ndarray) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    return np.stack([c * lx + s * lz, -s * lx + c * lz], axis=-1)  # Ry(heading) (x, 0, z)


def poses_to_features(root_pos: npt.ArrayLike, rotations: npt.ArrayLike) -> np.ndarray:
    """Features ``(T, FEATURE_DIM)`` (float64) of ``root_pos (T, 3)``, ``rotations (T, J, 4)``."""
    root = np.asarray(root_pos, dtype=np.float64)
    rot = np.asarray(rotations, dtype=np.float64)
    t = root.shape[0]
    if rot.shape != (t, NUM_JOINTS, 4):
        raise ValueError(f"rotations must be ({t}, {NUM_JOINTS}, 4), got {rot.shape}")
    feats = np.zeros((t, FEATURE_DIM))
    heading = heading_angle(rot[:, 0])
    if t > 1:
        d = root[1:] - root[:-1]
        feats[1:, ROOT_VEL_SLICE] = _to_heading_frame(d[:, 0], d[:, 2], heading[1:])
        feats[1:, HEADING_VEL_INDEX] = wrap_angle(heading[1:] - heading[:-1])
    feats[:, ROOT_HEIGHT_INDEX] = root[:, 1]
    local = rot.copy()
    local[:, 0] = quat_mul(yaw_quat(-heading), rot[:, 0])
    feats[:, ROT_SLICE] = matrix_to_6d(quat_to_matrix(local)).reshape(t, 6 * NUM_JOINTS)
    return feats


def clip_to_features(clip: MotionClip) -> np.ndarray:
    """Features ``(T, FEATURE_DIM)`` float32 of a clip (frame 0 has zero velocities)."""
    return poses_to_features(clip.root_pos, clip.rotations).astype(np.float32)


@dataclass(frozen=True)
class IntegratorState:
    """The root state after the last decoded frame: position (x, z) and heading."""

    x: float = 0.0
    z: float = 0.0
    heading: float = 0.0
    frames: int = 0  # frames decoded so far


def _decode(
    feats: np.ndarray, state: IntegratorState
) -> tuple[np.ndarray, np.ndarray, IntegratorState]:
    """Integrate features ``(n, D)`` from ``state``; float64 arithmetic throughout."""
    f = np.asarray(feats, dtype=np.float64)
    if f.ndim != 2 or f.shape[1] != FEATURE_DIM:
        raise ValueError(f"features must be (n, {FEATURE_DIM}), got {f.shape}")
    n = f.shape[0]
    heading = state.heading + np.cumsum(f[:, HEADING_VEL_INDEX])
    dxz = _from_heading_frame(f[:, 0], f[:, 1], heading)
    xz = np.array([state.x, state.z]) + np.cumsum(dxz, axis=0)
    root = np.stack([xz[:, 0], f[:, ROOT_HEIGHT_INDEX], xz[:, 1]], axis=-1)
    rot = sixd_to_quat(f[:, ROT_SLICE].reshape(n, NUM_JOINTS, 6))
    rot[:, 0] = quat_mul(yaw_quat(heading), rot[:, 0])
    rot[:, 0] *= np.where(rot[:, 0, :1] < 0, -1.0, 1.0)
    if n:
        state = IntegratorState(float(xz[-1, 0]), float(xz[-1, 1]),
                                float(wrap_angle(heading[-1])), state.frames + n)
    return root, rot, state


def features_to_poses(
    features: npt.ArrayLike,
    start_position: tuple[float, float] = (0.0, 0.0),
    start_heading: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """``(root_pos (T, 3), rotations (T, J, 4))`` float64 from features ``(T, D)``."""
    state = IntegratorState(float(start_position[0]), float(start_position[1]),
                            float(start_heading))
    root, rot, _ = _decode(np.asarray(features), state)
    return root, rot


def features_to_clip(
    features: npt.ArrayLike,
    start_position: tuple[float, float] = (0.0, 0.0),
    start_heading: float = 0.0,
    fps: int = FPS,
) -> MotionClip:
    """Decode features into a clip, integrating the root trajectory from the start state."""
    root, rot = features_to_poses(features, start_position, start_heading)
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), fps)


def clip_start_state(clip: MotionClip, frame: int = 0) -> tuple[tuple[float, float], float]:
    """``(start_position, start_heading)`` that makes ``features_to_clip`` reproduce ``clip``."""
    p = clip.root_pos[frame].astype(np.float64)
    return (float(p[0]), float(p[2])), float(heading_angle(clip.rotations[frame, 0]))


class FeatureIntegrator:
    """Streaming decoder: push feature frames, get poses; only past frames are used.

    ``state()`` / ``set_state()`` (or ``copy()``) snapshot the integration so a caller can
    roll back frames that were generated but not played.
    """

    def __init__(
        self, start_position: tuple[float, float] = (0.0, 0.0), start_heading: float = 0.0
    ) -> None:
        self._state = IntegratorState(float(start_position[0]), float(start_position[1]),
                                      float(start_heading))

    def push(self, features: npt.ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Decode ``(n, D)`` (or one ``(D,)``) frames -> ``(root_pos (n,3), rotations (n,J,4))``
        float32."""
        f = np.asarray(features)
        if f.ndim == 1:
            f = f[None]
        root, rot, self._state = _decode(f, self._state)
        return root.astype(np.float32), rot.astype(np.float32)

    def state(self) -> IntegratorState:
        return self._state

    def set_state(self, state: IntegratorState) -> None:
        self._state = state

    def copy(self) -> FeatureIntegrator:
        other = FeatureIntegrator()
        other._state = self._state
        return other


__all__ = [
    "FEATURE_DIM",
    "HEADING_VEL_INDEX",
    "PART_FEATURE_INDICES",
    "ROOT_FEATURES",
    "ROOT_HEIGHT_INDEX",
    "ROOT_VEL_SLICE",
    "ROT_SLICE",
    "FeatureIntegrator",
    "IntegratorState",
    "clip_start_state",
    "clip_to_features",
    "features_to_clip",
    "features_to_poses",
    "heading_angle",
    "joint_feature_columns",
    "poses_to_features",
    "wrap_angle",
    "yaw_quat",
]
