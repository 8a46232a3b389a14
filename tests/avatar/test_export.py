"""Exports of a recording: VRM Animation and animated GLB (valid glTF, and they carry the
recording's frames: hips translation, raised hands, face weights), BVH unchanged, and the
CLI commands around them."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import anyio
import numpy as np
import pytest
from typer.testing import CliRunner

from echoagent.avatar.export import (
    FITTED_PRESETS,
    export_recording,
    load_recording,
    preset_weights,
    vrma_bytes,
)
from echoagent.avatar.gltf import accessor_array, read_glb
from echoagent.avatar.vrm import PRESETS, default_vrm_path
from echoagent.cli import app
from echoagent.constants import FRAMES_PER_STEP, SAMPLES_PER_STEP, STEP_SECONDS
from echoagent.errors import ConfigurationError
from echoagent.generator.base import MotionChunk
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.rotations import quat_mul
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_INDEX, JOINT_NAMES, NUM_JOINTS
from echoagent.packets import Packet
from echoagent.sinks.recorder import Recorder

from .conftest import issues
from .test_vrm import _skin_mesh, _world

STEPS = 6  # 48 frames, 1.6 s
RAISED = range(16, 32)  # frames with both hands above the head


def _axis_quat(axis: tuple[float, float, float], angle: np.ndarray) -> np.ndarray:
    a = np.asarray(axis, dtype=np.float64)
    half = np.asarray(angle, dtype=np.float64)[..., None] / 2
    return np.concatenate([np.cos(half), np.sin(half) * a], axis=-1)


def _motion(frames: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A walk forward with a sway, hands raised over RAISED, speech-like mouth and blinks."""
    t = np.arange(frames) / 30.0
    root = np.stack([0.05 * np.sin(2 * t), HIPS_HEIGHT + 0.02 * np.sin(5 * t), 0.3 * t], axis=1)
    rot = np.tile([1.0, 0.0, 0.0, 0.0], (frames, NUM_JOINTS, 1))
    rot[:, JOINT_INDEX["spine"]] = _axis_quat((0, 1, 0), 0.3 * np.sin(3 * t))
    rot[:, JOINT_INDEX["head"]] = _axis_quat((1, 0, 0), 0.2 * np.sin(4 * t))
    up = np.zeros(frames)
    up[list(RAISED)] = np.radians(80)
    rot[:, JOINT_INDEX["leftUpperArm"]] = quat_mul(_axis_quat((0, 0, 1), up),
                                                   _axis_quat((1, 0, 0), 0.1 * np.sin(t)))
    rot[:, JOINT_INDEX["rightUpperArm"]] = _axis_quat((0, 0, 1), -up)
    rot[:, JOINT_INDEX["leftLowerArm"]] = _axis_quat((0, 1, 0), 0.4 + 0.3 * np.sin(6 * t))
    face = np.zeros((frames, len(ARKIT_BLENDSHAPES)))
    face[:, ARKIT_BLENDSHAPES.index("jawOpen")] = 0.5 + 0.45 * np.sin(9 * t)
    face[:, ARKIT_BLENDSHAPES.index("mouthFunnel")] = 0.3 * (1 + np.cos(7 * t)) / 2
    face[::12, ARKIT_BLENDSHAPES.index("eyeBlinkLeft")] = 1.0
    face[:, ARKIT_BLENDSHAPES.index("mouthSmileRight")] = 0.25
    return root, rot, face


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, tuple[np.ndarray, ...]]:
    """A real recording directory, written by the `Recorder` sink (with a flush, so what
    the files hold is what was finally played, as a live session leaves it)."""
    out = tmp_path_factory.mktemp("rec")
    root, rot, face = _motion(STEPS * FRAMES_PER_STEP)

    def packet(seq: int, r: np.ndarray, q: np.ndarray, f: np.ndarray) -> Packet:
        s = slice(seq * FRAMES_PER_STEP, (seq + 1) * FRAMES_PER_STEP)
        chunk = MotionChunk(r[s].astype(np.float32), q[s].astype(np.float32), f[s].astype(np.float32))
        return Packet(seq, seq * STEP_SECONDS, np.zeros(SAMPLES_PER_STEP, np.float32), chunk)

    async def run() -> None:
        rec = Recorder(out)
        for seq in range(4):  # packets 2 and 3 are taken back by a flush, then replaced
            await rec.on_packet(packet(seq, root + (0.5 if seq >= 2 else 0.0), rot, face * 0.1))
        await rec.on_flush(2)
        for seq in range(2, STEPS):
            await rec.on_packet(packet(seq, root, rot, face))
        await rec.close()

    # the first two packets carry a scaled face: the expected face is what was played
    played_face = face.copy()
    played_face[: 2 * FRAMES_PER_STEP] *= 0.1
    anyio.run(run)
    return out, (root, rot, played_face)


