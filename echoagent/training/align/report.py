"""Rewards of aligned models on held-out prompts (``python -m echoagent.training.align
report``) and preference files as pairs (``... pairs``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echoagent.training.align.config import AlignConfig
from echoagent.training.align.dpo import pairs_from_preferences
from echoagent.training.align.rollouts import (
    PromptSampler,
    rollout,
    rollout_clips,
    rollout_positions,
    sequence_logprobs,
)
from echoagent.training.align.scoring import (
    RewardModels,
    adherence,
    mean_speed,
    peak_acceleration,
    score_rollouts,
)
from echoagent.training.align.stage import prompt_mels
from echoagent.training.loop import TrainOptions


def heldout_rewards(weights: list[tuple[str, Path | None]], rewards: Path | str,
                    corpus: Path | str, prompts: int = 96, group: int = 4, seed: int = 7,
                    cfg: AlignConfig | None = None) -> dict[str, dict[str, float]]:
    """Each model's rollouts on the same held-out prompts (the corpus' validation split):
    mean quality and alignment reward, share of rollouts passing the rule checks, and the
    KL to the first model (per token). Each model samples with its own seed, so a model
    listed twice shows the sampling noise of the table."""
    import tempfile

    import torch

    from echoagent.generator.local import load_lm
    from echoagent.generator.weights import load_motion_tokenizer
    from echoagent.training.generator import prepare_data

    cfg = cfg or AlignConfig()
    reward = RewardModels(rewards)
    base_dir = weights[0][1]
    with tempfile.TemporaryDirectory() as tmp:  # the token cache, nothing to keep
        opts = TrainOptions(out=Path(tmp), corpus=Path(corpus), progress=False)
        data = prepare_data(opts, base_dir, Path(tmp) / "ckpt")
    mels = prompt_mels(opts, {c.name for c in data.val})
    held = PromptSampler(data.val, mels, cfg).sample(np.random.default_rng(seed), prompts)
    rows = held.repeat(group)
    mt = load_motion_tokenizer(base_dir)
    truth = rollout_positions(mt, np.concatenate([rows.context, rows.truth], 1),
                              cfg.context_latents)
    first = load_lm(base_dir)
    ex = rows.exemplars
    sent = np.array([a is not None for a in ex.actions]) if ex is not None else np.zeros(len(rows.kinds), bool)
    out: dict[str, dict[str, float]] = {}
    for i, (label, directory) in enumerate(weights):
        lm = load_lm(directory)
        codes = rollout(lm, rows, cfg.temperature, seed + 1000 * i)
        pos, parts, ok = score_rollouts(mt, held, group, codes, cfg.context_latents, reward)
        clips = rollout_clips(mt, codes, cfg.context_latents)
        adheres = adherence(clips, ex)
        with torch.no_grad():
            _, lp = sequence_logprobs(lm, rows.audio, codes, cfg.context_latents, cfg.temperature, ex)
            _, ref = sequence_logprobs(first, rows.audio, codes, cfg.context_latents,
                                       cfg.temperature, ex)
        key, again = label, 1
        while key in out:  # the same model listed again: its own row
            again += 1
            key = f"{label} ({again})"
        out[key] = {
            "quality": float(parts["quality"].mean()), "align": float(parts["align"].mean()),
            "rules_pass": float(ok.mean()),
            "adherence": float(adheres[sent].mean()) if sent.any() else float("nan"),
            "kl_to_first": float((lp.exp() * (lp - ref)).sum(-1).mean()),
            "speed": float(mean_speed(pos).mean()),
            "peak_acc": float(np.median(peak_acceleration(pos)))}
    out["ground truth"] = {**{k: float(v.mean()) for k, v in reward(truth, rows.mel).items()},
                           "rules_pass": 1.0, "adherence": float("nan"), "kl_to_first": float("nan"),
                           "speed": float(mean_speed(truth).mean()),
                           "peak_acc": float(np.median(peak_acceleration(truth)))}
    return out


def rewards_markdown(table: dict[str, dict[str, float]], prompts: int, group: int) -> str:
    lines = [f"Held-out prompts ({prompts} windows of the corpus' validation split x {group} "
             "rollouts each, temperature 0.5; rewards on the rollout's 2 s):", "",
             "| model | quality reward | alignment reward | passes rule checks | action "
             "detected (prompts that send one) | KL to stage 2 (per token) | joint speed (m/s) "
             "| peak acceleration (m/s^2, median) |",
             "|---|---|---|---|---|---|---|---|"]
    for label, r in table.items():
        kl = "-" if not np.isfinite(r["kl_to_first"]) else f"{r['kl_to_first']:.4f}"
        act = "-" if not np.isfinite(r["adherence"]) else f"{100 * r['adherence']:.0f}%"
        lines.append(f"| {label} | {r['quality']:.3f} | {r['align']:.3f} | "
                     f"{100 * r['rules_pass']:.0f}% | {act} | {kl} | {r['speed']:.3f} | "
                     f"{r['peak_acc']:.1f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``report``: rewards of aligned models on held-out prompts; ``pairs``: preference
    files from the comparison page as a DPO pairs file (``--pairs`` of `train align`)."""
    import argparse

    import torch

    ap = argparse.ArgumentParser(prog="python -m echoagent.training.align")
    sub = ap.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="rewards of aligned models on held-out prompts")
    rep.add_argument("weights", nargs="+", help="LABEL=DIR (the first is the baseline; "
                                                "DIR 'shipped' for the shipped weights)")
    rep.add_argument("--rewards", required=True)
    rep.add_argument("--corpus", required=True)
    rep.add_argument("--prompts", type=int, default=96)
    rep.add_argument("--group", type=int, default=4)
    rep.add_argument("--threads", type=int, default=1)
    prs = sub.add_parser("pairs", help="echoagent.preference/1 files -> a pairs file")
    prs.add_argument("preferences", nargs="+", help="preference JSON files or folders of them")
    prs.add_argument("--recordings", required=True, help="the folder holding the recordings")
    prs.add_argument("--tokenizers", default=None, help="weights dir (default: shipped)")
    prs.add_argument("--out", required=True, help="the .npz to write")
    args = ap.parse_args(argv)
    if args.command == "pairs":
        files = [f for p in map(Path, args.preferences)
                 for f in (sorted(p.glob("*.json")) if p.is_dir() else [p])]
        pairs = pairs_from_preferences(files, args.recordings, args.tokenizers)
        print(f"{len(pairs)} pairs from {len(files)} files -> {pairs.save(args.out)}")
        return 0
    torch.set_num_threads(args.threads)
    models = []
    for item in args.weights:
        label, _, directory = item.rpartition("=")
        models.append((label or directory, None if directory == "shipped" else Path(directory)))
    table = heldout_rewards(models, args.rewards, args.corpus, args.prompts, args.group)
    print(rewards_markdown(table, args.prompts, args.group))
    return 0
