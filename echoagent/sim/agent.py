"""The simulated voice agent: a `VoiceAgent` whose replies come from a brain, spoken with
real TTS, in process.

    async with SimulatedVoiceAgent(ScriptedBrain(actions), seed=0) as agent:
        await agent.send_text("hello")
        async for event in agent:            # AgentTranscript, AgentAudio, ToolCall, ...
            ...

It behaves like a hosted agent seen through an adapter: a user line while it speaks is a
barge-in (`Interruption` of the reply, then a `corrected` transcript of what was heard);
a user line can take as long to say as its words (`UserSpeech` before and after it);
each reply is its transcript, 100 ms chunks of 24 kHz speech, the planned tool calls at the
end of the word the brain chose, and `TurnEnded` once the calls are answered. What it says
comes from a `Brain` (rules or an LLM); its voice is ``echoagent.audio.speech.speak``
(espeak-ng when installed, else the procedural voice).

Pacing. A real TTS stream runs a little ahead of playout, not minutes ahead. The agent
sends a reply's audio while the listener has less than ``lead_seconds`` of it unplayed
(``backlog()``), and waits ``response_delay`` seconds of playout (``clock()``) before a
reply's first audio, as an LLM + TTS would. The listener tells it when the playout clock
moved (`clock_moved`); without a clock it paces at ``speed`` times real time.

Settling. `wait_settled` returns once the agent can do nothing more until the playout clock
moves or the user speaks, and the listener has taken every event and answered every tool
call: an offline run steps the clock only then, so its result depends only on the seed.
"""

from __future__ import annotations

import logging
from collections import deque
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field
from typing import Any, Literal

import anyio
import anyio.abc
import numpy as np
import numpy.typing as npt

from echoagent.audio.pcm import float32_to_int16, int16_to_float32
from echoagent.constants import SAMPLE_RATE
from echoagent.events import (
    AgentAudio,
    AgentTranscript,
    Event,
    Interruption,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
)
from echoagent.sim.brain import AgentTurn, Brain

log = logging.getLogger("echoagent.sim")

CHUNK_SECONDS = 0.1  # hosted agents send roughly this much audio per message
USER_WORDS_PER_SECOND = 2.5  # how fast the simulated user talks (150 words a minute)
State = Literal["starting", "idle", "listening", "thinking", "speaking", "waiting_clock",
                "waiting_room", "waiting_results", "closed"]


@dataclass
class SpokenReply:
    """One reply the simulated agent spoke (or began to speak)."""

    index: int
    user_text: str
    text: str
    seconds: float  # length of the full reply audio
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    interrupted: bool = False


@dataclass
class _Call:
    call_id: str
    name: str
    arguments: dict[str, Any]
    at_s: float  # seconds into the reply's speech


class _Interrupted(Exception):
    """The user spoke while the reply was playing."""


