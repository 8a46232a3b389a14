"""DPO: preference pairs (`PAIRS_FORMAT`), built from rewards and rule checks or from
the preference page, and the DPO loss."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.errors import ConfigurationError
from echoagent.training.align.config import F32, I64, PAIRS_FORMAT, AlignConfig
from echoagent.training.align.rollouts import (
    Exemplars,
    PromptSampler,
    _stack_exemplars,
    rollout,
    sequence_logprobs,
)
from echoagent.training.align.scoring import RewardFn, score_rollouts, total_reward

if TYPE_CHECKING:
    import torch

    from echoagent.generator.lm import MotionLM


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
