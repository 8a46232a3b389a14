"""Residual VQ: shapes, encode/decode consistency, EMA learning, dead-code restarts."""

from __future__ import annotations

import torch

from echoagent.generator.rvq import ResidualVQ, VectorQuantizer


def _clusters(n: int, k: int, dim: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    centres = torch.randn(k, dim, generator=g) * 3
    idx = torch.randint(0, k, (n,), generator=g)
    return centres[idx] + 0.05 * torch.randn(n, dim, generator=g)


def test_shapes_and_partial_decode() -> None:
    torch.manual_seed(0)
    rvq = ResidualVQ(dim=8, codebook_size=16, num_quantizers=4)
    x = torch.randn(2, 5, 8)
    q, codes, commit = rvq(x)
    assert q.shape == x.shape
    assert codes.shape == (2, 5, 4) and codes.dtype == torch.long
    assert commit.ndim == 0 and commit >= 0
    assert int(codes.max()) < 16
    assert rvq.decode(codes[..., :1]).shape == x.shape


def test_eval_forward_matches_encode_decode() -> None:
    torch.manual_seed(0)
    rvq = ResidualVQ(dim=6, codebook_size=32, num_quantizers=3)
    x = torch.randn(200, 6)
    rvq.train()
    for _ in range(5):
        rvq(x)
    rvq.eval()
    q, codes, _ = rvq(x)
    assert torch.equal(codes, rvq.encode(x))
    torch.testing.assert_close(q, rvq.decode(codes))


def test_gradient_passes_straight_through_unscaled() -> None:
    rvq = ResidualVQ(dim=4, codebook_size=8, num_quantizers=3)
    x = torch.randn(10, 4, requires_grad=True)
    q, _, _ = rvq(x)
    q.sum().backward()
    assert x.grad is not None
    torch.testing.assert_close(x.grad, torch.ones_like(x))


def test_more_layers_reconstruct_better() -> None:
    torch.manual_seed(1)
    rvq = ResidualVQ(dim=8, codebook_size=32, num_quantizers=4)
    x = torch.randn(2000, 8)
    for _ in range(30):
        rvq(x)
    rvq.eval()
    codes = rvq.encode(x)
    errs = [float((rvq.decode(codes[..., :q]) - x).pow(2).mean()) for q in range(1, 5)]
    assert all(a > b for a, b in zip(errs, errs[1:], strict=False)), errs


def test_ema_codebook_learns_clusters() -> None:
    torch.manual_seed(1)
    x = _clusters(4000, 8, 4, seed=1)
    vq = VectorQuantizer(4, 16, decay=0.8)
    before = None
    for i in range(40):
        q, _, _ = vq(x)
        if i == 0:
            before = float((q - x).pow(2).mean())
    vq.eval()
    after = float((vq.decode(vq.encode(x)) - x).pow(2).mean())
    assert before is not None and after < 0.1 * before
    assert after < 0.01  # the within-cluster noise variance is 0.0025


def test_dead_codes_are_restarted_from_data() -> None:
    torch.manual_seed(3)
    vq = VectorQuantizer(2, 16, decay=0.5, dead_threshold=0.5)
    x = _clusters(512, 16, 2, seed=5)
    vq(x)  # initialise from data
    with torch.no_grad():
        vq.embed[:8] = 1e3  # push half the codebook far away: those codes go unused
        vq.ema_sum[:8] = vq.embed[:8] * vq.ema_count[:8, None]
    for _ in range(10):
        vq(x)
    assert float(vq.embed.abs().max()) < 100.0
    used = vq.encode(x).unique().numel()
    assert used >= 12
