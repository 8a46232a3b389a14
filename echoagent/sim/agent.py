"""The simulated voice agent: a brain behind the fake ElevenLabs server, spoken with real TTS.

    async with SimulatedVoiceAgent(ScriptedBrain(actions), seed=0) as sim:
        adapter = ElevenLabsAgent(ElevenLabsConfig(agent_id=sim.agent_id, base_url=sim.base_url))

The agent is `adapters.testing.FakeElevenLabsServer` on 127.0.0.1, so the session talks to
it with the *real* ElevenLabs adapter over the real wire protocol (base64 PCM audio events,
``client_tool_call`` / ``client_tool_result``, ``interruption``), as a production
deployment does. What it says comes from a `Brain` (rules or an LLM); its voice is
``echoagent.audio.speech.speak`` (espeak-ng when installed, else the procedural voice).
Tool calls are sent mid-speech, after the number of words the brain planned.

Pacing. A real TTS stream runs a little ahead of playout, not minutes ahead. This server
sends a reply's audio while the listener has less than ``lead_seconds`` of it unplayed
(``backlog()``, given by the simulation), so a user who barges in 2 s into a long reply
really interrupts it: the server stops, sends ``interruption`` and answers the new line.
"""

from __future__ import annotations

import logging
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import anyio

from echoagent.constants import SAMPLE_RATE
from echoagent.sim.brain import AgentTurn, Brain

log = logging.getLogger("echoagent.sim")

_CHUNK_MS = 100.0  # ElevenLabs sends roughly this much audio per message


@dataclass
class SpokenReply:
    """One reply the simulated agent spoke (or began to speak)."""

    index: int
    user_text: str
    text: str
    seconds: float  # length of the full reply audio
    tool_calls: list[dict[str, Any]] = field(default_factory=list)
    interrupted: bool = False


def _make_server_class() -> type:
    """The server subclass, built lazily so `echoagent.sim` imports without `adapters`."""
    from adapters.testing import FakeElevenLabsServer

    class _PacedElevenLabsServer(FakeElevenLabsServer):
        """The fake ElevenLabs server, paced by the listener's backlog instead of a
        fixed speed-up, with a bookkeeping of what it is doing for the simulation."""

        def __init__(self, owner: SimulatedVoiceAgent, **kwargs: Any) -> None:
            super().__init__(**kwargs)
            self.owner = owner
            self.samples_sent = 0  # 24 kHz samples of audio sent (stale ones included)
            self.state = "starting"  # idle | thinking | speaking | waiting_clock | waiting_room
            self.pending_inputs = 0
            self._voiced = -1
            self.clock_target = 0.0
            self.sent_types: Counter[str] = Counter()  # message types sent, for the settle check

        async def send_json(self, conn: Any, msg: dict[str, Any]) -> None:
            self.sent_types[str(msg.get("type"))] += 1
            await super().send_json(conn, msg)

        async def _wait_clock(self, seconds: float) -> None:
            clock = self.owner.clock
            if clock is None or seconds <= 0:
                return
            target = clock() + seconds
            self.state = "waiting_clock"
            self.clock_target = target
            while clock() < target:
                await anyio.sleep(self.owner.poll_seconds)
            self.state = "speaking"

        async def pace(self, ms: float) -> None:
            backlog = self.owner.backlog
            if backlog is None:
                await super().pace(ms)
                return
            self.state = "waiting_room"
            while backlog() >= self.owner.lead_seconds:
                await anyio.sleep(self.owner.poll_seconds)
            self.state = "speaking"

        async def _send_audio(self, conn: Any, piece: Any, eid: int, resampler: Any, *,
                              flush: bool = False, stale: bool = False) -> None:
            if eid != self._voiced and not stale:
                # Time to first audio: the LLM's tool calls are out, the TTS is not yet.
                self._voiced = eid
                await self._wait_clock(self.owner.response_delay)
            self.samples_sent += int(piece.size)
            await super()._send_audio(conn, piece, eid, resampler, flush=flush, stale=stale)

        async def _on_user_turn(self, conn: Any, text: str, *, spoken: bool,
                                interrupted: bool) -> None:
            if interrupted and self.owner.replies:
                self.owner.replies[-1].interrupted = True
            self.pending_inputs += 1
            await super()._on_user_turn(conn, text, spoken=spoken, interrupted=interrupted)

        async def _player(self, conn: Any) -> None:
            while True:
                self.state = "idle"
                text = await conn.recv_inbox.receive()
                self.pending_inputs -= 1
                self.state = "thinking"
                turn = await self.script.next_turn(text, conn.turn_index)
                conn.turn_index += 1
                if turn is not None:
                    self.state = "speaking"
                    await self._play(conn, turn)

    return _PacedElevenLabsServer


