"""The two tokenizer training stages (``audio-tokenizer``, ``motion-tokenizer``) and their
evaluation. Registered in `echoagent.training.loop`; run with ``echoagent train``.

Motion objective (paper eq. 24, appendix D): L1 on normalised features + eta * RVQ
commitment + FK terms on global joint positions (FK of the decoded features, root
trajectory integrated over the window): positions 0.02, velocities 0.2, accelerations
0.2, foot velocities 0.3, foot positions 0.05. Positions are in centimetres so those
weights carry weight next to the normalised-feature L1 (in metres they would vanish).

Beyond the paper, three things make the tokenizer keep the rare action poses (measured in
docs/results.md): half of the training windows lie over an action (`ACTION_SHARE`), a
0.1 x squared error on the normalised features (`MSE_WEIGHT`), and a head-orientation
term (0.1, head axes on a 20 cm lever), since no joint position shows where the head looks.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import torch
import torch.nn.functional as F

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.generator.audio_tokenizer import AudioTokenizer, AudioTokenizerConfig
from echoagent.generator.motion_tokenizer import MotionTokenizer, MotionTokenizerConfig
from echoagent.generator.weights import save_weights
from echoagent.training.data import (
    AudioWindows,
    MotionWindows,
    PairedClip,
    action_span,
    feature_stats,
    load_training_clips,
    split_clips,
)
from echoagent.training.loop import (
    TrainLoop,
    TrainOptions,
    TrainResult,
    seed_everything,
    step_decay,
    write_eval,
)
from echoagent.training.recipes import recipe

# share of the motion tokenizer's training windows drawn over an action (see MotionWindows)
ACTION_SHARE = 0.5
# L1 alone fits the median of each feature column: the neck and spine barely turn in most
# frames, so a sad or angry posture (10-20 std away in those columns) was decoded as the
# rest pose. A small squared term pulls hard on exactly those large, rare errors.
MSE_WEIGHT = 0.1
FK_WEIGHTS = {"pos": 0.02, "vel": 0.2, "acc": 0.2, "foot_vel": 0.3, "foot_pos": 0.05,
              "head": 0.1}
COMMIT_WEIGHT = 0.5  # eta of the paper's appendix
AUDIO_COMMIT_WEIGHT = 0.25


def recreate_command(stage: str, opts: TrainOptions, steps: int) -> str:
    """The exact command line that reproduces a run (recorded in the weights manifest)."""
    parts = []
    src = ""
    if opts.corpus is not None:
        try:
            from echoagent.corpus.shards import read_manifest as read_corpus_manifest

            cm = read_corpus_manifest(opts.corpus)
            parts.append(f"echoagent corpus build --hours {cm['hours']:g} --out {opts.corpus} "
                         f"--seed {cm['seed']}")
        except Exception:  # noqa: BLE001 - only the command text suffers
            pass
        src += f" --corpus {opts.corpus}"
    if opts.data is not None:
        src += f" --data {opts.data}"
        if opts.joint_map:
            src += f" --joint-map {opts.joint_map}"
    cmd = f"echoagent train {stage}{src} --steps {steps} --seed {opts.seed} --out {opts.out}"
    if opts.variant:
        cmd += f" --variant {opts.variant}"
    if opts.batch_size:
        cmd += f" --batch-size {opts.batch_size}"
    if opts.lr:
        cmd += f" --lr {opts.lr:g}"
    parts.append(cmd)
    return " && ".join(parts)


def _threads(opts: TrainOptions) -> None:
    if opts.threads:
        torch.set_num_threads(opts.threads)


def _perplexity(codes: torch.Tensor, k: int) -> float:
    counts = torch.bincount(codes.reshape(-1), minlength=k).double()
    p = counts / counts.sum().clamp(min=1)
    return float(torch.exp(-(p * torch.log(p.clamp(min=1e-12))).sum()))


# --- audio ------------------------------------------------------------------------------
def fit_audio_normalization(model: AudioTokenizer, clips: Sequence[PairedClip],
                            seed: int, windows: int = 64) -> None:
    rng = np.random.default_rng(seed + 1)
    sampler = AudioWindows(clips, samples=SAMPLE_RATE, hop=model.config.hop)  # 1 s windows
    x = torch.from_numpy(sampler.sample(rng, windows))
    with torch.no_grad():
        mel = model.log_mel(F.pad(x, (model.config.n_fft - model.config.hop, 0)))
        model.mel_mean.copy_(mel.mean(dim=(0, 1)))
        model.mel_std.copy_(mel.std(dim=(0, 1)).clamp(min=0.1))


@torch.no_grad()
def evaluate_audio_tokenizer(model: AudioTokenizer, clips: Sequence[PairedClip],
                             max_seconds: float = 20.0) -> dict[str, float]:
    """Held-out log-mel L1 (normalised units) and code usage per RVQ layer."""
    model.eval()
    hop = model.config.hop
    losses, codes_all = [], []
    for c in clips:
        n = min(c.audio.shape[0], int(max_seconds * model.config.sample_rate)) // hop * hop
        if n == 0:
            continue
        x = torch.from_numpy(c.audio[:n])[None]
        codes = model.encode(x)
        recon = model.decode(codes)
        losses.append(float(F.l1_loss(recon, model.target_features(x))))
        codes_all.append(codes[0])
    if not losses:
        return {}
    codes = torch.cat(codes_all)
    out = {"mel_l1": float(np.mean(losses))}
    for q in range(codes.shape[-1]):
        out[f"perplexity_l{q}"] = _perplexity(codes[:, q], model.config.codebook_size)
    return out


def train_audio_tokenizer(opts: TrainOptions) -> TrainResult:
    _threads(opts)
    cfg = AudioTokenizerConfig(**recipe("audio-tokenizer", opts.variant).settings)
    clips = load_training_clips(opts.corpus, opts.data, opts.joint_map)
    train_clips, val_clips = split_clips(clips)
    rng = seed_everything(opts.seed)
    model = AudioTokenizer(cfg)
    fit_audio_normalization(model, train_clips, opts.seed)
    steps = opts.steps if opts.steps is not None else 3000
    batch = opts.batch_size or 16
    window = int(opts.extra.get("window_samples", SAMPLE_RATE))
    sampler = AudioWindows(train_clips, samples=window, hop=cfg.hop)
    optimizer = torch.optim.AdamW(model.parameters(), lr=opts.lr or 2e-3, weight_decay=0.0)
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, step_decay(steps, warmup=50))

    def step_fn(step: int) -> dict[str, float]:
        x = torch.from_numpy(sampler.sample(rng, batch))
        out = model(x)
        loss = out["recon"] + AUDIO_COMMIT_WEIGHT * out["commit"]
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        optimizer.step()
        scheduler.step()
        return {"loss": float(loss.detach()), "recon": float(out["recon"].detach()),
                "commit": float(out["commit"].detach())}

    loop = TrainLoop("audio-tokenizer", model, optimizer, opts, steps, rng, scheduler)
    losses = loop.run(step_fn)
    metrics = evaluate_audio_tokenizer(model, val_clips or train_clips)
    result = TrainResult("audio-tokenizer", loop.step, loop.seconds, losses, metrics)
    if opts.export:
        meta = {"steps": loop.step, "seed": opts.seed, "train_seconds": round(loop.seconds),
                "eval": metrics, "variant": opts.variant or "default",
                "params": model.num_params()}
        result.weights.append(save_weights(
            "audio_tokenizer", model.state_dict(), cfg.to_dict(), opts.out, meta=meta,
            command=recreate_command("audio-tokenizer", opts, steps)))
    write_eval(loop.ckpt_dir, "audio-tokenizer", result)
    return result


# --- motion -----------------------------------------------------------------------------
def _foot_indices() -> list[int]:
    from echoagent.motion.skeleton import FOOT_JOINTS, JOINT_INDEX

    return [JOINT_INDEX[n] for n in FOOT_JOINTS]


HEAD_LEVER_CM = 20.0


def _fk_cm(features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Joint positions (B, T, J, 3) and the head's forward and up axes (B, T, 6), in cm:
    the axes scaled by a head-sized lever."""
    from echoagent.motion.skeleton import JOINT_INDEX
    from echoagent.motion.torch_ops import features_to_root_and_matrices, fk_matrices

    root, mats = features_to_root_and_matrices(features)
    pos, glob = fk_matrices(root, mats)
    head = glob[..., JOINT_INDEX["head"], :, :]  # (B, T, 3, 3)
    axes = torch.cat([head[..., :, 2], head[..., :, 1]], dim=-1) * HEAD_LEVER_CM
    return pos * 100.0, axes