def _same_rotation(a: np.ndarray, b: np.ndarray, atol: float) -> None:
    """Quaternions equal up to sign."""
    dot = np.abs(np.sum(np.asarray(a) * np.asarray(b), axis=-1))
    np.testing.assert_allclose(dot, 1.0, atol=atol)


def test_a_recording_reads_back_at_30_fps_with_its_played_frames(recording) -> None:
    path, (root, rot, face) = recording
    rec = load_recording(path)
    assert rec.num_frames == STEPS * FRAMES_PER_STEP and rec.fps == 30
    np.testing.assert_allclose(rec.root_pos, root, atol=2e-6)
    _same_rotation(rec.rotations, rot, atol=1e-6)
    np.testing.assert_allclose(rec.face, face, atol=6e-5)  # face.csv keeps 4 decimals
    np.testing.assert_allclose(rec.times[:3], [0, 1 / 30, 2 / 30])


def _sampler(doc: dict[str, Any], blob: bytes, node: int, path: str) -> tuple[np.ndarray, np.ndarray]:
    anim = doc["animations"][0]
    (ch,) = [c for c in anim["channels"] if c["target"] == {"node": node, "path": path}]
    s = anim["samplers"][ch["sampler"]]
    assert s["interpolation"] == "LINEAR"
    return accessor_array(doc, blob, s["input"]).ravel(), accessor_array(doc, blob, s["output"])


def test_vrma_carries_the_recordings_hips_rotations_and_face(recording, gltf_validate) -> None:
    path, (root, rot, face) = recording
    out = export_recording(path, "vrma", path.parent / "talk.vrma")
    data = out.read_bytes()
    report = gltf_validate(data, "talk.vrma")
    assert report["issues"]["numErrors"] == 0 and issues(report) == [], issues(report)
    assert report["info"]["animationCount"] == 1
    doc, blob = read_glb(data)
    assert doc["extensionsUsed"] == ["VRMC_vrm_animation"]
    ext = doc["extensions"]["VRMC_vrm_animation"]
    assert ext["specVersion"] == "1.0"
    bones = {b: v["node"] for b, v in ext["humanoid"]["humanBones"].items()}
    assert sorted(bones) == sorted(JOINT_NAMES)
    # the rest pose is the VRM T-pose: identity rotations, no scale anywhere, metres
    assert all("rotation" not in n and "scale" not in n for n in doc["nodes"])
    rest = _world(doc)
    ours = forward_kinematics(np.array([0.0, HIPS_HEIGHT, 0.0]), np.tile([1.0, 0, 0, 0], (NUM_JOINTS, 1)))
    for name, j in JOINT_INDEX.items():
        np.testing.assert_allclose(rest[bones[name]][:3, 3], ours[j], atol=1e-6)
    # hips translation: the recording's root, keyed at n / 30 s
    times, hips = _sampler(doc, blob, bones["hips"], "translation")
    np.testing.assert_allclose(times, np.arange(len(root)) / 30, atol=1e-6)
    np.testing.assert_allclose(hips, root, atol=2e-6)
    # only the hips have a translation track among the bones; every bone has a rotation
    translated = {c["target"]["node"] for c in doc["animations"][0]["channels"]
                  if c["target"]["path"] == "translation"}
    assert translated & set(bones.values()) == {bones["hips"]}
    keys = {}
    for name, j in JOINT_INDEX.items():
        _, q = _sampler(doc, blob, bones[name], "rotation")  # x y z w
        _same_rotation(q[:, [3, 0, 1, 2]], rot[:, j], atol=1e-6)
        keys[bones[name]] = q
    # posed through the file's own scene graph, the hands are above the head while raised
    for n in (RAISED.start + 2, RAISED.stop - 2):
        world = _world(doc, {node: q[n] for node, q in keys.items()}, {bones["hips"]: hips[n]})
        head = world[bones["head"]][:3, 3]
        for side in ("left", "right"):
            hand = world[bones[f"{side}Hand"]][:3, 3]
            assert hand[1] > head[1] + 0.2, f"frame {n}: {side} hand at {hand[1]:.2f} m, head {head[1]:.2f}"
    world = _world(doc, {node: q[0] for node, q in keys.items()}, {bones["hips"]: hips[0]})
    assert world[bones["leftHand"]][1, 3] < world[bones["head"]][1, 3]  # before: arms out
    # expressions: the 52 ARKit names as custom expressions, weight = translation x
    custom = ext["expressions"]["custom"]
    assert list(custom) == list(ARKIT_BLENDSHAPES) and "preset" not in ext["expressions"]
    for k, name in enumerate(ARKIT_BLENDSHAPES):
        _, xyz = _sampler(doc, blob, custom[name]["node"], "translation")
        np.testing.assert_allclose(xyz[:, 0], face[:, k], atol=6e-5)
        assert not xyz[:, 1:].any()
    jaw = ARKIT_BLENDSHAPES.index("jawOpen")
    assert np.ptp(face[:, jaw]) > 0.5  # the test's mouth really moves


