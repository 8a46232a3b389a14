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

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
import numpy.typing as npt

from echoagent.errors import ConfigurationError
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
    from echoagent.motion.clip import MotionClip
    from echoagent.training.generator import TokenClip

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


# --- prompts ----------------------------------------------------------------------------


@dataclass
class Exemplars:
    """Per row: an action's exemplar (first-layer codes, padded) or none (length 0)."""

    codes: I64  # (N, E, P)
    lengths: I64  # (N,)
    actions: list[str | None]

    @classmethod
    def none(cls, n: int, parts: int) -> Exemplars:
        return cls(np.zeros((n, 1, parts), np.int64), np.zeros(n, np.int64), [None] * n)

    def repeat(self, n: int) -> Exemplars:
        return Exemplars(np.repeat(self.codes, n, 0), np.repeat(self.lengths, n, 0),
                         [a for a in self.actions for _ in range(n)])

    def take(self, idx: I64) -> Exemplars:
        return Exemplars(self.codes[idx], self.lengths[idx], [self.actions[i] for i in idx])


@dataclass
class Prompts:
    """N prompts: audio codes of context + rollout, the context's motion codes, the
    rollout's reward audio (log-mel at 30 fps), the clip kinds and the exemplars sent."""

    audio: I64  # (N, C + L, 10, 2)
    context: I64  # (N, C, Q, P)
    mel: F32  # (N, 60, 32): the last 2 s of the rollout's frames
    kinds: list[str]
    truth: I64  # (N, L, Q, P) the ground truth's codes for the rollout span (rule checks)
    exemplars: Exemplars | None = None  # None: no row sends an action

    def repeat(self, n: int) -> Prompts:
        """Every prompt ``n`` times in a row (a group's rows)."""
        return Prompts(np.repeat(self.audio, n, 0), np.repeat(self.context, n, 0),
                       np.repeat(self.mel, n, 0), [k for k in self.kinds for _ in range(n)],
                       np.repeat(self.truth, n, 0),
                       None if self.exemplars is None else self.exemplars.repeat(n))


class PromptSampler:
    """Random windows of tokenized clips whose raw-audio log-mel frames are known."""

    def __init__(self, clips: list[TokenClip], mels: dict[str, F32], cfg: AlignConfig) -> None:
        from echoagent.constants import FRAMES_PER_LATENT

        self.cfg = cfg
        self.span = cfg.context_latents + cfg.rollout_latents
        self.frames_per_latent = FRAMES_PER_LATENT
        self.clips = [c for c in clips if c.kind not in cfg.exclude_kinds
                      and len(c.motion) >= self.span and c.name in mels
                      and len(mels[c.name]) >= self.span * FRAMES_PER_LATENT]
        if not self.clips:
            raise ConfigurationError(
                f"no clip of at least {self.span} latents to prompt with (kinds "
                f"{sorted({c.kind for c in clips})}, excluded {list(cfg.exclude_kinds)})")
        self.mels = mels
        lengths = np.array([len(c.motion) for c in self.clips], dtype=np.float64)
        self.probs = lengths / lengths.sum()
        # Every performance whose onset leaves room for the context before it and the
        # rollout after it: (clip, window start, action) over all clips, action clips too.
        self.performances: dict[str, list[tuple[TokenClip, int, int, int]]] = {}
        for c in clips:
            if c.name not in mels or len(mels[c.name]) < len(c.motion) * FRAMES_PER_LATENT:
                continue
            for name, a0, a1 in c.actions:
                self.performances.setdefault(name, []).append((c, a0, a1, a0 - cfg.context_latents))
        self.action_starts = {name: [p for p in perf if p[3] >= 0 and p[3] + self.span <= len(p[0].motion)]
                              for name, perf in self.performances.items()}
        from echoagent.eval.actions import ACTION_DETECTORS

        # Only actions the rule checks can judge (a detector of `echoagent.eval.actions`).
        self.action_starts = {k: v for k, v in self.action_starts.items()
                              if v and k in ACTION_DETECTORS}

    def _exemplar(self, rng: np.random.Generator, name: str, clip: TokenClip) -> I64:
        """First-layer codes of another performance of ``name`` (the same one if alone)."""
        perf = self.performances[name]
        others = [p for p in perf if p[0].name != clip.name] or perf
        c, a0, a1, _ = others[int(rng.integers(0, len(others)))]
        return np.asarray(c.motion[a0:a1, 0], dtype=np.int64)

    def sample(self, rng: np.random.Generator, n: int) -> Prompts:
        from echoagent.training.rewards import WINDOW

        c_lat, f = self.cfg.context_latents, self.frames_per_latent
        audio, context, mel, truth, kinds = [], [], [], [], []
        n_act = int(round(n * self.cfg.action_share)) if self.action_starts else 0
        sent: list[tuple[str | None, I64 | None]] = []
        names = sorted(self.action_starts)
        for i in range(n):
            if i < n_act:
                name = names[int(rng.integers(0, len(names)))]
                starts = self.action_starts[name]
                clip, _, _, s = starts[int(rng.integers(0, len(starts)))]
                sent.append((name, self._exemplar(rng, name, clip)))
            else:
                clip = self.clips[int(rng.choice(len(self.clips), p=self.probs))]
                s = int(rng.integers(0, len(clip.motion) - self.span + 1))
                sent.append((None, None))
            audio.append(clip.audio[s : s + self.span])
            context.append(clip.motion[s : s + c_lat])
            truth.append(clip.motion[s + c_lat : s + self.span])
            end = (s + self.span) * f
            mel.append(self.mels[clip.name][end - WINDOW : end])
            kinds.append(clip.kind)
        return Prompts(np.stack(audio).astype(np.int64), np.stack(context).astype(np.int64),
                       np.stack(mel).astype(np.float32), kinds,
                       np.stack(truth).astype(np.int64), _stack_exemplars(sent, context[0].shape[-1]))


