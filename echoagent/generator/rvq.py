"""Residual vector quantization with EMA codebooks and dead-code restarts.

Each layer quantizes what the previous layers left over, so the first layer carries the
coarse content (the exemplar control tokens use only that one) and deeper layers refine
it. Codebooks are not trained by gradient: they follow an exponential moving average of
the vectors assigned to them (VQ-VAE-2 style), which is stable at small batch sizes on
CPU. A code that stops being used is re-seeded from a random vector of the current
batch, so the codebook does not collapse onto a few entries.

    rvq = ResidualVQ(dim=64, codebook_size=512, num_quantizers=6)
    quantized, codes, commit_loss = rvq(x)      # x: (..., 64), codes: (..., 6)
    x_hat = rvq.decode(codes[..., :1])          # coarse reconstruction from layer 0 only
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class VectorQuantizer(nn.Module):
    """One codebook of ``codebook_size`` vectors of size ``dim``."""

    def __init__(
        self,
        dim: int,
        codebook_size: int,
        decay: float = 0.99,
        eps: float = 1e-5,
        dead_threshold: float = 0.5,
    ) -> None:
        super().__init__()
        self.dim = dim
        self.codebook_size = codebook_size
        self.decay = decay
        self.eps = eps
        self.dead_threshold = dead_threshold  # EMA usage below this = a dead code
        self.register_buffer("embed", torch.randn(codebook_size, dim) * 0.1)
        self.register_buffer("ema_count", torch.ones(codebook_size))
        self.register_buffer("ema_sum", self.embed.clone())
        self.register_buffer("initted", torch.zeros((), dtype=torch.bool))

    embed: torch.Tensor
    ema_count: torch.Tensor
    ema_sum: torch.Tensor
    initted: torch.Tensor

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(..., dim) -> (...,) int64 indices of the nearest codes."""
        flat = x.reshape(-1, self.dim)  # (N, D)
        e = self.embed.to(flat.dtype)
        dist = flat.pow(2).sum(1, keepdim=True) - 2 * flat @ e.t() + e.pow(2).sum(1)[None]
        return dist.argmin(dim=1).reshape(x.shape[:-1])

    def decode(self, codes: torch.Tensor) -> torch.Tensor:
        """(...,) int64 -> (..., dim)."""
        return F.embedding(codes, self.embed)

    def _sample_rows(self, flat: torch.Tensor, n: int) -> torch.Tensor:
        idx = torch.randint(0, flat.shape[0], (n,), device=flat.device)
        return flat[idx]

    @torch.no_grad()
    def _update(self, flat: torch.Tensor, codes: torch.Tensor) -> None:
        counts = torch.bincount(codes, minlength=self.codebook_size).to(flat.dtype)  # (K,)
        sums = torch.zeros_like(self.ema_sum).index_add_(0, codes, flat)  # (K, D)
        self.ema_count.mul_(self.decay).add_(counts, alpha=1 - self.decay)
        self.ema_sum.mul_(self.decay).add_(sums, alpha=1 - self.decay)
        n = self.ema_count.sum()
        # Laplace smoothing keeps rarely used codes from dividing by ~0.
        smoothed = (self.ema_count + self.eps) / (n + self.codebook_size * self.eps) * n
        self.embed.copy_(self.ema_sum / smoothed[:, None])
        dead = self.ema_count < self.dead_threshold
        n_dead = int(dead.sum())
        if n_dead:
            fresh = self._sample_rows(flat, n_dead)
            self.embed[dead] = fresh
            self.ema_sum[dead] = fresh
            self.ema_count[dead] = 1.0

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Returns (quantized without straight-through, codes, commitment loss)."""
        flat = x.detach().reshape(-1, self.dim).float()  # (N, D)
        if self.training and not bool(self.initted):
            # Seed the codebook from data: random init would leave most codes dead.
            with torch.no_grad():
                rows = self._sample_rows(flat, self.codebook_size)
                self.embed.copy_(rows)
                self.ema_sum.copy_(rows)
                self.ema_count.fill_(1.0)
                self.initted.fill_(True)
        codes = self.encode(flat).reshape(x.shape[:-1])  # (...)
        quantized = self.decode(codes).to(x.dtype)  # (..., D)
        commit = F.mse_loss(x, quantized.detach())
        if self.training:
            self._update(flat, codes.reshape(-1))
        return quantized, codes, commit


class ResidualVQ(nn.Module):
    """``num_quantizers`` codebooks applied to successive residuals."""

    def __init__(
        self,
        dim: int,
        codebook_size: int,
        num_quantizers: int,
        decay: float = 0.99,
        dead_threshold: float = 0.5,
    ) -> None:
        super().__init__()
        assert num_quantizers >= 1
        self.dim = dim
        self.codebook_size = codebook_size
        self.num_quantizers = num_quantizers
        self.layers = nn.ModuleList(
            VectorQuantizer(dim, codebook_size, decay=decay, dead_threshold=dead_threshold)
            for _ in range(num_quantizers)
        )

    @property
    def quantizers(self) -> list[VectorQuantizer]:
        """The codebooks, first layer first (``self.layers`` typed: torch's ModuleList is
        not generic)."""
        return [q for q in self.layers if isinstance(q, VectorQuantizer)]

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """x (..., dim) -> (quantized (..., dim), codes (..., Q) int64, commit_loss scalar).

        The commitment loss is summed over layers (paper eq. 24). One straight-through
        estimator over the whole stack passes the gradient to ``x`` unscaled.
        """
        residual = x
        total = torch.zeros_like(x)
        codes = []
        commit = x.new_zeros(())
        for layer in self.layers:
            q, c, loss = layer(residual)
            residual = residual - q.detach()
            total = total + q.detach()
            codes.append(c)
            commit = commit + loss
        quantized = x + (total - x).detach()
        return quantized, torch.stack(codes, dim=-1), commit

    @torch.no_grad()
    def encode(self, x: torch.Tensor) -> torch.Tensor:
        """(..., dim) -> (..., Q) int64."""
        residual = x
        codes = []
        for layer in self.quantizers:
            c = layer.encode(residual)
            residual = residual - layer.decode(c).to(residual.dtype)
            codes.append(c)
        return torch.stack(codes, dim=-1)

    def decode(self, codes: torch.Tensor) -> torch.Tensor:
        """(..., q) int64 with q <= Q (the first q layers) -> (..., dim)."""
        q = codes.shape[-1]
        assert 1 <= q <= self.num_quantizers, f"got {q} code layers, have {self.num_quantizers}"
        layers = self.quantizers
        out = layers[0].decode(codes[..., 0])
        for i in range(1, q):
            out = out + layers[i].decode(codes[..., i])
        return out
