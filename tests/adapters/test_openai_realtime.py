"""OpenAIRealtimeAgent end to end against the fake Realtime server over real sockets."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest

from adapters.openai_realtime import (
    DEFAULT_MODEL,
    OpenAIRealtimeAgent,
    OpenAIRealtimeConfig,
    OpenAIRealtimeTranslator,
    build_session,
    create_client_secret,
    tools_from_registry,
)
from adapters.testing import (
    FakeOpenAIRealtimeServer,
    ProtocolViolation,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)
from adapters.transport import ReconnectPolicy
from echoagent.errors import AuthenticationError, ConfigurationError
from echoagent.events import (
    AgentAudio,
    AgentTranscript,
    Disconnected,
    Event,
    Interruption,
    Reconnected,
    ToolCall,
    TurnEnded,
    UserSpeech,
)
from echoagent.tools import HeadlessAvatar, ToolContext, builtin_registry, dispatch

pytestmark = pytest.mark.anyio
REGISTRY = builtin_registry()


def _agent(fake: FakeOpenAIRealtimeServer, **kw: Any) -> OpenAIRealtimeAgent:
    cfg = OpenAIRealtimeConfig(
        api_key=fake.api_key,
        base_url=fake.base_url + "/v1",
        tools=tools_from_registry(REGISTRY),
        **kw,
    )
    return OpenAIRealtimeAgent(cfg)


async def _run(agent: OpenAIRealtimeAgent, *, turns: int, on_event: Any = None) -> list[Event]:
    ctx = ToolContext(avatar=HeadlessAvatar(REGISTRY.actions))
    events: list[Event] = []
    ended = 0
    async for ev in agent:
        events.append(ev)
        if isinstance(ev, ToolCall):
            res = await dispatch(REGISTRY, ev, context=ctx)
            await agent.send_tool_result(ev.call_id, res.ok, res.content)
        if on_event is not None:
            await on_event(ev)
        if isinstance(ev, TurnEnded):
            ended += 1
            if ended == turns:
                break
        if isinstance(ev, Disconnected) and not ev.will_reconnect:
            break
    return events


def _audio(events: list[Event]) -> np.ndarray:
    chunks = [e.pcm for e in events if isinstance(e, AgentAudio)]
    return np.concatenate(chunks) if chunks else np.zeros(0, np.float32)


async def test_session_update_and_greeting() -> None:
    speech = synth_speech(1.0, seed=4)

    def generate() -> Any:  # speech may come from a generator, in odd-sized pieces
        for i in range(0, speech.size, 1777):
            yield speech[i : i + 1777]

    async with (
        FakeOpenAIRealtimeServer(Script(greeting=Turn(generate, "Hello!"))) as fake,
        _agent(fake, instructions="Be an avatar.") as agent,
    ):
        events = await _run(agent, turns=1)
    (session,) = fake.session_updates
    assert session["type"] == "realtime" and session["model"] == DEFAULT_MODEL
    assert session["audio"]["input"]["turn_detection"]["interrupt_response"] is True
    assert {t["name"] for t in session["tools"]} == {"play_music", "stop_music", "send_action"}
    got = _audio(events)
    assert got.size == speech.size
    np.testing.assert_allclose(got, speech, atol=1 / 32768)
    assert [e.text for e in events if e.type == "agent_transcript" and e.final] == ["Hello!"]
    # provider-sized chunks: 50 ms deltas (1200 samples), the last one shorter
    assert {s.pcm.size for s in fake.sent_audio[:-1]} == {1200}


async def test_tool_call_round_trip_once_with_one_response_create() -> None:
    call = ScriptedToolCall(
        "send_action",
        {"action": "thinking"},
        at_ms=300,
        expect_ok=True,
        followup=Turn(synth_speech(0.3, seed=5), "Done thinking."),
    )
    async with (
        FakeOpenAIRealtimeServer(
            Script(greeting=Turn(synth_speech(0.6), "Let me think", tool_calls=[call]))
        ) as fake,
        _agent(fake) as agent,
    ):
        events = await _run(agent, turns=2)
    assert len(fake.tool_outputs) == 1
    assert (
        len(
            [
                m
                for m in fake.received_of("conversation.item.create")
                if m["item"]["type"] == "function_call_output"
            ]
        )
        == 1
    )
    assert fake.response_creates == 1
    # the follow-up response came after the tool output
    assert [e.text for e in events if e.type == "agent_transcript" and e.final][
        -1
    ] == "Done thinking."
    output = next(iter(fake.tool_outputs.values()))["output"]
    assert json.loads(output)["status"] == "started"


async def test_invalid_tool_call_answered_with_error_output() -> None:
    call = ScriptedToolCall("send_action", {"action": "moonwalk"}, at_ms=0, expect_ok=False)
    async with (
        FakeOpenAIRealtimeServer(
            Script(greeting=Turn(synth_speech(0.2), tool_calls=[call]))
        ) as fake,
        _agent(fake) as agent,
    ):
        await _run(agent, turns=2)
    (out,) = fake.tool_outputs.values()
    assert json.loads(out["output"])["ok"] is False


async def test_interruption_drops_stale_audio_and_truncates_to_played() -> None:
    script = Script(
        greeting=Turn(synth_speech(2.0), "A long story", interrupt_at_ms=500),
        turns=[Turn(synth_speech(0.3, seed=6), "OK.")],
    )
    transcription = {"model": "gpt-4o-mini-transcribe"}  # else no user transcripts come
    async with (
        FakeOpenAIRealtimeServer(script) as fake,
        _agent(fake, input_transcription=transcription) as agent,
    ):
        played: dict[str, int] = {}

        async def on(ev: Event) -> None:
            if isinstance(ev, AgentAudio) and ev.item_id:
                played[ev.item_id] = played.get(ev.item_id, 0) + ev.pcm.size
            if isinstance(ev, Interruption):
                # the avatar played 250 ms of the item; claim far more once to test clamping
                item = next(iter(played))
                await agent.report_played(item, 250)
                await agent.report_played(item, 10**6)

        events = await _run(agent, turns=2, on_event=on)
    (intr,) = [e for e in events if isinstance(e, Interruption)]
    idx = events.index(intr)
    fresh = [s for s in fake.sent_audio if s.response_id == intr.response_id and not s.stale]
    assert any(s.stale for s in fake.sent_audio)
    np.testing.assert_allclose(
        _audio(events[:idx]), np.concatenate([s.pcm for s in fresh]), atol=1 / 32768
    )
    assert agent.translator.dropped_audio_events == 1
    (trunc,) = fake.truncates  # the second report was skipped: one truncate per item
    assert trunc["audio_end_ms"] == 250 and trunc["content_index"] == 0
    assert [e.text for e in events if e.type == "user_transcript"] == ["wait, stop"]


async def test_truncate_is_clamped_to_audio_received() -> None:
    script = Script(greeting=Turn(synth_speech(2.0), interrupt_at_ms=400), turns=[Turn()])
    async with FakeOpenAIRealtimeServer(script) as fake, _agent(fake) as agent:

        async def on(ev: Event) -> None:
            if isinstance(ev, Interruption):
                await agent.report_played(None, 60_000)

        await _run(agent, turns=2, on_event=on)
    (trunc,) = fake.truncates
    assert 0 < trunc["audio_end_ms"] <= fake.item_audio_ms[trunc["item_id"]]


async def test_reconnect_after_server_drops_mid_turn() -> None:
    speech = synth_speech(0.8)
    policy = ReconnectPolicy(max_attempts=3, initial_delay=0.01, max_delay=0.05, min_delay=0.0)
    async with (
        FakeOpenAIRealtimeServer(Script(greeting=Turn(speech, drop_connection_at_ms=200))) as fake,
        _agent(fake, reconnect=policy) as agent,
    ):
        events = await _run(agent, turns=1)
    kinds = [e.type for e in events]
    d = kinds.index("disconnected")
    assert isinstance(events[d + 1], Reconnected)
    assert kinds.count("session_started") == 2 and len(fake.session_updates) == 2
    assert _audio(events[d:]).size == speech.size


async def test_ephemeral_client_secret_and_user_text() -> None:
    def brain(text: str) -> Turn:
        return Turn(synth_speech(0.2), f"echo {text}")

    async with FakeOpenAIRealtimeServer(
        Script(greeting=Turn(synth_speech(0.2)), brain=brain)
    ) as fake:  # noqa: SIM117 - the fake must outlive the agent
        async with _agent(fake, use_ephemeral_secret=True) as agent:

            async def on(ev: Event) -> None:
                if isinstance(ev, TurnEnded) and fake.response_creates == 0:
                    await agent.send_text("hello")
                    await agent.send_user_audio(np.zeros(1600, np.float32), sample_rate=16_000)

            events = await _run(agent, turns=2, on_event=on)
        assert fake.client_secrets  # the socket authenticated with the ek_ secret
        with pytest.raises(AuthenticationError):
            await create_client_secret(api_key="bad", base_url=fake.base_url + "/v1")
    assert [e.text for e in events if e.type == "agent_transcript" and e.final][-1] == "echo hello"
    assert fake.user_audio_bytes > 0 and fake.user_audio_bytes % 2 == 0


async def test_fake_rejects_session_update_without_type() -> None:
    fake = FakeOpenAIRealtimeServer(Script())
    with pytest.raises(ProtocolViolation, match="session.type"):
        async with fake, _agent(fake) as agent:
            await agent.transport.send(
                json.dumps({"type": "session.update", "session": {"instructions": "x"}})
            )
            async for ev in agent:
                if ev.type == "agent_error":
                    assert ev.code == "missing_required_parameter"
                    break


def test_session_has_no_nulls_and_env(monkeypatch: pytest.MonkeyPatch) -> None:
    from adapters._common import dumps

    text = dumps({"session": build_session(OpenAIRealtimeConfig())})
    assert "null" not in text
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(ConfigurationError, match="OPENAI_API_KEY"):
        OpenAIRealtimeAgent()
    monkeypatch.setenv("OPENAI_API_KEY", "sk-env")
    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:9/v1")
    monkeypatch.setenv("OPENAI_REALTIME_MODEL", "gpt-realtime-mini")
    agent = OpenAIRealtimeAgent()
    assert agent.resolved.model == "gpt-realtime-mini" and agent.resolved.base_url.endswith("/v1")


async def test_fake_rejects_truncate_beyond_received_audio() -> None:
    fake = FakeOpenAIRealtimeServer(Script(greeting=Turn(synth_speech(0.3))))
    with pytest.raises(ProtocolViolation, match="shorter than"):
        async with fake, _agent(fake) as agent:
            async for ev in agent:
                if isinstance(ev, TurnEnded):
                    item = next(iter(fake.item_audio_ms))
                    await agent.transport.send(
                        json.dumps(
                            {
                                "type": "conversation.item.truncate",
                                "item_id": item,
                                "content_index": 0,
                                "audio_end_ms": 99_999,
                            }
                        )
                    )
                if ev.type == "agent_error":
                    break


def test_without_server_interrupt_the_client_cancels() -> None:
    from adapters.openai_realtime import OpenAIRealtimeTranslator, default_turn_detection

    td = default_turn_detection() | {"interrupt_response": False}
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig(turn_detection=td))
    (update,) = tr.start()
    assert (
        json.loads(update)["session"]["audio"]["input"]["turn_detection"]["interrupt_response"]
        is False
    )
    tr.receive(json.dumps({"type": "response.created", "response": {"id": "r1"}}))
    intr, speech = tr.receive(
        json.dumps({"type": "input_audio_buffer.speech_started", "item_id": "u"}))
    assert intr.type == "interruption" and intr.response_id == "r1"
    assert speech == UserSpeech(True)  # the barge-in first, then the avatar listens
    assert tr.receive(json.dumps({"type": "input_audio_buffer.speech_stopped", "item_id": "u",
                                  "audio_end_ms": 900})) == [UserSpeech(False)]
    (cancel,) = [json.loads(f) for f in tr.data_to_send()]
    assert cancel["type"] == "response.cancel" and cancel["response_id"] == "r1"


def test_send_text_waits_for_the_active_response() -> None:
    from adapters.openai_realtime import OpenAIRealtimeTranslator

    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    tr.start()
    tr.receive(json.dumps({"type": "response.created", "response": {"id": "r1"}}))
    frames = [json.loads(f)["type"] for f in tr.user_text("hi")]
    assert frames == ["conversation.item.create"]  # response.create deferred
    tr.receive(
        json.dumps({"type": "response.done", "response": {"id": "r1", "status": "completed"}})
    )
    assert [json.loads(f)["type"] for f in tr.data_to_send()] == ["response.create"]


# --- against the real service's rules (issue 12) ---------------------------------------


async def test_push_to_talk_with_server_vad_off() -> None:
    script = Script(turns=[Turn(synth_speech(0.3, seed=8), "You pressed talk.")])
    transcription = {"model": "gpt-4o-mini-transcribe"}
    async with (
        FakeOpenAIRealtimeServer(script) as fake,
        _agent(fake, turn_detection=None, input_transcription=transcription) as agent,
    ):
        events: list[Event] = []
        async for ev in agent:
            events.append(ev)
            if ev.type == "session_started":
                await fake.wait_until(lambda: bool(fake.session_updates))
                await agent.send_user_audio(np.zeros(4800, np.float32))
                await agent.clear_user_audio()
                await fake.wait_until(lambda: bool(fake.received_of("input_audio_buffer.clear")))
                await fake.inject_user_speech("hello there")  # no VAD: nothing happens yet
                await agent.send_user_audio(np.zeros(7200, np.float32))
                await agent.commit_user_audio()
            if isinstance(ev, TurnEnded):
                break
    sent = fake.session_updates[0]["audio"]["input"]
    assert sent["turn_detection"] is None and "turn_detection" in sent  # an explicit null
    assert fake.commits == 1 and fake.response_creates == 1
    assert [e.text for e in events if e.type == "user_transcript"] == ["hello there"]
    assert [e.text for e in events if e.type == "agent_transcript" and e.final] == [
        "You pressed talk."
    ]


async def test_update_session_sends_explicit_nulls_to_clear_fields() -> None:
    async with (
        FakeOpenAIRealtimeServer(Script()) as fake,
        _agent(fake, noise_reduction={"type": "near_field"}) as agent,
    ):
        await agent.update_session(turn_detection=None, noise_reduction=None, tracing=None)
        await fake.wait_until(lambda: len(fake.session_updates) == 2)
    update = fake.session_updates[1]
    assert update["audio"]["input"] == {"turn_detection": None, "noise_reduction": None}
    assert update["tracing"] is None
    assert agent.translator.server_interrupts is False


async def test_a_tool_result_during_a_vad_response_defers_the_follow_up() -> None:
    call = ScriptedToolCall(
        "send_action",
        {"action": "thinking"},
        at_ms=0,
        expect_ok=True,
        followup=Turn(synth_speech(0.2, seed=9), "About that result."),
    )
    script = Script(
        greeting=Turn(synth_speech(0.2), "Let me check.", tool_calls=[call]),
        turns=[Turn(synth_speech(4.0, seed=10), "You interrupted me with a question.")],
    )
    ctx = ToolContext(avatar=HeadlessAvatar(REGISTRY.actions))
    async with FakeOpenAIRealtimeServer(script) as fake, _agent(fake) as agent:
        texts: list[str] = []
        held: ToolCall | None = None
        async for ev in agent:
            if isinstance(ev, ToolCall):
                held = ev  # answer later, once server VAD started another response
            if isinstance(ev, TurnEnded) and held is not None and len(fake.responses_done) == 1:
                await fake.inject_user_speech("what are you doing?")
            if isinstance(ev, AgentAudio) and held is not None and len(fake.responses_done) == 1:
                # The VAD response is speaking: now the tool result arrives.
                res = await dispatch(REGISTRY, held, context=ctx)
                await agent.send_tool_result(held.call_id, res.ok, res.content)
                held = None
            if isinstance(ev, AgentTranscript) and ev.final:
                texts.append(ev.text)
            if isinstance(ev, TurnEnded) and len(fake.responses_done) == 3:
                break
    assert texts == [
        "Let me check.",
        "You interrupted me with a question.",
        "About that result.",
    ]
    assert fake.response_creates == 1  # sent once, after the VAD response was done


async def test_barge_in_before_any_audio_was_heard_deletes_the_item() -> None:
    script = Script(
        greeting=Turn(synth_speech(2.0), "A long story", interrupt_at_ms=300),
        turns=[Turn(synth_speech(0.3, seed=6), "OK.")],
    )
    async with FakeOpenAIRealtimeServer(script) as fake, _agent(fake) as agent:
        item: str | None = None

        async def on(ev: Event) -> None:
            nonlocal item
            if isinstance(ev, AgentAudio) and item is None:
                item = ev.item_id
            if isinstance(ev, Interruption):
                await agent.report_played(item, 0)  # the avatar had not started speaking

        await _run(agent, turns=2, on_event=on)
        await fake.wait_until(lambda: bool(fake.deletes))
    assert fake.deletes == [item] and fake.truncates == []


async def test_no_user_transcripts_unless_input_transcription_is_configured() -> None:
    for transcription, expected in ((None, []), ({"model": "gpt-4o-mini-transcribe"}, ["hi"])):
        script = Script(turns=[Turn(synth_speech(0.2), "Hello.")])
        async with (
            FakeOpenAIRealtimeServer(script) as fake,
            _agent(fake, input_transcription=transcription) as agent,
        ):

            async def on(ev: Event, fake: FakeOpenAIRealtimeServer = fake) -> None:
                if ev.type == "session_started":
                    await fake.wait_until(lambda: bool(fake.session_updates))
                    await fake.inject_user_speech("hi")

            events = await _run(agent, turns=1, on_event=on)
        assert [e.text for e in events if e.type == "user_transcript"] == expected


async def test_organization_and_project_headers(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("OPENAI_PROJECT_ID", "proj_env")
    async with FakeOpenAIRealtimeServer(Script()) as fake:
        agent = _agent(fake, organization="org_1", use_ephemeral_secret=True)
        async with agent:
            await fake.wait_until(lambda: bool(fake.session_updates))
    headers = fake.ws_headers[0]
    assert headers["openai-organization"] == "org_1" and headers["openai-project"] == "proj_env"
    rest = fake.http_requests[0].headers
    assert rest["openai-organization"] == "org_1" and rest["openai-project"] == "proj_env"


def test_a_create_refused_in_a_race_is_sent_again_after_the_active_response() -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    tr.start()
    tr.create_in_flight = True  # our response.create went out ...
    refused = {"code": "conversation_already_has_active_response", "message": "busy"}
    assert tr.receive(json.dumps({"type": "error", "error": refused})) == []
    tr.receive(json.dumps({"type": "response.created", "response": {"id": "r_vad"}}))
    assert tr.data_to_send() == []  # ... lost to a VAD response: wait for it
    tr.receive(json.dumps({"type": "response.done", "response": {"id": "r_vad"}}))
    (frame,) = tr.data_to_send()
    assert json.loads(frame)["type"] == "response.create"
