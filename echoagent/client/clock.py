"""The playout clock: which packet is playing now, and when the next step is due.

Two strategies behind one small interface, so the driver never asks "real time or not":

* `WallClock`: the wall clock drives playout. Packet ``seq`` plays from
  ``t0 + seq * step.seconds``; ``t0`` is when packet 0 was ready. A step that finishes
  after its pts is late, and the clock slips by the delay (as a renderer stalls on an
  underrun), so audio and motion never drift: they travel in the same packet.
* `ConsumerClock`: a virtual clock for offline runs and tests. A packet is playing once
  the consumer has taken it; steps run as fast as the consumer pulls them.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Protocol

import anyio

from echoagent.constants import StepSize


class PlayoutClock(Protocol):
    realtime: bool

    @property
    def started(self) -> bool:
        """Has packet 0 started playing?"""
        ...

    def now(self) -> float:
        """Clock seconds (for latency accounting)."""
        ...

    def playing_seq(self) -> int:
        """Seq of the packet playing now (-1 before the first)."""
        ...

    def played_seconds(self) -> float:
        """Playout position in seconds."""
        ...

    def fraction_played(self, playing: int) -> float:
        """How much of packet ``playing`` has been heard, in [0, 1]."""
        ...

    def has_room(self, next_seq: int, lookahead: int) -> bool:
        """May step ``next_seq`` run now, keeping ``lookahead`` packets ahead of playout?"""
        ...

    def seconds_until_room(self, next_seq: int, lookahead: int) -> float | None:
        """How long until it may (None: until the consumer takes a packet)."""
        ...

    async def settle(self) -> None:
        """Called before each step: let producers queue what they have."""
        ...

    def holds_back(self, first_out_seq: int, next_seq: int, lookahead: int) -> bool:
        """Must the consumer wait before taking packet ``first_out_seq``?"""
        ...

    def packet_taken(self, seq: int) -> None: ...

    def step_done(self, seq: int, t_done: float) -> float | None:
        """Step ``seq`` finished at ``t_done``: start the clock at packet 0, and return how
        many ms late it was (the clock slips by that), or None when on time."""
        ...


class WallClock:
    """Real time playout (see the module docstring)."""

    realtime = True

    def __init__(self, clock: Callable[[], float] = time.monotonic,
                 step: StepSize = StepSize()) -> None:
        self._clock = clock
        self.step = step
        self.t0: float | None = None  # clock time packet 0 started playing

    @property
    def started(self) -> bool:
        return self.t0 is not None

    def now(self) -> float:
        return self._clock()

    def playing_seq(self) -> int:
        if self.t0 is None:
            return -1
        return int(math.floor((self._clock() - self.t0) / self.step.seconds + 1e-9))

    def played_seconds(self) -> float:
        return 0.0 if self.t0 is None else max(0.0, self._clock() - self.t0)

    def fraction_played(self, playing: int) -> float:
        return self.played_seconds() / self.step.seconds - playing

    def has_room(self, next_seq: int, lookahead: int) -> bool:
        return next_seq == 0 or next_seq <= max(self.playing_seq(), 0) + lookahead

    def seconds_until_room(self, next_seq: int, lookahead: int) -> float | None:
        assert self.t0 is not None, "step 0 always has room"
        return self.t0 + (next_seq - lookahead) * self.step.seconds - self._clock()

    async def settle(self) -> None:
        return None  # a live session never waits for its producers

    def holds_back(self, first_out_seq: int, next_seq: int, lookahead: int) -> bool:
        return False

    def packet_taken(self, seq: int) -> None:
        return None

    def step_done(self, seq: int, t_done: float) -> float | None:
        if self.t0 is None:  # the first packet is ready: it plays from now
            self.t0 = self._clock()
            return None
        due = self.t0 + self.step.pts(seq)
        if t_done <= due:
            return None
        self.t0 += t_done - due
        return (t_done - due) * 1000.0


class ConsumerClock:
    """Virtual playout paced by the consumer (see the module docstring)."""

    realtime = False

    def __init__(self, clock: Callable[[], float] = time.monotonic,
                 step: StepSize = StepSize()) -> None:
        self._clock = clock
        self.step = step
        self.consumed_seq = -1  # the last packet the consumer took: it is playing
        self._started = False

    @property
    def started(self) -> bool:
        return self._started

    def now(self) -> float:
        return self._clock()

    def playing_seq(self) -> int:
        return self.consumed_seq

    def played_seconds(self) -> float:
        return self.step.pts(self.consumed_seq + 1)

    def fraction_played(self, playing: int) -> float:
        return 1.0  # a taken packet counts as heard whole

    def has_room(self, next_seq: int, lookahead: int) -> bool:
        return next_seq <= self.consumed_seq + 1 + lookahead

    def seconds_until_room(self, next_seq: int, lookahead: int) -> float | None:
        return None

    async def settle(self) -> None:
        await anyio.wait_all_tasks_blocked()

    def holds_back(self, first_out_seq: int, next_seq: int, lookahead: int) -> bool:
        # a packet plays once its look-ahead exists, as in real time
        return next_seq < first_out_seq + 1 + lookahead

    def packet_taken(self, seq: int) -> None:
        self.consumed_seq = max(self.consumed_seq, seq)

    def step_done(self, seq: int, t_done: float) -> float | None:
        self._started = True
        return None


def make_clock(realtime: bool, clock: Callable[[], float] = time.monotonic,
               step: StepSize = StepSize()) -> PlayoutClock:
    return WallClock(clock, step) if realtime else ConsumerClock(clock, step)
