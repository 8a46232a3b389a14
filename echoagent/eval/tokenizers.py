"""Tokenizer evaluation: the Table 1-style comparison and the shipped tokenizers' numbers.

    python -m echoagent.eval.tokenizers --corpus corpus --steps 300 --out runs/table1

trains the motion tokenizer variants of Table 1 (causal conv; attention and its three
ablations: no dual path, no FK losses, no look-back limit; attention + body parts) with
identical settings and step budgets (resuming whatever is already in
``--out``), evaluates them and the shipped tokenizers on the held-out corpus clips, and
prints a markdown table (also written to ``OUT/table1.md`` and ``OUT/table1.json``).

    python -m echoagent.eval.tokenizers --action-roundtrip 10 [--weights DIR]

instead runs the action detectors on the tokenizer round trip of fresh action episodes
(``N`` seeds per action, never in a corpus): the ceiling of `send_action` adherence for
any LM on that tokenizer's codes.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import torch

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.generator.weights import (
    load_audio_tokenizer,
    load_motion_tokenizer,
    read_manifest,
    weights_size,
)
from echoagent.training.data import load_corpus_clips, split_clips
from echoagent.training.loop import TrainOptions, run_stage
from echoagent.training.tokenizers import (
    evaluate_audio_tokenizer,
    evaluate_motion_tokenizer,
)

# (output dir, label, --variant, stage extras)
TABLE1_VARIANTS: tuple[tuple[str, str, str, dict[str, Any]], ...] = (
    ("conv", "causal conv RVQ", "conv", {}),
    ("attention", "attention", "attention", {}),
    ("attention-no-dual-path", "attention, no dual path", "attention-no-dual-path", {}),
    ("attention-no-fk", "attention, no FK losses", "attention", {"no_fk": True}),
    ("attention-no-look-back-limit", "attention, no look-back limit",
     "attention-no-look-back-limit", {}),
    ("parts", "attention + body parts", "parts", {}),
)


def _decode_step_ms(model: Any, reps: int = 30) -> float:
    """Mean wall time of one streaming decode step (2 latents -> 8 frames)."""
    state = model.init_decode_state()
    codes = torch.zeros(2, model.num_parts, model.config.num_quantizers, dtype=torch.long)
    for _ in range(min(model.config.decoder_history_latents // 2 + 2, 40)):  # a full history
        _, state = model.decode_step(state, codes)
    t = time.perf_counter()
    for _ in range(reps):
        model.decode_step(state, codes)
    return 1000.0 * (time.perf_counter() - t) / reps


def _encode_step_ms(model: Any, reps: int = 30) -> float:
    state = model.init_state()
    audio = torch.zeros(SAMPLES_PER_STEP)
    model.encode_step(state, audio)
    t = time.perf_counter()
    for _ in range(reps):
        model.encode_step(state, audio)
    return 1000.0 * (time.perf_counter() - t) / reps


def _row(label: str, m: dict[str, Any]) -> str:
    def f(key: str, fmt: str) -> str:
        return format(m[key], fmt) if key in m else "-"

    return (f"| {label} | {f('steps', 'd')} | {f('fid_k', '.2f')} | {f('fid_g', '.2f')} | "
            f"{f('mpjpe_mm', '.1f')} | {f('trans_1e-4m', '.1f')} | {f('feature_l1', '.3f')} | "
            f"{f('params', ',d')} | {f('decode_step_ms', '.1f')} | {f('train_s', '.0f')} |")


ACTION_SEED = 9_100_000  # fresh episodes: corpus clip seeds stay far below this


def action_roundtrip_table(model: Any, seeds: int) -> dict[str, int]:
    """Per action (built-ins and `wave`): in how many of ``seeds`` fresh episodes the
    detector still finds the action after ``model``'s encode -> decode."""
    from echoagent.corpus import BUILTIN_ACTIONS, generate_clip
    from echoagent.eval.actions import detect_action
    from echoagent.motion.clip import MotionClip
    from echoagent.motion.features import clip_start_state, clip_to_features, features_to_clip

    ds = model.config.downsample
    hits: dict[str, int] = {}
    for action in (*BUILTIN_ACTIONS, "wave"):
        hits[action] = 0
        for i in range(seeds):
            c = generate_clip("action_episode", ACTION_SEED + i, action=action, audio="speech",
                              exclude_actions=())
            n = c.motion.num_frames // ds * ds
            clip = MotionClip(c.motion.root_pos[:n], c.motion.rotations[:n], fps=c.motion.fps)
            with torch.no_grad():
                feats = torch.from_numpy(clip_to_features(clip))[None]
                rec = model.decode(model.encode(feats))[0].numpy()
            pos, heading = clip_start_state(clip)
            hits[action] += detect_action(action, features_to_clip(rec, pos, heading),
                                          start_frame=int(c.meta["action_start_frame"]))
    return hits


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=None)
    ap.add_argument("--action-roundtrip", type=int, default=0, metavar="SEEDS",
                    help="only the action detectors on the round trip, SEEDS per action")
    ap.add_argument("--weights", type=Path, default=None, help="tokenizer dir (default: shipped)")
    ap.add_argument("--out", type=Path, default=Path("runs/table1"))
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--no-train", action="store_true", help="only evaluate what exists")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    if args.action_roundtrip:
        hits = action_roundtrip_table(load_motion_tokenizer(args.weights), args.action_roundtrip)
        print(" | ".join(f"{a} {h}/{args.action_roundtrip}" for a, h in hits.items()))
        print(f"total {sum(hits.values())} / {args.action_roundtrip * len(hits)}")
        return 0
    if args.corpus is None:
        ap.error("--corpus is required (except with --action-roundtrip)")
    _, val = split_clips(load_corpus_clips(args.corpus))
    rows: list[tuple[str, dict[str, Any]]] = []
    for key, label, variant, extra in TABLE1_VARIANTS:
        out = args.out / key
        if not args.no_train:
            run_stage("motion-tokenizer", TrainOptions(
                out=out, corpus=args.corpus, steps=args.steps, seed=args.seed, variant=variant,
                resume=True, threads=args.threads, ckpt_every=100, extra=dict(extra)))
        if not (out / "motion_tokenizer.pt").exists():
            continue
        model = load_motion_tokenizer(out)
        meta = read_manifest(out)["files"]["motion_tokenizer.pt"]["meta"]
        m = evaluate_motion_tokenizer(model, val)
        m.update(steps=meta["steps"], params=model.num_params(), train_s=meta["train_seconds"],
                 decode_step_ms=_decode_step_ms(model))
        rows.append((f"{label} ({args.steps} steps)", m))
    try:
        shipped = load_motion_tokenizer()
        meta = read_manifest()["files"]["motion_tokenizer.pt"]["meta"]
        m = evaluate_motion_tokenizer(shipped, val)
        m.update(steps=meta["steps"], params=shipped.num_params(), train_s=meta["train_seconds"],
                 decode_step_ms=_decode_step_ms(shipped))
        rows.append(("shipped: attention + body parts", m))
        audio = load_audio_tokenizer()
        audio_eval = evaluate_audio_tokenizer(audio, val)
        audio_eval["encode_step_ms"] = _encode_step_ms(audio)
        audio_eval["params"] = audio.num_params()
    except Exception as err:  # noqa: BLE001 - the table is still useful without them
        print(f"(shipped tokenizers not evaluated: {err})")
        audio_eval = {}
    lines = [
        f"Held-out corpus clips: {len(val)} (up to 600 frames each); "
        f"torch threads: {args.threads}.",
        "",
        "| variant | steps | rec. FID_k | rec. FID_g | MPJPE (mm) | trans (1e-4 m/frame) "
        "| feature L1 | params | decode step (ms) | train time (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
        *(_row(label, m) for label, m in rows),
    ]
    if audio_eval:
        lines += ["", "Shipped audio tokenizer (held-out): " + ", ".join(
            f"{k} {v:.4g}" for k, v in audio_eval.items())]
        lines += [f"Shipped weights: {weights_size() / 1e6:.2f} MB"]
    text = "\n".join(lines)
    print(text)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table1.md").write_text(text + "\n")
    (args.out / "table1.json").write_text(json.dumps(
        {"rows": [{"variant": label, **m} for label, m in rows], "audio": audio_eval},
        indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
