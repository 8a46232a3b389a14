"""`Sink`: where a session's packets go (a recorder, a live viewer, a network renderer).

Packets arrive *ahead* of playout (the client keeps a small look-ahead). After a barge-in
the session calls ``on_flush(from_seq)``: drop every packet with ``seq >= from_seq``; the
regenerated packets that follow take their place (the first of them also carries a
``flush`` event, for consumers that only read packets).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from echoagent.packets import Packet


@runtime_checkable
class Sink(Protocol):
    async def on_packet(self, packet: Packet) -> None:
        """A new packet, in ``seq`` order (a flush may rewind ``seq``)."""
        ...

    async def on_flush(self, from_seq: int) -> None:
        """Drop every packet with ``seq >= from_seq`` that has not been played."""
        ...

    async def close(self) -> None:
        """The session ended; write files, close sockets."""
        ...


class CollectingSink:
    """A sink that keeps what would finally be played (handy in tests and notebooks)."""

    def __init__(self) -> None:
        self.packets: list[Packet] = []
        self.flushes: list[int] = []
        self.closed = False

    async def on_packet(self, packet: Packet) -> None:
        self.packets.append(packet)

    async def on_flush(self, from_seq: int) -> None:
        self.flushes.append(from_seq)
        self.packets = [p for p in self.packets if p.seq < from_seq]

    async def close(self) -> None:
        self.closed = True


__all__ = ["CollectingSink", "Sink"]
