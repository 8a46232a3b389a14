"""The rollback log: what each step consumed, so a barge-in can take steps back exactly,
and `plan_barge_in`, the pure decision of what a barge-in takes back and reports.

A step record holds the state before the step, the requests applied in it, the audio
pieces it consumed and the packet it made. Taking steps back restores the state, re-queues
the requests and the audio (minus the interrupted response's), and makes the carried
events ride on the regenerated packets.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator
from dataclasses import dataclass, field

from echoagent.client.audio_queue import AudioQueue, Segment
from echoagent.client.timeline import Request, StepState
from echoagent.constants import SAMPLE_RATE
from echoagent.packets import AnyPacketEvent, Packet


@dataclass(eq=False)
class StepRecord:
    seq: int
    state_before: StepState
    requests: list[Request]
    pieces: list[Segment]
    advanced: bool  # the generator session advanced (False: the step failed, pose held)
    packet: Packet
    carried: list[AnyPacketEvent] = field(default_factory=list)  # add_event events it carried


class RollbackLog:
    """The most recent step records, oldest first."""

    def __init__(self, maxlen: int) -> None:
        self._records: deque[StepRecord] = deque(maxlen=maxlen)

    def __len__(self) -> int:
        return len(self._records)

    def __iter__(self) -> Iterator[StepRecord]:
        return iter(self._records)

    def append(self, record: StepRecord) -> None:
        self._records.append(record)

    def since(self, from_seq: int) -> list[StepRecord]:
        return [r for r in self._records if r.seq >= from_seq]

    def take_back(self, from_seq: int) -> list[StepRecord]:
        """Remove and return the records of steps ``>= from_seq``, oldest first."""
        back = self.since(from_seq)
        for _ in back:
            self._records.pop()
        return back

    @property
    def last_packet(self) -> Packet | None:
        return self._records[-1].packet if self._records else None

    def played_position(self, response_id: str | None, playing: int,
                        fraction: float) -> tuple[str | None, int | None]:
        """(item, ms heard) of the latest audio of ``response_id`` the user has heard, with
        packet ``playing`` heard up to ``fraction``."""
        for rec in reversed(self._records):
            if rec.seq > playing:
                continue
            n = rec.packet.audio.size  # the step's samples
            limit = n if rec.seq < playing else int(fraction * n)
            for p in reversed(rec.pieces):
                if p.of(response_id) and p.start < limit:
                    heard = min(p.audio.size, limit - p.start)
                    return p.item_id, samples_to_ms(p.item_offset + heard)
        return None, None


@dataclass(frozen=True)
class InterruptResult:
    """What `MotionClient.interrupt` did."""

    from_seq: int  # packets with seq >= this are taken back (the flush)
    flushed_packets: int
    dropped_samples: int  # agent audio dropped, queued or inside flushed packets (24 kHz)
    item_id: str | None  # the interrupted item
    audio_end_ms: int | None  # how much of it the user heard; None: no audio of it known


def plan_barge_in(
    log: RollbackLog,
    queue: AudioQueue,
    *,
    response_id: str | None,
    playing: int,
    fraction: float,
    last_started: int,
    first_rewindable: int,
) -> InterruptResult:
    """What a barge-in at playout position (``playing``, ``fraction``) takes back and
    reports, without changing anything.

    last_started:     the newest step generated or in progress.
    first_rewindable: the oldest seq the generator can still undo.
    """
    from_seq = max(playing + 1, first_rewindable, 0)
    item_id, end_ms = log.played_position(response_id, playing, fraction)
    taken_back = log.since(from_seq)
    if end_ms is None:  # nothing of it heard yet: it starts at its first unplayed sample
        first = queue.first_of(response_id)
        for rec in taken_back:
            if first is not None:
                break
            first = next((p for p in rec.pieces if p.of(response_id)), None)
        if first is not None:
            item_id, end_ms = first.item_id, samples_to_ms(first.item_offset)
    queued = sum(s.audio.size for s in _segments_of(queue, response_id))
    in_packets = sum(p.audio.size for r in taken_back for p in r.pieces if p.of(response_id))
    flushed = max(0, last_started - from_seq + 1)
    return InterruptResult(from_seq, flushed, queued + in_packets, item_id, end_ms)


def _segments_of(queue: AudioQueue, response_id: str | None) -> list[Segment]:
    return [s for s in queue.segments() if s.of(response_id)]


def samples_to_ms(samples: int) -> int:
    return int(samples * 1000 // SAMPLE_RATE)
