"""RL alignment (echoagent.training.align): rollouts, log-probs, GRPO, DPO, the stage."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from typer.testing import CliRunner

from echoagent.training import align as A
from echoagent.training.generator import TokenClip
from echoagent.training.loop import TrainOptions, run_stage

from .test_generator import SMALL, synthetic_clips

SMALL_LONG = {**SMALL, "context_latents": 8}


@pytest.fixture(scope="module")
def weights(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A complete tiny weights directory: random tokenizers and a 3-step generator."""
    from echoagent.generator.audio_tokenizer import AudioTokenizer
    from echoagent.generator.motion_tokenizer import MotionTokenizer
    from echoagent.generator.weights import save_weights
    from echoagent.training.generator import train_generator

    d = tmp_path_factory.mktemp("align-w")
    torch.manual_seed(0)
    at, mt = AudioTokenizer(), MotionTokenizer()
    save_weights("audio_tokenizer", at.state_dict(), at.config.to_dict(), d)
    save_weights("motion_tokenizer", mt.state_dict(), mt.config.to_dict(), d)
    extra = {"clips": synthetic_clips(), "tokenizers": str(d), "overrides": SMALL_LONG,
             "window_latents": 8, "exemplar_phase": 1.0}
    train_generator(TrainOptions(out=d, steps=3, batch_size=2, progress=False,
                                 ckpt_dir=d / "ck", extra=extra))
    return d


def _prompts(lm, n: int = 2, c: int = 2, l: int = 4, seed: int = 0) -> A.Prompts:  # noqa: E741
    rng = np.random.default_rng(seed)
    lay = lm.cfg.layout
    shape = (lay.motion_layers, lay.motion_parts)
    return A.Prompts(rng.integers(0, lay.audio_codebook, (n, c + l, 10, 2)),
                     rng.integers(0, lay.motion_codebook, (n, c, *shape)),
                     np.zeros((n, 60, 32), np.float32), ["speech"] * n,
                     rng.integers(0, lay.motion_codebook, (n, l, *shape)))


def test_teacher_forced_logprobs_equal_what_streaming_sampled(weights: Path, monkeypatch) -> None:
    from echoagent.generator.local import load_lm

    lm = load_lm(weights)
    p = _prompts(lm, n=3)
    seen: list[torch.Tensor] = []
    sample = A._RowSampler.__call__

    def record(self: A._RowSampler, logits: torch.Tensor) -> torch.Tensor:
        out = sample(self, logits)
        lp = torch.log_softmax(logits / self.temperature, -1).gather(-1, out[..., None])[..., 0]
        seen.append(lp)
        return out

    monkeypatch.setattr(A._RowSampler, "__call__", record)
    codes = A.rollout(lm, p, 0.7, seed=1)
    lay = lm.cfg.layout
    assert np.array_equal(codes[:, :2], p.context)  # the context is kept as given
    streamed = torch.stack(seen).view(4, lay.motion_layers, 3, lay.motion_parts).permute(2, 0, 1, 3)
    token, logp = A.sequence_logprobs(lm, p.audio, codes, 2, 0.7)
    torch.testing.assert_close(token, streamed, atol=1e-4, rtol=0)
    assert logp.shape[-1] == lay.motion_codebook


def test_logprobs_with_an_exemplar_equal_what_streaming_sampled(weights: Path, monkeypatch) -> None:
    from echoagent.generator.local import load_lm

    lm = load_lm(weights)
    p = _prompts(lm, n=3)
    rng = np.random.default_rng(9)
    codes = rng.integers(0, lm.cfg.layout.motion_codebook, (3, 4, lm.cfg.layout.motion_parts))
    p.exemplars = A.Exemplars(codes, np.array([4, 0, 2]), ["wave", None, "sad"])
    seen: list[torch.Tensor] = []
    sample = A._RowSampler.__call__

    def record(self: A._RowSampler, logits: torch.Tensor) -> torch.Tensor:
        out = sample(self, logits)
        seen.append(torch.log_softmax(logits / self.temperature, -1).gather(-1, out[..., None])[..., 0])
        return out

    monkeypatch.setattr(A._RowSampler, "__call__", record)
    out = A.rollout(lm, p, 0.7, seed=2)
    lay = lm.cfg.layout
    streamed = torch.stack(seen).view(4, lay.motion_layers, 3, lay.motion_parts).permute(2, 0, 1, 3)
    token, _ = A.sequence_logprobs(lm, p.audio, out, 2, 0.7, p.exemplars)
    torch.testing.assert_close(token, streamed, atol=1e-4, rtol=0)
    plain, _ = A.sequence_logprobs(lm, p.audio, out, 2, 0.7)
    assert not torch.allclose(token[0], plain[0], atol=1e-3)  # the exemplar changes row 0
    torch.testing.assert_close(token[1], plain[1], atol=1e-5, rtol=0)  # and not row 1


