"""Reward models (echoagent.training.rewards): degradations, training, evaluation."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from echoagent.corpus import build_corpus
from echoagent.training.loop import TrainOptions, run_stage
from echoagent.training.rewards import (
    DEGRADATIONS,
    WINDOW,
    degradations,
    degrade,
    evaluate_alignment,
    hacking_checks,
    load_reward_data,
    load_reward_model,
    sample_windows_with_coarse,
)


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("rw") / "corpus"
    build_corpus(out, hours=0.2, seed=11)
    return out


def test_degradations_grow_with_their_level(corpus: Path) -> None:
    _, val = load_reward_data(corpus)
    rng = np.random.default_rng(0)
    windows, _, coarse = sample_windows_with_coarse(val, rng, 8)
    assert coarse is not None and "tokenizer" in degradations(val)
    for kind in DEGRADATIONS:
        assert np.array_equal(degrade(windows[0], kind, 0.0, rng, coarse[0]), windows[0])
        change = [np.mean([np.abs(degrade(w, kind, lv, np.random.default_rng(1), c) - w).mean()
                           for w, c in zip(windows, coarse, strict=True)]) for lv in (0.2, 1.0)]
        assert change[1] > change[0] > 0.0, kind
    with pytest.raises(ValueError, match="unknown degradation"):
        degrade(windows[0], "blur", 0.5, rng)
    with pytest.raises(ValueError, match="needs the window's coarse decode"):
        degrade(windows[0], "tokenizer", 0.5, rng)
    # the coarse decode is real motion through one RVQ layer: close, but not the same
    gap = np.abs(coarse - windows).mean()
    assert 0.001 < gap < 0.2, gap
    _, plain = load_reward_data(corpus, tokenizer=False)
    assert not plain.coarse and "tokenizer" not in degradations(plain)


def test_quality_reward_learns_to_read_degradation_and_resumes(corpus: Path, tmp_path: Path) -> None:
    opts = TrainOptions(out=tmp_path, corpus=corpus, steps=200, seed=0, threads=1, progress=False)
    first = run_stage("reward-quality", opts)
    assert first.steps == 200 and (tmp_path / "reward_quality.pt").exists()
    assert first.eval["pearson_noise"] > 0.5 and first.eval["pearson"] > 0.2, first.eval  # untrained: ~0
    more = run_stage("reward-quality", TrainOptions(out=tmp_path, corpus=corpus, steps=260, seed=0,
                                                    threads=1, progress=False, resume=True))
    assert more.steps == 260  # went on from the checkpoint
    model = load_reward_model("reward_quality", tmp_path)
    _, val = load_reward_data(corpus)
    games = hacking_checks(model, None, val, n=64)
    assert games["maximal jitter"]["quality"] < games["real"]["quality"]


def test_alignment_reward_retrieves_above_chance(corpus: Path, tmp_path: Path) -> None:
    result = run_stage("reward-align", TrainOptions(out=tmp_path, corpus=corpus, steps=300, seed=0,
                                                    threads=1, progress=False))
    model = load_reward_model("reward_align", tmp_path)
    _, val = load_reward_data(corpus)
    ev = evaluate_alignment(model, val, n=40)
    assert ev["recall@5_over_chance"] > 2.0, ev
    assert result.eval["pairs"] == 100.0
    assert WINDOW == 60