def _stack_exemplars(sent: list[tuple[str | None, I64 | None]], parts: int) -> Exemplars | None:
    if all(a is None for a, _ in sent):
        return None
    width = max(1, max(len(c) for _, c in sent if c is not None))
    codes = np.zeros((len(sent), width, parts), np.int64)
    lengths = np.zeros(len(sent), np.int64)
    for i, (_, c) in enumerate(sent):
        if c is not None:
            codes[i, : len(c)] = c
            lengths[i] = len(c)
    return Exemplars(codes, lengths, [a for a, _ in sent])


# --- rollouts ---------------------------------------------------------------------------


class _Forced:
    """A `decode_latent` sampler that returns given codes (B, Q, P) in the order the LM
    asks for them (one RVQ layer per call, or one stream per call when flattened)."""

    def __init__(self, codes: torch.Tensor) -> None:
        self.flat = codes.reshape(codes.shape[0], -1)
        self.at = 0

    def __call__(self, logits: torch.Tensor) -> torch.Tensor:
        n = logits.shape[1]
        out = self.flat[:, self.at : self.at + n]
        self.at += n
        return out


class _RowSampler:
    """Temperature sampling of every row from one seeded generator (rollouts only need
    to be reproducible as a batch, not per row like a session)."""

    def __init__(self, generator: torch.Generator, temperature: float) -> None:
        self.generator = generator
        self.temperature = temperature

    def __call__(self, logits: torch.Tensor) -> torch.Tensor:
        import torch

        probs = torch.softmax(logits.float() / self.temperature, dim=-1)
        flat = probs.reshape(-1, probs.shape[-1])
        return torch.multinomial(flat, 1, generator=self.generator).view(probs.shape[:-1])


def rollout(lm: MotionLM, prompts: Prompts, temperature: float, seed: int) -> I64:
    """Stream every prompt's context (forced) and then sample its rollout: motion codes
    (N, C + L, Q, P) of context and rollout, one row per prompt."""
    import torch

    n, span = prompts.audio.shape[:2]
    c_lat = prompts.context.shape[1]
    lay = lm.cfg.layout
    gen = torch.Generator().manual_seed(int(seed))
    sampler = _RowSampler(gen, temperature)
    cache = lm.new_cache(n, max_rollback_steps=0)
    ex = prompts.exemplars
    for r in range(n) if ex is not None else ():
        if ex is not None and ex.lengths[r] > 0:  # sent before the window: every latent sees it
            lm.set_prefix(cache, r, lm.prefix_kv(ex.codes[r, : ex.lengths[r]]))
    out = np.zeros((n, span, lay.motion_layers, lay.motion_parts), np.int64)
    out[:, :c_lat] = prompts.context
    pending = None
    was_training = lm.training
    lm.eval()
    with torch.no_grad():
        for t in range(span):
            ids = torch.from_numpy(lm.pattern.audio_block(prompts.audio[:, t]))
            sample: Callable[[torch.Tensor], torch.Tensor] = (
                _Forced(torch.from_numpy(prompts.context[:, t])) if t < c_lat else sampler)
            codes, pending = lm.decode_latent(cache, pending, ids, sample, fused=True)
            out[:, t] = codes.numpy()
    lm.train(was_training)
    return out


