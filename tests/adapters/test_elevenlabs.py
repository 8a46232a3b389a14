"""ElevenLabsAgent end to end against the fake ElevenLabs server over real sockets."""

from __future__ import annotations

import base64
import json
import time
from typing import Any

import anyio
import numpy as np
import pytest
from websockets.exceptions import ConnectionClosed

from adapters.elevenlabs import (
    ElevenLabsAgent,
    ElevenLabsConfig,
    ElevenLabsTranslator,
    get_signed_url,
    resolve_config,
    signed_url_is_single_use,
)
from adapters.testing import (
    FakeElevenLabsServer,
    ProtocolViolation,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)
from adapters.testing.elevenlabs import INITIATION_SOURCES
from adapters.transport import ReconnectPolicy
from echoagent.errors import AuthenticationError, ConfigurationError
from echoagent.events import (
    AgentAlignment,
    AgentAudio,
    Disconnected,
    Event,
    Interruption,
    Reconnected,
    SessionStarted,
    ToolCall,
    TurnEnded,
    UserSpeech,
    UserTranscript,
)
from echoagent.tools import (
    HeadlessAvatar,
    ToolContext,
    ToolRegistry,
    builtin_registry,
    dispatch,
    tool,
)

pytestmark = pytest.mark.anyio


def _agent(fake: FakeElevenLabsServer, **kw: Any) -> ElevenLabsAgent:
    return ElevenLabsAgent(ElevenLabsConfig(agent_id=fake.agent_id, base_url=fake.base_url, **kw))


async def _run(agent: ElevenLabsAgent, *, turns: int, on_event: Any = None) -> list[Event]:
    """A tiny session loop: collect events, dispatch tool calls through the real registry."""
    registry = builtin_registry()
    ctx = ToolContext(avatar=HeadlessAvatar(registry.actions))
    events: list[Event] = []
    ended = 0
    async for ev in agent:
        events.append(ev)
        if isinstance(ev, ToolCall):
            res = await dispatch(registry, ev, context=ctx)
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


async def test_greeting_arrives_complete_and_in_order_at_24k() -> None:
    speech = synth_speech(1.2, seed=1)
    async with (
        FakeElevenLabsServer(
            Script(greeting=Turn(speech, "Hi!")), agent_output_format="pcm_24000"
        ) as fake,
        _agent(fake) as agent,
    ):
        events = await _run(agent, turns=1)
    assert (
        isinstance(events[0], SessionStarted)
        and events[0].agent_output_format.sample_rate == 24_000
    )
    got = _audio(events)
    assert got.dtype == np.float32 and got.size == speech.size
    np.testing.assert_allclose(got, speech, atol=1.0 / 32768)  # int16 quantisation only


@pytest.mark.parametrize("fmt", ["pcm_16000", "pcm_44100", "ulaw_8000"])
async def test_greeting_resampled_from_provider_format(fmt: str) -> None:
    speech = synth_speech(0.8, seed=2)
    async with (
        FakeElevenLabsServer(Script(greeting=Turn(speech)), agent_output_format=fmt) as fake,
        _agent(fake) as agent,
    ):
        got = _audio(await _run(agent, turns=1))
    assert abs(got.size - speech.size) <= 2
    n = min(got.size, speech.size)
    corr = float(np.corrcoef(got[:n], speech[:n])[0, 1])
    assert corr > 0.97, corr


async def test_tool_call_dispatched_once_through_registry() -> None:
    call = ScriptedToolCall(
        "send_action",
        {"action": "raise_up_left_hand"},
        at_ms=200,
        expect_ok=True,
        expect_result=lambda r: json.loads(r)["status"] == "started",
    )
    bad = ScriptedToolCall("send_action", {"action": "fly_to_moon"}, at_ms=400, expect_ok=False)
    script = Script(greeting=Turn(synth_speech(0.8), "Watch", tool_calls=[call, bad]))
    async with FakeElevenLabsServer(script) as fake, _agent(fake) as agent:
        events = await _run(agent, turns=1)
    assert [e.name for e in events if isinstance(e, ToolCall)] == ["send_action", "send_action"]
    assert len(fake.received_of("client_tool_result")) == 2  # exactly once each
    assert all(isinstance(m["result"], str) for m in fake.received_of("client_tool_result"))
    # the agent_tool_request notification was surfaced raw, never executed
    assert any(e.type == "raw" and e.provider_type == "agent_tool_request" for e in events)


