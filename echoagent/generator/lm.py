"""The audio-to-motion generator: a decoder-only transformer over audio + motion codes.

Architecture (the Qwen2.5 family's block, scaled): pre-norm RMSNorm, rotary position
embeddings, SwiGLU MLP, grouped-query attention (``n_kv_heads`` < ``n_heads``), untied
input embeddings and output heads (one head per motion stream). The codebook pattern
(`echoagent.generator.patterns`) decides how codes become positions; this module turns
positions into motion logits.

Attention has two kinds of keys:

* the *context*: a sliding window of the last ``context_latents`` latents (4 s). Training
  uses a band mask over longer sequences; streaming keeps a ring-buffer KV cache, so the
  two compute the same function (tested);
* the *prefix*: exemplar control tokens (first-layer motion codes of a reference clip).
  Prefix keys sit at RoPE positions 0..P-1 and every query reads them with its query
  rotated to the fixed position ``prefix_capacity``, so the prefix is seen at the same
  relative distance forever, however long the stream runs. The prefix attends only to
  itself, so its keys are computed once per exemplar.

Hierarchical loss scaling: the cross-entropy of RVQ layer q is weighted by
``loss_decay ** q`` (normalised), so coarse structure is learnt before detail.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from echoagent.generator.patterns import CodeLayout, Pattern, get_pattern
from echoagent.generator.weight_version import WeightsVersion


@dataclass(frozen=True)
class LMConfig:
    dim: int = 256
    n_layers: int = 4
    n_heads: int = 4
    n_kv_heads: int = 2  # grouped-query attention: heads share K/V in groups
    mlp_hidden: int = 768  # SwiGLU inner width
    rope_theta: float = 10_000.0
    norm_eps: float = 1e-5
    pattern: str = "parallel"  # "parallel" (fast, shipped) or "flattened" (the paper's)
    layout: CodeLayout = field(default_factory=CodeLayout)
    context_latents: int = 30  # 4 s sliding context at 7.5 Hz
    max_exemplar_latents: int = 24  # longer exemplars are cut (3.2 s)
    depth_hidden: int = 384  # parallel pattern: depth head MLP width
    loss_decay: float = 0.7  # hierarchical loss scaling: weight of layer q ~ decay**q
    dropout: float = 0.1  # on residual branches and embeddings, training only

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> LMConfig:
        d = dict(d)
        if isinstance(d.get("layout"), dict):
            d["layout"] = CodeLayout(**d["layout"])
        return cls(**d)

    @property
    def head_dim(self) -> int:
        return self.dim // self.n_heads


PRESETS: dict[str, LMConfig] = {
    # Trained and shipped: real time on a 2-core CPU.
    "tiny": LMConfig(),
    # The Qwen2.5-0.5B shape (random init): GPU benchmarks and training at scale.
    "paper": LMConfig(
        dim=896,
        n_layers=24,
        n_heads=14,
        n_kv_heads=2,
        mlp_hidden=4864,
        rope_theta=1_000_000.0,
        norm_eps=1e-6,
        depth_hidden=2048,
    ),
}


def preset(name: str, **overrides: Any) -> LMConfig:
    if name not in PRESETS:
        raise ValueError(f"unknown generator preset {name!r}; choose from {sorted(PRESETS)}")
    return replace(PRESETS[name], **overrides)


# --- building blocks ------------------------------------------------------------------


class RMSNorm(nn.Module):
    def __init__(self, dim: int, eps: float) -> None:
        super().__init__()
        self.eps = eps
        self.weight = nn.Parameter(torch.ones(dim))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x * torch.rsqrt(x.pow(2).mean(-1, keepdim=True) + self.eps) * self.weight


class Linear(nn.Linear):
    """`nn.Linear` without a bias."""

    def __init__(self, in_features: int, out_features: int) -> None:
        super().__init__(in_features, out_features, bias=False)


class Rope:
    """Rotary embeddings; angles computed in float64 so huge stream positions stay exact."""

    def __init__(self, head_dim: int, theta: float) -> None:
        assert head_dim % 2 == 0
        self.inv_freq = theta ** (-torch.arange(0, head_dim, 2, dtype=torch.float64) / head_dim)

    def angles(self, pos: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """pos (B, C) int -> cos, sin (B, C, 1, D/2) float32."""
        ang = pos.to(torch.float64)[..., None] * self.inv_freq.to(pos.device)
        return torch.cos(ang).float()[:, :, None], torch.sin(ang).float()[:, :, None]

    @staticmethod
    def apply(x: torch.Tensor, cs: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """x (B, C, H, D) rotated by cos/sin (B, C, 1, D/2)."""
        cos, sin = cs
        x1, x2 = x.chunk(2, dim=-1)
        return torch.cat([x1 * cos - x2 * sin, x1 * sin + x2 * cos], dim=-1)

    @staticmethod
    def widen(cs: tuple[torch.Tensor, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor]:
        """cos/sin (..., D/2) -> the full-width tables `apply_wide` takes:
        [cos, cos] and [-sin, sin] (..., D)."""
        cos, sin = cs
        return torch.cat([cos, cos], dim=-1), torch.cat([-sin, sin], dim=-1)

    @staticmethod
    def apply_wide(x: torch.Tensor, wide: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """`apply` with tables from `widen`, in fewer kernels and bit for bit the same:
        x1 cos + x2 (-sin) is x1 cos - x2 sin exactly, and addition commutes."""
        cos2, sin2 = wide
        x1, x2 = x.chunk(2, dim=-1)
        return x * cos2 + torch.cat([x2, x1], dim=-1) * sin2


class SwiGLU(nn.Module):
    def __init__(self, dim: int, hidden: int) -> None:
        super().__init__()
        self.gate_up = Linear(dim, 2 * hidden)
        self.down = Linear(hidden, dim)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        gate, up = self.gate_up(x).chunk(2, dim=-1)
        result: torch.Tensor = self.down(F.silu(gate) * up)
        return result


@dataclass
class AttnContext:
    """Everything one forward pass's attention layers share (computed once per pass)."""

    rope_q: tuple[torch.Tensor, torch.Tensor]  # queries/new keys at their positions
    rope_pre: tuple[torch.Tensor, torch.Tensor]  # queries as seen by the prefix
    ctx_mask: torch.Tensor  # (B, C, R) bool: query c may read context key r
    pre_mask: torch.Tensor | None  # (B, P) or per query (B, C, P) bool: visible prefix keys
    # Per layer: write new K/V, return all context K/V (B, R, Hkv, D).
    update: Callable[[int, torch.Tensor, torch.Tensor], tuple[torch.Tensor, torch.Tensor]]
    prefix_kv: Callable[[int], tuple[torch.Tensor, torch.Tensor] | None]


