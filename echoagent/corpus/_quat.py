"""Elementary axis rotations over whole curves, plus the shared rotation kernels.

The corpus assembles ~50 joint rotations per frame from rotations about one local axis;
building those directly (cos/sin of half the angle) is the cheap special case of
`echoagent.motion.rotations.axis_angle_to_quat`. Products and the rest come from there.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.motion.rotations import quat_between, quat_conj, quat_mul, quat_rotate

F64 = npt.NDArray[np.float64]

mul = quat_mul
inv = quat_conj  # unit quaternions only
rotate = quat_rotate
from_to = quat_between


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


def normalize(q: F64) -> F64:
    return q / np.linalg.norm(q, axis=-1, keepdims=True)
