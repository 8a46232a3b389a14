"""The providers' official SDKs against what we ship.

1. Our fakes (`adapters.testing`) driven by the official clients over loopback sockets:
   users test their apps through the provider's SDK, not only through our adapters, so
   the fakes must accept everything these SDKs send and flag only what the real service
   rejects.
2. The exported tool files (docs/tools/) parsed by the SDKs' own request types, with
   every key known to them (their models keep unknown keys in ``model_extra``).

The SDKs are in the ``test`` extra, so nothing here skips. (.ci/run leaves this file out
of its run on the minimum dependency versions: the SDKs need newer ones.)
"""

from __future__ import annotations

import base64
import inspect
import json
import typing
from pathlib import Path
from typing import Any

import anyio
import pydantic
import pytest
from agents import function_tool
from agents.realtime import RealtimeAgent, RealtimeRunner
from elevenlabs.client import ElevenLabs
from elevenlabs.conversational_ai.conversation import (
    AsyncAudioInterface,
    AsyncConversation,
    ClientTools,
)
from elevenlabs.types import ToolRequestModel
from mcp.types import ListToolsResult, Tool
from openai import AsyncOpenAI
from openai.types.chat import ChatCompletionFunctionTool
from openai.types.realtime import RealtimeFunctionTool
from openai.types.realtime import realtime_session_create_request_param as session_param
from openai.types.responses import FunctionTool

from adapters.openai_realtime import DEFAULT_MODEL
from adapters.testing import (
    FakeElevenLabsServer,
    FakeOpenAIRealtimeServer,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)

DOCS_TOOLS = Path(__file__).resolve().parents[2] / "docs" / "tools"


# --- 1. the fakes under the official clients -------------------------------------------


class _RecordingAudio(AsyncAudioInterface):
    """A mic that sends 250 ms of silence at 16 kHz, and a speaker that keeps the audio."""

    def __init__(self) -> None:
        self.played = bytearray()
        self.interrupts = 0

    async def start(self, input_callback: Any) -> None:
        await input_callback(b"\0\0" * 4000)

    async def stop(self) -> None:
        pass

    async def output(self, audio: bytes) -> None:
        self.played += audio

    async def interrupt(self) -> None:
        self.interrupts += 1


@pytest.mark.anyio
async def test_elevenlabs_sdk_conversation_against_the_fake() -> None:
    speech = synth_speech(0.6, seed=11)
    call = ScriptedToolCall(
        "send_action", {"action": "thinking"}, at_ms=100, expect_ok=True, expect_result="ok"
    )
    script = Script(
        greeting=Turn(speech, "Hello from the fake.", tool_calls=[call]),
        brain=lambda text: Turn(synth_speech(0.2, seed=3), f"You typed: {text}"),
    )
    seen_args: list[dict[str, Any]] = []

    def send_action(parameters: dict[str, Any]) -> str:
        seen_args.append(parameters)
        return "ok"

    tools = ClientTools()
    tools.register("send_action", send_action)
    audio = _RecordingAudio()
    responses: list[str] = []
    async with FakeElevenLabsServer(script, ping_interval_s=0.05, send_alignment=True) as fake:
        client = ElevenLabs(api_key="unused-for-public-agents", base_url=fake.base_url)

        async def on_response(text: str) -> None:
            responses.append(text)

        conversation = AsyncConversation(
            client,
            fake.agent_id,
            requires_auth=False,
            audio_interface=audio,
            client_tools=tools,
            callback_agent_response=on_response,
        )
        await conversation.start_session()
        try:
            await fake.wait_until(
                lambda: fake.turns_completed == 1 and len(fake.pongs) >= 2, timeout=10
            )
            await conversation.send_contextual_update("The user waves.")
            await conversation.register_user_activity()
            await conversation.send_user_message("hi")
            await fake.wait_until(lambda: fake.turns_completed == 2, timeout=10)
        finally:
            await conversation.end_session()
            await conversation.wait_for_session_end()
            tools.stop()
    assert not fake.violations, fake.violations
    assert responses == ["Hello from the fake.", "You typed: hi"]
    # The SDK's own source is in the server's enum; its initiation carries empty objects.
    assert fake.initiations[0]["source_info"]["source"] == "python_sdk"
    assert seen_args and seen_args[0]["action"] == "thinking"
    (result,) = fake.tool_results.values()
    assert result["result"] == "ok" and result["is_error"] is False
    assert fake.user_messages == ["hi"]
    assert [m["text"] for m in fake.contextual_updates] == ["The user waves."]
    assert fake.user_audio_bytes == 8000  # the SDK's mic chunk, as sent
    # The agent audio reached the SDK's speaker intact (16 kHz PCM on the wire).
    assert bytes(audio.played) == b"".join(base64.b64decode(m) for m in fake.sent_audio_b64)


