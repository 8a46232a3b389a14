"""`LocalGenerator`: the bundled reference model, in process.

    generator = LocalGenerator()                        # shipped weights, CPU
    session = await generator.open(GeneratorConfig(seed=1))
    chunk = await session.step(audio_6400)              # MotionChunk (8 frames + face)

Compute runs in a worker thread (``anyio.to_thread.run_sync``) so the event loop keeps
serving sockets. Sessions are independent (each has its own KV cache, sampler, decoder,
face and IK state); the same seed and the same inputs give the same motion.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import anyio
import numpy as np
import numpy.typing as npt

from echoagent.errors import WeightsError
from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    MotionChunk,
    check_step_audio,
)
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import JOINT_NAMES

if TYPE_CHECKING:
    from echoagent.generator.engine import SessionState, StreamingEngine
    from echoagent.generator.lm import MotionLM

GENERATOR_WEIGHTS = "generator"
VERSION = "0.1.0"


def load_lm(directory: Path | str | None = None, name: str = GENERATOR_WEIGHTS) -> MotionLM:
    """The shipped (or a user's) generator LM from a weights directory, in eval mode."""
    from echoagent.generator.lm import LMConfig, MotionLM
    from echoagent.generator.weights import load_state_into, load_weights

    payload = load_weights(name, directory)
    model = MotionLM(LMConfig.from_dict(payload["config"]))
    load_state_into(model, payload["state_dict"], name)
    return model.eval()


def _trained_on(family: str, weights: Path | str | None) -> bool:
    """Whether the generator's manifest lists ``family`` among its trained actions (an
    unreadable manifest: no; `load` reports it)."""
    from echoagent.generator.weights import read_manifest

    try:
        files = read_manifest(weights)["files"]
    except WeightsError:
        return False
    meta = files.get(f"{GENERATOR_WEIGHTS}.pt", {}).get("meta", {})
    return family in meta.get("actions", ())


def build_engine(
    weights: Path | str | None = None,
    *,
    device: str = "cpu",
    lm_name: str = GENERATOR_WEIGHTS,
    lm_dir: Path | str | None = None,
    reference: bool = False,
) -> StreamingEngine:
    """A `StreamingEngine` from a weights directory (default: the shipped weights); the LM
    may come from another directory (``lm_dir``) and file (``lm_name``), e.g. a variant.
    ``reference`` selects the reference path (whole-history motion decoding, reference
    LM ops) for A/B benchmarks."""
    from echoagent.generator.engine import StreamingEngine
    from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer

    return StreamingEngine(
        load_lm(lm_dir if lm_dir is not None else weights, lm_name),
        load_audio_tokenizer(weights),
        load_motion_tokenizer(weights),
        device=device,
        reference=reference,
    )


def random_engine(
    preset: str = "tiny", *, pattern: str = "parallel", seed: int = 0, device: str = "cpu",
    small_tokenizers: bool = False, reference: bool = False, **overrides: Any,
) -> StreamingEngine:
    """An engine with random-init models of the shipped shapes (tests, GPU benchmarks);
    ``small_tokenizers`` shrinks the tokenizers' widths (same code shapes) for fast tests."""
    import torch

    from echoagent.generator.audio_tokenizer import AudioTokenizer, AudioTokenizerConfig
    from echoagent.generator.engine import StreamingEngine
    from echoagent.generator.lm import MotionLM
    from echoagent.generator.lm import preset as lm_preset
    from echoagent.generator.motion_tokenizer import MotionTokenizer, MotionTokenizerConfig

    torch.manual_seed(seed)
    at_cfg, mt_cfg = AudioTokenizerConfig(), MotionTokenizerConfig()
    if small_tokenizers:
        at_cfg = AudioTokenizerConfig(dim=16, layers=1)
        mt_cfg = MotionTokenizerConfig(dim=16, heads=2, enc_layers=1, lat_layers=1,
                                       dec_layers=1, window=8, latent_dim=16)
    return StreamingEngine(
        MotionLM(lm_preset(preset, pattern=pattern, **overrides)),
        AudioTokenizer(at_cfg),
        MotionTokenizer(mt_cfg),
        device=device,
        reference=reference,
    )


@dataclass(eq=False)
class _Request:
    state: SessionState
    audio: npt.NDArray[np.float32]
    control: Control | None
    done: threading.Event = field(default_factory=threading.Event)
    lead: bool = False  # handed the batcher's leadership while waiting
    result: MotionChunk | None = None
    error: BaseException | None = None


class _Batcher:
    """Continuous batching of concurrent steps of different sessions.

    Each step call (in its own worker thread) queues a request. If no batch is running,
    the caller becomes the *leader*: it takes every queued request (up to ``max_batch``),
    runs them as one `StreamingEngine.step_batch`, and repeats until its own request is
    done; then it hands leadership to the oldest waiting request, so no caller serves
    others for long. Requests that arrive while a batch runs join the next one: under
    load, batches grow by themselves, with no waiting when there is no load.
    """

    def __init__(self, engine: StreamingEngine, max_batch: int = 16) -> None:
        self.engine = engine
        self.max_batch = max_batch
        self._lock = threading.Lock()
        self._queue: list[_Request] = []
        self._busy = False

    def step(self, state: SessionState, audio: npt.NDArray[np.float32],
             control: Control | None) -> MotionChunk:
        req = _Request(state, audio, control)
        with self._lock:
            self._queue.append(req)
            lead = not self._busy
            self._busy = True
        while not lead:
            req.done.wait()
            if req.lead and req.result is None and req.error is None:
                req.done.clear()
                lead = True
            else:
                break
        if lead:
            self._lead(req)
        if req.error is not None:
            raise req.error
        assert req.result is not None
        return req.result

    def _lead(self, mine: _Request) -> None:
        while True:
            with self._lock:
                if mine.result is not None or mine.error is not None:
                    if self._queue:  # hand over: the oldest waiter leads next
                        nxt = self._queue[0]
                        nxt.lead = True
                        nxt.done.set()
                    else:
                        self._busy = False
                    return
                batch = self._queue[: self.max_batch]
                del self._queue[: self.max_batch]
            try:
                if len(batch) == 1:
                    chunks = [self.engine.step(batch[0].state, batch[0].audio, batch[0].control)]
                else:
                    chunks = self.engine.step_batch([r.state for r in batch],
                                                    [r.audio for r in batch],
                                                    [r.control for r in batch])
                for r, c in zip(batch, chunks, strict=True):
                    r.result = c
            except BaseException as err:  # every caller of the batch sees the failure
                for r in batch:
                    r.error = err
            for r in batch:
                if r is not mine:
                    r.done.set()


class LocalSession:
    """One motion stream of a `LocalGenerator`."""

    def __init__(
        self, engine: StreamingEngine, state: SessionState, batcher: _Batcher | None = None
    ) -> None:
        self._engine = engine
        self._state = state
        self._batcher = batcher
        self._lock = anyio.Lock()  # step/rollback are serialised per session
        self._closed = False

    @property
    def steps_done(self) -> int:
        return self._state.steps_done

    @property
    def config(self) -> GeneratorConfig:
        return self._state.config

    def _check_open(self) -> None:
        if self._closed:
            from echoagent.errors import GeneratorError

            raise GeneratorError("this generator session is closed")

    async def step(
        self, audio: npt.NDArray[np.float32], control: Control | None = None
    ) -> MotionChunk:
        self._check_open()
        a = check_step_audio(audio, self._state.config.step.samples)
        step = self._batcher.step if self._batcher is not None else self._engine.step
        async with self._lock:
            return await anyio.to_thread.run_sync(step, self._state, a, control)

    async def rollback(self, n_steps: int) -> None:
        self._check_open()
        async with self._lock:
            await anyio.to_thread.run_sync(self._engine.rollback, self._state, n_steps)

    async def close(self) -> None:
        self._closed = True

    def memory_bytes(self) -> int:
        return self._engine.memory_bytes(self._state)


class LocalGenerator:
    """The in-process reference generator (implements `MotionGenerator`).

    weights: a weights directory (default: the package's shipped weights);
    device:  a torch device string ("cpu", "cuda");
    threads: opt-in: set torch's intra-op thread count when the models load. This is a
             process-wide setting (`torch.set_num_threads`): it changes every other torch
             user in the process too, so only the process's owner should pass it (the CLI
             passes 1). The model is bound by the latency of many small ops, for which one
             thread is fastest. None (the default) leaves torch's setting alone;
    engine:  a ready `StreamingEngine` (tests, benchmarks); overrides ``weights``;
    batch:   step concurrent sessions as one batch (continuous batching: one LM and one
             decoder pass for every session whose step is waiting). Results equal
             unbatched stepping up to float rounding; ``batch=False`` makes every session
             bit-for-bit independent of the others' timing.
    The models load on first use, in a worker thread; `load` loads them now.
    """

    def __init__(
        self,
        weights: Path | str | None = None,
        *,
        device: str = "cpu",
        threads: int | None = None,
        engine: StreamingEngine | None = None,
        batch: bool = True,
    ) -> None:
        if threads is not None and threads < 1:
            raise ValueError(f"threads must be >= 1 or None, got {threads}")
        self._weights = weights
        self._device = device
        self._threads = threads
        self._engine = engine
        self._batch = batch
        self._batcher: _Batcher | None = None
        self._load_lock = threading.Lock()
        self._listening: bool | None = None

    @classmethod
    def random_init(
        cls, preset: str = "tiny", *, pattern: str = "parallel", seed: int = 0,
        device: str = "cpu", threads: int | None = None, batch: bool = True, **overrides: Any,
    ) -> LocalGenerator:
        """Random-init models of the shipped shapes (tests, GPU benchmarks of ``paper``)."""
        engine = random_engine(preset, pattern=pattern, seed=seed, device=device, **overrides)
        return cls(engine=engine, threads=threads, batch=batch)

    @property
    def info(self) -> GeneratorInfo:
        from echoagent.motion.face import ARKIT_BLENDSHAPES

        return GeneratorInfo(
            name="echoagent-local", version=VERSION, joint_names=JOINT_NAMES,
            blendshape_names=ARKIT_BLENDSHAPES, listens=self._listens(),
        )

    def _listens(self) -> bool:
        """Whether the weights were trained on the `listen` family (their manifest says)."""
        if self._listening is None:
            self._listening = (self._engine is None or self._weights is not None) \
                and _trained_on("listen", self._weights)  # an engine handed in: unknown
        return self._listening

    def load(self) -> StreamingEngine:
        """Load the models now (blocking: call it from a worker thread in async code) and
        return the engine; later calls return the same engine. Raises `WeightsError` for
        missing or corrupt weights, so a server can fail before it listens."""
        with self._load_lock:
            if self._threads is not None:
                import torch

                if torch.get_num_threads() != self._threads:
                    torch.set_num_threads(self._threads)
            if self._engine is None:
                self._engine = build_engine(self._weights, device=self._device)
            if self._batch and (self._batcher is None or self._batcher.engine is not self._engine):
                self._batcher = _Batcher(self._engine)
            return self._engine

    async def open(self, config: GeneratorConfig | None = None) -> LocalSession:
        engine = await anyio.to_thread.run_sync(self.load)
        state = await anyio.to_thread.run_sync(engine.new_session, config or GeneratorConfig())
        return LocalSession(engine, state, self._batcher if self._batch else None)

    async def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        engine = await anyio.to_thread.run_sync(self.load)
        return await anyio.to_thread.run_sync(engine.encode_exemplar, name, clip)

    async def aclose(self) -> None:
        self._engine = None
