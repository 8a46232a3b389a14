"""Batched rotation conversions in numpy (quaternion, matrix, 6D, axis-angle, Euler).

Conventions (the same everywhere in echoagent):

* Quaternions are scalar-first ``(w, x, y, z)``, Hamilton product, and act on column
  vectors: ``quat_rotate(q, v) == quat_to_matrix(q) @ v``. ``quat_mul(a, b)`` is the
  rotation "first ``b``, then ``a``" (matrix ``A @ B``), so a child's global rotation is
  ``quat_mul(parent_global, child_local)``.
* Double cover: ``q`` and ``-q`` are the same rotation. Functions that *produce* a
  quaternion from another representation return the canonical one with ``w >= 0``;
  ``quat_slerp`` takes the shortest arc; ``quat_to_axis_angle`` returns angles in
  ``[0, pi]``; ``quat_make_continuous`` flips signs along time so neighbours agree.
* 6D (Zhou et al. 2019): the first two **columns** of the rotation matrix, laid out
  ``[R00, R10, R20, R01, R11, R21]`` (column 0 then column 1). ``sixd_to_matrix``
  re-orthonormalises with Gram-Schmidt, so any non-degenerate 6-vector maps to a rotation.
* Axis-angle is a rotation vector: unit axis times the angle in radians.
* Euler angles are **intrinsic**, in radians, in the order of the ``order`` string, the
  way BVH channels are read: ``order="ZXY"`` with ``angles=(a, b, c)`` is
  ``R = Rz(a) @ Rx(b) @ Ry(c)`` (rotate about Z, then about the *new* X, then the new Y).
  That equals the extrinsic sequence Y, X, Z about the fixed axes. All six Tait-Bryan
  orders are supported.

Every function is batched over leading dimensions and keeps a float32/float64 input's
dtype (other inputs become float64).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

Array = npt.NDArray[np.floating]
ArrayLike = npt.ArrayLike

EULER_ORDERS: tuple[str, ...] = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
_AXIS = {"X": 0, "Y": 1, "Z": 2}


def _f(x: ArrayLike) -> Array:
    """As a float array, keeping float32/float64 (ints and others become float64)."""
    a = np.asarray(x)
    if a.dtype == np.float32 or a.dtype == np.float64:
        return a
    return a.astype(np.float64)


def _common(*xs: ArrayLike) -> tuple[Array, ...]:
    arrs = [_f(x) for x in xs]
    dtype = np.result_type(*arrs)
    return tuple(a.astype(dtype, copy=False) for a in arrs)


def _cross(a: Array, b: Array) -> Array:
    """Cross product on the last axis (np.cross is several times slower on small axes)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def _norm(a: Array) -> Array:
    """Euclidean norm over the last axis, keepdims."""
    out: Array = np.sqrt(np.sum(a * a, axis=-1, keepdims=True))
    return out


# --------------------------------------------------------------------------- quaternions


def quat_identity(shape: int | Sequence[int] = (), dtype: npt.DTypeLike = np.float32) -> Array:
    """Identity quaternions of shape ``shape + (4,)``."""
    shp = (shape,) if isinstance(shape, int) else tuple(shape)
    q = np.zeros((*shp, 4), dtype=dtype)
    q[..., 0] = 1.0
    return q


def quat_normalize(q: ArrayLike, eps: float = 1e-12) -> Array:
    """Unit quaternions (a zero quaternion becomes the identity, not NaN)."""
    q = _f(q)
    n = _norm(q)
    out = q / np.maximum(n, eps)
    bad = n[..., 0] < eps
    if np.any(bad):
        out = out.copy()
        out[bad] = np.array([1.0, 0.0, 0.0, 0.0], dtype=out.dtype)
    return out


def quat_canonical(q: ArrayLike) -> Array:
    """The representative with ``w >= 0`` of each rotation."""
    q = _f(q)
    return np.where(q[..., :1] < 0, -q, q)


def quat_conj(q: ArrayLike) -> Array:
    """Conjugate ``(w, -x, -y, -z)``: the inverse of a unit quaternion."""
    q = _f(q)
    return np.concatenate([q[..., :1], -q[..., 1:]], axis=-1)


def quat_inv(q: ArrayLike) -> Array:
    """Inverse of a (not necessarily unit) quaternion."""
    q = _f(q)
    out: Array = quat_conj(q) / np.sum(q * q, axis=-1, keepdims=True)
    return out