@pytest.mark.anyio
async def test_openai_sdk_realtime_client_against_the_fake() -> None:
    speech = synth_speech(0.4, seed=12)
    call = ScriptedToolCall(
        "send_action",
        {"action": "thinking"},
        at_ms=0,
        expect_result="done",
        followup=Turn(synth_speech(0.2), "Finished."),
    )
    script = Script(greeting=Turn(speech, "Hi there.", tool_calls=[call]))
    kinds: list[str] = []
    transcripts: list[str] = []
    audio_bytes = 0
    async with FakeOpenAIRealtimeServer(script) as fake:
        client = AsyncOpenAI(api_key=fake.api_key, base_url=fake.base_url + "/v1")
        async with client.realtime.connect(model=DEFAULT_MODEL) as conn:
            # Server VAD without create_response / interrupt_response: both default to
            # true, and the real service takes it as it is.
            await conn.session.update(
                session={
                    "type": "realtime",
                    "output_modalities": ["audio"],
                    "audio": {"input": {"turn_detection": {"type": "server_vad"}}},
                }
            )
            call_item = ""
            with anyio.fail_after(15):
                async for event in conn:
                    kinds.append(event.type)
                    if event.type == "response.output_audio.delta":
                        audio_bytes += len(base64.b64decode(event.delta))
                    elif event.type == "response.output_audio_transcript.done":
                        transcripts.append(event.transcript)
                    elif (
                        event.type == "response.output_item.done"
                        and event.item.type == "function_call"
                    ):
                        call_item = event.item.id or ""
                        await conn.conversation.item.create(
                            item={
                                "type": "function_call_output",
                                "call_id": event.item.call_id or "",
                                "output": "done",
                            }
                        )
                    elif event.type == "response.done" and kinds.count("response.done") == 1:
                        await conn.response.create()  # (the output went in before)
                    elif event.type == "response.done":
                        await conn.conversation.item.retrieve(item_id=call_item)
                    elif event.type == "conversation.item.retrieved":
                        assert event.item.id == call_item and event.item.type == "function_call"
                        break
    assert not fake.violations, fake.violations
    assert transcripts == ["Hi there.", "Finished."]
    assert audio_bytes == sum(a.pcm.size for a in fake.sent_audio) * 2
    assert kinds.count("conversation.item.added") == 1  # the function output went in


@pytest.mark.anyio
async def test_openai_agents_realtime_runner_against_the_fake() -> None:
    called: list[str] = []

    @function_tool
    def send_action(action: str) -> str:
        """Play an avatar action."""
        called.append(action)
        return "started"

    call = ScriptedToolCall(
        "send_action",
        {"action": "thinking"},
        at_ms=0,
        expect_result="started",
        followup=Turn(synth_speech(0.2), "Done thinking."),
    )
    script = Script(
        greeting=Turn(synth_speech(0.3), "Let me think.", tool_calls=[call]),
        brain=lambda text: Turn(synth_speech(0.2, seed=4), f"Heard {text}"),
    )
    async with FakeOpenAIRealtimeServer(script) as fake:
        agent = RealtimeAgent(name="avatar", instructions="Be brief.", tools=[send_action])
        runner = RealtimeRunner(
            agent,
            config={
                "model_settings": {
                    "input_audio_transcription": {"model": "gpt-4o-mini-transcribe"},
                    "turn_detection": {"type": "semantic_vad"},
                }
            },
        )
        url = f"ws://127.0.0.1:{fake.port}/v1/realtime?model={DEFAULT_MODEL}"
        kinds: list[str] = []
        session = await runner.run(model_config={"api_key": fake.api_key, "url": url})
        async with session:
            with anyio.fail_after(15):
                async for event in session:
                    kinds.append(event.type)
                    if len(fake.responses_done) == 2 and event.type == "audio_end":
                        break
                await session.send_message("a question")
                async for event in session:
                    if len(fake.responses_done) == 3 and event.type == "audio_end":
                        break
                # Interrupting after playback truncates the last item, then re-reads it.
                await session.interrupt()
                await fake.wait_until(
                    lambda: any(
                        m.get("type") == "conversation.item.retrieve" for m in fake.received
                    ),
                    timeout=5,
                )
    assert not fake.violations, fake.violations
    assert called == ["thinking"]
    assert {"tool_start", "tool_end", "audio"} <= set(kinds)
    (output,) = fake.tool_outputs.values()
    assert output["output"] == "started"
    update = fake.session_updates[0]
    assert update["type"] == "realtime"
    assert update["audio"]["input"]["turn_detection"] == {"type": "semantic_vad"}
    assert update["tools"][0]["name"] == "send_action"
    assert update["audio"]["input"]["transcription"] == {"model": "gpt-4o-mini-transcribe"}
    created = [m["item"] for m in fake.received if m.get("type") == "conversation.item.create"]
    assert [i["type"] for i in created] == ["function_call_output", "message"]
    assert created[1]["content"][0]["text"] == "a question"
    assert [m.get("type") for m in fake.received].count("conversation.item.truncate") == 1


