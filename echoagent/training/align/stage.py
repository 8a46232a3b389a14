"""The `echoagent train align` stage (GRPO or DPO)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.errors import ConfigurationError
from echoagent.training.align.config import F32, STAGE, AlignConfig
from echoagent.training.align.dpo import Pairs, build_pairs, dpo_loss, pair_logprobs
from echoagent.training.align.grpo import grpo_step
from echoagent.training.align.rollouts import PromptSampler
from echoagent.training.align.scoring import RewardFn, RewardModels
from echoagent.training.loop import (
    TrainLoop,
    TrainOptions,
    TrainResult,
    default_ckpt_dir,
    seed_everything,
    write_eval,
)

if TYPE_CHECKING:
    import torch

    from echoagent.generator.lm import MotionLM


def _config(opts: TrainOptions) -> AlignConfig:
    cfg = AlignConfig()
    changes: dict[str, Any] = {k: v for k, v in opts.extra.items() if k in AlignConfig.__dataclass_fields__}
    if opts.steps is not None:
        changes["steps"] = opts.steps
    elif changes.get("method") == "dpo" and "steps" not in changes:
        changes["steps"] = 300
    if opts.lr is not None:
        changes["lr"] = opts.lr
    if opts.batch_size is not None:
        changes["pairs_per_step" if changes.get("method") == "dpo" else "prompts_per_step"] = (
            opts.batch_size)
    cfg = replace(cfg, **changes)
    if cfg.method not in ("grpo", "dpo"):
        raise ConfigurationError(f"align --method must be grpo or dpo, not {cfg.method!r}")
    return cfg


def _reward_fn(opts: TrainOptions) -> RewardFn | None:
    given: RewardFn | None = opts.extra.get("reward")  # a callable (tests, notebooks)
    if given is not None:
        return given
    rewards = opts.extra.get("rewards")
    if rewards is None:
        return None
    return RewardModels(rewards)


def prompt_mels(opts: TrainOptions, names: set[str]) -> dict[str, F32]:
    """Log-mel frames (`echoagent.training.rewards.audio_frames`) of the named clips."""
    from echoagent.training.data import load_training_clips
    from echoagent.training.rewards import audio_frames

    given = opts.extra.get("clips")
    clips = list(given) if given is not None else load_training_clips(opts.corpus, opts.data,
                                                                       opts.joint_map)
    return {c.name: audio_frames(c.audio) for c in clips if c.name in names}


def _copy_tokenizers(src: Path | None, dst: Path) -> None:
    """The init's tokenizers into ``dst`` so it is a complete weights directory."""
    from echoagent.generator.weights import WEIGHTS_DIR, load_weights, read_manifest, save_weights

    if Path(src or WEIGHTS_DIR).resolve() == dst.resolve():
        return
    manifest = read_manifest(src)["files"]
    for name in ("audio_tokenizer", "motion_tokenizer"):
        payload = load_weights(name, src)
        save_weights(name, payload["state_dict"], payload["config"], dst,
                     command=manifest.get(f"{name}.pt", {}).get("command"), meta=payload["meta"])