def test_action_prompts_end_their_context_where_the_performance_starts() -> None:
    clips = [TokenClip(f"c{i}", "action_episode", np.zeros((30, 10, 2), np.int64),
                         np.full((30, 6, 3), i, np.int64), [("wave", 8, 16)]) for i in range(2)]
    clips.append(TokenClip("s", "speech", np.zeros((30, 10, 2), np.int64),
                             np.zeros((30, 6, 3), np.int64), [("salute", 8, 12)]))
    mels = {c.name: np.zeros((120, 32), np.float32) for c in clips}
    cfg = A.AlignConfig(context_latents=4, rollout_latents=16, action_share=0.5)
    p = A.PromptSampler(clips, mels, cfg).sample(np.random.default_rng(0), 4)
    assert p.exemplars is not None and p.exemplars.actions == ["wave", "wave", None, None]
    for i in range(2):  # window starts 4 latents before the onset; the exemplar is the other clip's
        own = int(p.context[i, 0, 0, 0])
        assert p.kinds[i] == "action_episode"
        assert (p.exemplars.codes[i, :8] == 1 - own).all() and p.exemplars.lengths[i] == 8
    assert p.kinds[2:] == ["speech", "speech"]  # plain prompts never come from action clips
    assert "salute" not in A.PromptSampler(clips, mels, cfg).action_starts  # no detector


def test_rollouts_are_seeded(weights: Path) -> None:
    from echoagent.generator.local import load_lm

    lm = load_lm(weights)
    p = _prompts(lm).repeat(4)
    a, b, c = (A.rollout(lm, p, 1.0, seed=s) for s in (3, 3, 4))
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert not np.array_equal(a[0], a[1])  # rows of one group differ


def test_group_advantages_normalise_within_each_group() -> None:
    adv = A.group_advantages(np.array([1, 2, 3, 10, 10, 40], np.float32), 3)
    np.testing.assert_allclose(adv.reshape(2, 3).mean(1), 0, atol=1e-6)
    np.testing.assert_allclose(adv.reshape(2, 3).std(1), 1, atol=1e-3)
    assert adv[2] > adv[1] > adv[0] and adv[5] > adv[3] == adv[4]


def test_total_reward_weighs_each_part() -> None:
    parts = {"quality": np.array([1.0, 0.5], np.float32), "align": np.array([0.2, 0.4], np.float32),
             "rules": np.array([1.0, 0.0], np.float32)}
    cfg = A.AlignConfig(quality_weight=1.0, align_weight=2.0, rules_weight=0.5)
    np.testing.assert_allclose(A.total_reward(parts, cfg), [1.9, 1.3], rtol=1e-6)
    np.testing.assert_allclose(A.total_reward({"quality": parts["quality"]}, cfg), [1.0, 0.5])


def _codes_reward(target: int) -> A.RewardFn:
    """A reward read off the positions: higher the closer the left wrist is to ``target``
    cm above the hips (any function the policy can move will do)."""

    def reward(pos: np.ndarray, mel: np.ndarray) -> dict[str, np.ndarray]:
        return {"quality": -np.abs(pos[:, :, 15, 1].mean(1) * 100 - target).astype(np.float32)}

    return reward


def test_one_grpo_step_moves_probability_towards_the_better_rollouts(weights: Path) -> None:
    from echoagent.generator.local import load_lm
    from echoagent.generator.weights import load_motion_tokenizer

    policy, reference = load_lm(weights), load_lm(weights)
    mt = load_motion_tokenizer(weights)
    cfg = A.AlignConfig(group=8, context_latents=2, rollout_latents=16, temperature=1.0,
                        rules_weight=0.0)
    p = _prompts(policy, n=1, c=2, l=16)
    loss, metrics = A.grpo_step(policy, reference, mt, p, _codes_reward(0), cfg, seed=5)
    assert metrics["kl"] == pytest.approx(0.0, abs=1e-6)  # the policy is the reference
    # the same rollouts again (same seed), to read their log-probs before and after
    rows = p.repeat(cfg.group)
    codes = A.rollout(policy, rows, 1.0, seed=5)
    adv = A.group_advantages(A.total_reward(_codes_reward(0)(
        A.rollout_positions(mt, codes, 2), rows.mel), cfg), cfg.group)
    before = A.sequence_logprobs(policy, rows.audio, codes, 2, 1.0)[0].mean(dim=(1, 2, 3))
    opt = torch.optim.SGD(policy.parameters(), lr=0.5)
    loss.backward()
    opt.step()
    after = A.sequence_logprobs(policy, rows.audio, codes, 2, 1.0)[0].mean(dim=(1, 2, 3))
    gain = (after - before).detach().numpy()
    assert gain[np.argmax(adv)] > gain[np.argmin(adv)]
    assert np.corrcoef(gain, adv)[0, 1] > 0.5


