"""Test models built by our code (no downloads), for loaders and renderers to try.

Each returns the bytes of a file:

* `vrm1_model()`: the default avatar, VRM 1.0 (same as the shipped ``default.vrm``).
* `vrm0_model()`: the same body as VRM 0.x (``VRM`` extension, faces -Z, VRM 0.x thumb
  names, blendShapeMaster with presets a/i/u/e/o, blink, joy... and the 52 ARKit names).
* `mixamo_glb()`: the same body as a Mixamo-style rig: bones ``mixamorig:Hips`` ...,
  rest pose an A-pose (upper arms 40 degrees down), each bone's local +Y along the bone,
  centimetres under an ``Armature`` node scaled 0.01; ARKit-named morph targets.
* `vrm_without_fingers_or_expressions()`: VRM 1.0 with no finger bones, no morph
  targets and no expressions (a valid model that lacks optional parts).
* `vrm_without_humanoid()`: VRM 1.0 whose humanoid maps no bones (invalid: loaders must
  refuse it with a clear message).
* `truncated_vrm()`: the first half of the default VRM (a broken download).
* `plain_glb()`: the default body as glTF without any VRM extension.
"""

from __future__ import annotations

from echoagent.avatar.vrm import ModelOptions, build_model


def vrm1_model() -> bytes:
    return build_model(ModelOptions(flavour="vrm1"))


def vrm0_model() -> bytes:
    return build_model(ModelOptions(flavour="vrm0"))


def mixamo_glb() -> bytes:
    return build_model(ModelOptions(flavour="mixamo"))


def plain_glb() -> bytes:
    return build_model(ModelOptions(flavour="glb"))


def vrm_without_fingers_or_expressions() -> bytes:
    return build_model(ModelOptions(flavour="vrm1", fingers=False, expressions=False))


def vrm_without_humanoid() -> bytes:
    return build_model(ModelOptions(flavour="vrm1", humanoid=False))


def truncated_vrm() -> bytes:
    data = vrm1_model()
    return data[: len(data) // 2]


FIXTURES = {
    "default.vrm": vrm1_model,
    "vrm0.vrm": vrm0_model,
    "mixamo.glb": mixamo_glb,
    "plain.glb": plain_glb,
    "no-fingers-no-expressions.vrm": vrm_without_fingers_or_expressions,
    "no-humanoid.vrm": vrm_without_humanoid,
    "truncated.vrm": truncated_vrm,
}

__all__ = [
    "FIXTURES",
    "mixamo_glb",
    "plain_glb",
    "truncated_vrm",
    "vrm0_model",
    "vrm1_model",
    "vrm_without_fingers_or_expressions",
    "vrm_without_humanoid",
]
