"""Forward kinematics in numpy, vectorised over frames (and any leading dimensions).

``root_pos`` is the world position of the root joint (hips) itself: the root's rest
offset is not added (it is zero on the echoagent skeleton). Every other joint sits at
``parent_pos + parent_global_rot @ offset``, and its global rotation is
``parent_global_rot @ local_rot``. Joints of the same depth in the tree are processed
together, so the Python loop runs once per tree level, not once per joint.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import numpy.typing as npt

from echoagent.motion.rotations import quat_conj, quat_mul, quat_rotate
from echoagent.motion.skeleton import SKELETON, Skeleton

Array = npt.NDArray[np.floating]


@lru_cache(maxsize=16)
def _levels(parents: tuple[int, ...]) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    """(joint indices, their parent indices) per tree depth, root level excluded."""
    depth = [0] * len(parents)
    for j, p in enumerate(parents):
        if p >= 0:
            depth[j] = depth[p] + 1
    out = []
    for d in range(1, max(depth, default=0) + 1):
        js = np.array([j for j in range(len(parents)) if depth[j] == d], dtype=np.intp)
        out.append((js, np.array([parents[j] for j in js], dtype=np.intp)))
    return tuple(out)


def _check(root_pos: Array, skeleton: Skeleton, j: int) -> None:
    if j != skeleton.num_joints:
        raise ValueError(f"rotations have {j} joints, skeleton has {skeleton.num_joints}")
    if root_pos.shape[-1] != 3:
        raise ValueError(f"root_pos must end in 3, got {root_pos.shape}")


def fk_matrices(
    root_pos: npt.ArrayLike, local_mats: npt.ArrayLike, skeleton: Skeleton = SKELETON
) -> tuple[Array, Array]:
    """FK from local rotation matrices ``(..., J, 3, 3)``.

    Returns ``(positions (..., J, 3), global_mats (..., J, 3, 3))``.
    """
    mats = np.asarray(local_mats)
    if mats.dtype not in (np.float32, np.float64):
        mats = mats.astype(np.float64)
    root = np.asarray(root_pos, dtype=mats.dtype)
    lead = mats.shape[:-3]
    _check(root, skeleton, mats.shape[-3])
    root = np.broadcast_to(root, (*lead, 3))
    offsets = np.asarray(skeleton.offsets, dtype=mats.dtype)
    glob = np.empty_like(mats)
    pos = np.empty((*lead, skeleton.num_joints, 3), dtype=mats.dtype)
    glob[..., 0, :, :] = mats[..., 0, :, :]
    pos[..., 0, :] = root
    for js, ps in _levels(tuple(skeleton.parents)):
        gp = glob[..., ps, :, :]
        glob[..., js, :, :] = gp @ mats[..., js, :, :]
        pos[..., js, :] = pos[..., ps, :] + np.einsum("...ij,...j->...i", gp, offsets[js])
    return pos, glob


def _fk_quat(
    root_pos: npt.ArrayLike, rotations: npt.ArrayLike, skeleton: Skeleton
) -> tuple[Array, Array]:
    """FK on quaternions: cheaper than matrices in numpy (no 3x3 matmul loops)."""
    q = np.asarray(rotations)
    if q.dtype not in (np.float32, np.float64):
        q = q.astype(np.float64)
    root = np.asarray(root_pos, dtype=q.dtype)
    lead = q.shape[:-2]
    _check(root, skeleton, q.shape[-2])
    offsets = np.asarray(skeleton.offsets, dtype=q.dtype)
    glob = np.empty_like(q)
    pos = np.empty((*lead, skeleton.num_joints, 3), dtype=q.dtype)
    glob[..., 0, :] = q[..., 0, :]
    pos[..., 0, :] = np.broadcast_to(root, (*lead, 3))
    for js, ps in _levels(tuple(skeleton.parents)):
        gp = glob[..., ps, :]
        glob[..., js, :] = quat_mul(gp, q[..., js, :])
        pos[..., js, :] = pos[..., ps, :] + quat_rotate(gp, offsets[js])
    return pos, glob


def forward_kinematics(
    root_pos: npt.ArrayLike, rotations: npt.ArrayLike, skeleton: Skeleton = SKELETON
) -> Array:
    """World joint positions ``(..., J, 3)`` from root positions ``(..., 3)`` and local
    unit quaternions ``(..., J, 4)`` (w, x, y, z)."""
    return _fk_quat(root_pos, rotations, skeleton)[0]


def forward_kinematics_with_rotations(
    root_pos: npt.ArrayLike, rotations: npt.ArrayLike, skeleton: Skeleton = SKELETON
) -> tuple[Array, Array]:
    """``(positions (..., J, 3), global quaternions (..., J, 4))``.

    Global quaternions are plain products of the inputs (no sign canonicalisation), so
    they stay continuous in time when the inputs are.
    """
    return _fk_quat(root_pos, rotations, skeleton)


def global_rotations(rotations: npt.ArrayLike, skeleton: Skeleton = SKELETON) -> Array:
    """Global quaternions ``(..., J, 4)`` from local ones (the rotation half of FK)."""
    q = np.asarray(rotations)
    if q.dtype not in (np.float32, np.float64):
        q = q.astype(np.float64)
    glob = np.empty_like(q)
    glob[..., 0, :] = q[..., 0, :]
    for js, ps in _levels(tuple(skeleton.parents)):
        glob[..., js, :] = quat_mul(glob[..., ps, :], q[..., js, :])
    return glob


def global_to_local(global_rot: npt.ArrayLike, skeleton: Skeleton = SKELETON) -> Array:
    """Local quaternions from global ones (inverse of the rotation half of FK)."""
    g = np.asarray(global_rot)
    parents = np.array(skeleton.parents)
    local = g.copy()
    nonroot = parents >= 0
    local[..., nonroot, :] = quat_mul(quat_conj(g[..., parents[nonroot], :]), g[..., nonroot, :])
    return local


def rest_positions(skeleton: Skeleton = SKELETON, root: npt.ArrayLike = (0.0, 0.0, 0.0)) -> Array:
    """Joint positions of the rest (T-)pose with the root at ``root``."""
    ident = np.zeros((skeleton.num_joints, 4))
    ident[:, 0] = 1.0
    return forward_kinematics(np.asarray(root, dtype=np.float64), ident, skeleton)


__all__ = [
    "fk_matrices",
    "forward_kinematics",
    "forward_kinematics_with_rotations",
    "global_rotations",
    "global_to_local",
    "rest_positions",
]