# The Hamilton product's terms: component i sums a[_QA[i, k]] * b[_QB[i, k]] * _QS[i, k]
# over k, in this order (w = aw bw - ax bx - ay by - az bz, ...).
_QA = np.array([[0, 1, 2, 3]] * 4)
_QB = np.array([[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]])
_QS = np.array([[1, -1, -1, -1], [1, 1, 1, -1], [1, -1, 1, 1], [1, 1, -1, 1]], dtype=np.int8)


def quat_mul(a: ArrayLike, b: ArrayLike) -> Array:
    """Hamilton product ``a * b`` (apply ``b`` first, then ``a``); broadcasts.

    As signed terms of the outer product summed left to right: the same roundings as
    writing out the 16 products (bit for bit, tested) in 4 numpy calls instead of 30,
    which is what FK on a few frames costs."""
    a, b = _common(a, b)
    outer = a[..., :, None] * b[..., None, :]
    # initial -0.0, not 0: -0.0 + t is t exactly, the sign of a zero t included
    out: Array = np.sum(outer[..., _QA, _QB] * _QS.astype(outer.dtype), axis=-1, initial=-0.0)
    return out


def quat_rotate(q: ArrayLike, v: ArrayLike) -> Array:
    """Rotate vectors ``v (..., 3)`` by unit quaternions ``q (..., 4)``; broadcasts."""
    q, v = _common(q, v)
    w = q[..., :1]
    u = q[..., 1:]
    # v' = v + 2w (u x v) + 2 u x (u x v): no matrix, no full quaternion product.
    t = 2.0 * _cross(u, v)
    return v + w * t + _cross(u, t)


def quat_dot(a: ArrayLike, b: ArrayLike) -> Array:
    a, b = _common(a, b)
    out: Array = np.sum(a * b, axis=-1)
    return out


def quat_angle(a: ArrayLike, b: ArrayLike | None = None) -> Array:
    """Rotation angle of ``a`` (or of the rotation between ``a`` and ``b``), in [0, pi]."""
    a = quat_normalize(a)
    d = np.abs(a[..., 0]) if b is None else np.abs(quat_dot(a, quat_normalize(b)))
    out: Array = 2.0 * np.arccos(np.clip(d, 0.0, 1.0))
    return out


def quat_make_continuous(q: ArrayLike, axis: int = 0) -> Array:
    """Flip signs along ``axis`` (time) so consecutive quaternions have a positive dot.

    Needed before linear blending or finite differences of quaternion sequences.
    """
    q = np.moveaxis(_f(q), axis, 0).copy()
    if q.shape[0] > 1:
        d = np.sum(q[1:] * q[:-1], axis=-1)
        flips = np.cumprod(np.where(d < 0, -1.0, 1.0), axis=0).astype(q.dtype)
        q[1:] *= flips[..., None]
    return np.moveaxis(q, 0, axis)


def quat_slerp(q0: ArrayLike, q1: ArrayLike, t: ArrayLike) -> Array:
    """Spherical interpolation along the shortest arc; ``t`` broadcasts with ``q[..., 0]``.

    ``t=0`` gives ``q0`` and ``t=1`` gives ``q1`` (or ``-q1``: the same rotation). Nearly
    equal inputs fall back to normalised lerp, which is exact in the limit.
    """
    q0, q1 = _common(q0, q1)
    t = np.asarray(t, dtype=q0.dtype)
    d = np.sum(q0 * q1, axis=-1)
    q1 = np.where((d < 0)[..., None], -q1, q1)
    d = np.abs(d)
    t = t[..., None]
    theta = np.arccos(np.clip(d, -1.0, 1.0))[..., None]
    s = np.sin(theta)
    small = s < 1e-6
    safe_s = np.where(small, 1.0, s)
    w0 = np.where(small, 1.0 - t, np.sin((1.0 - t) * theta) / safe_s)
    w1 = np.where(small, t, np.sin(t * theta) / safe_s)
    return quat_normalize(w0 * q0 + w1 * q1)


def quat_between(u: ArrayLike, v: ArrayLike, eps: float = 1e-9) -> Array:
    """The shortest rotation taking direction ``u`` to direction ``v`` (both (..., 3)).

    Antiparallel inputs rotate by pi about an axis perpendicular to ``u``.
    """
    u, v = _common(u, v)
    u = u / np.maximum(_norm(u), eps)
    v = v / np.maximum(_norm(v), eps)
    w = 1.0 + np.sum(u * v, axis=-1, keepdims=True)
    xyz = _cross(u, v)
    # Antiparallel: pick any axis perpendicular to u.
    anti = w[..., 0] < eps
    if np.any(anti):
        alt = _cross(u, np.array([1.0, 0.0, 0.0], dtype=u.dtype))
        weak = _norm(alt) < 1e-6
        alt = np.where(weak, _cross(u, np.array([0.0, 1.0, 0.0], dtype=u.dtype)), alt)
        xyz = np.where(anti[..., None], alt, xyz)
        w = np.where(anti[..., None], 0.0, w)
    return quat_normalize(np.concatenate([w, xyz], axis=-1))


