from __future__ import annotations

import numpy as np

from echoagent.motion import rotations as R
from echoagent.motion.fk import (
    forward_kinematics,
    forward_kinematics_with_rotations,
    global_to_local,
    rest_positions,
)
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, NUM_JOINTS, OFFSETS, PARENTS


def _naive_fk(root: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One joint at a time, straight from the definition, for one frame."""
    pos = np.zeros((NUM_JOINTS, 3))
    glob = np.zeros((NUM_JOINTS, 4))
    for j, p in enumerate(PARENTS):
        if p < 0:
            pos[j], glob[j] = root, q[j]
        else:
            glob[j] = R.quat_mul(glob[p], q[j])
            pos[j] = pos[p] + R.quat_rotate(glob[p], OFFSETS[j])
    return pos, glob


def test_rest_pose_is_t_pose() -> None:
    pos = rest_positions(root=(0.0, HIPS_HEIGHT, 0.0))
    hand_l, hand_r = pos[JOINT_INDEX["leftHand"]], pos[JOINT_INDEX["rightHand"]]
    assert hand_l[0] > 0.5 and hand_r[0] < -0.5  # arms out sideways, left = +X
    np.testing.assert_allclose(hand_l[1], hand_r[1])
    foot = pos[JOINT_INDEX["leftFoot"]]
    np.testing.assert_allclose(foot[1], HIPS_HEIGHT - 0.05 - 0.84, atol=1e-12)
    assert pos[JOINT_INDEX["head"]][1] > pos[JOINT_INDEX["neck"]][1]


def test_known_rotation_of_one_joint() -> None:
    q = R.quat_identity(NUM_JOINTS, np.float64)
    # Left upper arm rotated -90 deg about Z: the arm (along +X) now points down (-Y).
    q[JOINT_INDEX["leftUpperArm"]] = R.axis_angle_to_quat([0.0, 0.0, -np.pi / 2])
    pos = forward_kinematics(np.zeros(3), q)
    rest = rest_positions()
    shoulder = pos[JOINT_INDEX["leftUpperArm"]]
    np.testing.assert_allclose(shoulder, rest[JOINT_INDEX["leftUpperArm"]])
    np.testing.assert_allclose(pos[JOINT_INDEX["leftHand"]] - shoulder, [0, -0.52, 0], atol=1e-12)
    np.testing.assert_allclose(pos[JOINT_INDEX["rightHand"]], rest[JOINT_INDEX["rightHand"]])


def test_matches_naive_fk_and_batches() -> None:
    rng = np.random.default_rng(0)
    q = R.quat_normalize(rng.normal(size=(2, 3, NUM_JOINTS, 4)))
    root = rng.normal(size=(2, 3, 3))
    pos, glob = forward_kinematics_with_rotations(root, q)
    assert pos.shape == (2, 3, NUM_JOINTS, 3) and glob.shape == (2, 3, NUM_JOINTS, 4)
    for a in range(2):
        for b in range(3):
            p_ref, g_ref = _naive_fk(root[a, b], q[a, b])
            np.testing.assert_allclose(pos[a, b], p_ref, atol=1e-12)
            np.testing.assert_allclose(np.abs(np.sum(glob[a, b] * g_ref, -1)), 1.0, atol=1e-12)
    # Bone lengths are preserved by any pose.
    par = np.array(PARENTS[1:])
    lengths = np.linalg.norm(pos[..., 1:, :] - pos[..., par, :], axis=-1)
    np.testing.assert_allclose(lengths, np.broadcast_to(np.linalg.norm(OFFSETS[1:], axis=-1),
                                                        lengths.shape), atol=1e-12)
    # Local rotations are recovered from the global ones.
    loc = global_to_local(glob)
    np.testing.assert_allclose(np.abs(np.sum(loc * q, -1)), 1.0, atol=1e-12)


def test_float32_in_float32_out() -> None:
    q = R.quat_identity((4, NUM_JOINTS))
    pos = forward_kinematics(np.zeros((4, 3), np.float32), q)
    assert pos.dtype == np.float32
