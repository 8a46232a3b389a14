from __future__ import annotations

import re
from pathlib import Path

import bvh as pybvh
import numpy as np
import pytest

from echoagent.motion import rotations as R
from echoagent.motion.bvh import (
    continuous_euler,
    map_joints,
    read_bvh,
    read_bvh_with_skeleton,
    write_bvh,
    write_bvh_skeleton,
)
from echoagent.motion.clip import MotionClip
from echoagent.motion.fk import forward_kinematics, forward_kinematics_with_rotations
from echoagent.motion.skeleton import (
    JOINT_INDEX,
    JOINT_NAMES,
    NUM_JOINTS,
    OFFSETS,
    PARENTS,
    SKELETON,
    Skeleton,
)
from echoagent.motion.testing import random_walk_clip


def _fk(clip: MotionClip) -> np.ndarray:
    return forward_kinematics(clip.root_pos.astype(np.float64), clip.rotations.astype(np.float64))


@pytest.fixture(scope="module")
def clip() -> MotionClip:
    # Large amplitude: joints rotate far beyond +-90 degrees, so Euler branches matter.
    return random_walk_clip(90, seed=0, amplitude=2.5)


def test_fk_of_reread_file_equals_original(tmp_path: Path, clip: MotionClip) -> None:
    path = tmp_path / "a.bvh"
    write_bvh(path, clip)
    back = read_bvh(path)
    assert back.fps == 30 and back.num_frames == clip.num_frames
    np.testing.assert_allclose(_fk(back), _fk(clip), atol=1e-5)
    np.testing.assert_allclose(back.root_pos, clip.root_pos, atol=1e-6)


def test_independent_parser_agrees(tmp_path: Path) -> None:
    clip = random_walk_clip(12, seed=5, amplitude=2.5)  # the `bvh` package is slow
    path = tmp_path / "a.bvh"
    write_bvh(path, clip)
    mocap = pybvh.Bvh(path.read_text())
    names = mocap.get_joints_names()
    assert sorted(names) == sorted(JOINT_NAMES)
    assert mocap.nframes == clip.num_frames
    assert mocap.frame_time == pytest.approx(1 / 30, abs=1e-7)
    assert mocap.joint_channels("hips") == ["Xposition", "Yposition", "Zposition",
                                            "Zrotation", "Xrotation", "Yrotation"]
    assert mocap.joint_parent("hips") is None
    for name in names:
        if name != "hips":
            parent = mocap.joint_parent(name)
            assert parent is not None
            assert parent.name == JOINT_NAMES[PARENTS[JOINT_INDEX[name]]]
            assert mocap.joint_channels(name) == ["Zrotation", "Xrotation", "Yrotation"]
            np.testing.assert_allclose(mocap.joint_offset(name), OFFSETS[JOINT_INDEX[name]] * 100,
                                       atol=1e-6)
        # Channel values, read by the independent parser, are ZXY intrinsic degrees.
        ang = np.radians(np.array(
            mocap.frames_joint_channels(name, ["Zrotation", "Xrotation", "Yrotation"]),
            dtype=np.float64))
        q = R.euler_to_quat(ang, "ZXY")
        d = np.abs(np.sum(q * clip.rotations[:, JOINT_INDEX[name]], axis=-1))
        np.testing.assert_allclose(d, 1.0, atol=1e-6)
    pos = np.array(mocap.frames_joint_channels("hips", ["Xposition", "Yposition", "Zposition"]),
                   dtype=np.float64)
    np.testing.assert_allclose(pos, clip.root_pos * 100.0, atol=1e-4)  # centimetres


