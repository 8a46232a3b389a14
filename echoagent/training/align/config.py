"""Settings of the alignment stage and the names its modules share."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

STAGE = "align"
PAIRS_FORMAT = "echoagent.pairs/1"
I64 = npt.NDArray[np.int64]
F32 = npt.NDArray[np.float32]
Method = Literal["grpo", "dpo"]


@dataclass(frozen=True)
class AlignConfig:
    method: Method = "grpo"
    steps: int = 240  # DPO: 300 unless given (`_config`)
    lr: float = 5e-5
    prompts_per_step: int = 2  # GRPO: groups per update
    group: int = 30  # GRPO rollouts per prompt (the paper: 30)
    kl_beta: float = 0.01  # GRPO: weight of KL(policy || reference) (the paper: 0.01)
    dpo_beta: float = 0.1  # DPO's beta (the paper: 0.1)
    dpo_group: int = 8  # DPO: rollouts per prompt a pair is picked from
    dpo_prompts: int = 2000  # DPO: prompts rolled out to build pairs (480 were too few)
    pairs_per_step: int = 8  # DPO batch
    min_margin: float = 0.05  # DPO: least reward gap between chosen and rejected
    # Share of prompts that send an action: the context ends where a performance of it
    # starts, the exemplar is another performance, and the rule checks ask its detector.
    action_share: float = 0.25
    context_latents: int = 4  # ground-truth motion before the rollout (0.5 s)
    rollout_latents: int = 16  # 2.13 s: the rewards' 2 s window plus two frames
    temperature: float = 0.5  # the engine's default (GeneratorConfig.temperature)
    quality_weight: float = 1.0
    align_weight: float = 1.0
    # GRPO: weight of passing `rule_checks` (1 or 0 per rollout) in the reward. Without it
    # the policy bought alignment reward with restless silence (docs/results.md).
    rules_weight: float = 1.0
    grad_clip: float = 1.0
    weights_name: str = "generator"
    # Clip kinds never used as prompts: without their exemplar, action clips would reward
    # acting unasked (the generator's fine-tune excludes them the same way).
    exclude_kinds: tuple[str, ...] = ("exemplar", "action_episode")
