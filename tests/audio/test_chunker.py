from __future__ import annotations

import numpy as np
import pytest

from echoagent.audio.chunker import StepChunker
from echoagent.constants import SAMPLES_PER_STEP


def test_default_step_is_6400() -> None:
    assert StepChunker().step == SAMPLES_PER_STEP == 6400


def test_chunker_preserves_order_across_random_pushes() -> None:
    rng = np.random.default_rng(0)
    ch = StepChunker(step=100)
    signal = rng.standard_normal(5000).astype(np.float32)
    out: list[np.ndarray] = []
    i = 0
    while i < signal.size:
        n = min(int(rng.integers(0, 450)), signal.size - i)
        ch.push(signal[i : i + n])
        i += n
        while (step := ch.pop()) is not None:
            assert step.shape == (100,)
            out.append(step)
        assert ch.pending == i - 100 * len(out)
        assert ch.pending < 100
    got = np.concatenate(out)
    assert np.array_equal(got, signal[: got.size])
    tail = ch.drain_padded()
    rest = signal[got.size :]
    if rest.size:
        assert len(tail) == 1
        assert np.array_equal(tail[0][: rest.size], rest)
        assert not tail[0][rest.size :].any()
    assert ch.pending == 0 and ch.drain_padded() == []


def test_popped_step_is_a_copy() -> None:
    ch = StepChunker(step=4)
    ch.push(np.ones(4))
    a = ch.pop()
    assert a is not None
    ch.push(np.full(4, 2.0))
    assert np.array_equal(a, np.ones(4))


def test_clear_and_drain_many_steps() -> None:
    ch = StepChunker(step=10)
    ch.push(np.arange(35))
    assert ch.pop() is not None
    steps = ch.drain_padded()
    assert [s.size for s in steps] == [10, 10, 10]
    assert steps[-1].tolist() == [30, 31, 32, 33, 34, 0, 0, 0, 0, 0]
    ch.push(np.arange(7))
    assert ch.clear() == 7 and ch.pending == 0 and ch.pop() is None


def test_big_push_grows_buffer() -> None:
    ch = StepChunker(step=8)
    data = np.arange(1000, dtype=np.float32)
    ch.push(data)
    assert ch.pending == 1000
    got = np.concatenate([ch.pop() for _ in range(125)])  # type: ignore[misc]
    assert np.array_equal(got, data)


def test_bad_step() -> None:
    with pytest.raises(ValueError):
        StepChunker(step=0)
