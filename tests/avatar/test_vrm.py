"""The default avatar and the test models: valid glTF (Khronos validator), a humanoid that
reproduces our FK, skinning that follows the bones, face morphs that move the face."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from echoagent.avatar import fixtures
from echoagent.avatar.bones import MIXAMO_BONES, VRM0_BONES
from echoagent.avatar.gltf import accessor_array, read_glb
from echoagent.avatar.vrm import MIXAMO_ARM_DOWN, PRESETS, build_model, default_vrm_path
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.fk import forward_kinematics, forward_kinematics_with_rotations
from echoagent.motion.rotations import quat_conj, quat_mul, quat_to_matrix
from echoagent.motion.skeleton import (
    FINGER_JOINTS,
    HIPS_HEIGHT,
    JOINT_INDEX,
    JOINT_NAMES,
    NUM_JOINTS,
)

from .conftest import issues


def _doc(data: bytes) -> tuple[dict[str, Any], bytes]:
    return read_glb(data)


def _trs(node: dict[str, Any], rotation: np.ndarray | None = None,
         translation: np.ndarray | None = None) -> np.ndarray:
    """A node's local matrix; ``rotation`` is (x, y, z, w) like glTF."""
    t = np.asarray(node.get("translation", [0, 0, 0]) if translation is None else translation, float)
    q = np.asarray(node.get("rotation", [0, 0, 0, 1]) if rotation is None else rotation, float)
    s = np.asarray(node.get("scale", [1, 1, 1]), float)
    m = np.eye(4)
    m[:3, :3] = quat_to_matrix(np.array([q[3], q[0], q[1], q[2]])) * s
    m[:3, 3] = t
    return m


def _world(doc: dict[str, Any], rotations: dict[int, np.ndarray] | None = None,
           translations: dict[int, np.ndarray] | None = None) -> dict[int, np.ndarray]:
    """World matrices of every node (scene graph walk, with optional local overrides)."""
    rotations, translations = rotations or {}, translations or {}
    out: dict[int, np.ndarray] = {}

    def walk(i: int, parent: np.ndarray) -> None:
        out[i] = parent @ _trs(doc["nodes"][i], rotations.get(i), translations.get(i))
        for c in doc["nodes"][i].get("children", []):
            walk(c, out[i])

    for root in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        walk(root, np.eye(4))
    return out


def _wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


# -- validity ---------------------------------------------------------------------------

MODELS = {
    "default.vrm": fixtures.vrm1_model,
    "vrm0.vrm": fixtures.vrm0_model,
    "mixamo.glb": fixtures.mixamo_glb,
    "plain.glb": fixtures.plain_glb,
    "no-fingers-no-expressions.vrm": fixtures.vrm_without_fingers_or_expressions,
}


@pytest.mark.parametrize("name", list(MODELS))
def test_models_pass_the_khronos_validator(gltf_validate, name: str) -> None:
    report = gltf_validate(MODELS[name](), name)
    found = issues(report)
    # VRM 0.x's extension is called "VRM", which breaks glTF's PREFIX_name convention:
    # the validator warns about the name (and only the name). Everything else is clean.
    expected = [("INVALID_EXTENSION_NAME_FORMAT", "/extensionsUsed/0")] if name == "vrm0.vrm" else []
    assert report["issues"]["numErrors"] == 0, found
    assert found == expected
    info = report["info"]
    assert info["totalVertexCount"] > 8000 and info["animationCount"] == 0
    assert info["hasSkins"] and info["hasMorphTargets"] == (name != "no-fingers-no-expressions.vrm")


def test_the_validator_catches_a_broken_file(gltf_validate) -> None:
    """The validator test is able to fail: a GLB with an out-of-range accessor."""
    data = bytearray(fixtures.plain_glb())
    doc, blob = _doc(bytes(data))
    doc["accessors"][0]["count"] *= 1000
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    import struct

    broken = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(text) + 8 + len(blob)) + struct.pack("<I", len(text)) \
        + b"JSON" + text + struct.pack("<I", len(blob)) + b"BIN\0" + blob
    assert gltf_validate(broken, "broken.glb")["issues"]["numErrors"] > 0


