"""`SimulatedVoiceAgent` on its own: a spoken reply with a mid-speech tool call, a backlog
that holds the voice back, a barge-in, and the settling an offline run steps by."""

from __future__ import annotations

import anyio

from echoagent.agent import VoiceAgent
from echoagent.events import (
    AgentAudio,
    AgentTranscript,
    Interruption,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
)
from echoagent.sim.agent import CHUNK_SECONDS, SimulatedVoiceAgent
from echoagent.sim.brain import AgentTurn, PlannedToolCall


class _Brain:
    async def respond(self, user_text: str) -> AgentTurn:
        return AgentTurn("One two three four five six seven eight.",
                         (PlannedToolCall("send_action", {"action": "thinking"}, after_words=4),))

    async def aclose(self) -> None:
        return None


def test_it_is_a_voice_agent() -> None:
    assert isinstance(SimulatedVoiceAgent(_Brain()), VoiceAgent)


def test_reply_is_spoken_with_the_call_after_four_words():
    async def go():
        async with SimulatedVoiceAgent(_Brain(), seed=1, response_delay=0.0, speed=50.0) as sim:
            await sim.send_text("count for me")
            audio_before_call, events = 0, []
            with anyio.fail_after(20):
                async for ev in sim:
                    events.append(ev)
                    if isinstance(ev, AgentAudio) and not any(isinstance(e, ToolCall) for e in events):
                        audio_before_call += ev.pcm.size
                    if isinstance(ev, ToolCall):
                        await sim.send_tool_result(ev.call_id, True, "started")
                    if isinstance(ev, TurnEnded):
                        break
            return sim, events, audio_before_call

    sim, events, before = anyio.run(go)
    assert isinstance(events[0], SessionStarted)
    reply = sim.replies[0]
    call_at = reply.tool_calls[0]["at_s"]
    assert 0.3 < call_at < reply.seconds - 0.3  # mid-speech, at the end of "four"
    assert abs(before / 24_000 - call_at) <= CHUNK_SECONDS + 0.01  # 100 ms chunks
    total = sum(e.pcm.size for e in events if isinstance(e, AgentAudio))
    assert abs(total / 24_000 - reply.seconds) < 0.01  # every sample arrives
    assert [e.text for e in events if isinstance(e, AgentTranscript)] == [reply.text]
    assert sim.tool_results["call_0_0"] == (True, "started")


def test_backlog_holds_the_voice_back_and_it_is_settled_meanwhile():
    async def go():
        held = {"backlog": 5.0}
        audio: list[int] = []
        ended = anyio.Event()

        async def listen(sim: SimulatedVoiceAgent) -> None:
            async for ev in sim:
                if isinstance(ev, AgentAudio):
                    audio.append(ev.pcm.size)
                if isinstance(ev, ToolCall):
                    await sim.send_tool_result(ev.call_id, True, "ok")
                if isinstance(ev, TurnEnded):
                    ended.set()

        sim = SimulatedVoiceAgent(_Brain(), backlog=lambda: held["backlog"],
                                  response_delay=0.0, lead_seconds=0.8)
        async with sim, anyio.create_task_group() as tg:
            tg.start_soon(listen, sim)
            await sim.send_text("count")
            with anyio.fail_after(20):
                await sim.wait_settled()  # nothing happens until the backlog drains
                assert sim.state == "waiting_room" and audio == [2400]  # one chunk
                held["backlog"] = 0.0  # the listener caught up: it goes on
                sim.clock_moved()
                await ended.wait()
                await sim.wait_settled()
            assert sum(audio) > 2400 and sim.state == "idle"
            tg.cancel_scope.cancel()

    anyio.run(go)


def test_a_line_while_speaking_is_a_barge_in():
    async def go():
        async with SimulatedVoiceAgent(_Brain(), response_delay=0.0, speed=5.0) as sim:
            await sim.send_text("count")
            events = []
            with anyio.fail_after(20):
                async for ev in sim:
                    events.append(ev)
                    if isinstance(ev, AgentAudio) and len(events) == 4:
                        await sim.send_text("stop")
                    if isinstance(ev, ToolCall):
                        await sim.send_tool_result(ev.call_id, True, "ok")
                    if isinstance(ev, TurnEnded):
                        break
            return sim, events

    sim, events = anyio.run(go)
    cut = next(i for i, e in enumerate(events) if isinstance(e, Interruption))
    assert events[cut].response_id == "reply-0" and sim.replies[0].interrupted
    corrected = events[cut + 1]
    assert isinstance(corrected, AgentTranscript) and corrected.corrected
    assert len(corrected.text) < len(sim.replies[0].text)  # what was heard, not the whole
    after = [e for e in events[cut:] if isinstance(e, AgentAudio)]
    assert after and all(e.response_id == "reply-1" for e in after)  # the answer to "stop"
    assert [r.user_text for r in sim.replies] == ["count", "stop"]


def test_the_user_takes_as_long_as_its_words_to_say_a_line():
    async def go():
        now = {"t": 0.0}
        sim = SimulatedVoiceAgent(_Brain(), clock=lambda: now["t"], response_delay=0.5,
                                  speed=50.0, user_words_per_second=2.0)
        timeline: list[tuple[float, str]] = []

        async def tick() -> None:  # an offline run: the clock moves only once it is settled
            while True:
                await sim.wait_settled()
                now["t"] = round(now["t"] + 0.1, 6)
                sim.clock_moved()
                await anyio.sleep(0)

        async with sim, anyio.create_task_group() as tg:
            tg.start_soon(tick)
            await sim.send_text("one two three four")  # 2 s at 2 words a second
            with anyio.fail_after(20):
                async for ev in sim:
                    if isinstance(ev, UserSpeech):
                        timeline.append((now["t"], f"user {ev.speaking}"))
                    elif isinstance(ev, AgentAudio) and not any(
                            k == "audio" for _, k in timeline):
                        timeline.append((now["t"], "audio"))
                    if isinstance(ev, ToolCall):
                        await sim.send_tool_result(ev.call_id, True, "ok")
                    if isinstance(ev, TurnEnded):
                        break
            tg.cancel_scope.cancel()
        return timeline

    timeline = anyio.run(go)
    assert [k for _, k in timeline] == ["user True", "user False", "audio"]
    (t0, _), (t1, _), (t2, _) = timeline
    assert t0 == 0.0 and 1.95 <= t1 <= 2.15 and 2.45 <= t2 <= 2.7  # then the response delay
