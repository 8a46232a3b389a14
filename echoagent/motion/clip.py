"""`MotionClip`: a stretch of motion on the echoagent skeleton."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.motion.skeleton import NUM_JOINTS


@dataclass(frozen=True, eq=False)
class MotionClip:
    """Root positions and local joint rotations over time.

    root_pos:  (T, 3) float32, metres, world frame (Y up), position of ``hips``
    rotations: (T, J, 4) float32, local unit quaternions (w, x, y, z), joint order of
               ``echoagent.motion.skeleton.JOINT_NAMES``
    """

    root_pos: npt.NDArray[np.float32]
    rotations: npt.NDArray[np.float32]
    fps: int = FPS

    def __post_init__(self) -> None:
        if self.root_pos.ndim != 2 or self.root_pos.shape[1] != 3:
            raise ValueError(f"root_pos must be (T, 3), got {self.root_pos.shape}")
        if self.rotations.shape != (self.root_pos.shape[0], NUM_JOINTS, 4):
            raise ValueError(
                f"rotations must be (T, {NUM_JOINTS}, 4) to match root_pos, "
                f"got {self.rotations.shape}"
            )

    @property
    def num_frames(self) -> int:
        return int(self.root_pos.shape[0])

    @property
    def duration(self) -> float:
        return self.num_frames / self.fps

    def slice(self, start: int, stop: int) -> MotionClip:
        return MotionClip(self.root_pos[start:stop], self.rotations[start:stop], self.fps)

    @staticmethod
    def concat(clips: list[MotionClip]) -> MotionClip:
        fps = {c.fps for c in clips}
        if len(fps) != 1:
            raise ValueError(f"cannot concatenate clips at different frame rates {fps}")
        return MotionClip(
            np.concatenate([c.root_pos for c in clips]),
            np.concatenate([c.rotations for c in clips]),
            clips[0].fps,
        )