def test_shipped_default_vrm_is_what_the_code_builds() -> None:
    shipped = default_vrm_path().read_bytes()
    rebuilt = build_model()
    a_doc, a_bin = _doc(shipped)
    b_doc, b_bin = _doc(rebuilt)
    assert a_doc == b_doc, "default.vrm is stale: run `echoagent avatar export --rebuild`"
    for i in range(len(a_doc["accessors"])):
        np.testing.assert_allclose(accessor_array(a_doc, a_bin, i).astype(float),
                                   accessor_array(b_doc, b_bin, i).astype(float), atol=1e-6)


def test_vrm_meta_expressions_and_morphs() -> None:
    doc, blob = _doc(default_vrm_path().read_bytes())
    assert doc["extensionsUsed"] == ["VRMC_vrm"]
    vrm = doc["extensions"]["VRMC_vrm"]
    assert vrm["specVersion"] == "1.0"
    meta = vrm["meta"]
    assert meta["licenseUrl"] == "https://vrm.dev/licenses/1.0/" and meta["authors"] == ["echoagent"]
    assert meta["name"] and meta["allowRedistribution"] is True
    presets, custom = vrm["expressions"]["preset"], vrm["expressions"]["custom"]
    assert set(presets) == {"aa", "ih", "ou", "ee", "oh", "blink", "blinkLeft", "blinkRight", "happy",
                            "angry", "sad", "relaxed", "surprised", "lookUp", "lookDown", "lookLeft",
                            "lookRight", "neutral"}
    assert list(custom) == list(ARKIT_BLENDSHAPES)  # perfect sync
    face_node = next(i for i, n in enumerate(doc["nodes"]) if n.get("name") == "Face")
    face_mesh = doc["meshes"][doc["nodes"][face_node]["mesh"]]
    assert face_mesh["extras"]["targetNames"] == list(ARKIT_BLENDSHAPES)
    for name, e in custom.items():
        assert e["morphTargetBinds"] == [{"node": face_node, "index": ARKIT_BLENDSHAPES.index(name), "weight": 1.0}]
    assert {b["index"] for b in presets["aa"]["morphTargetBinds"]} == {ARKIT_BLENDSHAPES.index("jawOpen")}
    assert len(presets["happy"]["morphTargetBinds"]) == len(PRESETS["happy"])
    assert vrm["lookAt"]["type"] == "expression"


def _face(data: bytes) -> tuple[np.ndarray, dict[str, np.ndarray], list[str]]:
    doc, blob = _doc(data)
    mesh = next(m for m in doc["meshes"] if m["name"] == "Face")
    prim = mesh["primitives"][0]
    base = accessor_array(doc, blob, prim["attributes"]["POSITION"]).astype(float)
    morphs = {n: accessor_array(doc, blob, t["POSITION"]).astype(float)
              for n, t in zip(mesh["extras"]["targetNames"], prim["targets"], strict=True)}
    return base, morphs, mesh["extras"]["targetNames"]


def test_face_morphs_move_the_face_the_way_their_names_say() -> None:
    base, morphs, _ = _face(default_vrm_path().read_bytes())
    moved = {n: np.linalg.norm(d, axis=1) for n, d in morphs.items()}
    for name in ARKIT_BLENDSHAPES:
        assert moved[name].max() > 1e-3, f"{name} does not move anything"
    # visible: mouth/jaw/lips, eyes, brows, cheeks move by millimetres
    for name in ("jawOpen", "mouthSmileLeft", "mouthFunnel", "mouthPucker", "eyeBlinkLeft",
                 "eyeLookUpLeft", "eyeWideLeft", "eyeSquintLeft", "browInnerUp", "browDownLeft",
                 "cheekPuff", "mouthLowerDownLeft", "tongueOut"):
        assert moved[name].max() > 3e-3, f"{name} moves only {moved[name].max() * 1000:.1f} mm"
    # directions: the jaw opens down, a left blink closes a lid on the +X (left) side
    jaw = morphs["jawOpen"]
    assert jaw[:, 1].min() < -0.02 and jaw[:, 1].max() < 1e-3
    blink = morphs["eyeBlinkLeft"]
    lids = np.linalg.norm(blink, axis=1) > 1e-4
    assert np.all(base[lids, 0] > 0) and blink[lids, 1].mean() < 0
    blink_r = morphs["eyeBlinkRight"]
    assert np.all(base[np.linalg.norm(blink_r, axis=1) > 1e-4, 0] < 0)
    smile = morphs["mouthSmileLeft"]
    up = smile[:, 1] > 1e-3
    assert np.all(base[up, 0] > 0), "a left smile raises the left corner only"
    assert morphs["browInnerUp"][:, 1].max() > 5e-3
    look_out = morphs["eyeLookOutLeft"]
    eye = np.flatnonzero(np.linalg.norm(look_out, axis=1) > 1e-4)
    front = eye[base[eye, 2] > np.median(base[eye, 2])]  # the iris half of the eyeball
    assert np.all(base[eye, 0] > 0) and look_out[front, 0].mean() > 1e-3  # the left eye turns to +X


