"""Cut a stream of audio chunks of any size into generator steps of 6400 samples."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLES_PER_STEP

FloatArray = npt.NDArray[np.float32]


class StepChunker:
    """A FIFO of samples that hands out fixed-size steps.

    `push` takes any length (including 0); `pop` returns one step of exactly `step`
    samples, or None while fewer are pending. Samples come out in the order they went in,
    none lost, none duplicated.
    """

    def __init__(self, step: int = SAMPLES_PER_STEP) -> None:
        if step <= 0:
            raise ValueError(f"step must be positive, got {step}")
        self.step = step
        self._buf = np.zeros(4 * step, dtype=np.float32)
        self._start = 0  # first pending sample in _buf
        self._end = 0  # one past the last pending sample

    @property
    def pending(self) -> int:
        """Samples pushed but not yet popped."""
        return self._end - self._start

    def __len__(self) -> int:
        return self.pending

    def push(self, x: npt.ArrayLike) -> None:
        a = np.asarray(x, dtype=np.float32).reshape(-1)
        if a.size == 0:
            return
        if self._end + a.size > self._buf.size:
            # compact to the front, growing if the pending audio no longer fits
            n = self.pending
            size = self._buf.size
            while n + a.size > size:
                size *= 2
            new = np.zeros(size, dtype=np.float32) if size != self._buf.size else self._buf
            new[:n] = self._buf[self._start : self._end]
            self._buf, self._start, self._end = new, 0, n
        self._buf[self._end : self._end + a.size] = a
        self._end += a.size

    def pop(self) -> FloatArray | None:
        """The next full step (a copy), or None if fewer than `step` samples are pending."""
        if self.pending < self.step:
            return None
        out = self._buf[self._start : self._start + self.step].copy()
        self._start += self.step
        if self._start == self._end:
            self._start = self._end = 0
        return out

    def clear(self) -> int:
        """Drop everything pending (barge-in); returns how many samples were dropped."""
        dropped = self.pending
        self._start = self._end = 0
        return dropped

    def drain_padded(self) -> list[FloatArray]:
        """Every pending sample as whole steps, the last one zero-padded; [] if empty.
        Leaves the chunker empty (end of a stream: flush the tail of speech)."""
        steps: list[FloatArray] = []
        while (chunk := self.pop()) is not None:
            steps.append(chunk)
        if self.pending:
            last = np.zeros(self.step, dtype=np.float32)
            last[: self.pending] = self._buf[self._start : self._end]
            steps.append(last)
            self.clear()
        return steps


__all__ = ["StepChunker"]