class SimulatedVoiceAgent:
    """A simulated hosted voice agent (see the module docstring).

    brain:        user text -> `AgentTurn` (`ScriptedBrain`, `LLMBrain`, or your own).
    seed:         seeds the voice of each reply (reply i uses ``seed * 1000 + i``).
    backlog:      ``() -> seconds`` of agent audio sent but not yet played; None paces at
                  ``speed`` times real time instead.
    lead_seconds: how far ahead of playout the voice stream may run.
    response_delay: playout seconds from the user's line to the reply's first audio.
    clock:        ``() -> seconds`` on the playout clock (None: no response delay).
    user_words_per_second: how fast the user says a line: it takes that long on the playout
                  clock, between `UserSpeech` events (0, the default, or no clock: at once;
                  `echoagent simulate` sets `USER_WORDS_PER_SECOND` for a generator that
                  listens, `GeneratorInfo.listens`).
    """

    def __init__(
        self,
        brain: Brain,
        *,
        seed: int = 0,
        backlog: Callable[[], float] | None = None,
        lead_seconds: float = 0.8,
        response_delay: float = 1.0,
        clock: Callable[[], float] | None = None,
        speed: float = 20.0,
        realtime: bool = False,
        user_words_per_second: float = 0.0,
    ) -> None:
        self.brain = brain
        self.seed = seed
        self.backlog = backlog
        self.lead_seconds = lead_seconds
        self.response_delay = response_delay
        self.clock = clock
        self.speed = speed
        self.realtime = realtime  # True: the clock runs on its own; False: `clock_moved` says so
        self.user_words_per_second = user_words_per_second
        self.replies: list[SpokenReply] = []
        self.errors: list[str] = []
        self.tool_results: dict[str, tuple[bool, Any]] = {}
        self.played_reports: list[tuple[str | None, int]] = []
        self.state: State = "starting"
        self._outbox: deque[Event] = deque()
        self._inbox: deque[str] = deque()
        self._handed_out: Event | None = None  # the event the listener is handling
        self._calls_sent: list[str] = []
        self._unconsumed_samples = 0
        self._changed = anyio.Event()
        self._speaking_scope: anyio.CancelScope | None = None
        self._barge_in: str | None = None
        self._sent = 0  # samples of the current reply sent
        self._clock_target = 0.0
        self._task_group: anyio.abc.TaskGroup | None = None
        self._closed = False

    # --- lifecycle ------------------------------------------------------------------------

    async def __aenter__(self) -> SimulatedVoiceAgent:
        self._task_group = anyio.create_task_group()
        await self._task_group.__aenter__()
        self._task_group.start_soon(self._player)
        self._emit(SessionStarted(_pcm24(), _pcm24(), conversation_id="sim", provider="sim"))
        return self

    async def __aexit__(self, *exc: Any) -> None:
        await self.close()
        if self._task_group is not None:
            self._task_group.cancel_scope.cancel()
            await self._task_group.__aexit__(None, None, None)
            self._task_group = None

    # --- VoiceAgent -------------------------------------------------------------------------

    def __aiter__(self) -> AsyncIterator[Event]:
        return self._events()

    async def _events(self) -> AsyncIterator[Event]:
        while True:
            self._consumed()
            while not self._outbox and not self._closed:
                await self._wait_change()
            if not self._outbox:
                return
            event = self._outbox.popleft()
            self._handed_out = event
            yield event

    async def send_text(self, text: str) -> None:
        """A user line: a new turn, or a barge-in while the agent speaks."""
        if self.state in ("speaking", "waiting_clock", "waiting_room") and self._speaking_scope:
            self._barge_in = text
            self._speaking_scope.cancel()
        else:
            self._inbox.append(text)
        self._notify()

    async def send_user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = SAMPLE_RATE) -> None:
        return None  # the simulated agent has no ASR: its user speaks in text lines

    async def send_tool_result(self, call_id: str, ok: bool, payload: str | dict[str, Any]) -> None:
        if call_id in self.tool_results:
            log.warning("tool call %s answered twice", call_id)
        self.tool_results[call_id] = (ok, payload)
        self._notify()

    async def report_played(self, item_id: str | None, audio_end_ms: int) -> None:
        self.played_reports.append((item_id, audio_end_ms))

    async def close(self) -> None:
        self._closed = True
        self.state = "closed"
        if self._speaking_scope is not None:
            self._speaking_scope.cancel()
        self._notify()

    # --- what the listener and the offline clock see ----------------------------------------

    @property
    def unconsumed_seconds(self) -> float:
        """Speech sent that the listener has not taken in yet (the rest of the backlog is
        in the listener's own queue)."""
        return self._unconsumed_samples / SAMPLE_RATE

    def clock_moved(self) -> None:
        """The playout clock advanced (offline runs: once per step)."""
        self._notify()

    def settled(self) -> bool:
        """Nothing happens until the playout clock moves or the user speaks (see the module
        docstring)."""
        if self._outbox or self._handed_out is not None or self._inbox or self._barge_in:
            return False
        if any(c not in self.tool_results for c in self._calls_sent):
            return False
        if self.state == "idle" or self.state == "closed":
            return True
        if self.state in ("waiting_clock", "listening"):
            return not self._clock_reached()
        return self.state == "waiting_room" and not self._room()

    async def wait_settled(self) -> None:
        while not self.settled():
            await self._wait_change()

    # --- the player -------------------------------------------------------------------------

    async def _player(self) -> None:
        while not self._closed:
            self.state = "idle"
            self._notify()
            while not self._inbox:
                if self._closed:
                    return
                await self._wait_change()
            text: str | None = self._inbox.popleft()
            while text is not None and not self._closed:
                text = await self._reply(text)

    async def _reply(self, user_text: str) -> str | None:
        """Speak one reply; returns the user line that barged in, if one did."""
        await self._hear(user_text)
        self.state = "thinking"
        self._notify()
        index = len(self.replies)
        turn, speech, word_ends = await self._compose(user_text, index)
        calls = self._plan_calls(turn, word_ends, index)
        reply = SpokenReply(index, user_text, turn.text, speech.size / SAMPLE_RATE,
                            [{"name": c.name, "arguments": c.arguments, "at_s": c.at_s,
                              "call_id": c.call_id} for c in calls])
        self.replies.append(reply)
        response_id = f"reply-{index}"
        self._sent = 0
        with anyio.CancelScope() as scope:
            self._speaking_scope = scope
            self.state = "speaking"
            if turn.text:
                self._emit(AgentTranscript(turn.text, response_id=response_id))
            await self._speak(speech, calls, response_id)
            self.state = "waiting_results"
            self._notify()
            while any(c.call_id not in self.tool_results for c in calls) and not self._closed:
                await self._wait_change()
        self._speaking_scope = None
        if self._barge_in is not None:
            text, self._barge_in = self._barge_in, None
            reply.interrupted = True
            heard = int(len(turn.text) * min(1.0, self._sent / max(1, speech.size)))
            self._emit(Interruption(reason="user_speech", response_id=response_id))
            if turn.text:
                self._emit(AgentTranscript(turn.text[:heard], corrected=True, response_id=response_id))
            return text
        if not self._closed:
            self._emit(TurnEnded(response_id=response_id))
        return None

    async def _compose(self, user_text: str, index: int) -> tuple[AgentTurn, npt.NDArray[np.float32], list[float]]:
        from echoagent.audio.speech import speak

        self._feed_results()
        try:
            turn: AgentTurn = await self.brain.respond(user_text)
        except Exception as err:  # an LLM that is down: say so instead of hanging
            log.info("the brain failed: %s", err)
            self.errors.append(str(err))
            turn = AgentTurn("Sorry, I lost my train of thought.")
        speech = await anyio.to_thread.run_sync(speak, turn.text, self.seed * 1000 + index, SAMPLE_RATE)
        # 16-bit PCM, as every hosted agent sends its speech
        pcm = int16_to_float32(float32_to_int16(speech.audio))
        return turn, pcm, [float(t) for t in speech.word_ends]

    def _plan_calls(self, turn: AgentTurn, word_ends: list[float], index: int) -> list[_Call]:
        calls = []
        for k, planned in enumerate(turn.tool_calls):
            at = 0.0 if planned.after_words <= 0 or not word_ends else \
                word_ends[min(planned.after_words, len(word_ends)) - 1]
            calls.append(_Call(planned.call_id or f"call_{index}_{k}", planned.name,
                               dict(planned.arguments), at))
        return sorted(calls, key=lambda c: c.at_s)

    async def _speak(self, speech: npt.NDArray[np.float32], calls: list[_Call], response_id: str) -> None:
        """Send the reply's chunks and the calls at their times (``_sent``: samples sent)."""
        chunk = int(round(CHUNK_SECONDS * SAMPLE_RATE))
        pending = list(calls)
        first = True
        while True:
            while pending and (self._sent >= speech.size or pending[0].at_s * SAMPLE_RATE <= self._sent):
                call = pending.pop(0)
                self._calls_sent.append(call.call_id)
                self._emit(ToolCall(call.call_id, call.name, call.arguments, response_id=response_id))
            if self._sent >= speech.size:
                return
            if first:  # time to first audio: the LLM's tool calls are out, the TTS is not yet
                first = False
                await self._wait_clock(self.response_delay)
            piece = speech[self._sent : self._sent + chunk]
            self._emit(AgentAudio(piece, SAMPLE_RATE, response_id=response_id, item_id=response_id))
            self._sent += piece.size
            await self._pace(piece.size / SAMPLE_RATE)

    async def _hear(self, text: str) -> None:
        """The user says ``text`` (its words at ``user_words_per_second`` of playout),
        bracketed by `UserSpeech` as a hosted agent's voice activity detection reports it."""
        rate = self.user_words_per_second
        if self.clock is None or rate <= 0 or not text.split():
            return
        self._emit(UserSpeech(True))
        self._clock_target = self.clock() + len(text.split()) / rate
        self.state = "listening"
        while not self._clock_reached():
            await self._wait_change(self._clock_target - self.clock())
        self._emit(UserSpeech(False))

    async def _wait_clock(self, seconds: float) -> None:
        if self.clock is None or seconds <= 0:
            return
        self._clock_target = self.clock() + seconds
        self.state = "waiting_clock"
        while not self._clock_reached():
            await self._wait_change(self._clock_target - self.clock())
        self.state = "speaking"

    def _clock_reached(self) -> bool:
        return self.clock is None or self.clock() >= self._clock_target

    async def _pace(self, seconds: float) -> None:
        if self.backlog is None:
            await anyio.sleep(seconds / self.speed)
            return
        self.state = "waiting_room"
        while not self._room():
            await self._wait_change(self.backlog() - self.lead_seconds)
        self.state = "speaking"

    def _room(self) -> bool:
        return self.backlog is None or self.backlog() < self.lead_seconds

    def _feed_results(self) -> None:
        """Give an LLM brain the results of its earlier calls (an interrupted reply's
        unsent calls get a result too: chat APIs want one per call)."""
        add = getattr(self.brain, "add_tool_result", None)
        if add is None:
            return
        for reply in self.replies:
            for call in reply.tool_calls:
                if call.get("fed"):
                    continue
                call["fed"] = True
                got = self.tool_results.get(call["call_id"])
                add(call["call_id"], str(got[1]) if got else "not done: the user interrupted")

    # --- plumbing ---------------------------------------------------------------------------

    def _emit(self, event: Event) -> None:
        if isinstance(event, AgentAudio):
            self._unconsumed_samples += int(event.pcm.size)
        self._outbox.append(event)
        self._notify()

    def _consumed(self) -> None:
        """The listener asks for the next event: it has handled the one before."""
        event, self._handed_out = self._handed_out, None
        if isinstance(event, AgentAudio):
            self._unconsumed_samples -= int(event.pcm.size)
        if event is not None:
            self._notify()

    def _notify(self) -> None:
        self._changed.set()
        self._changed = anyio.Event()

    async def _wait_change(self, timeout: float | None = None) -> None:
        """Until something changes; in real time also until ``timeout`` seconds pass (the
        clock and the backlog move on their own then)."""
        changed = self._changed
        if self.realtime and timeout is not None:
            with anyio.move_on_after(max(0.005, timeout)):
                await changed.wait()
        else:
            await changed.wait()


def _pcm24() -> Any:
    from echoagent.events import AudioFormat

    return AudioFormat("pcm16", SAMPLE_RATE)


__all__ = ["CHUNK_SECONDS", "SimulatedVoiceAgent", "SpokenReply"]