# --------------------------------------------------------------------------- matrices


def quat_to_matrix(q: ArrayLike) -> Array:
    """Rotation matrices ``(..., 3, 3)`` of quaternions (any norm; zero gives identity)."""
    q = _f(q)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    n2 = w * w + x * x + y * y + z * z
    # 2 / |q|^2 folds the normalisation into the products (no sqrt, no extra pass).
    s = np.where(n2 > 0, 2.0 / np.where(n2 > 0, n2, 1.0), 0.0).astype(q.dtype, copy=False)
    xs, ys, zs = x * s, y * s, z * s
    xx, yy, zz = x * xs, y * ys, z * zs
    xy, xz, yz = x * ys, x * zs, y * zs
    wx, wy, wz = w * xs, w * ys, w * zs
    m = np.empty((*q.shape[:-1], 3, 3), dtype=q.dtype)
    m[..., 0, 0] = 1 - (yy + zz)
    m[..., 0, 1] = xy - wz
    m[..., 0, 2] = xz + wy
    m[..., 1, 0] = xy + wz
    m[..., 1, 1] = 1 - (xx + zz)
    m[..., 1, 2] = yz - wx
    m[..., 2, 0] = xz - wy
    m[..., 2, 1] = yz + wx
    m[..., 2, 2] = 1 - (xx + yy)
    return m


def matrix_to_quat(m: ArrayLike) -> Array:
    """Quaternions (``w >= 0``) of rotation matrices ``(..., 3, 3)``.

    Shepperd's method: of the four algebraically equal formulas, use the one whose pivot
    (4w^2, 4x^2, 4y^2 or 4z^2) is largest, which keeps it accurate near 180 degrees.
    """
    m = _f(m)
    lead = m.shape[:-2]
    flat = m.reshape(-1, 9)
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = flat.T
    pivots = np.stack(
        [1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22],
        axis=-1,
    )
    best = np.argmax(pivots, axis=-1)
    q = np.empty((flat.shape[0], 4), dtype=m.dtype)
    # Each case fills 4 q_k * (w, x, y, z) for its pivot component k, on its rows only.
    rows = (
        (pivots[:, 0], m21 - m12, m02 - m20, m10 - m01),
        (m21 - m12, pivots[:, 1], m01 + m10, m02 + m20),
        (m02 - m20, m01 + m10, pivots[:, 2], m12 + m21),
        (m10 - m01, m02 + m20, m12 + m21, pivots[:, 3]),
    )
    for k, comps in enumerate(rows):
        idx = np.nonzero(best == k)[0]
        if idx.size:
            q[idx] = np.stack([c[idx] for c in comps], axis=-1)
    q /= _norm(q)
    q *= np.where(q[:, :1] < 0, -1.0, 1.0).astype(q.dtype)
    return q.reshape(*lead, 4)


def matrix_to_6d(m: ArrayLike) -> Array:
    """6D rotation features ``(..., 6)``: column 0 then column 1 of the matrix."""
    m = _f(m)
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def sixd_to_matrix(d6: ArrayLike, eps: float = 1e-12) -> Array:
    """Rotation matrices from 6D features by Gram-Schmidt (columns b1, b2, b1 x b2)."""
    d6 = _f(d6)
    a1, a2 = d6[..., :3], d6[..., 3:6]
    b1 = a1 / np.maximum(_norm(a1), eps)
    a2 = a2 - np.sum(b1 * a2, axis=-1, keepdims=True) * b1
    b2 = a2 / np.maximum(_norm(a2), eps)
    b3 = _cross(b1, b2)
    return np.stack([b1, b2, b3], axis=-1)


def quat_to_6d(q: ArrayLike) -> Array:
    return matrix_to_6d(quat_to_matrix(q))


def sixd_to_quat(d6: ArrayLike) -> Array:
    return matrix_to_quat(sixd_to_matrix(d6))


# --------------------------------------------------------------------------- axis-angle


def axis_angle_to_quat(rotvec: ArrayLike) -> Array:
    """Quaternions of rotation vectors ``(..., 3)`` (axis * angle, radians)."""
    r = _f(rotvec)
    angle = _norm(r)
    half = 0.5 * angle
    # sin(half) / angle == 0.5 * sinc(half / pi): smooth through angle = 0.
    scale = 0.5 * np.sinc(half / np.pi)
    return np.concatenate([np.cos(half), r * scale], axis=-1).astype(r.dtype, copy=False)


