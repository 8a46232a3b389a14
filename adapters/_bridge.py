"""What the official-SDK bridges share: an `Avatar` on an event loop of its own (for SDKs
that call from their own threads) and the speaker feed that hands each packet's audio to
the user's audio output at the moment the packet plays.

Neither knows a provider: `adapters.elevenlabs_sdk` and `adapters.openai_agents` are the
thin layers that map an SDK's callbacks onto them.
"""

from __future__ import annotations

import logging
from collections.abc import Awaitable, Callable
from contextlib import AbstractContextManager
from typing import Any

import anyio
import anyio.from_thread
import numpy as np

from echoagent.audio.pcm import float32_to_pcm16_bytes
from echoagent.audio.resample import StreamingResampler
from echoagent.constants import SAMPLE_RATE
from echoagent.embed import Avatar, BargeIn
from echoagent.packets import Packet

log = logging.getLogger("echoagent.bridge")


class SpeakerFeed:
    """Hands each packet's audio (16-bit PCM at ``sample_rate``) to ``emit`` when the
    packet plays on the avatar's clock, so what the user hears is what the avatar moves
    to. A packet that a barge-in took back while it waited is never heard.

    silence: also hand over packets without sound (keeps a device fed continuously; off
             by default, so the speaker is idle while the agent is quiet).
    """

    def __init__(self, avatar: Avatar, emit: Callable[[bytes], Awaitable[None]], *,
                 sample_rate: int, silence: bool = False) -> None:
        self.avatar = avatar
        self.emit = emit
        self.sample_rate = int(sample_rate)
        self.silence = silence
        self.bytes_out = 0
        self.packets_out = 0
        self.packets_withheld = 0  # taken back by a barge-in before they played
        self._resampler = StreamingResampler(SAMPLE_RATE, self.sample_rate)
        self._epoch = 0
        self._flush_from: int | None = None

    def flushed(self, barge: BargeIn) -> None:
        """A barge-in happened: withhold the packets it took back."""
        self._epoch += 1
        if barge.result.flushed_packets:
            self._flush_from = barge.result.from_seq
        self._resampler.reset()

    async def run(self) -> None:
        """Play every packet of the avatar (until it ends)."""
        client = self.avatar.client
        async for packet in self.avatar.packets():
            epoch = self._epoch
            if client.realtime:
                wait = packet.pts - client.played_seconds()
                if wait > 0:
                    await anyio.sleep(wait)
            if epoch != self._epoch and self._flush_from is not None \
                    and packet.seq >= self._flush_from and packet.flush_from() is None:
                self.packets_withheld += 1
                continue
            await self._play(packet)

    async def _play(self, packet: Packet) -> None:
        if not self.silence and not np.any(packet.audio):
            return
        audio = packet.audio if self.sample_rate == SAMPLE_RATE else self._resampler.push(packet.audio)
        data = float32_to_pcm16_bytes(audio)
        if not data:
            return
        try:
            await self.emit(data)
        except Exception as err:  # the user's speaker failed: the avatar goes on
            log.warning("the audio output rejected a packet: %s", err)
            return
        self.bytes_out += len(data)
        self.packets_out += 1


class AvatarThread:
    """An `Avatar` running on an event loop in a thread of its own (a blocking portal):
    for SDKs whose callbacks come from their threads, and for synchronous user code.
    ``start(setup)`` enters the avatar and awaits ``setup(avatar)`` on its loop (to start
    tasks in its task group, or sinks that serve something); ``stop()`` closes it (the
    sinks write their files)."""

    def __init__(self, avatar: Avatar) -> None:
        self.avatar = avatar
        self._portal_cm: AbstractContextManager[anyio.from_thread.BlockingPortal] | None = None
        self._avatar_cm: AbstractContextManager[Any] | None = None
        self.portal: anyio.from_thread.BlockingPortal | None = None

    @property
    def running(self) -> bool:
        return self._avatar_cm is not None

    def start(self, setup: Callable[[Avatar], Awaitable[object]] | None = None) -> None:
        if self._portal_cm is not None:
            raise RuntimeError("the avatar thread runs once")
        self._portal_cm = anyio.from_thread.start_blocking_portal(name="echoagent-avatar")
        self.portal = self._portal_cm.__enter__()
        try:
            cm = self.portal.wrap_async_context_manager(self.avatar)
            cm.__enter__()
            self._avatar_cm = cm
            if setup is not None:
                self.portal.call(setup, self.avatar)
        except BaseException:
            self.stop()
            raise

    def stop(self) -> None:
        cm, self._avatar_cm = self._avatar_cm, None
        portal_cm, self._portal_cm = self._portal_cm, None
        try:
            if cm is not None:
                cm.__exit__(None, None, None)
        finally:
            if portal_cm is not None:
                portal_cm.__exit__(None, None, None)


__all__ = ["AvatarThread", "SpeakerFeed"]
