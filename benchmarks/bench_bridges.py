"""Official-SDK bridges vs our own adapters: first agent audio -> first avatar packet.

    .venv/bin/python benchmarks/bench_bridges.py [--trials 10] [--generator fake|local]

Four paths, each against our fake server of its provider on loopback, in one run:

* ElevenLabs: `ElevenLabsAgent` + `AvatarSession`, and the official SDK's `Conversation`
  with `AvatarAudioInterface` (its own thread, handing audio to the avatar's loop);
* OpenAI: `OpenAIRealtimeAgent` + `AvatarSession`, and the Agents SDK's `RealtimeSession`
  with `AgentsAvatar`.

Per trial a fresh fake greets with 0.5 s of speech. We time (``time.monotonic``, one
process) the fake sending its first audio message -> that audio entering the avatar's
`MotionClient` ("hand-off": what the path adds) -> the first packet carrying it reaching
the sinks ("first packet": hand-off plus the wait for the next step slot, which depends on
where on the 266.7 ms step grid the audio lands, hence the spread).
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Awaitable, Callable
from typing import Any

import anyio
import numpy as np

from adapters.testing import (
    FakeElevenLabsServer,
    FakeOpenAIRealtimeServer,
    Script,
    Turn,
    synth_speech,
)
from echoagent.client import MotionClient
from echoagent.generator.base import MotionGenerator
from echoagent.packets import Packet


class _Timed:
    """When the first speech came in and went out."""

    def __init__(self) -> None:
        self.sent: float | None = None
        self.pushed: float | None = None
        self.packet: float | None = None
        self.done = anyio.Event()

    def watch(self, client: MotionClient) -> None:
        push = client.push_audio

        def timed_push(*args: Any, **kwargs: Any) -> None:
            if self.pushed is None:
                self.pushed = time.monotonic()
            push(*args, **kwargs)

        client.push_audio = timed_push  # type: ignore[method-assign]

    # the Sink protocol
    async def on_packet(self, packet: Packet) -> None:
        if self.packet is None and float(np.abs(packet.audio).max()) > 1e-3:
            self.packet = time.monotonic()
            self.done.set()

    async def on_flush(self, from_seq: int) -> None:
        return None

    async def close(self) -> None:
        return None


class _TimedElevenLabs(FakeElevenLabsServer):
    timed: _Timed

    async def _send_audio(self, *args: Any, **kwargs: Any) -> None:
        if self.timed.sent is None:
            self.timed.sent = time.monotonic()
        await super()._send_audio(*args, **kwargs)


class _TimedOpenAI(FakeOpenAIRealtimeServer):
    timed: _Timed

    async def _audio(self, *args: Any, **kwargs: Any) -> None:
        if self.timed.sent is None:
            self.timed.sent = time.monotonic()
        await super()._audio(*args, **kwargs)


def _script() -> Script:
    return Script(greeting=Turn(synth_speech(0.5, seed=1), "Hello."))


async def _run_session(agent: Any, gen: MotionGenerator, timed: _Timed) -> None:
    """The direct path: our adapter under an `AvatarSession`, until the timer has its numbers."""
    from echoagent.session import AvatarSession

    session = AvatarSession(agent, gen, sinks=[timed], end_with_agent=False)
    timed.watch(session.client)
    async with session, anyio.create_task_group() as tg:
        tg.start_soon(session.run)
        with anyio.fail_after(20):
            await timed.done.wait()
        tg.cancel_scope.cancel()


async def el_adapter(gen: MotionGenerator, timed: _Timed) -> None:
    from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig

    fake = _TimedElevenLabs(_script())
    fake.timed = timed
    async with fake:
        agent = ElevenLabsAgent(ElevenLabsConfig(agent_id=fake.agent_id, base_url=fake.base_url))
        await _run_session(agent, gen, timed)


async def el_bridge(gen: MotionGenerator, timed: _Timed) -> None:
    from elevenlabs.client import ElevenLabs
    from elevenlabs.conversational_ai.conversation import AudioInterface, Conversation

    from adapters.elevenlabs_sdk import AvatarAudioInterface

    class Quiet(AudioInterface):
        def start(self, input_callback: Any) -> None: ...
        def stop(self) -> None: ...
        def output(self, audio: bytes) -> None: ...
        def interrupt(self) -> None: ...

    fake = _TimedElevenLabs(_script())
    fake.timed = timed
    async with fake:
        audio = AvatarAudioInterface(Quiet(), gen, sinks=[_ThreadSafe(timed)])
        timed.watch(audio.avatar.client)
        client = ElevenLabs(api_key="unused", base_url=fake.base_url)
        conversation = Conversation(client, fake.agent_id, requires_auth=False,
                                    audio_interface=audio, client_tools=audio.register_tools())
        conversation.start_session()  # type: ignore[no-untyped-call]
        try:
            with anyio.fail_after(20):
                while timed.packet is None:
                    await anyio.sleep(0.005)
        finally:
            conversation.end_session()  # type: ignore[no-untyped-call]
            await anyio.to_thread.run_sync(conversation.wait_for_session_end)


class _ThreadSafe:
    """The bridge's sinks run on the avatar's own loop: no anyio.Event across loops."""

    def __init__(self, timed: _Timed) -> None:
        self.timed = timed

    async def on_packet(self, packet: Packet) -> None:
        if self.timed.packet is None and float(np.abs(packet.audio).max()) > 1e-3:
            self.timed.packet = time.monotonic()

    async def on_flush(self, from_seq: int) -> None:
        return None

    async def close(self) -> None:
        return None


async def oa_adapter(gen: MotionGenerator, timed: _Timed) -> None:
    from adapters.openai_realtime import OpenAIRealtimeAgent, OpenAIRealtimeConfig

    fake = _TimedOpenAI(_script())
    fake.timed = timed
    async with fake:
        agent = OpenAIRealtimeAgent(OpenAIRealtimeConfig(api_key=fake.api_key,
                                                         base_url=fake.base_url + "/v1"))
        await _run_session(agent, gen, timed)


async def oa_bridge(gen: MotionGenerator, timed: _Timed) -> None:
    from agents.realtime import RealtimeAgent, RealtimeRunner

    from adapters.openai_agents import AgentsAvatar

    fake = _TimedOpenAI(_script())
    fake.timed = timed
    async with fake:
        avatar = AgentsAvatar(gen, sinks=[timed])
        timed.watch(avatar.avatar.client)
        agent = RealtimeAgent(name="bench", instructions="", tools=avatar.function_tools())
        settings: Any = {"turn_detection": {"type": "server_vad", "create_response": True,
                                            "interrupt_response": True}}
        config = avatar.model_config({
            "api_key": fake.api_key, "initial_model_settings": settings,
            "url": f"ws://127.0.0.1:{fake.port}/v1/realtime?model=gpt-realtime"})
        session = await RealtimeRunner(agent).run(model_config=config)
        async with avatar, session, anyio.create_task_group() as tg:

            async def pump() -> None:
                async for _ in avatar.watch(session):
                    pass

            tg.start_soon(pump)
            with anyio.fail_after(20):
                await timed.done.wait()
            tg.cancel_scope.cancel()


PATHS: dict[str, Callable[[MotionGenerator, _Timed], Awaitable[None]]] = {
    "ElevenLabs: ElevenLabsAgent + AvatarSession": el_adapter,
    "ElevenLabs: SDK Conversation + AvatarAudioInterface": el_bridge,
    "OpenAI: OpenAIRealtimeAgent + AvatarSession": oa_adapter,
    "OpenAI: Agents SDK RealtimeSession + AgentsAvatar": oa_bridge,
}


def _generator(kind: str) -> MotionGenerator:
    if kind == "local":
        from echoagent.generator.local import LocalGenerator

        return LocalGenerator(threads=1)
    from echoagent.testing import FakeGenerator

    return FakeGenerator()


def _row(name: str, xs: list[float]) -> str:
    ms = sorted(1000 * x for x in xs)
    p90 = ms[min(len(ms) - 1, int(round(0.9 * (len(ms) - 1))))]
    return (f"| {name} | {len(ms)} | {statistics.median(ms):.2f} ms | {p90:.2f} ms | "
            f"{ms[0]:.2f} ms | {ms[-1]:.2f} ms |")


async def main(trials: int, generator: str) -> None:
    results: dict[str, tuple[list[float], list[float]]] = {n: ([], []) for n in PATHS}
    for _ in range(trials):  # interleaved, so drift of the shared machine hits every path
        for name, run in PATHS.items():
            timed = _Timed()
            await run(_generator(generator), timed)
            assert timed.sent is not None and timed.pushed is not None and timed.packet is not None
            results[name][0].append(timed.pushed - timed.sent)
            results[name][1].append(timed.packet - timed.sent)
    head = "| path | trials | median | p90 | min | max |\n|---|---|---|---|---|---|"
    print(f"\nhand-off (first audio sent -> in the MotionClient), generator {generator}\n{head}")
    for name, (hand, _) in results.items():
        print(_row(name, hand))
    print(f"\nfirst audio sent -> first packet with it at the sinks, generator {generator}\n{head}")
    for name, (_, first) in results.items():
        print(_row(name, first))


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--generator", choices=["fake", "local"], default="fake")
    args = parser.parse_args()
    anyio.run(main, args.trials, args.generator)
