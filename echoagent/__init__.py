"""echoagent: turn any voice agent into a live 3D avatar.

A voice agent (ElevenLabs Agents, OpenAI Realtime, or the simulated agent) speaks;
echoagent turns that audio stream into full-body motion and face animation in 266 ms
steps, lets the agent's LLM steer the avatar through tool calls, and calms the avatar
down when the user barges in. Importing echoagent never imports torch.
"""

from __future__ import annotations

__version__ = "0.1.0"

from echoagent import logsafe as _logsafe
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

_logsafe.install()  # credentials out of the websockets library's DEBUG log

__all__ = [
    "FPS",
    "FRAMES_PER_STEP",
    "SAMPLES_PER_STEP",
    "SAMPLE_RATE",
    "STEP_SECONDS",
    "AudioFormatError",
    "AuthenticationError",
    "AvatarSession",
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