def fk_losses(pred: torch.Tensor, target: torch.Tensor) -> dict[str, torch.Tensor]:
    """FK auxiliary losses of features (B, T, D) in real units (not normalised).

    ``head`` is the error of the head's orientation: turning the head moves no joint of
    the skeleton (nothing hangs below it), so the position terms cannot see a look to the
    side or a bowed head, and those were decoded as a head held straight."""
    p, hp = _fk_cm(pred)
    g, hg = _fk_cm(target)
    vp, vg = p[:, 1:] - p[:, :-1], g[:, 1:] - g[:, :-1]
    ap, ag = vp[:, 1:] - vp[:, :-1], vg[:, 1:] - vg[:, :-1]
    foot = _foot_indices()
    return {
        "pos": F.l1_loss(p, g),
        "vel": F.l1_loss(vp, vg),
        "acc": F.l1_loss(ap, ag),
        "foot_vel": F.l1_loss(vp[:, :, foot], vg[:, :, foot]),
        "foot_pos": F.l1_loss(p[:, :, foot], g[:, :, foot]),
        "head": F.l1_loss(hp, hg),
    }


def motion_loss(model: MotionTokenizer, features: torch.Tensor, fk: bool = True,
                fk_weights: dict[str, float] | None = None, mse_weight: float = MSE_WEIGHT
                ) -> tuple[torch.Tensor, dict[str, float]]:
    fk_weights = fk_weights or {}
    out = model(features)
    rec = F.l1_loss(out["recon"], out["target"])
    loss = rec + COMMIT_WEIGHT * out["commit"]
    logs = {"recon": float(rec.detach()), "commit": float(out["commit"].detach())}
    if mse_weight > 0:
        mse = F.mse_loss(out["recon"], out["target"])
        loss = loss + mse_weight * mse
        logs["mse"] = float(mse.detach())
    if fk:
        terms = fk_losses(model.denormalize(out["recon"]), features)
        for k, v in terms.items():
            loss = loss + fk_weights.get(k, FK_WEIGHTS[k]) * v
            logs[k] = float(v.detach())
    logs["loss"] = float(loss.detach())
    return loss, logs


