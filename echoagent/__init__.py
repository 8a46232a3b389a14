"""echoagent: turn any voice agent into a live 3D avatar.

A voice agent (ElevenLabs Agents, OpenAI Realtime, or the simulated agent) speaks;
echoagent turns that audio stream into full-body motion and face animation in 266 ms
steps, lets the agent's LLM steer the avatar through tool calls, and calms the avatar
down when the user barges in. Importing echoagent never imports torch, and loads each
public name on first use (so `echoagent --help` starts quickly).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

from echoagent import logsafe as _logsafe

_logsafe.install()  # credentials out of the websockets library's DEBUG log

_EXPORTS: dict[str, str] = {
    "VoiceAgent": "echoagent.agent",
    "MusicLibrary": "echoagent.audio.library",
    "MotionClient": "echoagent.client",
    "FPS": "echoagent.constants",
    "FRAMES_PER_STEP": "echoagent.constants",
    "SAMPLES_PER_STEP": "echoagent.constants",
    "SAMPLE_RATE": "echoagent.constants",
    "STEP_SECONDS": "echoagent.constants",
    "Avatar": "echoagent.embed",
    "BargeIn": "echoagent.embed",
    "AudioFormatError": "echoagent.errors",
    "AuthenticationError": "echoagent.errors",
    "ConfigurationError": "echoagent.errors",
    "ConnectionError_": "echoagent.errors",
    "EchoAgentError": "echoagent.errors",
    "GeneratorError": "echoagent.errors",
    "LocalProtocolError": "echoagent.errors",
    "ProtocolError": "echoagent.errors",
    "RemoteProtocolError": "echoagent.errors",
    "ToolError": "echoagent.errors",
    "WeightsError": "echoagent.errors",
    "Control": "echoagent.generator.base",
    "Exemplar": "echoagent.generator.base",
    "GeneratorConfig": "echoagent.generator.base",
    "GeneratorSession": "echoagent.generator.base",
    "MotionChunk": "echoagent.generator.base",
    "MotionGenerator": "echoagent.generator.base",
    "LocalGenerator": "echoagent.generator.local",
    "RemoteGenerator": "echoagent.generator.remote",
    "MotionClip": "echoagent.motion.clip",
    "Packet": "echoagent.packets",
    "PacketEvent": "echoagent.packets",
    "AvatarSession": "echoagent.session",
    "Sink": "echoagent.sinks.base",
    "Recorder": "echoagent.sinks.recorder",
    "LiveViewer": "echoagent.sinks.viewer",
}

if TYPE_CHECKING:
    from echoagent.agent import VoiceAgent
    from echoagent.audio.library import MusicLibrary
    from echoagent.client import MotionClient
    from echoagent.constants import (
        FPS,
        FRAMES_PER_STEP,
        SAMPLE_RATE,
        SAMPLES_PER_STEP,
        STEP_SECONDS,
    )
    from echoagent.embed import Avatar, BargeIn
    from echoagent.errors import (
        AudioFormatError,
        AuthenticationError,
        ConfigurationError,
        ConnectionError_,
        EchoAgentError,
        GeneratorError,
        LocalProtocolError,
        ProtocolError,
        RemoteProtocolError,
        ToolError,
        WeightsError,
    )
    from echoagent.generator.base import (
        Control,
        Exemplar,
        GeneratorConfig,
        GeneratorSession,
        MotionChunk,
        MotionGenerator,
    )
    from echoagent.generator.local import LocalGenerator
    from echoagent.generator.remote import RemoteGenerator
    from echoagent.motion.clip import MotionClip
    from echoagent.packets import Packet, PacketEvent
    from echoagent.session import AvatarSession
    from echoagent.sinks.base import Sink
    from echoagent.sinks.recorder import Recorder
    from echoagent.sinks.viewer import LiveViewer


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'echoagent' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # the next access is a plain module attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))


__all__ = [
    "FPS",
    "FRAMES_PER_STEP",
    "SAMPLES_PER_STEP",
    "SAMPLE_RATE",
    "STEP_SECONDS",
    "AudioFormatError",
    "AuthenticationError",
    "Avatar",
    "AvatarSession",
    "BargeIn",
    "ConfigurationError",
    "ConnectionError_",
    "Control",
    "EchoAgentError",
    "Exemplar",
    "GeneratorConfig",
    "GeneratorError",
    "GeneratorSession",
    "LiveViewer",
    "LocalGenerator",
    "LocalProtocolError",
    "MotionChunk",
    "MotionClient",
    "MotionClip",
    "MotionGenerator",
    "MusicLibrary",
    "Packet",
    "PacketEvent",
    "ProtocolError",
    "Recorder",
    "RemoteGenerator",
    "RemoteProtocolError",
    "Sink",
    "ToolError",
    "VoiceAgent",
    "WeightsError",
    "__version__",
]
