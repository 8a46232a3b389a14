"""Bone names of other rigs for our joints (data: ``bone-maps.json``, shipped for renderers).

Our joint names are VRM 1.0 humanoid bone names. VRM 0.x differs only for the thumb (its
``ThumbProximal`` is VRM 1.0's ``ThumbMetacarpal`` and so on down the chain); Mixamo
rigs use ``mixamorig:Hips``, ``mixamorig:LeftArm``, ``mixamorig:LeftHandPinky1``, ...
"""

from __future__ import annotations

import json
from importlib import resources
from typing import Any

from echoagent.motion.skeleton import JOINT_NAMES


def _load() -> dict[str, Any]:
    text = resources.files("echoagent.avatar").joinpath("bone-maps.json").read_text("utf-8")
    data: dict[str, Any] = json.loads(text)
    if tuple(data["joints"]) != JOINT_NAMES:
        raise RuntimeError("bone-maps.json lists other joints than echoagent.motion.skeleton")
    return data


_DATA = _load()
VRM0_BONES: dict[str, str] = dict(_DATA["vrm0"])
MIXAMO_BONES: dict[str, str] = dict(_DATA["mixamo"])

__all__ = ["MIXAMO_BONES", "VRM0_BONES"]