# -- humanoid and skinning ------------------------------------------------------------------

def _joint_nodes(doc: dict[str, Any]) -> dict[str, int]:
    return {b: v["node"] for b, v in doc["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"].items()}


def _random_pose(seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    axis = rng.normal(size=(3, NUM_JOINTS, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    ang = rng.uniform(-1.2, 1.2, size=(3, NUM_JOINTS, 1))
    q = np.concatenate([np.cos(ang / 2), np.sin(ang / 2) * axis], axis=-1)
    root = np.array([[0.1, HIPS_HEIGHT, -0.2], [0.0, 0.9, 0.3], [-0.4, 1.0, 0.0]])
    return root, q


def test_vrm_rest_pose_and_our_rotations_reproduce_our_fk(generated_clip) -> None:
    """Rotations copied onto the VRM's humanoid nodes (as a three-vrm normalized rig does)
    put every joint where our FK does, for a generated motion and for wild random poses."""
    doc, _ = _doc(default_vrm_path().read_bytes())
    nodes = _joint_nodes(doc)
    assert sorted(nodes) == sorted(JOINT_NAMES)
    rest = _world(doc)
    ours_rest = forward_kinematics(np.array([0.0, HIPS_HEIGHT, 0.0]), np.tile([1.0, 0, 0, 0], (NUM_JOINTS, 1)))
    for name, j in JOINT_INDEX.items():
        np.testing.assert_allclose(rest[nodes[name]][:3, 3], ours_rest[j], atol=1e-6)
        np.testing.assert_allclose(rest[nodes[name]][:3, :3], np.eye(3), atol=1e-9)  # T-pose, identity
    root, q = _random_pose(1)
    clip_root = generated_clip.root_pos[::5].astype(float)
    clip_rot = generated_clip.rotations[::5].astype(float)
    for r, rot in [*zip(root, q, strict=True), *zip(clip_root, clip_rot, strict=True)]:
        want = forward_kinematics(r, rot)
        world = _world(doc, {nodes[n]: _wxyz_to_xyzw(rot[j]) for n, j in JOINT_INDEX.items()},
                       {nodes["hips"]: r})
        got = np.array([world[nodes[n]][:3, 3] for n in JOINT_NAMES])
        np.testing.assert_allclose(got, want, atol=1e-6)


def _skin_mesh(doc: dict[str, Any], blob: bytes, mesh_name: str, world: dict[int, np.ndarray]) -> np.ndarray:
    node = next(n for n in doc["nodes"] if n.get("name") == mesh_name)
    skin = doc["skins"][node["skin"]]
    prim = doc["meshes"][node["mesh"]]["primitives"][0]
    pos = accessor_array(doc, blob, prim["attributes"]["POSITION"]).astype(float)
    joints = accessor_array(doc, blob, prim["attributes"]["JOINTS_0"]).astype(int)
    weights = accessor_array(doc, blob, prim["attributes"]["WEIGHTS_0"]).astype(float)
    ibm = accessor_array(doc, blob, skin["inverseBindMatrices"]).astype(float).reshape(-1, 4, 4).transpose(0, 2, 1)
    mats = np.stack([world[n] @ ibm[k] for k, n in enumerate(skin["joints"])])
    homo = np.concatenate([pos, np.ones((len(pos), 1))], axis=1)
    out = np.zeros_like(pos)
    for k in range(4):
        out += weights[:, k:k + 1] * np.einsum("nab,nb->na", mats[joints[:, k]], homo)[:, :3]
    return out


def test_skinning_follows_the_bones_with_hands_raised() -> None:
    """Skin the mesh (glTF linear blend skinning, from the file) with both arms raised: the
    hands' vertices end up around our FK hand positions, above the head."""
    doc, blob = _doc(default_vrm_path().read_bytes())
    nodes = _joint_nodes(doc)
    q = np.tile([1.0, 0.0, 0.0, 0.0], (NUM_JOINTS, 1))
    half = np.radians(80) / 2
    q[JOINT_INDEX["leftUpperArm"]] = [np.cos(half), 0, 0, np.sin(half)]  # +Z turn: the left arm goes up
    q[JOINT_INDEX["rightUpperArm"]] = [np.cos(half), 0, 0, -np.sin(half)]
    root = np.array([0.0, HIPS_HEIGHT, 0.0])
    world = _world(doc, {nodes[n]: _wxyz_to_xyzw(q[j]) for n, j in JOINT_INDEX.items()}, {nodes["hips"]: root})
    skinned = _skin_mesh(doc, blob, "Body", world)
    fk = forward_kinematics(root, q)
    head_top = _skin_mesh(doc, blob, "Face", world)[:, 1].max()
    node = next(n for n in doc["nodes"] if n.get("name") == "Body")
    prim = doc["meshes"][node["mesh"]]["primitives"][0]
    joints = accessor_array(doc, blob, prim["attributes"]["JOINTS_0"]).astype(int)
    weights = accessor_array(doc, blob, prim["attributes"]["WEIGHTS_0"]).astype(float)
    skin_joints = doc["skins"][node["skin"]]["joints"]
    for side in ("left", "right"):
        hand_slot = skin_joints.index(nodes[f"{side}Hand"])
        owned = (joints[:, 0] == hand_slot) & (weights[:, 0] > 0.9)
        assert owned.sum() > 50
        dist = np.linalg.norm(skinned[owned] - fk[JOINT_INDEX[f"{side}Hand"]], axis=1)
        assert dist.max() < 0.12, f"{side} hand vertices are {dist.max():.3f} m from the hand joint"
        assert skinned[owned, 1].min() > head_top, "hands raised above the head"
    # weights blend across the elbow: at least a whole ring of the sleeve (18 vertices
    # around) is shared by the upper and the lower arm
    up, low = skin_joints.index(nodes["leftUpperArm"]), skin_joints.index(nodes["leftLowerArm"])
    has = lambda s: ((joints == s) & (weights > 0.2)).any(axis=1)  # noqa: E731
    assert (has(up) & has(low)).sum() >= 18
    np.testing.assert_allclose(weights.sum(axis=1), 1.0, atol=1e-6)


def test_vrm0_variant_faces_minus_z_with_vrm0_names() -> None:
    doc, _ = _doc(fixtures.vrm0_model())
    vrm = doc["extensions"]["VRM"]
    bones = {b["bone"]: b["node"] for b in vrm["humanoid"]["humanBones"]}
    assert set(bones) == set(VRM0_BONES.values())
    assert "leftThumbIntermediate" in bones and "leftThumbMetacarpal" not in bones
    world = _world(doc)
    ours = forward_kinematics(np.array([0.0, HIPS_HEIGHT, 0.0]), np.tile([1.0, 0, 0, 0], (NUM_JOINTS, 1)))
    for name, j in JOINT_INDEX.items():  # turned 180 degrees about Y
        np.testing.assert_allclose(world[bones[VRM0_BONES[name]]][:3, 3], ours[j] * [-1, 1, -1], atol=1e-6)
    groups = {g["presetName"] for g in vrm["blendShapeMaster"]["blendShapeGroups"]}
    assert {"a", "i", "u", "e", "o", "blink", "blink_l", "blink_r", "joy", "angry", "sorrow", "fun"} <= groups
    custom = [g["name"] for g in vrm["blendShapeMaster"]["blendShapeGroups"] if g["presetName"] == "unknown"]
    assert set(ARKIT_BLENDSHAPES) <= set(custom)


def test_mixamo_fixture_is_an_a_pose_rig_that_retargets_to_our_fk(generated_clip) -> None:
    """Bones named mixamorig:*, an A-pose rest with bone-aligned frames, in centimetres.
    Retargeting by world-space deltas from the rest pose reproduces our joint positions."""
    doc, _ = _doc(fixtures.mixamo_glb())
    by_name = {n.get("name"): i for i, n in enumerate(doc["nodes"])}
    assert set(MIXAMO_BONES.values()) <= set(by_name)
    assert doc["nodes"][by_name["Armature"]]["scale"] == [0.01, 0.01, 0.01]
    nodes = {j: by_name[MIXAMO_BONES[j]] for j in JOINT_NAMES}
    rest = _world(doc)
    # the rest pose: the left hand 40 degrees below the shoulder line
    sh, hand = rest[nodes["leftUpperArm"]][:3, 3], rest[nodes["leftHand"]][:3, 3]
    assert np.degrees(np.arctan2(sh[1] - hand[1], hand[0] - sh[0])) == pytest.approx(np.degrees(MIXAMO_ARM_DOWN), abs=1e-4)
    # our description of that rest pose (our local rotations): upper arms turned about Z
    a_pose = np.tile([1.0, 0.0, 0.0, 0.0], (NUM_JOINTS, 1))
    h = MIXAMO_ARM_DOWN / 2
    a_pose[JOINT_INDEX["leftUpperArm"]] = [np.cos(h), 0, 0, -np.sin(h)]
    a_pose[JOINT_INDEX["rightUpperArm"]] = [np.cos(h), 0, 0, np.sin(h)]
    _, g_rest = forward_kinematics_with_rotations(np.zeros(3), a_pose)
    w_rest = {j: _matrix_to_quat(rest[nodes[j]][:3, :3] / np.linalg.norm(rest[nodes[j]][:3, 0])) for j in JOINT_NAMES}
    for r, rot in zip(generated_clip.root_pos[::6].astype(float), generated_clip.rotations[::6].astype(float), strict=True):
        _, g = forward_kinematics_with_rotations(r, rot)
        target = {j: quat_mul(quat_mul(g[JOINT_INDEX[j]], quat_conj(g_rest[JOINT_INDEX[j]])), w_rest[j]) for j in JOINT_NAMES}
        local: dict[int, np.ndarray] = {}
        for j in JOINT_NAMES:
            parent = _parent_joint(j)
            q_parent = target[parent] if parent else np.array([1.0, 0, 0, 0])
            local[nodes[j]] = _wxyz_to_xyzw(quat_mul(quat_conj(q_parent), target[j]))
        world = _world(doc, local, {nodes["hips"]: r * 100.0})
        got = np.array([world[nodes[j]][:3, 3] for j in JOINT_NAMES])
        np.testing.assert_allclose(got, forward_kinematics(r, rot), atol=1e-5)


def _parent_joint(name: str) -> str | None:
    from echoagent.motion.skeleton import PARENTS

    p = PARENTS[JOINT_INDEX[name]]
    return None if p < 0 else JOINT_NAMES[p]


def _matrix_to_quat(m: np.ndarray) -> np.ndarray:
    from echoagent.motion.rotations import matrix_to_quat

    return np.asarray(matrix_to_quat(m), dtype=float)


def test_model_without_fingers_or_expressions_and_broken_models() -> None:
    doc, _ = _doc(fixtures.vrm_without_fingers_or_expressions())
    vrm = doc["extensions"]["VRMC_vrm"]
    assert set(_joint_nodes(doc)) == set(JOINT_NAMES) - set(FINGER_JOINTS)
    assert "expressions" not in vrm and all("targets" not in p for m in doc["meshes"] for p in m["primitives"])
    doc, _ = _doc(fixtures.vrm_without_humanoid())
    assert doc["extensions"]["VRMC_vrm"]["humanoid"]["humanBones"] == {}
    with pytest.raises(ValueError, match="truncated"):
        read_glb(fixtures.truncated_vrm())
    with pytest.raises(ValueError, match="magic"):
        read_glb(b"PK\x03\x04 not a model at all")
