"""Agent speech waiting to be played: `AudioQueue` (tagged segments) and `AudioIntake`
(any sample rate in, one streaming resampler per response/item/rate)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from echoagent.audio.resample import StreamingResampler
from echoagent.constants import SAMPLE_RATE

FloatArray = npt.NDArray[np.float32]


@dataclass(frozen=True, eq=False)
class Segment:
    """Contiguous agent audio of one response/item."""

    audio: FloatArray
    response_id: str | None
    item_id: str | None
    item_offset: int  # sample offset of audio[0] within its item (for truncate reports)
    pushed_at: float  # clock time it arrived (latency accounting)
    start: int = 0  # offset inside the step that consumed it (pieces only)

    def of(self, response_id: str | None) -> bool:
        """Does this audio belong to ``response_id`` (None: to any response)?"""
        return response_id is None or self.response_id == response_id


# Items whose play position is kept (for truncation reports); older ones get no more audio.
MAX_TRACKED_ITEMS = 256


class AudioQueue:
    """Agent speech waiting to be played, tagged by response and item."""

    def __init__(self) -> None:
        self._segments: deque[Segment] = deque()
        self._item_pos: dict[str | None, int] = {}
        self.samples = 0

    def push(self, audio: FloatArray, response_id: str | None, item_id: str | None, now: float) -> None:
        if audio.size == 0:
            return
        key = item_id if item_id is not None else response_id
        pos = self._item_pos.pop(key, 0)
        self._item_pos[key] = pos + audio.size  # now the newest item
        while len(self._item_pos) > MAX_TRACKED_ITEMS:  # a session may run for days
            del self._item_pos[next(iter(self._item_pos))]
        self._segments.append(Segment(audio, response_id, item_id, pos, now))
        self.samples += audio.size

    def take(self, n: int) -> tuple[FloatArray, list[Segment]]:
        """``n`` samples (silence-padded) and the pieces they came from."""
        out = np.zeros(n, dtype=np.float32)
        pieces: list[Segment] = []
        filled = 0
        while filled < n and self._segments:
            seg = self._segments[0]
            k = min(n - filled, seg.audio.size)
            out[filled : filled + k] = seg.audio[:k]
            pieces.append(replace(seg, audio=seg.audio[:k], start=filled))
            filled += k
            if k == seg.audio.size:
                self._segments.popleft()
            else:
                self._segments[0] = replace(seg, audio=seg.audio[k:], item_offset=seg.item_offset + k)
        self.samples -= filled
        return out, pieces

    def requeue_front(self, pieces: list[Segment]) -> None:
        """Put pieces of rolled-back steps back, in their original order."""
        for p in reversed(pieces):
            self._segments.appendleft(replace(p, start=0))
            self.samples += p.audio.size

    def drop(self, response_id: str | None = None) -> int:
        """Drop queued audio of ``response_id`` (all of it if None); returns samples dropped."""
        kept: deque[Segment] = deque()
        dropped = 0
        for seg in self._segments:
            if seg.of(response_id):
                dropped += seg.audio.size
            else:
                kept.append(seg)
        self._segments = kept
        self.samples -= dropped
        return dropped

    def segments(self) -> tuple[Segment, ...]:
        return tuple(self._segments)

    def first_of(self, response_id: str | None) -> Segment | None:
        return next((seg for seg in self._segments if seg.of(response_id)), None)


class AudioIntake:
    """Agent audio of any rate into an `AudioQueue` at 24 kHz. Each (response, item, rate)
    stream has its own resampler, so chunk boundaries leave no clicks; `end_response`
    flushes the resamplers' tails."""

    def __init__(self, queue: AudioQueue) -> None:
        self.queue = queue
        self._resamplers: dict[tuple[str | None, str | None, int], StreamingResampler] = {}

    def push(self, pcm: FloatArray, sample_rate: int, response_id: str | None,
             item_id: str | None, now: float) -> None:
        if sample_rate != SAMPLE_RATE:
            key = (response_id, item_id, sample_rate)
            resampler = self._resamplers.get(key)
            if resampler is None:
                resampler = self._resamplers[key] = StreamingResampler(sample_rate, SAMPLE_RATE)
            pcm = resampler.push(pcm)
        self.queue.push(pcm, response_id, item_id, now)

    def end_response(self, response_id: str | None, now: float) -> None:
        for key in self._keys_of(response_id):
            tail = self._resamplers.pop(key).flush()
            self.queue.push(tail, key[0], key[1], now)

    def forget(self, response_id: str | None) -> None:
        """Drop the resampler state of an interrupted response (its tail is never played)."""
        for key in self._keys_of(response_id):
            del self._resamplers[key]

    def _keys_of(self, response_id: str | None) -> list[tuple[str | None, str | None, int]]:
        return [k for k in self._resamplers if response_id is None or k[0] == response_id]
