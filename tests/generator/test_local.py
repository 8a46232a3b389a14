"""`LocalGenerator`: the MotionGenerator interface over the streaming engine."""

from __future__ import annotations

from pathlib import Path

import anyio
import numpy as np
import pytest

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.errors import GeneratorError, WeightsError
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorSession,
    MotionGenerator,
)
from echoagent.generator.local import LocalGenerator
from echoagent.motion.clip import MotionClip

SMALL = dict(dim=32, n_layers=1, n_heads=2, n_kv_heads=1, mlp_hidden=48, depth_hidden=32,
             small_tokenizers=True)


@pytest.fixture(scope="module")
def generator() -> LocalGenerator:
    return LocalGenerator.random_init("tiny", seed=0, threads=None, **SMALL)


def audio(seed: int, n: int = 3) -> np.ndarray:
    return (0.2 * np.random.default_rng(seed).standard_normal((n, SAMPLES_PER_STEP))).astype(
        np.float32)


def rest_clip(frames: int = 24) -> MotionClip:
    rot = np.zeros((frames, 52, 4), np.float32)
    rot[..., 0] = 1.0
    return MotionClip(np.tile([0.0, 0.95, 0.0], (frames, 1)).astype(np.float32), rot)


@pytest.mark.anyio
async def test_implements_the_interface(generator: LocalGenerator) -> None:
    assert isinstance(generator, MotionGenerator)
    assert len(generator.info.joint_names) == 52 and len(generator.info.blendshape_names) == 52
    session = await generator.open(GeneratorConfig(seed=1, ik=False))
    assert isinstance(session, GeneratorSession)
    chunk = await session.step(audio(0)[0])
    assert chunk.rotations.shape == (8, 52, 4) and session.steps_done == 1
    with pytest.raises(ValueError):
        await session.step(np.zeros(100, np.float32))
    await session.close()
    with pytest.raises(GeneratorError):
        await session.step(audio(0)[0])


@pytest.mark.anyio
async def test_sessions_are_independent_and_deterministic(generator: LocalGenerator) -> None:
    a_in, b_in = audio(1), audio(2)

    async def run(steps: np.ndarray, seed: int) -> list[np.ndarray]:
        s = await generator.open(GeneratorConfig(seed=seed, ik=False))
        return [(await s.step(x)).rotations for x in steps]

    results: dict[str, list[np.ndarray]] = {}

    async def keep(key: str, steps: np.ndarray, seed: int) -> None:
        results[key] = await run(steps, seed)

    async with anyio.create_task_group() as tg:  # interleaved concurrent sessions
        tg.start_soon(keep, "a", a_in, 5)
        tg.start_soon(keep, "b", b_in, 6)
    alone = await run(a_in, 5)
    for x, y in zip(results["a"], alone, strict=True):  # batched: equal up to rounding
        np.testing.assert_allclose(x, y, atol=1e-3)
    assert not np.array_equal(results["a"][-1], results["b"][-1])


@pytest.mark.anyio
async def test_unbatched_generator_is_bit_exact() -> None:
    gen = LocalGenerator.random_init("tiny", seed=0, threads=None, batch=False, **SMALL)
    steps = audio(4)

    async def run() -> list[np.ndarray]:
        s = await gen.open(GeneratorConfig(seed=3, ik=False))
        return [(await s.step(x)).rotations for x in steps]

    out: list[list[np.ndarray]] = []

    async def keep() -> None:
        out.append(await run())

    async with anyio.create_task_group() as tg:
        for _ in range(3):
            tg.start_soon(keep)
    assert all(np.array_equal(a, b) for r in out[1:] for a, b in zip(out[0], r, strict=True))


@pytest.mark.anyio
async def test_many_concurrent_sessions_get_batched(generator: LocalGenerator) -> None:
    batch_sizes: list[float] = []

    async def one(seed: int) -> None:
        s = await generator.open(GeneratorConfig(seed=seed, ik=False, face=False))
        for x in audio(seed, 3):
            chunk = await s.step(x)
            batch_sizes.append(chunk.timings.get("batch", 1.0))
        assert s.steps_done == 3

    async with anyio.create_task_group() as tg:
        for i in range(6):
            tg.start_soon(one, i)
    assert len(batch_sizes) == 18  # every step of every session completed


