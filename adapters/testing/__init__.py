"""Fake voice-agent servers for tests, shipped so users can test their own apps.

Each fake is a scripted agent on a loopback websocket (plus the provider's REST call on
the same port) that speaks faster than real time, makes tool calls mid-speech, checks
the answers, sends pings and interrupts when the test injects user speech. Whatever the
client sends is recorded and validated; a violation fails the test when the fake's
``async with`` block ends.
"""

from __future__ import annotations

from adapters.testing._base import SentAudio
from adapters.testing._script import (
    Brain,
    ProtocolViolation,
    Script,
    ScriptedToolCall,
    Turn,
    synth_speech,
)
from adapters.testing.elevenlabs import FakeElevenLabsServer
from adapters.testing.openai_realtime import FakeOpenAIRealtimeServer

__all__ = [
    "Brain",
    "FakeElevenLabsServer",
    "FakeOpenAIRealtimeServer",
    "ProtocolViolation",
    "Script",
    "ScriptedToolCall",
    "SentAudio",
    "Turn",
    "synth_speech",
]
