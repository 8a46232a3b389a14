"""Motion tokenizer: shapes, body parts, streaming equals batch, causality, exemplars."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from echoagent.generator.motion_tokenizer import (
    BODY_PARTS,
    DecodeState,
    MotionTokenizer,
    MotionTokenizerConfig,
    band_mask,
)
from echoagent.motion.features import FEATURE_DIM, PART_FEATURE_INDICES, clip_to_features
from echoagent.motion.testing import random_walk_clip

TINY = MotionTokenizerConfig(dim=16, heads=2, enc_layers=1, lat_layers=1, dec_layers=1,
                             window=8, latent_dim=8, codebook_size=16)
VARIANTS = {
    "attention-parts": TINY,
    "attention-all": MotionTokenizerConfig(**{**TINY.__dict__, "parts": ("all",)}),
    "conv-parts": MotionTokenizerConfig(**{**TINY.__dict__, "arch": "conv", "enc_layers": 2}),
    "attention-no-dual-path": MotionTokenizerConfig(**{**TINY.__dict__, "dual_path": False}),
}


def _features(frames: int, seed: int = 0) -> torch.Tensor:
    return torch.from_numpy(clip_to_features(random_walk_clip(frames, seed=seed)))


def _trained(cfg: MotionTokenizerConfig) -> MotionTokenizer:
    torch.manual_seed(0)
    m = MotionTokenizer(cfg)
    x = _features(64, seed=9)[None]
    m.set_normalization(x[0].mean(0), x[0].std(0).clamp(min=1e-2))
    m.train()
    # Codebooks seeded from varied data, so no two codes are near-duplicates (ties).
    g = torch.Generator().manual_seed(1)
    m(x + torch.randn(8, 64, FEATURE_DIM, generator=g) * m.feat_std)
    return m.eval()


@pytest.fixture(scope="module", params=sorted(VARIANTS))
def model(request: pytest.FixtureRequest) -> MotionTokenizer:
    return _trained(VARIANTS[request.param])


def test_band_mask_limits_the_look_back() -> None:
    m = band_mask(6, 3)
    assert m[5].tolist() == [False, False, False, True, True, True]
    assert m[0].tolist() == [True] + [False] * 5
    assert not m.triu(1).any()


def test_shapes(model: MotionTokenizer) -> None:
    x = _features(48)[None].repeat(2, 1, 1)
    codes = model.encode(x)
    p = model.num_parts
    assert codes.shape == (2, 12, p, 6)
    assert int(codes.max()) < model.config.codebook_size
    y = model.decode(codes)
    assert y.shape == (2, 48, FEATURE_DIM)
    assert model.decode(codes[..., :1]).shape == y.shape
    with pytest.raises(ValueError, match="multiple of 4"):
        model.encode(x[:, :10])


def test_parts_cover_every_feature_once() -> None:
    m = MotionTokenizer(TINY)
    assert m.config.parts == BODY_PARTS
    cols = torch.cat([m.part_index(p) for p in BODY_PARTS])
    assert sorted(cols.tolist()) == list(range(FEATURE_DIM))
    for p in BODY_PARTS:
        assert m.part_index(p).tolist() == PART_FEATURE_INDICES[p].tolist()


def test_streaming_decode_equals_batch(model: MotionTokenizer) -> None:
    codes = model.encode(_features(96, seed=1)[None])[0]  # (24, P, 6)
    batch = model.decode(codes[None])[0]
    state = model.init_decode_state()
    out = []
    for i in range(0, 24, 2):
        feats, state = model.decode_step(state, codes[i : i + 2])
        assert feats.shape == (8, FEATURE_DIM)
        out.append(feats)
    torch.testing.assert_close(torch.cat(out), batch, atol=1e-4, rtol=1e-4)


def test_streaming_encode_equals_batch(model: MotionTokenizer) -> None:
    x = _features(96, seed=2)
    batch = model.encode(x[None])[0]
    state = model.init_encode_state()
    out = []
    for i in range(0, 96, 8):
        codes, state = model.encode_step(state, x[i : i + 8])
        assert codes.shape == (2, model.num_parts, 6)
        out.append(codes)
    stream = torch.cat(out)
    assert torch.equal(stream, batch)


def test_encoding_is_causal(model: MotionTokenizer) -> None:
    x = _features(64, seed=3)
    altered = x.clone()
    altered[40:] += torch.randn(24, FEATURE_DIM)
    a = torch.cat(model.encode_latents(x[None]), dim=-1)[0]
    b = torch.cat(model.encode_latents(altered[None]), dim=-1)[0]
    torch.testing.assert_close(a[:10], b[:10])  # latent 9 covers frames 36..39
    assert not torch.allclose(a[10], b[10])


def test_decoding_is_causal(model: MotionTokenizer) -> None:
    codes = model.encode(_features(64, seed=4)[None])
    altered = codes.clone()
    altered[:, 10:] = (altered[:, 10:] + 1) % model.config.codebook_size
    a, b = model.decode(codes)[0], model.decode(altered)[0]
    torch.testing.assert_close(a[:40], b[:40])
    assert not torch.allclose(a[40:44], b[40:44])


def test_history_is_bounded() -> None:
    m = _trained(TINY)
    state = m.init_decode_state()
    codes = torch.zeros(2, 3, 6, dtype=torch.long)
    for _ in range(20):
        _, state = m.decode_step(state, codes)
    assert state.codes.shape[0] == m.config.decoder_history_latents
    assert state.frames_out == 160


def test_encode_exemplar_gives_first_layer_codes() -> None:
    m = _trained(TINY)
    clip = random_walk_clip(42, seed=5)
    tokens = m.encode_exemplar(clip)
    assert tokens.shape == (10, 3) and tokens.dtype == np.int64
    full = m.encode_clip(clip)
    assert np.array_equal(tokens, full[..., 0].numpy())


def test_default_config_matches_the_paper_shape() -> None:
    cfg = MotionTokenizerConfig()
    assert (cfg.num_quantizers, cfg.downsample, cfg.codebook_size) == (6, 4, 512)
    assert cfg.parts == ("upper", "lower", "hands")


def test_decode_one_latent_at_a_time_equals_batch() -> None:
    m = _trained(TINY)
    codes = m.encode(_features(40, seed=6)[None])[0]  # (10, 3, 6)
    state = m.init_decode_state()
    frames = []
    for i in range(10):
        f, state = m.decode_step(state, codes[i : i + 1])
        frames.append(f)
    torch.testing.assert_close(torch.cat(frames), m.decode(codes[None])[0], atol=1e-4, rtol=1e-4)


def test_states_are_not_mutated_so_rollback_is_keeping_the_old_state() -> None:
    m = _trained(TINY)
    codes = m.encode(_features(32, seed=7)[None])[0]
    state = m.init_decode_state()
    _, s1 = m.decode_step(state, codes[:2])
    snapshot = s1.codes.clone()
    a, _ = m.decode_step(s1, codes[2:4])
    m.decode_step(s1, (codes[2:4] + 3) % m.config.codebook_size)
    assert torch.equal(s1.codes, snapshot)
    b, _ = m.decode_step(s1, codes[2:4])
    assert torch.equal(a, b)


@pytest.mark.parametrize("dec_layers", [1, 2, 3])
@pytest.mark.parametrize("arch", ["attention", "conv"])
def test_decode_last_equals_the_tail_of_the_reference(arch: str, dec_layers: int) -> None:
    """The streaming fast path computes only the new frames (and what they depend on):
    the same frames as decoding everything, for histories shorter and longer than the
    decoder's look-back."""
    cfg = MotionTokenizerConfig(**{**TINY.__dict__, "arch": arch, "dec_layers": dec_layers})
    torch.manual_seed(dec_layers)
    m = MotionTokenizer(cfg).eval()
    gen = torch.Generator().manual_seed(3)
    for latents in (1, 2, 3, m.config.decoder_history_latents + 2, 20):
        codes = torch.randint(0, cfg.codebook_size, (2, latents, m.num_parts, 6), generator=gen)
        full = m.decode(codes)
        for n in (4, 8):
            last = m.decode_last(codes, n)
            assert last.shape == (2, min(n, 4 * latents), full.shape[-1])
            torch.testing.assert_close(last, full[:, -last.shape[1]:], atol=1e-5, rtol=1e-5)


