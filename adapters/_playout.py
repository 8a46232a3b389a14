"""What the pipeline integrations (`adapters.pipecat`, `adapters.livekit`) share: the
avatar's packets handed out when they are due on its playout clock, and the bookkeeping
that says which packet the last audio pushed so far will land in.

A pipeline stage that emits each packet when it plays, instead of when it is generated,
keeps the framework's own output buffer empty: what the transport plays is exactly the
packet's audio, and a barge-in has nothing stale to flush downstream.
"""

from __future__ import annotations

import math
from collections.abc import AsyncIterator, Mapping, Sequence
from typing import Any

import anyio

from echoagent.constants import SAMPLE_RATE
from echoagent.embed import Avatar, BargeIn
from echoagent.generator.base import MotionGenerator
from echoagent.packets import Packet
from echoagent.sinks.base import Sink

# Hand each packet to the framework this much before it is due, so its output (a transport
# writing 10-40 ms chunks, an rtc.AudioSource) never runs dry between two packets.
DEFAULT_LEAD = 0.04


def avatar_or_build(avatar: Avatar | None, generator: MotionGenerator | None, sinks: Sequence[Sink],
                    avatar_options: Mapping[str, Any] | None) -> Avatar:
    """The given `Avatar`, or one built from the options (default: the bundled model)."""
    if avatar is not None and (generator is not None or sinks or avatar_options):
        raise ValueError("pass either an Avatar or the options to build one, not both")
    if avatar is not None:
        return avatar
    if generator is None:
        from echoagent.generator.local import LocalGenerator

        generator = LocalGenerator()
    return Avatar(generator, sinks=sinks, **dict(avatar_options or {}))


class Playout:
    """The avatar's packets, each yielded when it becomes due (``lead`` seconds early).

    Emit under `lock` and check `stale` inside it: `interrupted` takes the same lock, so
    a packet is either fully emitted before a barge-in is handled or never emitted.
    """

    def __init__(self, avatar: Avatar, *, lead: float = DEFAULT_LEAD) -> None:
        if lead < 0:
            raise ValueError(f"lead must be >= 0 seconds, got {lead}")
        if not avatar.client.realtime:
            raise ValueError("a pipeline plays in real time: build the Avatar with realtime=True")
        self.avatar = avatar
        self.lead = float(lead)
        self.lock = anyio.Lock()
        self.withheld = 0  # packets a barge-in took back while they waited
        self._epoch = 0
        self._flush_from: int | None = None

    def interrupted(self, barge: BargeIn) -> None:
        """A barge-in was handled (call it holding `lock`)."""
        self._epoch += 1
        if barge.result.flushed_packets:
            self._flush_from = barge.result.from_seq

    def stale(self, packet: Packet, epoch: int) -> bool:
        """Did a barge-in since ``epoch`` take ``packet`` back?"""
        if epoch == self._epoch or self._flush_from is None:
            return False
        return packet.seq >= self._flush_from and packet.flush_from() is None

    async def packets(self) -> AsyncIterator[tuple[Packet, int]]:
        """(packet, epoch when it was generated), at its pts minus ``lead``."""
        client = self.avatar.client
        async for packet in self.avatar.packets():
            epoch = self._epoch
            if packet.flush_from() is not None:
                self._flush_from = None
            if client.realtime:
                wait = packet.pts - self.lead - client.played_seconds()
                if wait > 0:
                    await anyio.sleep(wait)
            yield packet, epoch

    def last_audio_seq(self) -> int:
        """The seq of the packet that will hold the last agent audio queued so far (the
        newest step started when nothing is queued)."""
        client = self.avatar.client
        queued = round(client.queued_seconds * SAMPLE_RATE)
        per_step = client.step.samples
        return client.next_seq - 1 + (math.ceil(queued / per_step) if queued > 0 else 0)


__all__ = ["avatar_or_build", "DEFAULT_LEAD", "Playout"]
