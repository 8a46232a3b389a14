"""Converting stream positions and rotations to other engines' axes.

The stream (and all of echoagent) uses glTF's axes: right-handed, +Y up, the character
faces +Z, so its left is +X; metres. three.js, glTF and VRM 1.0 use exactly these, so for
them nothing changes. A change of axes is a linear map ``M`` (positions: ``p' = s * M p``).
A rotation matrix ``R`` becomes ``M R M^T``; for a quaternion that means the vector part
turns like an axis (a pseudovector): ``v' = det(M) * M v``, ``w' = w``. When ``M`` is a
reflection (a change of handedness, ``det(M) = -1``) the vector part flips sign.

* Unity: left-handed, +Y up, +Z forward, +X right: mirror x (what UniVRM/UniGLTF do).
  position ``(-x, y, z)``, quaternion ``(x, -y, -z, w)``.
* Unreal: left-handed, +Z up, +X forward, +Y right, centimetres:
  position ``100 * (z, -x, y)``, quaternion ``(-z, x, -y, w)``.
  (Many Unreal skeletal meshes face +Y instead: add their own 90 degree yaw.)

Offsets in the hello message convert like positions; local rotations like rotations.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
import numpy.typing as npt

Engine = Literal["gltf", "three", "unity", "unreal"]

# (M, scale) per engine; rows of M say where each target axis comes from.
_FRAMES: dict[str, tuple[npt.NDArray[np.float64], float]] = {
    "gltf": (np.eye(3), 1.0),
    "three": (np.eye(3), 1.0),
    "unity": (np.diag([-1.0, 1.0, 1.0]), 1.0),
    "unreal": (np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]), 100.0),
}


def _frame(engine: str) -> tuple[npt.NDArray[np.float64], float]:
    try:
        return _FRAMES[engine]
    except KeyError:
        raise ValueError(f"unknown engine {engine!r}; known: {', '.join(_FRAMES)}") from None


def convert_positions(positions: npt.ArrayLike, engine: Engine) -> npt.NDArray[np.float64]:
    """Positions or offsets ``(..., 3)`` in the stream's axes -> the engine's axes."""
    m, scale = _frame(engine)
    return scale * np.asarray(positions, dtype=np.float64) @ m.T


def convert_quaternions(quats_xyzw: npt.ArrayLike, engine: Engine) -> npt.NDArray[np.float64]:
    """Quaternions ``(..., 4)`` x y z w in the stream's axes -> the engine's axes (xyzw)."""
    m, _ = _frame(engine)
    q = np.asarray(quats_xyzw, dtype=np.float64)
    out = np.empty_like(q)
    out[..., :3] = np.linalg.det(m) * q[..., :3] @ m.T
    out[..., 3] = q[..., 3]
    return out


__all__ = ["Engine", "convert_positions", "convert_quaternions"]