def test_decode_step_fast_and_full_paths_agree() -> None:
    m = MotionTokenizer(MotionTokenizerConfig(**{**TINY.__dict__, "dec_layers": 2})).eval()
    codes = torch.randint(0, 16, (12, m.num_parts, 6), generator=torch.Generator().manual_seed(4))
    fast, full = m.init_decode_state(), m.init_decode_state()
    for i in range(0, 12, 2):
        a, fast = m.decode_step(fast, codes[i : i + 2])
        b, full = m.decode_step(full, codes[i : i + 2], full=True)
        torch.testing.assert_close(a, b, atol=1e-5, rtol=1e-5)
        assert torch.equal(fast.codes, full.codes) and fast.frames_out == full.frames_out


def test_band_mask_is_cached_per_shape_and_right() -> None:
    a, b = band_mask(7, 3), band_mask(7, 3)
    assert a is b  # built once: the streaming decoder asks for it every step
    i, j = torch.arange(7)[:, None], torch.arange(7)[None, :]
    assert torch.equal(a, (j <= i) & (j > i - 3))


def test_stacked_part_decoders_follow_weight_changes() -> None:
    """The parts' decoders run as one stacked set of kernels; changing a weight (training
    between evaluations) re-stacks them, so the fast path never decodes with stale ones."""
    m = MotionTokenizer(MotionTokenizerConfig(**{**TINY.__dict__, "dec_layers": 2})).eval()
    codes = torch.randint(0, 16, (1, 9, m.num_parts, 6), generator=torch.Generator().manual_seed(8))
    before = m.decode_last(codes, 8)
    assert "_stacked" in m.__dict__  # the stacked path ran
    with torch.no_grad():
        m.codec("hands").dec_frames[0].qkv.weight.mul_(1.5)
        m.codec("upper").dec_in.bias.add_(0.2)
    after = m.decode_last(codes, 8)
    torch.testing.assert_close(after, m.decode(codes)[:, -8:], atol=1e-5, rtol=1e-5)
    assert not torch.allclose(after, before)
    conv = MotionTokenizer(VARIANTS["conv-parts"]).eval()
    conv.decode_last(codes[..., :6], 8)
    assert "_stacked" not in conv.__dict__  # conv blocks decode part by part


