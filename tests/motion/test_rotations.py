from __future__ import annotations

import numpy as np
import pytest

from echoagent.motion import rotations as R


def _rand_quat(rng: np.random.Generator, n: int) -> np.ndarray:
    return R.quat_normalize(rng.normal(size=(n, 4)))


def _rx(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


_ELEM = {"X": _rx, "Y": _ry, "Z": _rz}


def _same_rot(a: np.ndarray, b: np.ndarray, atol: float = 1e-9) -> None:
    """Quaternions equal up to sign."""
    d = np.abs(np.sum(a * b, axis=-1))
    np.testing.assert_allclose(d, 1.0, atol=atol)


def test_known_rotations() -> None:
    q = R.axis_angle_to_quat([0.0, 0.0, np.pi / 2])  # 90 deg about Z: x -> y
    np.testing.assert_allclose(R.quat_rotate(q, [1.0, 0.0, 0.0]), [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(R.quat_to_matrix(q), _rz(np.pi / 2), atol=1e-12)
    q = R.axis_angle_to_quat([np.pi / 2, 0.0, 0.0])  # 90 deg about X: y -> z
    np.testing.assert_allclose(R.quat_rotate(q, [0.0, 1.0, 0.0]), [0, 0, 1], atol=1e-12)
    q = R.axis_angle_to_quat([0.0, np.pi / 2, 0.0])  # 90 deg about Y: z -> x
    np.testing.assert_allclose(R.quat_rotate(q, [0.0, 0.0, 1.0]), [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(R.quat_identity(3), np.tile([1, 0, 0, 0], (3, 1)))


def test_mul_is_matrix_product_and_rotate_matches_matrix() -> None:
    rng = np.random.default_rng(0)
    a, b = _rand_quat(rng, 50), _rand_quat(rng, 50)
    v = rng.normal(size=(50, 3))
    ma, mb = R.quat_to_matrix(a), R.quat_to_matrix(b)
    np.testing.assert_allclose(R.quat_to_matrix(R.quat_mul(a, b)), ma @ mb, atol=1e-12)
    np.testing.assert_allclose(R.quat_rotate(a, v), np.einsum("nij,nj->ni", ma, v), atol=1e-12)
    # Inverse and conjugate.
    ident = R.quat_mul(a, R.quat_conj(a))
    _same_rot(ident, R.quat_identity(50, np.float64))
    np.testing.assert_allclose(R.quat_inv(2.0 * a), R.quat_conj(a) / 2.0, atol=1e-12)


def test_matrix_quat_round_trip_including_near_180() -> None:
    rng = np.random.default_rng(1)
    q = _rand_quat(rng, 200)
    # Rotations by ~pi about random axes stress the pivot choice.
    axes = rng.normal(size=(50, 3))
    axes /= np.linalg.norm(axes, axis=-1, keepdims=True)
    q = np.concatenate([q, R.axis_angle_to_quat(axes * (np.pi - 1e-7))])
    q2 = R.matrix_to_quat(R.quat_to_matrix(q))
    _same_rot(q, q2, atol=1e-9)
    assert np.all(q2[:, 0] >= 0)


def test_6d_layout_and_round_trip() -> None:
    rng = np.random.default_rng(2)
    q = _rand_quat(rng, 100)
    m = R.quat_to_matrix(q)
    d6 = R.quat_to_6d(q)
    # Columns 0 and 1 of the matrix, in that order.
    np.testing.assert_allclose(d6[:, :3], m[:, :, 0])
    np.testing.assert_allclose(d6[:, 3:], m[:, :, 1])
    np.testing.assert_allclose(R.sixd_to_matrix(d6), m, atol=1e-12)
    _same_rot(R.sixd_to_quat(d6), q)
    # Gram-Schmidt accepts non-orthonormal input and returns a proper rotation.
    noisy = d6 * 3.0 + rng.normal(scale=0.1, size=d6.shape)
    mm = R.sixd_to_matrix(noisy)
    np.testing.assert_allclose(mm @ np.swapaxes(mm, -1, -2), np.broadcast_to(np.eye(3), mm.shape),
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(mm), 1.0, atol=1e-12)
    # The first column keeps the direction of the first 3 numbers.
    a1 = noisy[:, :3] / np.linalg.norm(noisy[:, :3], axis=-1, keepdims=True)
    np.testing.assert_allclose(mm[:, :, 0], a1, atol=1e-12)


def test_axis_angle_round_trip_and_small_angles() -> None:
    rng = np.random.default_rng(3)
    q = _rand_quat(rng, 100)
    rv = R.quat_to_axis_angle(q)
    assert np.all(np.linalg.norm(rv, axis=-1) <= np.pi + 1e-12)
    _same_rot(R.axis_angle_to_quat(rv), q)
    tiny = np.array([[1e-12, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, -3e-9, 1e-9]])
    qt = R.axis_angle_to_quat(tiny)
    assert np.all(np.isfinite(qt))
    np.testing.assert_allclose(R.quat_to_axis_angle(qt), tiny, atol=1e-15)
    # -q is the same rotation: same rotation vector.
    np.testing.assert_allclose(R.quat_to_axis_angle(-q), rv, atol=1e-12)


@pytest.mark.parametrize("order", R.EULER_ORDERS)
def test_euler_is_intrinsic_in_channel_order(order: str) -> None:
    rng = np.random.default_rng(4)
    ang = rng.uniform(-np.pi, np.pi, size=(30, 3))
    ang[:, 1] = rng.uniform(-np.pi / 2 + 0.01, np.pi / 2 - 0.01, size=30)
    m = R.euler_to_matrix(ang, order)
    for n in range(30):
        ref = _ELEM[order[0]](ang[n, 0]) @ _ELEM[order[1]](ang[n, 1]) @ _ELEM[order[2]](ang[n, 2])
        np.testing.assert_allclose(m[n], ref, atol=1e-12)
    # Round trip to the same angles (middle angle within +-pi/2 is unique).
    np.testing.assert_allclose(R.quat_to_euler(R.euler_to_quat(ang, order), order), ang,
                               atol=1e-9)


@pytest.mark.parametrize("order", R.EULER_ORDERS)
def test_euler_round_trip_random_and_gimbal_lock(order: str) -> None:
    rng = np.random.default_rng(5)
    q = _rand_quat(rng, 200)
    _same_rot(R.euler_to_quat(R.quat_to_euler(q, order), order), q)
    locked = np.array([[0.3, np.pi / 2, -0.4], [1.0, -np.pi / 2, 0.5]])
    ql = R.euler_to_quat(locked, order)
    e = R.quat_to_euler(ql, order)
    assert np.all(np.isfinite(e))
    _same_rot(R.euler_to_quat(e, order), ql, atol=1e-6)


def test_bad_euler_order() -> None:
    with pytest.raises(ValueError):
        R.euler_to_quat(np.zeros(3), "XYX")


def test_slerp_endpoints_midpoint_shortest_arc() -> None:
    rng = np.random.default_rng(6)
    q0, q1 = _rand_quat(rng, 40), _rand_quat(rng, 40)
    _same_rot(R.quat_slerp(q0, q1, 0.0), q0)
    _same_rot(R.quat_slerp(q0, q1, 1.0), q1)
    mid = R.quat_slerp(q0, q1, 0.5)
    np.testing.assert_allclose(R.quat_angle(q0, mid), R.quat_angle(mid, q1), atol=1e-9)
    np.testing.assert_allclose(R.quat_angle(q0, mid), 0.5 * R.quat_angle(q0, q1), atol=1e-9)
    # Sign of q1 must not matter (double cover).
    _same_rot(R.quat_slerp(q0, -q1, 0.3), R.quat_slerp(q0, q1, 0.3))
    # Constant angular speed about a fixed axis.
    a = R.axis_angle_to_quat([0.0, 0.0, 0.0])
    b = R.axis_angle_to_quat([0.0, 2.0, 0.0])
    ts = np.linspace(0, 1, 5)
    out = R.quat_slerp(a, b, ts)
    np.testing.assert_allclose(R.quat_to_axis_angle(out)[:, 1], 2.0 * ts, atol=1e-12)
    # Nearly identical inputs stay finite and exact.
    e = R.axis_angle_to_quat([1e-9, 0, 0])
    assert np.all(np.isfinite(R.quat_slerp(a, e, 0.5)))


def test_between_and_continuity() -> None:
    rng = np.random.default_rng(7)
    u, v = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    q = R.quat_between(u, v)
    vn = v / np.linalg.norm(v, axis=-1, keepdims=True)
    un = u / np.linalg.norm(u, axis=-1, keepdims=True)
    np.testing.assert_allclose(R.quat_rotate(q, un), vn, atol=1e-12)
    # Antiparallel.
    q = R.quat_between([0.0, 1.0, 0.0], [0.0, -1.0, 0.0])
    np.testing.assert_allclose(R.quat_rotate(q, [0.0, 1.0, 0.0]), [0, -1, 0], atol=1e-12)
    # Sign flips removed along time.
    seq = R.axis_angle_to_quat(np.linspace(0, 6, 40)[:, None] * np.array([0.0, 1.0, 0.0]))
    flipped = seq * np.where(rng.random(40) < 0.5, -1.0, 1.0)[:, None]
    cont = R.quat_make_continuous(flipped)
    assert np.all(np.sum(cont[1:] * cont[:-1], axis=-1) > 0)
    _same_rot(cont, seq)


def test_dtype_is_kept_and_batching() -> None:
    rng = np.random.default_rng(8)
    q = _rand_quat(rng, 24).reshape(2, 3, 4, 4).astype(np.float32)
    assert R.quat_to_matrix(q).shape == (2, 3, 4, 3, 3)
    assert R.quat_to_matrix(q).dtype == np.float32
    assert R.quat_to_6d(q).shape == (2, 3, 4, 6)
    assert R.sixd_to_quat(R.quat_to_6d(q)).dtype == np.float32
    assert R.quat_slerp(q, q, 0.5).dtype == np.float32
    assert R.quat_to_euler(q, "XYZ").dtype == np.float32
    assert R.axis_angle_to_quat(np.zeros((5, 3), np.float32)).dtype == np.float32
    # Broadcasting a single quaternion against a batch.
    out = R.quat_mul(q[0, 0, 0], q)
    assert out.shape == q.shape
    assert np.all(R.quat_normalize(np.zeros((2, 4)))[:, 0] == 1.0)


def _quat_mul_written_out(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Hamilton product's 16 terms, written out in order."""
    aw, ax, ay, az = (a[..., i] for i in range(4))
    bw, bx, by, bz = (b[..., i] for i in range(4))
    return np.stack([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def test_quat_mul_rounds_like_the_written_out_product() -> None:
    """`quat_mul` sums the outer product's signed terms: bit for bit the 16 products
    written out in order (the signs of zeros too), for both float widths and broadcast
    shapes."""
    rng = np.random.default_rng(0)
    for shape_a, shape_b in [((8, 5, 4), (8, 5, 4)), ((8, 1, 4), (8, 5, 4)), ((4,), (3, 4))]:
        for dtype in (np.float32, np.float64):
            a = rng.normal(size=shape_a).astype(dtype)
            b = rng.normal(size=shape_b).astype(dtype)
            with_zeros_a, with_zeros_b = a.copy(), b.copy()
            with_zeros_a[rng.random(a.shape) < 0.6] = -0.0  # zeros of both signs
            with_zeros_b[rng.random(b.shape) < 0.6] = 0.0
            for x, y in ((a, b), (with_zeros_a, with_zeros_b)):
                expected = _quat_mul_written_out(x, y)
                got = R.quat_mul(x, y)
                assert got.dtype == expected.dtype
                assert got.tobytes() == expected.tobytes()  # the signs of zeros too
