"""Latency the avatar adds inside voice pipelines: audio frame in -> audio frame out.

    .venv/bin/python benchmarks/bench_pipelines.py [--utterances 12] [--generator fake|local]

Pipecat: a real pipeline (Pipecat's `PipelineWorker` and `WorkerRunner`) with
`EchoAvatarService` and a recording processor after it; each utterance is 0.5 s of speech
pushed as TTS frames (20 ms, 16 kHz, as fast as a TTS service bursts them) at a random
phase of the avatar's 266.7 ms step clock. We time from queueing the first speech frame
to the first `TTSAudioRawFrame` reaching the recorder.

LiveKit: `AvatarWorker` fed through livekit-agents' `QueueAudioOutput` (capture_frame,
10 ms frames at 48 kHz); from the first `capture_frame` to the first audio frame the
worker hands its output.

Without the avatar both paths pass audio on in well under a millisecond, so the numbers
are the avatar's added latency. Its expected range is one to two steps (266.7-533 ms)
less the 40 ms lead: audio waits for the next step that has not started, steps run one
step ahead of playout (``lookahead=1``) so each packet is ready when it is due, and each
packet goes out 40 ms before it is due.
"""

from __future__ import annotations

import argparse
import asyncio
import random
import time
from typing import Any

import numpy as np

from echoagent.testing import FakeGenerator, tone


def generator(name: str) -> Any:
    if name == "fake":
        return FakeGenerator()
    from echoagent.generator.local import LocalGenerator

    return LocalGenerator()


def pcm(seconds: float, rate: int) -> np.ndarray:
    return (tone(seconds, sample_rate=rate) * 32767).round().astype("<i2")


async def pipecat_latencies(n: int, gen: str, seed: int) -> list[float]:
    from pipecat.frames.frames import Frame, TTSAudioRawFrame, TTSStartedFrame, TTSStoppedFrame
    from pipecat.pipeline.pipeline import Pipeline
    from pipecat.pipeline.worker import PipelineWorker
    from pipecat.processors.frame_processor import FrameDirection, FrameProcessor
    from pipecat.workers.runner import WorkerRunner

    from adapters.pipecat import EchoAvatarService

    first_out: dict[str, float] = {}

    class Recorder(FrameProcessor):  # type: ignore[misc]
        def __init__(self) -> None:
            super().__init__(enable_direct_mode=True)

        async def process_frame(self, frame: Frame, direction: FrameDirection) -> None:
            await super().process_frame(frame, direction)
            if isinstance(frame, TTSAudioRawFrame) and frame.context_id not in first_out:
                first_out[str(frame.context_id)] = time.perf_counter()
            await self.push_frame(frame, direction)

    svc = EchoAvatarService(generator(gen))
    worker = PipelineWorker(Pipeline([svc, Recorder()]), cancel_on_idle_timeout=False)
    started = asyncio.Event()

    @worker.event_handler("on_pipeline_started")
    async def _started(*_: Any) -> None:
        started.set()

    rng = random.Random(seed)
    audio = pcm(0.5, 16_000).tobytes()
    latencies: list[float] = []

    async def drive() -> None:
        from pipecat.frames.frames import EndFrame

        await started.wait()
        await asyncio.sleep(1.0)
        for k in range(n):
            ctx = f"u{k}"
            await asyncio.sleep(0.8 + rng.random() * 0.27)  # a random phase of the step clock
            t_in = time.perf_counter()
            await worker.queue_frame(TTSStartedFrame(context_id=ctx))
            for i in range(0, len(audio), 640):
                await worker.queue_frame(TTSAudioRawFrame(audio=audio[i:i + 640], sample_rate=16_000,
                                                          num_channels=1, context_id=ctx))
            await worker.queue_frame(TTSStoppedFrame(context_id=ctx))
            while ctx not in first_out:
                await asyncio.sleep(0.002)
            latencies.append(first_out[ctx] - t_in)
        await worker.queue_frame(EndFrame())

    runner = WorkerRunner()
    await runner.add_workers(worker)
    await asyncio.gather(runner.run(), drive())
    return latencies


async def livekit_latencies(n: int, gen: str, seed: int) -> list[float]:
    from livekit import rtc
    from livekit.agents.voice.avatar import QueueAudioOutput

    from adapters.livekit import AvatarWorker, MemoryOutput

    class Timed(MemoryOutput):
        def __init__(self) -> None:
            super().__init__()
            self.first: float | None = None

        async def audio(self, frame: rtc.AudioFrame) -> None:
            if self.first is None:
                self.first = time.perf_counter()
            await super().audio(frame)

    out = QueueAudioOutput(sample_rate=48_000)
    output = Timed()
    worker = AvatarWorker(out, generator(gen), output=output)
    task = asyncio.ensure_future(worker.run())
    rng = random.Random(seed)
    samples = pcm(0.5, 48_000)
    latencies: list[float] = []
    await asyncio.sleep(1.0)
    for _ in range(n):
        await asyncio.sleep(0.8 + rng.random() * 0.27)
        output.first = None
        t_in = time.perf_counter()
        for i in range(0, samples.size, 480):
            chunk = samples[i:i + 480]
            await out.capture_frame(rtc.AudioFrame(chunk.tobytes(), 48_000, 1, chunk.size))
        out.flush()
        while output.first is None:
            await asyncio.sleep(0.002)
        latencies.append(output.first - t_in)
        await out.wait_for_playout()
    await worker.aclose()
    await task
    return latencies


def row(name: str, values: list[float]) -> str:
    ms = np.asarray(values) * 1000
    return (f"| {name} | {len(ms)} | {np.percentile(ms, 50):.0f} ms | {np.percentile(ms, 95):.0f} ms "
            f"| {ms.min():.0f} ms | {ms.max():.0f} ms |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--utterances", type=int, default=12)
    ap.add_argument("--generator", choices=["fake", "local", "both"], default="both")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    gens = ["fake", "local"] if args.generator == "both" else [args.generator]
    print("| path (generator) | utterances | p50 | p95 | min | max |")
    print("|---|---|---|---|---|---|")
    for gen in gens:
        print(row(f"Pipecat EchoAvatarService ({gen})",
                  asyncio.run(pipecat_latencies(args.utterances, gen, args.seed))), flush=True)
        print(row(f"LiveKit AvatarWorker ({gen})",
                  asyncio.run(livekit_latencies(args.utterances, gen, args.seed))), flush=True)


if __name__ == "__main__":
    main()