class SimulatedVoiceAgent:
    """A fake ElevenLabs agent on loopback whose replies come from ``brain``.

    brain:        user text -> `AgentTurn` (`ScriptedBrain`, `LLMBrain`, or your own).
    seed:         seeds the voice of each reply (reply i uses ``seed * 1000 + i``).
    backlog:      ``() -> seconds`` of agent audio sent but not yet played; None paces at
                  ``speed`` times real time instead (tests that need no listener).
    lead_seconds: how far ahead of playout the voice stream may run.
    response_delay: playout seconds from the user's line to the reply's first audio (a
                  real agent's LLM + TTS latency); tool calls planned at word 0 go first.
    clock:        ``() -> seconds`` on the playout clock (None: no response delay).
    """

    agent_id = "agent_echoagent_sim"

    def __init__(
        self,
        brain: Brain,
        *,
        seed: int = 0,
        backlog: Callable[[], float] | None = None,
        lead_seconds: float = 0.8,
        response_delay: float = 1.0,
        clock: Callable[[], float] | None = None,
        poll_seconds: float = 0.002,
        speed: float = 20.0,
        output_format: str = "pcm_24000",
    ) -> None:
        self.brain = brain
        self.seed = seed
        self.backlog = backlog
        self.lead_seconds = lead_seconds
        self.response_delay = response_delay
        self.clock = clock
        self.poll_seconds = poll_seconds
        self.replies: list[SpokenReply] = []
        self.errors: list[str] = []
        from adapters.testing import Script

        cls = _make_server_class()
        self.server = cls(
            self,
            script=Script(brain=self._respond),
            agent_id=self.agent_id,
            agent_output_format=output_format,
            chunk_ms=_CHUNK_MS,
            speed=speed,
            ping_interval_s=None,
            tool_result_timeout=30.0,
            send_stale_audio=False,
        )

    async def __aenter__(self) -> SimulatedVoiceAgent:
        await self.server.__aenter__()
        return self

    async def __aexit__(self, *exc: Any) -> None:
        await self.server.__aexit__(*exc)

    @property
    def base_url(self) -> str:
        return str(self.server.base_url)

    @property
    def samples_sent(self) -> int:
        return int(self.server.samples_sent)

    @property
    def state(self) -> str:
        return str(self.server.state)

    def quiescent(self) -> bool:
        """Nothing will happen until the listener plays more audio or the user speaks:
        idle with no input pending, or holding audio back for lack of room."""
        s = self.server
        answered = len(s.tool_results) >= len(s.tool_calls_sent)
        if s.pending_inputs > 0 or not answered:
            return False
        if s.state == "waiting_clock":
            return self.clock is not None and self.clock() < s.clock_target
        return s.state == "idle" or (
            s.state == "waiting_room"
            and self.backlog is not None
            and self.backlog() >= self.lead_seconds
        )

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
                got = self.server.tool_results.get(call["call_id"])
                add(call["call_id"], got["result"] if got else "not done: the user interrupted")

    async def _respond(self, user_text: str) -> Any:
        from adapters.testing import ScriptedToolCall, Turn
        from echoagent.audio.speech import speak

        index = len(self.replies)
        self._feed_results()
        try:
            turn: AgentTurn = await self.brain.respond(user_text)
        except Exception as err:  # an LLM that is down: say so instead of hanging
            log.info("the brain failed: %s", err)
            self.errors.append(str(err))
            turn = AgentTurn("Sorry, I lost my train of thought.")
        speech = await anyio.to_thread.run_sync(speak, turn.text, self.seed * 1000 + index,
                                                SAMPLE_RATE)
        ends = list(speech.word_ends)
        calls = []
        for k, planned in enumerate(turn.tool_calls):
            if planned.after_words <= 0 or not ends:
                at = 0.0
            else:
                at = float(ends[min(planned.after_words, len(ends)) - 1])
            calls.append(ScriptedToolCall(
                planned.name, dict(planned.arguments), at_ms=at * 1000.0,
                call_id=planned.call_id or f"call_{index}_{k}",
            ))
        self.replies.append(SpokenReply(
            index, user_text, turn.text, speech.duration,
            [{"name": c.name, "arguments": c.arguments, "at_s": c.at_ms / 1000.0,
              "call_id": c.call_id} for c in calls],
        ))
        return Turn(speech=speech.audio, text=turn.text, tool_calls=calls)


__all__ = ["SimulatedVoiceAgent", "SpokenReply"]
