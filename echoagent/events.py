"""The typed events adapters emit: the only contract between adapters and the session.

Every event is a frozen dataclass with a ``type`` discriminator. Provider quirks are
normalised inside the adapter; nothing downstream branches on the provider. Audio in
``AgentAudio`` is always mono float32 at 24 kHz (``echoagent.constants.SAMPLE_RATE``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float32]


@dataclass(frozen=True, slots=True)
class AudioFormat:
    """A provider's audio format, e.g. ``pcm_16000`` or ``ulaw_8000``."""

    encoding: Literal["pcm16", "ulaw", "alaw", "float32"]
    sample_rate: int
    channels: int = 1

    @property
    def name(self) -> str:
        prefix = {"pcm16": "pcm", "ulaw": "ulaw", "alaw": "alaw", "float32": "f32"}[self.encoding]
        return f"{prefix}_{self.sample_rate}"


@dataclass(frozen=True, slots=True)
class SessionStarted:
    """The voice agent accepted the connection and told us its audio formats."""

    agent_output_format: AudioFormat
    user_input_format: AudioFormat
    conversation_id: str | None = None
    provider: str = ""
    type: Literal["session_started"] = "session_started"


@dataclass(frozen=True, slots=True, eq=False)
class AgentAudio:
    """A chunk of agent speech, converted to 24 kHz mono float32."""

    pcm: FloatArray
    sample_rate: int = 24_000
    event_id: int | str | None = None
    response_id: str | None = None
    item_id: str | None = None
    type: Literal["agent_audio"] = "agent_audio"


@dataclass(frozen=True, slots=True)
class AgentAlignment:
    """Character timings of an agent audio chunk (ElevenLabs ``audio_event.alignment``):
    ``chars[i]`` starts ``start_ms[i]`` ms into that chunk and lasts ``duration_ms[i]``.
    Useful for visemes. ``event_id`` is the audio chunk's."""

    chars: tuple[str, ...]
    start_ms: tuple[float, ...]
    duration_ms: tuple[float, ...]
    event_id: int | str | None = None
    type: Literal["agent_alignment"] = "agent_alignment"


@dataclass(frozen=True, slots=True)
class ToolCall:
    """The agent's LLM wants a tool run. ``arguments`` is the parsed JSON object, or the
    raw string when the provider sent something that is not a JSON object (dispatch then
    answers with an error)."""

    call_id: str
    name: str
    arguments: dict[str, Any] | str
    response_id: str | None = None
    type: Literal["tool_call"] = "tool_call"


@dataclass(frozen=True, slots=True)
class Interruption:
    """The user barged in: stop the agent's current speech."""

    reason: str = "user_speech"
    last_event_id: int | str | None = None
    response_id: str | None = None
    type: Literal["interruption"] = "interruption"


@dataclass(frozen=True, slots=True)
class AgentTranscript:
    """Text of what the agent says. ``final`` False means a partial that may change;
    ``corrected`` True means it replaces earlier text (e.g. after a barge-in)."""

    text: str
    final: bool = True
    corrected: bool = False
    response_id: str | None = None
    type: Literal["agent_transcript"] = "agent_transcript"


@dataclass(frozen=True, slots=True)
class UserTranscript:
    """Text of what the user said, as the provider's ASR heard it."""

    text: str
    final: bool = True
    type: Literal["user_transcript"] = "user_transcript"


@dataclass(frozen=True, slots=True)
class UserSpeech:
    """The user started (``speaking`` True) or stopped talking, as the provider's voice
    activity detection heard it. The avatar listens while the user talks."""

    speaking: bool
    type: Literal["user_speech"] = "user_speech"


@dataclass(frozen=True, slots=True)
class TurnEnded:
    """The agent finished a response (all of its audio has been sent)."""

    response_id: str | None = None
    type: Literal["turn_ended"] = "turn_ended"


@dataclass(frozen=True, slots=True)
class AgentError:
    """The provider reported an error, or sent a frame we could not understand."""

    message: str
    code: str | None = None
    fatal: bool = False
    raw: Any = None
    type: Literal["agent_error"] = "agent_error"


@dataclass(frozen=True, slots=True)
class Disconnected:
    """The connection to the voice agent ended. ``will_reconnect`` tells whether the
    transport is trying again."""

    reason: str = ""
    will_reconnect: bool = False
    type: Literal["disconnected"] = "disconnected"


@dataclass(frozen=True, slots=True)
class Reconnected:
    """The transport reconnected after a drop."""

    attempt: int = 1
    type: Literal["reconnected"] = "reconnected"


@dataclass(frozen=True, slots=True)
class RawEvent:
    """A provider message with no typed equivalent, passed through for observability."""

    provider_type: str
    payload: dict[str, Any] = field(default_factory=dict)
    type: Literal["raw"] = "raw"


Event = (
    SessionStarted
    | AgentAudio
    | AgentAlignment
    | ToolCall
    | Interruption
    | AgentTranscript
    | UserTranscript
    | UserSpeech
    | TurnEnded
    | AgentError
    | Disconnected
    | Reconnected
    | RawEvent
)

__all__ = [
    "AgentAlignment",
    "AgentAudio",
    "AgentError",
    "AgentTranscript",
    "AudioFormat",
    "Disconnected",
    "Event",
    "Interruption",
    "RawEvent",
    "Reconnected",
    "SessionStarted",
    "ToolCall",
    "TurnEnded",
    "UserSpeech",
    "UserTranscript",
]
