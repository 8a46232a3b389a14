"""BVH (Biovision Hierarchy) writer and reader.

Files echoagent writes:

* **Units: centimetres** (offsets and root positions; like Blender's default export,
  Mixamo and most DCC tools). Y up, the character faces +Z.
* ``ROOT hips`` has ``OFFSET 0 0 0`` and ``CHANNELS 6 Xposition Yposition Zposition
  Zrotation Xrotation Yrotation``; every other joint has ``CHANNELS 3 Zrotation Xrotation
  Yrotation``. The position channels are the absolute hips position (so Blender's
  importer, which subtracts the rest head, and parsers that add the root offset agree).
* **Euler order ZXY, intrinsic, degrees**, the BVH reading: local rotation
  ``Rz(z) @ Rx(x) @ Ry(y)`` with the angles in channel order. Angles are kept continuous
  from frame to frame (no 360-degree jumps) so curves interpolate sanely in DCC tools.
* Every leaf joint ends in an ``End Site`` (Blender uses it for the bone tail).

Reading accepts any channel order per joint, rotation-only or 6-channel joints, and
maps the file's joints to ours by name (case-insensitive, with common aliases: Mixamo
``mixamorig:LeftArm``, ``LeftUpLeg``, ``Spine1``, ``LeftHandIndex1``...). The pose is
transferred through **global** rotations assuming the file's rest pose is the same T-pose
(Y up, facing +Z): a file joint we lack still moves its descendants correctly, and our
joints the file lacks stay at identity relative to their parent. Root positions are
scaled to metres (see ``read_bvh_with_skeleton`` for how units are detected) and taken as
the absolute root position (Blender's convention); translation channels on non-root
joints are ignored.
"""

from __future__ import annotations

import io
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt

from echoagent.motion.clip import MotionClip
from echoagent.motion.fk import global_rotations, rest_positions
from echoagent.motion.resample import resample_clip, upsample_clip
from echoagent.motion.rotations import (
    matrix_to_euler,
    quat_canonical,
    quat_conj,
    quat_identity,
    quat_mul,
    quat_to_matrix,
)
from echoagent.motion.skeleton import JOINT_INDEX, JOINT_NAMES, SKELETON, Skeleton

BVH_ORDER = "ZXY"
BVH_UNITS_PER_METRE = 100.0  # centimetres
_CHANNEL_AXIS = {"X": 0, "Y": 1, "Z": 2}

# End Site offsets (metres) for leaf joints: the tail Blender draws for the last bone.
_END_SITES: dict[str, tuple[float, float, float]] = {"head": (0.0, 0.18, 0.0)}


# --------------------------------------------------------------------------- writing


def _euler_candidates(mats: np.ndarray, order: str) -> tuple[np.ndarray, np.ndarray]:
    """The two equivalent intrinsic Euler solutions ``(..., 3)`` of rotation matrices."""
    e1 = matrix_to_euler(mats, order).astype(np.float64)
    e2 = np.stack([e1[..., 0] + np.pi, np.pi - e1[..., 1], e1[..., 2] + np.pi], axis=-1)
    return e1, e2


def continuous_euler(quats: npt.ArrayLike, order: str = BVH_ORDER) -> np.ndarray:
    """Euler angles ``(T, J, 3)`` (radians) of ``(T, J, 4)`` quaternions, continuous in T.

    Per frame, of the two equivalent solutions (each shifted by multiples of 2 pi) the one
    nearest the previous frame is chosen, so there are no 360-degree flips.
    """
    q = np.asarray(quats, dtype=np.float64)
    e1, e2 = _euler_candidates(quat_to_matrix(q), order)
    out = e1.copy()
    two_pi = 2.0 * np.pi
    for t in range(1, q.shape[0]):
        prev = out[t - 1]
        c1 = e1[t] + two_pi * np.round((prev - e1[t]) / two_pi)
        c2 = e2[t] + two_pi * np.round((prev - e2[t]) / two_pi)
        d1 = np.abs(c1 - prev).sum(-1, keepdims=True)
        d2 = np.abs(c2 - prev).sum(-1, keepdims=True)
        out[t] = np.where(d2 < d1 - 1e-9, c2, c1)
    return out