def test_blender_importer_conventions(tmp_path: Path, clip: MotionClip) -> None:
    path = tmp_path / "a.bvh"
    write_bvh(path, clip)
    text = path.read_text()
    lines = [ln.strip() for ln in text.splitlines()]
    assert lines[0] == "HIERARCHY" and lines[1] == "ROOT hips"
    assert text.count("{") == text.count("}")
    assert sum(ln.startswith("JOINT ") for ln in lines) == NUM_JOINTS - 1
    # One End Site per leaf joint, each with a non-zero OFFSET (Blender's bone tail).
    n_leaves = NUM_JOINTS - len({p for p in PARENTS if p >= 0})
    assert lines.count("End Site") == n_leaves
    for i, ln in enumerate(lines):
        if ln == "End Site":
            assert lines[i + 1] == "{" and lines[i + 2].startswith("OFFSET ")
            assert any(float(v) != 0 for v in lines[i + 2].split()[1:])
        if ln.startswith("OFFSET"):
            assert len(ln.split()) == 4
        if ln.startswith("CHANNELS"):
            parts = ln.split()
            assert int(parts[1]) == len(parts) - 2
    m = lines.index("MOTION")
    assert lines[m + 1] == f"Frames: {clip.num_frames}"
    assert re.fullmatch(r"Frame Time: 0\.0333333\d*", lines[m + 2])
    n_channels = 6 + 3 * (NUM_JOINTS - 1)
    data = lines[m + 3:]
    assert len(data) == clip.num_frames
    assert all(len(row.split()) == n_channels for row in data)
    # The hips rest offset is zero: position channels are absolute.
    assert lines[3] == "OFFSET 0.000000 0.000000 0.000000"


def test_write_at_60_fps_upsamples(tmp_path: Path, clip: MotionClip) -> None:
    path = tmp_path / "b.bvh"
    write_bvh(path, clip, fps=60)
    back = read_bvh(path)
    assert back.fps == 60 and back.num_frames == 2 * clip.num_frames
    assert pybvh.Bvh(path.read_text()).frame_time == pytest.approx(1 / 60, abs=1e-7)
    # Odd frames are the original frames (resample.upsample_clip's causal rule).
    np.testing.assert_allclose(_fk(back.slice(0, back.num_frames))[1::2], _fk(clip), atol=1e-5)
    # Writing at the clip's own rate is a plain write.
    write_bvh(tmp_path / "c.bvh", clip, fps=30)
    assert read_bvh(tmp_path / "c.bvh").num_frames == clip.num_frames


def test_euler_curves_are_continuous() -> None:
    t = 200
    q = R.quat_identity((t, NUM_JOINTS), np.float64)
    # Spins about Y through 4 full turns and tumbles about a tilted axis.
    q[:, 1] = R.axis_angle_to_quat(np.linspace(0, 8 * np.pi, t)[:, None] * np.array([0, 1.0, 0]))
    axis = np.array([0.3, 0.8, 0.5]) / np.linalg.norm([0.3, 0.8, 0.5])
    q[:, 2] = R.axis_angle_to_quat(np.linspace(0, 6 * np.pi, t)[:, None] * axis)
    e = continuous_euler(q, "ZXY")
    assert np.abs(np.diff(e, axis=0)).max() < np.radians(30)
    back = R.euler_to_quat(e, "ZXY")
    np.testing.assert_allclose(np.abs(np.sum(back * q, -1)), 1.0, atol=1e-9)


@pytest.mark.parametrize("order", ["XYZ", "YXZ"])
def test_reads_other_channel_orders(tmp_path: Path, clip: MotionClip, order: str) -> None:
    path = tmp_path / f"{order}.bvh"
    write_bvh_skeleton(path, SKELETON, clip.root_pos, clip.rotations, 30, order=order)
    assert f"Channels 3 {order[0]}rotation".lower() in path.read_text().lower()
    np.testing.assert_allclose(_fk(read_bvh(path)), _fk(clip), atol=1e-5)


