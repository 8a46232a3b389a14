"""How much does a generator use what it hears? Teacher-forced layer-0 cross-entropy on
held-out corpus clips with their own audio codes, with another kind's audio, and with the
motion context half replaced by random codes (numbers for docs/results.md, issue 18).

    .venv/bin/echoagent corpus build --hours 0.25 --out runs/corpus-probe --seed 5
    .venv/bin/python benchmarks/probe_audio_use.py runs/corpus-probe [--weights DIR]

A model that follows its audio loses a lot when the audio is swapped; one that follows
its own motion context loses little (and a lot when the context is corrupted).
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from echoagent.generator.local import build_engine
from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer
from echoagent.training.data import load_corpus_clips
from echoagent.training.generator import EpisodeBatch, build_tensors, tokenize_clips


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("corpus")
    ap.add_argument("--weights", default=None)
    ap.add_argument("--clips", type=int, default=12, help="clips per kind")
    args = ap.parse_args()
    torch.set_num_threads(1)
    toks = tokenize_clips(load_corpus_clips(args.corpus), load_audio_tokenizer(args.weights),
                          load_motion_tokenizer(args.weights))
    model = build_engine(args.weights).lm.eval()
    rng = np.random.default_rng(0)
    by_kind: dict[str, list] = {}
    for c in toks:
        by_kind.setdefault(c.kind, []).append(c)
    other = {"idle audio": np.concatenate([c.audio for c in by_kind["idle"]]),
             "speech audio": np.concatenate([c.audio for c in by_kind["speech"]])[200:]}

    def ce0(c, audio, corrupt: float = 0.0) -> float:
        n = min(40, len(c.motion))
        b = EpisodeBatch.single(audio[:n], c.motion[:n], model.cfg.layout.motion_parts)
        t = build_tensors(model, b, "uniform" if corrupt else "none", corrupt, rng, "cpu")
        with torch.no_grad():
            _, per_layer = model.loss(model(t.ids, t.targets), t.targets)
        return float(per_layer[0])

    print("| clips | own audio | idle clips' audio | speech clips' audio | own audio, context 50 % random |")
    print("|---|---|---|---|---|")
    for kind in ("speech", "music", "idle"):
        cs = by_kind[kind][: args.clips]
        cols = [np.mean([ce0(c, c.audio) for c in cs]),
                *[np.mean([ce0(c, a) for c in cs]) for a in other.values()],
                np.mean([ce0(c, c.audio, 0.5) for c in cs])]
        print(f"| {kind} ({len(cs)}) | " + " | ".join(f"{v:.2f}" for v in cols) + " |")


if __name__ == "__main__":
    main()
