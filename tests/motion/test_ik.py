from __future__ import annotations

import numpy as np
import pytest

from echoagent.motion import rotations as R
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.ik import PenetrationFix
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, NUM_JOINTS

ARMS = [JOINT_INDEX["leftUpperArm"], JOINT_INDEX["rightUpperArm"]]
HANDS = [JOINT_INDEX["leftHand"], JOINT_INDEX["rightHand"]]


def _gesture_poses(t: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Arms lowered, swung forward and bent at the elbow: many hands end up in the torso."""
    rng = np.random.default_rng(seed)
    q = R.quat_identity((t, NUM_JOINTS), np.float64)
    zero = np.zeros(t)
    for side, sg in (("left", 1.0), ("right", -1.0)):
        down = R.axis_angle_to_quat(np.stack([zero, zero, -sg * rng.uniform(0.6, 1.4, t)], -1))
        fwd = R.axis_angle_to_quat(np.stack([zero, -sg * rng.uniform(0.0, 1.5, t), zero], -1))
        q[:, JOINT_INDEX[f"{side}UpperArm"]] = R.quat_mul(fwd, down)
        q[:, JOINT_INDEX[f"{side}LowerArm"]] = R.axis_angle_to_quat(
            np.stack([zero, -sg * rng.uniform(0.5, 2.4, t), zero], -1))
    q[:, 0] = R.axis_angle_to_quat(rng.normal(size=(t, 3)) * 0.15)
    root = np.tile([0.0, HIPS_HEIGHT, 0.0], (t, 1)) + rng.normal(size=(t, 3)) * 0.1
    return root, q


def _sweep(t: int = 300) -> tuple[np.ndarray, np.ndarray]:
    """The left hand sweeps smoothly from in front of the body through the chest."""
    q = R.quat_identity((t, NUM_JOINTS), np.float64)
    a = np.linspace(0.0, 1.0, t)
    zero = np.zeros(t)
    down = R.axis_angle_to_quat(np.stack([zero, zero, np.full(t, -1.1)], -1))
    fwd = R.axis_angle_to_quat(np.stack([zero, -2.0 * a, zero], -1))
    q[:, ARMS[0]] = R.quat_mul(fwd, down)
    q[:, JOINT_INDEX["leftLowerArm"]] = R.axis_angle_to_quat(
        np.stack([zero, np.full(t, -1.8), zero], -1))
    return np.tile([0.0, HIPS_HEIGHT, 0.0], (t, 1)), q


def test_radius_from_character_width() -> None:
    fix = PenetrationFix()
    assert fix.radius == pytest.approx(0.42 * 0.34)
    assert PenetrationFix(radius=0.2).radius == 0.2
    with pytest.raises(ValueError):
        PenetrationFix(margin=0.0)


def test_hands_inside_move_out_only_upper_arms_change() -> None:
    root, q = _gesture_poses(600, seed=0)
    fix = PenetrationFix()
    rho, w = fix.normalised_radius(root, q)
    inside = (rho < 1.0) & (w >= 1.0)
    assert inside.sum() > 30  # the fixture really does put hands inside
    out = fix.apply(root, q)
    rho2, _ = fix.normalised_radius(root, out)
    assert rho2[inside].min() >= 0.99
    # Only the upper-arm joints were touched; elbows and wrists keep their angles.
    others = [j for j in range(NUM_JOINTS) if j not in ARMS]
    np.testing.assert_array_equal(out[:, others], q[:, others])
    # The swing keeps the arm's shape: shoulder-to-hand distance is unchanged.
    p0, p1 = forward_kinematics(root, q), forward_kinematics(root, out)
    for arm, hand in zip(ARMS, HANDS, strict=True):
        np.testing.assert_allclose(np.linalg.norm(p1[:, hand] - p1[:, arm], axis=-1),
                                   np.linalg.norm(p0[:, hand] - p0[:, arm], axis=-1), atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(out, axis=-1), 1.0, atol=1e-9)


def test_hands_outside_are_untouched() -> None:
    root, q = _gesture_poses(600, seed=1)
    fix = PenetrationFix()
    rho, w = fix.normalised_radius(root, q)
    far = (rho >= 1.0 + fix.margin) | (w == 0.0)
    assert far.sum() > 100
    out = fix.apply(root, q)
    for i, arm in enumerate(ARMS):
        np.testing.assert_array_equal(out[far[:, i], arm], q[far[:, i], arm])
    # The T-pose and arms hanging below the hips are left exactly as they are.
    tpose = R.quat_identity((3, NUM_JOINTS), np.float32)
    root3 = np.tile([0.0, HIPS_HEIGHT, 0.0], (3, 1))
    np.testing.assert_array_equal(fix.apply(root3, tpose), tpose)
    hang = tpose.copy()
    hang[:, ARMS[0]] = R.axis_angle_to_quat([0.0, 0.0, -np.pi / 2])
    hang[:, ARMS[1]] = R.axis_angle_to_quat([0.0, 0.0, np.pi / 2])
    np.testing.assert_array_equal(fix.apply(root3, hang), hang)
    assert fix.apply(root3, hang).dtype == np.float32


def test_no_jumps_between_frames() -> None:
    root, q = _sweep()
    fix = PenetrationFix()
    rho, _ = fix.normalised_radius(root, q)
    assert rho[:, 0].min() < 0.8 and rho[:, 0].max() > 2.0  # the sweep crosses the region
    out = fix.apply(root, q)
    rho2, _ = fix.normalised_radius(root, out)
    assert rho2[:, 0].min() >= 0.99
    p0 = forward_kinematics(root, q)[:, HANDS[0]]
    p1 = forward_kinematics(root, out)[:, HANDS[0]]
    step_in = np.linalg.norm(np.diff(p0, axis=0), axis=-1)
    step_out = np.linalg.norm(np.diff(p1, axis=0), axis=-1)
    # Continuous: the hand never moves much more per frame than the input did.
    assert step_out.max() < 2.0 * step_in.max()
    # And the upper-arm rotation changes smoothly too.
    ang = R.quat_angle(out[1:, ARMS[0]], out[:-1, ARMS[0]])
    ang_in = R.quat_angle(q[1:, ARMS[0]], q[:-1, ARMS[0]])
    assert ang.max() < 3.0 * ang_in.max()


def test_streaming_chunks_equal_whole_clip() -> None:
    root, q = _gesture_poses(64, seed=2)
    fix = PenetrationFix()
    whole = fix.apply(root, q)
    chunks = np.concatenate([fix.apply(root[i:i + 8], q[i:i + 8]) for i in range(0, 64, 8)])
    np.testing.assert_array_equal(chunks, whole)
    # Per frame, the output depends on that frame only.
    single = fix.apply(root[10:11], q[10:11])
    np.testing.assert_array_equal(single[0], whole[10])


def test_degenerate_hand_at_push_centre_is_finite() -> None:
    # Aim the straight left arm so the hand lands exactly on the spine axis (the push
    # centre when back=0), just below the hips where the region fades in.
    fix = PenetrationFix(back=0.0)
    q = R.quat_identity((1, NUM_JOINTS), np.float64)
    root = np.array([[0.0, HIPS_HEIGHT, 0.0]])
    p = forward_kinematics(root, q)[0]
    shoulder = p[ARMS[0]]
    reach = np.linalg.norm(p[HANDS[0]] - shoulder)
    drop = np.sqrt(reach**2 - shoulder[0] ** 2)
    target = np.array([0.0, shoulder[1] - drop, 0.0])
    q[0, ARMS[0]] = R.quat_between(p[HANDS[0]] - shoulder, target - shoulder)
    hand = forward_kinematics(root, q)[0, HANDS[0]]
    assert abs(hand[0]) < 1e-12 and abs(hand[2]) < 1e-12
    rho, w = fix.normalised_radius(root, q)
    assert rho[0, 0] < 1e-9 and w[0, 0] > 0
    out = fix.apply(root, q)
    assert np.all(np.isfinite(out))
    rho2, _ = fix.normalised_radius(root, out)
    assert rho2[0, 0] > rho[0, 0]  # pushed off the axis, toward the hand's own side
    assert forward_kinematics(root, out)[0, HANDS[0]][0] > 0


def test_the_fix_runs_fk_only_on_the_joints_it_reads() -> None:
    """FK stops at the last joint the fix reads (`fk_skeleton`): their positions and
    global rotations are the full skeleton's bit for bit, so the fix is unchanged."""
    from echoagent.motion.fk import forward_kinematics_with_rotations

    root, q = _gesture_poses(64, seed=3)
    fix = PenetrationFix()
    n = fix.fk_skeleton.num_joints
    assert max(*HANDS, *ARMS) < n < NUM_JOINTS  # the fingers and legs are left out
    pos, glob = forward_kinematics_with_rotations(root, q)
    sub_pos, sub_glob = fix._fk(root, q)
    np.testing.assert_array_equal(sub_pos, pos[:, :n])
    np.testing.assert_array_equal(sub_glob, glob[:, :n])
