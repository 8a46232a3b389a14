"""Training framework: stage registry, seeded resumable loop, user BVH + WAV data, CLI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from echoagent.audio.wav import write_wav
from echoagent.errors import ConfigurationError
from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer
from echoagent.motion.bvh import write_bvh
from echoagent.motion.features import clip_to_features
from echoagent.motion.skeleton import JOINT_NAMES
from echoagent.motion.testing import random_walk_clip
from echoagent.training import tokenizers as tokenizer_stages
from echoagent.training.data import (
    AudioWindows,
    MotionWindows,
    PairedClip,
    clip_from_motion,
    load_user_clips,
    split_clips,
)
from echoagent.training.loop import STAGES, TrainOptions, run_stage


def _clips(n: int = 4, frames: int = 96) -> list[PairedClip]:
    out = []
    for i in range(n):
        motion = random_walk_clip(frames, seed=i)
        t = np.arange(frames * 800) / 24_000
        audio = (0.2 * np.sin(2 * np.pi * (150 + 40 * i) * t)).astype(np.float32)
        out.append(clip_from_motion(f"c{i}", "speech" if i % 2 else "music", audio, motion))
    return out


@pytest.fixture
def clips(monkeypatch: pytest.MonkeyPatch) -> list[PairedClip]:
    data = _clips()
    monkeypatch.setattr(tokenizer_stages, "load_training_clips", lambda *a, **k: data)
    return data


def _opts(tmp: Path, **kw: object) -> TrainOptions:
    base: dict[str, object] = dict(out=tmp / "out", ckpt_dir=tmp / "ckpt", variant="tiny",
                                   batch_size=4, ckpt_every=2, progress=False, seed=3)
    base.update(kw)
    return TrainOptions(**base)  # type: ignore[arg-type]


def _state(path: Path) -> dict[str, torch.Tensor]:
    return torch.load(path, weights_only=False)["model"]


def test_registry_has_the_three_stages() -> None:
    assert {"audio-tokenizer", "motion-tokenizer", "generator"} <= set(STAGES)
    assert STAGES["generator"].target == "echoagent.training.generator:train_generator"
    with pytest.raises(ConfigurationError, match="unknown training stage"):
        run_stage("nope", TrainOptions(out=Path(".")))


@pytest.mark.parametrize("stage", ["motion-tokenizer", "audio-tokenizer"])
def test_resume_equals_a_straight_run(tmp_path: Path, clips: list[PairedClip], stage: str) -> None:
    extra = {"window_frames": 32} if stage == "motion-tokenizer" else {"window_samples": 6400}
    straight = run_stage(stage, _opts(tmp_path / "a", steps=4, extra=extra, export=False))
    assert straight.steps == 4
    run_stage(stage, _opts(tmp_path / "b", steps=2, extra=extra, export=False))
    resumed = run_stage(stage, _opts(tmp_path / "b", steps=4, extra=extra, resume=True,
                                     export=False))
    assert resumed.steps == 4
    a, b = _state(tmp_path / "a/ckpt/latest.pt"), _state(tmp_path / "b/ckpt/latest.pt")
    assert a.keys() == b.keys()
    for k in a:
        torch.testing.assert_close(a[k], b[k], rtol=0, atol=0, msg=k)
    # a different seed trains differently
    other = run_stage(stage, _opts(tmp_path / "c", steps=4, extra=extra, seed=4, export=False))
    assert other.losses != straight.losses


def test_motion_stage_exports_loadable_weights_and_evaluates(
    tmp_path: Path, clips: list[PairedClip]
) -> None:
    result = run_stage("motion-tokenizer", _opts(tmp_path, steps=3, extra={"window_frames": 32}))
    assert {"mpjpe_mm", "trans_1e-4m", "feature_l1"} <= set(result.eval)
    assert result.eval["mpjpe_mm"] > 0
    assert result.weights == [tmp_path / "out" / "motion_tokenizer.pt"]
    model = load_motion_tokenizer(tmp_path / "out")
    feats = torch.from_numpy(clips[0].features[:32])[None]
    assert model.encode(feats).shape == (1, 8, 3, 6)
    torch.testing.assert_close(model.feat_mean, torch.from_numpy(
        np.concatenate([c.features for c in split_clips(clips)[0]]).mean(0)), atol=1e-5, rtol=0)
    log = [json.loads(line) for line in (tmp_path / "ckpt/log.jsonl").read_text().splitlines()]
    assert log[-1]["step"] == 3 and "loss" in log[-1] and "eta_s" in log[-1]
    assert json.loads((tmp_path / "ckpt/eval-motion-tokenizer.json").read_text())["steps"] == 3


def test_audio_stage_exports_loadable_weights(tmp_path: Path, clips: list[PairedClip]) -> None:
    result = run_stage("audio-tokenizer", _opts(tmp_path, steps=2,
                                                extra={"window_samples": 6400}))
    assert "mel_l1" in result.eval
    model = load_audio_tokenizer(tmp_path / "out")
    assert model.encode(torch.from_numpy(clips[0].audio[:6400])[None]).shape == (1, 20, 2)


def test_fk_losses_are_zero_for_a_perfect_reconstruction() -> None:
    x = torch.from_numpy(clip_to_features(random_walk_clip(20, seed=1)))[None]
    terms = tokenizer_stages.fk_losses(x, x)
    assert set(terms) == {"pos", "vel", "acc", "foot_vel", "foot_pos", "head"}
    assert all(float(v) == 0.0 for v in terms.values())
    moved = x.clone()
    moved[..., 4:10] += 0.3  # bend the hips: every joint moves
    assert float(tokenizer_stages.fk_losses(moved, x)["pos"]) > 1.0  # centimetres


def test_head_term_sees_a_head_turn_that_moves_no_joint() -> None:
    from echoagent.motion.features import joint_feature_columns
    from echoagent.motion.skeleton import JOINT_INDEX

    x = torch.from_numpy(clip_to_features(random_walk_clip(20, seed=1)))[None]
    turned = x.clone()
    cols = joint_feature_columns(JOINT_INDEX["head"])
    c, s = np.cos(0.8), np.sin(0.8)  # the head's local rotation: 46 degrees about +Y
    turned[..., cols] = torch.tensor([c, 0.0, -s, 0.0, 1.0, 0.0], dtype=x.dtype)
    terms = tokenizer_stages.fk_losses(turned, x)
    assert float(terms["pos"]) < 1e-4  # no joint moved
    assert float(terms["head"]) > 1.0  # centimetres of the head-sized lever


def test_samplers_are_deterministic_and_aligned() -> None:
    data = _clips(3, frames=40)
    mw = MotionWindows(data, window=16)
    a = mw.sample(np.random.default_rng(0), 5)
    b = mw.sample(np.random.default_rng(0), 5)
    assert a.shape == (5, 16, data[0].features.shape[1]) and np.array_equal(a, b)
    aw = AudioWindows(data, samples=3200)
    assert aw.sample(np.random.default_rng(1), 2).shape == (2, 3200)
    with pytest.raises(ConfigurationError, match="long enough"):
        MotionWindows(data, window=100)


def test_action_windows_overlap_the_action_span() -> None:
    data = _clips(3, frames=200)
    # one clip performs an action over frames 150-180; the others have none
    acting = clip_from_motion("act", "action_episode", data[0].audio, random_walk_clip(
        200, seed=9), {"action": "sad", "action_start_frame": 150, "action_end_frame": 180})
    mw = MotionWindows([*data, acting], window=32, action_share=1.0)
    rng = np.random.default_rng(0)
    frames = acting.features
    for window in mw.sample(rng, 20):
        # every window comes from the acting clip and covers part of frames 150-180
        start = next(s for s in range(200 - 32 + 1)
                     if np.array_equal(frames[s:s + 32], window))
        assert start < 180 and start + 32 > 150
    uniform = MotionWindows([*data, acting], window=32)
    picks = uniform.sample(np.random.default_rng(0), 40)
    from_acting = sum(any(np.array_equal(acting.features[s:s + 32], w) for s in range(169))
                      for w in picks)
    assert from_acting < 25  # without action_share the acting clip is one clip of four


def test_action_roundtrip_counts_only_detectable_actions() -> None:
    from echoagent.corpus import generate_clip

    c = generate_clip("action_episode", 5, action="raise_up_both_hands", audio="speech")
    clip = clip_from_motion("ep", "action_episode", c.audio, c.motion, dict(c.meta))
    start = int(c.meta["action_start_frame"])
    still = clip.features.copy()
    still[start:] = still[start]  # the action never happens in the "reconstruction"
    assert tokenizer_stages.action_roundtrip([clip], [clip.features], [clip.features]) == 1.0
    assert tokenizer_stages.action_roundtrip([clip], [clip.features], [still]) == 0.0
    no_action = _clips(1)[0]
    assert tokenizer_stages.action_roundtrip([no_action], [no_action.features],
                                             [no_action.features]) is None


def test_split_is_stratified_and_deterministic() -> None:
    data = _clips(6)
    train, val = split_clips(data)
    assert {c.kind for c in val} == {"speech", "music"}
    assert not {c.name for c in train} & {c.name for c in val}
    assert [c.name for c in split_clips(list(reversed(data)))[1]] == [c.name for c in val]


def _write_user_dir(d: Path, fps: int = 30, rename: dict[str, str] | None = None,
                    frames: int = 60) -> None:
    d.mkdir()
    for i in range(2):
        clip = random_walk_clip(frames, seed=10 + i)
        write_bvh(d / f"take{i}.bvh", clip, fps=fps)
        if rename:
            text = (d / f"take{i}.bvh").read_text()
            for ours, theirs in rename.items():
                text = text.replace(f"JOINT {ours}\n", f"JOINT {theirs}\n")
                text = text.replace(f"ROOT {ours}\n", f"ROOT {theirs}\n")
            (d / f"take{i}.bvh").write_text(text)
        t = np.arange(frames * 16_000 // 30) / 16_000
        write_wav(d / f"take{i}.wav", 0.3 * np.sin(2 * np.pi * 200 * t), 16_000)


def test_user_bvh_wav_directory_loads(tmp_path: Path) -> None:
    _write_user_dir(tmp_path / "data")
    clips = load_user_clips(tmp_path / "data")
    assert [c.name for c in clips] == ["take0", "take1"]
    original = clip_to_features(random_walk_clip(60, seed=10))
    c = clips[0]
    assert c.features.shape == (60, original.shape[1])
    assert c.audio.shape == (60 * 800,)  # 16 kHz resampled to 24 kHz, 2 s of audio
    np.testing.assert_allclose(c.features[:, 4:], original[:, 4:], atol=2e-3)


def test_user_data_with_a_joint_map_at_60fps(tmp_path: Path) -> None:
    rename = {"leftUpperArm": "LeftArm", "rightUpperArm": "RightArm", "head": "Head_jnt"}
    _write_user_dir(tmp_path / "data", fps=60, rename=rename)
    mapping = {theirs: ours for ours, theirs in rename.items()}
    (tmp_path / "map.json").write_text(json.dumps(mapping))
    clips = load_user_clips(tmp_path / "data", tmp_path / "map.json")
    original = clip_to_features(random_walk_clip(60, seed=10))
    assert clips[0].num_frames in (59, 60)
    n = clips[0].num_frames
    j = JOINT_NAMES.index("leftUpperArm")
    cols = slice(4 + 6 * j, 10 + 6 * j)
    np.testing.assert_allclose(clips[0].features[:n, cols], original[:n, cols], atol=2e-2)


def test_user_data_errors(tmp_path: Path) -> None:
    with pytest.raises(ConfigurationError, match="does not exist"):
        load_user_clips(tmp_path / "nope")
    (tmp_path / "d").mkdir()
    with pytest.raises(ConfigurationError, match="no .bvh"):
        load_user_clips(tmp_path / "d")
    write_bvh(tmp_path / "d" / "x.bvh", random_walk_clip(8))
    with pytest.raises(ConfigurationError, match="no matching x.wav"):
        load_user_clips(tmp_path / "d")


def test_cli_trains_on_user_data(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from echoagent.cli import app

    _write_user_dir(tmp_path / "data", frames=72)
    out = tmp_path / "w"
    result = CliRunner().invoke(app, [
        "train", "motion-tokenizer", "--data", str(tmp_path / "data"), "--out", str(out),
        "--steps", "2", "--variant", "tiny", "--batch-size", "2", "--seed", "1",
    ])
    assert result.exit_code == 0, result.output
    assert "motion-tokenizer: 2 steps" in result.output and "eval mpjpe_mm" in result.output
    assert (out / "motion_tokenizer.pt").exists() and (out / "manifest.json").exists()
    assert (out / "ckpt" / "motion-tokenizer" / "latest.pt").exists()
    bad = CliRunner().invoke(app, ["train", "motion-tokenizer", "--out", str(out)])
    assert bad.exit_code == 2 and "--corpus" in bad.output


def test_trains_from_a_built_corpus(tmp_path: Path) -> None:
    from echoagent.corpus import build_corpus
    from echoagent.training.data import load_corpus_clips

    build_corpus(tmp_path / "corpus", hours=40 / 3600, seed=1)
    clips = load_corpus_clips(tmp_path / "corpus")
    assert clips and all(c.audio.shape[0] == 800 * c.num_frames for c in clips)
    assert len({c.name for c in clips}) == len(clips)
    result = run_stage("motion-tokenizer", _opts(tmp_path, corpus=tmp_path / "corpus", steps=2,
                                                 extra={"window_frames": 32}))
    assert result.steps == 2 and (tmp_path / "out" / "motion_tokenizer.pt").exists()


def test_joint_map_files(tmp_path: Path) -> None:
    from echoagent.training.data import read_joint_map

    (tmp_path / "m.yaml").write_text("LeftArm: leftUpperArm\n")
    assert read_joint_map(tmp_path / "m.yaml") == {"LeftArm": "leftUpperArm"}
    assert read_joint_map({"a": "b"}) == {"a": "b"} and read_joint_map(None) is None
    (tmp_path / "bad.json").write_text("[1, 2]")
    with pytest.raises(ConfigurationError, match="name -> name"):
        read_joint_map(tmp_path / "bad.json")
    with pytest.raises(ConfigurationError, match="cannot read"):
        read_joint_map(tmp_path / "missing.json")


def test_a_kind_with_one_clip_stays_in_training() -> None:
    data = _clips(3)  # music, speech, music
    train, val = split_clips(data[:2])
    assert len(train) == 2 and val == []
