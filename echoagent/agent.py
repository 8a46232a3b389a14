"""`VoiceAgent`: what the session needs from a voice-agent connection.

Adapters (`adapters.elevenlabs.ElevenLabsAgent`, `adapters.openai_realtime.OpenAIRealtimeAgent`)
and the simulated agent implement it. The session consumes typed events and sends back
tool results and, after a barge-in, how much of the agent's audio the user actually heard.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from typing import Any, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from echoagent.events import Event


@runtime_checkable
class VoiceAgent(Protocol):
    def __aiter__(self) -> AsyncIterator[Event]:
        """Typed events until the conversation ends."""
        ...

    async def send_tool_result(self, call_id: str, ok: bool, payload: str | dict[str, Any]) -> None:
        """Answer a `ToolCall` exactly once."""
        ...

    async def send_user_audio(self, pcm: npt.NDArray[np.float32], sample_rate: int = 24_000) -> None:
        ...

    async def send_text(self, text: str) -> None:
        """Send a user text message (the agent answers it like speech)."""
        ...

    async def report_played(self, item_id: str | None, audio_end_ms: int) -> None:
        """After an interruption: how much of item `item_id`'s audio was played to the user.
        OpenAI Realtime truncates the conversation item there; others may ignore it."""
        ...

    async def close(self) -> None: ...