class Attention(nn.Module):
    def __init__(self, cfg: LMConfig) -> None:
        super().__init__()
        self.h, self.hkv, self.d = cfg.n_heads, cfg.n_kv_heads, cfg.head_dim
        assert self.h % self.hkv == 0
        self.qkv = Linear(cfg.dim, (self.h + 2 * self.hkv) * self.d)
        self.o = Linear(self.h * self.d, cfg.dim)

    def project(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        b, c, _ = x.shape
        q, k, v = self.qkv(x).split([self.h * self.d, self.hkv * self.d, self.hkv * self.d], -1)
        return (
            q.view(b, c, self.h, self.d),
            k.view(b, c, self.hkv, self.d),
            v.view(b, c, self.hkv, self.d),
        )

    def attend(
        self,
        q: torch.Tensor,  # (B, C, H, D)
        keys: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]],
    ) -> torch.Tensor:
        """Softmax over the union of key sets [(q_rotated, K, V, mask (B, C|1, R))]."""
        result: torch.Tensor = self.o(self.mix(q, keys))
        return result

    def mix(
        self,
        q: torch.Tensor,
        keys: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]],
    ) -> torch.Tensor:
        """`attend` before the output projection: the heads (B, C, H D)."""
        b, c = q.shape[:2]
        g = self.h // self.hkv
        scale = 1.0 / math.sqrt(self.d)
        scores, values = [], []
        for qr, k, v, mask in keys:
            qg = qr.view(b, c, self.hkv, g, self.d)
            s = torch.einsum("bckgd,brkd->bkgcr", qg, k) * scale  # (B, Hkv, G, C, R)
            scores.append(s.masked_fill(~mask[:, None, None], float("-inf")))
            values.append(v)
        sizes = [s.shape[-1] for s in scores]
        p = torch.softmax(torch.cat(scores, dim=-1), dim=-1)
        out = q.new_zeros(b, self.hkv, g, c, self.d)
        for pi, v in zip(torch.split(p, sizes, dim=-1), values, strict=True):
            out = out + torch.einsum("bkgcr,brkd->bkgcd", pi, v)
        return out.permute(0, 3, 1, 2, 4).reshape(b, c, self.h * self.d)


