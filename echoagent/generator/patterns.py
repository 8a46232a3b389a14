"""Codebook patterns: how audio and motion RVQ codes become one autoregressive stream.

A pattern is a pure description (no parameters, no torch modules). Per *latent step*
(7.5 Hz; 133 ms; 10 audio frames and 4 motion frames) the generator sees

    audio codes  (F=10 frames, La=2 layers)      -> ids of streams a[f, l]
    motion codes (Q=6 layers, P=3 parts)         -> ids of streams m[q, p]

and a pattern decides how those 38 codes are laid out as sequence *positions*. One
position may hold several codes, whose embeddings are summed (every stream has its own
embedding table, so a sum of distinct tables loses no information about which code is
where). Two patterns exist:

``flattened`` (the paper, after MusicGen): every code is its own position, audio first
(frame-major), then motion layer-major (all parts of layer 0, then layer 1, ...):

    | a00 a01 a10 a11 ... a91 | m00 m01 m02 m10 ... m52 |   38 positions per latent

The output at the position *before* each motion code predicts it, so one latent needs 18
sequential forward passes of the whole transformer.

``parallel`` (the fast option, after Moshi's depth transformer): one position holds all
audio codes of the latent, the next holds all its motion codes:

    | a[0..9, 0..1] | m[0..5, 0..2] |                          2 positions per latent

The transformer's output at the audio position conditions a small *depth* head that
predicts the 18 motion codes layer by layer (all 3 parts of one layer in parallel, each
layer conditioned on the codes chosen for the coarser layers). One latent costs one
transformer pass plus six tiny depth passes.

Exemplar control tokens (first-layer motion codes of a reference clip, one per part) form
a prefix laid out the same way: one code per position (flattened) or one position per
latent (parallel).

Ids are in one unified vocabulary (see `Vocab`); ``vocab.pad`` marks empty slots.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import get_args

import numpy as np
import numpy.typing as npt

from echoagent.constants import LATENTS_PER_STEP, PatternName


@dataclass(frozen=True)
class CodeLayout:
    """The shape of one latent step's codes (the agreed tokenizer shapes)."""

    audio_frames: int = 10  # 75 Hz audio frames per 7.5 Hz latent
    audio_layers: int = 2
    audio_codebook: int = 512
    motion_layers: int = 6
    motion_parts: int = 3  # upper, lower, hands (skeleton.PART_NAMES order)
    motion_codebook: int = 512
    latents_per_step: int = LATENTS_PER_STEP  # 8 frames per step = 2 latents of 4 frames

    @property
    def audio_streams(self) -> int:
        return self.audio_frames * self.audio_layers

    @property
    def motion_streams(self) -> int:
        return self.motion_layers * self.motion_parts


