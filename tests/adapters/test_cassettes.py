"""Replay recorded wire conversations (built from the documented message shapes) through
the sans-I/O translators, checking the typed events and the frames they send back."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from adapters.elevenlabs import ElevenLabsConfig, ElevenLabsTranslator
from adapters.openai_realtime import OpenAIRealtimeConfig, OpenAIRealtimeTranslator
from echoagent.events import AgentAudio

CASSETTES = Path(__file__).parent / "cassettes"


def _subset(expected: Any, actual: Any) -> bool:
    if isinstance(expected, dict):
        return isinstance(actual, dict) and all(
            k in actual and _subset(v, actual[k]) for k, v in expected.items()
        )
    return bool(expected == actual)


def _replay(translator: Any, name: str) -> list[Any]:
    all_events = []
    for lineno, line in enumerate((CASSETTES / name).read_text().splitlines(), 1):
        step = json.loads(line)
        if "recv" in step:
            events = translator.receive(json.dumps(step["recv"]))
            all_events.extend(events)
            assert [e.type for e in events] == step["events"], f"line {lineno}: {events}"
            if "samples" in step:
                assert (
                    sum(e.pcm.size for e in events if isinstance(e, AgentAudio)) == step["samples"]
                )
            sent = [json.loads(f) for f in translator.data_to_send()]
        else:
            cmd, args = step["cmd"], step.get("args", {})
            frames = translator.start() if cmd == "start" else getattr(translator, cmd)(**args)
            sent = [json.loads(f) for f in frames]
            step["replies"] = step["sends"]
        expected = step.get("replies", [])
        assert len(sent) == len(expected), f"line {lineno}: sent {sent}"
        for exp, got in zip(expected, sent, strict=True):
            assert _subset(exp, got), f"line {lineno}: expected {exp}, sent {got}"
    return all_events


def test_elevenlabs_cassette() -> None:
    tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    events = _replay(tr, "elevenlabs_conversation.jsonl")
    assert tr.conversation_id == "conv_123"
    assert tr.user_input_format.sample_rate == 16_000
    transcripts = [e for e in events if e.type == "agent_transcript"]
    assert transcripts[0].text == "Hello! How can I help?"  # stripped like the SDKs do
    assert transcripts[1].corrected and transcripts[1].text == "Hello!"
    assert tr.dropped_audio_events == 1  # the stale chunk with the interrupted event id
    (timing,) = [e for e in events if e.type == "agent_alignment"]
    assert timing.chars == ("H", "i") and timing.start_ms == (0.0, 90.0)
    assert timing.duration_ms == (90.0, 120.0)
    (call,) = [e for e in events if e.type == "tool_call"]
    assert call.arguments == {"action": "raise_up_left_hand"}
    err = events[-1]
    assert err.type == "agent_error" and err.code == "override_error" and err.fatal


def test_openai_cassette() -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig(), model="gpt-realtime")
    events = _replay(tr, "openai_realtime_conversation.jsonl")
    (call,) = [e for e in events if e.type == "tool_call"]
    assert call.call_id == "call_abc" and call.arguments == {"action": "thinking"}
    (intr,) = [e for e in events if e.type == "interruption"]
    assert intr.response_id == "resp_2"
    assert tr.dropped_audio_events == 1
    audio = [e for e in events if isinstance(e, AgentAudio)]
    assert {e.item_id for e in audio} == {"item_a1", "item_a2"}
    assert abs(float(audio[0].pcm[0]) - 1000 / 32768) < 1e-6


@pytest.mark.parametrize("tool_calls", [1, 2])
def test_openai_one_response_create_after_all_outputs(tool_calls: int) -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    tr.start()
    tr.receive(json.dumps({"type": "response.created", "response": {"id": "r1"}}))
    for i in range(tool_calls):
        item = {
            "id": f"fc{i}",
            "type": "function_call",
            "status": "completed",
            "name": "t",
            "call_id": f"c{i}",
            "arguments": "{}",
        }
        tr.receive(
            json.dumps({"type": "response.output_item.done", "response_id": "r1", "item": item})
        )
    tr.receive(
        json.dumps({"type": "response.done", "response": {"id": "r1", "status": "completed"}})
    )
    assert tr.data_to_send() == []  # nothing yet: the calls are unanswered
    sent: list[dict[str, Any]] = []
    for i in range(tool_calls):
        sent += [json.loads(f) for f in tr.tool_result(f"c{i}", True, "ok")]
    types = [m["type"] for m in sent]
    assert types.count("response.create") == 1 and types[-1] == "response.create"
    assert types.count("conversation.item.create") == tool_calls


def test_openai_incomplete_function_call_is_not_run() -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    item = {
        "id": "fc",
        "type": "function_call",
        "status": "incomplete",
        "name": "t",
        "call_id": "c",
        "arguments": "{}",
    }
    assert (
        tr.receive(
            json.dumps({"type": "response.output_item.done", "response_id": "r", "item": item})
        )
        == []
    )


def test_openai_arguments_from_deltas_when_done_is_empty() -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    for part in ('{"act', 'ion": "sad"}'):
        tr.receive(
            json.dumps(
                {"type": "response.function_call_arguments.delta", "call_id": "c", "delta": part}
            )
        )
    item = {
        "id": "fc",
        "type": "function_call",
        "status": "completed",
        "name": "send_action",
        "call_id": "c",
        "arguments": "",
    }
    (call,) = tr.receive(
        json.dumps({"type": "response.output_item.done", "response_id": "r", "item": item})
    )
    assert call.arguments == {"action": "sad"}


def test_openai_unheard_item_is_deleted_and_unknown_items_are_skipped() -> None:
    tr = OpenAIRealtimeTranslator(OpenAIRealtimeConfig())
    assert tr.played(None, 500) == []
    tr.receive(
        json.dumps(
            {
                "type": "response.output_audio.delta",
                "response_id": "r",
                "item_id": "i",
                "delta": "AAAA",
            }
        )
    )
    (frame,) = tr.played("i", 0)  # nothing heard: a 0 ms truncate is refused
    assert json.loads(frame) | {"event_id": None} == {
        "type": "conversation.item.delete",
        "item_id": "i",
        "event_id": None,
    }
    assert tr.played("i", 0) == []  # once
    assert tr.played("other", 100) == []


def test_elevenlabs_tool_result_rules() -> None:
    tr = ElevenLabsTranslator(ElevenLabsConfig(agent_id="a"))
    tr.start()
    tr.receive(
        json.dumps(
            {
                "type": "client_tool_call",
                "client_tool_call": {"tool_name": "x", "tool_call_id": "c1", "parameters": {}},
            }
        )
    )
    (frame,) = tr.tool_result("c1", False, {"error": "boom"})
    msg = json.loads(frame)
    assert isinstance(msg["result"], str) and msg["is_error"] is True
    from echoagent.errors import LocalProtocolError

    with pytest.raises(LocalProtocolError):
        tr.tool_result("c1", True, "again")
    with pytest.raises(LocalProtocolError):
        tr.tool_result("never", True, "x")