def _mixamo_skeleton() -> tuple[Skeleton, dict[str, str]]:
    """A Mixamo-named skeleton, 10% larger, with an extra spine joint and no fingers."""
    rename = {"hips": "mixamorig:Hips", "spine": "mixamorig:Spine", "chest": "mixamorig:Spine1",
              "upperChest": "mixamorig:Spine2", "neck": "mixamorig:Neck",
              "head": "mixamorig:Head"}
    for side, s in (("left", "Left"), ("right", "Right")):
        rename.update({f"{side}Shoulder": f"mixamorig:{s}Shoulder",
                       f"{side}UpperArm": f"mixamorig:{s}Arm",
                       f"{side}LowerArm": f"mixamorig:{s}ForeArm",
                       f"{side}Hand": f"mixamorig:{s}Hand",
                       f"{side}IndexProximal": f"mixamorig:{s}HandIndex1",
                       f"{side}UpperLeg": f"mixamorig:{s}UpLeg",
                       f"{side}LowerLeg": f"mixamorig:{s}Leg",
                       f"{side}Foot": f"mixamorig:{s}Foot",
                       f"{side}Toes": f"mixamorig:{s}ToeBase"})
    names, parents, offsets = [], [], []
    index: dict[str, int] = {}
    for j, n in enumerate(JOINT_NAMES):
        if n not in rename:
            continue
        p = PARENTS[j]
        parent_name = JOINT_NAMES[p] if p >= 0 else None
        off = OFFSETS[j] * 1.1
        if n == "neck":  # an extra joint between upperChest and neck: half the neck offset
            names.append("mixamorig:Neck0")
            parents.append(index[rename["upperChest"]])
            offsets.append(off / 2)
            index["mixamorig:Neck0"] = len(names) - 1
            parent_name = None
            names.append(rename[n])
            parents.append(index["mixamorig:Neck0"])
            offsets.append(off / 2)
        else:
            names.append(rename[n])
            parents.append(-1 if parent_name is None else index[rename[parent_name]])
            offsets.append(off)
        index[rename[n]] = len(names) - 1
    return Skeleton(tuple(names), tuple(parents), np.array(offsets)), rename


def test_reads_mixamo_style_file(tmp_path: Path) -> None:
    skel, rename = _mixamo_skeleton()
    rng = np.random.default_rng(3)
    t = 20
    q_file = R.quat_normalize(rng.normal(size=(t, skel.num_joints, 4)) * [4, 1, 1, 1])
    extra = skel.index("mixamorig:Neck0")
    root = rng.normal(size=(t, 3)) * 0.2 + [0, 1.0, 0]
    path = tmp_path / "mixamo.bvh"
    write_bvh_skeleton(path, skel, root, q_file, 30)
    data = read_bvh_with_skeleton(path)
    assert data.scale == 0.01  # centimetres detected despite the 10% larger character
    np.testing.assert_allclose(data.root_pos, root, atol=1e-6)
    clip = read_bvh(path)
    mapping = map_joints(skel.joint_names)
    assert len(mapping) == len(rename)
    # Every mapped joint has the file's global rotation (same T-pose rest): bone directions
    # in the world agree, including the neck below the extra joint.
    _, g_file = forward_kinematics_with_rotations(root, q_file, skel)
    _, g_ours = forward_kinematics_with_rotations(clip.root_pos.astype(np.float64),
                                                  clip.rotations.astype(np.float64))
    for ours, fi in mapping.items():
        d = np.abs(np.sum(g_file[:, fi] * g_ours[:, ours], -1))
        np.testing.assert_allclose(d, 1.0, atol=1e-5)
    # The extra joint's rotation is folded into the neck's local rotation.
    neck = JOINT_INDEX["neck"]
    expected = R.quat_mul(q_file[:, extra], q_file[:, skel.index("mixamorig:Neck")])
    np.testing.assert_allclose(np.abs(np.sum(clip.rotations[:, neck] * expected, -1)), 1.0,
                               atol=1e-5)
    # Joints the file lacks stay at identity.
    thumb = JOINT_INDEX["leftThumbProximal"]
    np.testing.assert_allclose(np.abs(clip.rotations[:, thumb, 0]), 1.0, atol=1e-6)
    # An explicit joint_map overrides the aliases.
    clip2 = read_bvh(path, joint_map={"mixamorig:Neck0": "neck", "mixamorig:Neck": "head"})
    assert not np.allclose(np.abs(clip2.rotations[:, neck, 0]), np.abs(clip.rotations[:, neck, 0]))
    with pytest.raises(ValueError):
        read_bvh(path, joint_map={"mixamorig:Neck": "noSuchJoint"})


def test_malformed_files_raise(tmp_path: Path) -> None:
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
                   "}\nMOTION\nFrames: 2\nFrame Time: 0.033333\n1 2 3\n")
    with pytest.raises(ValueError, match="values"):
        read_bvh_with_skeleton(bad)
    bad.write_text("MOTION\nFrames: 0\nFrame Time: 0.1\n")
    with pytest.raises(ValueError):
        read_bvh_with_skeleton(bad)