def quat_to_axis_angle(q: ArrayLike) -> Array:
    """Rotation vectors ``(..., 3)`` with angle in ``[0, pi]`` (shortest rotation)."""
    q = quat_canonical(quat_normalize(q))
    v = q[..., 1:]
    n = _norm(v)
    w = q[..., :1]
    angle = 2.0 * np.arctan2(n, w)
    small = n < 1e-8
    # angle / n -> 2 / w as n -> 0 (w -> 1 there, because w >= 0).
    scale = np.where(small, 2.0 / np.maximum(w, 1e-12), angle / np.where(small, 1.0, n))
    return v * scale


def axis_angle(axis: ArrayLike, angle: ArrayLike) -> Array:
    """Quaternion of a rotation by ``angle`` (radians) about ``axis`` (normalised here)."""
    axis, angle = _common(axis, angle)
    axis = axis / _norm(axis)
    return axis_angle_to_quat(axis * np.asarray(angle)[..., None])


# --------------------------------------------------------------------------- Euler


def _check_order(order: str) -> tuple[int, int, int]:
    o = order.upper()
    if o not in EULER_ORDERS:
        raise ValueError(f"Euler order must be one of {EULER_ORDERS}, got {order!r}")
    return _AXIS[o[0]], _AXIS[o[1]], _AXIS[o[2]]


def euler_to_quat(angles: ArrayLike, order: str = "ZXY") -> Array:
    """Quaternions of intrinsic Euler angles ``(..., 3)`` in radians.

    ``angles[..., n]`` is the angle about axis ``order[n]``; the result is
    ``q(order[0]) * q(order[1]) * q(order[2])``, i.e. BVH channel order.
    """
    idx = _check_order(order)
    a = _f(angles)
    half = 0.5 * a
    c, s = np.cos(half), np.sin(half)
    out: Array | None = None
    for n, axis in enumerate(idx):
        q = np.zeros((*a.shape[:-1], 4), dtype=a.dtype)
        q[..., 0] = c[..., n]
        q[..., 1 + axis] = s[..., n]
        out = q if out is None else quat_mul(out, q)
    assert out is not None
    return out


def matrix_to_euler(m: ArrayLike, order: str = "ZXY") -> Array:
    """Intrinsic Euler angles ``(..., 3)`` (radians) of rotation matrices.

    The middle angle lies in ``[-pi/2, pi/2]``; at gimbal lock (middle angle = +-pi/2)
    the last angle is set to 0 and the first one carries the whole remaining rotation.
    """
    i, j, k = _check_order(order)
    m = _f(m)
    # +1 for the cyclic orders XYZ, YZX, ZXY; -1 for the others.
    s = 1.0 if (j - i) % 3 == 1 else -1.0
    sin_b = np.clip(s * m[..., i, k], -1.0, 1.0)
    b = np.arcsin(sin_b)
    cos_b = np.sqrt(np.maximum(0.0, 1.0 - sin_b * sin_b))
    locked = cos_b < 1e-6
    a = np.arctan2(-s * m[..., j, k], m[..., k, k])
    c = np.arctan2(-s * m[..., i, j], m[..., i, i])
    a_locked = np.arctan2(s * m[..., k, j], m[..., j, j])
    a = np.where(locked, a_locked, a)
    c = np.where(locked, 0.0, c)
    return np.stack([a, b, c], axis=-1).astype(m.dtype, copy=False)


def euler_to_matrix(angles: ArrayLike, order: str = "ZXY") -> Array:
    return quat_to_matrix(euler_to_quat(angles, order))


def quat_to_euler(q: ArrayLike, order: str = "ZXY") -> Array:
    """Intrinsic Euler angles ``(..., 3)`` in radians; inverse of ``euler_to_quat``."""
    return matrix_to_euler(quat_to_matrix(q), order)


__all__ = [
    "EULER_ORDERS",
    "axis_angle",
    "axis_angle_to_quat",
    "euler_to_matrix",
    "euler_to_quat",
    "matrix_to_6d",
    "matrix_to_euler",
    "matrix_to_quat",
    "quat_angle",
    "quat_between",
    "quat_canonical",
    "quat_conj",
    "quat_dot",
    "quat_identity",
    "quat_inv",
    "quat_make_continuous",
    "quat_mul",
    "quat_normalize",
    "quat_rotate",
    "quat_slerp",
    "quat_to_6d",
    "quat_to_axis_angle",
    "quat_to_euler",
    "quat_to_matrix",
    "sixd_to_matrix",
    "sixd_to_quat",
]