@dataclass(frozen=True)
class Vocab:
    """Offsets of every stream in the unified id space.

    [audio a[f,l]] [motion m[q,p]] [exemplar e[p]] then ``pad`` (a zero embedding).
    """

    layout: CodeLayout

    @property
    def motion_offset(self) -> int:
        return self.layout.audio_streams * self.layout.audio_codebook

    @property
    def exemplar_offset(self) -> int:
        return self.motion_offset + self.layout.motion_streams * self.layout.motion_codebook

    @property
    def pad(self) -> int:
        return self.exemplar_offset + self.layout.motion_parts * self.layout.motion_codebook

    @property
    def size(self) -> int:
        """Embedding rows, including the pad row."""
        return self.pad + 1

    def audio_ids(self, codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., F, La) codes -> (..., F, La) unified ids."""
        lay = self.layout
        stream = np.arange(lay.audio_streams, dtype=np.int64).reshape(
            lay.audio_frames, lay.audio_layers
        )
        return codes + stream * lay.audio_codebook

    def motion_ids(self, codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., Q, P) codes -> (..., Q, P) unified ids."""
        lay = self.layout
        stream = np.arange(lay.motion_streams, dtype=np.int64).reshape(
            lay.motion_layers, lay.motion_parts
        )
        return codes + self.motion_offset + stream * lay.motion_codebook

    def exemplar_ids(self, codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., P) first-layer codes -> (..., P) unified ids."""
        lay = self.layout
        return codes + self.exemplar_offset + np.arange(lay.motion_parts) * lay.motion_codebook


@dataclass(frozen=True)
class Pattern:
    """A codebook pattern: pure layout arithmetic shared by training and streaming."""

    name: PatternName
    layout: CodeLayout = CodeLayout()

    @property
    def vocab(self) -> Vocab:
        return Vocab(self.layout)

    # --- main sequence ----------------------------------------------------------------
    @property
    def positions_per_latent(self) -> int:
        lay = self.layout
        return lay.audio_streams + lay.motion_streams if self.name == "flattened" else 2

    @property
    def audio_positions(self) -> int:
        """Positions the audio of one latent occupies (they come first in the latent)."""
        return self.layout.audio_streams if self.name == "flattened" else 1

    @property
    def width(self) -> int:
        """Codes per position (the summed-embedding width; pad fills the rest)."""
        lay = self.layout
        return 1 if self.name == "flattened" else max(lay.audio_streams, lay.motion_streams)

    @property
    def sequential_passes_per_latent(self) -> int:
        """Transformer passes needed to decode one latent's motion codes."""
        return self.layout.motion_streams if self.name == "flattened" else 1

    def audio_block(self, audio_codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., F, La) codes of one latent -> (..., audio_positions, width) ids."""
        ids = self.vocab.audio_ids(audio_codes)
        lead = ids.shape[:-2]
        flat = ids.reshape(*lead, self.layout.audio_streams)  # frame-major
        if self.name == "flattened":
            return flat[..., :, None]
        return self._pad_to_width(flat)[..., None, :]

    def motion_block(self, motion_codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., Q, P) codes of one latent -> (..., motion positions, width) ids."""
        ids = self.vocab.motion_ids(motion_codes)
        lead = ids.shape[:-2]
        flat = ids.reshape(*lead, self.layout.motion_streams)  # layer-major
        if self.name == "flattened":
            return flat[..., :, None]
        return self._pad_to_width(flat)[..., None, :]

    def build(
        self, audio_codes: npt.NDArray[np.int64], motion_codes: npt.NDArray[np.int64]
    ) -> npt.NDArray[np.int64]:
        """Interleave T latents: audio (..., T, F, La), motion (..., T, Q, P) ->
        ids (..., T * positions_per_latent, width)."""
        a = self.audio_block(audio_codes)  # (..., T, Pa, W)
        m = self.motion_block(motion_codes)  # (..., T, Pm, W)
        seq = np.concatenate([a, m], axis=-2)  # (..., T, ppl, W)
        return seq.reshape(*seq.shape[:-3], -1, seq.shape[-1])

    def query_offsets(self) -> npt.NDArray[np.int64]:
        """Offsets within a latent whose outputs predict motion.

        flattened: 18 offsets, the i-th predicts motion stream i (layer-major);
        parallel: one offset (the audio position) that feeds the depth head.
        """
        lay = self.layout
        if self.name == "flattened":
            start = lay.audio_streams - 1
            return np.arange(start, start + lay.motion_streams, dtype=np.int64)
        return np.array([0], dtype=np.int64)

    # --- exemplar prefix --------------------------------------------------------------
    @property
    def prefix_positions_per_latent(self) -> int:
        return self.layout.motion_parts if self.name == "flattened" else 1

    def prefix(self, exemplar_codes: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        """(..., Te, P) first-layer codes -> (..., Te * prefix_ppl, width) ids."""
        ids = self.vocab.exemplar_ids(exemplar_codes)  # (..., Te, P)
        if self.name == "flattened":
            return ids.reshape(*ids.shape[:-2], -1)[..., None]
        return self._pad_to_width(ids)

    def _pad_to_width(self, ids: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
        pad = self.width - ids.shape[-1]
        if pad <= 0:
            return ids
        fill = np.full((*ids.shape[:-1], pad), self.vocab.pad, dtype=np.int64)
        return np.concatenate([ids, fill], axis=-1)


def get_pattern(name: str, layout: CodeLayout | None = None) -> Pattern:
    for known in get_args(PatternName):
        if name == known:
            return Pattern(known, layout or CodeLayout())
    raise ValueError(f"unknown codebook pattern {name!r}; use 'flattened' or 'parallel'")
