from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from echoagent.motion import rotations as R  # noqa: E402
from echoagent.motion import torch_ops as T  # noqa: E402
from echoagent.motion.features import (  # noqa: E402
    clip_start_state,
    clip_to_features,
    features_to_poses,
)
from echoagent.motion.fk import fk_matrices, forward_kinematics  # noqa: E402
from echoagent.motion.skeleton import NUM_JOINTS  # noqa: E402
from echoagent.motion.testing import random_walk_clip  # noqa: E402

torch.set_num_threads(1)


def test_conversions_agree_with_numpy() -> None:
    rng = np.random.default_rng(0)
    q = R.quat_normalize(rng.normal(size=(64, 4)))
    m = R.quat_to_matrix(q)
    tq = torch.from_numpy(q)
    np.testing.assert_allclose(T.quat_to_matrix(tq).numpy(), m, atol=1e-12)
    np.testing.assert_allclose(T.matrix_to_quat(torch.from_numpy(m)).numpy(), R.matrix_to_quat(m),
                               atol=1e-12)
    d6 = rng.normal(size=(64, 6))
    np.testing.assert_allclose(T.sixd_to_matrix(torch.from_numpy(d6)).numpy(),
                               R.sixd_to_matrix(d6), atol=1e-12)
    np.testing.assert_allclose(T.matrix_to_6d(torch.from_numpy(m)).numpy(), R.matrix_to_6d(m))
    q2 = R.quat_normalize(rng.normal(size=(64, 4)))
    np.testing.assert_allclose(T.quat_mul(tq, torch.from_numpy(q2)).numpy(), R.quat_mul(q, q2),
                               atol=1e-12)


def test_fk_agrees_with_numpy() -> None:
    rng = np.random.default_rng(1)
    q = R.quat_normalize(rng.normal(size=(3, 5, NUM_JOINTS, 4)))
    root = rng.normal(size=(3, 5, 3))
    mats = R.quat_to_matrix(q)
    pos_np, glob_np = fk_matrices(root, mats)
    pos_t, glob_t = T.fk_matrices(torch.from_numpy(root), torch.from_numpy(mats))
    np.testing.assert_allclose(pos_t.numpy(), pos_np, atol=1e-12)
    np.testing.assert_allclose(glob_t.numpy(), glob_np, atol=1e-12)


def test_features_to_positions_agrees_with_numpy_and_batches() -> None:
    clips = [random_walk_clip(120, seed=s) for s in (2, 3)]
    feats = np.stack([clip_to_features(c) for c in clips]).astype(np.float64)  # (2, T, D)
    starts = [clip_start_state(c) for c in clips]
    sp = torch.tensor([s[0] for s in starts], dtype=torch.float64)  # (2, 2)
    sh = torch.tensor([s[1] for s in starts], dtype=torch.float64)  # (2,)
    pos_t = T.features_to_positions(torch.from_numpy(feats), sp, sh)
    assert pos_t.shape == (2, 120, NUM_JOINTS, 3)
    for b, (start, heading0) in enumerate(starts):
        root, rot = features_to_poses(feats[b], start, heading0)
        np.testing.assert_allclose(pos_t[b].numpy(), forward_kinematics(root, rot), atol=1e-9)
        # And close to the original clip (float32 features).
        np.testing.assert_allclose(
            pos_t[b].numpy(), forward_kinematics(clips[b].root_pos, clips[b].rotations),
            atol=1e-4)


def test_gradients_flow_and_are_finite() -> None:
    clip = random_walk_clip(16, seed=4)
    f = torch.tensor(clip_to_features(clip), dtype=torch.float32, requires_grad=True)
    pos = T.features_to_positions(f)
    vel = pos[1:] - pos[:-1]
    loss = pos.square().mean() + vel.square().mean()
    loss.backward(retain_graph=True)
    assert f.grad is not None
    assert torch.isfinite(f.grad).all()
    assert f.grad.abs().sum() > 0
    # Frame 3's positions depend on features of frames <= 3 only (causal integration).
    g = torch.autograd.grad(pos[3].sum(), f)[0]
    assert torch.all(g[4:] == 0)
    assert g[3, 0].abs() > 0 or g[3, 1].abs() > 0


def test_gradcheck_small() -> None:
    rng = np.random.default_rng(5)
    d6 = torch.tensor(rng.normal(size=(2, 6)), dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(T.sixd_to_matrix, (d6,))
    q = torch.tensor(rng.normal(size=(2, 4)), dtype=torch.float64, requires_grad=True)
    assert torch.autograd.gradcheck(lambda x: T.matrix_to_quat(T.quat_to_matrix(x)), (q,))
