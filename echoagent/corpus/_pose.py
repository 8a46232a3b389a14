"""Pose channels: the layered, per-joint Euler-angle curves every corpus clip is built from.

A `Channels` object holds one float64 curve of length T per named channel (angles in
radians, positions in metres). Generators *add* layers (breathing, beats, dance, actions)
onto a relaxed rest pose, and `to_motion` turns the curves into a `MotionClip`:

- spine, neck, head and hips use ``R_y(yaw) R_x(pitch) R_z(roll)``; pitch > 0 leans
  forward / nods down, yaw > 0 turns to the character's left (+X), roll > 0 tilts right;
- arms are written once, in the LEFT arm's convention, and mirrored for the right arm
  (mirroring a rotation across the YZ plane keeps its x component, negates y and z):
  upper arm ``R_x(-flex) R_z(abd) R_x(twist)`` (abd -78 deg hangs the arm at the side,
  flex > 0 swings it forward), elbow ``R_y(-bend) R_x(pron)``, wrist ``R_z(-flex) R_y(-dev)``,
  clavicle ``R_z(shrug) R_y(-protract)``;
- fingers are curls (radians per segment) per finger, thumb separately;
- legs are not angles at all: they are solved by two-bone IK from planted foot targets
  (``{l,r}_foot_{x,y,z,yaw}``), so feet never skate unless the foot targets move.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, NUM_JOINTS, OFFSETS

from . import _quat as Q

F64 = npt.NDArray[np.float64]

FINGERS = ("Thumb", "Index", "Middle", "Ring", "Little")
SIDES = ("l", "r")

# Rest stance: feet a little wider than the hips and turned out, knees soft.
STANCE_X = 0.11
STANCE_YAW = np.radians(7.0)
ANKLE_HEIGHT = 0.06
REST_ROOT_Y = HIPS_HEIGHT - 0.004

# Relaxed rest values (radians) of every angle channel that is not zero at rest.
REST: dict[str, float] = {
    "arm_abd": np.radians(-80.0),
    "arm_flex": np.radians(4.0),
    "arm_twist": np.radians(0.0),
    "elbow": np.radians(14.0),
    "pron": np.radians(0.0),
    "wrist_flex": np.radians(6.0),
    "curl": np.radians(16.0),
    "thumb_curl": np.radians(10.0),
}

_ARM_CHANNELS = (
    "arm_abd", "arm_flex", "arm_twist", "elbow", "pron", "wrist_flex", "wrist_dev",
    "shrug", "protract", "thumb_curl", "spread",
) + tuple(f"curl_{f}" for f in FINGERS[1:])
_BODY_CHANNELS = tuple(
    f"{j}_{a}" for j in ("hips", "spine", "chest", "upper", "neck", "head")
    for a in ("pitch", "yaw", "roll")
)


class Channels:
    """Named motion curves of one clip (T frames at 30 fps)."""

    def __init__(self, num_frames: int, fps: int = FPS) -> None:
        self.T = int(num_frames)
        self.fps = fps
        self.t = np.arange(self.T, dtype=np.float64) / fps
        self.c: dict[str, F64] = {}
        for name in _BODY_CHANNELS:
            self.c[name] = np.zeros(self.T)
        for side in SIDES:
            for name in _ARM_CHANNELS:
                base = "curl" if name.startswith("curl_") else name
                self.c[f"{side}_{name}"] = np.full(self.T, REST.get(base, 0.0))
            fx = STANCE_X if side == "l" else -STANCE_X
            self.c[f"{side}_foot_x"] = np.full(self.T, fx)
            self.c[f"{side}_foot_y"] = np.full(self.T, ANKLE_HEIGHT)
            self.c[f"{side}_foot_z"] = np.zeros(self.T)
            self.c[f"{side}_foot_yaw"] = np.full(self.T, STANCE_YAW if side == "l" else -STANCE_YAW)
            self.c[f"{side}_foot_pitch"] = np.zeros(self.T)
        self.c["root_x"] = np.zeros(self.T)
        self.c["root_y"] = np.full(self.T, REST_ROOT_Y)
        self.c["root_z"] = np.zeros(self.T)

    def __getitem__(self, name: str) -> F64:
        return self.c[name]

    def __setitem__(self, name: str, value: F64) -> None:
        self.c[name] = np.asarray(value, dtype=np.float64)

    def add(self, name: str, value: F64 | float) -> None:
        self.c[name] = self.c[name] + value

    def blend(self, name: str, target: F64 | float, weight: F64) -> None:
        """Move channel `name` toward `target` by `weight` in [0, 1] (an override layer)."""
        self.c[name] = self.c[name] * (1.0 - weight) + target * weight

    def copy(self) -> Channels:
        out = Channels.__new__(Channels)
        out.T, out.fps, out.t = self.T, self.fps, self.t
        out.c = {k: v.copy() for k, v in self.c.items()}
        return out


# --- conversion ---------------------------------------------------------------------------


def _ypr(yaw: F64, pitch: F64, roll: F64) -> F64:
    return Q.mul(Q.mul(Q.ry(yaw), Q.rx(pitch)), Q.rz(roll))


def _mirror(q: F64) -> F64:
    out = q.copy()
    out[..., 2] = -out[..., 2]
    out[..., 3] = -out[..., 3]
    return out


_J = JOINT_INDEX
_LEG_L1 = float(-OFFSETS[_J["leftLowerLeg"], 1])  # thigh length
_LEG_L2 = float(-OFFSETS[_J["leftFoot"], 1])  # shin length
_HIP_OFF = {s: OFFSETS[_J[f"{n}UpperLeg"]] for s, n in (("l", "left"), ("r", "right"))}


def _leg_ik(
    root_q: F64, root_pos: F64, ankle: F64, foot_yaw: F64, foot_pitch: F64, side: str
) -> tuple[F64, F64, F64]:
    """Two-bone IK: local rotations (upper leg, lower leg, foot) that put the ankle at
    `ankle` (world) with the knee bending forward and the foot flat at `foot_yaw`."""
    hip_world = root_pos + Q.rotate(root_q, np.broadcast_to(_HIP_OFF[side], root_pos.shape))
    v_world = ankle - hip_world
    v = Q.rotate(Q.inv(root_q), v_world)  # in the hips frame
    d = np.linalg.norm(v, axis=-1)
    dmax = 0.999 * (_LEG_L1 + _LEG_L2)
    d = np.clip(d, 0.2, dmax)
    # Knee flexion from the law of cosines (0 = straight).
    cos_k = (_LEG_L1**2 + _LEG_L2**2 - d**2) / (2 * _LEG_L1 * _LEG_L2)
    knee = np.pi - np.arccos(np.clip(cos_k, -1.0, 1.0))
    q_knee = Q.rx(knee)  # shin swings back: knee points forward
    # Ankle position in the (unrotated) thigh frame after the knee bend.
    a0 = np.stack([np.zeros_like(d), -_LEG_L1 - _LEG_L2 * np.cos(knee), -_LEG_L2 * np.sin(knee)], -1)
    q_thigh = Q.from_to(a0, v)
    w_shin = Q.mul(Q.mul(root_q, q_thigh), q_knee)
    foot_world = Q.mul(Q.ry(foot_yaw), Q.rx(foot_pitch))
    q_foot = Q.mul(Q.inv(w_shin), foot_world)
    return q_thigh, q_knee, q_foot


def _joint_specs() -> list[tuple[int, bool, list[tuple[int, str, float]]]]:
    """Per joint: (index, mirrored, three factors (axis 1..3 = x..z, channel, scale)).

    The local rotation is the product of the three elementary rotations, left to right;
    a right-side joint takes the left-side formula on its own channels, then mirrors."""
    X, Y, Z = 1, 2, 3
    out: list[tuple[int, bool, list[tuple[int, str, float]]]] = []
    for key, joint in (("hips", "hips"), ("spine", "spine"), ("chest", "chest"),
                       ("upper", "upperChest"), ("neck", "neck"), ("head", "head")):
        out.append((_J[joint], False, [(Y, f"{key}_yaw", 1.0), (X, f"{key}_pitch", 1.0),
                                       (Z, f"{key}_roll", 1.0)]))
    for s, side in (("l", "left"), ("r", "right")):
        m = s == "r"
        out.append((_J[f"{side}Shoulder"], m, [(Z, f"{s}_shrug", 1.0),
                                               (Y, f"{s}_protract", -1.0), (X, "", 0.0)]))
        out.append((_J[f"{side}UpperArm"], m, [(X, f"{s}_arm_flex", -1.0),
                                               (Z, f"{s}_arm_abd", 1.0),
                                               (X, f"{s}_arm_twist", 1.0)]))
        out.append((_J[f"{side}LowerArm"], m, [(Y, f"{s}_elbow", -1.0), (X, f"{s}_pron", 1.0),
                                               (X, "", 0.0)]))
        out.append((_J[f"{side}Hand"], m, [(Z, f"{s}_wrist_flex", -1.0),
                                           (Y, f"{s}_wrist_dev", -1.0), (X, "", 0.0)]))
        for k, finger in enumerate(FINGERS[1:]):
            # The proximal joints fan out around the middle finger with `spread`.
            out.append((_J[f"{side}{finger}Proximal"], m, [
                (Y, f"{s}_spread", (k - 1.5) * 0.12), (Z, f"{s}_curl_{finger}", -1.0),
                (X, "", 0.0)]))
            out.append((_J[f"{side}{finger}Intermediate"], m,
                        [(Z, f"{s}_curl_{finger}", -1.1), (X, "", 0.0), (X, "", 0.0)]))
            out.append((_J[f"{side}{finger}Distal"], m,
                        [(Z, f"{s}_curl_{finger}", -0.8), (X, "", 0.0), (X, "", 0.0)]))
        out.append((_J[f"{side}ThumbMetacarpal"], m, [(Y, f"{s}_thumb_curl", 0.6),
                                                      (Z, f"{s}_thumb_curl", -0.3),
                                                      (X, "", 0.0)]))
        out.append((_J[f"{side}ThumbProximal"], m, [(Y, f"{s}_thumb_curl", 0.8), (X, "", 0.0),
                                                    (X, "", 0.0)]))
        out.append((_J[f"{side}ThumbDistal"], m, [(Y, f"{s}_thumb_curl", 0.7), (X, "", 0.0),
                                                  (X, "", 0.0)]))
    return out


_SPECS = _joint_specs()
_SPEC_IDX = np.array([j for j, _, _ in _SPECS])
_SPEC_AXES = np.array([[a for a, _, _ in f] for _, _, f in _SPECS])  # (K, 3)
_SPEC_MIRROR = np.array([m for _, m, _ in _SPECS])


def to_motion(ch: Channels) -> MotionClip:
    """Convert the channel curves into a `MotionClip` (float32).

    All angle-driven joints are built at once: three elementary rotations per joint
    (T, K, 4 each), two batched products, then the right side mirrored."""
    T = ch.T
    c = ch.c
    zero = np.zeros(T)
    angles = np.empty((T, len(_SPECS), 3))
    for k, (_, _, factors) in enumerate(_SPECS):
        for i, (_, name, scale) in enumerate(factors):
            angles[:, k, i] = c[name] * scale if name else zero
    half = 0.5 * angles
    cos, sin = np.cos(half), np.sin(half)
    onehot = np.eye(4)[_SPEC_AXES]  # (K, 3, 4): which component carries the sine
    q = [np.where(onehot[None, :, i, :] > 0, sin[:, :, i, None], 0.0) for i in range(3)]
    for i in range(3):
        q[i][..., 0] = cos[:, :, i]
    local = Q.mul(Q.mul(q[0], q[1]), q[2])
    local[:, _SPEC_MIRROR, 2:] *= -1.0

    rot = np.zeros((T, NUM_JOINTS, 4))
    rot[..., 0] = 1.0
    rot[:, _SPEC_IDX] = local
    root_q = rot[:, _J["hips"]]
    root_pos = np.stack([c["root_x"], c["root_y"], c["root_z"]], -1)
    for s, side in (("l", "left"), ("r", "right")):
        ankle = np.stack([c[f"{s}_foot_x"], c[f"{s}_foot_y"], c[f"{s}_foot_z"]], -1)
        qt, qk, qf = _leg_ik(root_q, root_pos, ankle, c[f"{s}_foot_yaw"], c[f"{s}_foot_pitch"], s)
        rot[:, _J[f"{side}UpperLeg"]] = qt
        rot[:, _J[f"{side}LowerLeg"]] = qk
        rot[:, _J[f"{side}Foot"]] = qf
    rot = Q.normalize(rot)
    return MotionClip(root_pos.astype(np.float32), rot.astype(np.float32), ch.fps)
