"""Rewards of a rollout and the rule checks that veto it (pops, restless silence, an
action not performed)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from echoagent.training.align.config import F32, I64, AlignConfig
from echoagent.training.align.rollouts import Exemplars, Prompts, rollout_clips, rollout_positions

if TYPE_CHECKING:

    from echoagent.motion.clip import MotionClip

RewardFn = Callable[[F32, F32], dict[str, F32]]  # (positions (N,60,22,3), mel) -> parts


class RewardModels:
    """The trained motion-quality and alignment rewards (`echoagent.training.rewards`)."""

    def __init__(self, directory: Path | str) -> None:
        from echoagent.training.rewards import load_reward_model

        self.quality = load_reward_model("reward_quality", directory)
        self.align = load_reward_model("reward_align", directory)

    def __call__(self, positions: F32, mel: F32) -> dict[str, F32]:
        import torch

        from echoagent.training.rewards import WINDOW

        w = torch.from_numpy(np.ascontiguousarray(positions[:, -WINDOW:]))
        with torch.no_grad():
            return {"quality": self.quality(w).numpy(),
                    "align": self.align(w, torch.from_numpy(mel)).numpy()}


def total_reward(parts: dict[str, F32], cfg: AlignConfig) -> F32:
    out = np.zeros_like(next(iter(parts.values())))
    for name, weight in (("quality", cfg.quality_weight), ("align", cfg.align_weight),
                         ("rules", cfg.rules_weight)):
        if name in parts:
            out = out + weight * parts[name]
    return out.astype(np.float32)


def peak_acceleration(positions: F32) -> F32:
    """Per row, the largest joint acceleration (m/s^2) over the frames."""
    from echoagent.constants import FPS

    acc = np.diff(positions, n=2, axis=1) * FPS * FPS
    peak: F32 = np.linalg.norm(acc, axis=-1).max(axis=(1, 2)).astype(np.float32)
    return peak


def mean_speed(positions: F32) -> F32:
    from echoagent.constants import FPS

    speed: F32 = (np.linalg.norm(np.diff(positions, axis=1), axis=-1).mean(axis=(1, 2))
                  * FPS).astype(np.float32)
    return speed


def adherence(clips: list[MotionClip], exemplars: Exemplars | None) -> npt.NDArray[np.bool_]:
    """Per row: the sent action's detector fires on the rollout (True where none was sent)."""
    from echoagent.eval.actions import detect_action

    out = np.ones(len(clips), bool)
    for i, clip in enumerate(clips):
        action = None if exemplars is None else exemplars.actions[i]
        if action is not None:
            out[i] = detect_action(action, clip)
    return out


def rule_checks(positions: F32, truth: F32, kinds: list[str],
                adheres: npt.NDArray[np.bool_] | None = None) -> npt.NDArray[np.bool_]:
    """Rows that pass every rule: no pop beyond 1.25x the ground truth's peak acceleration
    on the same prompt; when the prompt is silence (idle), no faster than 1.5x the ground
    truth's own calm; when it sent an action, the action's detector fires (``adheres``)."""
    smooth = peak_acceleration(positions) <= 1.25 * peak_acceleration(truth) + 1.0
    speed, truth_speed = mean_speed(positions), mean_speed(truth)
    idle = np.array([k == "idle" for k in kinds])
    calm = ~idle | (speed <= 1.5 * truth_speed + 0.01)
    ok: npt.NDArray[np.bool_] = smooth & calm
    if adheres is not None:
        ok = ok & adheres
    return ok


def score_rollouts(motion_tok: Any, prompts: Prompts, group: int, codes: I64, start: int,
                   reward: RewardFn) -> tuple[F32, dict[str, F32], npt.NDArray[np.bool_]]:
    """Rollouts (``group`` per prompt, in order) as positions, their reward parts and
    whether each passes the rule checks."""
    from echoagent.training.rewards import body_positions

    rows = prompts.repeat(group)
    clips = rollout_clips(motion_tok, codes, start)
    pos = np.stack([body_positions(c) for c in clips])
    truth = np.repeat(rollout_positions(motion_tok, np.concatenate(
        [prompts.context, prompts.truth], 1), start), group, axis=0)
    ok = rule_checks(pos, truth, rows.kinds, adherence(clips, rows.exemplars))
    return pos, dict(reward(pos, rows.mel)), ok
