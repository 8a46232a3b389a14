"""Exports of a recording a user can take to other tools: VRM Animation, animated GLB, BVH.

    rec = load_recording("echoagent-out/2026-12-19T18-00")   # the directory simulate wrote
    Path("talk.vrma").write_bytes(vrma_bytes(rec))             # plays on any VRM 1.0 model
    Path("talk.glb").write_bytes(glb_bytes(rec))               # the default avatar, moving
    export_recording("echoagent-out/...", "bvh", "talk.bvh")   # the recording's motion.bvh

A recording holds the motion as ``motion.bvh`` (60 fps: the causal 30 -> 60 fps upsampling
of `echoagent.motion.resample`, whose odd frames *are* the generated 30 fps frames, bit for
bit up to the file's six decimals) and the face as ``face.csv`` (30 fps, 52 ARKit weights).
`load_recording` reads both back at 30 fps, the rate VRM Animation recommends; frame ``n``
is keyed at ``n / 30`` s, so it lines up with ``audio.wav`` from sample 0.

**VRM Animation** (``.vrma``, the ``VRMC_vrm_animation`` 1.0 extension): a node per humanoid
bone in the VRM T-pose (our rest pose: identity rotations, metres, no scale), animated with
local rotations on every bone and a translation on the hips; a node per expression whose
translation's X is the weight. ``expressions="arkit"`` writes the 52 ARKit names as custom
expressions (lossless; models with "perfect sync" expressions, such as our default avatar,
show exactly the recorded face); ``"presets"`` writes VRM preset expressions (aa ih ou ee
oh, blinkLeft/blinkRight, happy angry sad relaxed surprised) fitted to the ARKit weights, for
models that only have presets. Not both: a model with both would show the face twice.

**GLB**: the default avatar (plain glTF, no VRM extension) with the motion as a glTF
animation (LINEAR: slerp for rotations) and the face as morph-target weights.

glTF has no ratified audio: the audio stays in the recording's ``audio.wav``.
"""

from __future__ import annotations

import csv
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.errors import ConfigurationError
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.skeleton import HIPS_HEIGHT, JOINT_NAMES, NUM_JOINTS, OFFSETS, PARENTS

F64 = npt.NDArray[np.float64]
ExportFormat = Literal["vrma", "glb", "bvh"]
ExpressionSet = Literal["arkit", "presets"]
EXPORT_FORMATS: tuple[str, ...] = ("vrma", "glb", "bvh")
EXPRESSION_SETS: tuple[str, ...] = ("arkit", "presets")

# The presets the "presets" mode fits (VRMA forbids lookUp/Down/Left/Right; "blink" would
# duplicate blinkLeft + blinkRight; "neutral" is the absence of the others).
FITTED_PRESETS: tuple[str, ...] = ("aa", "ih", "ou", "ee", "oh", "blinkLeft", "blinkRight",
                                   "happy", "angry", "sad", "relaxed", "surprised")


@dataclass(frozen=True)
class Recording:
    """A recording's played motion and face at 30 fps (what `Recorder` wrote)."""

    root_pos: F64  # (T, 3) hips position, metres
    rotations: F64  # (T, J, 4) local quaternions (w, x, y, z), our joint order
    face: F64  # (T, 52) ARKit weights in [0, 1]
    fps: int = FPS
    source: Path | None = None

    @property
    def num_frames(self) -> int:
        return int(self.root_pos.shape[0])

    @property
    def times(self) -> F64:
        """Key times in seconds: frame ``n`` at ``n / fps`` (the audio starts at 0)."""
        return np.arange(self.num_frames, dtype=np.float64) / self.fps


# -- reading a recording ----------------------------------------------------------------


def _recording_dir(path: str | Path) -> Path:
    p = Path(path)
    if p.is_file():  # a file of the recording (replay.html, motion.bvh...): its directory
        p = p.parent
    if not p.is_dir():
        raise ConfigurationError(f"recording {str(path)!r} does not exist (give the directory "
                                 "`echoagent simulate` wrote, with motion.bvh and face.csv)")
    if not (p / "motion.bvh").is_file():
        raise ConfigurationError(f"{p} has no motion.bvh: not a recording, or one with no "
                                 "played packets")
    return p


