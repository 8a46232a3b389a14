"""The causal motion tokenizer: 30 fps motion features -> 7.5 Hz RVQ tokens per body part.

The paper's design (Sec. 3.1, Fig. 3) at CPU size. Each body part (upper body, lower
body with the root motion, hands) has its own encoder, residual VQ (6 layers) and
decoder:

    features (B, T, D) ─normalise─▶ part columns (B, T, D_p) ─Linear─▶ (B, T, C)
      ─▶ causal attention blocks (mask: the past `window` frames, RoPE)
      ─▶ dual-path 4x downsampling (mean-pool branch + frame-concat MLP branch, summed)
      ─▶ causal attention blocks at 7.5 Hz (window // 4 latents) ─▶ latent (B, T/4, L)
      ─▶ RVQ (6 x 512) ─▶ codes (B, T/4, 6)
    decoder: latent blocks ─▶ dual-path 4x upsampling (replication + channel-expansion
      MLP) ─▶ frame-rate blocks ─▶ part features; parts are scattered back into D columns.

Latent ``j`` depends only on frames ``<= 4j + 3``; decoded frame ``4j + k`` only on
latents ``<= j``. Every block only looks a bounded distance back (the look-back window),
so streaming keeps a short history of inputs and recomputes over it: exactly the batch
result for the new positions, with no cache invalidation logic.

``arch="conv"`` swaps the attention blocks for causal dilated convolutions (Table 1's
causal-conv baseline, same RVQ, same losses); ``parts=("all",)`` uses one codebook stack
over all features (the "no body parts" variant).
"""

from __future__ import annotations

import functools
import itertools
import threading
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt
import torch
import torch.nn.functional as F
from torch import nn

from echoagent.generator.rvq import ResidualVQ
from echoagent.generator.weight_version import WeightsVersion

if TYPE_CHECKING:
    from echoagent.motion.clip import MotionClip

BODY_PARTS = ("upper", "lower", "hands")


