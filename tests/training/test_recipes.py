"""Recipes are data in one place; the shipped weights' manifest commands still run them;
`echoagent train` writes only where the user says."""

from __future__ import annotations

import shlex
from dataclasses import asdict, fields
from pathlib import Path

import pytest
from typer.testing import CliRunner

from echoagent.cli import app
from echoagent.errors import ConfigurationError
from echoagent.generator.weights import WEIGHTS_DIR, read_manifest
from echoagent.training import loop
from echoagent.training.loop import TrainOptions, TrainResult
from echoagent.training.recipes import (
    GENERATOR_RECIPES,
    STAGE_RECIPES,
    LMTrainConfig,
    recipe,
    variants_help,
)

runner = CliRunner()


def test_every_stage_has_its_default_recipe_and_unknown_names_are_refused() -> None:
    assert set(STAGE_RECIPES) == set(loop.STAGES)
    for stage, (default, recipes) in STAGE_RECIPES.items():
        assert recipe(stage, None) is recipes[default]
        with pytest.raises(ConfigurationError, match=f"unknown {stage} variant 'nope'"):
            recipe(stage, "nope")


def test_tokenizer_recipes_build_their_configs() -> None:
    from echoagent.generator.audio_tokenizer import AudioTokenizerConfig
    from echoagent.generator.motion_tokenizer import MotionTokenizerConfig

    for r in STAGE_RECIPES["audio-tokenizer"][1].values():
        AudioTokenizerConfig(**r.settings)
    for r in STAGE_RECIPES["motion-tokenizer"][1].values():
        MotionTokenizerConfig(**r.settings)
    assert MotionTokenizerConfig(**recipe("motion-tokenizer", "conv").settings).arch == "conv"


def test_the_builtins_recipe_weights_exactly_the_built_in_actions() -> None:
    from echoagent.corpus import BUILTIN_ACTIONS
    from echoagent.training.recipes import BUILTIN_FAMILIES

    assert set(BUILTIN_FAMILIES) == set(BUILTIN_ACTIONS) and len(BUILTIN_FAMILIES) == 12
    weights = GENERATOR_RECIPES["tiny-builtins"].settings.family_weights
    assert weights == {name: 3.0 for name in BUILTIN_ACTIONS}


def test_unshipped_experiments_are_gone() -> None:
    assert set(GENERATOR_RECIPES) == {"tiny", "tiny-finetune", "tiny-nocorrupt", "paper",
                                      "tiny-audio-dropout", "tiny-audio-dropout-stage1",
                                      "tiny-listen", "tiny-procedural", "tiny-builtins"}
    names = {f.name for f in fields(LMTrainConfig)}
    assert not names & {"self_exemplar", "seed_exemplar_embed", "exemplar_only"}


def test_the_shipped_generator_was_trained_with_todays_recipe() -> None:
    """The manifest records the settings of the last stage; today's recipe of that name
    (with the recorded step count) must give the same settings, or its recreate command
    would train something else."""
    entry = read_manifest(WEIGHTS_DIR)["files"].get("generator.pt")
    if entry is None:
        pytest.skip("no shipped generator")
    meta = entry["meta"]
    recorded = dict(meta["train"])
    # Knobs of removed experiments, recorded (by weights older than their removal) at
    # their no-op values.
    for knob in ("seed_exemplar_embed", "exemplar_only"):
        assert recorded.pop(knob, False) is False
    settings = asdict(GENERATOR_RECIPES[meta["variant"]].settings)
    # Knobs added after older weights were trained: those weights must not need them.
    for knob, noop in (("audio_dropout", 0.0), ("family_weights", {})):
        if knob not in recorded:
            assert settings.pop(knob) == noop
    settings["steps"] = meta["steps"]
    settings["plain_exclude"] = list(settings["plain_exclude"])
    assert settings == recorded


def _train_segments(command: str) -> list[list[str]]:
    """The ``echoagent train ...`` parts of a manifest command, as argument lists."""
    out = []
    for part in command.split("&&"):
        words = shlex.split(part)
        assert words[0] == "echoagent", part
        if words[1] == "train":
            out.append(words[1:])
    return out


def test_manifest_commands_parse_and_name_real_recipes(monkeypatch, tmp_path: Path) -> None:
    seen: list[tuple[str, TrainOptions]] = []

    def fake_run_stage(stage: str, options: TrainOptions) -> TrainResult:
        seen.append((stage, options))
        recipe(stage, options.variant)  # the named recipe exists
        return TrainResult(stage, 0, 0.0, {}, {})

    monkeypatch.setattr(loop, "run_stage", fake_run_stage)
    files = read_manifest(WEIGHTS_DIR)["files"]
    if not files:
        pytest.skip("no shipped weights")
    for name, entry in files.items():
        segments = _train_segments(entry["command"])
        assert segments, name
        for args in segments:
            result = runner.invoke(app, args)
            assert result.exit_code == 0, (name, args, result.output)
    assert {stage for stage, _ in seen} == {"audio-tokenizer", "motion-tokenizer", "generator"}
    assert all(opts.out == Path("OUT") for _, opts in seen)


def test_train_needs_an_output_directory() -> None:
    result = runner.invoke(app, ["train", "generator", "--corpus", "corpus"])
    assert result.exit_code == 2
    assert "--out" in result.output


def test_train_help_lists_every_recipe_from_the_data() -> None:
    text = variants_help()
    for stage, (default, recipes) in STAGE_RECIPES.items():
        assert f"{stage}: {default} (default)" in text
        assert all(name in text for name in recipes)
    result = runner.invoke(app, ["train", "--help"], env={"COLUMNS": "400"})
    assert result.exit_code == 0
    assert "tiny-finetune" in result.output and "attention-no-dual-path" in result.output
    assert "tiny-control" not in result.output


def test_bench_presets_are_the_models() -> None:
    from echoagent import cli
    from echoagent.generator.lm import PRESETS
    from echoagent.generator.patterns import get_pattern

    assert set(cli._BENCH_PRESETS) == set(PRESETS)
    for name in cli._PATTERNS:
        assert get_pattern(name).name == name
    bad = runner.invoke(app, ["bench", "--mode", "parallel"])
    assert bad.exit_code == 2 and "batched or threads" in bad.output