def train_align(opts: TrainOptions) -> TrainResult:
    import copy

    import torch

    from echoagent.generator.local import load_lm
    from echoagent.generator.weights import save_weights
    from echoagent.training.generator import prepare_data

    cfg = _config(opts)
    if opts.threads is not None:
        torch.set_num_threads(opts.threads)
    init_dir = Path(opts.extra["init"]) if opts.extra.get("init") else None
    init_name = str(opts.extra.get("init_name", "generator"))
    ckpt_dir = Path(opts.ckpt_dir or default_ckpt_dir(opts.out, f"{STAGE}-{cfg.method}"))
    opts = replace(opts, ckpt_dir=ckpt_dir)
    # The init's tokenizers (None: the shipped ones) unless named: the LM reads their codes.
    tok_dir = Path(opts.extra["tokenizers"]) if opts.extra.get("tokenizers") else init_dir
    pairs_file = opts.extra.get("pairs")
    reward = _reward_fn(opts)
    if reward is None and not (cfg.method == "dpo" and pairs_file):
        raise ConfigurationError(f"align --method {cfg.method} needs the reward models: "
                                 "--rewards DIR (from `echoagent train reward-quality` and "
                                 "`reward-align`)" + (" or --pairs FILE" if cfg.method == "dpo" else ""))
    rng = seed_everything(opts.seed)
    policy = load_lm(init_dir, init_name)
    reference = copy.deepcopy(policy).eval()
    for p in reference.parameters():
        p.requires_grad_(False)

    def say(msg: str) -> None:
        if opts.progress:
            print(msg, flush=True)

    data = None
    sampler = None
    if reward is not None:
        data = prepare_data(opts, tok_dir, ckpt_dir)
        mels = prompt_mels(opts, {c.name for c in data.train})
        sampler = PromptSampler(data.train, mels, cfg)
        say(f"align: {cfg.method} from {init_dir or 'the shipped weights'}/{init_name}.pt, "
            f"{len(sampler.clips)} prompt clips")
    motion_tok = data.motion_tok if data is not None else None

    build_stats: dict[str, float] = {}
    pairs: Pairs | None = None
    ref_lp: torch.Tensor | None = None
    if cfg.method == "dpo":
        pairs, build_stats = _dpo_pairs(opts, cfg, reference, motion_tok, sampler, reward, rng,
                                        pairs_file, ckpt_dir, say)
        pairs.validate(policy.cfg.layout)
        with torch.no_grad():
            ref_lp = torch.cat([pair_logprobs(reference, pairs, np.arange(i, min(i + 16, len(pairs))),
                                              cfg.temperature)
                                for i in range(0, len(pairs), 16)], dim=1)

    # DPO holds every 10th pair out: its accuracy there says whether the preference
    # generalises or the policy memorised the training pairs.
    held_out = np.zeros(0, np.int64)
    train_idx = np.arange(len(pairs)) if pairs is not None else held_out
    if pairs is not None and len(pairs) >= 20:
        held_out = np.arange(9, len(pairs), 10)
        train_idx = np.setdiff1d(train_idx, held_out)
    optim = torch.optim.AdamW(policy.parameters(), lr=cfg.lr, weight_decay=0.0, betas=(0.9, 0.95))
    loop = TrainLoop(f"{STAGE}-{cfg.method}", policy, optim, opts, cfg.steps, rng)

    def step_fn(step: int) -> dict[str, float]:
        policy.eval()  # no dropout: the log-probs are those of the policy that sampled
        if cfg.method == "grpo":
            assert sampler is not None and reward is not None
            loss, metrics = grpo_step(policy, reference, motion_tok, sampler.sample(
                rng, cfg.prompts_per_step), reward, cfg, int(rng.integers(2**31)))
        else:
            assert pairs is not None and ref_lp is not None
            idx = rng.choice(train_idx, size=min(cfg.pairs_per_step, len(train_idx)), replace=False)
            lp = pair_logprobs(policy, pairs, idx, cfg.temperature)
            loss, metrics = dpo_loss(lp, ref_lp[:, torch.from_numpy(idx)], cfg.dpo_beta)
        optim.zero_grad(set_to_none=True)
        loss.backward()  # type: ignore[no-untyped-call]
        torch.nn.utils.clip_grad_norm_(policy.parameters(), cfg.grad_clip)
        optim.step()
        return {"loss": float(loss.detach()), **metrics}

    running = loop.run(step_fn)
    policy.eval()
    if len(held_out) and pairs is not None and ref_lp is not None:
        with torch.no_grad():
            lp = pair_logprobs(policy, pairs, held_out, cfg.temperature)
            val_loss, val = dpo_loss(lp, ref_lp[:, torch.from_numpy(held_out)], cfg.dpo_beta)
        build_stats.update({"held_out_pairs": float(len(held_out)),
                            "held_out_loss": float(val_loss),
                            "held_out_accuracy": val["accuracy"],
                            "held_out_margin": val["margin"]})
        say(f"align: held-out pairs {build_stats}")
    weights: list[Path] = []
    if opts.export:
        _copy_tokenizers(tok_dir, Path(opts.out))
        weights.append(save_weights(
            cfg.weights_name, dict(policy.state_dict()), policy.cfg.to_dict(), opts.out,
            command=_recreate_command(opts, cfg),
            meta={"stage": f"{STAGE}-{cfg.method}", "init": str(init_dir or "shipped"),
                  "align": {k: v for k, v in asdict(cfg).items()}, "steps": loop.step,
                  "seed": opts.seed, "pairs": build_stats, "running": running}))
    result = TrainResult(f"{STAGE}-{cfg.method}", loop.step, loop.seconds, running, build_stats,
                         weights)
    write_eval(ckpt_dir, f"{STAGE}-{cfg.method}", result)
    return result


def _recreate_command(opts: TrainOptions, cfg: AlignConfig) -> str:
    """The `echoagent train align` line that made these weights (for the manifest)."""
    parts = [f"echoagent train align --method {cfg.method}"]
    for flag, value in (("--corpus", opts.corpus), ("--data", opts.data),
                        ("--rewards", opts.extra.get("rewards")), ("--pairs", opts.extra.get("pairs")),
                        ("--init", opts.extra.get("init"))):
        if value:
            parts.append(f"{flag} {value}")
    parts.append(f"--steps {cfg.steps} --lr {cfg.lr:g} --seed {opts.seed} --out OUT")
    return " ".join(parts)


def _dpo_pairs(opts: TrainOptions, cfg: AlignConfig, reference: MotionLM, motion_tok: Any,
               sampler: PromptSampler | None, reward: RewardFn | None, rng: np.random.Generator,
               pairs_file: Any, ckpt_dir: Path, say: Callable[[str], None]
               ) -> tuple[Pairs, dict[str, float]]:
    """A user's pairs file, or the pairs built once from the reference's rollouts (kept in
    ``ckpt_dir/pairs.npz`` so a resumed run trains on the same pairs)."""
    if pairs_file:
        pairs = Pairs.load(pairs_file)
        say(f"align: {len(pairs)} pairs from {pairs_file}")
        return pairs, {"pairs": float(len(pairs))}
    cached = ckpt_dir / "pairs.npz"
    if cached.exists():
        pairs = Pairs.load(cached)
        say(f"align: {len(pairs)} pairs from {cached}")
        return pairs, {"pairs": float(len(pairs))}
    assert sampler is not None and reward is not None
    pair_rng = np.random.default_rng(opts.seed + 1)  # independent of the training draws
    pairs, stats = build_pairs(reference, motion_tok, sampler, reward, cfg, pair_rng, say)
    pairs.save(cached)
    say(f"align: {len(pairs)} pairs ({stats}) -> {cached}")
    return pairs, stats
