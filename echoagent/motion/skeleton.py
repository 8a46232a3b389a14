"""The echoagent humanoid: VRM 1.0 humanoid bone names, ~1.7 m, T-pose rest.

Conventions (glTF / VRM 1.0): Y up, right-handed, the character faces +Z, so its left
side is +X. Offsets are in metres, each relative to the parent joint, in the parent's
rest frame (the rest pose has identity local rotations: a T-pose). Quaternions
everywhere in echoagent are scalar-first ``(w, x, y, z)``.

The joint order below is the order of every rotation array in echoagent
(``rotations[..., j, :]`` is joint ``JOINT_NAMES[j]``). The root is ``hips``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

# (name, parent, offset from parent in metres)
_BODY: list[tuple[str, str | None, tuple[float, float, float]]] = [
    ("hips", None, (0.0, 0.0, 0.0)),
    ("spine", "hips", (0.0, 0.10, 0.0)),
    ("chest", "spine", (0.0, 0.12, 0.0)),
    ("upperChest", "chest", (0.0, 0.12, 0.0)),
    ("neck", "upperChest", (0.0, 0.13, 0.0)),
    ("head", "neck", (0.0, 0.09, 0.0)),
    ("leftShoulder", "upperChest", (0.02, 0.09, 0.0)),
    ("leftUpperArm", "leftShoulder", (0.15, 0.0, 0.0)),
    ("leftLowerArm", "leftUpperArm", (0.27, 0.0, 0.0)),
    ("leftHand", "leftLowerArm", (0.25, 0.0, 0.0)),
    ("rightShoulder", "upperChest", (-0.02, 0.09, 0.0)),
    ("rightUpperArm", "rightShoulder", (-0.15, 0.0, 0.0)),
    ("rightLowerArm", "rightUpperArm", (-0.27, 0.0, 0.0)),
    ("rightHand", "rightLowerArm", (-0.25, 0.0, 0.0)),
    ("leftUpperLeg", "hips", (0.09, -0.05, 0.0)),
    ("leftLowerLeg", "leftUpperLeg", (0.0, -0.42, 0.0)),
    ("leftFoot", "leftLowerLeg", (0.0, -0.42, 0.0)),
    ("leftToes", "leftFoot", (0.0, -0.05, 0.13)),
    ("rightUpperLeg", "hips", (-0.09, -0.05, 0.0)),
    ("rightLowerLeg", "rightUpperLeg", (0.0, -0.42, 0.0)),
    ("rightFoot", "rightLowerLeg", (0.0, -0.42, 0.0)),
    ("rightToes", "rightFoot", (0.0, -0.05, 0.13)),
]

# Finger chains of the left hand (x mirrored for the right): offsets from the hand joint.
_FINGERS: list[tuple[str, list[tuple[str, tuple[float, float, float]]]]] = [
    ("Thumb", [("Metacarpal", (0.025, -0.01, 0.025)), ("Proximal", (0.035, -0.005, 0.02)),
               ("Distal", (0.03, 0.0, 0.012))]),
    ("Index", [("Proximal", (0.09, 0.0, 0.03)), ("Intermediate", (0.04, 0.0, 0.0)),
               ("Distal", (0.025, 0.0, 0.0))]),
    ("Middle", [("Proximal", (0.09, 0.0, 0.01)), ("Intermediate", (0.045, 0.0, 0.0)),
                ("Distal", (0.028, 0.0, 0.0))]),
    ("Ring", [("Proximal", (0.085, 0.0, -0.01)), ("Intermediate", (0.04, 0.0, 0.0)),
              ("Distal", (0.025, 0.0, 0.0))]),
    ("Little", [("Proximal", (0.075, 0.0, -0.03)), ("Intermediate", (0.03, 0.0, 0.0)),
                ("Distal", (0.022, 0.0, 0.0))]),
]


def _finger_joints() -> list[tuple[str, str, tuple[float, float, float]]]:
    out: list[tuple[str, str, tuple[float, float, float]]] = []
    for side, sign in (("left", 1.0), ("right", -1.0)):
        for finger, segments in _FINGERS:
            parent = f"{side}Hand"
            for segment, (x, y, z) in segments:
                name = f"{side}{finger}{segment}"
                out.append((name, parent, (sign * x, y, z)))
                parent = name
    return out


_ALL = _BODY + [(n, p, o) for n, p, o in _finger_joints()]

JOINT_NAMES: tuple[str, ...] = tuple(n for n, _, _ in _ALL)
NUM_JOINTS = len(JOINT_NAMES)
JOINT_INDEX: dict[str, int] = {n: i for i, n in enumerate(JOINT_NAMES)}
PARENTS: tuple[int, ...] = tuple(-1 if p is None else JOINT_INDEX[p] for _, p, _ in _ALL)
OFFSETS: npt.NDArray[np.float64] = np.array([o for _, _, o in _ALL], dtype=np.float64)

# Rest height of the hips above the floor (the root's rest position is (0, HIPS_HEIGHT, 0)).
HIPS_HEIGHT = 0.95

FINGER_JOINTS = tuple(n for n, _, _ in _finger_joints())
UPPER_BODY_JOINTS = (
    "spine", "chest", "upperChest", "neck", "head",
    "leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand",
    "rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand",
)
# The lower-body partition also carries the root motion (planar velocity, heading, height).
LOWER_BODY_JOINTS = (
    "hips",
    "leftUpperLeg", "leftLowerLeg", "leftFoot", "leftToes",
    "rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes",
)
FOOT_JOINTS = ("leftFoot", "leftToes", "rightFoot", "rightToes")

PARTS: dict[str, tuple[str, ...]] = {
    "upper": UPPER_BODY_JOINTS,
    "lower": LOWER_BODY_JOINTS,
    "hands": FINGER_JOINTS,
}
PART_NAMES: tuple[str, ...] = ("upper", "lower", "hands")


@dataclass(frozen=True)
class Skeleton:
    """A skeleton description: joint names, parent indices and rest offsets."""

    joint_names: tuple[str, ...]
    parents: tuple[int, ...]
    offsets: npt.NDArray[np.float64]  # (J, 3) metres, relative to the parent

    @property
    def num_joints(self) -> int:
        return len(self.joint_names)

    def index(self, name: str) -> int:
        return self.joint_names.index(name)

    def part_indices(self, part: str) -> list[int]:
        return [self.index(n) for n in PARTS[part]]


SKELETON = Skeleton(JOINT_NAMES, PARENTS, OFFSETS)

assert all(p < i for i, p in enumerate(PARENTS)), "parents must precede children"
assert sorted(UPPER_BODY_JOINTS + LOWER_BODY_JOINTS + FINGER_JOINTS) == sorted(JOINT_NAMES)