def test_vrma_with_preset_expressions(recording, gltf_validate) -> None:
    path, (_, _, face) = recording
    data = vrma_bytes(load_recording(path), expressions="presets")
    report = gltf_validate(data, "presets.vrma")
    assert report["issues"]["numErrors"] == 0 and issues(report) == [], issues(report)
    doc, blob = read_glb(data)
    preset = doc["extensions"]["VRMC_vrm_animation"]["expressions"]["preset"]
    assert list(preset) == list(FITTED_PRESETS)
    assert not {"lookUp", "lookDown", "lookLeft", "lookRight"} & set(preset)  # VRMA forbids them
    _, aa = _sampler(doc, blob, preset["aa"]["node"], "translation")
    _, blink = _sampler(doc, blob, preset["blinkLeft"]["node"], "translation")
    jaw = face[:, ARKIT_BLENDSHAPES.index("jawOpen")]
    assert np.corrcoef(aa[:, 0], jaw)[0, 1] > 0.95  # the mouth opens with the recorded jaw
    recorded = face[:, ARKIT_BLENDSHAPES.index("eyeBlinkLeft")]
    np.testing.assert_allclose(blink[::12, 0], recorded[::12], atol=0.05)  # the recorded blinks
    assert recorded[::12].max() == pytest.approx(1.0, abs=1e-4)


def test_preset_fit_recovers_known_mixes() -> None:
    face = np.zeros((4, len(ARKIT_BLENDSHAPES)))
    for shape, w in PRESETS["aa"].items():
        face[0, ARKIT_BLENDSHAPES.index(shape)] = w
    for shape, w in PRESETS["happy"].items():
        face[1, ARKIT_BLENDSHAPES.index(shape)] = 0.5 * w
    for shape, w in PRESETS["ou"].items():
        face[2, ARKIT_BLENDSHAPES.index(shape)] = w
    face[2, ARKIT_BLENDSHAPES.index("eyeBlinkRight")] = 1.0
    got = preset_weights(face)
    expect = {0: {"aa": 1.0}, 1: {"happy": 0.5}, 2: {"ou": 1.0, "blinkRight": 1.0}, 3: {}}
    for row, want in expect.items():
        for name in FITTED_PRESETS:
            assert got[name][row] == pytest.approx(want.get(name, 0.0), abs=0.02), (row, name)
    with pytest.raises(ValueError, match="52"):
        preset_weights(np.zeros((3, 10)))