def pose_positions(features: torch.Tensor) -> torch.Tensor:
    """Joint positions (.., T, J, 3) in the heading frame (root planar motion removed)."""
    from echoagent.motion.torch_ops import features_to_positions

    f = features.clone()
    f[..., 0:3] = 0.0
    return features_to_positions(f)


@torch.no_grad()
def evaluate_motion_tokenizer(model: MotionTokenizer, clips: Sequence[PairedClip],
                              max_frames: int = 600) -> dict[str, float]:
    """Held-out reconstruction: MPJPE (mm, pose in the heading frame), root translation
    error (1e-4 m per frame, planar root velocity), normalised-feature L1, code usage."""
    model.eval()
    ds = model.config.downsample
    sq_err, root_err, l1, n_frames = 0.0, 0.0, 0.0, 0
    recon_all, real_all = [], []
    codes_all = []
    used = []
    for c in clips:
        t = min(c.num_frames, max_frames) // ds * ds
        if t == 0:
            continue
        x = torch.from_numpy(c.features[:t])[None]
        codes = model.encode(x)
        y = model.decode(codes)
        pe = (pose_positions(y) - pose_positions(x)).norm(dim=-1).mean(dim=-1)  # (1, T)
        sq_err += float(pe.sum())
        root_err += float((y[..., 0:2] - x[..., 0:2]).norm(dim=-1).sum())
        l1 += float((model.normalize(y) - model.normalize(x)).abs().mean(dim=-1).sum())
        n_frames += t
        recon_all.append(y[0].numpy())
        real_all.append(x[0].numpy())
        codes_all.append(codes[0])
        used.append(c)
    if n_frames == 0:
        return {}
    out: dict[str, float] = {
        "mpjpe_mm": 1000.0 * sq_err / n_frames,
        "trans_1e-4m": 1e4 * root_err / n_frames,
        "feature_l1": l1 / n_frames,
        "frames": float(n_frames),
    }
    codes = torch.cat(codes_all)  # (N, P, Q)
    for i, part in enumerate(model.config.parts):
        out[f"perplexity_{part}_l0"] = _perplexity(codes[:, i, 0], model.config.codebook_size)
    out.update(_fids(real_all, recon_all))
    kept = action_roundtrip(used, real_all, recon_all)
    if kept is not None:
        out["action_roundtrip"] = kept
    return out


