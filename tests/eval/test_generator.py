"""The generator quality report (structure; the numbers need the trained model)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from echoagent.eval.generator import END, START, EvalSpec, run_quality, write_section
from echoagent.generator.local import random_engine

SMALL = dict(dim=32, n_layers=1, n_heads=2, n_kv_heads=1, mlp_hidden=48, depth_hidden=32,
             small_tokenizers=True)


@pytest.fixture(scope="module")
def report():
    engine = random_engine("tiny", **SMALL)
    spec = EvalSpec(n_speech=2, n_music=2, n_idle=1, seconds=4.0, action_seeds=2,
                    actions=("wave", "sad"), silence_seeds=2)
    return run_quality({"random": engine}, spec, "cmd", action_models=("random",))


def test_rows_and_targets(report) -> None:
    rows = report.rows
    assert list(rows)[:2] == ["ground truth", "tokenizer reconstruction (ceiling)"]
    assert {"random", "baseline: static mean pose", "baseline: real clip, wrong audio"} <= set(rows)
    gt = rows["ground truth"]
    assert gt["fid_k"] == pytest.approx(0.0, abs=1e-6) and gt["diversity"] > 0
    assert rows["baseline: static mean pose"]["diversity"] == pytest.approx(0.0, abs=1e-9)
    assert 0 <= gt["ba_d"] <= 1 and 0 <= gt["ba_g"] <= 1
    assert not math.isnan(rows["random"]["idle_speech_ratio"])
    assert set(report.actions["random"]) == {"wave", "sad"}
    for v in report.actions["random"].values():
        assert 0.0 <= v["with"] <= 1.0 and 0.0 <= v["without"] <= 1.0
    md = report.markdown()
    assert "| ground truth |" in md and "wave (the example plugin's action;" in md


def test_speech_has_a_causal_ground_truth_row_and_music_none(report) -> None:
    rows = report.domains["random"]
    causal, gt = rows["speech"]["causal ground truth"], rows["speech"]["ground truth"]
    assert "causal ground truth" not in rows["music"]
    assert causal != gt and causal.fid_k > 0.0  # the same clips, other gestures
    assert f"speech: {causal.speed_cm_s:.1f} cm/s, wrists {causal.wrist_height_cm:.1f} cm" \
        in report.markdown()


def test_write_section_replaces_only_its_block(tmp_path: Path) -> None:
    p = tmp_path / "results.md"
    p.write_text("# Results\n\n## Tokenizers\n\nkeep me\n")
    write_section(p, "## Generator quality\n\nv1")
    write_section(p, "## Generator quality\n\nv2")
    text = p.read_text()
    assert "keep me" in text and "v2" in text and "v1" not in text
    assert text.count(START) == 1 and text.count(END) == 1


@pytest.mark.parametrize("flag", ["--confusion-clips", "--turns-clips"])
def test_main_refuses_a_negative_clip_count(flag: str, capsys: pytest.CaptureFixture[str]) -> None:
    from echoagent.eval.generator import main

    with pytest.raises(SystemExit) as err:
        main([flag, "-1"])
    assert err.value.code == 2
    assert f"{flag} must be >= 0" in capsys.readouterr().err


def test_main_refuses_no_heldout_clips(capsys: pytest.CaptureFixture[str]) -> None:
    from echoagent.eval.generator import main

    with pytest.raises(SystemExit) as err:
        main(["--heldout-clips", "0"])
    assert err.value.code == 2 and "--heldout-clips must be >= 1" in capsys.readouterr().err


def test_heldout_clips_sets_speech_music_and_a_third_as_many_idle_clips() -> None:
    import argparse

    from echoagent.eval.generator import spec_from_args

    def parsed(**flags: object) -> argparse.Namespace:
        base = dict(quick=False, temperature=0.5, sampling_seed=1, exemplar_strength=1.0,
                    exemplar_guidance=3.0, quiet_temperature=0.0, smoothing_hz=0.0,
                    confusion_clips=None, turns_clips=None, listening_clips=None,
                    heldout_clips=None)
        return argparse.Namespace(**{**base, **flags})

    default = spec_from_args(parsed())
    assert (default.n_speech, default.n_music, default.n_idle) == (6, 6, 2)
    wide = spec_from_args(parsed(heldout_clips=24, turns_clips=36))
    assert (wide.n_speech, wide.n_music, wide.n_idle, wide.n_turns) == (24, 24, 8, 36)
    assert wide.sampling_seed == 1 and wide.temperature == 0.5
    assert spec_from_args(parsed(heldout_clips=2)).n_idle == 1