def _children(parents: tuple[int, ...]) -> list[list[int]]:
    kids: list[list[int]] = [[] for _ in parents]
    for j, p in enumerate(parents):
        if p >= 0:
            kids[p].append(j)
    return kids


def _fmt(v: npt.ArrayLike) -> str:
    return " ".join(f"{x:.6f}" for x in np.asarray(v, dtype=np.float64).ravel())


def write_bvh_skeleton(
    path: str | Path,
    skeleton: Skeleton,
    root_pos: npt.ArrayLike,
    rotations: npt.ArrayLike,
    fps: float,
    order: str = BVH_ORDER,
    units_per_metre: float = BVH_UNITS_PER_METRE,
) -> None:
    """Write motion on any skeleton: root ``(T, 3)`` metres, local quats ``(T, J, 4)``."""
    root = np.asarray(root_pos, dtype=np.float64)
    rot = np.asarray(rotations, dtype=np.float64)
    n_frames, n_joints = rot.shape[0], skeleton.num_joints
    if rot.shape[1:] != (n_joints, 4) or root.shape != (n_frames, 3):
        raise ValueError(f"bad shapes {root.shape}, {rot.shape} for {n_joints} joints")
    order = order.upper()
    rot_channels = " ".join(f"{a}rotation" for a in order)
    kids = _children(tuple(skeleton.parents))
    offsets = np.asarray(skeleton.offsets, dtype=np.float64) * units_per_metre
    lines = ["HIERARCHY"]
    dfs: list[int] = []  # file order of the joints = order of the motion channels

    def emit(j: int, depth: int) -> None:
        dfs.append(j)
        ind = "\t" * depth
        name = skeleton.joint_names[j]
        if skeleton.parents[j] < 0:
            lines.append(f"{ind}ROOT {name}")
            lines.append(f"{ind}{{")
            lines.append(f"{ind}\tOFFSET {_fmt(np.zeros(3))}")
            lines.append(f"{ind}\tCHANNELS 6 Xposition Yposition Zposition {rot_channels}")
        else:
            lines.append(f"{ind}JOINT {name}")
            lines.append(f"{ind}{{")
            lines.append(f"{ind}\tOFFSET {_fmt(offsets[j])}")
            lines.append(f"{ind}\tCHANNELS 3 {rot_channels}")
        if kids[j]:
            for c in kids[j]:
                emit(c, depth + 1)
        else:
            end = np.asarray(_END_SITES.get(name, 0.6 * skeleton.offsets[j]), dtype=np.float64)
            if not np.any(end):
                end = np.array([0.0, 0.05, 0.0])
            lines.append(f"{ind}\tEnd Site")
            lines.append(f"{ind}\t{{")
            lines.append(f"{ind}\t\tOFFSET {_fmt(end * units_per_metre)}")
            lines.append(f"{ind}\t}}")
        lines.append(f"{ind}}}")

    roots = [j for j, p in enumerate(skeleton.parents) if p < 0]
    if len(roots) != 1:
        raise ValueError("a BVH skeleton needs exactly one root")
    emit(roots[0], 0)
    lines += ["MOTION", f"Frames: {n_frames}", f"Frame Time: {1.0 / fps:.8f}"]
    angles = np.degrees(continuous_euler(rot[:, dfs], order)).reshape(n_frames, n_joints * 3)
    values = np.concatenate([root * units_per_metre, angles], axis=1)
    buf = io.StringIO()
    buf.write("\n".join(lines) + "\n")
    if n_frames:
        np.savetxt(buf, values, fmt="%.6f", delimiter=" ")
    Path(path).write_text(buf.getvalue(), encoding="utf-8")


