"""AvatarSession: routing, tools, barge-in, disconnects, with the shipped fakes."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from echoagent.audio.library import MusicLibrary, Track
from echoagent.constants import SAMPLES_PER_STEP
from echoagent.events import (
    AgentAudio,
    AgentTranscript,
    Disconnected,
    Interruption,
    ToolCall,
    TurnEnded,
    UserSpeech,
    UserTranscript,
)
from echoagent.motion.clip import MotionClip
from echoagent.motion.testing import still_clip
from echoagent.packets import Packet, event_to_dict
from echoagent.session import AvatarSession
from echoagent.sinks.base import CollectingSink, Sink
from echoagent.testing import (
    AwaitToolResult,
    Disconnect,
    FakeGenerator,
    FakeVoiceAgent,
    Pause,
    motion_energy,
    tone,
)
from echoagent.tools import ToolContext, builtin_registry, tool

pytestmark = pytest.mark.anyio
N = SAMPLES_PER_STEP


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


def clip_loader(ref: str) -> MotionClip:
    return still_clip(30)


def music() -> MusicLibrary:
    return MusicLibrary(
        [Track("Tiny Tune", "pop", 110, ("happy",), "builtin:pop", 1.0)], builtin=False,
        renderer=lambda g, b, s, seed: 0.5 * np.ones(int(s * 24000), np.float32),
    )


def session(agent: FakeVoiceAgent, **kw: Any) -> AvatarSession:
    kw.setdefault("realtime", False)
    kw.setdefault("tail_seconds", 1.0)
    return AvatarSession(agent, kw.pop("generator", FakeGenerator()), music=music(),
                         exemplar_loader=clip_loader, **kw)


def events(packets: list[Packet], kind: str) -> list[tuple[int, dict[str, Any]]]:
    return [(p.seq, {k: v for k, v in event_to_dict(e).items() if k != "kind"})
            for p in packets for e in p.events if e.type == kind]


async def test_agent_audio_flows_to_contiguous_packets_and_the_session_ends() -> None:
    speech = tone(1.0, sample_rate=16_000)
    agent = FakeVoiceAgent([
        AgentAudio(speech[:8000], 16_000, response_id="r1"),
        AgentAudio(speech[8000:], 16_000, response_id="r1"),
        AgentTranscript("hello there"),
        UserTranscript("hi"),
        TurnEnded("r1"),
    ])
    sink = CollectingSink()
    async with session(agent, sinks=[sink]) as s:
        packets = [p async for p in s]
    assert isinstance(sink, Sink)
    assert [p.seq for p in packets] == list(range(len(packets)))
    assert len(packets) == 4 + 4  # 1 s of speech (3.75 steps) + 1 s of settling
    audio = np.concatenate([p.audio for p in packets])
    assert np.abs(audio[: 23000]).max() > 0.1 and not audio[24100:].any()
    assert events(packets, "agent_transcript")[0][1]["text"] == "hello there"
    assert events(packets, "user_transcript")[0][1]["text"] == "hi"
    assert [p.seq for p in sink.packets] == [p.seq for p in packets]
    assert sink.closed and agent.closed


async def test_tool_call_result_reaches_the_agent_and_the_action_starts_next_step() -> None:
    agent = FakeVoiceAgent([
        AgentAudio(tone(0.6), response_id="r1"),
        ToolCall("c1", "send_action", {"action": "raise_up_both_hands"}),
        AwaitToolResult("c1"),
        AgentAudio(tone(0.6), response_id="r1"),
        TurnEnded("r1"),
    ])
    async with session(agent) as s:
        packets = [p async for p in s]
    call_id, ok, payload = agent.tool_results[0]
    assert call_id == "c1" and ok
    result = json.loads(payload if isinstance(payload, str) else json.dumps(payload))
    assert result["status"] == "started" and result["action"] == "raise_up_both_hands"
    seq = result["seq"]
    assert result["starts_at_pts"] == pytest.approx(packets[seq].pts, abs=1e-6)
    assert events(packets, "action_started") == [
        (seq, {"action": "raise_up_both_hands", "action_kind": "gesture", "seq": seq,
               "until_seq": seq + 8})
    ]
    assert events(packets, "tool_call")[0][1]["name"] == "send_action"
    assert events(packets, "tool_result")[0][1]["ok"] is True
    assert seq <= 2  # the first step that started after the call


async def test_bad_and_failing_tools_get_error_results_and_the_session_lives() -> None:
    registry = builtin_registry()

    @tool
    async def explode(ctx: ToolContext) -> dict[str, Any]:
        """A plugin tool with a bug."""
        raise RuntimeError("kaboom")

    registry.add(explode)
    agent = FakeVoiceAgent([
        ToolCall("c1", "send_action", {"action": "moonwalk"}),
        ToolCall("c2", "explode", {}),
        ToolCall("c3", "play_music", {"title": "polka"}),
        ToolCall("c4", "play_music", {"title": "tiny"}),
        AwaitToolResult("c4"),
        ToolCall("c5", "stop_music", {}),
        AwaitToolResult("c1"), AwaitToolResult("c2"), AwaitToolResult("c3"), AwaitToolResult("c5"),
    ])
    async with session(agent, tools=registry) as s:
        packets = [p async for p in s]
    results = {r[0]: r for r in agent.tool_results}
    assert set(results) == {"c1", "c2", "c3", "c4", "c5"}
    assert not results["c1"][1] and "raise_up_both_hands" in str(results["c1"][2])
    assert not results["c2"][1]
    assert not results["c3"][1] and "Tiny Tune" in str(results["c3"][2])
    assert results["c4"][1] and "Tiny Tune" in str(results["c4"][2])
    assert results["c5"][1]
    assert s.tool_failures == 3
    assert events(packets, "music_started") and events(packets, "music_stopped")
    assert [p.seq for p in packets] == list(range(len(packets)))


async def test_interruption_flushes_sinks_reports_played_position_and_settles() -> None:
    speech = tone(3.0)
    agent = FakeVoiceAgent([AgentAudio(speech, response_id="r1", item_id="item_1")], end=False)
    sink = CollectingSink()
    packets: list[Packet] = []
    async with session(agent, sinks=[sink]) as s:
        async for p in s:
            packets.append(p)
            if p.seq == 3 and len(packets) == 4:
                speaking = motion_energy(p.motion)
                agent.push(Interruption(response_id="r1"))
                # a late chunk of the interrupted response must not play
                agent.push(AgentAudio(tone(0.5), response_id="r1", item_id="item_1"))
            if len(packets) == 14:
                agent.finish()
    assert sink.flushes == [4]
    assert agent.played == [("item_1", 4 * N * 1000 // 24000)]
    barge = s.barge_ins[0]
    assert barge.result.dropped_samples == speech.size - 4 * N
    played = sink.packets
    assert [p.seq for p in played] == list(range(len(played)))
    audio = np.concatenate([p.audio for p in played])
    np.testing.assert_array_equal(audio[: 4 * N], speech[: 4 * N])
    assert not audio[4 * N :].any()
    tail = [motion_energy(p.motion) for p in played[8:]]
    assert max(tail) < 0.1 * speaking
    assert events(packets, "flush") == [(4, {"from_seq": 4})]


async def test_disconnect_then_reconnect_is_reported_and_keeps_going() -> None:
    second = FakeVoiceAgent([
        ToolCall("c9", "send_action", {"action": "thinking"}),
        AwaitToolResult("c9"),
        AgentAudio(tone(0.3), response_id="r2"),
    ])

    async def reconnect() -> FakeVoiceAgent:
        return second

    first = FakeVoiceAgent([AgentAudio(tone(0.3), response_id="r1"), Disconnect("network down")])
    async with session(first, reconnect=reconnect, reconnect_backoff=0.001) as s:
        packets = [p async for p in s]
    assert events(packets, "disconnected")[0][1] == {"reason": "network down", "will_reconnect": True}
    assert events(packets, "reconnected")[0][1]["attempt"] == 1
    assert second.tool_results[0][1] is True
    assert events(packets, "action_started")[0][1]["action"] == "thinking"
    assert [p.seq for p in packets] == list(range(len(packets)))


async def test_disconnect_without_reconnect_idles_and_reported_events_pass_through() -> None:
    agent = FakeVoiceAgent([
        Disconnected("peer went away", will_reconnect=True),
        AgentAudio(tone(0.3)),
        Disconnect("gone"),
    ])
    async with session(agent) as s:
        packets = [p async for p in s]
    kinds = events(packets, "disconnected")
    assert kinds[0][1]["reason"] == "peer went away"
    assert kinds[1][1] == {"reason": "gone", "will_reconnect": False}
    assert s.disconnects == 2


async def test_failing_generator_steps_hold_the_pose_and_the_stream_continues() -> None:
    from echoagent.errors import GeneratorError
    from echoagent.testing import FakeGeneratorSession

    class Flaky(FakeGenerator):
        async def open(self, config=None):  # type: ignore[no-untyped-def]
            inner = await super().open(config)
            real = inner.step
            count = {"n": 0}

            async def step(audio, control=None):  # type: ignore[no-untyped-def]
                count["n"] += 1
                if count["n"] == 3:
                    raise GeneratorError("GPU fell over")
                return await real(audio, control)

            inner.step = step  # type: ignore[method-assign]
            return inner

    agent = FakeVoiceAgent([AgentAudio(tone(1.0))])
    async with session(agent, generator=Flaky()) as s:
        packets = [p async for p in s]
    assert isinstance(FakeGeneratorSession, type)
    assert events(packets, "generator_error")[0][0] == 2
    np.testing.assert_array_equal(packets[2].motion.rotations[0], packets[1].motion.rotations[-1])
    assert [p.seq for p in packets] == list(range(len(packets)))
    assert s.stats.generator_errors == 1


async def test_end_to_end_through_the_fake_elevenlabs_server() -> None:
    from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig
    from adapters.testing import FakeElevenLabsServer, Script, ScriptedToolCall, Turn, synth_speech

    speech = synth_speech(1.2, seed=1)
    turn = Turn(speech, "Let me think.", tool_calls=[
        ScriptedToolCall("send_action", {"action": "thinking"}, at_ms=300, expect_ok=True),
    ])
    packets: list[Packet] = []
    async with FakeElevenLabsServer(Script(greeting=turn), agent_output_format="pcm_16000") as fake:
        agent = ElevenLabsAgent(ElevenLabsConfig(agent_id=fake.agent_id, base_url=fake.base_url))
        async with session(agent, end_with_agent=False) as s:
            async for p in s:
                packets.append(p)
                done = events(packets, "tool_result") and fake.turns_completed >= 1
                if done and s.client.queued_seconds == 0 and len(packets) > 12:
                    break
                assert len(packets) < 400, "the conversation never completed"
    assert len(fake.tool_results) == 1
    (seq, data), = events(packets, "action_started")
    assert data["action"] == "thinking"
    audio = np.concatenate([p.audio for p in packets])
    assert np.abs(audio).max() > 0.05  # the agent's speech reached the packets
    assert [p.seq for p in packets] == list(range(len(packets)))


async def test_prefetched_exemplars_are_tokenized_once_at_start() -> None:
    gen = FakeGenerator()
    agent = FakeVoiceAgent([
        AgentAudio(tone(0.5)),
        ToolCall("c1", "send_action", {"action": "sad"}),
        AwaitToolResult("c1"),
    ])
    async with session(agent, generator=gen, prefetch_exemplars=True) as s:
        packets = [p async for p in s]
    assert sorted(gen.exemplars_encoded) == sorted(s.tools.actions.names())
    assert events(packets, "action_started")[0][1]["action"] == "sad"


async def test_deprecated_start_still_runs_the_session_and_warns() -> None:
    agent = FakeVoiceAgent([AgentAudio(tone(0.5), 24_000, response_id="r1"), TurnEnded("r1")])
    s = session(agent)
    with pytest.warns(DeprecationWarning, match="async with AvatarSession"):
        await s.start()
    packets = [p async for p in s]
    await s.close()
    assert [p.seq for p in packets] == list(range(len(packets))) and len(packets) >= 2
    assert agent.closed


async def test_user_speech_makes_the_avatar_listen_until_the_user_stops() -> None:
    gen = FakeGenerator(listens=True)
    agent = FakeVoiceAgent([
        UserSpeech(True),
        Pause(0.3),
        UserSpeech(False),
        AgentAudio(tone(0.5), response_id="r1"),
        TurnEnded("r1"),
    ])
    async with session(agent, generator=gen) as s:
        packets = [p async for p in s]
    names = [c.exemplar.name if c and c.exemplar else None for c in gen.sessions[0].controls]
    assert len(names) == len(packets)
    first = names.index("listen")
    last = len(names) - 1 - names[::-1].index("listen")
    assert names[first : last + 1] == ["listen"] * (last + 1 - first)  # one stretch
    speech = [p.seq for p in packets if np.abs(p.audio).max() > 0.05]
    assert speech and last < speech[0]  # it had stopped listening before the reply
    assert gen.exemplars_encoded == ["listen"]