def test_dpo_loss_starts_at_log_two_and_training_prefers_the_chosen(weights: Path) -> None:
    from echoagent.generator.local import load_lm

    policy = load_lm(weights)
    p = _prompts(policy, n=4, c=2, l=4)
    chosen = A.rollout(policy, p, 1.0, seed=1)
    rejected = A.rollout(policy, p, 1.0, seed=2)
    pairs = A.Pairs(p.audio, chosen, rejected, 2, ["test"] * 4, np.zeros(4, np.float32))
    idx = np.arange(4)
    with torch.no_grad():
        ref = A.pair_logprobs(policy, pairs, idx, 1.0)
    loss, m = A.dpo_loss(A.pair_logprobs(policy, pairs, idx, 1.0), ref, 0.1)
    assert float(loss.detach()) == pytest.approx(np.log(2), abs=1e-4)
    opt = torch.optim.Adam(policy.parameters(), lr=1e-3)
    for _ in range(5):
        loss, m = A.dpo_loss(A.pair_logprobs(policy, pairs, idx, 1.0), ref, 0.1)
        opt.zero_grad()
        loss.backward()
        opt.step()
    loss, m = A.dpo_loss(A.pair_logprobs(policy, pairs, idx, 1.0), ref, 0.1)
    assert float(loss.detach()) < np.log(2) - 0.05 and m["accuracy"] == 1.0 and m["margin"] > 0


def test_pairs_round_trip_and_reject_what_does_not_fit(weights: Path, tmp_path: Path) -> None:
    from echoagent.errors import ConfigurationError
    from echoagent.generator.local import load_lm

    lm = load_lm(weights)
    p = _prompts(lm, n=2)
    codes = A.rollout(lm, p, 1.0, seed=0)
    pairs = A.Pairs(p.audio, codes, codes[::-1].copy(), 2, ["rater-1", "rater-2"],
                    np.array([0.5, 0.1], np.float32))
    back = A.Pairs.load(pairs.save(tmp_path / "p.npz"))
    assert np.array_equal(back.chosen, codes) and back.source == ["rater-1", "rater-2"]
    assert back.exemplars is None
    back.validate(lm.cfg.layout)
    pairs.exemplars = A.Exemplars(np.ones((2, 3, lm.cfg.layout.motion_parts), np.int64),
                                  np.array([3, 0]), ["wave", None])
    back = A.Pairs.load(pairs.save(tmp_path / "px.npz"))
    assert back.exemplars is not None and back.exemplars.actions == ["wave", None]
    assert back.exemplars.lengths.tolist() == [3, 0] and (back.exemplars.codes == 1).all()
    bad = A.Pairs(p.audio, codes + lm.cfg.layout.motion_codebook, codes, 2, ["x", "y"],
                  np.zeros(2, np.float32))
    with pytest.raises(ConfigurationError, match="motion codes must lie"):
        bad.validate(lm.cfg.layout)
    with pytest.raises(ConfigurationError, match="disagree in shape"):
        A.Pairs(p.audio, codes, codes[:1], 2, ["x", "y"], np.zeros(2, np.float32)).validate()
    np.savez(tmp_path / "other.npz", x=np.zeros(1))
    with pytest.raises(ConfigurationError, match="not a echoagent.pairs/1 file"):
        A.Pairs.load(tmp_path / "other.npz")


