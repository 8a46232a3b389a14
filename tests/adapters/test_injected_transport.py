"""Adapters run over any `Transport`: here an in-memory pipe, no socket at all."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest

from adapters.elevenlabs import ElevenLabsAgent, ElevenLabsConfig
from adapters.transport import Closed, TargetFactory, TransportOptions
from echoagent.events import AgentAudio, AgentTranscript, SessionStarted, ToolCall

pytestmark = pytest.mark.anyio


class MemoryTransport:
    """Plays scripted server frames and keeps what the adapter sends."""

    def __init__(self, target: TargetFactory, options: TransportOptions, frames: list[str]) -> None:
        self.target = target
        self.options = options
        self.keepalive = None
        self.frames = list(frames)
        self.sent: list[str] = []
        self.url: str | None = None
        self._open = False

    @property
    def connected(self) -> bool:
        return self._open

    async def connect(self) -> None:
        self.url = (await self.target()).url
        self._open = True

    async def reconnect(self) -> int:
        raise AssertionError("no reconnect expected")

    async def send(self, frame: str) -> None:
        self.sent.append(frame)

    async def recv(self) -> str | bytes | Closed:
        while self.frames:
            frame = self.frames.pop(0)
            reply = self.keepalive(frame) if self.keepalive is not None else None
            if reply is None:
                return frame
            self.sent.append(reply)
        self._open = False
        return Closed(1000, "done", clean=True, by_us=False)

    async def close(self, code: int = 1000, reason: str = "") -> None:
        self._open = False


def _frames() -> list[str]:
    pcm = (np.sin(np.arange(1600) / 5) * 8000).astype("<i2").tobytes()
    return [json.dumps(m) for m in (
        {"type": "conversation_initiation_metadata",
         "conversation_initiation_metadata_event": {
             "conversation_id": "conv_1", "agent_output_audio_format": "pcm_16000",
             "user_input_audio_format": "pcm_16000"}},
        {"type": "ping", "ping_event": {"event_id": 7}},
        {"type": "audio", "audio_event": {"audio_base_64": base64.b64encode(pcm).decode(),
                                          "event_id": 1}},
        {"type": "client_tool_call", "client_tool_call": {
            "tool_name": "send_action", "tool_call_id": "t1",
            "parameters": {"action": "wave_hand"}}},
        {"type": "agent_response", "agent_response_event": {"agent_response": "Hi!"}},
        {"type": "agent_response_complete"},  # hands over the resampler's tail
    )]


async def test_an_injected_transport_carries_the_whole_conversation() -> None:
    made: list[MemoryTransport] = []

    def factory(target: TargetFactory, options: TransportOptions) -> MemoryTransport:
        made.append(MemoryTransport(target, options, _frames()))
        return made[0]

    agent = ElevenLabsAgent(ElevenLabsConfig(agent_id="agent_x"), transport=factory)
    events = []
    async with agent:
        async for event in agent:
            events.append(event)
            if isinstance(event, ToolCall):
                await agent.send_tool_result(event.call_id, True, "ok")
    (pipe,) = made
    assert pipe.url is not None and "agent_id=agent_x" in pipe.url
    kinds = [type(e) for e in events]
    assert kinds[:1] == [SessionStarted] and AgentAudio in kinds and ToolCall in kinds
    assert any(isinstance(e, AgentTranscript) and e.text == "Hi!" for e in events)
    heard = sum(e.pcm.size for e in events if isinstance(e, AgentAudio))
    assert heard == 2400  # 1600 samples at 16 kHz, resampled to 24 kHz
    sent = [json.loads(f) for f in pipe.sent]
    assert sent[0]["type"] == "conversation_initiation_client_data"
    assert {"type": "pong", "event_id": 7} in sent
    assert any(m.get("type") == "client_tool_result" and m["tool_call_id"] == "t1" for m in sent)