class Block(nn.Module):
    def __init__(self, cfg: LMConfig) -> None:
        super().__init__()
        self.attn_norm = RMSNorm(cfg.dim, cfg.norm_eps)
        self.attn = Attention(cfg)
        self.mlp_norm = RMSNorm(cfg.dim, cfg.norm_eps)
        self.mlp = SwiGLU(cfg.dim, cfg.mlp_hidden)
        self.drop = nn.Dropout(cfg.dropout)

    def forward(self, x: torch.Tensor, layer: int, ctx: AttnContext) -> torch.Tensor:
        """Context positions x (B, C, dim): attend to the prefix and the sliding window."""
        q, k, v = self.attn.project(self.attn_norm(x))
        k_all, v_all = ctx.update(layer, Rope.apply(k, ctx.rope_q), v)
        keys = [(Rope.apply(q, ctx.rope_q), k_all, v_all, ctx.ctx_mask)]
        keys += self._prefix_keys(q, layer, ctx)
        x = x + self.drop(self.attn.attend(q, keys))
        result: torch.Tensor = x + self.drop(self.mlp(self.mlp_norm(x)))
        return result

    @staticmethod
    def _prefix_keys(
        q: torch.Tensor, layer: int, ctx: AttnContext
    ) -> list[tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]]:
        """The exemplar's key set for the unrotated queries ``q``, when there is one."""
        pkv = ctx.prefix_kv(layer)
        if pkv is None or ctx.pre_mask is None:
            return []
        pm = ctx.pre_mask if ctx.pre_mask.ndim == 3 else ctx.pre_mask[:, None, :]
        return [(Rope.apply(q, ctx.rope_pre), pkv[0], pkv[1], pm)]

    def forward_prefix(
        self,
        x: torch.Tensor,
        rope: tuple[torch.Tensor, torch.Tensor],
        mask: torch.Tensor,  # (B, P, P) bool
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Prefix positions (B, P, dim) attend causally among themselves; returns x, K, V."""
        q, k, v = self.attn.project(self.attn_norm(x))
        q, k = Rope.apply(q, rope), Rope.apply(k, rope)
        x = x + self.drop(self.attn.attend(q, [(q, k, v, mask)]))
        return x + self.drop(self.mlp(self.mlp_norm(x))), k, v


class DepthHead(nn.Module):
    """Parallel pattern: motion codes of one latent, layer by layer, parts in parallel.

    z_q = h + e_q + sum_{q' < q, p} E[q', p](code)   then   u_q = norm(z_q + MLP(norm(z_q)))
    """

    def __init__(self, cfg: LMConfig) -> None:
        super().__init__()
        lay = cfg.layout
        self.q, self.p, self.k = lay.motion_layers, lay.motion_parts, lay.motion_codebook
        self.layer_emb = nn.Parameter(torch.zeros(self.q, cfg.dim))
        self.code_emb = nn.Embedding(self.q * self.p * self.k, cfg.dim)
        self.register_buffer(
            "offsets",
            (torch.arange(self.q * self.p) * self.k).view(self.q, self.p),
            persistent=False,
        )
        self.norm_in = RMSNorm(cfg.dim, cfg.norm_eps)
        self.mlp = SwiGLU(cfg.dim, cfg.depth_hidden)
        self.norm_out = RMSNorm(cfg.dim, cfg.norm_eps)
        self.drop = nn.Dropout(cfg.dropout)

    offsets: torch.Tensor

    def _out(self, z: torch.Tensor) -> torch.Tensor:
        result: torch.Tensor = self.norm_out(z + self.drop(self.mlp(self.norm_in(z))))
        return result

    def teacher(self, h: torch.Tensor, codes: torch.Tensor) -> torch.Tensor:
        """h (B, T, dim), codes (B, T, Q, P) -> features (B, T, Q, dim)."""
        e = self.code_emb(codes + self.offsets).sum(-2)  # (B, T, Q, dim)
        before = torch.cumsum(e, dim=2) - e  # exclusive: layers < q
        return self._out(h[:, :, None] + self.layer_emb + before)

    def layer(self, h: torch.Tensor, before: torch.Tensor, q: int) -> torch.Tensor:
        """One depth step: h, before (B, dim) -> features (B, dim) for layer q."""
        return self._out(h + self.layer_emb[q] + before)

    def embed_layer(self, codes: torch.Tensor, q: int) -> torch.Tensor:
        """codes (B, P) of layer q -> summed embedding (B, dim)."""
        result: torch.Tensor = self.code_emb(codes + self.offsets[q]).sum(-2)
        return result


# --- streaming state ------------------------------------------------------------------


@dataclass
class KVCache:
    """Preallocated per-layer ring buffers, written in place; rows are sessions.

    A slot holds the key of absolute position ``kpos``; position p lives in slot p % R.
    R exceeds the attention window by enough positions that rolling back
    ``max_rollback_steps`` steps only needs the ``length`` pointer reset: the keys those
    steps overwrote are older than anything the restored window reads.
    """

    k: torch.Tensor  # (L, B, R, Hkv, D)
    v: torch.Tensor  # (L, B, R, Hkv, D)
    kpos: torch.Tensor  # (B, R) int64, -1 = empty
    length: torch.Tensor  # (B,) int64: next position per row
    pk: torch.Tensor  # (L, B, P, Hkv, D) exemplar prefix keys
    pv: torch.Tensor
    pmask: torch.Tensor  # (B, P) bool
    pcond: torch.Tensor  # (B, dim) exemplar summary vector (zero without exemplar)
    window: int  # attention window in positions

    @property
    def ring(self) -> int:
        return int(self.k.shape[2])

    def unconditioned_copy(self) -> KVCache:
        """The context as it is now, without any exemplar (classifier-free guidance's
        other branch): the ring is copied, the prefix left empty (never read)."""
        return KVCache(k=self.k.clone(), v=self.v.clone(), kpos=self.kpos.clone(),
                       length=self.length.clone(), pk=self.pk[:, :, :0], pv=self.pv[:, :, :0],
                       pmask=torch.zeros_like(self.pmask[:, :0]),
                       pcond=torch.zeros_like(self.pcond), window=self.window)

    def reset_rows(self, rows: torch.Tensor | slice) -> None:
        self.kpos[rows] = -1
        self.length[rows] = 0
        self.pmask[rows] = False
        self.pcond[rows] = 0.0


class Sampler:
    """Seeded temperature / top-k sampling, one `torch.Generator` per row.

    ``fast``: on the CPU, `torch.multinomial`'s own draw written out (the argmax of the
    probabilities over Exp(1) noise from the row's generator): the same codes and the same
    generator state bit for bit (tested), in half its kernels and one sync instead of two;
    one finiteness check on the logits keeps multinomial's clear error for diverged
    weights."""

    def __init__(self, generators: list[torch.Generator], temperature: float, top_k: int,
                 fast: bool = False) -> None:
        self.generators = generators
        self.temperature = temperature
        self.top_k = top_k
        self.fast = fast

    def __call__(self, logits: torch.Tensor) -> torch.Tensor:
        """logits (B, N, K) -> codes (B, N) int64."""
        if self.temperature <= 0:
            return logits.argmax(-1)
        x = (logits if logits.dtype == torch.float32 else logits.float()) / self.temperature
        if 0 < self.top_k < x.shape[-1]:
            kth = torch.topk(x, self.top_k, dim=-1).values[..., -1:]
            x = x.masked_fill(x < kth, float("-inf"))
        if self.fast and x.device.type == "cpu":
            return self._draw(x)
        # Generators live on the CPU (seeded streams that do not depend on the device).
        probs = torch.softmax(x, dim=-1).cpu()
        rows = [
            torch.multinomial(probs[b], 1, generator=g)[:, 0]
            for b, g in enumerate(self.generators)
        ]
        return torch.stack(rows).to(logits.device)

    def _draw(self, x: torch.Tensor) -> torch.Tensor:
        if not math.isfinite(float(x.amax())):  # NaN propagates through amax; -inf is a masked code
            raise ValueError("the generator's logits are not finite (diverged weights?)")
        probs = torch.softmax(x, dim=-1)
        gens = self.generators
        if len(gens) == 1:
            noise = torch.empty_like(probs).exponential_(generator=gens[0])
        else:
            noise = torch.stack([torch.empty_like(probs[0]).exponential_(generator=g)
                                 for g in gens])
        return (probs / noise).argmax(-1)


# --- the inference fast path ---------------------------------------------------------


def write_kv(
    keys: torch.Tensor,  # one layer's ring (B, R, Hkv, D)
    values: torch.Tensor,
    where: tuple[torch.Tensor, torch.Tensor] | slice,  # (rows, slots), or row 0's slots
    k: torch.Tensor,
    v: torch.Tensor,
) -> tuple[torch.Tensor, torch.Tensor]:
    """New keys and values into the ring, in place (no cache copies)."""
    if isinstance(where, slice):
        keys[:, where] = k  # the one row
        values[:, where] = v
    else:
        keys[where] = k
        values[where] = v
    return keys, values


ROPE_BLOCK = 256  # positions per cached block of rotary tables (`FastPlan.rope_wide`)


def _in_out(w: torch.Tensor) -> torch.Tensor:
    """An (out, in) weight as a contiguous (in, out) copy. One session multiplies one or
    two rows by each weight, so a step is bound by reading the weights; MKL streams the
    (in, out) layout faster there (docs/benchmarks.md, issue 19 item 2)."""
    return w.detach().t().contiguous()


class _FastBlock:
    """One `Block` for inference: no dropout, its weights gathered once, queries and keys
    rotated in one pass (`Rope.apply_wide`, bit for bit `Rope.apply`), one fused
    attention kernel when there is no exemplar prefix."""

    def __init__(self, blk: Block) -> None:
        a = blk.attn
        self.h, self.hkv, self.d = a.h, a.hkv, a.d
        self.mix = a.mix
        self.norm_shape, self.eps = blk.attn_norm.weight.shape, blk.attn_norm.eps
        self.attn_norm = blk.attn_norm.weight.detach()
        self.mlp_norm = blk.mlp_norm.weight.detach()
        self.qkv, self.o = _in_out(a.qkv.weight), _in_out(a.o.weight)
        self.gate_up, self.down = _in_out(blk.mlp.gate_up.weight), _in_out(blk.mlp.down.weight)

    def __call__(
        self,
        x: torch.Tensor,  # (B, C, dim)
        keys: torch.Tensor,  # this layer's ring (B, R, Hkv, D), written in place
        values: torch.Tensor,
        where: tuple[torch.Tensor, torch.Tensor] | slice,
        mask: torch.Tensor,  # (B, C, R): bool, or additive without a prefix
        rope: tuple[torch.Tensor, torch.Tensor],  # `Rope.widen` tables of the queries
        prefix: tuple[torch.Tensor, torch.Tensor, tuple[torch.Tensor, torch.Tensor],
                      torch.Tensor] | None,  # (K, V, rope, mask (B, 1, P)) of the exemplar
    ) -> torch.Tensor:
        b, c, _ = x.shape
        h, hkv = self.h, self.hkv
        xn = F.rms_norm(x, self.norm_shape, self.attn_norm, self.eps)
        qkv = (xn @ self.qkv).view(b, c, h + 2 * hkv, self.d)
        qk = Rope.apply_wide(qkv[:, :, : h + hkv], rope)
        keys, values = write_kv(keys, values, where, qk[:, :, h:], qkv[:, :, h + hkv :])
        if prefix is None:
            y = F.scaled_dot_product_attention(
                qk[:, :, :h].transpose(1, 2), keys.transpose(1, 2), values.transpose(1, 2),
                attn_mask=mask[:, None], enable_gqa=h != hkv)  # (B, H, C, D)
            heads = y.transpose(1, 2).reshape(b, c, h * self.d)
        else:
            pk, pv, rope_pre, pre_mask = prefix
            q = qkv[:, :, :h]
            heads = self.mix(q, [(qk[:, :, :h], keys, values, mask),
                                 (Rope.apply(q, rope_pre), pk, pv, pre_mask)])
        x = x + heads @ self.o
        gate, up = (F.rms_norm(x, self.norm_shape, self.mlp_norm, self.eps)
                    @ self.gate_up).chunk(2, dim=-1)
        result: torch.Tensor = x + (F.silu(gate) * up) @ self.down
        return result


class FastPlan:
    """`MotionLM`'s inference path: the same function as its modules up to float
    rounding (tested), as a straight run of kernels over weights gathered once.

    A one-session step is a thousand small kernels, and the Python around them (module
    calls, attribute lookups, per-call weight checks) cost as much as the kernels
    (docs/benchmarks.md). The plan is rebuilt when any weight changes (`WeightsVersion`),
    as alignment training does between its fused rollouts."""

    def __init__(self, lm: MotionLM) -> None:
        self.version = WeightsVersion(lm)
        self.device = lm.heads.device
        # `Rope.widen` tables per block of positions, the most recent few (sessions that
        # step in turn each read their own block).
        self._rope: dict[int, tuple[torch.Tensor, torch.Tensor]] = {}
        self.blocks = [_FastBlock(b) for b in lm._blocks()]
        self.embed = lm.embed.weight.detach()
        self.norm_shape, self.eps = lm.norm.weight.shape, lm.norm.eps
        self.norm = lm.norm.weight.detach()
        lay = lm.cfg.layout
        self.parts, self.codebook = lay.motion_parts, lay.motion_codebook
        self.streams = lay.motion_streams
        if lm.depth is not None:
            # The ids of all-zero codes: the streams' offsets, then the padding.
            zero = lm.pattern.motion_block(np.zeros((lay.motion_layers, lay.motion_parts),
                                                    np.int64))
            self.zero_block = torch.from_numpy(zero.reshape(-1)).to(self.device)
            d = lm.depth
            self.layer_emb = d.layer_emb.detach()
            self.code_emb = d.code_emb.weight.detach()
            self.offsets = list(d.offsets.unbind(0))  # per layer: Python lists, no select kernels
            self.depth_eps = d.norm_in.eps
            self.norm_in, self.norm_out = d.norm_in.weight.detach(), d.norm_out.weight.detach()
            self.depth_gate_up = _in_out(d.mlp.gate_up.weight)
            self.depth_down = _in_out(d.mlp.down.weight)
            self.heads = list(lm.heads.detach().view(lay.motion_layers, -1, lm.cfg.dim
                                                     ).transpose(1, 2).contiguous().unbind(0))

    def current(self) -> bool:
        return self.version.current()

    def motion_block(self, codes: torch.Tensor) -> torch.Tensor:
        """`Pattern.motion_block` of codes (B, Q, P) without leaving torch: (B, 1, W) ids."""
        b, n = codes.shape[0], self.streams
        flat = codes.reshape(b, -1) + self.zero_block[:n]
        return torch.cat([flat, self.zero_block[n:].expand(b, -1)], dim=-1)[:, None]

    def rope_wide(self, rope: Rope, start: int, c: int) -> tuple[torch.Tensor, torch.Tensor]:
        """`Rope.widen` tables of one row's positions start..start + c - 1 (1, C, 1, D),
        sliced from tables made for a block of `ROPE_BLOCK` positions at once: the same
        values (the angles are element-wise), a dozen kernels fewer per prefill."""
        block, at = divmod(start, ROPE_BLOCK)
        if at + c > ROPE_BLOCK:  # across two blocks: made for these positions alone
            return Rope.widen(rope.angles(torch.arange(start, start + c, device=self.device)[None]))
        tables = self._rope.get(block)
        if tables is None:
            first = block * ROPE_BLOCK
            tables = Rope.widen(rope.angles(
                torch.arange(first, first + ROPE_BLOCK, device=self.device)[None]))
            self._rope[block] = tables
            while len(self._rope) > 64:  # the oldest first; another thread may pop it too
                self._rope.pop(next(iter(self._rope)), None)
        return tables[0][:, at : at + c], tables[1][:, at : at + c]

    def prefill(
        self,
        cache: KVCache,
        ids: torch.Tensor,
        where: tuple[torch.Tensor, torch.Tensor] | slice,
        mask: torch.Tensor,
        rope: tuple[torch.Tensor, torch.Tensor],
        prefix: tuple[tuple[torch.Tensor, torch.Tensor], torch.Tensor] | None,
    ) -> torch.Tensor:
        """`MotionLM.prefill`'s blocks (its positions, slots and masks already made)."""
        x = F.embedding(ids, self.embed).sum(-2)
        if prefix is not None:
            x = x + cache.pcond[:, None, :]  # zero for rows without an exemplar
        else:  # additive, made once: the attention kernel would convert it in every block
            mask = torch.zeros(mask.shape, dtype=x.dtype, device=x.device).masked_fill_(
                ~mask, float("-inf"))
        ring_k, ring_v = cache.k.unbind(0), cache.v.unbind(0)
        for i, blk in enumerate(self.blocks):
            pre = None if prefix is None else (cache.pk[i], cache.pv[i], *prefix)
            x = blk(x, ring_k[i], ring_v[i], where, mask, rope, pre)
        cache.length += ids.shape[1]
        return F.rms_norm(x, self.norm_shape, self.norm, self.eps)

    def depth_codes(self, h: torch.Tensor, hu: torch.Tensor | None, scale: float,
                    sample: Callable[[torch.Tensor], torch.Tensor]) -> torch.Tensor:
        """The depth head: hidden h (B, dim) -> codes (B, Q, P); ``hu`` the unconditioned
        rows of guidance (they read the weights in the same products as ``h``)."""
        b = h.shape[0]
        rows = h if hu is None else torch.cat([h, hu])
        layered = (rows[:, None] + self.layer_emb).unbind(1)  # h + e_q for every q, once
        before = torch.zeros_like(h)
        shape, eps = self.norm_shape, self.depth_eps
        layers = []
        n = len(self.heads)
        for q in range(n):
            z = layered[q] + (before if hu is None else before.repeat(2, 1))
            gate, up = (F.rms_norm(z, shape, self.norm_in, eps) @ self.depth_gate_up
                        ).chunk(2, dim=-1)
            feat = F.rms_norm(z + (F.silu(gate) * up) @ self.depth_down, shape, self.norm_out,
                              eps)
            logits = (feat @ self.heads[q]).view(-1, self.parts, self.codebook)  # (R, P, K)
            if hu is not None:
                logits = logits[b:] + scale * (logits[:b] - logits[b:])
            codes_q = sample(logits)  # (B, P)
            layers.append(codes_q)
            if q + 1 < n:
                before = before + F.embedding(codes_q + self.offsets[q], self.code_emb
                                              ).sum(-2)
        return torch.stack(layers, dim=1)


# --- the model ------------------------------------------------------------------------


class MotionLM(nn.Module):
    def __init__(self, cfg: LMConfig) -> None:
        super().__init__()
        self.cfg = cfg
        self.pattern: Pattern = get_pattern(cfg.pattern, cfg.layout)
        lay = cfg.layout
        vocab = self.pattern.vocab
        self.embed = nn.Embedding(vocab.size, cfg.dim, padding_idx=vocab.pad)
        self.blocks = nn.ModuleList(Block(cfg) for _ in range(cfg.n_layers))
        self.norm = RMSNorm(cfg.dim, cfg.norm_eps)
        self.emb_drop = nn.Dropout(cfg.dropout)
        # Exemplar summary: a pooled prefix vector added to every position that sees the
        # prefix, a direct path beside attention (learnt much faster on small budgets).
        self.cond_proj = Linear(cfg.dim, cfg.dim)
        # Untied output heads, one per motion stream (q, p).
        self.heads = nn.Parameter(
            torch.empty(lay.motion_layers, lay.motion_parts, lay.motion_codebook, cfg.dim)
        )
        self.depth = DepthHead(cfg) if cfg.pattern == "parallel" else None
        self.rope = Rope(cfg.head_dim, cfg.rope_theta)
        w = torch.tensor([cfg.loss_decay**q for q in range(lay.motion_layers)])
        self.register_buffer("layer_weights", w / w.sum() * lay.motion_layers, persistent=False)
        self._init_weights()

    layer_weights: torch.Tensor

    def _blocks(self) -> list[Block]:
        """``self.blocks`` typed (torch's ModuleList is not generic)."""
        return [b for b in self.blocks if isinstance(b, Block)]

    def _init_weights(self) -> None:
        std = 0.02
        for name, p in self.named_parameters():
            if p.ndim >= 2:
                scale = std / math.sqrt(2 * self.cfg.n_layers) if name.endswith(
                    ("o.weight", "down.weight")
                ) else std
                nn.init.normal_(p, std=scale)
        with torch.no_grad():
            self.embed.weight[self.pattern.vocab.pad].zero_()

    def num_params(self) -> int:
        return sum(p.numel() for p in self.parameters())

    @property
    def window(self) -> int:
        return self.cfg.context_latents * self.pattern.positions_per_latent

    @property
    def prefix_capacity(self) -> int:
        return self.cfg.max_exemplar_latents * self.pattern.prefix_positions_per_latent

    def embed_ids(self, ids: torch.Tensor) -> torch.Tensor:
        """ids (B, N, W) -> summed embeddings (B, N, dim)."""
        result: torch.Tensor = self.embed(ids).sum(-2)
        return result

    # --- prefix -----------------------------------------------------------------------
    def run_prefix(
        self, ids: torch.Tensor, mask: torch.Tensor
    ) -> tuple[list[tuple[torch.Tensor, torch.Tensor]], torch.Tensor]:
        """Prefix ids (B, P, W), mask (B, P) -> (per-layer prefix (K, V) (B, P, Hkv, D),
        exemplar summary vector (B, dim))."""
        b, p = ids.shape[:2]
        x = self.embed_ids(ids)
        pos = torch.arange(p, device=ids.device)[None].expand(b, p)
        rope = self.rope.angles(pos)
        causal = torch.ones(p, p, dtype=torch.bool, device=ids.device).tril()
        # Padded keys are hidden; every query keeps itself so no row is empty.
        m = causal[None] & (mask[:, None, :] | torch.eye(p, dtype=torch.bool, device=ids.device))
        out = []
        for blk in self._blocks():
            x, k, v = blk.forward_prefix(x, rope, m)
            out.append((k, v))
        w = mask.float()[..., None]
        pooled = (self.norm(x) * w).sum(1) / w.sum(1).clamp(min=1.0)  # (B, dim)
        return out, self.cond_proj(pooled)

    # --- training ---------------------------------------------------------------------
    def forward(
        self,
        ids: torch.Tensor,  # (B, T * ppl, W) built by the pattern
        targets: torch.Tensor,  # (B, T, Q, P) clean motion codes (depth head teacher forcing)
        prefix_ids: torch.Tensor | None = None,  # (B, P, W)
        prefix_mask: torch.Tensor | None = None,  # (B, P) bool
        prefix_visible: torch.Tensor | None = None,  # (B, T) bool: latents that see it
    ) -> torch.Tensor:
        """Teacher-forced motion logits (B, T, Q, P, K).

        ``prefix_visible`` shows the exemplar only to some latents (training episodes where
        the action is "sent" mid-window, as a streaming session sees it); default: all.
        """
        b, n, _ = ids.shape
        ppl = self.pattern.positions_per_latent
        t = n // ppl
        assert n == t * ppl, (n, ppl)
        pos = torch.arange(n, device=ids.device)
        kpos = pos[None].expand(b, n)
        mask = self._ctx_mask(kpos, kpos)
        prefix_kv: list[tuple[torch.Tensor, torch.Tensor]] | None = None
        cond_add: torch.Tensor | None = None
        if prefix_ids is not None and prefix_ids.shape[1] > 0:
            assert prefix_mask is not None
            prefix_kv, cond = self.run_prefix(prefix_ids, prefix_mask)
            on = prefix_mask.any(1).float()[:, None]  # rows that have an exemplar
            vis = None
            if prefix_visible is not None:
                vis = self._visible_positions(prefix_visible)
                on = on * vis.float()
            cond_add = on[..., None] * cond[:, None, :]  # (B, N | 1, dim)
        pre_mask = None
        if prefix_kv is not None:
            assert prefix_mask is not None
            pre_mask = prefix_mask
            if vis is not None:
                pre_mask = prefix_mask[:, None, :] & vis[:, :, None]  # (B, N, P)
        ctx = AttnContext(
            rope_q=self.rope.angles(kpos),
            rope_pre=self.rope.angles(torch.full((b, 1), self.prefix_capacity)),
            ctx_mask=mask,
            pre_mask=pre_mask,
            update=lambda layer, k, v: (k, v),
            prefix_kv=(lambda layer: prefix_kv[layer]) if prefix_kv is not None else (
                lambda layer: None
            ),
        )
        x = self.embed_ids(ids)
        if cond_add is not None:
            x = x + cond_add
        x = self.emb_drop(x)
        for i, blk in enumerate(self._blocks()):
            x = blk(x, i, ctx)
        h = self.norm(x).view(b, t, ppl, -1)
        q_off = torch.from_numpy(self.pattern.query_offsets()).to(ids.device)
        hq = h[:, :, q_off]  # (B, T, n_query, dim)
        return self._logits_teacher(hq, targets)

    def _visible_positions(self, latents: torch.Tensor) -> torch.Tensor:
        """Latent visibility (B, T) -> position visibility (B, N) as streaming has it: the
        last position of a latent is fed with the next latent's audio (it is only known
        after decoding), so it already sees what that next latent sees."""
        rep = latents.repeat_interleave(self.pattern.positions_per_latent, dim=1)
        return rep | torch.cat([rep[:, 1:], rep[:, -1:]], dim=1)

    def _logits_teacher(self, hq: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
        lay = self.cfg.layout
        b, t = hq.shape[:2]
        if self.depth is not None:
            feats = self.depth.teacher(hq[:, :, 0], targets)  # (B, T, Q, dim)
            return torch.einsum("btqd,qpkd->btqpk", feats, self.heads)
        feats = hq.view(b, t, lay.motion_layers, lay.motion_parts, -1)
        return torch.einsum("btqpd,qpkd->btqpk", feats, self.heads)

    def loss(
        self, logits: torch.Tensor, targets: torch.Tensor, valid: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Hierarchically scaled cross-entropy over valid latents (B, T); returns
        (loss, per-layer CE (Q,))."""
        k = logits.shape[-1]
        ce = F.cross_entropy(logits.reshape(-1, k), targets.reshape(-1), reduction="none")
        ce = ce.view(targets.shape).mean(-1)  # (B, T, Q)
        w = torch.ones(ce.shape[:2], device=ce.device) if valid is None else valid.float()
        per_layer = (ce * w[..., None]).sum(dim=(0, 1)) / w.sum().clamp(min=1.0)  # (Q,)
        return (per_layer * self.layer_weights).mean(), per_layer.detach()

    def _ctx_mask(
        self, qpos: torch.Tensor, kpos: torch.Tensor, window: int | None = None
    ) -> torch.Tensor:
        """qpos (B, C), kpos (B, R) -> (B, C, R): causal, within the window, non-empty."""
        kp, qp = kpos[:, None, :], qpos[:, :, None]
        return (kp >= 0) & (kp <= qp) & (kp > qp - (window or self.window))

    # --- streaming --------------------------------------------------------------------
    def new_cache(
        self, batch: int, max_rollback_steps: int = 8, context_latents: int | None = None
    ) -> KVCache:
        cfg, lay = self.cfg, self.cfg.layout
        ppl = self.pattern.positions_per_latent
        per_step = lay.latents_per_step * ppl
        window = min(cfg.context_latents, context_latents or cfg.context_latents) * ppl
        ring = window + (max_rollback_steps + 1) * per_step + ppl
        dev = self.heads.device
        shape = (cfg.n_layers, batch, ring, cfg.n_kv_heads, cfg.head_dim)
        pshape = (cfg.n_layers, batch, self.prefix_capacity, cfg.n_kv_heads, cfg.head_dim)
        return KVCache(
            k=torch.zeros(shape, device=dev),
            v=torch.zeros(shape, device=dev),
            kpos=torch.full((batch, ring), -1, dtype=torch.long, device=dev),
            length=torch.zeros(batch, dtype=torch.long, device=dev),
            pk=torch.zeros(pshape, device=dev),
            pv=torch.zeros(pshape, device=dev),
            pmask=torch.zeros(batch, self.prefix_capacity, dtype=torch.bool, device=dev),
            pcond=torch.zeros(batch, cfg.dim, device=dev),
            window=window,
        )

    @torch.no_grad()
    def prefix_kv(
        self, exemplar_codes: np.ndarray | None
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """First-layer codes (Te, P) -> (K, V (L, P_cap, Hkv, D), mask (P_cap,),
        summary (dim,)) for one row; all zeros/False without an exemplar."""
        cfg = self.cfg
        cap = self.prefix_capacity
        dev = self.heads.device
        k = torch.zeros(cfg.n_layers, cap, cfg.n_kv_heads, cfg.head_dim, device=dev)
        v = torch.zeros_like(k)
        mask = torch.zeros(cap, dtype=torch.bool, device=dev)
        cond = torch.zeros(cfg.dim, device=dev)
        if exemplar_codes is None or len(exemplar_codes) == 0:
            return k, v, mask, cond
        codes = np.asarray(exemplar_codes, dtype=np.int64)[: cfg.max_exemplar_latents]
        if codes.min() < 0 or codes.max() >= cfg.layout.motion_codebook:  # a remote client's
            raise ValueError(f"exemplar codes must lie in [0, {cfg.layout.motion_codebook}), got "
                             f"{int(codes.min())}..{int(codes.max())}")
        ids = torch.from_numpy(self.pattern.prefix(codes)).to(dev)[None]  # (1, P, W)
        p = ids.shape[1]
        kv, summary = self.run_prefix(ids, torch.ones(1, p, dtype=torch.bool, device=dev))
        for i, (kk, vv) in enumerate(kv):
            k[i, :p] = kk[0]
            v[i, :p] = vv[0]
        mask[:p] = True
        return k, v, mask, summary[0]

    def set_prefix(
        self, cache: KVCache, row: int,
        kvm: tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor],
    ) -> None:
        cache.pk[:, row] = kvm[0]
        cache.pv[:, row] = kvm[1]
        cache.pmask[row] = kvm[2]
        cache.pcond[row] = kvm[3]

    @torch.no_grad()
    def prefill(self, cache: KVCache, ids: torch.Tensor, fused: bool = False) -> torch.Tensor:
        """Append ids (B, C, W) to every row's stream; returns normed hidden (B, C, dim).

        ``fused``: the inference fast path (`FastPlan`); equal to the reference ops up to
        float rounding (tested)."""
        return self._prefill(cache, ids, self.fast_plan() if fused else None)

    def _prefill(self, cache: KVCache, ids: torch.Tensor, plan: FastPlan | None) -> torch.Tensor:
        fused = plan is not None
        b, c, _ = ids.shape
        ring = cache.ring
        qpos = cache.length[:, None] + torch.arange(c, device=ids.device)  # (B, C)
        where: tuple[torch.Tensor, torch.Tensor] | slice
        start = int(cache.length[0]) if fused and b == 1 else -1
        if start >= 0 and start % ring + c <= ring:  # one row, no wrap: slices, not scatters
            where = slice(start % ring, start % ring + c)
            cache.kpos[0, where] = qpos[0]
        else:
            where = (torch.arange(b, device=ids.device)[:, None], qpos % ring)
            cache.kpos[where] = qpos  # written before attention: new keys see each other
        has_prefix = bool(cache.pmask.any())
        rope_pre = self.rope.angles(torch.full((b, 1), self.prefix_capacity)) if has_prefix else None
        ctx_mask = self._ctx_mask(qpos, cache.kpos, cache.window)
        if plan is not None:
            rope = (plan.rope_wide(self.rope, start, c) if start >= 0
                    else Rope.widen(self.rope.angles(qpos)))
            prefix = None if rope_pre is None else (rope_pre, cache.pmask[:, None, :])
            return plan.prefill(cache, ids, where, ctx_mask, rope, prefix)
        rope_q = self.rope.angles(qpos)
        ctx = AttnContext(
            rope_q=rope_q,
            rope_pre=rope_q if rope_pre is None else rope_pre,
            ctx_mask=ctx_mask,
            pre_mask=cache.pmask if has_prefix else None,
            update=lambda layer, k, v: self._write(cache, layer, where, k, v),
            prefix_kv=lambda layer: (cache.pk[layer], cache.pv[layer]) if has_prefix else None,
        )
        x = self.embed_ids(ids)
        if has_prefix:
            x = x + cache.pcond[:, None, :]  # zero for rows without an exemplar
        for i, blk in enumerate(self._blocks()):
            x = blk(x, i, ctx)
        cache.length += c
        result: torch.Tensor = self.norm(x)
        return result

    def fast_plan(self) -> FastPlan:
        """The inference plan of these weights (built once, rebuilt when one changes)."""
        plan: FastPlan | None = self.__dict__.get("_fast_plan")
        if plan is None or not plan.current():
            plan = FastPlan(self)
            self.__dict__["_fast_plan"] = plan  # not a submodule, not in the state dict
        return plan

    @staticmethod
    def _write(
        cache: KVCache,
        layer: int,
        where: tuple[torch.Tensor, torch.Tensor] | slice,  # (rows, slots), or row 0's slots
        k: torch.Tensor,
        v: torch.Tensor,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        return write_kv(cache.k[layer], cache.v[layer], where, k, v)

    def _depth_codes(self, h: torch.Tensor, hu: torch.Tensor | None,
                     mix: Callable[[torch.Tensor, torch.Tensor | None], torch.Tensor],
                     sample: Callable[[torch.Tensor], torch.Tensor]) -> torch.Tensor:
        """The parallel pattern's depth head, reference ops: codes (B, Q, P)."""
        assert self.depth is not None
        depth, lay = self.depth, self.cfg.layout
        before = torch.zeros_like(h)
        layers = []
        for q in range(lay.motion_layers):
            logits = torch.einsum("bd,pkd->bpk", depth.layer(h, before, q), self.heads[q])
            if hu is not None:
                logits = mix(logits, torch.einsum("bd,pkd->bpk", depth.layer(hu, before, q),
                                                  self.heads[q]))
            codes_q = sample(logits)  # (B, P)
            layers.append(codes_q)
            if q + 1 < lay.motion_layers:
                before = before + depth.embed_layer(codes_q, q)
        return torch.stack(layers, dim=1)

    @torch.no_grad()
    def decode_latent(
        self,
        cache: KVCache,
        pending: torch.Tensor | None,  # (B, c0, W) motion ids of the last latent, not yet fed
        audio_ids: torch.Tensor,  # (B, audio_positions, W)
        sample: Callable[[torch.Tensor], torch.Tensor],
        guide: tuple[KVCache, float] | None = None,
        fused: bool = False,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Generate one latent: returns (codes (B, Q, P), new pending ids (B, c, W)).

        ``guide = (uncond_cache, scale)`` turns on classifier-free guidance: the same ids
        also go through ``uncond_cache`` (the context without the exemplar) and the logits
        become ``u + scale * (c - u)``; both caches advance with the sampled codes.
        ``fused``: the inference fast path (`FastPlan`; equal up to float rounding)."""
        lay = self.cfg.layout
        chunk = audio_ids if pending is None else torch.cat([pending, audio_ids], dim=1)
        plan = self.fast_plan() if fused else None
        h = self._prefill(cache, chunk, plan)[:, -1]  # (B, dim) at the last audio position
        hu = None if guide is None else self._prefill(guide[0], chunk, plan)[:, -1]
        scale = 1.0 if guide is None else guide[1]

        def mix(cond: torch.Tensor, uncond: torch.Tensor | None) -> torch.Tensor:
            return cond if uncond is None else uncond + scale * (cond - uncond)

        b = h.shape[0]
        vocab = self.pattern.vocab
        if self.depth is not None:
            if plan is not None:
                codes = plan.depth_codes(h, hu, scale, sample)
                return codes, plan.motion_block(codes)
            codes = self._depth_codes(h, hu, mix, sample)
            new_pending = torch.from_numpy(
                self.pattern.motion_block(codes.cpu().numpy())
            ).to(h.device)
            return codes, new_pending
        # flattened: one transformer pass per motion code.
        n = lay.motion_streams
        heads = self.heads.view(n, lay.motion_codebook, -1)
        out = torch.empty(b, n, dtype=torch.long, device=h.device)
        offsets = vocab.motion_offset + torch.arange(n, device=h.device) * lay.motion_codebook
        for i in range(n):
            logits = mix((h @ heads[i].T)[:, None], None if hu is None else (hu @ heads[i].T)[:, None])
            out[:, i] = sample(logits)[:, 0]  # logits (B, 1, K)
            tok = (out[:, i] + offsets[i]).view(b, 1, 1)
            if i + 1 < n:
                h = self._prefill(cache, tok, plan)[:, -1]
                if guide is not None:
                    hu = self._prefill(guide[0], tok, plan)[:, -1]
            else:
                new_pending = tok
        return out.view(b, lay.motion_layers, lay.motion_parts), new_pending
