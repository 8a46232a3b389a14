"""The motion-generator client: `MotionClient` and its parts (see `echoagent.client.driver`).

    audio_queue  agent speech in (any rate), tagged by response and item
    timeline     requests (action, music, end of gesture) as a pure reducer
    clock        real-time or consumer-paced playout
    rollback     the step log and `plan_barge_in`
    exemplars    each action's exemplar, tokenized once
    driver       `MotionClient`, the async driver
"""

from __future__ import annotations

from echoagent.client.audio_queue import AudioQueue
from echoagent.client.driver import ClientStats, MotionClient
from echoagent.client.rollback import InterruptResult

__all__ = ["AudioQueue", "ClientStats", "InterruptResult", "MotionClient"]