def test_glb_export_is_the_default_avatar_moving(recording, gltf_validate) -> None:
    path, (root, rot, face) = recording
    data = export_recording(path, "glb", path.parent / "talk.glb").read_bytes()
    report = gltf_validate(data, "talk.glb")
    assert report["issues"]["numErrors"] == 0 and issues(report) == [], issues(report)
    info = report["info"]
    assert info["animationCount"] == 1 and info["hasSkins"] and info["hasMorphTargets"]
    doc, blob = read_glb(data)
    assert "extensionsUsed" not in doc  # plain glTF: opens in any glTF tool
    by_name = {n.get("name"): i for i, n in enumerate(doc["nodes"])}
    _, hips = _sampler(doc, blob, by_name["hips"], "translation")
    np.testing.assert_allclose(hips, root, atol=2e-6)
    _, weights = _sampler(doc, blob, by_name["Face"], "weights")
    np.testing.assert_allclose(weights.reshape(len(root), -1), face, atol=6e-5)
    face_mesh = doc["meshes"][doc["nodes"][by_name["Face"]]["mesh"]]
    assert face_mesh["extras"]["targetNames"] == list(ARKIT_BLENDSHAPES)
    # skin the body at a raised frame with the file's own keys: hand vertices over the head
    n = RAISED.start + 4
    local = {}
    for name in JOINT_NAMES:
        _, q = _sampler(doc, blob, by_name[name], "rotation")
        local[by_name[name]] = q[n]
    world = _world(doc, local, {by_name["hips"]: hips[n]})
    body = _skin_mesh(doc, blob, "Body", world)
    rest_face = _skin_mesh(doc, blob, "Face", _world(doc, {}, {by_name["hips"]: hips[n]}))
    top_of_head = rest_face[:, 1].max()
    hand_y = [world[by_name[f"{s}Hand"]][1, 3] for s in ("left", "right")]
    assert min(hand_y) > top_of_head
    assert body[:, 1].max() > top_of_head + 0.15  # the skinned arms reach above the head


def test_bvh_export_is_the_recordings_motion_bvh(recording) -> None:
    path, _ = recording
    out = export_recording(path, "bvh", path.parent / "talk.bvh")
    assert out.read_bytes() == (path / "motion.bvh").read_bytes()