def test_streaming_from_cached_block_inputs_equals_batch_and_stacks_sessions() -> None:
    """The stacked decoder steps from each block's cached input rows (`DecodeState.
    block_inputs`), not from the code history: the same frames as decoding everything,
    for streams longer than its look-back, in 1- and 2-latent steps; several sessions
    stepped together (`decode_steps`) get what each gets alone; and a state that has a
    code history but no block inputs (made elsewhere) continues from that history."""
    m = MotionTokenizer(MotionTokenizerConfig(**{**TINY.__dict__, "dec_layers": 2})).eval()
    gen = torch.Generator().manual_seed(11)
    streams = [torch.randint(0, 16, (3 * m.config.decoder_history_latents, m.num_parts, 6),
                             generator=gen) for _ in range(3)]
    for k in (1, 2):
        alone, together = [], [[] for _ in streams]
        states = [m.init_decode_state() for _ in streams]
        for codes in streams:
            st, frames = m.init_decode_state(), []
            for i in range(0, codes.shape[0], k):
                f, st = m.decode_step(st, codes[i : i + k])
                frames.append(f)
            assert st.block_inputs is not None  # the cached path ran
            alone.append(torch.cat(frames))
            torch.testing.assert_close(alone[-1], m.decode(codes[None])[0], atol=1e-5, rtol=1e-5)
        for i in range(0, streams[0].shape[0], k):
            feats, states = m.decode_steps(states, [c[i : i + k] for c in streams])
            for out, f in zip(together, feats, strict=True):
                out.append(f)
        for a, t in zip(alone, together, strict=True):
            torch.testing.assert_close(torch.cat(t), a, atol=1e-6, rtol=1e-6)
    codes = streams[0]
    cut = m.config.decoder_history_latents + 3
    history = DecodeState(codes[cut - m.config.decoder_history_latents : cut], 4 * cut)
    f, _ = m.decode_step(history, codes[cut : cut + 2])
    torch.testing.assert_close(f, m.decode(codes[None])[0, 4 * cut : 4 * cut + 8],
                               atol=1e-5, rtol=1e-5)


def test_streaming_after_a_weight_change_does_not_read_stale_block_inputs() -> None:
    """Block inputs cached with old weights are not reused: after a weight changes (the
    stacked decoder is rebuilt), the next step decodes its code history again."""
    m = MotionTokenizer(MotionTokenizerConfig(**{**TINY.__dict__, "dec_layers": 2})).eval()
    codes = torch.randint(0, 16, (14, m.num_parts, 6), generator=torch.Generator().manual_seed(12))
    state = m.init_decode_state()
    for i in range(0, 12, 2):
        _, state = m.decode_step(state, codes[i : i + 2])
    with torch.no_grad():
        m.codec("lower").dec_latents[0].qkv.weight.mul_(1.3)
    f, after = m.decode_step(state, codes[12:14])
    torch.testing.assert_close(f, m.decode(codes[None])[0, 48:56], atol=1e-5, rtol=1e-5)
    assert after.block_build != state.block_build
