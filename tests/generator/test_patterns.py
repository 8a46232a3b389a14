"""Codebook patterns: pure layout arithmetic."""

from __future__ import annotations

import numpy as np
import pytest

from echoagent.generator.patterns import CodeLayout, get_pattern

LAY = CodeLayout()


def codes(t: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return (rng.integers(0, 512, size=(t, 10, 2)), rng.integers(0, 512, size=(t, 6, 3)))


def test_flattened_layout_matches_the_paper_context() -> None:
    p = get_pattern("flattened")
    a, m = codes(30)  # 4 s at 7.5 Hz
    seq = p.build(a, m)
    assert seq.shape == (30 * 38, 1)
    n_audio = sum(1 for i in seq[:, 0] if i < p.vocab.motion_offset)
    assert n_audio == 600 and len(seq) - n_audio == 540  # the paper's 600 + 540 tokens
    # latent 0: audio frame-major, then motion layer-major (all parts of layer 0 first)
    first = seq[:38, 0]
    assert first[0] == a[0, 0, 0] and first[1] == a[0, 0, 1] + 512
    assert first[20] - p.vocab.motion_offset == m[0, 0, 0]
    assert first[21] - p.vocab.motion_offset == m[0, 0, 1] + 512
    assert first[23] - p.vocab.motion_offset == m[0, 1, 0] + 3 * 512
    # the output before each motion code predicts it
    assert list(p.query_offsets()) == list(range(19, 37))


def test_parallel_layout_sums_a_latent_into_two_positions() -> None:
    p = get_pattern("parallel")
    a, m = codes(3)
    seq = p.build(a, m)
    assert seq.shape == (6, 20)
    assert p.positions_per_latent == 2 and p.sequential_passes_per_latent == 1
    audio_pos, motion_pos = seq[2], seq[3]  # latent 1
    assert np.array_equal(audio_pos, p.vocab.audio_ids(a[1]).reshape(-1))
    assert np.array_equal(motion_pos[:18], p.vocab.motion_ids(m[1]).reshape(-1))
    assert np.all(motion_pos[18:] == p.vocab.pad)


@pytest.mark.parametrize("name", ["flattened", "parallel"])
def test_ids_are_unique_per_stream_and_in_range(name: str) -> None:
    p = get_pattern(name)
    v = p.vocab
    a = np.full((1, 10, 2), 511)
    m = np.full((1, 6, 3), 511)
    ids = p.build(a, m)
    real = ids[ids != v.pad]
    assert len(set(real.tolist())) == 38  # every stream has its own id range
    assert real.max() < v.exemplar_offset
    ex = p.prefix(np.array([[0, 1, 511]]))
    ex_real = ex[ex != v.pad]
    assert ex_real.min() >= v.exemplar_offset and ex_real.max() < v.pad < v.size


def test_prefix_layouts() -> None:
    ex = np.random.default_rng(0).integers(0, 512, size=(5, 3))
    assert get_pattern("flattened").prefix(ex).shape == (15, 1)
    assert get_pattern("parallel").prefix(ex).shape == (5, 20)


def test_batch_dims_and_unknown_pattern() -> None:
    a, m = codes(4)
    p = get_pattern("parallel")
    batched = p.build(np.stack([a, a]), np.stack([m, m]))
    assert batched.shape == (2, 8, 20) and np.array_equal(batched[0], p.build(a, m))
    with pytest.raises(ValueError):
        get_pattern("delay")