def write_bvh(path: str | Path, clip: MotionClip, fps: int | None = None) -> None:
    """Write a clip as a BVH file (centimetres, ZXY Euler degrees).

    ``fps=None`` writes at the clip's rate; a multiple of it (60 for a 30 fps clip)
    upsamples with ``resample.upsample_clip`` (slerp, causal half-frame latency); any
    other rate is resampled time-aligned with ``resample.resample_clip``.
    """
    if fps is not None and fps != clip.fps:
        if fps % clip.fps == 0:
            clip = upsample_clip(clip, fps // clip.fps)
        else:
            clip = resample_clip(clip, fps)
    write_bvh_skeleton(path, SKELETON, clip.root_pos, clip.rotations, clip.fps)


# --------------------------------------------------------------------------- reading


@dataclass
class BvhData:
    """A BVH file on its own skeleton, converted to metres and quaternions."""

    skeleton: Skeleton  # the file's joints (End Sites excluded), offsets in metres
    channels: list[tuple[str, ...]]  # per joint, as in the file
    root_pos: np.ndarray  # (T, 3) metres, absolute root position
    rotations: np.ndarray  # (T, J, 4) local quaternions (w, x, y, z)
    frame_time: float
    scale: float  # metres per file unit that was applied
    values: np.ndarray = field(repr=False)  # (T, C) raw channel values from the file

    @property
    def fps(self) -> float:
        return 1.0 / self.frame_time if self.frame_time > 0 else 0.0

    @property
    def num_frames(self) -> int:
        return int(self.values.shape[0])


def _parse(text: str) -> tuple[list[str], list[int], list[np.ndarray], list[tuple[str, ...]],
                                int, float, np.ndarray]:
    lines = text.splitlines()
    names: list[str] = []
    parents: list[int] = []
    offsets: list[np.ndarray] = []
    channels: list[tuple[str, ...]] = []
    stack: list[int] = []  # joint index per open brace; -1 for an End Site
    pending: int | None = None
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        i += 1
        if not line:
            continue
        head, _, rest = line.partition(" ")
        key = head.upper()
        if key == "HIERARCHY":
            continue
        if key == "MOTION":
            break
        if key in ("ROOT", "JOINT"):
            name = rest.strip().rstrip("{").strip()
            parent = next((s for s in reversed(stack) if s >= 0), -1) if stack else -1
            names.append(name)
            parents.append(parent if key == "JOINT" else -1)
            offsets.append(np.zeros(3))
            channels.append(())
            pending = len(names) - 1
            if line.endswith("{"):
                stack.append(pending)
                pending = None
        elif key == "END":
            pending = -1
            if line.endswith("{"):
                stack.append(-1)
                pending = None
        elif line.startswith("{"):
            stack.append(-1 if pending is None else pending)
            pending = None
        elif line.startswith("}"):
            if not stack:
                raise ValueError(f"unbalanced '}}' at line {i}")
            stack.pop()
        elif key == "OFFSET":
            if stack and stack[-1] >= 0:
                offsets[stack[-1]] = np.array([float(v) for v in rest.split()[:3]])
        elif key == "CHANNELS":
            parts = rest.split()
            n = int(parts[0])
            if stack and stack[-1] >= 0:
                channels[stack[-1]] = tuple(parts[1:1 + n])
        else:
            raise ValueError(f"unexpected BVH line {i}: {line!r}")
    if not names:
        raise ValueError("no ROOT in BVH file")
    n_frames, frame_time = 0, 0.0
    numbers: list[str] = []
    while i < len(lines):
        line = lines[i].strip()
        i += 1
        low = line.lower()
        if low.startswith("frames:"):
            n_frames = int(line.split(":", 1)[1])
        elif low.startswith("frame time:"):
            frame_time = float(line.split(":", 1)[1])
        elif line:
            numbers.extend(line.split())
    n_ch = sum(len(c) for c in channels)
    values = np.array(numbers, dtype=np.float64)
    if values.size != n_frames * n_ch:
        raise ValueError(f"BVH has {values.size} values, expected {n_frames} x {n_ch}")
    return names, parents, offsets, channels, n_frames, frame_time, values.reshape(n_frames, n_ch)


_OUR_EXTENT = float(np.ptp(rest_positions()[:, 1]))  # rest height span of our skeleton


def _auto_scale(offsets: np.ndarray, parents: list[int]) -> float:
    """Metres per file unit: ratio of rest heights, snapped to m/cm/mm/inch within 20%."""
    skel = Skeleton(tuple(str(k) for k in range(len(parents))), tuple(parents), offsets)
    extent = float(np.ptp(rest_positions(skel)[:, 1]))
    if extent <= 0:
        return 1.0 / BVH_UNITS_PER_METRE
    ratio = _OUR_EXTENT / extent
    for unit in (0.01, 1.0, 0.001, 0.0254):
        if abs(np.log(ratio / unit)) < np.log(1.2):
            return unit
    return ratio


def read_bvh_with_skeleton(path: str | Path, scale: float | None = None) -> BvhData:
    """Parse a BVH file into its own skeleton and motion.

    ``scale`` is metres per file unit; ``None`` detects it: the file's rest height span
    is compared to ours and snapped to centimetres, metres, millimetres or inches when one
    of them is within 20%, else the plain ratio is used (retargets an odd-unit file onto
    our proportions).
    """
    names, parents, offs, channels, n_frames, frame_time, values = _parse(
        Path(path).read_text(encoding="utf-8", errors="replace"))
    offsets = np.array(offs, dtype=np.float64).reshape(len(names), 3)
    if scale is None:
        scale = _auto_scale(offsets, parents)
    n_j = len(names)
    rot = np.broadcast_to(quat_identity((1, 1), np.float64), (n_frames, n_j, 4)).copy()
    root = np.broadcast_to(offsets[0] * scale, (n_frames, 3)).copy()
    col = 0
    for j, chans in enumerate(channels):
        q = quat_identity(n_frames, np.float64)
        for c in chans:
            kind = c.lower()
            axis = _CHANNEL_AXIS.get(c[:1].upper())
            if axis is None:
                raise ValueError(f"unknown BVH channel {c!r}")
            v = values[:, col]
            col += 1
            if kind.endswith("rotation"):
                half = np.radians(v) * 0.5
                e = np.zeros((n_frames, 4))
                e[:, 0] = np.cos(half)
                e[:, 1 + axis] = np.sin(half)
                q = quat_mul(q, e)
            elif kind.endswith("position") and parents[j] < 0:
                root[:, axis] = v * scale
        rot[:, j] = q
    skel = Skeleton(tuple(names), tuple(parents), offsets * scale)
    return BvhData(skel, channels, root, rot, frame_time, float(scale), values)


def _norm(name: str) -> str:
    name = name.split(":")[-1].split("|")[-1]
    name = re.sub(r"^(mixamorig|bip0?1|valvebiped)[_\s]*", "", name, flags=re.IGNORECASE)
    return re.sub(r"[^a-z0-9]", "", name.lower())


def _aliases() -> dict[str, str]:
    a: dict[str, str] = {n.lower(): n for n in JOINT_NAMES}
    a.update({"pelvis": "hips", "hip": "hips", "spine1": "chest", "spine2": "upperChest",
              "spine3": "upperChest", "neck1": "neck"})
    for side, pre in (("left", ("left", "l")), ("right", ("right", "r"))):
        for p in pre:
            a.update({
                f"{p}shoulder": f"{side}Shoulder", f"{p}collar": f"{side}Shoulder",
                f"{p}clavicle": f"{side}Shoulder",
                f"{p}arm": f"{side}UpperArm", f"{p}upperarm": f"{side}UpperArm",
                f"{p}shldr": f"{side}UpperArm", f"{p}humerus": f"{side}UpperArm",
                f"{p}forearm": f"{side}LowerArm", f"{p}lowerarm": f"{side}LowerArm",
                f"{p}elbow": f"{side}LowerArm",
                f"{p}hand": f"{side}Hand", f"{p}wrist": f"{side}Hand",
                f"{p}upleg": f"{side}UpperLeg", f"{p}upperleg": f"{side}UpperLeg",
                f"{p}thigh": f"{side}UpperLeg",
                f"{p}leg": f"{side}LowerLeg", f"{p}lowerleg": f"{side}LowerLeg",
                f"{p}shin": f"{side}LowerLeg", f"{p}knee": f"{side}LowerLeg",
                f"{p}foot": f"{side}Foot", f"{p}ankle": f"{side}Foot",
                f"{p}toebase": f"{side}Toes", f"{p}toe": f"{side}Toes", f"{p}toes": f"{side}Toes",
            })
            fingers = {"thumb": ("Thumb", ("Metacarpal", "Proximal", "Distal")),
                       "index": ("Index", ("Proximal", "Intermediate", "Distal")),
                       "middle": ("Middle", ("Proximal", "Intermediate", "Distal")),
                       "ring": ("Ring", ("Proximal", "Intermediate", "Distal")),
                       "pinky": ("Little", ("Proximal", "Intermediate", "Distal")),
                       "little": ("Little", ("Proximal", "Intermediate", "Distal"))}
            for key, (finger, segs) in fingers.items():
                for k, seg in enumerate(segs, start=1):
                    ours = f"{side}{finger}{seg}"
                    a[f"{p}hand{key}{k}"] = ours
                    a[f"{p}{key}{k}"] = ours
    return a


_ALIASES = _aliases()


def map_joints(file_names: tuple[str, ...] | list[str],
               joint_map: dict[str, str] | None = None) -> dict[int, int]:
    """``{our joint index: file joint index}`` by name; ``joint_map`` (file -> ours) wins."""
    explicit = {k.lower(): v for k, v in (joint_map or {}).items()}
    out: dict[int, int] = {}
    for fi, fname in enumerate(file_names):
        ours = explicit.get(fname.lower())
        if ours is None:
            ours = _ALIASES.get(_norm(fname))
        if ours is None:
            continue
        if ours not in JOINT_INDEX:
            raise ValueError(f"joint_map target {ours!r} is not an echoagent joint")
        out.setdefault(JOINT_INDEX[ours], fi)
    return out


def retarget(data: BvhData, joint_map: dict[str, str] | None = None) -> tuple[np.ndarray,
                                                                              np.ndarray]:
    """``(root_pos (T, 3), rotations (T, 52, 4))`` on our skeleton from a parsed file."""
    mapping = map_joints(data.skeleton.joint_names, joint_map)
    n = data.num_frames
    file_parents = data.skeleton.parents
    # Where the file's hierarchy agrees with ours (the joint and its parent both map, and
    # the file parent is the mapped parent) the local rotation carries over unchanged;
    # only the rest goes through global rotations.
    def same_parent(j: int, fi: int) -> bool:
        p = SKELETON.parents[j]
        return file_parents[fi] < 0 if p < 0 else mapping.get(p, -2) == file_parents[fi]

    direct = {j: fi for j, fi in mapping.items() if same_parent(j, fi)}
    glob = None
    if len(direct) < len(mapping):
        glob = global_rotations(data.rotations, data.skeleton)
    ours_glob = np.empty((n, SKELETON.num_joints, 4))
    local = np.empty_like(ours_glob)
    ident = quat_identity(n, np.float64)
    for j, p in enumerate(SKELETON.parents):
        parent_glob = ours_glob[:, p] if p >= 0 else ident
        if j in direct:
            local[:, j] = data.rotations[:, direct[j]]
        elif j in mapping:
            assert glob is not None
            local[:, j] = quat_mul(quat_conj(parent_glob), glob[:, mapping[j]])
        else:
            local[:, j] = ident
        if glob is not None:
            ours_glob[:, j] = quat_mul(parent_glob, local[:, j]) if p >= 0 else local[:, j]
    return data.root_pos, quat_canonical(local)


def read_bvh(
    path: str | Path, joint_map: dict[str, str] | None = None, scale: float | None = None
) -> MotionClip:
    """Read a BVH file onto the echoagent skeleton (see the module docstring).

    ``fps`` of the clip is the file's rate rounded to an integer; use
    ``resample.resample_clip`` to bring a 60 fps file to 30 fps.
    """
    data = read_bvh_with_skeleton(path, scale)
    root, rot = retarget(data, joint_map)
    fps = max(1, round(data.fps)) if data.frame_time > 0 else 30
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), int(fps))


__all__ = [
    "BVH_ORDER",
    "BVH_UNITS_PER_METRE",
    "BvhData",
    "continuous_euler",
    "map_joints",
    "read_bvh",
    "read_bvh_with_skeleton",
    "retarget",
    "write_bvh",
    "write_bvh_skeleton",
]