def test_default_model_is_current_in_the_openai_sdk() -> None:
    hints = typing.get_type_hints(session_param.RealtimeSessionCreateRequestParam)
    literal = next(a for a in typing.get_args(hints["model"]) if typing.get_args(a))
    assert DEFAULT_MODEL in typing.get_args(literal)
    source = inspect.getsource(session_param)
    deprecated = source[source.index("Deprecated values:") :].split('"""', 1)[0]
    assert f'"{DEFAULT_MODEL}"' not in deprecated


# --- 2. the exported tool files under the SDKs' request types --------------------------


def _unknown_keys(value: Any, where: str = "") -> list[str]:
    """Every key a parsed SDK model kept as an extra (a key its type does not define)."""
    found: list[str] = []
    if isinstance(value, pydantic.BaseModel):
        found += [f"{where}.{k}" for k in value.model_extra or {}]
        for name in type(value).model_fields:
            found += _unknown_keys(getattr(value, name), f"{where}.{name}")
    elif isinstance(value, dict):
        for k, v in value.items():
            found += _unknown_keys(v, f"{where}.{k}")
    elif isinstance(value, list | tuple):
        for i, v in enumerate(value):
            found += _unknown_keys(v, f"{where}[{i}]")
    return found


def _parse_elevenlabs(tool: dict[str, Any]) -> pydantic.BaseModel:
    return ToolRequestModel.model_validate({"tool_config": tool})


_PARSERS: dict[str, typing.Callable[[dict[str, Any]], pydantic.BaseModel]] = {
    "openai-realtime": RealtimeFunctionTool.model_validate,
    "openai-chat": ChatCompletionFunctionTool.model_validate,
    "openai-responses": FunctionTool.model_validate,
    "elevenlabs": _parse_elevenlabs,
}


@pytest.mark.parametrize("fmt", sorted(_PARSERS))
def test_exported_tool_files_parse_as_the_official_sdk_types(fmt: str) -> None:
    tools = json.loads((DOCS_TOOLS / f"{fmt}.json").read_text())
    assert {t["name"] if "name" in t else t["function"]["name"] for t in tools} == {
        "play_music", "send_action", "stop_music",
    }  # fmt: skip
    for tool in tools:
        parsed = _PARSERS[fmt](tool)
        assert _unknown_keys(parsed) == [], (fmt, tool.get("name"))


def test_mcp_export_parses_as_a_tools_list_result() -> None:
    doc = json.loads((DOCS_TOOLS / "mcp.json").read_text())
    result = ListToolsResult.model_validate(doc)
    assert [t.name for t in result.tools] == [t["name"] for t in doc["tools"]]
    assert all(t.input_schema["type"] == "object" for t in result.tools)
    # mcp's models drop unknown keys silently: compare with the names its Tool defines.
    known = {f.alias or name for name, f in Tool.model_fields.items()}
    assert all(set(t) <= known for t in doc["tools"]), known


def test_the_sdk_type_check_catches_a_key_elevenlabs_does_not_define() -> None:
    (tool, *_) = json.loads((DOCS_TOOLS / "elevenlabs.json").read_text())
    name = next(iter(tool["parameters"]["properties"]))
    tool["parameters"]["properties"][name]["minimum"] = 1  # outside its JSON Schema subset
    assert _unknown_keys(_parse_elevenlabs(tool)) == [
        f".tool_config.parameters.properties.{name}.minimum"
    ]
    with pytest.raises(pydantic.ValidationError):
        RealtimeFunctionTool.model_validate({"type": "function", "name": 3})
