"""Motion: skeleton, rotations, forward kinematics, representation, BVH, resampling, IK, face.

Conventions: quaternions (w, x, y, z), local to the parent; 6D rotation = matrix columns 0
and 1; BVH files in centimetres with ZXY intrinsic Euler degrees. The torch versions of
the math live in ``echoagent.motion.torch_ops`` (not imported here: it imports torch).
"""

from echoagent.motion.bvh import read_bvh, write_bvh
from echoagent.motion.clip import MotionClip
from echoagent.motion.features import (
    FEATURE_DIM,
    PART_FEATURE_INDICES,
    FeatureIntegrator,
    clip_to_features,
    features_to_clip,
)
from echoagent.motion.fk import forward_kinematics, forward_kinematics_with_rotations
from echoagent.motion.ik import PenetrationFix
from echoagent.motion.resample import StreamingUpsampler, resample_clip, upsample_clip
from echoagent.motion.skeleton import JOINT_NAMES, NUM_JOINTS, SKELETON, Skeleton

__all__ = [
    "FEATURE_DIM",
    "JOINT_NAMES",
    "NUM_JOINTS",
    "PART_FEATURE_INDICES",
    "SKELETON",
    "FeatureIntegrator",
    "MotionClip",
    "PenetrationFix",
    "Skeleton",
    "StreamingUpsampler",
    "clip_to_features",
    "features_to_clip",
    "forward_kinematics",
    "forward_kinematics_with_rotations",
    "read_bvh",
    "resample_clip",
    "upsample_clip",
    "write_bvh",
]
