"""`QueuedSink`: a sink that stops taking packets cannot hold a session up."""

from __future__ import annotations

import anyio
import numpy as np
import pytest

from echoagent.constants import SAMPLES_PER_STEP, step_pts
from echoagent.events import AgentAudio, TurnEnded
from echoagent.packets import Packet
from echoagent.session import AvatarSession
from echoagent.sinks.base import CollectingSink
from echoagent.sinks.queued import QueuedSink
from echoagent.testing import FakeGenerator, FakeVoiceAgent, tone


class _StopsReading(CollectingSink):
    """Takes ``n`` packets, then its ``on_packet`` never returns (a dead link)."""

    def __init__(self, n: int) -> None:
        super().__init__()
        self.n = n
        self.stuck = anyio.Event()

    async def on_packet(self, packet: Packet) -> None:
        if len(self.packets) >= self.n:
            self.stuck.set()
            await anyio.sleep_forever()
        await super().on_packet(packet)


def test_a_sink_that_stops_reading_loses_counted_packets_not_the_session():
    inner = _StopsReading(3)
    other = CollectingSink()

    async def go() -> tuple[list[Packet], QueuedSink]:
        agent = FakeVoiceAgent([AgentAudio(tone(4.0), response_id="r"), TurnEnded("r")])
        async with QueuedSink(inner, max_queue=4, close_timeout=0.5) as queued:
            session = AvatarSession(agent, FakeGenerator(), realtime=False, tail_seconds=0.5,
                                    sinks=[queued, other])
            with anyio.fail_after(60):  # it ends: nothing waits on the stuck sink
                async with session:
                    packets = [p async for p in session]
        return packets, queued

    packets, queued = anyio.run(go)
    assert len(packets) > 10 and [p.seq for p in other.packets] == [p.seq for p in packets]
    assert inner.stuck.is_set() and [p.seq for p in inner.packets] == [0, 1, 2]
    # every packet: delivered, in flight when it stuck, still queued, or counted as dropped
    assert queued.delivered + 1 + queued.queued + queued.dropped == len(packets)
    assert queued.dropped == len(packets) - 4 - 4 and queued.abandoned and not inner.closed


def test_counts_drops_applies_flushes_in_order_and_closes_the_inner_sink():
    inner = CollectingSink()
    gate = anyio.Event()

    class _Slow(CollectingSink):
        async def on_packet(self, packet: Packet) -> None:
            await gate.wait()
            await inner.on_packet(packet)

        async def on_flush(self, from_seq: int) -> None:
            await inner.on_flush(from_seq)

        async def close(self) -> None:
            await inner.close()

    audio = np.zeros(SAMPLES_PER_STEP, np.float32)

    async def go() -> QueuedSink:
        gen = await FakeGenerator().open()
        chunk = await gen.step(audio)
        async with QueuedSink(_Slow(), max_queue=3) as queued:
            for seq in range(8):  # the first is taken at once and waits on the gate
                await queued.on_packet(Packet(seq, step_pts(seq), audio, chunk))
                await anyio.sleep(0)
            await queued.on_flush(6)  # takes back queued 6 and 7
            for seq in (6, 7):
                await queued.on_packet(Packet(seq, step_pts(seq), audio, chunk))
            gate.set()
        return queued

    queued = anyio.run(go)
    delivered = [p.seq for p in inner.packets]
    # 0 was in flight, 1-4 dropped (the queue keeps 3), 5 kept, 6 and 7 taken back by
    # the flush and delivered again after it
    assert delivered == [0, 5, 6, 7] and queued.dropped == 4
    assert inner.flushes == [6] and inner.closed and not queued.abandoned


def test_needs_its_context():
    async def go() -> None:
        gen = await FakeGenerator().open()
        audio = np.zeros(SAMPLES_PER_STEP, np.float32)
        await QueuedSink(CollectingSink()).on_packet(Packet(0, 0.0, audio, await gen.step(audio)))

    with pytest.raises(RuntimeError, match="async with"):
        anyio.run(go)
