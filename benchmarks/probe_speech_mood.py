"""Why does speech not gesture? Where the talking mood of held-out speech clips is lost
(numbers for docs/results.md, issue 18, round six).

    .venv/bin/python benchmarks/probe_speech_mood.py [--weights DIR] [--clips 12]

Rows, each on the same held-out speech clips (the report's `heldout_clips`):

* ground truth, and its motion-tokenizer round trip (is the gesture in the codes?);
* teacher forced: layer 0 drawn by the LM from the true motion context, the finer
  layers kept (does the LM follow a talking context?);
* streamed, as the report generates (the model's own context from the first step);
* primed: the first N latents are the ground truth's codes (fed to the LM as its own
  draws), the rest streamed: does a short talking context set a mood that lasts?
* streamed from 3.2 s into the clip: a cold start in the middle of speech, against one
  at the clip's quiet first syllable.

Columns: mean joint speed (cm/s), wrist height above the hips and distance in front of
the chest (cm), and the wrist height per second for the first 6 s.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any

import numpy as np
import torch

from echoagent.constants import SAMPLES_PER_FRAME, SAMPLES_PER_STEP
from echoagent.eval.generator import (
    EvalSpec,
    HeldOut,
    generate_many,
    heldout_clips,
    reconstruct,
)
from echoagent.eval.geometry import gesture_space
from echoagent.eval.metrics import idleness
from echoagent.generator.local import build_engine
from echoagent.motion.clip import MotionClip
from echoagent.motion.features import clip_start_state, clip_to_features, features_to_clip
from echoagent.motion.fk import forward_kinematics
from echoagent.training.generator import EpisodeBatch, build_tensors

Row = tuple[float, float, float, list[float]]


def positions(clip: MotionClip) -> np.ndarray:
    return np.asarray(forward_kinematics(clip.root_pos, clip.rotations), dtype=np.float64)


def summary(clips: list[MotionClip]) -> Row:
    pos = [positions(c) for c in clips]
    space = np.array([gesture_space(p) for p in pos]).mean(axis=0)
    per_s = np.mean([[gesture_space(p[s : s + 30])[0] for s in range(0, 180, 30)]
                     for p in pos], axis=0)
    return (100.0 * float(np.mean([idleness(p) for p in pos])), float(space[0]),
            float(space[1]), [float(x) for x in per_s])


def codes_of(engine: Any, clip: MotionClip) -> np.ndarray:
    """Motion codes (T', Q, P) of a clip."""
    with torch.no_grad():
        m = engine.motion_tokenizer.encode(torch.from_numpy(clip_to_features(clip))[None])
    return m[0].numpy().transpose(0, 2, 1)


def decoded(engine: Any, codes: np.ndarray, like: MotionClip) -> MotionClip:
    with torch.no_grad():
        f = engine.motion_tokenizer.decode(torch.from_numpy(codes.transpose(0, 2, 1))[None])
    pos, heading = clip_start_state(like)
    return features_to_clip(f[0].numpy(), pos, heading)


def teacher_forced(engine: Any, h: HeldOut, rng: np.random.Generator) -> MotionClip:
    lm = engine.lm.eval()
    motion = codes_of(engine, h.motion)
    n = motion.shape[0]
    with torch.no_grad():
        audio = engine.audio_tokenizer.encode(torch.from_numpy(np.ascontiguousarray(
            h.audio[: n * 4 * SAMPLES_PER_FRAME]))[None])[0].numpy()
    batch = EpisodeBatch.single(audio[: n * 10].reshape(n, 10, -1), motion,
                                lm.cfg.layout.motion_parts)
    t = build_tensors(lm, batch, "none", 0.0, rng, "cpu")
    with torch.no_grad():
        logits = lm(t.ids, t.targets)[0, :, 0]  # layer 0: (T', P, K)
    codes = motion.copy()
    codes[:, 0] = torch.distributions.Categorical(logits=logits).sample().numpy()
    return decoded(engine, codes, h.motion.slice(0, n * 8))


class Primer:
    """Wraps the LM's `decode_latent` so the first ``n`` latents of a stream are the
    given codes (the LM's cache and the decoder then carry them as its own draws)."""

    def __init__(self, engine: Any) -> None:
        self.lm = engine.lm
        self.original: Callable[..., Any] = engine.lm.decode_latent
        self.codes: np.ndarray | None = None
        self.n = 0
        self.i = 0
        engine.lm.decode_latent = self

    def arm(self, codes: np.ndarray, n: int) -> None:
        self.codes, self.n, self.i = codes, n, 0

    def __call__(self, cache: Any, pending: Any, audio_ids: Any, sample: Any,
                 guide: Any = None, fused: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        codes, pend = self.original(cache, pending, audio_ids, sample, guide, fused)
        i, self.i = self.i, self.i + 1
        if i < self.n and self.codes is not None:
            codes = torch.from_numpy(self.codes[i]).to(codes.dtype)[None]
            pend = (self.lm.fast_plan().motion_block(codes) if fused else
                    torch.from_numpy(self.lm.pattern.motion_block(codes.numpy())))
        return codes, pend


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--weights", default=None)
    ap.add_argument("--clips", type=int, default=12)
    ap.add_argument("--temperature", type=float, default=0.5)
    args = ap.parse_args()
    torch.set_num_threads(1)
    engine = build_engine(args.weights)
    spec = EvalSpec(n_speech=args.clips, n_music=0, n_idle=0, temperature=args.temperature)
    held = heldout_clips(spec)
    seeds = [100 + i for i in range(len(held))]
    rows: dict[str, Row] = {
        "ground truth": summary([h.motion for h in held]),
        "tokenizer round trip": summary([reconstruct(engine, h.motion) for h in held]),
        "teacher forced, layer 0 drawn": summary(
            [teacher_forced(engine, h, np.random.default_rng(i)) for i, h in enumerate(held)]),
    }
    primer = Primer(engine)
    for n in (0, 2, 6):
        out = []
        for h, s in zip(held, seeds, strict=True):
            primer.arm(codes_of(engine, h.motion), n)
            out += generate_many(engine, [h.audio], [s], spec)
        rows["streamed" if n == 0 else f"primed with {n} true latents"] = summary(out)
    primer.arm(np.zeros((0,)), 0)
    late = 12  # steps: 3.2 s
    rows["streamed from 3.2 s in"] = summary(generate_many(
        engine, [h.audio[late * SAMPLES_PER_STEP :] for h in held], seeds, spec))
    print(f"{len(held)} held-out speech clips, temperature {args.temperature}\n")
    print("| | joint speed cm/s | wrists above hips cm | in front cm | height per second, 0-6 s |")
    print("|---|---|---|---|---|")
    for name, (speed, height, fwd, per_s) in rows.items():
        print(f"| {name} | {speed:.1f} | {height:.1f} | {fwd:.1f} | "
              + " ".join(f"{x:.0f}" for x in per_s) + " |")


if __name__ == "__main__":
    main()
