"""RL alignment of the generator LM: GRPO and DPO (the paper's third stage; issue 21).

    echoagent train align --method grpo --corpus C --rewards R --out W   # from the shipped LM
    echoagent train align --method dpo  --corpus C --rewards R --out W
    echoagent train align --method dpo  --corpus C --pairs P.npz --out W  # your own labels

Both start from a policy (``--init DIR``, default the shipped weights) and keep a frozen
copy of it as the reference. A *prompt* is a window of a training clip: its audio codes
and its first ``context_latents`` ground-truth motion latents (what the streaming
generator would have produced so far); a *rollout* samples the next ``rollout_latents``
latents from the policy at the engine's temperature, exactly as the streaming engine
does (`MotionLM.decode_latent`, batched over rows).

* **GRPO** (`grpo_step`): ``group`` rollouts of each prompt (the paper: 30), each scored
  by the reward models (motion quality + audio-motion alignment, on the rollout's 2 s
  decoded through the motion tokenizer); advantages are the rewards normalised within
  the group; the loss is the policy gradient of the per-token mean log-probability
  times the advantage plus ``kl_beta`` (the paper: 0.01) times the exact per-token
  KL(policy || reference). One update per batch of groups (on-policy, so the PPO ratio
  is 1 and needs no clipping).
* **DPO** (`dpo_step`): preference pairs of rollouts of the same prompt, loss
  ``-log sigmoid(beta * ((log pi - log ref)(chosen) - (log pi - log ref)(rejected)))``
  with beta 0.1 as in the paper. Without human raters the pairs come from the reference
  policy's own rollouts ranked by the reward models and vetoed by rule checks
  (`rule_checks`: no pop beyond the ground truth's peak acceleration, calm when the
  prompt is silence); ``--pairs`` trains on pairs a person labelled instead
  (`PAIRS_FORMAT`, documented in docs/generator.md).

Log-probabilities are teacher-forced (`MotionLM.forward` on the rollout's codes), which
equals what streaming sampled from (tested). The written directory is a complete weights
directory (the LM plus the init's tokenizers), so ``echoagent simulate --weights W`` and
``python -m echoagent.eval.generator --weights W`` run it.
"""

from echoagent.training.align.config import PAIRS_FORMAT, STAGE, AlignConfig
from echoagent.training.align.dpo import (
    Pairs,
    build_pairs,
    dpo_loss,
    pair_logprobs,
    pairs_from_preferences,
)
from echoagent.training.align.grpo import group_advantages, grpo_step
from echoagent.training.align.report import heldout_rewards, main, rewards_markdown
from echoagent.training.align.rollouts import (
    Exemplars,
    Prompts,
    PromptSampler,
    _RowSampler,
    rollout,
    rollout_clips,
    rollout_positions,
    sequence_logprobs,
)
from echoagent.training.align.scoring import (
    RewardFn,
    RewardModels,
    adherence,
    mean_speed,
    peak_acceleration,
    rule_checks,
    score_rollouts,
    total_reward,
)
from echoagent.training.align.stage import prompt_mels, train_align

__all__ = [
    "PAIRS_FORMAT", "STAGE", "AlignConfig", "Exemplars", "Pairs", "PromptSampler", "Prompts",
    "RewardFn", "RewardModels", "adherence", "build_pairs", "dpo_loss", "group_advantages",
    "grpo_step", "heldout_rewards", "main", "mean_speed", "pair_logprobs",
    "pairs_from_preferences", "peak_acceleration", "prompt_mels", "rewards_markdown",
    "rollout", "rollout_clips", "rollout_positions", "rule_checks", "score_rollouts",
    "sequence_logprobs", "total_reward", "train_align", "_RowSampler",
]
