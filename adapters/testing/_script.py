"""Scripts for the fake voice-agent servers: turns of speech, text and tool calls."""

from __future__ import annotations

import inspect
from collections.abc import Awaitable, Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any, TypeAlias

import numpy as np
import numpy.typing as npt

from echoagent.errors import EchoAgentError

FloatArray = npt.NDArray[np.float32]
SpeechSource: TypeAlias = "FloatArray | Callable[[], Iterable[FloatArray]] | Iterable[FloatArray] | None"


class ProtocolViolation(EchoAgentError, AssertionError):
    """The client sent something the real service would reject."""


@dataclass(slots=True)
class ScriptedToolCall:
    """A tool call the fake agent makes ``at_ms`` into its turn's speech.

    ``expect_ok`` / ``expect_result`` (a string that must equal the result, or a
    predicate on it) are checked when the answer arrives; a mismatch is a violation.
    ``wait_for_result``: the turn does not end before the answer arrives (ElevenLabs
    ``expects_response``). ``followup`` is what the agent says after the result (OpenAI:
    the response to the client's ``response.create``)."""

    name: str
    arguments: dict[str, Any] = field(default_factory=dict)
    at_ms: float = 0.0
    call_id: str | None = None
    expect_ok: bool | None = None
    expect_result: str | Callable[[str], bool] | None = None
    wait_for_result: bool = True
    followup: Turn | None = None


@dataclass(slots=True)
class Turn:
    """One agent turn: speech (float32 at 24 kHz: an array, a callable returning an
    iterable of chunks, or an iterable of chunks, which plays only once), its transcript,
    tool calls, and test hooks."""

    speech: SpeechSource = None
    text: str = ""
    tool_calls: list[ScriptedToolCall] = field(default_factory=list)
    interrupt_at_ms: float | None = None  # the fake "hears" the user there
    interrupt_text: str = "wait, stop"
    drop_connection_at_ms: float | None = None  # abort the socket there (first connection only)

    def chunks(self) -> Iterator[FloatArray]:
        src = self.speech
        if src is None:
            return iter(())
        if isinstance(src, np.ndarray):
            return iter((np.asarray(src, dtype=np.float32).reshape(-1),))
        chunks = src() if callable(src) else src  # a bare iterator plays only once
        return (np.asarray(c, dtype=np.float32).reshape(-1) for c in chunks)


Brain = Callable[[str], "Turn | None | Awaitable[Turn | None]"]
"""User text -> the agent's next turn (``None``: stay silent). May be async."""


@dataclass(slots=True)
class Script:
    """What a fake agent says: a greeting, then ``turns`` in order for each user input
    (text or injected speech), then whatever ``brain`` returns."""

    greeting: Turn | None = None
    turns: list[Turn] = field(default_factory=list)
    brain: Brain | None = None

    async def next_turn(self, user_text: str, index: int) -> Turn | None:
        if index < len(self.turns):
            return self.turns[index]
        if self.brain is None:
            return None
        out = self.brain(user_text)
        if inspect.isawaitable(out):
            out = await out
        assert out is None or isinstance(out, Turn)
        return out


def synth_speech(
    seconds: float, *, seed: int = 0, rate: int = 24_000, level: float = 0.3
) -> FloatArray:
    """Deterministic speech-like audio: a wobbling harmonic voice with syllable envelopes."""
    rng = np.random.default_rng(seed)
    n = int(round(seconds * rate))
    t = np.arange(n, dtype=np.float64) / rate
    f0 = 120.0 + 30.0 * rng.random() + 15.0 * np.sin(2 * np.pi * 0.7 * t)
    phase = 2 * np.pi * np.cumsum(f0) / rate
    voice = sum(np.sin(k * phase) / k for k in range(1, 6))
    syllables = 0.5 * (1 - np.cos(2 * np.pi * 4.0 * t))
    x = level * voice * syllables / 2.3
    return np.asarray(x, dtype=np.float32)


def split_chunks(x: FloatArray, chunk: int) -> list[FloatArray]:
    return [x[i : i + chunk] for i in range(0, x.size, chunk)]