def read_face_csv(path: str | Path) -> F64:
    """``face.csv`` (a ``time`` column and the 52 ARKit names) -> ``(T, 52)`` weights."""
    p = Path(path)
    with p.open(encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ConfigurationError(f"{p} is empty")
    header = rows[0]
    missing = [n for n in ARKIT_BLENDSHAPES if n not in header]
    if header[:1] != ["time"] or missing:
        raise ConfigurationError(f"{p} is not a face.csv: it needs a time column and the 52 "
                                 f"ARKit names (missing: {', '.join(missing[:5]) or 'time'})")
    cols = [header.index(n) for n in ARKIT_BLENDSHAPES]
    out = np.zeros((len(rows) - 1, len(ARKIT_BLENDSHAPES)))
    for i, row in enumerate(rows[1:]):
        try:
            out[i] = [float(row[c]) for c in cols]
        except (IndexError, ValueError):
            raise ConfigurationError(f"{p} line {i + 2} is not {len(header)} numbers") from None
    if not np.all(np.isfinite(out)):
        raise ConfigurationError(f"{p} has non-finite weights")
    return np.clip(out, 0.0, 1.0)


def load_recording(path: str | Path) -> Recording:
    """The motion and face of a recording directory, at 30 fps.

    ``motion.bvh`` at 60 fps with twice as many frames as ``face.csv`` (what `Recorder`
    writes) gives back the generated frames exactly (its odd frames); a BVH at another rate
    is resampled to 30 fps. Without ``face.csv`` the face is neutral (zeros)."""
    from echoagent.motion.bvh import read_bvh
    from echoagent.motion.resample import resample_clip

    rec_dir = _recording_dir(path)
    try:
        clip = read_bvh(rec_dir / "motion.bvh")
    except (ValueError, IndexError, KeyError) as err:
        raise ConfigurationError(f"{rec_dir / 'motion.bvh'} is not a readable BVH: {err}") from None
    face_path = rec_dir / "face.csv"
    face = read_face_csv(face_path) if face_path.is_file() else None
    root = np.asarray(clip.root_pos, dtype=np.float64)
    rot = np.asarray(clip.rotations, dtype=np.float64)
    if clip.fps == 2 * FPS and (face is None or root.shape[0] == 2 * face.shape[0]):
        root, rot = root[1::2], rot[1::2]  # the causal upsampler's last sub-frame = frame n
    elif clip.fps != FPS:
        c = resample_clip(clip, FPS)
        root, rot = np.asarray(c.root_pos, np.float64), np.asarray(c.rotations, np.float64)
    if root.shape[0] == 0:
        raise ConfigurationError(f"{rec_dir / 'motion.bvh'} has no frames")
    if not (np.all(np.isfinite(root)) and np.all(np.isfinite(rot))):
        raise ConfigurationError(f"{rec_dir / 'motion.bvh'} has non-finite values")
    if face is None:
        face = np.zeros((root.shape[0], len(ARKIT_BLENDSHAPES)))
    elif face.shape[0] != root.shape[0]:
        raise ConfigurationError(
            f"{rec_dir}: face.csv has {face.shape[0]} frames at 30 fps, motion.bvh "
            f"{root.shape[0]}; the recording is incomplete (was it cut off while writing?)")
    rot = rot / np.linalg.norm(rot, axis=-1, keepdims=True)
    return Recording(root, rot, face, FPS, rec_dir)


# -- ARKit -> VRM presets -----------------------------------------------------------------


def preset_weights(face: npt.ArrayLike, iterations: int = 300) -> dict[str, F64]:
    """VRM preset expression weights ``(T,)`` whose mix (as our default avatar defines the
    presets, `echoagent.avatar.vrm.PRESETS`) best reproduces ``face`` ``(T, 52)``: a
    least-squares fit with every weight in [0, 1] (projected gradient; the basis is small)."""
    from echoagent.avatar.vrm import PRESETS

    f = np.asarray(face, dtype=np.float64)
    if f.ndim != 2 or f.shape[1] != len(ARKIT_BLENDSHAPES):
        raise ValueError(f"face must be (T, {len(ARKIT_BLENDSHAPES)}), got {f.shape}")
    basis = np.zeros((len(FITTED_PRESETS), len(ARKIT_BLENDSHAPES)))
    for p, name in enumerate(FITTED_PRESETS):
        for shape, amount in PRESETS[name].items():
            basis[p, ARKIT_BLENDSHAPES.index(shape)] = amount
    gram = basis @ basis.T
    step = 1.0 / float(np.linalg.eigvalsh(gram).max())
    target = f @ basis.T  # (T, P)
    w = np.clip(target / np.maximum(np.diag(gram), 1e-9), 0.0, 1.0)
    for _ in range(iterations):
        w = np.clip(w - step * (w @ gram - target), 0.0, 1.0)
    return {name: w[:, p] for p, name in enumerate(FITTED_PRESETS)}


# -- VRM Animation ---------------------------------------------------------------------------


def _xyzw(q: F64) -> F64:
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


def _continuous(q: F64) -> F64:
    """Sign-flip quaternions so every joint's track takes the short way between keys."""
    out = q.copy()
    for t in range(1, len(out)):
        flip = np.sum(out[t] * out[t - 1], axis=-1) < 0
        out[t][flip] *= -1
    return out


def vrma_bytes(rec: Recording, expressions: ExpressionSet = "arkit",
               name: str = "echoagent") -> bytes:
    """The recording as a VRM Animation file (see the module docstring)."""
    import pygltflib as g

    from echoagent.avatar.gltf import GlbBuilder

    if expressions not in EXPRESSION_SETS:
        raise ConfigurationError(f"expressions must be one of {', '.join(EXPRESSION_SETS)}, "
                                 f"got {expressions!r}")
    glb = GlbBuilder()
    bone_node: list[int] = []
    for j, joint in enumerate(JOINT_NAMES):
        t = [0.0, HIPS_HEIGHT, 0.0] if PARENTS[j] < 0 else [float(x) for x in OFFSETS[j]]
        bone_node.append(glb.add("nodes", g.Node(name=joint, translation=[round(x, 7) for x in t])))
    for j in range(NUM_JOINTS):
        if PARENTS[j] >= 0:
            glb.gltf.nodes[bone_node[PARENTS[j]]].children.append(bone_node[j])
    if expressions == "arkit":
        weights = {n: rec.face[:, k] for k, n in enumerate(ARKIT_BLENDSHAPES)}
    else:
        weights = preset_weights(rec.face)
    expr_node = {n: glb.add("nodes", g.Node(name=f"Expression_{n}")) for n in weights}
    roots = [bone_node[j] for j in range(NUM_JOINTS) if PARENTS[j] < 0]
    glb.gltf.scenes = [g.Scene(name="Scene", nodes=roots + list(expr_node.values()))]
    glb.gltf.scene = 0

    times = rec.times
    t_acc = glb.accessor(times, "f32", "SCALAR", bounds=True)  # keys need min/max
    samplers: list[Any] = []
    channels: list[Any] = []

    def channel(node: int, path: str, values: F64, kind: str) -> None:
        samplers.append(g.AnimationSampler(input=t_acc, output=glb.accessor(values, "f32", kind),
                                           interpolation="LINEAR"))
        channels.append(g.AnimationChannel(sampler=len(samplers) - 1,
                                           target=g.AnimationChannelTarget(node=node, path=path)))

    channel(bone_node[0], "translation", rec.root_pos, "VEC3")
    rot = _continuous(rec.rotations)
    for j in range(NUM_JOINTS):
        channel(bone_node[j], "rotation", _xyzw(rot[:, j]), "VEC4")
    for n, w in weights.items():
        xyz = np.zeros((len(times), 3))
        xyz[:, 0] = np.clip(w, 0.0, 1.0)
        channel(expr_node[n], "translation", xyz, "VEC3")
    glb.add("animations", g.Animation(name=name, samplers=samplers, channels=channels))

    kind = "custom" if expressions == "arkit" else "preset"
    glb.gltf.extensionsUsed = ["VRMC_vrm_animation"]
    glb.gltf.extensions = {"VRMC_vrm_animation": {
        "specVersion": "1.0",
        "humanoid": {"humanBones": {joint: {"node": bone_node[j]} for j, joint in enumerate(JOINT_NAMES)}},
        "expressions": {kind: {n: {"node": i} for n, i in expr_node.items()}},
    }}
    return glb.to_bytes()


def glb_bytes(rec: Recording, name: str = "echoagent") -> bytes:
    """The default avatar (plain glTF binary) playing the recording."""
    from echoagent.avatar.vrm import Animation, ModelOptions, build_model

    anim = Animation(times=rec.times, root_pos=rec.root_pos, rotations=rec.rotations,
                     face=rec.face, name=name)
    return build_model(ModelOptions(flavour="glb"), animation=anim)


def export_recording(recording: str | Path, fmt: str, out: str | Path,
                     expressions: ExpressionSet = "arkit", overwrite: bool = False) -> Path:
    """Write ``recording`` as ``fmt`` (vrma | glb | bvh) to ``out``; returns the path.

    ``bvh`` is the recording's own ``motion.bvh``, byte for byte. An existing ``out`` is
    kept unless ``overwrite``."""
    if fmt not in EXPORT_FORMATS:
        raise ConfigurationError(f"unknown export format {fmt!r}; choose one of: "
                                 f"{', '.join(EXPORT_FORMATS)}")
    target = Path(out)
    if target.exists() and not overwrite:
        raise ConfigurationError(f"{target} exists; pass --force to overwrite it")
    if fmt == "bvh":
        source = _recording_dir(recording) / "motion.bvh"
        if target.resolve() == source.resolve():
            raise ConfigurationError(f"{target} is the recording's own motion.bvh")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
        return target
    rec = load_recording(recording)
    try:
        data = vrma_bytes(rec, expressions) if fmt == "vrma" else glb_bytes(rec)
    except ModuleNotFoundError as err:
        if err.name != "pygltflib":
            raise
        raise ConfigurationError("glTF exports need pygltflib: pip install 'echoagent[avatar]'") from None
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(target.name + ".part")
    tmp.write_bytes(data)
    tmp.replace(target)  # no half-written file under the real name
    return target


__all__ = [
    "EXPORT_FORMATS",
    "EXPRESSION_SETS",
    "FITTED_PRESETS",
    "ExportFormat",
    "ExpressionSet",
    "Recording",
    "export_recording",
    "glb_bytes",
    "load_recording",
    "preset_weights",
    "read_face_csv",
    "vrma_bytes",
]
