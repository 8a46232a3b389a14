"""The generator LM: streaming with the KV cache equals the teacher-forced batch pass."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from echoagent.generator.lm import LMConfig, MotionLM, Sampler, preset
from echoagent.generator.patterns import CodeLayout

LAYOUT = CodeLayout(audio_codebook=32, motion_codebook=16)


def small(pattern: str, **kw: object) -> MotionLM:
    torch.manual_seed(0)
    cfg = LMConfig(
        dim=32, n_layers=2, n_heads=4, n_kv_heads=2, mlp_hidden=48, depth_hidden=32,
        pattern=pattern, layout=LAYOUT, context_latents=3, max_exemplar_latents=4, **kw,
    )
    return MotionLM(cfg).eval()


def random_codes(t: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    audio = rng.integers(0, LAYOUT.audio_codebook, size=(t, 10, 2))
    motion = rng.integers(0, LAYOUT.motion_codebook, size=(t, 6, 3))
    return audio, motion


class Forcing:
    """A 'sampler' that returns given codes in decode order and records the logits."""

    def __init__(self, pattern: str, motion: np.ndarray) -> None:
        self.queue: list[np.ndarray] = []
        for latent in motion:
            if pattern == "parallel":
                self.queue += [latent[q] for q in range(6)]  # (P,) per depth step
            else:
                self.queue += [np.array([c]) for c in latent.reshape(-1)]
        self.logits: list[torch.Tensor] = []

    def __call__(self, logits: torch.Tensor) -> torch.Tensor:
        self.logits.append(logits[0].clone())
        return torch.from_numpy(self.queue.pop(0))[None]


def stream_logits(model: MotionLM, audio: np.ndarray, motion: np.ndarray,
                  exemplar: np.ndarray | None = None, fused: bool = False) -> torch.Tensor:
    cache = model.new_cache(1, max_rollback_steps=2)
    model.set_prefix(cache, 0, model.prefix_kv(exemplar))
    forcing = Forcing(model.cfg.pattern, motion)
    pending = None
    for t in range(len(audio)):
        a = torch.from_numpy(model.pattern.audio_block(audio[t]))[None]
        codes, pending = model.decode_latent(cache, pending, a, forcing, fused=fused)
        assert np.array_equal(codes[0].numpy(), motion[t])
    out = torch.stack(forcing.logits)  # parallel: (T*Q, P, K); flattened: (T*18, 1, K)
    return out.reshape(len(audio), 6, 3, -1)


@pytest.mark.parametrize("fused", [False, True])
@pytest.mark.parametrize("pattern", ["parallel", "flattened"])
@pytest.mark.parametrize("with_exemplar", [False, True])
def test_streaming_equals_batch(pattern: str, with_exemplar: bool, fused: bool) -> None:
    """Both the reference ops and the fused inference path (`fused=True`)."""
    model = small(pattern)
    t = 8  # longer than the 3-latent window: the sliding window is exercised
    audio, motion = random_codes(t)
    exemplar = np.random.default_rng(5).integers(0, 16, size=(3, 3)) if with_exemplar else None
    ids = torch.from_numpy(model.pattern.build(audio, motion))[None]
    prefix_ids = prefix_mask = None
    if exemplar is not None:
        prefix_ids = torch.from_numpy(model.pattern.prefix(exemplar))[None]
        prefix_mask = torch.ones(prefix_ids.shape[:2], dtype=torch.bool)
    with torch.no_grad():
        batch = model(ids, torch.from_numpy(motion)[None], prefix_ids, prefix_mask)[0]
    stream = stream_logits(model, audio, motion, exemplar, fused=fused)
    torch.testing.assert_close(stream, batch, atol=2e-5, rtol=1e-4)


def test_wide_rotary_tables_rotate_bit_for_bit_like_the_reference() -> None:
    from echoagent.generator.lm import Rope

    rope = Rope(16, 10_000.0)
    cs = rope.angles(torch.tensor([[0, 5, 123_456_789]]))
    x = torch.randn(1, 3, 4, 16, generator=torch.Generator().manual_seed(0))
    assert torch.equal(Rope.apply_wide(x, Rope.widen(cs)), Rope.apply(x, cs))


@pytest.mark.parametrize("pattern", ["parallel", "flattened"])
def test_fused_path_samples_the_same_codes(pattern: str) -> None:
    """Seeded sampling through the fused path draws the codes the reference ops draw (its
    logits differ only in the last bits)."""
    model = small(pattern)
    audio, _ = random_codes(6, seed=2)
    out = {}
    for fused in (False, True):
        cache, pending, codes = model.new_cache(1, max_rollback_steps=2), None, []
        sampler = Sampler([torch.Generator().manual_seed(7)], temperature=1.0, top_k=0)
        for t in range(len(audio)):
            a = torch.from_numpy(model.pattern.audio_block(audio[t]))[None]
            c, pending = model.decode_latent(cache, pending, a, sampler, fused=fused)
            codes.append(c[0].numpy())
        out[fused] = np.stack(codes)
    assert np.array_equal(out[False], out[True])


@pytest.mark.parametrize("pattern", ["parallel", "flattened"])
def test_outputs_do_not_depend_on_future_audio(pattern: str) -> None:
    model = small(pattern)
    audio, motion = random_codes(6)
    audio2 = audio.copy()
    audio2[4:] = (audio2[4:] + 7) % LAYOUT.audio_codebook
    tgt = torch.from_numpy(motion)[None]
    with torch.no_grad():
        a = model(torch.from_numpy(model.pattern.build(audio, motion))[None], tgt)[0]
        b = model(torch.from_numpy(model.pattern.build(audio2, motion))[None], tgt)[0]
    torch.testing.assert_close(a[:4], b[:4])  # the past is unchanged ...
    assert not torch.allclose(a[4], b[4])  # ... and the audio does matter


def test_window_limits_context() -> None:
    """A change more than `context_latents` back cannot reach layer-1 keys directly; with
    2 layers it can reach at most 2 windows back, so 3 windows back is invisible."""
    model = small("parallel")
    audio, motion = random_codes(12)
    audio2 = audio.copy()
    audio2[0] = (audio2[0] + 1) % LAYOUT.audio_codebook
    tgt = torch.from_numpy(motion)[None]
    with torch.no_grad():
        a = model(torch.from_numpy(model.pattern.build(audio, motion))[None], tgt)[0]
        b = model(torch.from_numpy(model.pattern.build(audio2, motion))[None], tgt)[0]
    assert not torch.allclose(a[0], b[0])
    torch.testing.assert_close(a[7:], b[7:])


def test_hierarchical_loss_weights_decay() -> None:
    model = small("parallel", loss_decay=0.5)
    w = model.layer_weights
    assert torch.all(w[1:] < w[:-1])
    assert float(w.mean()) == pytest.approx(1.0)


def test_sampler_temperature_zero_is_argmax_and_seeded() -> None:
    logits = torch.randn(2, 3, 50)
    s0 = Sampler([torch.Generator().manual_seed(1)] * 2, 0.0, 0)
    assert torch.equal(s0(logits), logits.argmax(-1))

    def draw(seed: int) -> torch.Tensor:
        gens = [torch.Generator().manual_seed(seed), torch.Generator().manual_seed(seed + 1)]
        return Sampler(gens, 1.0, 5)(logits)

    assert torch.equal(draw(3), draw(3))
    top5 = torch.topk(logits, 5, dim=-1).indices
    assert bool((draw(4)[..., None] == top5).any(-1).all())


@pytest.mark.parametrize(("rows", "top_k"), [(1, 0), (3, 0), (2, 7)])
def test_fast_draw_is_multinomials_draw(rows: int, top_k: int) -> None:
    """`Sampler(fast=True)` writes out `torch.multinomial`'s draw: the same codes and the
    same generator states afterwards, call after call (one generator per row), and the
    same clear error for non-finite logits."""
    logits = torch.randn(40, rows, 3, 64, generator=torch.Generator().manual_seed(2)) * 3

    def run(fast: bool) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
        gens = [torch.Generator().manual_seed(10 + r) for r in range(rows)]
        sampler = Sampler(gens, 0.7, top_k, fast=fast)
        return [sampler(x) for x in logits], [g.get_state() for g in gens]

    (slow, slow_state), (fast, fast_state) = run(False), run(True)
    assert all(torch.equal(a, b) for a, b in zip(slow, fast, strict=True))
    assert all(torch.equal(a, b) for a, b in zip(slow_state, fast_state, strict=True))
    bad = logits[0].clone()
    bad[0, 1, 5] = float("nan")
    with pytest.raises(ValueError, match="not finite"):
        Sampler([torch.Generator()] * rows, 0.7, top_k, fast=True)(bad)


def test_fast_plan_rotary_blocks_equal_the_tables_made_per_prefill() -> None:
    """The fused path slices its rotary tables from blocks made for `ROPE_BLOCK`
    positions at once: the same values bit for bit as making them per prefill, at block
    edges, across two blocks, far into a stream, and for sessions taking turns."""
    from echoagent.generator.lm import ROPE_BLOCK, Rope

    model = small("parallel")
    plan = model.fast_plan()
    starts = [0, 5, ROPE_BLOCK - 2, ROPE_BLOCK - 1, ROPE_BLOCK, 40 * ROPE_BLOCK + 7,
              123_456_789, 3, 123_456_790]
    for start in starts:
        got = plan.rope_wide(model.rope, start, 2)
        want = Rope.widen(model.rope.angles(torch.arange(start, start + 2)[None]))
        assert torch.equal(got[0], want[0]) and torch.equal(got[1], want[1])


def test_fast_plan_follows_weight_updates() -> None:
    """The fused path runs on weights gathered once (`FastPlan`); an optimizer step or
    `load_state_dict` between fused decodes (as alignment training does between its
    rollouts) rebuilds them, so the fused path never reads stale weights."""
    model = small("parallel")
    audio, motion = random_codes(4, seed=3)

    def both() -> tuple[torch.Tensor, torch.Tensor]:
        return (stream_logits(model, audio, motion, fused=True),
                stream_logits(model, audio, motion, fused=False))

    fused, ref = both()
    torch.testing.assert_close(fused, ref, atol=2e-5, rtol=1e-4)
    opt = torch.optim.SGD(model.parameters(), lr=0.5)
    ids = torch.from_numpy(model.pattern.build(audio, motion))[None]
    loss, _ = model.loss(model(ids, torch.from_numpy(motion)[None]), torch.from_numpy(motion)[None])
    loss.backward()
    opt.step()
    stepped, ref = both()
    assert not torch.allclose(stepped, fused)
    torch.testing.assert_close(stepped, ref, atol=2e-5, rtol=1e-4)
    state = {k: torch.zeros_like(v) if k.endswith("heads") else v
             for k, v in model.state_dict().items()}
    model.load_state_dict(state)
    zeroed, _ = both()
    assert torch.equal(zeroed, torch.zeros_like(zeroed))  # zero heads: zero logits


def test_presets() -> None:
    paper = preset("paper")
    assert (paper.dim, paper.n_layers, paper.n_heads, paper.n_kv_heads, paper.mlp_hidden) == (
        896, 24, 14, 2, 4864)
    tiny = MotionLM(preset("tiny"))
    assert tiny.num_params() < 20_000_000
    cfg = LMConfig.from_dict(preset("tiny", pattern="flattened").to_dict())
    assert cfg.pattern == "flattened" and isinstance(cfg.layout, CodeLayout)
    with pytest.raises(ValueError):
        preset("huge")


@pytest.mark.parametrize("pattern", ["parallel", "flattened"])
def test_exemplar_sent_mid_stream_equals_training_visibility(pattern: str) -> None:
    """Setting the prefix at latent 3 of a stream equals the batch pass whose prefix is
    visible from latent 3 on (how exemplar episodes are trained)."""
    model = small(pattern)
    t, onset = 6, 3
    audio, motion = random_codes(t, seed=2)
    ex = np.random.default_rng(8).integers(0, 16, size=(2, 3))
    pids = torch.from_numpy(model.pattern.prefix(ex))[None]
    pmask = torch.ones(pids.shape[:2], dtype=torch.bool)
    vis = torch.zeros(1, t, dtype=torch.bool)
    vis[:, onset:] = True
    ids = torch.from_numpy(model.pattern.build(audio, motion))[None]
    with torch.no_grad():
        batch = model(ids, torch.from_numpy(motion)[None], pids, pmask, vis)[0]
    cache = model.new_cache(1)
    forcing = Forcing(pattern, motion)
    pending = None
    for i in range(t):
        if i == onset:
            model.set_prefix(cache, 0, model.prefix_kv(ex))
        a = torch.from_numpy(model.pattern.audio_block(audio[i]))[None]
        _, pending = model.decode_latent(cache, pending, a, forcing)
    stream = torch.stack(forcing.logits).reshape(t, 6, 3, -1)
    torch.testing.assert_close(stream, batch, atol=2e-5, rtol=1e-4)
