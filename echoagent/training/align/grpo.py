"""GRPO: group rollouts, advantages normalised within the group, a KL-regularised
policy gradient."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.training.align.config import F32, AlignConfig
from echoagent.training.align.rollouts import Prompts, rollout, sequence_logprobs
from echoagent.training.align.scoring import RewardFn, score_rollouts, total_reward

if TYPE_CHECKING:
    import torch

    from echoagent.generator.lm import MotionLM


def group_advantages(rewards: F32, group: int) -> F32:
    """Rewards (N * group,) normalised within each group of ``group`` consecutive rows."""
    r = rewards.reshape(-1, group)
    adv: F32 = ((r - r.mean(1, keepdims=True)) / (r.std(1, keepdims=True) + 1e-4)).reshape(
        -1).astype(np.float32)
    return adv


def grpo_step(policy: MotionLM, reference: MotionLM, motion_tok: Any, prompts: Prompts,
              reward: RewardFn, cfg: AlignConfig, seed: int) -> tuple[torch.Tensor, dict[str, float]]:
    """One GRPO loss over ``group`` rollouts of each prompt: (loss, metrics)."""
    import torch

    rows = prompts.repeat(cfg.group)
    codes = rollout(policy, rows, cfg.temperature, seed)
    c_lat = cfg.context_latents
    _, parts, ok = score_rollouts(motion_tok, prompts, cfg.group, codes, c_lat, reward)
    if cfg.rules_weight:
        parts["rules"] = ok.astype(np.float32)
    r = total_reward(parts, cfg)
    adv = torch.from_numpy(group_advantages(r, cfg.group))
    ex = rows.exemplars
    token, logp = sequence_logprobs(policy, rows.audio, codes, c_lat, cfg.temperature, ex)
    with torch.no_grad():
        _, ref_logp = sequence_logprobs(reference, rows.audio, codes, c_lat, cfg.temperature, ex)
    kl = (logp.exp() * (logp - ref_logp)).sum(-1).mean()
    pg = -(adv * token.mean(dim=(1, 2, 3))).mean()
    loss = pg + cfg.kl_beta * kl
    metrics = {"reward": float(r.mean()), "kl": float(kl.detach()), "pg": float(pg.detach())}
    metrics.update({name: float(v.mean()) for name, v in parts.items()})
    return loss, metrics
