"""`QueuedSink`: puts a bounded queue between a session and a sink that may be slow.

A session awaits each sink's ``on_packet`` before the next packet, so a sink that blocks
(a renderer on a dead link, a disk that stalls) would hold the session's clock up. The
built-in sinks never wait on the network; for your own, wrap it:

    async with QueuedSink(MyRenderer(), max_queue=64) as sink, \\
            AvatarSession(agent, generator, sinks=[sink]) as session:
        await session.run()

``on_packet`` and ``on_flush`` return at once; a task delivers to the wrapped sink in
order. When the queue is full the oldest packet is dropped and counted (``dropped``); a
flush removes the queued packets it takes back (they would be dropped anyway) and is
delivered in its place in the order. ``close`` gives the wrapped sink ``close_timeout``
seconds to catch up and close, then gives up on it (``abandoned``).
"""

from __future__ import annotations

import logging
from collections import deque
from types import TracebackType

import anyio
import anyio.abc

from echoagent.packets import Packet
from echoagent.sinks.base import Sink

log = logging.getLogger(__name__)


class QueuedSink:
    """A `Sink` that never waits on ``inner``; see the module docstring."""

    def __init__(self, inner: Sink, max_queue: int = 64, close_timeout: float = 5.0) -> None:
        if max_queue < 1:
            raise ValueError(f"max_queue must be at least 1, got {max_queue}")
        self.inner = inner
        self.max_queue = max_queue
        self.close_timeout = close_timeout
        self.dropped = 0  # packets the inner sink never got (the queue was full)
        self.delivered = 0
        self.abandoned = False  # close gave up waiting for the inner sink
        self._queue: deque[Packet | int] = deque()  # a packet, or a flush's from_seq
        self._wake = anyio.Event()
        self._idle = anyio.Event()
        self._idle.set()
        self._tg: anyio.abc.TaskGroup | None = None
        self._closed = False

    @property
    def queued(self) -> int:
        return sum(isinstance(item, Packet) for item in self._queue)

    async def __aenter__(self) -> QueuedSink:
        self._tg = anyio.create_task_group()
        await self._tg.__aenter__()
        self._tg.start_soon(self._deliver)
        return self

    async def __aexit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                        tb: TracebackType | None) -> bool | None:
        await self.close()
        assert self._tg is not None
        self._tg.cancel_scope.cancel()
        return await self._tg.__aexit__(exc_type, exc, tb)

    # -- Sink protocol -------------------------------------------------------------
    async def on_packet(self, packet: Packet) -> None:
        if self._tg is None:
            raise RuntimeError("use QueuedSink as `async with QueuedSink(sink) as queued:`")
        if self.queued >= self.max_queue:
            for i, item in enumerate(self._queue):  # the oldest packet (flushes stay)
                if isinstance(item, Packet):
                    del self._queue[i]
                    break
            self.dropped += 1
            if self.dropped == 1 or self.dropped % 100 == 0:
                log.warning("a sink is not keeping up: %d packets dropped so far", self.dropped)
        self._put(packet)

    async def on_flush(self, from_seq: int) -> None:
        kept = [item for item in self._queue
                if not (isinstance(item, Packet) and item.seq >= from_seq)]
        self._queue = deque(kept)
        self._put(from_seq)

    async def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        with anyio.CancelScope(shield=True), anyio.move_on_after(self.close_timeout) as scope:
            while self._queue or not self._idle.is_set():
                await self._idle.wait()
            await self.inner.close()
        if scope.cancelled_caught:
            self.abandoned = True
            log.warning("a sink did not catch up within %.1f s of the end; %d packets left "
                        "undelivered", self.close_timeout, self.queued)
        if self._tg is not None:
            self._tg.cancel_scope.cancel()

    # -------------------------------------------------------------------------------
    def _put(self, item: Packet | int) -> None:
        self._queue.append(item)
        self._idle = anyio.Event() if self._idle.is_set() else self._idle
        self._wake.set()

    async def _deliver(self) -> None:
        while True:
            if not self._queue:
                self._idle.set()
                await self._wake.wait()
                self._wake = anyio.Event()
                continue
            item = self._queue.popleft()
            if isinstance(item, Packet):
                await self.inner.on_packet(item)
                self.delivered += 1
            else:
                await self.inner.on_flush(item)


__all__ = ["QueuedSink"]
