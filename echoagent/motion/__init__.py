"""Motion: skeleton, rotations, forward kinematics, representation, BVH, resampling, IK, face."""

from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import JOINT_NAMES, NUM_JOINTS, SKELETON, Skeleton

__all__ = ["JOINT_NAMES", "NUM_JOINTS", "SKELETON", "MotionClip", "Skeleton"]