@dataclass(frozen=True)
class MotionTokenizerConfig:
    feature_dim: int = 316
    parts: tuple[str, ...] = BODY_PARTS  # or ("all",): one codebook stack for everything
    arch: str = "attention"  # "attention" (the paper) or "conv" (causal-conv baseline)
    dim: int = 96  # channels of every block
    heads: int = 4
    enc_layers: int = 2  # frame-rate blocks before downsampling
    lat_layers: int = 1  # 7.5 Hz blocks after downsampling (and before upsampling)
    dec_layers: int = 2  # frame-rate blocks after upsampling
    window: int = 16  # look-back p in frames (latent-rate blocks use window // downsample)
    downsample: int = 4  # 30 fps -> 7.5 Hz
    latent_dim: int = 64
    codebook_size: int = 512
    num_quantizers: int = 6
    conv_kernel: int = 3  # "conv" arch: kernel of the dilated causal convs
    mlp_ratio: int = 2
    dual_path: bool = True  # False (ablation): mean-pool down / replicate up, no MLP branch
    part_dims: dict[str, int] = field(default_factory=dict)  # filled from the feature layout

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["parts"] = list(self.parts)
        return d

    @staticmethod
    def from_dict(d: dict[str, Any]) -> MotionTokenizerConfig:
        d = dict(d)
        d["parts"] = tuple(d["parts"])
        return MotionTokenizerConfig(**d)

    @property
    def latent_window(self) -> int:
        return max(1, self.window // self.downsample)

    def _lookback(self, n_layers: int, window: int) -> int:
        if self.arch == "attention":
            return n_layers * (window - 1)
        return sum((self.conv_kernel - 1) * 2**i for i in range(n_layers))

    @property
    def encoder_history_frames(self) -> int:
        """Past frames (a multiple of `downsample`) a new chunk's codes depend on."""
        f = self._lookback(self.enc_layers, self.window)
        f += self.downsample * self._lookback(self.lat_layers, self.latent_window)
        return -(-f // self.downsample) * self.downsample

    @property
    def decoder_history_latents(self) -> int:
        """Past latents a new latent's decoded frames depend on."""
        frames = self._lookback(self.dec_layers, self.window)
        return self._lookback(self.lat_layers, self.latent_window) + -(-frames // self.downsample)


def default_part_indices(feature_dim: int, parts: tuple[str, ...]) -> dict[str, list[int]]:
    """Column indices of each part, from `echoagent.motion.features` (or all columns)."""
    if parts == ("all",):
        return {"all": list(range(feature_dim))}
    from echoagent.motion.features import PART_FEATURE_INDICES

    return {p: [int(i) for i in PART_FEATURE_INDICES[p]] for p in parts}


# --- blocks -----------------------------------------------------------------------------
@functools.lru_cache(maxsize=64)
def _rope_table(t: int, half: int, device: torch.device, dtype: torch.dtype
                ) -> tuple[torch.Tensor, torch.Tensor]:
    """cos, sin (T, half) of `_rope`, computed once per shape (the streaming decoder asks
    for the same few lengths every step; rebuilding them was a third of its kernels).
    Normal tensors even when first asked for in inference mode (the streaming engine):
    training reads the same cache and autograd cannot save inference tensors."""
    with torch.inference_mode(False):
        freqs = 1.0 / (10000.0 ** (torch.arange(half, dtype=torch.float32, device=device) / half))
        ang = torch.arange(t, dtype=torch.float32, device=device)[:, None] * freqs[None]  # (T, half)
        return ang.cos().to(dtype), ang.sin().to(dtype)


def _rope(x: torch.Tensor) -> torch.Tensor:
    """Rotary position embedding over the time axis of x (B, H, T, Dh): relative, so a
    block's output does not depend on where the sequence started (needed for streaming)."""
    t, dh = x.shape[-2], x.shape[-1]
    half = dh // 2
    cos, sin = _rope_table(t, half, x.device, x.dtype)
    x1, x2 = x[..., :half], x[..., half : 2 * half]
    return torch.cat([x1 * cos - x2 * sin, x1 * sin + x2 * cos, x[..., 2 * half :]], dim=-1)


@functools.lru_cache(maxsize=64)
def _rope_pair_table(t: int, dh: int, device: torch.device, dtype: torch.dtype
                     ) -> tuple[torch.Tensor, torch.Tensor]:
    """[cos, cos] and [-sin, sin] (T, 1, 1, Dh) for `_rope_pair` (cached like `_rope_table`)."""
    cos, sin = _rope_table(t, dh // 2, device, dtype)
    with torch.inference_mode(False):
        return (torch.cat([cos, cos], -1)[:, None, None],
                torch.cat([-sin, sin], -1)[:, None, None])


def _rope_pair(x: torch.Tensor) -> torch.Tensor:
    """`_rope` of queries and keys together, x (N, T, 2, H, Dh) with Dh even, in a third of
    its kernels and bit for bit the same: x1 cos + x2 (-sin) is x1 cos - x2 sin exactly,
    and the second half's sum only swaps its terms."""
    cos2, sin2 = _rope_pair_table(x.shape[1], x.shape[-1], x.device, x.dtype)
    x1, x2 = x.chunk(2, dim=-1)
    return x * cos2 + torch.cat([x2, x1], dim=-1) * sin2


@functools.lru_cache(maxsize=64)
def _band_mask(t: int, window: int, device: torch.device | None) -> torch.Tensor:
    with torch.inference_mode(False):  # shared with training, like `_rope_table`
        i = torch.arange(t, device=device)[:, None]
        j = torch.arange(t, device=device)[None, :]
        return (j <= i) & (j > i - window)


def band_mask(t: int, window: int, device: torch.device | None = None) -> torch.Tensor:
    """(T, T) bool, True where query i may attend key j: i - window < j <= i (cached per
    shape: callers must not modify it)."""
    return _band_mask(t, window, device)


class AttentionBlock(nn.Module):
    """Pre-norm transformer block with look-back-limited causal self-attention."""

    def __init__(self, dim: int, heads: int, window: int, mlp_ratio: int) -> None:
        super().__init__()
        assert dim % heads == 0
        self.heads = heads
        self.window = window
        self.norm1 = nn.LayerNorm(dim)
        self.qkv = nn.Linear(dim, 3 * dim)
        self.out = nn.Linear(dim, dim)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = nn.Sequential(
            nn.Linear(dim, mlp_ratio * dim), nn.GELU(), nn.Linear(mlp_ratio * dim, dim)
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape  # (B, T, C)
        q, k, v = self.qkv(self.norm1(x)).view(b, t, 3, self.heads, c // self.heads).unbind(2)
        q, k, v = (z.transpose(1, 2) for z in (q, k, v))  # (B, H, T, Dh)
        q, k = _rope(q), _rope(k)
        mask = band_mask(t, self.window, x.device)
        y = F.scaled_dot_product_attention(q, k, v, attn_mask=mask)  # (B, H, T, Dh)
        x = x + self.out(y.transpose(1, 2).reshape(b, t, c))
        result: torch.Tensor = x + self.mlp(self.norm2(x))
        return result

    def forward_last(self, x: torch.Tensor, n: int) -> torch.Tensor:
        """`forward`'s last ``n`` positions only: (B, T, C) -> (B, n, C). Keys and values
        still come from all of x; queries, the output projection and the MLP run on n rows
        (the streaming decoder needs 8 new frames, not the whole recomputed history)."""
        b, t, c = x.shape
        n = min(n, t)
        q, k, v = self.qkv(self.norm1(x)).view(b, t, 3, self.heads, c // self.heads).unbind(2)
        q, k, v = (z.transpose(1, 2) for z in (q, k, v))  # (B, H, T, Dh)
        q, k = _rope(q)[:, :, t - n :], _rope(k)
        mask = band_mask(t, self.window, x.device)[t - n :]
        y = F.scaled_dot_product_attention(q, k, v, attn_mask=mask)  # (B, H, n, Dh)
        xt = x[:, t - n :] + self.out(y.transpose(1, 2).reshape(b, n, c))
        result: torch.Tensor = xt + self.mlp(self.norm2(xt))
        return result


class ConvBlock(nn.Module):
    """Causal dilated conv residual block (the causal-conv baseline)."""

    def __init__(self, dim: int, kernel: int, dilation: int, mlp_ratio: int) -> None:
        super().__init__()
        self.pad = (kernel - 1) * dilation
        self.norm = nn.LayerNorm(dim)
        self.conv = nn.Conv1d(dim, mlp_ratio * dim, kernel, dilation=dilation)
        self.proj = nn.Linear(mlp_ratio * dim, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        h = F.pad(self.norm(x).transpose(1, 2), (self.pad, 0))  # (B, C, pad + T)
        h = F.gelu(self.conv(h)).transpose(1, 2)  # (B, T, mlp*C)
        result: torch.Tensor = x + self.proj(h)
        return result


def _blocks(cfg: MotionTokenizerConfig, n: int, window: int) -> nn.Sequential:
    if cfg.arch == "attention":
        return nn.Sequential(
            *(AttentionBlock(cfg.dim, cfg.heads, window, cfg.mlp_ratio) for _ in range(n))
        )
    if cfg.arch == "conv":
        return nn.Sequential(
            *(ConvBlock(cfg.dim, cfg.conv_kernel, 2**i, cfg.mlp_ratio) for i in range(n))
        )
    raise ValueError(f"unknown motion tokenizer arch {cfg.arch!r} (attention, conv)")


class DualPathDown(nn.Module):
    """(B, T, C) -> (B, T/f, C): mean-pool branch + frame-concat MLP branch (DC-AE style)."""

    def __init__(self, dim: int, factor: int, dual: bool = True) -> None:
        super().__init__()
        self.factor = factor
        self.pool_proj = nn.Linear(dim, dim)
        self.concat_mlp = nn.Sequential(
            nn.Linear(factor * dim, dim), nn.GELU(), nn.Linear(dim, dim)
        ) if dual else None

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape
        groups = x.reshape(b, t // self.factor, self.factor, c)  # (B, T/f, f, C)
        pooled: torch.Tensor = self.pool_proj(groups.mean(dim=2))
        if self.concat_mlp is None:
            return pooled
        concat: torch.Tensor = self.concat_mlp(groups.reshape(b, t // self.factor, self.factor * c))
        return pooled + concat


class DualPathUp(nn.Module):
    """(B, T', C) -> (B, T' f, C): temporal replication + channel-expansion MLP."""

    def __init__(self, dim: int, factor: int, dual: bool = True) -> None:
        super().__init__()
        self.factor = factor
        self.rep_proj = nn.Linear(dim, dim)
        self.expand_mlp = nn.Sequential(
            nn.Linear(dim, dim), nn.GELU(), nn.Linear(dim, factor * dim)
        ) if dual else None

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape
        rep: torch.Tensor = self.rep_proj(x).repeat_interleave(self.factor, dim=1)  # (B, T f, C)
        if self.expand_mlp is None:
            return rep
        exp: torch.Tensor = self.expand_mlp(x).reshape(b, t * self.factor, c)
        return rep + exp


class PartCodec(nn.Module):
    """Encoder, RVQ and decoder of one body part."""

    def __init__(self, cfg: MotionTokenizerConfig, in_dim: int) -> None:
        super().__init__()
        self.enc_in = nn.Linear(in_dim, cfg.dim)
        self.enc_frames = _blocks(cfg, cfg.enc_layers, cfg.window)
        self.down = DualPathDown(cfg.dim, cfg.downsample, cfg.dual_path)
        self.enc_latents = _blocks(cfg, cfg.lat_layers, cfg.latent_window)
        self.enc_out = nn.Sequential(nn.LayerNorm(cfg.dim), nn.Linear(cfg.dim, cfg.latent_dim))
        self.rvq = ResidualVQ(cfg.latent_dim, cfg.codebook_size, cfg.num_quantizers)
        self.dec_in = nn.Linear(cfg.latent_dim, cfg.dim)
        self.dec_latents = _blocks(cfg, cfg.lat_layers, cfg.latent_window)
        self.up = DualPathUp(cfg.dim, cfg.downsample, cfg.dual_path)
        self.dec_frames = _blocks(cfg, cfg.dec_layers, cfg.window)
        self.dec_out = nn.Sequential(nn.LayerNorm(cfg.dim), nn.Linear(cfg.dim, in_dim))

    def encode_latent(self, x: torch.Tensor) -> torch.Tensor:
        """(B, T, D_p) normalised part features -> (B, T/4, L)."""
        h = self.enc_frames(self.enc_in(x))
        result: torch.Tensor = self.enc_out(self.enc_latents(self.down(h)))
        return result

    def decode_latent(self, z: torch.Tensor) -> torch.Tensor:
        """(B, T/4, L) quantized latent -> (B, T, D_p) normalised part features."""
        h = self.up(self.dec_latents(self.dec_in(z)))
        result: torch.Tensor = self.dec_out(self.dec_frames(h))
        return result

    def decode_last(self, z: torch.Tensor, n_frames: int) -> torch.Tensor:
        """`decode_latent`'s last ``n_frames`` frames, computing only what they depend on:
        each frame-rate attention block produces just the rows the blocks after it read
        (``window - 1`` more per later block) from the rows it itself reads. Equal to the
        full decode up to float rounding (rotary angles start at another offset)."""
        h = self.up(self.dec_latents(self.dec_in(z)))
        blocks = list(self.dec_frames)
        if not all(isinstance(blk, AttentionBlock) for blk in blocks):
            full: torch.Tensor = self.dec_out(self.dec_frames(h))
            return full[:, -n_frames:]  # conv blocks: no saving
        for i, blk in enumerate(blocks):
            assert isinstance(blk, AttentionBlock)
            need = n_frames + (len(blocks) - 1 - i) * (blk.window - 1)  # rows made here
            h = blk.forward_last(h[:, max(0, h.shape[1] - need - blk.window + 1) :], need)
        result: torch.Tensor = self.dec_out(h[:, -n_frames:])
        return result


_BUILDS = itertools.count()
# Sessions step from several threads; one build at a time, so they all share it (a
# state's block inputs are reused only by the build that made them).
_BUILD_LOCK = threading.Lock()


class _StackedDecoder:
    """The streaming decoders of all body parts as one set of batched kernels: every
    part has the same block shapes, so each linear layer of the three parts becomes one
    `baddbmm` over stacked weights, each attention one kernel over parts x batch. Same
    function as `PartCodec.decode_last` per part, up to float rounding (tested); a third
    of its kernels, which is what the streaming decoder's time is made of (small
    matmuls: docs/benchmarks.md). Weights are stacked once and re-stacked when any
    parameter changes (training between evaluations)."""

    def __init__(self, codecs: list[PartCodec]) -> None:
        self.codecs = codecs
        self.build = next(_BUILDS)  # which build made a state's block inputs
        # What decoding reads: not the encoders, nor the codebooks' running statistics.
        self.version = WeightsVersion(*(mod for c in codecs for mod in (
            c.dec_in, c.dec_latents, c.up, c.dec_frames, c.dec_out)),
            *(q for c in codecs for q in c.rvq.quantizers), buffers=("embed",))

        def lin(mods: list[nn.Module]) -> tuple[torch.Tensor, torch.Tensor]:
            lins = [m for m in mods if isinstance(m, nn.Linear) and m.bias is not None]
            assert len(lins) == len(mods)
            w = torch.stack([m.weight.detach().t() for m in lins]).contiguous()  # (P, in, out)
            b = torch.stack([m.bias.detach() for m in lins if m.bias is not None])[:, None]
            return w, b.contiguous()

        def norm_lin(norms: list[nn.Module], mods: list[nn.Module]
                     ) -> tuple[torch.Tensor, torch.Tensor, float]:
            """A LayerNorm's affine folded into the linear layer after it: one kernel
            fewer each (the same function up to float rounding)."""
            lns = [m for m in norms if isinstance(m, nn.LayerNorm)]
            assert len(lns) == len(norms)
            w, b = lin(mods)  # (P, in, out), (P, 1, out)
            scale = torch.stack([m.weight.detach() for m in lns])  # (P, in)
            shift = torch.stack([m.bias.detach() for m in lns])[:, None]  # (P, 1, in)
            return (scale[:, :, None] * w).contiguous(), torch.baddbmm(b, shift, w), float(lns[0].eps)

        def block(mods: list[nn.Module]) -> dict[str, Any]:
            blocks = [m for m in mods if isinstance(m, AttentionBlock)]
            assert len(blocks) == len(mods)
            return {"heads": blocks[0].heads, "window": blocks[0].window,
                    "dim": blocks[0].qkv.in_features,
                    "qkv": norm_lin([b.norm1 for b in blocks], [b.qkv for b in blocks]),
                    "out": lin([b.out for b in blocks]),
                    "fc1": norm_lin([b.norm2 for b in blocks], [b.mlp[0] for b in blocks]),
                    "fc2": lin([b.mlp[2] for b in blocks])}

        def expand(u: DualPathUp, i: int) -> nn.Module:
            assert u.expand_mlp is not None
            return u.expand_mlp[i]

        self.dec_in = lin([c.dec_in for c in codecs])
        self.latent_blocks = [block([c.dec_latents[i] for c in codecs])
                              for i in range(len(codecs[0].dec_latents))]
        up = [c.up for c in codecs]
        self.factor = up[0].factor
        self.rep = lin([u.rep_proj for u in up])
        self.exp1 = lin([expand(u, 0) for u in up])
        self.exp2 = lin([expand(u, 2) for u in up])
        self.frame_blocks = [block([c.dec_frames[i] for c in codecs])
                             for i in range(len(codecs[0].dec_frames))]
        # Every part's RVQ codebooks as one table: one embedding lookup for all codes.
        books = torch.stack([torch.stack([q.embed.detach() for q in c.rvq.quantizers])
                             for c in codecs])  # (P, Q, K, L)
        n_parts, n_layers, size, _ = books.shape
        self.codebook = books.reshape(n_parts * n_layers * size, -1)
        self.code_offsets = (torch.arange(n_parts * n_layers, device=books.device)
                             * size).view(n_parts, n_layers)

    def quantized(self, codes: torch.Tensor) -> torch.Tensor:
        """codes (B, T', P, q), q <= Q -> every part's summed RVQ vectors (P, B, T', L):
        `ResidualVQ.decode` per part, bit for bit (the layers add up in the same order)."""
        q = codes.shape[-1]
        assert 1 <= q <= self.code_offsets.shape[1], f"got {q} code layers"
        z = F.embedding(codes + self.code_offsets[:, :q], self.codebook).sum(-2)
        return z.permute(2, 0, 1, 3)

    def serves(self, codecs: list[PartCodec]) -> bool:
        """Built from these codecs, and none of their weights has changed since."""
        return (len(codecs) == len(self.codecs)
                and all(a is b for a, b in zip(codecs, self.codecs, strict=True))
                and self.version.current())

    @staticmethod
    def eligible(codecs: list[PartCodec]) -> bool:
        return len(codecs) > 1 and all(
            c.up.expand_mlp is not None
            and all(isinstance(b, AttentionBlock) and (b.qkv.in_features // b.heads) % 2 == 0
                    for b in (*c.dec_latents, *c.dec_frames))  # `_rope_pair`: even heads
            for c in codecs)

    @staticmethod
    def _linear(x: torch.Tensor, wb: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        p, b, t, _ = x.shape  # (P, B, T, C_in) -> (P, B, T, C_out)
        return torch.baddbmm(wb[1], x.reshape(p, b * t, -1), wb[0]).view(p, b, t, -1)

    @classmethod
    def _norm_linear(cls, x: torch.Tensor, wbe: tuple[torch.Tensor, torch.Tensor, float]
                     ) -> torch.Tensor:
        """LayerNorm then a linear layer, the norm's affine folded into the linear's."""
        w, b, eps = wbe
        return cls._linear(F.layer_norm(x, (x.shape[-1],), eps=eps), (w, b))

    def _block(self, x: torch.Tensor, blk: dict[str, Any], n: int) -> torch.Tensor:
        """`AttentionBlock.forward_last` for all parts: (P, B, T, C) -> (P, B, n, C)."""
        p, b, t, c = x.shape
        n = min(n, t)
        h = blk["heads"]
        qkv = self._norm_linear(x, blk["qkv"]).view(p * b, t, 3, h, c // h)
        qk = _rope_pair(qkv[:, :, :2])  # (P B, T, 2, H, Dh)
        q = qk[:, t - n :, 0].transpose(1, 2)  # (P B, H, n, Dh)
        k, v = qk[:, :, 1].transpose(1, 2), qkv[:, :, 2].transpose(1, 2)
        mask = band_mask(t, blk["window"], x.device)[t - n :]
        y = F.scaled_dot_product_attention(q, k, v, attn_mask=mask)  # (P B, H, n, Dh)
        xt = x[:, :, t - n :] + self._linear(y.transpose(1, 2).reshape(p, b, n, c), blk["out"])
        m = self._linear(F.gelu(self._norm_linear(xt, blk["fc1"])), blk["fc2"])
        return xt + m

    def _upsample(self, x: torch.Tensor) -> torch.Tensor:
        """`DualPathUp` for all parts: latents (P, B, T', C) -> frames (P, B, T' f, C)."""
        p, b, t, c = x.shape
        rep = self._linear(x, self.rep).repeat_interleave(self.factor, dim=2)
        exp = self._linear(F.gelu(self._linear(x, self.exp1)), self.exp2)
        return rep + exp.reshape(p, b, t * self.factor, c)

    def step(self, z: torch.Tensor, inputs: tuple[torch.Tensor, ...] | None
             ) -> tuple[list[torch.Tensor], tuple[torch.Tensor, ...]]:
        """The new latents' frames from every block's cached input rows: quantized new
        latents (P, B, n, L) and the last ``window - 1`` input rows of each block (latent
        blocks, then frame blocks; None at the start) -> per part (B, 4 n, D_p) and the
        blocks' inputs after this step.

        Each block's output row depends only on its last ``window`` input rows, so the
        history is kept where each block reads it and no history row is computed again
        (`decode_last` recomputes the rows the blocks after it read: twice the rows). The
        same function up to float rounding (tested); nothing here feeds back into the LM."""
        blocks = [*self.latent_blocks, *self.frame_blocks]
        if inputs is None:
            inputs = tuple(z.new_zeros(*z.shape[:2], 0, blk["dim"])
                           for blk in blocks)
        kept = []
        x = self._linear(z, self.dec_in)
        for i, blk in enumerate(blocks):
            if i == len(self.latent_blocks):
                x = self._upsample(x)
            rows = torch.cat([inputs[i], x], dim=2)
            kept.append(rows[:, :, max(0, rows.shape[2] - blk["window"] + 1) :])
            x = self._block(rows, blk, x.shape[2])
        return [codec.dec_out(x[j]) for j, codec in enumerate(self.codecs)], tuple(kept)

    def decode_last(self, z: torch.Tensor, n_frames: int) -> list[torch.Tensor]:
        """Quantized latents of all parts (P, B, T', L) -> per part (B, n_frames, D_p)."""
        x = self._linear(z, self.dec_in)
        for blk in self.latent_blocks:
            x = self._block(x, blk, x.shape[2])
        x = self._upsample(x)
        for i, blk in enumerate(self.frame_blocks):
            need = n_frames + (len(self.frame_blocks) - 1 - i) * (blk["window"] - 1)
            x = self._block(x[:, :, max(0, x.shape[2] - need - blk["window"] + 1) :], blk, need)
        return [codec.dec_out(x[j, :, -n_frames:]) for j, codec in enumerate(self.codecs)]


def _tail(x: torch.Tensor, n: int) -> torch.Tensor:
    """The last ``n`` rows of x (all of x when shorter), as a fresh tensor."""
    return x[max(0, x.shape[0] - n) :].clone()


@dataclass
class DecodeState:
    """Streaming decoder state: the most recent codes (h, P, Q), h <= history, and, once
    the stacked decoder has stepped, its blocks' last input rows (`_StackedDecoder.step`;
    every tensor is new each step, so an old state stays valid for rollback)."""

    codes: torch.Tensor
    frames_out: int = 0
    block_inputs: tuple[torch.Tensor, ...] | None = None
    block_build: int = -1  # the `_StackedDecoder` build that made them (weights change)


@dataclass
class EncodeState:
    """Streaming encoder state: the most recent raw features (h, D), h <= history."""

    features: torch.Tensor
    frames_in: int = 0


class MotionTokenizer(nn.Module):
    """Causal attention RVQ-VAE over motion features, one codec per body part."""

    def __init__(
        self,
        config: MotionTokenizerConfig | None = None,
        part_indices: dict[str, list[int]] | None = None,
    ) -> None:
        super().__init__()
        cfg = config or MotionTokenizerConfig()
        if part_indices is None:
            part_indices = default_part_indices(cfg.feature_dim, cfg.parts)
        assert tuple(part_indices) == cfg.parts, (tuple(part_indices), cfg.parts)
        dims = {p: len(ix) for p, ix in part_indices.items()}
        if cfg.part_dims and cfg.part_dims != dims:
            raise ValueError(f"config part_dims {cfg.part_dims} do not match indices {dims}")
        self.config = cfg = MotionTokenizerConfig(**{**cfg.__dict__, "part_dims": dims})
        for p, ix in part_indices.items():
            # Stored in the state dict so weights carry the layout they were trained on.
            self.register_buffer(f"idx_{p}", torch.tensor(ix, dtype=torch.long))
        self.register_buffer("feat_mean", torch.zeros(cfg.feature_dim))
        self.register_buffer("feat_std", torch.ones(cfg.feature_dim))
        self.codecs = nn.ModuleDict({p: PartCodec(cfg, dims[p]) for p in cfg.parts})

    feat_mean: torch.Tensor
    feat_std: torch.Tensor

    def part_index(self, part: str) -> torch.Tensor:
        idx: torch.Tensor = getattr(self, f"idx_{part}")
        return idx

    @property
    def num_parts(self) -> int:
        return len(self.config.parts)

    def set_normalization(self, mean: torch.Tensor, std: torch.Tensor) -> None:
        self.feat_mean.copy_(mean)
        self.feat_std.copy_(std)

    def normalize(self, features: torch.Tensor) -> torch.Tensor:
        return (features - self.feat_mean) / self.feat_std

    def denormalize(self, x: torch.Tensor) -> torch.Tensor:
        return x * self.feat_std + self.feat_mean

    def _check_frames(self, t: int) -> None:
        if t % self.config.downsample:
            raise ValueError(f"frame count must be a multiple of {self.config.downsample}, got {t}")

    def codec(self, part: str) -> PartCodec:
        """The encoder, quantizer and decoder of one body part."""
        codec = self.codecs[part]
        assert isinstance(codec, PartCodec), part  # torch's ModuleDict is not generic
        return codec

    # --- batch ------------------------------------------------------------------------
    def encode_latents(self, features: torch.Tensor) -> list[torch.Tensor]:
        """features (B, T, D) -> per part pre-quantization latents [(B, T/4, L)]."""
        self._check_frames(features.shape[1])
        x = self.normalize(features)
        return [
            self.codec(p).encode_latent(x[..., self.part_index(p)]) for p in self.config.parts
        ]

    @torch.no_grad()
    def encode(self, features: torch.Tensor) -> torch.Tensor:
        """features (B, T, D) -> codes (B, T/4, P, Q) int64, parts in `config.parts` order."""
        latents = self.encode_latents(features)
        codes = [self.codec(p).rvq.encode(z) for p, z in zip(self.config.parts, latents, strict=True)]
        return torch.stack(codes, dim=2)

    def decode_normalized(self, quantized: list[torch.Tensor]) -> torch.Tensor:
        """per part quantized latents [(B, T', L)] -> normalised features (B, 4 T', D)."""
        b, t = quantized[0].shape[:2]
        out = quantized[0].new_zeros(b, t * self.config.downsample, self.config.feature_dim)
        for p, z in zip(self.config.parts, quantized, strict=True):
            out[..., self.part_index(p)] = self.codec(p).decode_latent(z)
        return out

    @torch.no_grad()
    def decode(self, codes: torch.Tensor) -> torch.Tensor:
        """codes (B, T', P, q) with q <= Q -> features (B, 4 T', D)."""
        assert codes.shape[2] == self.num_parts, codes.shape
        quantized = [
            self.codec(p).rvq.decode(codes[:, :, i]) for i, p in enumerate(self.config.parts)
        ]
        return self.denormalize(self.decode_normalized(quantized))

    @torch.no_grad()
    def decode_last(self, codes: torch.Tensor, n_frames: int) -> torch.Tensor:
        """`decode`'s last ``n_frames`` frames (B, n_frames, D), without computing the
        others (what streaming needs: the history only feeds the new frames)."""
        assert codes.shape[2] == self.num_parts, codes.shape
        n_frames = min(n_frames, codes.shape[1] * self.config.downsample)
        codecs = [self.codec(p) for p in self.config.parts]
        stacked = self._stacked_decoder(codecs)
        if stacked is not None:
            parts = stacked.decode_last(stacked.quantized(codes), n_frames)
        else:
            zs = [c.rvq.decode(codes[:, :, i]) for i, c in enumerate(codecs)]
            parts = [c.decode_last(z, n_frames) for c, z in zip(codecs, zs, strict=True)]
        return self._assemble(parts)

    def _assemble(self, parts: list[torch.Tensor]) -> torch.Tensor:
        """Per-part normalised features (B, T, D_p) -> features (B, T, D)."""
        b, t = parts[0].shape[:2]
        out = self.feat_mean.new_zeros(b, t, self.config.feature_dim)
        for p, y in zip(self.config.parts, parts, strict=True):
            out[..., self.part_index(p)] = y
        return self.denormalize(out)

    def _stacked_decoder(self, codecs: list[PartCodec]) -> _StackedDecoder | None:
        """The parts' decoders stacked (built once, rebuilt when a weight changed), or None
        when they cannot be (one part, conv blocks, no dual path)."""
        cached: _StackedDecoder | None = self.__dict__.get("_stacked")
        if cached is not None and cached.serves(codecs):
            return cached
        if not _StackedDecoder.eligible(codecs):
            return None
        with _BUILD_LOCK:
            cached = self.__dict__.get("_stacked")
            if cached is None or not cached.serves(codecs):
                cached = _StackedDecoder(codecs)
                self.__dict__["_stacked"] = cached
        return cached

    def forward(self, features: torch.Tensor) -> dict[str, torch.Tensor]:
        """Training pass: features (B, T, D) -> recon (normalised), target, commit, codes."""
        latents = self.encode_latents(features)
        quantized, codes = [], []
        commit = features.new_zeros(())
        for p, z in zip(self.config.parts, latents, strict=True):
            q, c, loss = self.codec(p).rvq(z)
            quantized.append(q)
            codes.append(c)
            commit = commit + loss
        recon = self.decode_normalized(quantized)
        return {
            "recon": recon,
            "target": self.normalize(features),
            "commit": commit,
            "codes": torch.stack(codes, dim=2),
        }

    # --- streaming --------------------------------------------------------------------
    def init_encode_state(self) -> EncodeState:
        return EncodeState(self.feat_mean.new_zeros(0, self.config.feature_dim))

    @torch.no_grad()
    def encode_step(
        self, state: EncodeState, features: torch.Tensor
    ) -> tuple[torch.Tensor, EncodeState]:
        """(state, features (k*4, D)) -> (codes (k, P, Q), new state); equals `encode`."""
        self._check_frames(features.shape[0])
        buf = torch.cat([state.features, features.to(state.features)])
        codes = self.encode(buf[None])[0]
        n_new = features.shape[0] // self.config.downsample
        keep = self.config.encoder_history_frames
        new = EncodeState(_tail(buf, keep), state.frames_in + features.shape[0])
        return codes[codes.shape[0] - n_new :], new

    def init_decode_state(self) -> DecodeState:
        cfg = self.config
        return DecodeState(torch.zeros(0, self.num_parts, cfg.num_quantizers, dtype=torch.long,
                                       device=self.feat_mean.device))

    @torch.no_grad()
    def decode_step(
        self, state: DecodeState, codes: torch.Tensor, *, full: bool = False
    ) -> tuple[torch.Tensor, DecodeState]:
        """(state, codes (k, P, Q)) -> (features (4k, D), new state); equals `decode`.

        Only the new frames are computed (`_StackedDecoder.step`, or `decode_last` where
        the parts cannot be stacked); ``full=True`` decodes the whole history and keeps
        the new frames (the reference path, for A/B benchmarks)."""
        feats, states = self.decode_steps([state], [codes], full=full)
        return feats[0], states[0]

    @torch.no_grad()
    def decode_steps(
        self, states: list[DecodeState], codes: list[torch.Tensor], *, full: bool = False
    ) -> tuple[list[torch.Tensor], list[DecodeState]]:
        """`decode_step` for several streams, stacked where their histories align (the
        batched engine): the same results as stepping each on its own, up to float
        rounding."""
        assert len(states) == len(codes)
        for c in codes:
            assert c.ndim == 3 and c.shape[1] == self.num_parts, c.shape
        bufs = [torch.cat([st.codes, c.to(st.codes.device, torch.long)])
                for st, c in zip(states, codes, strict=True)]
        stacked = None if full else self._stacked_decoder([self.codec(p) for p in self.config.parts])
        groups: dict[tuple[object, ...], list[int]] = {}
        usable = [st.block_inputs if stacked is not None and st.block_build == stacked.build
                  else None for st in states]  # made with these weights, or remade
        for i, (inputs, c) in enumerate(zip(usable, codes, strict=True)):
            key = (c.shape[0], bufs[i].shape[0],
                   None if inputs is None else tuple(t.shape[2] for t in inputs))
            groups.setdefault(key, []).append(i)
        feats: list[torch.Tensor | None] = [None] * len(states)
        kept: list[tuple[torch.Tensor, ...] | None] = [None] * len(states)
        for idx in groups.values():
            n_frames = codes[idx[0]].shape[0] * self.config.downsample
            if stacked is not None:
                first = usable[idx[0]]
                # Without the blocks' inputs yet (a new stream, or a state made elsewhere)
                # the whole code history goes through once, which makes them.
                new = torch.stack([bufs[i] if first is None else codes[i].to(bufs[i])
                                   for i in idx])  # (B, n, P, Q)
                inputs = first if first is None or len(idx) == 1 else tuple(
                    torch.cat([usable[i][j] for i in idx], dim=1)  # type: ignore[index]
                    for j in range(len(first)))
                parts, after = stacked.step(stacked.quantized(new), inputs)
                out = self._assemble(parts)
                for j, i in enumerate(idx):
                    kept[i] = after if len(idx) == 1 else tuple(t[:, j : j + 1] for t in after)
            else:
                batch = torch.stack([bufs[i] for i in idx])
                out = self.decode(batch) if full else self.decode_last(batch, n_frames)
            for j, i in enumerate(idx):
                feats[i] = out[j, out.shape[1] - n_frames :]
        keep = self.config.decoder_history_latents
        build = -1 if stacked is None else stacked.build
        new_states = [DecodeState(_tail(b, keep), st.frames_out + c.shape[0] * self.config.downsample,
                                  kept[i], build)
                      for i, (st, b, c) in enumerate(zip(states, bufs, codes, strict=True))]
        return [f for f in feats if f is not None], new_states

    # --- clips ------------------------------------------------------------------------
    @torch.no_grad()
    def encode_clip(self, clip: MotionClip) -> torch.Tensor:
        """All codes of a clip (trimmed to a multiple of 4 frames): (T/4, P, Q)."""
        from echoagent.motion.features import clip_to_features

        feats = np.asarray(clip_to_features(clip), dtype=np.float32)
        t = feats.shape[0] - feats.shape[0] % self.config.downsample
        if t == 0:
            raise ValueError(f"a clip needs at least {self.config.downsample} frames")
        x = torch.from_numpy(feats[:t]).to(self.feat_mean.dtype)
        return self.encode(x[None])[0]

    @torch.no_grad()
    def encode_exemplar(self, clip: MotionClip) -> npt.NDArray[np.int64]:
        """First-RVQ-layer codes of a reference clip: (T/4, P) int64 (exemplar control)."""
        return self.encode_clip(clip)[..., 0].cpu().numpy().astype(np.int64)

    def num_params(self) -> int:
        return sum(p.numel() for p in self.parameters())
