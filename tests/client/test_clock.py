"""The playout clock strategies with a hand-driven time source."""

from __future__ import annotations

import pytest

from echoagent.client.clock import ConsumerClock, WallClock, make_clock
from echoagent.constants import STEP_SECONDS


class Hand:
    def __init__(self) -> None:
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def test_wall_clock_starts_at_the_first_packet_and_slips_by_a_late_step() -> None:
    hand = Hand()
    clock = WallClock(hand)
    assert clock.playing_seq() == -1 and clock.has_room(0, 1) and not clock.started
    assert clock.step_done(0, hand()) is None and clock.started
    hand.t += 1.5 * STEP_SECONDS
    assert clock.playing_seq() == 1 and clock.fraction_played(1) == pytest.approx(0.5)
    assert clock.has_room(2, 1) and not clock.has_room(3, 1)
    assert clock.seconds_until_room(3, 1) == pytest.approx(0.5 * STEP_SECONDS)
    # step 3 is due at t0 + 3 steps; it finishes 40 ms after that
    late = clock.step_done(3, 100.0 + 3 * STEP_SECONDS + 0.040)
    assert late == pytest.approx(40.0)
    assert clock.played_seconds() == pytest.approx(1.5 * STEP_SECONDS - 0.040)  # slipped


def test_consumer_clock_plays_what_was_taken_and_holds_back_for_the_lookahead() -> None:
    clock = ConsumerClock(Hand())
    assert clock.has_room(1, 1) and not clock.has_room(2, 1)
    assert clock.holds_back(first_out_seq=0, next_seq=1, lookahead=1)  # packet 1 not made yet
    assert not clock.holds_back(first_out_seq=0, next_seq=2, lookahead=1)
    clock.packet_taken(0)
    assert clock.playing_seq() == 0 and clock.played_seconds() == pytest.approx(STEP_SECONDS)
    assert clock.fraction_played(0) == 1.0 and clock.has_room(2, 1)


def test_make_clock_picks_the_strategy() -> None:
    assert isinstance(make_clock(True), WallClock) and make_clock(True).realtime
    assert isinstance(make_clock(False), ConsumerClock) and not make_clock(False).realtime
