"""Shared fixtures: the Khronos glTF validator (npm, installed by .ci/run) and a motion
made by the reference model."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import anyio
import numpy as np
import pytest

from echoagent.motion.clip import MotionClip

ROOT = Path(__file__).resolve().parents[2]
VALIDATOR = ROOT / ".ci" / "node" / "validate-gltf.js"


@pytest.fixture(scope="session")
def gltf_validate() -> Callable[[bytes, str], dict[str, Any]]:
    """``validate(data, name) -> report``: the Khronos validator's JSON report."""
    node = shutil.which("node")
    installed = (ROOT / ".ci" / "node" / "node_modules" / "gltf-validator").is_dir()
    if node is None or not installed:
        missing = "node is not on PATH" if node is None else "gltf-validator is not installed"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            # CI installs it (.ci/run: npm ci --prefix .ci/node): a missing validator there
            # is a broken CI, not a reason to pass without checking the files.
            pytest.fail(f"{missing}: run `npm ci --prefix .ci/node`", pytrace=False)
        pytest.skip(f"{missing}: run `npm ci --prefix .ci/node` (CI=true makes this fail)")

    def validate(data: bytes, name: str = "model.glb") -> dict[str, Any]:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / name
            path.write_bytes(data)
            out = subprocess.run([node, str(VALIDATOR), str(path)], capture_output=True, text=True,
                                 timeout=120, check=True)
        report: dict[str, Any] = json.loads(out.stdout)
        return report

    return validate


def issues(report: dict[str, Any]) -> list[tuple[str, str]]:
    """(code, pointer) of every error and warning in a validator report."""
    return [(m["code"], m.get("pointer", "")) for m in report["issues"]["messages"] if m["severity"] <= 1]


@pytest.fixture(scope="session")
def generated_clip() -> MotionClip:
    """About 2 s of motion from the reference model, driven by speech-like audio."""
    from echoagent.constants import SAMPLES_PER_STEP
    from echoagent.generator.local import LocalGenerator
    from echoagent.testing import tone

    async def run() -> MotionClip:
        gen = LocalGenerator()
        session = await gen.open()
        audio = tone(8 * SAMPLES_PER_STEP / 24000)
        chunks = [await session.step(audio[i * SAMPLES_PER_STEP:(i + 1) * SAMPLES_PER_STEP]) for i in range(8)]
        await session.close()
        return MotionClip.concat([c.to_clip() for c in chunks])

    clip = anyio.run(run)
    assert np.ptp(clip.rotations, axis=0).max() > 0.05, "the generated motion should move"
    return clip