async def test_interruption_drops_exactly_the_stale_audio() -> None:
    script = Script(
        greeting=Turn(synth_speech(2.0), "A long greeting", interrupt_at_ms=600),
        turns=[Turn(synth_speech(0.4, seed=3), "Sure.")],
    )
    async with (
        FakeElevenLabsServer(script, agent_output_format="pcm_24000") as fake,
        _agent(fake) as agent,
    ):
        events = await _run(agent, turns=1)
    (intr,) = [e for e in events if isinstance(e, Interruption)]
    first_turn = [s for s in fake.sent_audio if s.event_id == intr.last_event_id]
    fresh = [s for s in first_turn if not s.stale]
    assert any(s.stale for s in first_turn)
    idx = events.index(intr)
    before, after = _audio(events[:idx]), _audio(events[idx:])
    np.testing.assert_allclose(before, np.concatenate([s.pcm for s in fresh]), atol=1 / 32768)
    second = [s for s in fake.sent_audio if s.event_id != intr.last_event_id]
    np.testing.assert_allclose(after, np.concatenate([s.pcm for s in second]), atol=1 / 32768)
    assert agent.translator.dropped_audio_events == 1
    assert [e.text for e in events if e.type == "agent_transcript" and e.corrected]


async def test_reconnect_after_server_drops_mid_turn() -> None:
    speech = synth_speech(1.0)
    script = Script(greeting=Turn(speech, "Hello", drop_connection_at_ms=300))
    policy = ReconnectPolicy(max_attempts=3, initial_delay=0.01, max_delay=0.05, min_delay=0.0)
    async with (
        FakeElevenLabsServer(script, agent_output_format="pcm_24000") as fake,
        _agent(fake, reconnect=policy) as agent,
    ):
        events = await _run(agent, turns=1)
    kinds = [e.type for e in events]
    assert kinds.count("session_started") == 2
    d = kinds.index("disconnected")
    assert isinstance(events[d], Disconnected) and events[d].will_reconnect
    assert isinstance(events[d + 1], Reconnected)
    assert fake.connections == 2 and len(fake.initiations) == 2
    # the whole greeting arrives on the second connection
    assert _audio(events[d:]).size == speech.size


async def test_private_agent_via_signed_url_and_bad_key() -> None:
    async with FakeElevenLabsServer(
        Script(greeting=Turn(synth_speech(0.2))), require_signed_url=True
    ) as fake:  # noqa: SIM117 - the fake must outlive the agent
        async with _agent(fake, requires_auth=True, api_key=fake.api_key) as agent:
            await _run(agent, turns=1)
        with pytest.raises(AuthenticationError):
            await get_signed_url(fake.agent_id, api_key="wrong", base_url=fake.base_url)
        assert fake.http_requests[0].headers["xi-api-key"] == fake.api_key


async def test_user_message_brain_and_contextual_update() -> None:
    heard: list[str] = []

    def brain(text: str) -> Turn:
        heard.append(text)
        return Turn(synth_speech(0.2), f"You said {text}")

    async with (
        FakeElevenLabsServer(Script(greeting=Turn(synth_speech(0.2)), brain=brain)) as fake,
        _agent(fake, dynamic_variables={"user_name": "Ana"}) as agent,
    ):

        async def on(ev: Event) -> None:
            if isinstance(ev, TurnEnded) and not heard:
                await agent.send_contextual_update("The user is smiling", context_id="mood")
                await agent.send_text("play some music")
                await agent.send_user_audio(np.zeros(2400, np.float32))

        events = await _run(agent, turns=2, on_event=on)
    assert heard == ["play some music"]
    assert [e.text for e in events if e.type == "agent_transcript"] == ["You said play some music"]
    assert fake.contextual_updates[0]["context_id"] == "mood"
    assert fake.initiations[0]["dynamic_variables"] == {"user_name": "Ana"}
    # 100 ms resampled to the 16 kHz input format, less the streaming resampler's look-ahead
    assert 1500 * 2 <= fake.user_audio_bytes <= 1600 * 2


