"""Frame-rate conversion: slerp for joint rotations, linear for the root position.

Upsampling by an integer ``factor`` (30 -> 60 fps for viewers and BVH files) is causal:
input frame ``n`` produces ``factor`` output frames that move from frame ``n-1`` to frame
``n``, the last of which *is* frame ``n``::

    out[factor * n + k] = interp(in[n - 1], in[n], (k + 1) / factor),  k = 0 .. factor-1

(frame -1 is frame 0, so the first outputs hold frame 0). Output frame ``m`` therefore
shows input time ``(m + 1) / factor - 1``: a fixed latency of ``(factor - 1) / factor``
input frames (16.7 ms for 30 -> 60 fps), the same duration (``T * factor`` frames), and
no look-ahead at all. ``StreamingUpsampler`` and ``upsample_clip`` use this same rule, so a
chunked stream equals the offline result exactly.

``resample_clip`` is the offline, time-aligned conversion to any rate (e.g. 60 -> 30 fps
when reading a BVH file).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.motion.clip import MotionClip
from echoagent.motion.rotations import quat_slerp


def _interp(
    r0: np.ndarray, q0: np.ndarray, r1: np.ndarray, q1: np.ndarray, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Interpolate frames ``(n, 3)``/``(n, J, 4)`` at fractions ``t (n, k)`` -> ``(n, k, ...)``."""
    tt = t[:, :, None]
    root = r0[:, None] * (1.0 - tt) + r1[:, None] * tt
    rot = quat_slerp(q0[:, None], q1[:, None], t[:, :, None])
    return root, rot


def _upsample(
    prev_root: np.ndarray, prev_rot: np.ndarray, root: np.ndarray, rot: np.ndarray, factor: int
) -> tuple[np.ndarray, np.ndarray]:
    """Outputs for input frames ``root/rot (n, ...)`` given the frame before them."""
    n = root.shape[0]
    r0 = np.concatenate([prev_root[None], root[:-1]])
    q0 = np.concatenate([prev_rot[None], rot[:-1]])
    t = np.broadcast_to(np.arange(1, factor + 1, dtype=np.float64) / factor, (n, factor))
    out_r, out_q = _interp(r0.astype(np.float64), q0.astype(np.float64),
                           root.astype(np.float64), rot.astype(np.float64), t)
    # The last sub-frame is the input frame itself, bit for bit.
    out_r[:, -1] = root
    out_q[:, -1] = rot
    return (out_r.reshape(n * factor, 3).astype(root.dtype),
            out_q.reshape(n * factor, *rot.shape[1:]).astype(rot.dtype))


def upsample_clip(clip: MotionClip, factor: int = 2) -> MotionClip:
    """``T`` frames at ``fps`` -> ``T * factor`` frames at ``fps * factor`` (causal rule)."""
    if factor < 1:
        raise ValueError(f"factor must be >= 1, got {factor}")
    if clip.num_frames == 0 or factor == 1:
        return MotionClip(clip.root_pos, clip.rotations, clip.fps * factor)
    r, q = _upsample(clip.root_pos[0], clip.rotations[0], clip.root_pos, clip.rotations, factor)
    return MotionClip(r, q, clip.fps * factor)


@dataclass(frozen=True)
class UpsamplerState:
    """The last input frame seen (``None`` before the first push)."""

    root_pos: np.ndarray | None = None
    rotations: np.ndarray | None = None


class StreamingUpsampler:
    """Chunked ``upsample_clip``: ``push`` n input frames, get ``n * factor`` output frames.

    Only the previous chunk's last frame is kept; outputs never depend on later pushes.
    ``state()`` / ``set_state()`` / ``copy()`` allow rollback of unplayed chunks.
    """

    def __init__(self, factor: int = 2) -> None:
        if factor < 1:
            raise ValueError(f"factor must be >= 1, got {factor}")
        self.factor = factor
        self._state = UpsamplerState()

    def push(
        self, root_pos: npt.ArrayLike, rotations: npt.ArrayLike
    ) -> tuple[np.ndarray, np.ndarray]:
        """``(n, 3)``, ``(n, J, 4)`` -> ``(n * factor, 3)``, ``(n * factor, J, 4)``."""
        root = np.asarray(root_pos)
        rot = np.asarray(rotations)
        if root.ndim != 2 or root.shape[1] != 3 or rot.shape[:1] != root.shape[:1]:
            raise ValueError(f"expected (n, 3) and (n, J, 4), got {root.shape}, {rot.shape}")
        if root.shape[0] == 0:
            return root.copy(), rot.copy()
        prev_r = self._state.root_pos if self._state.root_pos is not None else root[0]
        prev_q = self._state.rotations if self._state.rotations is not None else rot[0]
        out = _upsample(prev_r, prev_q, root, rot, self.factor)
        self._state = UpsamplerState(root[-1].copy(), rot[-1].copy())
        return out

    def state(self) -> UpsamplerState:
        return self._state

    def set_state(self, state: UpsamplerState) -> None:
        self._state = state

    def reset(self) -> None:
        self._state = UpsamplerState()

    def copy(self) -> StreamingUpsampler:
        other = StreamingUpsampler(self.factor)
        other._state = self._state
        return other


def resample_clip(clip: MotionClip, fps: int) -> MotionClip:
    """Time-aligned resampling to ``fps``: output frame m samples input time ``m * clip.fps / fps``.

    Covers ``[0, (T-1)/clip.fps]``; frame 0 is kept exactly. For offline use (files).
    """
    if fps <= 0:
        raise ValueError(f"fps must be positive, got {fps}")
    t_in = clip.num_frames
    if fps == clip.fps or t_in <= 1:
        return MotionClip(clip.root_pos, clip.rotations, fps)
    t_out = int(np.floor((t_in - 1) * fps / clip.fps + 1e-9)) + 1
    pos = np.arange(t_out) * (clip.fps / fps)  # in input frames
    i0 = np.minimum(np.floor(pos + 1e-9).astype(np.int64), t_in - 1)
    i1 = np.minimum(i0 + 1, t_in - 1)
    frac = np.clip(pos - i0, 0.0, 1.0)
    r, q = _interp(clip.root_pos[i0].astype(np.float64), clip.rotations[i0].astype(np.float64),
                   clip.root_pos[i1].astype(np.float64), clip.rotations[i1].astype(np.float64),
                   frac[:, None])
    return MotionClip(r[:, 0].astype(np.float32), q[:, 0].astype(np.float32), fps)


__all__ = [
    "StreamingUpsampler",
    "UpsamplerState",
    "resample_clip",
    "upsample_clip",
]