def sequence_logprobs(lm: MotionLM, audio: I64, motion: I64, start: int, temperature: float,
                      exemplars: Exemplars | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Teacher-forced log-probabilities at ``temperature`` of the codes from latent
    ``start`` on: (token log-probs (N, T - start, Q, P), log-softmax (..., K))."""
    import torch

    ids = torch.from_numpy(lm.pattern.build(audio, motion))
    targets = torch.from_numpy(motion)
    prefix_ids = prefix_mask = None
    if exemplars is not None and exemplars.lengths.max() > 0:
        width = int(exemplars.lengths.max())
        pp = lm.pattern.prefix_positions_per_latent
        prefix_ids = torch.from_numpy(lm.pattern.prefix(exemplars.codes[:, :width]))
        prefix_mask = torch.from_numpy(np.arange(width * pp)[None] < (exemplars.lengths * pp)[:, None])
    logits = lm(ids, targets, prefix_ids, prefix_mask)[:, start:] / temperature
    logp = torch.log_softmax(logits.float(), dim=-1)
    token = logp.gather(-1, targets[:, start:, ..., None])[..., 0]
    return token, logp


def rollout_clips(motion_tok: Any, codes: I64, start: int) -> list[MotionClip]:
    """Each row's motion from latent ``start`` on, decoded through the motion tokenizer
    with the earlier latents as history."""
    import torch

    from echoagent.motion.clip import MotionClip
    from echoagent.motion.features import features_to_clip

    with torch.no_grad():
        feats = motion_tok.decode(torch.from_numpy(codes.transpose(0, 1, 3, 2).copy())).numpy()
    skip = start * motion_tok.config.downsample
    clips = [features_to_clip(f) for f in feats]
    return [MotionClip(c.root_pos[skip:], c.rotations[skip:], c.fps) for c in clips]


def rollout_positions(motion_tok: Any, codes: I64, start: int) -> F32:
    """Body-joint positions (N, frames, 22, 3) of `rollout_clips`."""
    from echoagent.training.rewards import body_positions

    return np.stack([body_positions(c) for c in rollout_clips(motion_tok, codes, start)])


# --- rewards and rule checks ------------------------------------------------------------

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


# --- GRPO -------------------------------------------------------------------------------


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


# --- DPO --------------------------------------------------------------------------------


@dataclass
class Pairs:
    """Preference pairs (`PAIRS_FORMAT`): the same audio and context, two continuations."""

    audio: I64  # (N, C + L, 10, 2) audio codes of the prompt
    chosen: I64  # (N, C + L, Q, P) motion codes, the first C latents the shared context
    rejected: I64  # (N, C + L, Q, P)
    context: int  # C: latents before the scored continuation
    source: list[str]  # who preferred: "rewards+rules" or a rater's id
    margin: F32  # (N,) the chosen's score minus the rejected's (0 when unknown)
    exemplars: Exemplars | None = None  # the action both were sent, per pair (or none)

    def __len__(self) -> int:
        return len(self.audio)

    def save(self, path: Path | str) -> Path:
        import json

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.stem + ".tmp.npz")
        extra: dict[str, Any] = {}
        if self.exemplars is not None:
            extra = {"exemplar": self.exemplars.codes.astype(np.int16),
                     "exemplar_len": self.exemplars.lengths,
                     "action": np.array(json.dumps(self.exemplars.actions))}
        np.savez_compressed(tmp, format=np.array(PAIRS_FORMAT), audio=self.audio.astype(np.int16),
                            chosen=self.chosen.astype(np.int16),
                            rejected=self.rejected.astype(np.int16),
                            context=np.array(self.context), margin=self.margin,
                            source=np.array(json.dumps(self.source)), **extra)
        tmp.replace(path)
        return path

    @classmethod
    def load(cls, path: Path | str) -> Pairs:
        import json

        with np.load(Path(path)) as z:
            fmt = str(z["format"]) if "format" in z else "?"
            if fmt != PAIRS_FORMAT:
                raise ConfigurationError(f"{path}: not a {PAIRS_FORMAT} file (format {fmt!r})")
            ex = None
            if "exemplar" in z:
                ex = Exemplars(z["exemplar"].astype(np.int64), z["exemplar_len"].astype(np.int64),
                               list(json.loads(str(z["action"]))))
            pairs = cls(z["audio"].astype(np.int64), z["chosen"].astype(np.int64),
                        z["rejected"].astype(np.int64), int(z["context"]),
                        list(json.loads(str(z["source"]))), z["margin"].astype(np.float32), ex)
        pairs.validate()
        return pairs

    def validate(self, layout: Any | None = None) -> None:
        n = len(self.audio)
        if not (self.chosen.shape == self.rejected.shape and len(self.chosen) == n
                and self.chosen.shape[1] == self.audio.shape[1] and len(self.source) == n):
            raise ConfigurationError(
                f"pairs disagree in shape: audio {self.audio.shape}, chosen "
                f"{self.chosen.shape}, rejected {self.rejected.shape}, {len(self.source)} sources")
        if self.exemplars is not None and len(self.exemplars.lengths) != n:
            raise ConfigurationError(f"pairs hold {len(self.exemplars.lengths)} exemplars for {n} pairs")
        if not 0 <= self.context < self.chosen.shape[1]:
            raise ConfigurationError(f"pairs' context {self.context} must lie in "
                                     f"[0, {self.chosen.shape[1]})")
        if layout is not None:
            want = (layout.motion_layers, layout.motion_parts)
            if self.chosen.shape[2:] != want:
                raise ConfigurationError(f"pairs hold motion codes {self.chosen.shape[2:]}, "
                                         f"the LM wants {want}")
            for name, arr, k in (("motion", self.chosen, layout.motion_codebook),
                                 ("motion", self.rejected, layout.motion_codebook),
                                 ("audio", self.audio, layout.audio_codebook)):
                if arr.size and (arr.min() < 0 or arr.max() >= k):
                    raise ConfigurationError(f"pairs' {name} codes must lie in [0, {k})")


def build_pairs(reference: MotionLM, motion_tok: Any, sampler: PromptSampler, reward: RewardFn,
                cfg: AlignConfig, rng: np.random.Generator,
                progress: Callable[[str], None] | None = None) -> tuple[Pairs, dict[str, float]]:
    """Pairs from the reference policy: ``dpo_group`` rollouts per prompt ranked by the
    rewards; chosen = the best that passes `rule_checks`, rejected = the worst (a prompt
    with no passing rollout or too small a gap gives no pair)."""
    c_lat = cfg.context_latents
    keep: dict[str, list[Any]] = {"audio": [], "chosen": [], "rejected": [], "margin": [],
                                  "exemplar": []}
    stats = {"prompts": 0.0, "rule_failures": 0.0, "no_pair": 0.0}
    per_batch = 8
    for b in range(0, cfg.dpo_prompts, per_batch):
        prompts = sampler.sample(rng, min(per_batch, cfg.dpo_prompts - b))
        rows = prompts.repeat(cfg.dpo_group)
        codes = rollout(reference, rows, cfg.temperature, int(rng.integers(2**31)))
        _, parts, passed = score_rollouts(motion_tok, prompts, cfg.dpo_group, codes, c_lat, reward)
        score = total_reward(parts, cfg).reshape(-1, cfg.dpo_group)
        ok = passed.reshape(-1, cfg.dpo_group)
        stats["prompts"] += len(prompts.kinds)
        stats["rule_failures"] += float((~ok).sum())
        for i in range(len(prompts.kinds)):
            if not ok[i].any():
                stats["no_pair"] += 1
                continue
            best = int(np.flatnonzero(ok[i])[np.argmax(score[i][ok[i]])])
            # The worst: a rule failure if there is one (lowest score among them), else
            # the lowest score overall.
            pool = np.flatnonzero(~ok[i]) if (~ok[i]).any() else np.arange(cfg.dpo_group)
            worst = int(pool[np.argmin(score[i][pool])])
            margin = float(score[i, best] - score[i, worst])
            if best == worst or (ok[i, worst] and margin < cfg.min_margin):
                stats["no_pair"] += 1
                continue
            g = i * cfg.dpo_group
            keep["audio"].append(rows.audio[g])
            keep["chosen"].append(codes[g + best])
            keep["rejected"].append(codes[g + worst])
            keep["margin"].append(margin)
            ex = prompts.exemplars
            keep["exemplar"].append((None, None) if ex is None or ex.actions[i] is None else
                                    (ex.actions[i], ex.codes[i, : ex.lengths[i]]))
        if progress is not None:
            progress(f"align: pairs from {int(stats['prompts'])}/{cfg.dpo_prompts} prompts, "
                     f"{len(keep['margin'])} kept")
    if not keep["margin"]:
        raise ConfigurationError("no preference pair: every prompt's rollouts failed the "
                                 "rule checks or scored alike")
    pairs = Pairs(np.stack(keep["audio"]), np.stack(keep["chosen"]), np.stack(keep["rejected"]),
                  c_lat, ["rewards+rules"] * len(keep["margin"]),
                  np.array(keep["margin"], np.float32),
                  _stack_exemplars(keep["exemplar"], keep["chosen"][0].shape[-1]))
    stats["pairs"] = float(len(pairs))
    return pairs, stats


def pairs_from_preferences(preferences: list[Path], recordings: Path | str,
                           tokenizers: Path | str | None = None, window: int = 20) -> Pairs:
    """Human labels from the preference page (`echoagent eval compare`, one
    ``echoagent.preference/1`` file per judgement) as DPO pairs: both recordings (found by
    folder name under ``recordings``, checked against the file's sha256) are tokenized,
    cut into the same ``window``-latent stretches of their shared audio, and each stretch is
    a pair, the preferred recording chosen. Ties carry no preference and are skipped."""
    import hashlib

    from echoagent.eval.compare import read_preference
    from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer
    from echoagent.training.data import load_paired_files
    from echoagent.training.generator import tokenize_clips

    audio_tok, motion_tok = load_audio_tokenizer(tokenizers), load_motion_tokenizer(tokenizers)
    keep: dict[str, list[Any]] = {"audio": [], "chosen": [], "rejected": [], "source": [],
                                  "margin": []}
    for path in preferences:
        pref = read_preference(path)
        if pref.preferred is None:
            continue
        clips = []
        for side in (pref.a, pref.b):
            folder = Path(recordings) / str(side.get("name", ""))
            bvh = folder / "motion.bvh"
            if not bvh.exists():
                raise ConfigurationError(f"{path}: recording {folder} has no motion.bvh")
            if hashlib.sha256(bvh.read_bytes()).hexdigest() != side["motion_sha256"]:
                raise ConfigurationError(f"{path}: {bvh} is not the motion that was judged "
                                         "(its sha256 differs)")
            clips.append(load_paired_files(bvh, folder / "audio.wav", folder.name))
        a, b = tokenize_clips(clips, audio_tok, motion_tok)
        chosen, rejected = (a, b) if pref.preferred == "a" else (b, a)
        n = min(len(a.motion), len(b.motion))
        for s in range(0, n - window + 1, window):
            keep["audio"].append(chosen.audio[s : s + window])
            keep["chosen"].append(chosen.motion[s : s + window])
            keep["rejected"].append(rejected.motion[s : s + window])
            keep["source"].append(pref.rater or "human")
            keep["margin"].append(abs(pref.score) / 2.0)
    if not keep["source"]:
        raise ConfigurationError("no preference among the files (all ties, or recordings "
                                 f"shorter than {window} latents)")
    return Pairs(np.stack(keep["audio"]).astype(np.int64), np.stack(keep["chosen"]).astype(np.int64),
                 np.stack(keep["rejected"]).astype(np.int64), 0, keep["source"],
                 np.array(keep["margin"], np.float32))


def pair_logprobs(lm: MotionLM, pairs: Pairs, idx: I64, temperature: float) -> torch.Tensor:
    """Summed log-probability (2, n) of the chosen and rejected continuations."""

    audio = np.concatenate([pairs.audio[idx]] * 2)
    motion = np.concatenate([pairs.chosen[idx], pairs.rejected[idx]])
    ex = None
    if pairs.exemplars is not None:
        both = np.concatenate([idx, idx])
        ex = pairs.exemplars.take(both)
    token, _ = sequence_logprobs(lm, audio, motion, pairs.context, temperature, ex)
    out: torch.Tensor = token.sum(dim=(1, 2, 3)).view(2, len(idx))
    return out


def dpo_loss(policy: torch.Tensor, reference: torch.Tensor, beta: float
             ) -> tuple[torch.Tensor, dict[str, float]]:
    """DPO on summed log-probs (2, n) [chosen, rejected] of policy and reference."""
    import torch

    logits = beta * ((policy[0] - reference[0]) - (policy[1] - reference[1]))
    loss = -torch.nn.functional.logsigmoid(logits).mean()
    return loss, {"accuracy": float((logits > 0).float().mean()),
                  "margin": float(logits.detach().mean() / beta)}


# --- the stage --------------------------------------------------------------------------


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


# --- the report (docs/results.md) -------------------------------------------------------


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


if __name__ == "__main__":
    raise SystemExit(main())
