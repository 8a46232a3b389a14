"""`SimulatedVoiceAgent` on its own: the real adapter hears a spoken reply with a
mid-speech tool call, and a backlog that never drains holds the voice back."""

from __future__ import annotations

import anyio

from echoagent.events import AgentAudio, AgentTranscript, ToolCall, TurnEnded
from echoagent.sim.agent import SimulatedVoiceAgent
from echoagent.sim.brain import AgentTurn, PlannedToolCall


class _Brain:
    async def respond(self, user_text: str) -> AgentTurn:
        return AgentTurn("One two three four five six seven eight.",
                         (PlannedToolCall("send_action", {"action": "thinking"}, after_words=4),))

    async def aclose(self) -> None:
        return None


async def _connect(sim: SimulatedVoiceAgent):
    from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig

    agent = ElevenLabsAgent(ElevenLabsConfig(agent_id=sim.agent_id, base_url=sim.base_url))
    await agent.connect()
    return agent


def test_reply_is_spoken_with_the_call_after_four_words():
    async def go():
        async with SimulatedVoiceAgent(_Brain(), seed=1, response_delay=0.0) as sim:
            agent = await _connect(sim)
            await agent.send_text("count for me")
            audio_before_call, events = 0, []
            with anyio.fail_after(20):
                async for ev in agent:
                    events.append(ev)
                    if isinstance(ev, AgentAudio) and not any(isinstance(e, ToolCall) for e in events):
                        audio_before_call += ev.pcm.size
                    if isinstance(ev, ToolCall):
                        await agent.send_tool_result(ev.call_id, True, "started")
                    if isinstance(ev, TurnEnded):
                        break
            await agent.close()
            return sim, events, audio_before_call

    sim, events, before = anyio.run(go)
    reply = sim.replies[0]
    call_at = reply.tool_calls[0]["at_s"]
    assert 0.3 < call_at < reply.seconds - 0.3  # mid-speech, at the end of "four"
    # the call went out once that much audio was sent (100 ms chunks)
    assert abs(before / 24_000 - call_at) <= 0.11
    total = sum(e.pcm.size for e in events if isinstance(e, AgentAudio))
    assert abs(total / 24_000 - reply.seconds) < 0.01  # pcm_24000: every sample arrives
    assert [e.text for e in events if isinstance(e, AgentTranscript)] == [reply.text]
    assert sim.server.tool_results["call_0_0"]["result"] == "started"


def test_backlog_holds_the_voice_back():
    async def go():
        held = {"backlog": 5.0}
        async with SimulatedVoiceAgent(_Brain(), backlog=lambda: held["backlog"],
                                       response_delay=0.0, lead_seconds=0.8) as sim:
            agent = await _connect(sim)
            await agent.send_text("count")
            await sim.server.wait_until(lambda: sim.samples_sent > 0, timeout=20)
            await anyio.sleep(0.3)
            first = sim.samples_sent
            assert sim.state == "waiting_room" and sim.quiescent()
            held["backlog"] = 0.0  # the listener caught up: it goes on
            with anyio.fail_after(20):
                async for ev in agent:
                    if isinstance(ev, ToolCall):
                        await agent.send_tool_result(ev.call_id, True, "ok")
                    if isinstance(ev, TurnEnded):
                        break
            assert sim.samples_sent > first and sim.state == "idle"
            await agent.close()
            return first

    first = anyio.run(go)
    assert first == 2400  # one 100 ms chunk, then it waited