async def test_fake_fails_loudly_on_object_tool_result() -> None:
    fake = FakeElevenLabsServer(
        Script(greeting=Turn(synth_speech(0.3), tool_calls=[ScriptedToolCall("x", at_ms=0)]))
    )
    with pytest.raises(ProtocolViolation, match="must be a string"):
        async with fake, _agent(fake) as agent:
            async for ev in agent:
                if isinstance(ev, ToolCall):  # bypass the adapter: send an object
                    await agent.transport.send(
                        json.dumps(
                            {
                                "type": "client_tool_result",
                                "tool_call_id": ev.call_id,
                                "result": {"ok": True},
                                "is_error": False,
                            }
                        )
                    )
                if isinstance(ev, Disconnected):
                    break
    assert fake.violations


def test_missing_configuration_names_the_variable(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("ELEVENLABS_AGENT_ID", raising=False)
    monkeypatch.delenv("ELEVENLABS_API_KEY", raising=False)
    with pytest.raises(ConfigurationError, match="ELEVENLABS_AGENT_ID"):
        ElevenLabsAgent()
    monkeypatch.setenv("ELEVENLABS_AGENT_ID", "agent_env")
    with pytest.raises(ConfigurationError, match="ELEVENLABS_API_KEY"):
        ElevenLabsAgent(ElevenLabsConfig(requires_auth=True))
    monkeypatch.setenv("ELEVENLABS_BASE_URL", "http://127.0.0.1:9")
    res = resolve_config(ElevenLabsConfig())
    assert res.agent_id == "agent_env" and res.base_url == "http://127.0.0.1:9"


async def test_pings_are_answered_with_their_event_id() -> None:
    async with FakeElevenLabsServer(Script(), ping_interval_s=0.01) as fake, _agent(fake) as agent:

        async def consume() -> None:
            async for _ in agent:
                pass

        async with anyio.create_task_group() as tg:
            tg.start_soon(consume)
            await fake.wait_until(lambda: len(fake.pongs) >= 3)
            tg.cancel_scope.cancel()
    assert fake.pongs[:3] == fake.pings_sent[:3]
    assert all(m["event_id"] in fake.pings_sent for m in fake.received_of("pong"))


async def test_injected_user_speech_interrupts_mid_turn() -> None:
    script = Script(
        greeting=Turn(synth_speech(2.0), "A long greeting"), turns=[Turn(synth_speech(0.2), "Yes?")]
    )
    async with (
        FakeElevenLabsServer(script, agent_output_format="pcm_24000", speed=4.0) as fake,
        _agent(fake) as agent,
    ):
        injected = False

        async def on(ev: Event) -> None:
            nonlocal injected
            if isinstance(ev, AgentAudio) and not injected:
                injected = True
                await fake.inject_user_speech("hold on")

        events = await _run(agent, turns=1, on_event=on)
    kinds = [e.type for e in events]
    assert "interruption" in kinds
    assert [e.text for e in events if e.type == "user_transcript"] == ["hold on"]
    assert [e.text for e in events if e.type == "agent_transcript"][-1] == "Yes?"
    assert fake.interruptions_sent and agent.translator.dropped_audio_events == 1


async def test_signed_url_passed_in_by_the_app() -> None:
    async with FakeElevenLabsServer(
        Script(greeting=Turn(synth_speech(0.2))), require_signed_url=True
    ) as fake:
        url = await get_signed_url(fake.agent_id, api_key=fake.api_key, base_url=fake.base_url)
        agent = ElevenLabsAgent(ElevenLabsConfig(signed_url=url, base_url=fake.base_url))
        async with agent:
            events = await _run(agent, turns=1)
    assert events[0].type == "session_started"
    assert fake.connections == 1 and not fake.violations
    assert agent.resolved.agent_id == fake.agent_id  # read from the URL, for a reconnect


async def test_ulaw_input_format_is_encoded_for_the_server() -> None:
    async with (
        FakeElevenLabsServer(Script(), user_input_format="ulaw_8000") as fake,
        _agent(fake) as agent,
    ):
        async for ev in agent:
            if isinstance(ev, SessionStarted):
                assert ev.user_input_format.encoding == "ulaw"
                await agent.send_user_audio(np.zeros(2400, np.float32))
                break
        await fake.wait_until(lambda: fake.user_audio_bytes > 0)
    (chunk,) = [m for m in fake.received if "user_audio_chunk" in m]
    import base64

    raw = base64.b64decode(chunk["user_audio_chunk"])
    assert 750 <= len(raw) <= 800 and set(raw) == {0xFF}  # mu-law silence at 8 kHz


async def test_private_agent_reconnect_fetches_a_new_signed_url() -> None:
    policy = ReconnectPolicy(max_attempts=3, initial_delay=0.01, max_delay=0.05, min_delay=0.0)
    script = Script(greeting=Turn(synth_speech(0.6), drop_connection_at_ms=200))
    async with (
        FakeElevenLabsServer(script, require_signed_url=True) as fake,
        _agent(fake, requires_auth=True, api_key=fake.api_key, reconnect=policy) as agent,
    ):
        events = await _run(agent, turns=1)
    assert [e.type for e in events].count("reconnected") == 1
    assert len(fake.http_requests) == 2  # signatures are single use
    assert not fake.violations


# --- against the real service's rules (issue 12) ---------------------------------------


async def test_initiation_sends_no_source_outside_the_servers_enum() -> None:
    async with (
        FakeElevenLabsServer(Script(greeting=Turn(synth_speech(0.2)))) as fake,
        _agent(fake) as agent,
    ):
        events = await _run(agent, turns=1)
    assert events[0].type == "session_started"
    info = fake.initiations[0].get("source_info")
    assert info is None or info.get("source") in INITIATION_SOURCES
    request = fake.ws_requests[0]
    assert "source=" not in request and "version=" not in request
    # Our own convention (the service accepts nulls for its optional fields): omit what we
    # do not override.
    assert "null" not in json.dumps(fake.initiations[0])


async def test_the_fake_takes_nulls_and_its_own_source_and_refuses_a_foreign_one() -> None:
    """The real server's initiation fields are optional (null is allowed) and
    ``source_info.source`` is a closed enum: the fake flags only what the server rejects."""
    from websockets.asyncio.client import connect

    async with FakeElevenLabsServer(Script()) as fake:
        url = f"ws://127.0.0.1:{fake.port}/v1/convai/conversation?agent_id={fake.agent_id}"
        async with connect(url) as ws:
            initiation = {
                "type": "conversation_initiation_client_data",
                "conversation_config_override": None,
                "dynamic_variables": {"user_name": "Ana"},
                "user_id": None,
                "source_info": {"source": "js_sdk", "version": None},
            }
            await ws.send(json.dumps(initiation))
            first = json.loads(await ws.recv())
        assert first["type"] == "conversation_initiation_metadata"
        assert not fake.violations
    fake = FakeElevenLabsServer(Script())
    with pytest.raises(ProtocolViolation, match="not a ConversationInitiationSource"):
        async with fake:
            url = f"ws://127.0.0.1:{fake.port}/v1/convai/conversation?agent_id={fake.agent_id}"
            async with connect(url) as ws:
                await ws.send(json.dumps({**initiation, "source_info": {"source": "echoagent"}}))
                with pytest.raises(ConnectionClosed) as closed:
                    await ws.recv()
    assert closed.value.rcvd is not None and closed.value.rcvd.code == 1008
    assert fake.violations == ["source_info.source 'echoagent' is not a ConversationInitiationSource"]


async def test_mic_audio_before_the_metadata_is_held_and_sent_in_the_negotiated_format() -> None:
    async with FakeElevenLabsServer(Script(), user_input_format="ulaw_8000") as fake:
        agent = _agent(fake)
        await agent.connect()
        # The app streams the mic at once; the metadata has not been read yet.
        await agent.send_user_audio(np.zeros(12_000, np.float32), sample_rate=24_000)
        async for ev in agent:
            if isinstance(ev, SessionStarted):
                break
        await fake.wait_until(lambda: fake.user_audio_bytes >= 3_900)
        await anyio.sleep(0.05)
        await agent.close()
    # 0.5 s of mu-law at 8 kHz is 4000 bytes (less the resampler's look-ahead), all 0xFF
    # silence; sent as 16 kHz PCM it would have been 16000 bytes of zeros.
    raw = b"".join(fake.user_audio_chunks)
    assert 3_900 <= len(raw) <= 4_000 and set(raw) == {0xFF}
    assert agent.translator.held_audio_dropped_s == 0.0


def test_held_mic_audio_is_bounded_and_counted() -> None:
    tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a", max_held_audio_s=1.0))
    tr.start()
    for _ in range(3):
        assert tr.user_audio(np.full(24_000, 0.25, np.float32)) == []
    assert tr.held_audio_dropped_s == pytest.approx(2.0)
    meta = {
        "type": "conversation_initiation_metadata",
        "conversation_initiation_metadata_event": {
            "conversation_id": "c",
            "agent_output_audio_format": "pcm_16000",
            "user_input_audio_format": "pcm_16000",
        },
    }
    tr.receive(json.dumps(meta))
    sent = [base64.b64decode(json.loads(f)["user_audio_chunk"]) for f in tr.data_to_send()]
    assert 15_800 * 2 <= sum(map(len, sent)) <= 16_000 * 2  # the newest 1 s at 16 kHz


@pytest.mark.parametrize(
    ("error_type", "retried"),
    [("llm_error", True), ("speech_error", True), ("safety_violation", False)],
)
async def test_close_1002_is_retried_unless_the_error_says_give_up(
    error_type: str, retried: bool
) -> None:
    policy = ReconnectPolicy(max_attempts=2, initial_delay=0.01, max_delay=0.02, min_delay=0.0)
    async with (
        FakeElevenLabsServer(Script(greeting=Turn(synth_speech(0.2)))) as fake,
        _agent(fake, reconnect=policy) as agent,
    ):
        events: list[Event] = []
        async for ev in agent:
            events.append(ev)
            if isinstance(ev, TurnEnded) and fake.connections == 1:
                await fake.close_with_error(error_type)
            if isinstance(ev, Disconnected) and not ev.will_reconnect:
                break
            if isinstance(ev, TurnEnded) and fake.connections == 2:
                break
    (error,) = [e for e in events if e.type == "agent_error"]
    assert error.code == error_type and error.fatal is not retried
    first = next(e for e in events if isinstance(e, Disconnected))
    assert first.will_reconnect is retried
    assert fake.connections == (2 if retried else 1)


async def test_a_reusable_signed_url_is_reused_on_reconnect_without_an_api_key() -> None:
    policy = ReconnectPolicy(max_attempts=3, initial_delay=0.01, max_delay=0.05, min_delay=0.0)
    script = Script(greeting=Turn(synth_speech(0.6), drop_connection_at_ms=200))
    async with FakeElevenLabsServer(script, require_signed_url=True) as fake:
        url = await get_signed_url(fake.agent_id, api_key=fake.api_key, base_url=fake.base_url)
        cfg = ElevenLabsConfig(signed_url=url, base_url=fake.base_url, reconnect=policy)
        async with ElevenLabsAgent(cfg) as agent:
            events = await _run(agent, turns=1)
    assert [e.type for e in events].count("reconnected") == 1
    assert fake.connections == 2 and len(fake.http_requests) == 1  # no public-URL fallback


async def test_a_single_use_signed_url_without_an_api_key_gives_up_clearly() -> None:
    policy = ReconnectPolicy(max_attempts=3, initial_delay=0.01, max_delay=0.05, min_delay=0.0)
    script = Script(greeting=Turn(synth_speech(0.6), drop_connection_at_ms=200))
    async with FakeElevenLabsServer(script, require_signed_url=True) as fake:
        url = await get_signed_url(
            fake.agent_id,
            api_key=fake.api_key,
            base_url=fake.base_url,
            include_conversation_id=True,
        )
        assert signed_url_is_single_use(url)
        cfg = ElevenLabsConfig(signed_url=url, base_url=fake.base_url, reconnect=policy)
        async with ElevenLabsAgent(cfg) as agent:
            events = await _run(agent, turns=1)
    (error,) = [e for e in events if e.type == "agent_error"]
    assert error.code == "reconnect_failed" and "single-use" in error.message
    assert fake.connections == 1 and not fake.violations  # never tried the public URL


async def test_pings_are_answered_within_1_s_while_a_tool_handler_takes_8_s() -> None:
    @tool
    def slow_lookup() -> str:
        """Takes 8 seconds."""
        time.sleep(8.0)
        return "found it"

    registry = ToolRegistry()
    registry.add(slow_lookup)
    call = ScriptedToolCall("slow_lookup", at_ms=0, expect_ok=True, expect_result="found it")
    script = Script(greeting=Turn(synth_speech(0.2), tool_calls=[call]))
    async with (
        FakeElevenLabsServer(script, ping_interval_s=0.25, tool_result_timeout=15.0) as fake,
        _agent(fake) as agent,
    ):
        async for ev in agent:
            if isinstance(ev, ToolCall):  # the consumer is busy for 8 s
                res = await dispatch(registry, ev, timeout=20.0)
                await agent.send_tool_result(ev.call_id, res.ok, res.content)
            if isinstance(ev, TurnEnded):
                break
        assert len(fake.pings_sent) >= 30
        assert fake.unanswered_pings(older_than=1.0) == []
    assert max(fake.pong_delays.values()) < 1.0, sorted(fake.pong_delays.values())[-3:]


async def test_alignment_arrives_as_a_typed_event_after_its_audio() -> None:
    async with (
        FakeElevenLabsServer(
            Script(greeting=Turn(synth_speech(0.3), "Hey")), send_alignment=True
        ) as fake,
        _agent(fake) as agent,
    ):
        events = await _run(agent, turns=1)
    (timing,) = [e for e in events if isinstance(e, AgentAlignment)]
    assert timing.chars == ("H", "e", "y") and len(timing.start_ms) == 3
    assert timing.event_id == 1 and timing.start_ms[0] == 0.0
    assert isinstance(events[events.index(timing) - 1], AgentAudio)


def test_vad_scores_become_user_speech_with_hysteresis() -> None:
    tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    tr.start()

    def vad(score: object) -> list[Event]:
        return tr.receive(json.dumps({"type": "vad_score", "vad_score_event": {"vad_score": score}}))

    assert vad(0.2) == [] and vad(0.55) == []
    assert vad(0.95) == [UserSpeech(True)]
    assert vad(0.9) == [] and vad(0.4) == []  # between the thresholds: still talking
    assert vad(0.1) == [UserSpeech(False)]
    assert vad(0.1) == []
    assert vad(0.7) == [UserSpeech(True)]
    done = tr.receive(json.dumps({"type": "user_transcript",
                                  "user_transcription_event": {"user_transcript": "hi there"}}))
    assert done == [UserSpeech(False), UserTranscript("hi there", final=True)]
    (err,) = vad("loud")  # malformed: the session hears of it and goes on
    assert err.type == "agent_error" and "vad_score" in err.message
    assert vad(0.8) == [UserSpeech(True)]
