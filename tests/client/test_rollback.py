"""Barge-in planning on its own: what is taken back and what the user heard, no clock."""

from __future__ import annotations

import numpy as np

from echoagent.audio.player import MusicPlayer
from echoagent.client.audio_queue import AudioQueue
from echoagent.client.rollback import RollbackLog, StepRecord, plan_barge_in
from echoagent.client.timeline import StepState
from echoagent.constants import NUM_BLENDSHAPES, SAMPLES_PER_STEP, step_pts
from echoagent.generator.base import MotionChunk
from echoagent.motion.skeleton import NUM_JOINTS
from echoagent.packets import Packet

N = SAMPLES_PER_STEP


def _played_steps(queue: AudioQueue, steps: int) -> RollbackLog:
    """Take ``steps`` steps of audio off the queue into a log, as the client does."""
    log = RollbackLog(64)
    chunk = MotionChunk(np.zeros((8, 3), np.float32), np.tile(np.float32([1, 0, 0, 0]), (8, NUM_JOINTS, 1)),
                        np.zeros((8, NUM_BLENDSHAPES), np.float32))
    state = StepState(MusicPlayer().initial_state())
    for seq in range(steps):
        audio, pieces = queue.take(N)
        log.append(StepRecord(seq, state, [], pieces, True, Packet(seq, step_pts(seq), audio, chunk)))
    return log


def test_the_played_position_and_the_taken_back_audio() -> None:
    queue = AudioQueue()
    queue.push(np.ones(int(3.5 * N), np.float32), "r1", "item1", now=0.0)
    log = _played_steps(queue, 3)  # steps 0..2 generated, half a step still queued
    result = plan_barge_in(log, queue, response_id="r1", playing=1, fraction=0.25,
                           last_started=2, first_rewindable=0)
    assert result.from_seq == 2 and result.flushed_packets == 1
    assert result.item_id == "item1"
    assert result.audio_end_ms == (N + N // 4) * 1000 // 24_000  # step 0 whole, a quarter of 1
    assert result.dropped_samples == N + N // 2  # step 2's audio and the queued half step
    assert queue.samples == N // 2  # planning changes nothing


def test_other_responses_audio_is_neither_counted_nor_reported() -> None:
    queue = AudioQueue()
    queue.push(np.ones(N, np.float32), "r1", None, now=0.0)
    queue.push(np.ones(2 * N, np.float32), "r2", None, now=0.0)
    log = _played_steps(queue, 1)
    result = plan_barge_in(log, queue, response_id="r1", playing=0, fraction=0.5,
                           last_started=0, first_rewindable=0)
    assert result.flushed_packets == 0 and result.dropped_samples == 0
    assert result.audio_end_ms == (N // 2) * 1000 // 24_000


def test_a_reply_not_heard_yet_reports_its_first_sample() -> None:
    queue = AudioQueue()
    log = _played_steps(queue, 2)  # two steps of silence played
    queue.push(np.ones(N, np.float32), "r9", "item9", now=0.0)
    result = plan_barge_in(log, queue, response_id="r9", playing=1, fraction=0.9,
                           last_started=1, first_rewindable=0)
    assert (result.item_id, result.audio_end_ms) == ("item9", 0)
    assert result.dropped_samples == N and result.flushed_packets == 0


def test_steps_the_generator_can_no_longer_undo_are_kept() -> None:
    queue = AudioQueue()
    queue.push(np.ones(6 * N, np.float32), "r1", None, now=0.0)
    log = _played_steps(queue, 6)
    result = plan_barge_in(log, queue, response_id="r1", playing=0, fraction=0.0,
                           last_started=5, first_rewindable=4)
    assert result.from_seq == 4 and result.flushed_packets == 2
    assert result.dropped_samples == 2 * N


def test_the_queue_keeps_item_offsets_of_recent_items_only() -> None:
    """A session that runs for days must not grow by every item it ever played; the
    items still being spoken keep their running offsets."""
    from echoagent.client.audio_queue import MAX_TRACKED_ITEMS

    queue = AudioQueue()
    chunk = np.ones(100, np.float32)
    queue.push(chunk, "r-live", "live", 0.0)
    for i in range(3 * MAX_TRACKED_ITEMS):
        queue.push(chunk, f"r{i}", f"item{i}", 0.0)
        if i % 50 == 0:
            queue.push(chunk, "r-live", "live", 0.0)  # an item that keeps talking stays
        queue.take(queue.samples)
    assert len(queue._item_pos) <= MAX_TRACKED_ITEMS
    queue.push(chunk, "r-live", "live", 0.0)
    assert queue.segments()[-1].item_offset == 100 * (1 + len(range(0, 3 * MAX_TRACKED_ITEMS, 50)))