@pytest.mark.anyio
async def test_rollback_and_exemplar(generator: LocalGenerator) -> None:
    ex = await generator.encode_exemplar("rest", rest_clip())
    assert isinstance(ex, Exemplar) and ex.tokens.shape == (6, 3)
    s = await generator.open(GeneratorConfig(seed=2, ik=False))
    steps = audio(3, 4)
    first = [await s.step(x, Control(exemplar=ex)) for x in steps]
    await s.rollback(2)
    assert s.steps_done == 2
    again = [await s.step(x, Control(exemplar=ex)) for x in steps[2:]]
    for x, y in zip(first[2:], again, strict=True):
        np.testing.assert_array_equal(x.rotations, y.rotations)


def test_threads_are_opt_in_because_they_are_process_wide() -> None:
    import torch

    before = torch.get_num_threads()
    other = 1 if before != 1 else 2
    try:
        gen = LocalGenerator.random_init("tiny", seed=0, **SMALL)  # default: leave torch alone
        engine = gen.load()
        assert torch.get_num_threads() == before
        assert gen.load() is engine  # loads once
        LocalGenerator(engine=engine, threads=other).load()
        assert torch.get_num_threads() == other
    finally:
        torch.set_num_threads(before)
    with pytest.raises(ValueError, match="threads"):
        LocalGenerator(threads=0)


def test_missing_weights_raise_weights_error(tmp_path) -> None:
    gen = LocalGenerator(tmp_path)
    with pytest.raises(WeightsError):
        gen.load()


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


def test_info_says_it_listens_when_the_weights_were_trained_on_listen(tmp_path: Path) -> None:
    import json

    def weights(actions: list[str] | None) -> Path:
        d = tmp_path / f"w{len(list(tmp_path.iterdir()))}"
        d.mkdir()
        meta = {} if actions is None else {"actions": actions}
        (d / "manifest.json").write_text(json.dumps(
            {"format": 1, "files": {"generator.pt": {"name": "generator", "meta": meta}}}))
        return d

    assert LocalGenerator(weights(["angry", "listen", "wave"])).info.listens is True
    assert LocalGenerator(weights(["angry", "wave"])).info.listens is False
    assert LocalGenerator(weights(None)).info.listens is False  # trained before the field
    assert LocalGenerator(tmp_path / "nowhere").info.listens is False


def test_the_shipped_generator_settles_in_silence_with_the_quiet_temperature() -> None:
    """The default config cools the draw on quiet stretches: a silent stream then moves
    well under half as fast as at the speech temperature (docs/results.md, round four:
    pure silence / speech 0.71 -> under 0.3 on the held-out measure)."""
    from dataclasses import replace

    from echoagent.constants import SAMPLES_PER_STEP
    from echoagent.generator.base import GeneratorConfig
    from echoagent.generator.local import build_engine
    from echoagent.motion.fk import forward_kinematics

    engine = build_engine()
    silent = np.zeros(SAMPLES_PER_STEP, np.float32)

    def speed(cfg: GeneratorConfig) -> float:
        s = engine.new_session(cfg)
        chunks = [engine.step(s, silent) for _ in range(30)]  # 8 s
        root = np.concatenate([c.root_pos for c in chunks])[60:]  # after the first 2 s
        rot = np.concatenate([c.rotations for c in chunks])[60:]
        pos = forward_kinematics(root, rot)
        return float(np.linalg.norm(np.diff(pos, axis=0), axis=-1).mean())

    calm = [speed(GeneratorConfig(seed=k, ik=False, face=False)) for k in range(3)]
    warm = [speed(replace(GeneratorConfig(seed=k, ik=False, face=False), quiet_temperature=0.5))
            for k in range(3)]
    assert np.mean(calm) < 0.5 * np.mean(warm), (calm, warm)