def test_rule_checks_veto_pops_and_restless_silence() -> None:
    t = np.linspace(0, 2, 64, dtype=np.float32)
    truth = np.zeros((3, 64, 22, 3), np.float32)
    truth[..., 1] = 0.01 * np.sin(3 * t)[None, :, None]  # breathing
    calm = truth.copy()
    pop = truth.copy()
    pop[1, 30:, 5] += 0.2  # a joint jumps 20 cm in one frame
    restless = truth.copy()
    restless[2, :, :, 0] += 0.1 * np.sin(2 * t)[:, None]  # slow, but never still
    rows = np.stack([calm[0], pop[1], restless[2]])
    ok = A.rule_checks(rows, truth, ["speech", "speech", "idle"])
    assert ok.tolist() == [True, False, False]
    assert A.rule_checks(rows[2:], truth[2:], ["speech"]).tolist() == [True]  # talking may move


def test_adherence_asks_the_sent_actions_detector() -> None:
    from echoagent.motion.clip import MotionClip
    from echoagent.motion.skeleton import NUM_JOINTS

    still = MotionClip(np.zeros((60, 3), np.float32) + [0, 0.95, 0],
                       np.tile(np.array([1, 0, 0, 0], np.float32), (60, NUM_JOINTS, 1)), 30)
    ex = A.Exemplars(np.zeros((2, 1, 3), np.int64), np.array([1, 0]), ["raise_up_both_hands", None])
    assert A.adherence([still, still], ex).tolist() == [False, True]  # a rest pose raises nothing
    assert A.adherence([still], None).tolist() == [True]


def test_the_stage_trains_resumes_and_writes_a_complete_weights_dir(weights: Path,
                                                                    tmp_path: Path) -> None:
    from echoagent.generator.local import build_engine

    out = tmp_path / "grpo"
    extra = {"method": "grpo", "clips": synthetic_clips(), "init": str(weights),
             "reward": _codes_reward(5), "group": 4, "prompts_per_step": 1,
             "context_latents": 2, "rollout_latents": 15}
    common = dict(out=out, progress=False, ckpt_every=1, log_every=1, extra=extra)
    first = run_stage("align", TrainOptions(steps=2, **common))
    assert first.steps == 2 and {"reward", "kl", "quality"} <= set(first.losses)
    more = run_stage("align", TrainOptions(steps=3, resume=True, **common))
    assert more.steps == 3
    engine = build_engine(out)  # the tokenizers came along
    chunk = engine.step(engine.new_session(), np.zeros(6400, np.float32))
    assert chunk.rotations.shape == (8, 52, 4)


def test_dpo_stage_builds_pairs_once_and_trains_on_them(weights: Path, tmp_path: Path) -> None:
    out = tmp_path / "dpo"
    extra = {"method": "dpo", "clips": synthetic_clips(), "init": str(weights),
             "reward": _codes_reward(5), "dpo_group": 4, "dpo_prompts": 6, "min_margin": 0.0,
             "context_latents": 2, "rollout_latents": 15, "pairs_per_step": 2}
    res = run_stage("align", TrainOptions(out=out, steps=2, progress=False, extra=extra))
    assert res.eval["pairs"] >= 1 and "accuracy" in res.losses
    pairs_file = out / "ckpt" / "align-dpo" / "pairs.npz"
    pairs = A.Pairs.load(pairs_file)
    assert pairs.source[0] == "rewards+rules" and (pairs.margin >= 0).all()
    # a user's own pairs need no rewards at all
    user = run_stage("align", TrainOptions(out=tmp_path / "user", steps=1, progress=False,
                                           extra={"method": "dpo", "init": str(weights),
                                                  "pairs": str(pairs_file)}))
    assert user.steps == 1 and "held_out_accuracy" not in user.eval  # too few to hold out
    from echoagent.generator.weights import read_manifest

    made_by = read_manifest(tmp_path / "user")["files"]["generator.pt"]["command"]
    assert f"--pairs {pairs_file}" in made_by and "--corpus" not in made_by
    many = A.Pairs(*(np.concatenate([x] * 20)[:20] for x in (pairs.audio, pairs.chosen,
                                                              pairs.rejected)),
                   pairs.context, (pairs.source * 20)[:20], np.zeros(20, np.float32))
    held = run_stage("align", TrainOptions(out=tmp_path / "many", steps=1, progress=False,
                                           extra={"method": "dpo", "init": str(weights),
                                                  "pairs": str(many.save(tmp_path / "m.npz"))}))
    assert held.eval["held_out_pairs"] == 2 and 0 <= held.eval["held_out_accuracy"] <= 1