def action_roundtrip(clips: Sequence[PairedClip], real: list[np.ndarray],
                     recon: list[np.ndarray]) -> float | None:
    """Of the held-out action clips whose action the detectors (`echoagent.eval.actions`)
    find in the real motion, the share where they still find it after the round trip:
    the ceiling of `send_action` adherence for any LM on these codes."""
    from echoagent.eval.actions import ACTION_DETECTORS, DEFAULT_WINDOWS, detect_action
    from echoagent.motion.features import features_to_clip

    found = kept = 0
    for c, x, y in zip(clips, real, recon, strict=True):
        span = action_span(c)
        action = c.meta.get("action")
        if span is None or action not in ACTION_DETECTORS:
            continue
        if span[0] + DEFAULT_WINDOWS.get(action, 2.5) * FPS > x.shape[0]:
            continue  # the eval window cut the action off
        if not detect_action(action, features_to_clip(x), start_frame=span[0]):
            continue
        found += 1
        kept += detect_action(action, features_to_clip(y), start_frame=span[0])
    return kept / found if found else None


def _world_positions(features: np.ndarray) -> np.ndarray:
    from echoagent.motion.features import features_to_poses
    from echoagent.motion.fk import forward_kinematics

    root, rot = features_to_poses(features)
    return np.asarray(forward_kinematics(root, rot))


def _fids(real: list[np.ndarray], fake: list[np.ndarray]) -> dict[str, float]:
    """Reconstruction FID_k / FID_g (echoagent.eval) of decoded vs. real held-out motion."""
    from echoagent.eval.metrics import fid_g, fid_k

    real_pos = [_world_positions(f) for f in real]
    fake_pos = [_world_positions(f) for f in fake]
    return {"fid_k": fid_k(fake_pos, real_pos), "fid_g": fid_g(fake_pos, real_pos)}


def train_motion_tokenizer(opts: TrainOptions) -> TrainResult:
    _threads(opts)
    cfg = MotionTokenizerConfig(**recipe("motion-tokenizer", opts.variant).settings)
    clips = load_training_clips(opts.corpus, opts.data, opts.joint_map)
    train_clips, val_clips = split_clips(clips)
    rng = seed_everything(opts.seed)
    window = int(opts.extra.get("window_frames", 64))
    window = max(cfg.downsample, window // cfg.downsample * cfg.downsample)
    model = MotionTokenizer(cfg)
    mean, std = feature_stats(train_clips)
    model.set_normalization(torch.from_numpy(mean), torch.from_numpy(std))
    steps = opts.steps if opts.steps is not None else 3000
    batch = opts.batch_size or 32
    action_share = float(opts.extra.get("action_share", ACTION_SHARE))
    sampler = MotionWindows(train_clips, window, action_share=action_share)
    use_fk = not bool(opts.extra.get("no_fk", False))
    fk_weights = dict(opts.extra.get("fk_weights", {}))
    mse_weight = float(opts.extra.get("mse_weight", MSE_WEIGHT))
    optimizer = torch.optim.AdamW(model.parameters(), lr=opts.lr or 1e-3, weight_decay=0.0)
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, step_decay(steps))

    def step_fn(step: int) -> dict[str, float]:
        x = torch.from_numpy(sampler.sample(rng, batch))
        loss, logs = motion_loss(model, x, fk=use_fk, fk_weights=fk_weights,
                                 mse_weight=mse_weight)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        optimizer.step()
        scheduler.step()
        if not math.isfinite(logs["loss"]):
            raise FloatingPointError(f"motion tokenizer loss is {logs['loss']} at step {step}")
        return logs

    loop = TrainLoop("motion-tokenizer", model, optimizer, opts, steps, rng, scheduler)
    losses = loop.run(step_fn)
    metrics = evaluate_motion_tokenizer(model, val_clips or train_clips)
    result = TrainResult("motion-tokenizer", loop.step, loop.seconds, losses, metrics)
    if opts.export:
        name = str(opts.extra.get("weights_name", "motion_tokenizer"))
        meta = {"steps": loop.step, "seed": opts.seed, "train_seconds": round(loop.seconds),
                "eval": metrics, "variant": opts.variant or "parts",
                "params": model.num_params(), "window_frames": window, "fk_losses": use_fk,
                "action_share": action_share, "mse_weight": mse_weight}
        result.weights.append(save_weights(
            name, model.state_dict(), model.config.to_dict(), opts.out, meta=meta,
            command=recreate_command("motion-tokenizer", opts, steps)))
    write_eval(loop.ckpt_dir, "motion-tokenizer", result)
    return result