def test_bad_recordings_and_targets_get_clear_errors(recording, tmp_path: Path) -> None:
    path, _ = recording
    with pytest.raises(ConfigurationError, match="does not exist"):
        load_recording(tmp_path / "nope")
    with pytest.raises(ConfigurationError, match="no motion.bvh"):
        load_recording(tmp_path)
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "motion.bvh").write_bytes((path / "motion.bvh").read_bytes())
    lines = (path / "face.csv").read_text().splitlines()
    (broken / "face.csv").write_text("\n".join(lines[:10]) + "\n")
    with pytest.raises(ConfigurationError, match="incomplete"):
        load_recording(broken)
    (broken / "face.csv").write_text("time,jawOpen\n0,0.5\n")
    with pytest.raises(ConfigurationError, match="not a face.csv"):
        load_recording(broken)
    (broken / "face.csv").write_bytes((path / "face.csv").read_bytes())
    (broken / "motion.bvh").write_text("HIERARCHY\nROOT hips\n{\n")
    with pytest.raises(ConfigurationError, match="no frames"):
        load_recording(broken)
    whole = (path / "motion.bvh").read_bytes()
    lines = whole.decode().splitlines()
    motion_at = lines.index("MOTION") + 3
    lines[motion_at + 5] = " ".join(["nan"] * len(lines[motion_at + 5].split()))
    (broken / "motion.bvh").write_text("\n".join(lines) + "\n")
    with pytest.raises(ConfigurationError, match="non-finite"):
        load_recording(broken)
    (broken / "motion.bvh").write_bytes(whole[: len(whole) * 3 // 4])  # cut off mid-motion
    with pytest.raises(ConfigurationError, match="motion.bvh"):
        load_recording(broken)
    existing = tmp_path / "taken.vrma"
    existing.write_bytes(b"keep me")
    with pytest.raises(ConfigurationError, match="exists"):
        export_recording(path, "vrma", existing)
    assert existing.read_bytes() == b"keep me"
    with pytest.raises(ConfigurationError, match="vrma, glb, bvh"):
        export_recording(path, "fbx", tmp_path / "x.fbx")


def test_cli_export_and_avatar_export(recording, tmp_path: Path, gltf_validate) -> None:
    path, _ = recording
    runner = CliRunner()
    vrma = tmp_path / "cli.vrma"
    res = runner.invoke(app, ["export", str(path), "--format", "vrma", "--out", str(vrma)])
    assert res.exit_code == 0, res.output
    assert read_glb(vrma.read_bytes())[0]["extensionsUsed"] == ["VRMC_vrm_animation"]
    res = runner.invoke(app, ["export", str(path), "--format", "vrma", "--out", str(vrma)])
    assert res.exit_code == 2 and "exists" in res.output
    res = runner.invoke(app, ["export", str(path), "--format", "glb"])  # default name in the recording
    assert res.exit_code == 0, res.output
    assert (path / "motion.glb").is_file()
    res = runner.invoke(app, ["export", str(tmp_path / "missing"), "--format", "vrma"])
    assert res.exit_code == 2 and "does not exist" in res.output
    res = runner.invoke(app, ["export", str(path), "--format", "bvh"])  # it is motion.bvh
    assert res.exit_code == 2 and "--out" in res.output
    res = runner.invoke(app, ["export", str(path), "--format", "fbx"])
    assert res.exit_code == 2 and "vrma, glb, bvh" in res.output
    # the default avatar as VRM 1.0: the shipped file, valid
    out = tmp_path / "default.vrm"
    res = runner.invoke(app, ["avatar", "export", str(out)])
    assert res.exit_code == 0, res.output
    assert out.read_bytes() == default_vrm_path().read_bytes()
    doc, _ = read_glb(out.read_bytes())
    assert doc["extensions"]["VRMC_vrm"]["specVersion"] == "1.0"
    report = gltf_validate(out.read_bytes(), "default.vrm")
    assert report["issues"]["numErrors"] == 0 and issues(report) == []
    res = runner.invoke(app, ["avatar", "export", str(out)])
    assert res.exit_code == 2 and "exists" in res.output
    res = runner.invoke(app, ["avatar", "export", str(tmp_path / "m.glb"), "--flavour", "mixamo"])
    assert res.exit_code == 0, res.output
    assert "mixamorig:Hips" in json.dumps(read_glb((tmp_path / "m.glb").read_bytes())[0]["nodes"])
    res = runner.invoke(app, ["avatar", "fixtures", str(tmp_path / "models")])
    assert res.exit_code == 0, res.output
    from echoagent.avatar.fixtures import FIXTURES

    assert sorted(p.name for p in (tmp_path / "models").iterdir()) == sorted(FIXTURES)
    assert (tmp_path / "models" / "default.vrm").read_bytes() == default_vrm_path().read_bytes()


def test_without_pygltflib_the_default_avatar_reads_and_glTF_exports_say_what_to_install(
        recording, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The base install (no ``avatar`` extra) reads the shipped default.vrm and copies it;
    only building models and glTF exports need pygltflib, and they say so."""
    import sys

    monkeypatch.setitem(sys.modules, "pygltflib", None)  # `import pygltflib` now fails
    path, _ = recording
    doc, _ = read_glb(default_vrm_path().read_bytes())
    assert doc["extensions"]["VRMC_vrm"]["specVersion"] == "1.0"
    runner = CliRunner()
    res = runner.invoke(app, ["avatar", "export", str(tmp_path / "d.vrm")])
    assert res.exit_code == 0, res.output
    res = runner.invoke(app, ["avatar", "export", str(tmp_path / "m.glb"), "--flavour", "mixamo"])
    assert res.exit_code == 2 and "echoagent[avatar]" in res.output
    with pytest.raises(ConfigurationError, match=r"echoagent\[avatar\]"):
        export_recording(path, "vrma", tmp_path / "x.vrma")
    assert not (tmp_path / "x.vrma").exists() and not (tmp_path / "x.vrma.part").exists()
    assert export_recording(path, "bvh", tmp_path / "x.bvh").is_file()
