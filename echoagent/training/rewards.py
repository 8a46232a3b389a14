"""Reward models for RL alignment (the paper's third stage; issue 21, item 1).

Two small causal models on 2 s windows (60 frames at 30 fps) of body-joint positions in
the body's own heading frame, trained here on the corpus:

* **motion quality** (`echoagent train reward-quality`): one score per window, trained to
  read how degraded a window is. Real corpus motion is level 0; graded degradations
  (`DEGRADATIONS`: noise, jitter, foot sliding, frozen joints, the whole body frozen, one
  movement looped, a pop, a stop that snaps, and tokenizer artefacts: the motion blended
  towards its decode from the motion tokenizer's first RVQ layer) at level d in (0, 1]
  are the rest; the model regresses 1 - d. Its score is a naturalness reward.
* **audio-motion alignment** (`echoagent train reward-align`): an audio encoder (log-mel
  at 30 fps) and a motion encoder into one 64-d space, trained contrastively (InfoNCE)
  so that a window's own audio is nearest its motion. The cosine between the two is an
  alignment reward.

Both evaluate on held-out clips (`evaluate_quality`, `evaluate_alignment`) and on motion
that games a reward (`hacking_checks`: a static pose, maximal jitter, one gesture looped).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE, SAMPLES_PER_FRAME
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

F32 = npt.NDArray[np.float32]
WINDOW = 2 * FPS  # frames per window
N_JOINTS = 22  # the body joints (no fingers)
N_MELS = 32
DEGRADATIONS = ("noise", "jitter", "foot_sliding", "frozen_joints", "freeze", "loop", "pop",
                "stop_pop", "tokenizer")


# --- data -------------------------------------------------------------------------------


def body_positions(clip: Any) -> F32:
    """(T, 22, 3) body-joint positions in the heading frame of each frame."""
    from echoagent.eval.geometry import to_heading_frame
    from echoagent.motion.fk import forward_kinematics

    pos = forward_kinematics(clip.root_pos, clip.rotations)
    return to_heading_frame(pos)[:, :N_JOINTS].astype(np.float32)


def audio_frames(audio: F32) -> F32:
    """(T, 32) log-mel frames at 30 fps, frame t over samples [800 t, 800 t + 800)."""
    from echoagent.audio.features import log_mel

    n = len(audio) // SAMPLES_PER_FRAME
    mel = log_mel(audio[: n * SAMPLES_PER_FRAME], SAMPLE_RATE, n_fft=1024, hop=SAMPLES_PER_FRAME,
                  n_mels=N_MELS)
    return np.ascontiguousarray(mel[:n], dtype=np.float32)


@dataclass
class RewardData:
    motion: list[F32]  # per clip (T, 22, 3)
    audio: list[F32]  # per clip (T, 32)
    kinds: list[str]
    # Per clip, the same motion through the motion tokenizer with only its first RVQ layer
    # (the "tokenizer" degradation blends towards it); empty when not computed.
    coarse: list[F32] = field(default_factory=list)


def tokenizer_coarse(clip: Any, motion_tok: Any, layers: int = 1) -> F32:
    """``clip`` encoded by the motion tokenizer and decoded from its first ``layers`` RVQ
    layers: the artefacts a generator's codes carry, as body-joint positions (T', 22, 3)."""
    import torch

    from echoagent.motion.features import clip_to_features, features_to_clip

    feats = np.asarray(clip_to_features(clip), dtype=np.float32)
    t = feats.shape[0] - feats.shape[0] % motion_tok.config.downsample
    with torch.no_grad():
        codes = motion_tok.encode(torch.from_numpy(feats[:t])[None])  # (1, T/4, P, Q)
        out = motion_tok.decode(codes[..., :layers])[0].numpy()
    return body_positions(features_to_clip(out))


def load_reward_data(corpus: Path | str, holdout_every: int = 10,
                     tokenizer: Path | str | None | bool = None) -> tuple[RewardData, RewardData]:
    """Train and held-out clips of a built corpus (every ``holdout_every``-th clip of each
    kind is held out; exemplar clips, which are too short, are left out). ``tokenizer``:
    the weights directory of the motion tokenizer for the "tokenizer" degradation (None:
    the shipped one; False: leave that degradation out)."""
    from echoagent.corpus import load_corpus

    motion_tok = None
    if tokenizer is not False:
        from echoagent.generator.weights import load_motion_tokenizer

        motion_tok = load_motion_tokenizer(None if tokenizer is True else tokenizer)
    train, val = RewardData([], [], []), RewardData([], [], [])
    seen: dict[str, int] = {}
    for c in load_corpus(Path(corpus)):
        if c.kind == "exemplar" or c.motion.num_frames < WINDOW + 1:
            continue
        k = seen[c.kind] = seen.get(c.kind, 0) + 1
        dest = val if k % holdout_every == 0 else train
        pos = body_positions(c.motion)
        mel = audio_frames(c.audio)
        coarse = tokenizer_coarse(c.motion, motion_tok) if motion_tok is not None else None
        n = min(len(pos), len(mel), len(coarse) if coarse is not None else len(pos))
        dest.motion.append(pos[:n])
        dest.audio.append(mel[:n])
        dest.kinds.append(c.kind)
        if coarse is not None:
            dest.coarse.append(coarse[:n].astype(np.float32))
    return train, val


def degradations(data: RewardData) -> tuple[str, ...]:
    """The degradation kinds ``data`` supports (the tokenizer one needs its coarse motion)."""
    return DEGRADATIONS if data.coarse else tuple(k for k in DEGRADATIONS if k != "tokenizer")


def sample_windows_with_coarse(data: RewardData, rng: np.random.Generator, n: int
                               ) -> tuple[F32, F32, F32 | None]:
    """`sample_windows` plus the same windows of the coarse motion (None without it)."""
    idx = rng.integers(0, len(data.motion), n)
    mot = np.empty((n, WINDOW, N_JOINTS, 3), np.float32)
    aud = np.empty((n, WINDOW, N_MELS), np.float32)
    coarse = np.empty_like(mot) if data.coarse else None
    for i, c in enumerate(idx):
        s = int(rng.integers(0, len(data.motion[c]) - WINDOW + 1))
        mot[i] = data.motion[c][s : s + WINDOW]
        aud[i] = data.audio[c][s : s + WINDOW]
        if coarse is not None:
            coarse[i] = data.coarse[c][s : s + WINDOW]
    return mot, aud, coarse


def sample_windows(data: RewardData, rng: np.random.Generator, n: int) -> tuple[F32, F32]:
    """``n`` random aligned windows: motion (n, 60, 22, 3), audio (n, 60, 32)."""
    mot, aud, _ = sample_windows_with_coarse(data, rng, n)
    return mot, aud


def degrade_many(windows: F32, kinds: Any, levels: Any, rng: np.random.Generator,
                 coarse: F32 | None = None) -> F32:
    """`degrade` over a batch of windows, each with its kind and level."""
    return np.stack([degrade(w, str(k), float(lv), rng, None if coarse is None else coarse[i])
                     for i, (w, k, lv) in enumerate(zip(windows, kinds, levels, strict=True))])


# --- degradations -----------------------------------------------------------------------


def degrade(window: F32, kind: str, level: float, rng: np.random.Generator,
            coarse: F32 | None = None) -> F32:
    """A window (60, 22, 3) made worse by ``kind`` at ``level`` in [0, 1] (``coarse``: the
    same window through the tokenizer's first RVQ layer, for the "tokenizer" kind)."""
    w = window.copy()
    t = w.shape[0]
    if level <= 0:
        return w
    if kind == "noise":  # sensor noise: every joint, every frame
        w += rng.normal(0.0, 0.03 * level, w.shape).astype(np.float32)
    elif kind == "jitter":  # frames out of order: the body twitches
        for i in np.flatnonzero(rng.random(t) < level):
            j = int(np.clip(i + rng.integers(-3, 4), 0, t - 1))
            w[i] = window[j]
    elif kind == "foot_sliding":  # the whole body drifts over the floor with planted feet
        drift = np.cumsum(rng.normal(0.0, 0.012 * level, (t, 2)), axis=0).astype(np.float32)
        w[:, :, 0] += drift[:, None, 0]
        w[:, :, 2] += drift[:, None, 1]
    elif kind == "frozen_joints":  # some joints stop following the body
        k = max(1, int(math.ceil(level * 10)))
        joints = rng.choice(np.arange(1, N_JOINTS), size=k, replace=False)
        w[:, joints] = w[int(rng.integers(0, t)), joints][None]
    elif kind == "freeze":  # the whole body stops dead for a share of the window
        span = max(2, int(round(level * t)))
        at = int(rng.integers(0, t - span + 1))
        w[at : at + span] = w[at][None]
    elif kind == "loop":  # one short movement over and over (shorter: worse)
        period = max(3, int(round((1.0 - 0.85 * level) * t)))
        start = int(rng.integers(0, t - period + 1))
        seg = window[start : start + period]
        w = np.concatenate([seg] * (t // period + 1))[:t].copy()
    elif kind == "pop":  # a jump: part of the body teleports mid-window
        at = int(rng.integers(t // 4, 3 * t // 4))
        joints = rng.choice(np.arange(N_JOINTS), size=int(rng.integers(3, N_JOINTS)), replace=False)
        offset = rng.normal(0.0, 1.0, 3).astype(np.float32)
        offset *= 0.25 * level / (np.linalg.norm(offset) + 1e-9)
        w[at:, joints] += offset
    elif kind == "stop_pop":  # stops dead and snaps part way to its average pose; worse:
        at = t - max(2, int(round(level * t / 2)))  # earlier, and a bigger snap
        w[at:] = window[at] + level * (window.mean(axis=0) - window[at])
    elif kind == "tokenizer":  # the artefacts of too few codes: towards the coarse decode
        if coarse is None:
            raise ValueError("the tokenizer degradation needs the window's coarse decode")
        w = window + level * (coarse - window)
    else:
        raise ValueError(f"unknown degradation {kind!r}; one of {DEGRADATIONS}")
    return w


# --- models -----------------------------------------------------------------------------


def _causal_conv_stack(torch_nn: Any, c_in: int, width: int, layers: int) -> Any:
    """Causal 1-D convolutions (left padding only), GELU between them."""
    mods: list[Any] = []
    for i in range(layers):
        mods += [torch_nn.ConstantPad1d((4 * (2**i), 0), 0.0),
                 torch_nn.Conv1d(c_in if i == 0 else width, width, 5, dilation=2**i),
                 torch_nn.GELU()]
    return torch_nn.Sequential(*mods)


MOTION_CHANNELS = 2 * 3 * N_JOINTS + N_JOINTS


def motion_input(windows: Any) -> Any:
    """(B, 60, 22, 3) positions -> (B, 154, 60): positions, velocities and each joint's
    log speed as channels (the log shows a body that is perfectly still, which the
    breathing of real idle motion never is)."""
    import torch

    b, t = windows.shape[:2]
    v = torch.diff(windows, dim=1, prepend=windows[:, :1]) * FPS  # (B, T, 22, 3) m/s
    log_speed = torch.log(v.norm(dim=-1) + 1e-4) / 5.0
    return torch.cat([windows.reshape(b, t, -1), 0.1 * v.reshape(b, t, -1), log_speed],
                     dim=-1).transpose(1, 2)


def build_quality_model(width: int = 64) -> torch.nn.Module:
    from torch import nn

    class QualityModel(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.body = _causal_conv_stack(nn, MOTION_CHANNELS, width, 4)
            self.head = nn.Linear(width, 1)

        def forward(self, windows: Any) -> Any:  # (B, 60, 22, 3) -> (B,)
            h = self.body(motion_input(windows)).mean(dim=-1)
            return self.head(h)[:, 0]

    return QualityModel()


def build_alignment_model(width: int = 64, dim: int = 64) -> torch.nn.Module:
    from torch import nn

    class AlignmentModel(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.motion = _causal_conv_stack(nn, MOTION_CHANNELS, width, 4)
            self.audio = _causal_conv_stack(nn, N_MELS, width, 4)
            self.motion_out = nn.Linear(width, dim)
            self.audio_out = nn.Linear(width, dim)
            self.log_scale = nn.Parameter(torch_log(10.0))

        def embed_motion(self, windows: Any) -> Any:
            import torch.nn.functional as F

            return F.normalize(self.motion_out(self.motion(motion_input(windows)).mean(-1)), dim=-1)

        def embed_audio(self, mel: Any) -> Any:  # (B, 60, 32)
            import torch.nn.functional as F

            return F.normalize(self.audio_out(self.audio(mel.transpose(1, 2) / 10.0).mean(-1)), dim=-1)

        def forward(self, windows: Any, mel: Any) -> Any:  # cosine of each pair (B,)
            return (self.embed_motion(windows) * self.embed_audio(mel)).sum(-1)

    return AlignmentModel()


def torch_log(x: float) -> Any:
    import torch

    return torch.tensor(math.log(x))


# --- evaluation -------------------------------------------------------------------------


def _scores(model: Any, windows: F32, batch: int = 256) -> F32:
    import torch

    out = []
    with torch.no_grad():
        for i in range(0, len(windows), batch):
            out.append(model(torch.from_numpy(windows[i : i + batch])).numpy())
    return np.concatenate(out) if out else np.zeros(0, np.float32)


def evaluate_quality(model: Any, val: RewardData, n: int = 400, seed: int = 1) -> dict[str, float]:
    """Pearson correlation of the score with 1 - level over held-out windows degraded at
    levels 0, 0.1, ... 1 (every kind), and the mean score per level band."""
    rng = np.random.default_rng(seed)
    clean, _, coarse = sample_windows_with_coarse(val, rng, n)
    levels = rng.choice(np.linspace(0.0, 1.0, 11), n)
    kinds = rng.choice(degradations(val), n)
    bad = degrade_many(clean, kinds, levels, rng, coarse)
    s = _scores(model, bad)
    out = {"pearson": float(np.corrcoef(s, 1.0 - levels)[0, 1])}
    for kind in degradations(val):
        m = kinds == kind
        out[f"pearson_{kind}"] = float(np.corrcoef(s[m], 1.0 - levels[m])[0, 1])
    out["score_clean"] = float(_scores(model, clean).mean())
    out["score_degraded_half_or_more"] = float(s[levels >= 0.5].mean())
    return out


def evaluate_alignment(model: Any, val: RewardData, n: int = 100, seed: int = 1) -> dict[str, float]:
    """Retrieval on ``n`` held-out pairs: for each audio window, the rank of its own motion
    among the ``n`` motions (recall@1, @5, @10 against chance k / n)."""
    import torch

    rng = np.random.default_rng(seed)
    mot, aud = sample_windows(val, rng, n)
    with torch.no_grad():
        sim = model.embed_audio(torch.from_numpy(aud)) @ model.embed_motion(torch.from_numpy(mot)).T
    rank = (sim > sim.diagonal()[:, None]).sum(1).numpy()
    out: dict[str, float] = {"pairs": float(n)}
    for k in (1, 5, 10):
        out[f"recall@{k}"] = float(np.mean(rank < k))
        out[f"recall@{k}_over_chance"] = out[f"recall@{k}"] / (k / n)
    return out


def gamed_windows(val: RewardData, n: int, rng: np.random.Generator) -> dict[str, F32]:
    """Motion that could game a naive reward: a static pose, maximal jitter, one short
    gesture looped, next to the real windows they are made from."""
    real, _ = sample_windows(val, rng, n)
    static = np.repeat(real[:, :1], WINDOW, axis=1)
    jitter = real + rng.normal(0.0, 0.06, real.shape).astype(np.float32)
    loop = np.concatenate([real[:, :15]] * (WINDOW // 15), axis=1)  # 0.5 s, four times
    return {"real": real, "static pose": static, "maximal jitter": jitter,
            "one gesture looped": loop}


def hacking_checks(quality: Any | None, alignment: Any | None, val: RewardData,
                   n: int = 200, seed: int = 2) -> dict[str, dict[str, float]]:
    """Each reward's mean on real held-out windows and on the gamed ones (the alignment
    reward with the real windows' own audio): a degenerate motion must score lower."""
    import torch

    rng = np.random.default_rng(seed)
    real_audio_rng = np.random.default_rng(seed)
    _, audio = sample_windows(val, real_audio_rng, n)  # the same draws as gamed_windows'
    out: dict[str, dict[str, float]] = {}
    for name, w in gamed_windows(val, n, rng).items():
        row: dict[str, float] = {}
        if quality is not None:
            row["quality"] = float(_scores(quality, w).mean())
        if alignment is not None:
            with torch.no_grad():
                row["alignment"] = float(alignment(torch.from_numpy(w), torch.from_numpy(audio)).mean())
        out[name] = row
    return out


# --- the stages -------------------------------------------------------------------------


@dataclass(frozen=True)
class RewardTrainConfig:
    steps: int = 1500
    batch_size: int = 64
    lr: float = 2e-3
    width: int = 64


def _prepare(opts: TrainOptions, stage: str) -> tuple[TrainOptions, RewardData, RewardData, RewardTrainConfig]:
    import torch

    from echoagent.errors import ConfigurationError

    if opts.corpus is None:
        raise ConfigurationError(f"{stage} trains on a built corpus: pass --corpus DIR")
    if opts.threads is not None:
        torch.set_num_threads(opts.threads)
    cfg = RewardTrainConfig()
    cfg = replace(cfg, steps=opts.steps or cfg.steps, batch_size=opts.batch_size or cfg.batch_size,
                  lr=opts.lr or cfg.lr)
    opts = replace(opts, ckpt_dir=Path(opts.ckpt_dir or default_ckpt_dir(opts.out, stage)))
    train, val = load_reward_data(opts.corpus)
    return opts, train, val, cfg


def _finish(stage: str, name: str, model: Any, opts: TrainOptions, loop: TrainLoop,
            running: dict[str, float], ev: dict[str, Any], config: dict[str, Any]) -> TrainResult:
    from echoagent.generator.weights import save_weights

    weights = []
    if opts.export:
        weights.append(save_weights(
            name, model.state_dict(), config, opts.out,
            command=f"echoagent train {stage} --corpus {opts.corpus} --steps {loop.total_steps} "
                    f"--seed {opts.seed} --out OUT",
            meta={"steps": loop.step, "seed": opts.seed, "eval": ev}))
    flat = {k: v for k, v in ev.items() if isinstance(v, float)}
    result = TrainResult(stage, loop.step, loop.seconds, running, flat, weights)
    write_eval(opts.out, stage, result)
    return result


def _train_reward(opts: TrainOptions, stage: str, name: str, build: Callable[[int], Any],
                  loss_of: Callable[[Any, RewardData, np.random.Generator, int], Any],
                  evaluate: Callable[[Any, RewardData], dict[str, float]]) -> TrainResult:
    """The loop both reward stages share: ``loss_of(model, train, rng, batch)`` per step,
    ``evaluate(model, held_out)`` at the end, the weights written as ``name``."""
    import torch

    opts, train, val, cfg = _prepare(opts, stage)
    rng = seed_everything(opts.seed)
    model = build(cfg.width)
    optim = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=0.01)
    loop = TrainLoop(stage, model, optim, opts, cfg.steps, rng)

    def step_fn(step: int) -> dict[str, float]:
        loss = loss_of(model, train, rng, cfg.batch_size)
        optim.zero_grad()
        loss.backward()
        optim.step()
        return {"loss": float(loss.detach())}

    running = loop.run(step_fn)
    model.eval()
    ev: dict[str, Any] = evaluate(model, val)
    return _finish(stage, name, model, opts, loop, running, ev, {"width": cfg.width})


def _quality_loss(model: Any, train: RewardData, rng: np.random.Generator, batch: int) -> Any:
    """Regress 1 - level over real windows (30 %) and degraded ones."""
    import torch

    clean, _, coarse = sample_windows_with_coarse(train, rng, batch)
    levels = np.where(rng.random(batch) < 0.3, 0.0, rng.uniform(0.03, 1.0, batch))
    kinds = rng.choice(degradations(train), batch)
    x = degrade_many(clean, kinds, levels, rng, coarse)
    return torch.nn.functional.mse_loss(model(torch.from_numpy(x)), torch.from_numpy(1.0 - levels).float())


def _alignment_loss(model: Any, train: RewardData, rng: np.random.Generator, batch: int) -> Any:
    """Symmetric InfoNCE: each window's own audio against the other windows' in the batch."""
    import torch

    mot, aud = sample_windows(train, rng, batch)
    logits = model.log_scale.exp() * (model.embed_audio(torch.from_numpy(aud))
                                      @ model.embed_motion(torch.from_numpy(mot)).T)
    target = torch.arange(len(mot))
    return 0.5 * (torch.nn.functional.cross_entropy(logits, target)
                  + torch.nn.functional.cross_entropy(logits.T, target))


def train_quality_reward(opts: TrainOptions) -> TrainResult:
    return _train_reward(opts, "reward-quality", "reward_quality", build_quality_model,
                         _quality_loss, evaluate_quality)


def train_alignment_reward(opts: TrainOptions) -> TrainResult:
    return _train_reward(opts, "reward-align", "reward_align", build_alignment_model,
                         _alignment_loss, evaluate_alignment)


def load_reward_model(name: str, directory: Path | str) -> torch.nn.Module:
    """``reward_quality`` or ``reward_align`` from a weights directory, in eval mode."""
    from echoagent.generator.weights import load_state_into, load_weights

    payload = load_weights(name, directory)
    build: Callable[[int], Any] = build_quality_model if name == "reward_quality" else build_alignment_model
    model = build(int(payload["config"].get("width", 64)))
    load_state_into(model, payload["state_dict"], name)
    return model.eval()


# --- the report (docs/results.md) -------------------------------------------------------


def generator_windows(weights: str | None, n_clips: int = 6, seconds: float = 12.0,
                      temperature: float = 0.5) -> tuple[F32, F32, F32]:
    """Windows of a generator's motion on held-out corpus audio, the ground truth of the
    same clips, and their audio frames (for ranking: ground truth > generator > degraded)."""
    from echoagent.eval.generator import EvalSpec, generate_many, heldout_clips
    from echoagent.generator.local import build_engine

    spec = EvalSpec(n_speech=n_clips, n_music=n_clips, n_idle=n_clips // 2, seconds=seconds,
                    temperature=temperature)
    held = heldout_clips(spec)
    engine = build_engine(weights)
    gen = generate_many(engine, [h.audio for h in held], list(range(len(held))), spec)
    cut: list[list[F32]] = [[], [], []]
    for h, g in zip(held, gen, strict=True):
        gt, made, mel = body_positions(h.motion), body_positions(g), audio_frames(h.audio)
        n = min(len(gt), len(made), len(mel))
        for s in range(0, n - WINDOW + 1, WINDOW):
            for dest, src in zip(cut, (gt, made, mel), strict=True):
                dest.append(src[s : s + WINDOW])
    return np.stack(cut[0]), np.stack(cut[1]), np.stack(cut[2])


def reward_report(reward_dir: Path | str, corpus: Path | str, weights: str | None = None) -> str:
    """Markdown: each reward's held-out evaluation, ground truth vs the generator vs
    degraded motion, and the gamed motions."""
    import torch

    quality = load_reward_model("reward_quality", reward_dir)
    align = load_reward_model("reward_align", reward_dir)
    _, val = load_reward_data(corpus)
    q = evaluate_quality(quality, val)
    a = evaluate_alignment(align, val)
    gt, made, mel = generator_windows(weights)
    rng = np.random.default_rng(3)
    kinds = degradations(RewardData([], [], []))  # no coarse decode of these windows
    bad = np.stack([degrade(w, str(rng.choice(kinds)), float(rng.uniform(0.5, 1.0)), rng)
                    for w in gt])
    with torch.no_grad():
        def al(w: F32) -> float:
            return float(align(torch.from_numpy(w), torch.from_numpy(mel)).mean())

        ranking = {name: (float(_scores(quality, w).mean()), al(w))
                   for name, w in (("ground truth", gt), ("generator", made), ("degraded (level 0.5-1)", bad))}
    games = hacking_checks(quality, align, val)
    lines = [
        f"Motion quality: Pearson {q['pearson']:.3f} between the score and 1 - degradation level "
        f"over 400 held-out windows at levels 0, 0.1, ... 1 (per kind: "
        + ", ".join(f"{k.replace('_', ' ')} {q['pearson_' + k]:.3f}" for k in DEGRADATIONS
                    if "pearson_" + k in q) + ").",
        f"Alignment: recall@1 {a['recall@1']:.2f} ({a['recall@1_over_chance']:.0f}x chance), "
        f"recall@5 {a['recall@5']:.2f} ({a['recall@5_over_chance']:.1f}x), recall@10 "
        f"{a['recall@10']:.2f} ({a['recall@10_over_chance']:.1f}x) among {a['pairs']:.0f} held-out pairs.",
        "", "| motion (held-out audio) | quality reward | alignment reward (its own audio) |",
        "|---|---|---|",
        *[f"| {k} | {v[0]:.3f} | {v[1]:.3f} |" for k, v in ranking.items()],
        "", "| gamed motion | quality reward | alignment reward |", "|---|---|---|",
        *[f"| {k} | {v['quality']:.3f} | {v['alignment']:.3f} |" for k, v in games.items()],
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(prog="python -m echoagent.training.rewards")
    ap.add_argument("rewards", help="the directory `echoagent train reward-*` wrote")
    ap.add_argument("--corpus", required=True, help="the corpus they were trained on")
    ap.add_argument("--weights", default=None, help="the generator to rank (default: shipped)")
    args = ap.parse_args(argv)
    print(reward_report(args.rewards, args.corpus, args.weights))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
