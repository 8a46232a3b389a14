from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from echoagent.audio.wav import write_wav
from echoagent.cli import app
from echoagent.errors import ConfigurationError
from echoagent.eval.report import evaluate, evaluate_files, parse_action_spec
from echoagent.motion.bvh import write_bvh

_spec = importlib.util.spec_from_file_location("motion_builders", Path(__file__).with_name("motion_builders.py"))
mb = importlib.util.module_from_spec(_spec)  # type: ignore[arg-type]
sys.modules["motion_builders"] = mb
_spec.loader.exec_module(mb)  # type: ignore[union-attr]

SR = 24000
BEATS = np.arange(0.5, 9.6, 0.5)


def _click_track(beats: np.ndarray, seconds: float) -> np.ndarray:
    rng = np.random.default_rng(0)
    x = 0.002 * rng.standard_normal(int(seconds * SR))
    n = 1200
    for t in beats:
        i = int(t * SR)
        x[i : i + n] += 0.5 * rng.standard_normal(n) * np.exp(-np.arange(n) / 240)
    return x


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("eval")
    write_bvh(d / "good.bvh", mb.beat_arms_clip(300, 30, BEATS))
    write_bvh(d / "late.bvh", mb.beat_arms_clip(300, 30, BEATS + 0.23))
    np.savez(d / "frozen.npz", **{
        "root_pos": mb.beat_arms_clip(300, 30, BEATS).root_pos,
        "rotations": np.repeat(mb.beat_arms_clip(300, 30, BEATS).rotations[:1], 300, axis=0),
        "fps": 30,
    })
    write_wav(d / "music.wav", _click_track(BEATS, 10.0), SR)
    ref = d / "ref"
    ref.mkdir()
    for s in range(2):
        write_bvh(ref / f"r{s}.bvh", mb.beat_arms_clip(300, 30, BEATS + 0.04 * s, seed=s + 1))
    return {"dir": d, "ref": ref}


def test_evaluate_files_separates_good_from_broken(files: dict[str, Path]) -> None:
    d = files["dir"]
    good = evaluate_files(d / "good.bvh", d / "music.wav", files["ref"])
    late = evaluate_files(d / "late.bvh", d / "music.wav", files["ref"])
    frozen = evaluate_files(d / "frozen.npz", d / "music.wav", files["ref"])
    assert good.tempo_bpm == pytest.approx(120.0, rel=0.02)
    assert good.ba_dance is not None and late.ba_dance is not None
    assert good.ba_dance > 0.8 > 0.4 > late.ba_dance
    assert frozen.ba_dance == 0.0 and frozen.idleness == pytest.approx(0.0, abs=1e-6)
    assert good.fid_k is not None and frozen.fid_k is not None and good.fid_k < frozen.fid_k
    assert good.reference_clips == 2 and good.frames == 300


def test_cli_eval_json(files: dict[str, Path]) -> None:
    d = files["dir"]
    result = CliRunner().invoke(app, [
        "eval", "--motion", str(d / "good.bvh"), "--audio", str(d / "music.wav"),
        "--reference", str(files["ref"]), "--action", "raise_up_both_hands@1", "--json",
    ])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["ba_dance"] > 0.8 and data["fid_k"] >= 0.0
    assert data["actions"] == {"raise_up_both_hands@1": 0.0}


def test_cli_eval_table_and_errors(files: dict[str, Path]) -> None:
    d = files["dir"]
    ok = CliRunner().invoke(app, ["eval", "--motion", str(d / "good.bvh")])
    assert ok.exit_code == 0 and "l1_diversity" in ok.output
    missing = CliRunner().invoke(app, ["eval", "--motion", str(d / "nope.bvh")])
    assert missing.exit_code == 2 and "not found" in missing.output
    bad = CliRunner().invoke(app, ["eval", "--motion", str(d / "good.bvh"), "--action", "fly@1"])
    assert bad.exit_code == 2 and "no detector" in bad.output


def test_cli_eval_runs_as_a_subprocess(files: dict[str, Path]) -> None:
    d = files["dir"]
    proc = subprocess.run(
        [sys.executable, "-m", "echoagent.cli", "eval", "--motion", str(d / "good.bvh"), "--json"],
        capture_output=True, text=True, timeout=120, check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["frames"] == 300


def test_evaluate_in_memory_and_action_specs() -> None:
    def raise_both(q: np.ndarray, t: float) -> None:
        mb.arms_down(q)
        if t > 1.0:
            mb.arm(q, "left", (0.2, 1, 0), (0, 1, 0))
            mb.arm(q, "right", (-0.2, 1, 0), (0, 1, 0))

    rep = evaluate(mb.clip(90, raise_both), actions=[("raise_up_both_hands", 0.8)])
    assert rep.actions["raise_up_both_hands@0.8"] == 1.0
    assert rep.ba_dance is None and rep.fid_k is None
    assert parse_action_spec("wave@2.5") == ("wave", 2.5)
    with pytest.raises(ConfigurationError):
        parse_action_spec("wave@soon")
