"""Differentiable torch versions of the motion math, for model training losses.

Same conventions as ``echoagent.motion.rotations`` (quaternions (w, x, y, z), 6D = matrix
columns 0 and 1) and ``echoagent.motion.features`` (causal per-frame velocities, heading
frame). Only model and training code imports this module: it imports torch.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import torch
import torch.nn.functional as F

from echoagent.motion.features import (
    HEADING_VEL_INDEX,
    ROOT_FEATURES,
    ROOT_HEIGHT_INDEX,
)
from echoagent.motion.skeleton import NUM_JOINTS, SKELETON, Skeleton


def sixd_to_matrix(d6: torch.Tensor) -> torch.Tensor:
    """``(..., 6)`` -> ``(..., 3, 3)`` by Gram-Schmidt; columns b1, b2, b1 x b2."""
    a1, a2 = d6[..., :3], d6[..., 3:6]
    b1 = F.normalize(a1, dim=-1, eps=1e-12)
    b2 = F.normalize(a2 - (b1 * a2).sum(-1, keepdim=True) * b1, dim=-1, eps=1e-12)
    b3 = torch.cross(b1, b2, dim=-1)
    return torch.stack([b1, b2, b3], dim=-1)


def matrix_to_6d(m: torch.Tensor) -> torch.Tensor:
    """``(..., 3, 3)`` -> ``(..., 6)``: column 0 then column 1."""
    return torch.cat([m[..., :, 0], m[..., :, 1]], dim=-1)


def quat_to_matrix(q: torch.Tensor) -> torch.Tensor:
    """``(..., 4)`` (w, x, y, z), normalised first -> ``(..., 3, 3)``."""
    q = F.normalize(q, dim=-1, eps=1e-12)
    w, x, y, z = q.unbind(-1)
    m = torch.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        dim=-1,
    )
    return m.reshape(*q.shape[:-1], 3, 3)


def matrix_to_quat(m: torch.Tensor) -> torch.Tensor:
    """``(..., 3, 3)`` -> ``(..., 4)`` with ``w >= 0`` (Shepperd's pivot choice)."""
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    pivots = torch.stack(
        [1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22],
        dim=-1,
    )
    cand = torch.stack(
        [
            torch.stack([pivots[..., 0], m21 - m12, m02 - m20, m10 - m01], dim=-1),
            torch.stack([m21 - m12, pivots[..., 1], m01 + m10, m02 + m20], dim=-1),
            torch.stack([m02 - m20, m01 + m10, pivots[..., 2], m12 + m21], dim=-1),
            torch.stack([m10 - m01, m02 + m20, m12 + m21, pivots[..., 3]], dim=-1),
        ],
        dim=-2,
    )  # (..., 4, 4): row k is 4 q_k (w, x, y, z)
    best = pivots.argmax(dim=-1)
    idx = best[..., None, None].expand(*best.shape, 1, 4)
    q = F.normalize(torch.gather(cand, -2, idx).squeeze(-2), dim=-1)
    return torch.where(q[..., :1] < 0, -q, q)


def quat_mul(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Hamilton product (apply ``b`` first, then ``a``)."""
    aw, ax, ay, az = a.unbind(-1)
    bw, bx, by, bz = b.unbind(-1)
    return torch.stack(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ],
        dim=-1,
    )


@lru_cache(maxsize=16)
def _levels(parents: tuple[int, ...]) -> tuple[tuple[tuple[int, ...], tuple[int, ...]], ...]:
    depth = [0] * len(parents)
    for j, p in enumerate(parents):
        if p >= 0:
            depth[j] = depth[p] + 1
    out = []
    for d in range(1, max(depth, default=0) + 1):
        js = tuple(j for j in range(len(parents)) if depth[j] == d)
        out.append((js, tuple(parents[j] for j in js)))
    return tuple(out)


def fk_matrices(
    root_pos: torch.Tensor, local_mats: torch.Tensor, skeleton: Skeleton = SKELETON
) -> tuple[torch.Tensor, torch.Tensor]:
    """Differentiable FK: root ``(..., 3)``, local matrices ``(..., J, 3, 3)`` ->
    ``(positions (..., J, 3), global matrices (..., J, 3, 3))``.

    Joints of one tree depth are computed together; results are kept in lists (no in-place
    writes), so autograd sees a plain graph.
    """
    j_count = skeleton.num_joints
    if local_mats.shape[-3] != j_count:
        raise ValueError(f"expected {j_count} joints, got {local_mats.shape[-3]}")
    offsets = torch.as_tensor(np.asarray(skeleton.offsets), dtype=local_mats.dtype,
                              device=local_mats.device)
    glob: list[torch.Tensor | None] = [None] * j_count
    pos: list[torch.Tensor | None] = [None] * j_count
    glob[0] = local_mats[..., 0, :, :]
    pos[0] = root_pos.expand(*local_mats.shape[:-3], 3)
    for js, ps in _levels(tuple(skeleton.parents)):
        gp = torch.stack([glob[p] for p in ps], dim=-3)  # type: ignore[misc]  # (..., n, 3, 3)
        pp = torch.stack([pos[p] for p in ps], dim=-2)  # type: ignore[misc]  # (..., n, 3)
        g = gp @ local_mats[..., list(js), :, :]
        x = pp + (gp @ offsets[list(js)].unsqueeze(-1)).squeeze(-1)
        for i, j in enumerate(js):
            glob[j] = g[..., i, :, :]
            pos[j] = x[..., i, :]
    return torch.stack(pos, dim=-2), torch.stack(glob, dim=-3)  # type: ignore[arg-type]


def forward_kinematics(
    root_pos: torch.Tensor, local_mats: torch.Tensor, skeleton: Skeleton = SKELETON
) -> torch.Tensor:
    """Joint positions ``(..., J, 3)`` from root ``(..., 3)`` and local matrices."""
    return fk_matrices(root_pos, local_mats, skeleton)[0]


def _yaw_matrix(angle: torch.Tensor) -> torch.Tensor:
    c, s = torch.cos(angle), torch.sin(angle)
    zero, one = torch.zeros_like(angle), torch.ones_like(angle)
    m = torch.stack([c, zero, s, zero, one, zero, -s, zero, c], dim=-1)
    return m.reshape(*angle.shape, 3, 3)


def features_to_root_and_matrices(
    features: torch.Tensor,
    start_position: tuple[float, float] | torch.Tensor = (0.0, 0.0),
    start_heading: float | torch.Tensor = 0.0,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Features ``(..., T, D)`` -> ``(root_pos (..., T, 3), local matrices (..., T, J, 3, 3))``.

    Integrates the root trajectory along T exactly like ``features.features_to_poses``;
    ``start_position`` ``(..., 2)`` and ``start_heading`` ``(...)`` may be tensors
    broadcasting over the batch dimensions.
    """
    f = features
    sp = torch.as_tensor(start_position, dtype=f.dtype, device=f.device)
    sh = torch.as_tensor(start_heading, dtype=f.dtype, device=f.device)
    heading = sh.unsqueeze(-1) + torch.cumsum(f[..., HEADING_VEL_INDEX], dim=-1)  # (..., T)
    c, s = torch.cos(heading), torch.sin(heading)
    lx, lz = f[..., 0], f[..., 1]
    x = sp[..., 0:1] + torch.cumsum(c * lx + s * lz, dim=-1)
    z = sp[..., 1:2] + torch.cumsum(-s * lx + c * lz, dim=-1)
    root = torch.stack([x, f[..., ROOT_HEIGHT_INDEX], z], dim=-1)
    mats = sixd_to_matrix(f[..., ROOT_FEATURES:].reshape(*f.shape[:-1], NUM_JOINTS, 6))
    hips = _yaw_matrix(heading) @ mats[..., 0, :, :]
    mats = torch.cat([hips.unsqueeze(-3), mats[..., 1:, :, :]], dim=-3)
    return root, mats


def features_to_positions(
    features: torch.Tensor,
    start_position: tuple[float, float] | torch.Tensor = (0.0, 0.0),
    start_heading: float | torch.Tensor = 0.0,
    skeleton: Skeleton = SKELETON,
) -> torch.Tensor:
    """World joint positions ``(..., T, J, 3)`` of features ``(..., T, D)``."""
    root, mats = features_to_root_and_matrices(features, start_position, start_heading)
    return forward_kinematics(root, mats, skeleton)


__all__ = [
    "features_to_positions",
    "features_to_root_and_matrices",
    "fk_matrices",
    "forward_kinematics",
    "matrix_to_6d",
    "matrix_to_quat",
    "quat_mul",
    "quat_to_matrix",
    "sixd_to_matrix",
]
