"""The shipped tokenizers, measured with the evaluation code: corpus motion survives the
round trip (batch and streaming agree), and the actions stay detectable."""

from __future__ import annotations

import pytest
import torch

from echoagent.generator.weights import (
    WEIGHTS_DIR,
    load_audio_tokenizer,
    load_motion_tokenizer,
    read_manifest,
)
from echoagent.motion.features import clip_to_features


def test_shipped_tokenizers_stream_and_reconstruct_corpus_motion() -> None:
    if "motion_tokenizer.pt" not in read_manifest(WEIGHTS_DIR)["files"]:
        pytest.skip("no shipped motion tokenizer yet")
    from echoagent.corpus import generate_clip
    from echoagent.training.tokenizers import pose_positions

    clip = generate_clip("speech", 12345, seconds=6.0)  # a seed the corpus build never uses
    feats = torch.from_numpy(clip_to_features(clip.motion))[: 176]
    motion = load_motion_tokenizer()
    codes = motion.encode(feats[None])
    recon = motion.decode(codes)[0]
    err = (pose_positions(recon) - pose_positions(feats)).norm(dim=-1).mean()
    assert float(err) < 0.05  # metres; the held-out mean is ~0.02
    state = motion.init_decode_state()
    frames = []
    for i in range(0, codes.shape[1], 2):
        f, state = motion.decode_step(state, codes[0, i : i + 2])
        frames.append(f)
    torch.testing.assert_close(torch.cat(frames), recon, atol=1e-4, rtol=1e-4)
    audio = load_audio_tokenizer()
    a = torch.from_numpy(clip.audio[: 6400 * 4])
    batch = audio.encode(a[None])[0]
    st = audio.init_state()
    steps = []
    for i in range(4):
        c, st = audio.encode_step(st, a[i * 6400 : (i + 1) * 6400])
        steps.append(c)
    assert torch.equal(torch.cat(steps), batch)
    assert batch.unique().numel() > 10  # speech uses many codes


def test_shipped_motion_tokenizer_keeps_the_actions() -> None:
    """The round trip must keep what the detectors look for, or no LM on these codes can
    perform the action (the first shipped tokenizer kept 4 of 13)."""
    if "motion_tokenizer.pt" not in read_manifest(WEIGHTS_DIR)["files"]:
        pytest.skip("no shipped motion tokenizer yet")
    from echoagent.eval.tokenizers import action_roundtrip_table

    hits = action_roundtrip_table(load_motion_tokenizer(), seeds=1)
    missed = sorted(a for a, h in hits.items() if not h)
    assert len(missed) <= 1, missed  # measured: only `angry` (6 of 10 seeds pass)
