"""Vectorised quaternion helpers (w, x, y, z) for building corpus motion fast.

The corpus assembles ~50 joint rotations per frame from elementary axis rotations; these
few numpy kernels do that over whole clips at once. General-purpose rotation code lives in
`echoagent.motion.rotations`; these match its conventions (scalar-first, Hamilton product).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

F64 = npt.NDArray[np.float64]


def _axis(angle: F64 | float, k: int) -> F64:
    a = np.asarray(angle, dtype=np.float64) * 0.5
    q = np.zeros(a.shape + (4,))
    q[..., 0] = np.cos(a)
    q[..., k] = np.sin(a)
    return q


def rx(angle: F64 | float) -> F64:
    return _axis(angle, 1)


def ry(angle: F64 | float) -> F64:
    return _axis(angle, 2)


def rz(angle: F64 | float) -> F64:
    return _axis(angle, 3)


def mul(a: F64, b: F64) -> F64:
    """Hamilton product a * b (apply b first, then a)."""
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ], -1)


def inv(q: F64) -> F64:
    out = q.copy()
    out[..., 1:] = -out[..., 1:]
    return out


def rotate(q: F64, v: F64) -> F64:
    """Rotate vectors v (..., 3) by unit quaternions q (..., 4)."""
    w = q[..., :1]
    u = q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def normalize(q: F64) -> F64:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def from_to(a: F64, b: F64) -> F64:
    """The shortest rotation taking direction a to direction b (not for opposite vectors)."""
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    w = 1.0 + np.sum(a * b, axis=-1, keepdims=True)
    q = np.concatenate([w, np.cross(a, b)], -1)
    return normalize(q)
