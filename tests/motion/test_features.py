from __future__ import annotations

import numpy as np

from echoagent.motion import rotations as R
from echoagent.motion.clip import MotionClip
from echoagent.motion.features import (
    FEATURE_DIM,
    HEADING_VEL_INDEX,
    PART_FEATURE_INDICES,
    ROOT_HEIGHT_INDEX,
    FeatureIntegrator,
    clip_start_state,
    clip_to_features,
    features_to_clip,
    features_to_poses,
    heading_angle,
    joint_feature_columns,
    poses_to_features,
)
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.skeleton import JOINT_INDEX, NUM_JOINTS, PARTS
from echoagent.motion.testing import random_walk_clip


def _same_rot(a: np.ndarray, b: np.ndarray, atol: float) -> None:
    np.testing.assert_allclose(np.abs(np.sum(a * b, axis=-1)), 1.0, atol=atol)


def test_dim_and_part_indices() -> None:
    assert FEATURE_DIM == 316
    allcols = np.concatenate(list(PART_FEATURE_INDICES.values()))
    assert sorted(allcols.tolist()) == list(range(FEATURE_DIM))
    lower = set(PART_FEATURE_INDICES["lower"].tolist())
    assert {0, 1, 2, 3} <= lower
    assert set(joint_feature_columns(JOINT_INDEX["hips"]).tolist()) <= lower
    assert set(joint_feature_columns(JOINT_INDEX["leftHand"]).tolist()) <= set(
        PART_FEATURE_INDICES["upper"].tolist())
    assert len(PART_FEATURE_INDICES["hands"]) == 6 * len(PARTS["hands"])


def test_known_features_walking_forward_and_turning() -> None:
    t = 5
    root = np.zeros((t, 3))
    root[:, 1] = 0.9
    heading = np.array([0.0, 0.0, np.pi / 2, np.pi / 2, np.pi / 2])
    root[:, 2] = [0.0, 0.1, 0.1, 0.1, 0.1]  # steps +Z while facing +Z
    root[:, 0] = [0.0, 0.0, 0.0, 0.2, 0.4]  # then steps +X while facing +X
    rot = np.tile(np.array([1.0, 0, 0, 0]), (t, NUM_JOINTS, 1))
    rot[:, 0] = R.axis_angle_to_quat(heading[:, None] * np.array([0.0, 1.0, 0.0]))
    np.testing.assert_allclose(heading_angle(rot[:, 0]), heading, atol=1e-12)
    f = poses_to_features(root, rot)
    np.testing.assert_allclose(f[0, :3], 0.0)  # frame 0: no velocity
    np.testing.assert_allclose(f[1, :2], [0.0, 0.1], atol=1e-12)  # forward in heading frame
    np.testing.assert_allclose(f[2, HEADING_VEL_INDEX], np.pi / 2, atol=1e-12)
    np.testing.assert_allclose(f[3, :2], [0.0, 0.2], atol=1e-12)  # forward again (now +X)
    np.testing.assert_allclose(f[:, ROOT_HEIGHT_INDEX], 0.9)
    # The hips 6D is heading-free: a pure yaw gives the identity's 6D.
    ident6 = np.array([1.0, 0, 0, 0, 1.0, 0])
    np.testing.assert_allclose(f[:, 4:10], np.tile(ident6, (t, 1)), atol=1e-12)


def test_round_trip_long_clip() -> None:
    clip = random_walk_clip(3000, seed=1)
    # The clip turns through several full circles (exercises heading wrap-around).
    h = heading_angle(clip.rotations[:, 0])
    assert np.abs(np.diff(np.unwrap(h))).sum() > 4 * np.pi
    feats = clip_to_features(clip)
    assert feats.shape == (3000, FEATURE_DIM) and feats.dtype == np.float32
    start, heading0 = clip_start_state(clip)
    out = features_to_clip(feats, start, heading0, fps=clip.fps)
    assert out.fps == clip.fps and out.num_frames == 3000
    np.testing.assert_allclose(out.root_pos, clip.root_pos, atol=2e-5)
    _same_rot(out.rotations, clip.rotations, atol=1e-5)
    p0 = forward_kinematics(clip.root_pos, clip.rotations)
    p1 = forward_kinematics(out.root_pos, out.rotations)
    np.testing.assert_allclose(p1, p0, atol=3e-5)
    # In float64 the round trip is exact to ~1e-12 even after 3000 integrated frames.
    f64 = poses_to_features(clip.root_pos, clip.rotations)
    root64, rot64 = features_to_poses(f64, start, heading0)
    np.testing.assert_allclose(root64, clip.root_pos.astype(np.float64), atol=1e-9)
    _same_rot(rot64, clip.rotations.astype(np.float64), atol=1e-7)


def test_features_are_causal() -> None:
    clip = random_walk_clip(60, seed=2)
    f = clip_to_features(clip)
    root = clip.root_pos.copy()
    rot = clip.rotations.copy()
    root[40:] += 1.0
    rot[40:] = R.quat_identity((20, NUM_JOINTS))
    g = clip_to_features(MotionClip(root, rot, clip.fps))
    np.testing.assert_array_equal(f[:40], g[:40])  # the future never changes the past
    assert not np.allclose(f[40], g[40])


def test_streaming_integrator_equals_offline_and_rolls_back() -> None:
    clip = random_walk_clip(200, seed=3)
    feats = clip_to_features(clip)
    start, heading0 = clip_start_state(clip)
    offline = features_to_clip(feats, start, heading0)
    integ = FeatureIntegrator(start, heading0)
    roots, rots = [], []
    for i in range(0, 200, 8):
        r, q = integ.push(feats[i:i + 8])
        roots.append(r)
        rots.append(q)
    np.testing.assert_allclose(np.concatenate(roots), offline.root_pos, atol=1e-5)
    _same_rot(np.concatenate(rots), offline.rotations, atol=1e-6)
    assert integ.state().frames == 200
    # Rollback: snapshot, push something else, restore, and the continuation is identical.
    integ = FeatureIntegrator(start, heading0)
    integ.push(feats[:100])
    snap = integ.state()
    fork = integ.copy()
    integ.push(np.zeros((16, FEATURE_DIM), np.float32) + feats[100])
    integ.set_state(snap)
    a, _ = integ.push(feats[100:108])
    b, _ = fork.push(feats[100:108])
    np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(a, offline.root_pos[100:108], atol=1e-5)
    # One frame at a time works too.
    one = FeatureIntegrator(start, heading0)
    r0, _ = one.push(feats[0])
    assert r0.shape == (1, 3)
