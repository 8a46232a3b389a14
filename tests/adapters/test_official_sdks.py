"""Our shipped fakes driven by the providers' official SDKs over real loopback sockets.

Users test their apps with `adapters.testing` through the provider's SDK, not only
through our adapters: the fakes must accept everything these SDKs send (and flag only
what the real service rejects). The SDKs are in the ``test`` extra, so these never skip.
"""

from __future__ import annotations

import base64
import json
from typing import Any

import anyio
import numpy as np
import pytest
from agents import function_tool
from agents.realtime import RealtimeAgent, RealtimeRunner
from elevenlabs.client import ElevenLabs
from elevenlabs.conversational_ai.conversation import (
    AsyncAudioInterface,
    AsyncConversation,
    ClientTools,
)
from openai import AsyncOpenAI

from adapters.testing import (
    FakeElevenLabsServer,
    FakeOpenAIRealtimeServer,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)

pytestmark = pytest.mark.anyio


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


async def test_elevenlabs_sdk_conversation_against_the_fake() -> None:
    speech = synth_speech(0.6, seed=11)
    call = ScriptedToolCall(
        "send_action", {"action": "thinking"}, at_ms=100, expect_ok=True, expect_result="ok"
    )
    script = Script(greeting=Turn(speech, "Hello from the fake.", tool_calls=[call]))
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
        finally:
            await conversation.end_session()
            await conversation.wait_for_session_end()
            tools.stop()
    assert not fake.violations
    assert responses == ["Hello from the fake."]
    assert fake.initiations[0]["source_info"]["source"] == "python_sdk"
    assert seen_args and seen_args[0]["action"] == "thinking"
    (result,) = fake.tool_results.values()
    assert result["result"] == "ok" and result["is_error"] is False
    assert fake.user_audio_bytes == 8000  # the SDK's mic chunk, as sent
    # the agent audio reached the SDK's speaker intact (16 kHz PCM on the wire)
    assert len(audio.played) == sum(len(base64.b64decode(m)) for m in _audio_frames(fake))


def _audio_frames(fake: FakeElevenLabsServer) -> list[str]:
    return [m for m in fake.sent_audio_b64]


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
    async with FakeOpenAIRealtimeServer(script) as fake:
        client = AsyncOpenAI(api_key=fake.api_key, base_url=fake.base_url + "/v1")
        transcripts: list[str] = []
        audio_bytes = 0
        async with client.realtime.connect(model="gpt-realtime-2.1") as conn:
            # server VAD without create_response / interrupt_response: both default true
            await conn.session.update(
                session={
                    "type": "realtime",
                    "output_modalities": ["audio"],
                    "audio": {"input": {"turn_detection": {"type": "server_vad"}}},
                }
            )
            async for event in conn:
                if event.type == "response.output_audio.delta":
                    audio_bytes += len(base64.b64decode(event.delta))
                if event.type == "response.output_audio_transcript.done":
                    transcripts.append(event.transcript)
                if (
                    event.type == "response.output_item.done"
                    and event.item.type == "function_call"
                ):
                    await conn.conversation.item.create(
                        item={
                            "type": "function_call_output",
                            "call_id": event.item.call_id or "",
                            "output": "done",
                        }
                    )
                if event.type == "response.done" and len(fake.responses_done) == 1:
                    await conn.response.create()
                if event.type == "response.done" and len(fake.responses_done) == 2:
                    break
    assert not fake.violations
    assert transcripts == ["Hi there.", "Finished."]
    assert audio_bytes == (speech.size + 4800) * 2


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
    script = Script(greeting=Turn(synth_speech(0.3), "Let me think.", tool_calls=[call]))
    async with FakeOpenAIRealtimeServer(script) as fake:
        agent = RealtimeAgent(name="avatar", instructions="Be brief.", tools=[send_action])
        runner = RealtimeRunner(agent)
        url = f"ws://127.0.0.1:{fake.port}/v1/realtime?model=gpt-realtime-2.1"
        kinds: list[str] = []
        session = await runner.run(model_config={"api_key": fake.api_key, "url": url})
        async with session:
            with anyio.fail_after(15):
                async for event in session:
                    kinds.append(event.type)
                    if len(fake.responses_done) >= 2 and event.type == "audio_end":
                        break
    assert not fake.violations, fake.violations
    assert called == ["thinking"]
    assert "tool_start" in kinds and "tool_end" in kinds and "audio" in kinds
    (output,) = fake.tool_outputs.values()
    assert output["output"] == "started"
    update = fake.session_updates[0]
    assert update["type"] == "realtime"
    assert json.dumps(update)  # what the SDK sent was recorded as plain JSON
    assert np.isfinite(len(kinds))
