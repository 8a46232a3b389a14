"""The generator training stage, end to end on a tiny synthetic corpus."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from echoagent.training.data import PairedClip
from echoagent.training.generator import (
    EpisodeBatch,
    EpisodeSampler,
    TokenClip,
    clip_actions,
    recreate_command,
    train_generator,
)
from echoagent.training.loop import TrainOptions

SMALL = {"dim": 32, "n_layers": 1, "n_heads": 2, "n_kv_heads": 1, "mlp_hidden": 48,
         "depth_hidden": 32, "context_latents": 4, "max_exemplar_latents": 4}


@pytest.fixture(scope="module")
def tokenizers(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from echoagent.generator.audio_tokenizer import AudioTokenizer
    from echoagent.generator.motion_tokenizer import MotionTokenizer
    from echoagent.generator.weights import save_weights

    d = tmp_path_factory.mktemp("tok")
    torch.manual_seed(0)
    at, mt = AudioTokenizer(), MotionTokenizer()
    save_weights("audio_tokenizer", at.state_dict(), at.config.to_dict(), d)
    save_weights("motion_tokenizer", mt.state_dict(), mt.config.to_dict(), d)
    return d


def synthetic_clips() -> list[PairedClip]:
    rng = np.random.default_rng(0)
    clips = []
    for i in range(6):
        t = 64 + 8 * i
        kind = "action" if i % 2 else "speech"
        meta = {"action": "wave" if i % 4 == 1 else "sad", "action_start_frame": 30,
                "action_end_frame": 54} if kind == "action" else {}
        clips.append(PairedClip(f"c{i}", kind, rng.standard_normal(t * 800).astype(np.float32)
                                * 0.1, rng.standard_normal((t, 316)).astype(np.float32), meta))
    return clips


def test_clip_actions_formats() -> None:
    assert clip_actions({"actions": [{"name": "sad", "t0": 1.0, "t1": 2.0}]}, 100) == [
        ("sad", 7, 15)]
    assert clip_actions({"action": "wave"}, 20) == [("wave", 0, 20)]
    assert clip_actions({"actions": [["thinking", 0.0, 0.5]]}, 20) == [("thinking", 0, 4)]
    assert clip_actions({}, 20) == []
    corpus_meta = {"action": "sad", "action_start_frame": 30, "action_end_frame": 90}
    assert clip_actions(corpus_meta, 40) == [("sad", 7, 23)]


def test_procedural_families_are_drawn_as_one_group_with_their_partner_as_exemplar() -> None:
    """Hundreds of procedural families would swamp the named ones if each were drawn
    like a named family: they share one draw ("proc:*"), and the exemplar of one is its
    other performance."""
    named = [TokenClip(f"n{i}", "action", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), 1000 + i, np.int16), [(name, 20, 30)])
             for i, name in enumerate(["sad", "angry"] * 2)]
    procs = [TokenClip(f"p{i}", "action", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), i, np.int16), [(f"proc:{i // 2}", 20, 30)])
             for i in range(200)]  # 100 families, two performances each
    s = EpisodeSampler(named + procs, window=24, max_exemplar=8)
    assert s.named_actions == ["angry", "sad"] and len(s.procedural) == 100
    rng = np.random.default_rng(0)
    n_proc = 0
    for _ in range(150):
        b = s.sample(rng, 4, exemplar_fraction=1.0)
        for r in range(4):
            own = int(b.motion[r, 0, 0, 0])
            if own < 1000:  # a procedural performance: its partner is the exemplar
                n_proc += 1
                assert int(b.prefix[r, 0, 0]) == own ^ 1
    assert 150 < n_proc < 250  # one draw in three (sad, angry, the group), 600 episodes
    weighted = EpisodeSampler(named + procs, window=24, max_exemplar=8,
                              family_weights={"proc:*": 8.0})
    b = weighted.sample(np.random.default_rng(1), 400, exemplar_fraction=1.0)
    assert (b.motion[:, 0, 0, 0] < 1000).mean() > 0.7  # 8 / 10


def test_episode_sampler_shows_the_exemplar_from_the_action_onset() -> None:
    rng = np.random.default_rng(0)
    clips = [TokenClip(f"c{i}", "action", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), i, np.int16), [("sad", 20, 30)]) for i in range(3)]
    s = EpisodeSampler(clips, window=24, max_exemplar=8)
    b = s.sample(rng, 4, exemplar_fraction=0.5)
    assert b.prefix_len[:2].min() > 0 and b.prefix_len[2:].max() == 0
    for r in range(2):
        vis = b.visible[r]
        assert vis.any() and not vis[0]  # the action starts inside the window, not at 0
        assert np.all(vis[np.argmax(vis):])  # visible from the onset on
        # the exemplar comes from another performance (another clip's codes)
        own = b.motion[r, 0, 0, 0]
        assert b.prefix[r, 0, 0] != own
    assert not b.visible[2:].any()


def test_family_weights_draw_a_family_more_often() -> None:
    clips = [TokenClip(f"c{i}", "action", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), i, np.int16), [(name, 20, 30)])
             for i, name in enumerate(["sad", "wave", "listen"] * 2)]

    def drawn(**kw: object) -> dict[int, int]:
        s = EpisodeSampler(clips, window=24, max_exemplar=8, **kw)  # type: ignore[arg-type]
        rng = np.random.default_rng(3)
        counts: dict[int, int] = {}
        for _ in range(100):
            b = s.sample(rng, 4, exemplar_fraction=1.0)
            for v in b.motion[:, 0, 0, 0]:
                counts[int(v) % 3] = counts.get(int(v) % 3, 0) + 1  # clip i: family i % 3
        return counts

    alike, listen = drawn(), drawn(family_weights={"listen": 8.0})
    assert all(110 <= alike[f] <= 160 for f in range(3))  # 400 episodes, a third each
    assert listen[2] > 300 and listen[0] + listen[1] < 100  # 8 / 10 of them
    with pytest.raises(Exception, match="family weights must be positive"):
        EpisodeSampler(clips, window=24, max_exemplar=8, family_weights={"sad": 0.0})


def test_episode_sampler_marks_the_action_span() -> None:
    rng = np.random.default_rng(1)
    clips = [TokenClip(f"c{i}", "action", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), i, np.int16), [("sad", 20, 30)]) for i in range(3)]
    s = EpisodeSampler(clips, window=24, max_exemplar=8)
    for _ in range(5):
        b = s.sample(rng, 3, exemplar_fraction=0.67)
        assert not b.span[2].any()  # plain windows have no action span
        for r in range(2):
            span = b.span[r]
            idx = np.flatnonzero(span)
            # the action (latents 20-30 of the clip) lies in the window, contiguous
            assert len(idx) > 0 and np.all(np.diff(idx) == 1)
            assert len(idx) <= 10
            vis = b.visible[r]
            assert vis[idx].all()  # the exemplar is visible wherever the action is


def test_plain_windows_skip_the_excluded_kinds() -> None:
    rng = np.random.default_rng(2)
    clips = [TokenClip("act", "exemplar", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), 7, np.int16), [("sad", 0, 40)]),
             TokenClip("talk", "speech", np.zeros((40, 10, 2), np.int16),
                       np.full((40, 6, 3), 1, np.int16), [])]
    both = EpisodeSampler(clips, window=24, max_exemplar=8)
    calm = EpisodeSampler(clips, window=24, max_exemplar=8, plain_exclude=("exemplar",))
    firsts = {int(both.sample(rng, 1, 0.0).motion[0, 0, 0, 0]) for _ in range(30)}
    assert firsts == {1, 7}
    firsts = {int(calm.sample(rng, 1, 0.0).motion[0, 0, 0, 0]) for _ in range(30)}
    assert firsts == {1}  # the exemplar clip never appears without its exemplar
    # ... but it is still an exemplar episode's source
    assert calm.sample(rng, 1, 1.0).prefix_len[0] > 0


def test_action_weighted_training_runs(tokenizers: Path, tmp_path: Path) -> None:
    extra = {"clips": synthetic_clips(), "tokenizers": str(tokenizers), "overrides": SMALL,
             "window_latents": 8, "exemplar_phase": 0.0, "exemplar_fraction": 1.0,
             "action_weight": 3.0}
    res = train_generator(TrainOptions(out=tmp_path / "w", steps=2, batch_size=2,
                                       progress=False, ckpt_every=10, log_every=1,
                                       ckpt_dir=tmp_path / "ck", extra=extra))
    assert res.steps == 2 and np.isfinite(res.losses["loss"])


def test_train_resume_export_and_load(tokenizers: Path, tmp_path: Path) -> None:
    from echoagent.generator.engine import StreamingEngine
    from echoagent.generator.local import load_lm
    from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer

    out = tmp_path / "w"
    extra = {"clips": synthetic_clips(), "tokenizers": str(tokenizers), "overrides": SMALL,
             "window_latents": 8, "exemplar_phase": 0.0}
    common = dict(out=out, batch_size=2, progress=False, ckpt_every=1, log_every=1,
                  ckpt_dir=tmp_path / "ck", extra=extra)
    first = train_generator(TrainOptions(steps=2, **common))
    assert first.steps == 2 and np.isfinite(first.losses["loss"])
    resumed = train_generator(TrainOptions(steps=4, resume=True, **common))
    assert resumed.steps == 4
    assert "val_ce" in resumed.eval and resumed.eval["val_ce"] > 0
    assert list((tmp_path).glob("tokens-*-train.npz"))  # the token cache was written
    lm = load_lm(out)
    assert lm.cfg.dim == 32
    engine = StreamingEngine(lm, load_audio_tokenizer(tokenizers),
                             load_motion_tokenizer(tokenizers))
    s = engine.new_session()
    chunk = engine.step(s, np.zeros(6400, np.float32))
    assert chunk.rotations.shape == (8, 52, 4)


def test_fine_tuning_starts_from_existing_weights(tokenizers: Path, tmp_path: Path) -> None:
    from echoagent.generator.local import load_lm

    out = tmp_path / "w"
    extra = {"clips": synthetic_clips(), "tokenizers": str(tokenizers), "overrides": SMALL,
             "window_latents": 8}
    common = dict(out=out, batch_size=2, progress=False, ckpt_every=10, log_every=1)
    train_generator(TrainOptions(steps=1, ckpt_dir=tmp_path / "a", extra=extra, lr=0.05,
                                 **common))  # one big step: far from the seed-0 init
    before = load_lm(out).state_dict()
    tuned = dict(extra, init="generator", weights_name="generator_tuned", exemplar_phase=0.0)
    train_generator(TrainOptions(steps=1, ckpt_dir=tmp_path / "b", extra=tuned, lr=1e-12,
                                 **common))
    after = load_lm(out, "generator_tuned").state_dict()
    # a (near) zero learning rate keeps the weights where the first run left them
    for k, v in before.items():
        torch.testing.assert_close(after[k], v, atol=1e-6, rtol=0.0)


def test_onset_mask_keeps_the_first_latents_of_the_span() -> None:
    from echoagent.training.generator import onset_mask

    span = np.zeros((2, 10), bool)
    span[0, 3:9] = True
    got = onset_mask(span, 2)
    assert np.flatnonzero(got[0]).tolist() == [3, 4] and not got[1].any()


def test_span_corruption_only_touches_the_action_context() -> None:
    from echoagent.generator.lm import MotionLM, preset
    from echoagent.generator.patterns import CodeLayout
    from echoagent.training.generator import build_tensors

    layout = CodeLayout(audio_codebook=16, motion_codebook=8, motion_layers=2, motion_parts=3)
    model = MotionLM(preset("tiny", pattern="parallel", layout=layout, **SMALL))
    rng = np.random.default_rng(0)
    t = 6
    span = np.zeros((1, t), bool)
    span[0, 2:5] = True
    batch = EpisodeBatch(audio=rng.integers(0, 16, (1, t, 10, 2)), valid=np.ones((1, t), bool),
                         motion=rng.integers(0, 8, (1, t, 2, 3)),
                         prefix=np.zeros((1, 4, 3), np.int64), prefix_len=np.zeros(1, np.int64),
                         visible=np.zeros((1, t), bool), span=span)
    clean = build_tensors(model, batch, "none", 0.0, np.random.default_rng(1), "cpu")
    dirty = build_tensors(model, batch, "none", 0.0, np.random.default_rng(1), "cpu",
                          span_corruption=1.0)
    ppl = model.pattern.positions_per_latent
    diff = (clean.ids != dirty.ids).any(-1)[0].numpy().reshape(t, ppl).any(-1)
    assert diff[2:5].any() and not diff[:2].any()  # only latents at/after the span's codes
    torch.testing.assert_close(clean.targets, dirty.targets)  # targets stay clean


def test_recreate_command_rebuilds_the_corpus_as_it_was(tmp_path) -> None:
    """The manifest's command must rebuild the same corpus: a corpus with every action
    (nothing held out) needs --include wave."""
    for held_out, flag in ((["wave"], False), ([], True)):
        (tmp_path / "manifest.json").write_text(json.dumps(
            {"hours": 2.0, "seed": 5, "exclude_actions": held_out}))
        cmd = recreate_command(tmp_path, "tiny-finetune", 1600, 0, out="W")
        assert cmd.startswith(f"echoagent corpus build --hours 2.0 --out {tmp_path} --seed 5")
        assert ("--include wave" in cmd) is flag
        # an old manifest (no music_bed key) was built before listen existed
        assert "listen" not in cmd
        assert cmd.endswith("--variant tiny-finetune --steps 1600 --seed 0 --threads 1 --out W")


def test_recreate_command_keeps_every_corpus_option_and_the_learning_rate(tmp_path) -> None:
    """Held-out families included, the music bed, the procedural share and a changed
    learning rate all reach the command (runs of docs/results.md used each)."""
    (tmp_path / "manifest.json").write_text(json.dumps(
        {"hours": 12.0, "seed": 4, "exclude_actions": ["hand_to_ear", "rolling_hands"],
         "music_bed": 0.25, "procedural": 0.5, "causal_gestures": True,
         "turn_stretches": ["speech", "silence"], "dance_arm_blend": 1.0}))
    cmd = recreate_command(tmp_path, "tiny-finetune", 1200, 0, out="W", lr=1e-4)
    build, train = cmd.split(" && ")
    assert build.split(" --seed 4")[1].split() == [
        "--include", "wave", "--include", "listen", "--music-bed", "0.25", "--procedural", "0.5",
        "--causal-gestures", "--turn-stretches", "speech,silence", "--dance-arm-blend", "1"]
    assert train.endswith("--threads 1 --lr 0.0001 --out W")
    (tmp_path / "manifest.json").write_text(json.dumps(
        {"hours": 1.0, "seed": 1, "exclude_actions": ["wave", "listen"], "music_bed": 0.0}))
    assert "--include" not in recreate_command(tmp_path, "tiny", 10, 0)
    assert "--music-bed" not in recreate_command(tmp_path, "tiny", 10, 0)
    assert "--causal-gestures" not in recreate_command(tmp_path, "tiny", 10, 0)
    (tmp_path / "manifest.json").write_text(json.dumps(
        {"hours": 1.0, "seed": 1, "turn_stretches": ["speech", "silence", "music"],
         "dance_arm_blend": 0.4}))
    assert "--turn-stretches" not in recreate_command(tmp_path, "tiny", 10, 0)
    assert "--dance-arm-blend" not in recreate_command(tmp_path, "tiny", 10, 0)


def test_recreate_command_keeps_a_changed_mix(tmp_path) -> None:
    from echoagent.corpus import DEFAULT_MIX

    (tmp_path / "manifest.json").write_text(json.dumps(
        {"hours": 1.0, "seed": 2, "exclude_actions": ["wave"], "mix": {**DEFAULT_MIX, "turns": 0.3}}))
    cmd = recreate_command(tmp_path, "tiny-finetune", 10, 0)
    assert " --mix turns=0.3 " in cmd and cmd.count("--mix") == 1
    (tmp_path / "manifest.json").write_text(json.dumps(
        {"hours": 1.0, "seed": 2, "exclude_actions": ["wave"], "mix": dict(DEFAULT_MIX)}))
    assert "--mix" not in recreate_command(tmp_path, "tiny-finetune", 10, 0)


def test_drop_audio_replaces_only_plain_rows_with_room_tone() -> None:
    from echoagent.training.generator import EpisodeBatch, drop_audio

    rng = np.random.default_rng(0)
    b, t = 64, 12
    batch = EpisodeBatch(
        audio=np.full((b, t, 10, 2), 7, np.int64), motion=np.zeros((b, t, 6, 3), np.int64),
        valid=np.ones((b, t), bool), prefix=np.zeros((b, 4, 3), np.int64),
        prefix_len=np.where(np.arange(b) % 2 == 0, 0, 4), visible=np.zeros((b, t), bool),
        span=np.zeros((b, t), bool))
    tone = [np.full((5, 10, 2), 3, np.int64)]  # shorter than a window: tiled
    rows = drop_audio(batch, tone, 0.5, rng)
    assert 0 < len(rows) < b // 2 + 1 and all(batch.prefix_len[r] == 0 for r in rows)
    assert (batch.audio[rows] == 3).all()
    kept = np.setdiff1d(np.arange(b), rows)
    assert (batch.audio[kept] == 7).all() and (batch.motion == 0).all()
