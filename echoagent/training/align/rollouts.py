"""Prompts (audio codes, ground-truth context, an optional action) and rollouts streamed
through the engine's own decoding, with their teacher-forced log-probabilities."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.errors import ConfigurationError
from echoagent.training.align.config import F32, I64, AlignConfig

if TYPE_CHECKING:
    import torch

    from echoagent.generator.lm import MotionLM
    from echoagent.motion.clip import MotionClip
    from echoagent.training.generator import TokenClip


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
        from echoagent.eval.actions import ACTION_DETECTORS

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
        # Every performance of every action, over all clips (action clips too): (clip,
        # onset, end, the window start that puts the onset right after the context).
        self.performances: dict[str, list[tuple[TokenClip, int, int, int]]] = {}
        for c in clips:
            if c.name not in mels or len(mels[c.name]) < len(c.motion) * FRAMES_PER_LATENT:
                continue
            for name, a0, a1 in c.actions:
                self.performances.setdefault(name, []).append((c, a0, a1, a0 - cfg.context_latents))
        # Those whose window fits in its clip, of actions the rule checks can judge (a
        # detector of `echoagent.eval.actions`).
        fits = {name: [p for p in perf if p[3] >= 0 and p[3] + self.span <= len(p[0].motion)]
                for name, perf in self.performances.items() if name in ACTION_DETECTORS}
        self.action_starts = {name: perf for name, perf in fits.items() if perf}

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