def test_cli_explains_what_align_needs(tmp_path: Path) -> None:
    from echoagent.cli import app

    runner = CliRunner()
    res = runner.invoke(app, ["train", "align", "--corpus", str(tmp_path), "--out", str(tmp_path)])
    assert res.exit_code != 0 and "--rewards DIR" in res.output
    res = runner.invoke(app, ["train", "generator", "--corpus", str(tmp_path), "--out",
                              str(tmp_path), "--method", "dpo"])
    assert res.exit_code != 0 and "belong to `train align`" in res.output
    res = runner.invoke(app, ["train", "align", "--corpus", str(tmp_path), "--out",
                              str(tmp_path), "--method", "ppo", "--rewards", str(tmp_path)])
    assert res.exit_code != 0 and "grpo or dpo" in res.output


def _recording(folder: Path, features: np.ndarray, audio: np.ndarray) -> str:
    import hashlib

    from echoagent.audio.wav import write_wav
    from echoagent.motion.bvh import write_bvh
    from echoagent.motion.features import features_to_clip

    folder.mkdir(parents=True)
    write_bvh(folder / "motion.bvh", features_to_clip(features))
    write_wav(folder / "audio.wav", audio, 24_000)
    return hashlib.sha256((folder / "motion.bvh").read_bytes()).hexdigest()


def test_human_preferences_become_pairs(weights: Path, tmp_path: Path) -> None:
    import json

    from echoagent.errors import ConfigurationError

    rng = np.random.default_rng(4)
    audio = (0.1 * rng.standard_normal(200 * 800)).astype(np.float32)
    feats = 0.3 * rng.standard_normal((200, 316)).astype(np.float32)
    sha = {name: _recording(tmp_path / "recs" / name, feats + 0.2 * i, audio)
           for i, name in enumerate(("run-a", "run-b"))}

    def pref(score: int, name: str) -> Path:
        path = tmp_path / name
        path.write_text(json.dumps({
            "format": "echoagent.preference/1", "score": score, "shown_left": "b",
            "a": {"name": "run-a", "motion_sha256": sha["run-a"]},
            "b": {"name": "run-b", "motion_sha256": sha["run-b"]}, "rater": "pat"}))
        return path

    pairs = A.pairs_from_preferences([pref(-2, "p1.json"), pref(0, "tie.json")],
                                     tmp_path / "recs", weights, window=20)
    assert len(pairs) == 2 and pairs.context == 0  # 50 latents: two 20-latent stretches
    assert pairs.source == ["pat", "pat"] and pairs.margin.tolist() == [1.0, 1.0]
    from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer
    from echoagent.training.data import load_paired_files
    from echoagent.training.generator import tokenize_clips

    b = tokenize_clips([load_paired_files(tmp_path / "recs" / "run-b" / "motion.bvh",
                                          tmp_path / "recs" / "run-b" / "audio.wav", "b")],
                       load_audio_tokenizer(weights), load_motion_tokenizer(weights))[0]
    assert np.array_equal(pairs.chosen[0], b.motion[:20])  # B was preferred
    with pytest.raises(ConfigurationError, match="no preference"):
        A.pairs_from_preferences([pref(0, "tie2.json")], tmp_path / "recs", weights)
    (tmp_path / "recs" / "run-a" / "motion.bvh").write_text("HIERARCHY\n")
    with pytest.raises(ConfigurationError, match="not the motion that was judged"):
        A.pairs_from_preferences([pref(1, "p2.json")], tmp_path / "recs", weights)


def test_heldout_report_scores_each_model_on_the_same_prompts(weights: Path, tmp_path: Path) -> None:
    from echoagent.corpus import build_corpus
    from echoagent.generator.weights import save_weights
    from echoagent.training.rewards import build_alignment_model, build_quality_model

    corpus = tmp_path / "corpus"
    build_corpus(corpus, hours=0.1, seed=5)
    torch.manual_seed(0)
    for name, model in (("reward_quality", build_quality_model()),
                        ("reward_align", build_alignment_model())):
        save_weights(name, model.state_dict(), {"width": 64}, tmp_path / "rw")
    table = A.heldout_rewards([("base", weights), ("base", weights)], tmp_path / "rw", corpus,
                              prompts=4, group=2)
    assert list(table) == ["base", "base (2)", "ground truth"]
    assert table["base"]["kl_to_first"] == pytest.approx(0.0, abs=1e-6)
    assert table["base"]["quality"] != table["base (2)"]["quality"]  # its own samples
    assert table["ground truth"]["rules_pass"] == 1.0
    md = A.rewards_markdown(table, 4, 2)
    assert md.count("\n| ") == 4 and "4 windows" in md  # the header and three rows
