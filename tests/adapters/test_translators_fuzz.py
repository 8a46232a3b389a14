"""Random and malformed frames never make a translator raise: each one gives events (an
AgentError for garbage) or is skipped with a log line."""

from __future__ import annotations

import base64
import json
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from adapters.elevenlabs import ElevenLabsConfig, ElevenLabsTranslator
from adapters.openai_realtime import OpenAIRealtimeConfig, OpenAIRealtimeTranslator
from echoagent.events import AgentError

EL_TYPES = [
    "audio",
    "ping",
    "conversation_initiation_metadata",
    "interruption",
    "client_tool_call",
    "agent_response",
    "agent_response_correction",
    "user_transcript",
    "tentative_user_transcript",
    "agent_chat_response_part",
    "error",
    "agent_tool_request",
    "agent_response_complete",
    "vad_score",
    "nonsense",
]
OA_TYPES = [
    "session.created",
    "session.updated",
    "response.created",
    "response.done",
    "response.output_audio.delta",
    "response.audio.delta",
    "response.output_audio.done",
    "response.output_audio_transcript.delta",
    "response.output_audio_transcript.done",
    "response.output_item.added",
    "response.output_item.done",
    "response.function_call_arguments.delta",
    "response.function_call_arguments.done",
    "input_audio_buffer.speech_started",
    "conversation.item.input_audio_transcription.completed",
    "conversation.item.input_audio_transcription.failed",
    "error",
    "nonsense",
]
KEYS = [
    "audio_event",
    "ping_event",
    "conversation_initiation_metadata_event",
    "interruption_event",
    "client_tool_call",
    "agent_response_event",
    "error_event",
    "audio_base_64",
    "event_id",
    "delta",
    "item",
    "response",
    "session",
    "response_id",
    "item_id",
    "call_id",
    "name",
    "arguments",
    "status",
    "type",
    "id",
    "audio",
    "error",
    "code",
    "tool_call_id",
    "tool_name",
    "parameters",
    "user_transcript",
    "agent_output_audio_format",
    "transcript",
]

scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**12), 10**12),
    st.floats(allow_nan=True),
    st.text(max_size=30),
    st.sampled_from(
        ["pcm_16000", "ulaw_8000", "pcm_7", "completed", "function_call", "AAAA", "!!"]
    ),
)
values = st.recursive(
    scalars,
    lambda kids: st.one_of(
        st.lists(kids, max_size=4), st.dictionaries(st.sampled_from(KEYS), kids, max_size=5)
    ),
    max_leaves=20,
)


def _frames(types: list[str]) -> st.SearchStrategy[str | bytes]:
    structured = st.builds(
        lambda t, body: json.dumps({"type": t, **body}, allow_nan=True),
        st.sampled_from(types),
        st.dictionaries(st.sampled_from(KEYS), values, max_size=6),
    )
    garbage = st.one_of(st.text(max_size=50), st.binary(max_size=50), st.builds(json.dumps, values))
    return st.one_of(structured, garbage)


def _check(events: list[Any]) -> None:
    for ev in events:
        assert hasattr(ev, "type")
        if isinstance(ev, AgentError):
            assert isinstance(ev.message, str)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_frames(EL_TYPES), max_size=12))
def test_elevenlabs_never_raises(frames: list[str | bytes]) -> None:
    tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    tr.start()
    for frame in frames:
        _check(tr.receive(frame))
        for out in tr.data_to_send():
            json.loads(out)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(_frames(OA_TYPES), max_size=12))
def test_openai_never_raises(frames: list[str | bytes]) -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    tr.start()
    for frame in frames:
        _check(tr.receive(frame))
        for out in tr.data_to_send():
            json.loads(out)


def test_bad_json_and_bad_base64_are_agent_errors() -> None:
    el = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    oa = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    for tr in (el, oa):
        (err,) = tr.receive("{not json")
        assert isinstance(err, AgentError) and err.code == "invalid_json"
        (err,) = tr.receive("[1, 2]")
        assert isinstance(err, AgentError) and err.code == "malformed_message"
    (err,) = el.receive(
        json.dumps(
            {"type": "audio", "audio_event": {"audio_base_64": "@@not base64@@", "event_id": 1}}
        )
    )
    assert isinstance(err, AgentError) and err.code == "malformed_message"
    (err,) = oa.receive(json.dumps({"type": "response.output_audio.delta", "delta": 42}))
    assert isinstance(err, AgentError)
    # odd byte count of 16-bit audio is carried over, not an error
    odd = base64.b64encode(b"\x01\x02\x03").decode()
    assert [
        e.type
        for e in oa.receive(
            json.dumps({"type": "response.output_audio.delta", "item_id": "i", "delta": odd})
        )
    ] == ["agent_audio"]


def test_huge_base64_audio_is_decoded_not_crashing() -> None:
    el = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    el.start()
    el.receive(
        json.dumps(
            {
                "type": "conversation_initiation_metadata",
                "conversation_initiation_metadata_event": {
                    "conversation_id": "c",
                    "agent_output_audio_format": "pcm_24000",
                    "user_input_audio_format": "pcm_16000",
                },
            }
        )
    )
    big = base64.b64encode(bytes(4 * 1024 * 1024)).decode()
    (ev,) = el.receive(
        json.dumps({"type": "audio", "audio_event": {"audio_base_64": big, "event_id": 5}})
    )
    assert ev.type == "agent_audio" and ev.pcm.size == 2 * 1024 * 1024


def test_a_session_with_an_unusable_audio_rate_is_an_error_not_a_broken_stream() -> None:
    """Found by benchmarks/bench_fuzz.py: a ``session.updated`` with rate true / 0 / 10**30
    was taken, and every later audio delta then died inside the resampler."""
    oa = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    oa.start()
    delta = json.dumps({"type": "response.output_audio.delta", "item_id": "i", "response_id": "r",
                        "delta": base64.b64encode(bytes(960)).decode()})
    for rate in (True, 0, 1, 10**30, "24000", 7):
        (err,) = oa.receive(json.dumps({"type": "session.updated", "session": {
            "audio": {"output": {"format": {"type": "audio/pcm", "rate": rate}}}}}))
        assert isinstance(err, AgentError) and err.code == "audio_format", rate
        assert [e.type for e in oa.receive(delta)] == ["agent_audio"]  # still 24 kHz
