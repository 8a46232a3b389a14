"""`Packet`: one step of time-aligned audio + motion + face, the output of a session, and
the typed events a packet carries.

A renderer that plays packets in ``pts`` order is in sync by construction: the audio in a
packet is exactly the audio its frames were generated from.

Packet events mirror the input side (`echoagent.events`): one frozen dataclass per event,
each with a literal ``type``; `PacketEvent` is their common base, and `event_to_dict` /
`event_from_dict` / `describe_event` are the one place they are serialised and described.
Consumers branch with ``match`` and end in ``assert_never``::

    match event:
        case Flush(from_seq=seq): ...
        case ActionStarted(action=name): ...
        case _: ...
"""

from __future__ import annotations

import json
import warnings
from dataclasses import asdict, dataclass, fields
from typing import Any, Literal, assert_never

import numpy as np
import numpy.typing as npt

from echoagent.constants import SAMPLE_RATE
from echoagent.generator.base import MotionChunk


class _LegacyConstructor(type):
    """Lets the pre-0.2 spelling ``PacketEvent("flush", {"from_seq": 3})`` build the typed
    event (with a DeprecationWarning); subclasses construct as usual."""

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        if cls is PacketEvent:
            warnings.warn(
                "PacketEvent(kind, data) is deprecated; construct the typed event "
                "(e.g. echoagent.packets.Flush(from_seq=3))",
                DeprecationWarning,
                stacklevel=2,
            )
            kind = kwargs.get("kind", args[0] if args else "")
            data = kwargs.get("data", args[1] if len(args) > 1 else {})
            return event_from_dict({"kind": kind, **dict(data)})
        return super().__call__(*args, **kwargs)


class PacketEvent(metaclass=_LegacyConstructor):
    """Base of every packet event: something that happened at the packet's time."""

    __slots__ = ()

    @property
    def kind(self) -> str:
        """Deprecated: use ``type`` (or ``match`` on the class)."""
        warnings.warn("PacketEvent.kind is deprecated; use .type", DeprecationWarning, stacklevel=2)
        return str(self.type)  # type: ignore[attr-defined]

    @property
    def data(self) -> dict[str, Any]:
        """Deprecated: read the event's fields."""
        warnings.warn("PacketEvent.data is deprecated; read the event's fields",
                      DeprecationWarning, stacklevel=2)
        return {k: v for k, v in event_to_dict(self).items() if k != "kind"}


# --- the events -------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ActionStarted(PacketEvent):
    """An action's exemplar drives the motion from this packet on."""

    action: str
    action_kind: Literal["gesture", "posture"]
    seq: int
    until_seq: int | None = None  # gestures: the first seq after it; postures: None
    type: Literal["action_started"] = "action_started"


@dataclass(frozen=True, slots=True)
class ActionEnded(PacketEvent):
    """An action stopped: its time was over, another replaced it, or a barge-in ended it."""

    action: str
    fallback: str | None = None  # the posture the avatar falls back to
    replaced_by: str | None = None
    reason: Literal["interrupted"] | None = None
    type: Literal["action_ended"] = "action_ended"


@dataclass(frozen=True, slots=True)
class MusicStarted(PacketEvent):
    title: str
    seq: int
    type: Literal["music_started"] = "music_started"


@dataclass(frozen=True, slots=True)
class MusicStopped(PacketEvent):
    title: str | None
    seq: int
    type: Literal["music_stopped"] = "music_stopped"


@dataclass(frozen=True, slots=True)
class Flush(PacketEvent):
    """Drop every packet with ``seq >= from_seq``; this packet and the ones after it
    take their place."""

    from_seq: int
    type: Literal["flush"] = "flush"


@dataclass(frozen=True, slots=True)
class Interrupted(PacketEvent):
    """The user barged in (the flush, if any packets were taken back, comes with it)."""

    from_seq: int
    dropped_samples: int  # agent audio dropped, at 24 kHz
    type: Literal["interruption"] = "interruption"


@dataclass(frozen=True, slots=True)
class ToolCalled(PacketEvent):
    call_id: str
    name: str
    arguments: dict[str, Any] | str
    type: Literal["tool_call"] = "tool_call"


@dataclass(frozen=True, slots=True)
class ToolAnswered(PacketEvent):
    call_id: str
    name: str
    ok: bool
    content: Any
    type: Literal["tool_result"] = "tool_result"


@dataclass(frozen=True, slots=True)
class AgentSaid(PacketEvent):
    """A final agent transcript (``corrected``: it replaces text cut off by a barge-in)."""

    text: str
    corrected: bool = False
    type: Literal["agent_transcript"] = "agent_transcript"


@dataclass(frozen=True, slots=True)
class UserSaid(PacketEvent):
    """A final user transcript (``barge_in``: it interrupted the agent)."""

    text: str
    source: str | None = None  # e.g. "user_message" for typed lines
    barge_in: bool = False
    type: Literal["user_transcript"] = "user_transcript"


@dataclass(frozen=True, slots=True)
class LateStep(PacketEvent):
    """The step finished after its pts; the playout clock slipped by ``late_ms``."""

    seq: int
    late_ms: float
    type: Literal["late_step"] = "late_step"


@dataclass(frozen=True, slots=True)
class GeneratorFailed(PacketEvent):
    """The generator step failed; the packet holds the last pose."""

    seq: int
    message: str
    type: Literal["generator_error"] = "generator_error"


@dataclass(frozen=True, slots=True)
class AgentFailed(PacketEvent):
    message: str
    code: str | None = None
    type: Literal["agent_error"] = "agent_error"


@dataclass(frozen=True, slots=True)
class AgentDisconnected(PacketEvent):
    reason: str
    will_reconnect: bool = False
    type: Literal["disconnected"] = "disconnected"


@dataclass(frozen=True, slots=True)
class AgentReconnected(PacketEvent):
    attempt: int = 1
    type: Literal["reconnected"] = "reconnected"


AnyPacketEvent = (
    ActionStarted
    | ActionEnded
    | MusicStarted
    | MusicStopped
    | Flush
    | Interrupted
    | ToolCalled
    | ToolAnswered
    | AgentSaid
    | UserSaid
    | LateStep
    | GeneratorFailed
    | AgentFailed
    | AgentDisconnected
    | AgentReconnected
)

EVENT_TYPES: dict[str, type[AnyPacketEvent]] = {
    cls.__dataclass_fields__["type"].default: cls  # type: ignore[misc]
    for cls in (ActionStarted, ActionEnded, MusicStarted, MusicStopped, Flush, Interrupted,
                ToolCalled, ToolAnswered, AgentSaid, UserSaid, LateStep, GeneratorFailed,
                AgentFailed, AgentDisconnected, AgentReconnected)
}


# --- serialisation: the one place ------------------------------------------------------


def event_to_dict(event: PacketEvent) -> dict[str, Any]:
    """``{"kind": <type>, **fields}``: the event as timelines and the viewer write it."""
    d = asdict(event)  # type: ignore[call-overload]
    return {"kind": d.pop("type"), **d}


def event_from_dict(record: dict[str, Any]) -> AnyPacketEvent:
    """The inverse of `event_to_dict`; unknown fields are ignored, unknown kinds raise
    ValueError (a timeline from a newer version)."""
    kind = str(record.get("kind", record.get("type", "")))
    cls = EVENT_TYPES.get(kind)
    if cls is None:
        raise ValueError(f"unknown packet event kind {kind!r}; known: {', '.join(EVENT_TYPES)}")
    names = {f.name for f in fields(cls)} - {"type"}
    return cls(**{k: v for k, v in record.items() if k in names})


def describe_event(event: AnyPacketEvent) -> str:
    """One human line for a packet event (timeline rows, console output, the viewer)."""
    match event:
        case UserSaid(text=text, barge_in=barge_in):
            return f"user{' (barges in)' if barge_in else ''}: {text}"
        case AgentSaid(text=text, corrected=corrected):
            return f"agent{' (cut off)' if corrected else ''}: {text}"
        case ToolCalled(name=name, arguments=args):
            shown = args if isinstance(args, str) else json.dumps(args)
            return f"tool call {name}({shown})"
        case ToolAnswered(name=name, ok=ok, content=content):
            return f"tool result {name} {'ok' if ok else 'error'}: {content}".replace("  ", " ")
        case ActionStarted(action=action):
            return f"action started: {action}"
        case ActionEnded(action=action):
            return f"action ended: {action}"
        case MusicStarted(title=title):
            return f"music started: {title}"
        case MusicStopped(title=title):
            return f"music stopped{': ' + title if title else ''}"
        case Interrupted(dropped_samples=dropped):
            return f"barge-in: the agent stops talking ({dropped / SAMPLE_RATE:.1f} s of speech dropped)"
        case Flush(from_seq=seq):
            return f"flush from packet {seq}"
        case LateStep(seq=seq, late_ms=late_ms):
            return f"late step {seq}: {late_ms:.0f} ms"
        case GeneratorFailed(seq=seq, message=message):
            return f"generator error at step {seq}: {message[:200]}"
        case AgentFailed(message=message, code=code):
            return f"agent error{f' {code}' if code else ''}: {message[:200]}"
        case AgentDisconnected(reason=reason, will_reconnect=again):
            return f"agent disconnected ({reason}){'; reconnecting' if again else ''}"
        case AgentReconnected(attempt=attempt):
            return f"agent reconnected (attempt {attempt})"
        case _:
            assert_never(event)


# --- the packet -------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Packet:
    seq: int  # step index on the session's playout clock, contiguous from 0
    pts: float  # presentation time in seconds = seq * STEP_SECONDS
    audio: npt.NDArray[np.float32]  # (6400,) what the user hears for this step (speech + music)
    motion: MotionChunk  # the 8 frames generated from that audio
    events: tuple[AnyPacketEvent, ...] = ()

    @property
    def face(self) -> npt.NDArray[np.float32]:
        return self.motion.face

    def header(self) -> dict[str, Any]:
        """JSON-friendly summary (for timelines and logs): each event as `event_to_dict`."""
        return {"seq": self.seq, "pts": round(self.pts, 6),
                "events": [event_to_dict(e) for e in self.events]}

    def flush_from(self) -> int | None:
        """The ``from_seq`` of this packet's flush event, if it carries one."""
        return next((e.from_seq for e in self.events if isinstance(e, Flush)), None)


__all__ = [
    "EVENT_TYPES",
    "ActionEnded",
    "ActionStarted",
    "AgentDisconnected",
    "AgentFailed",
    "AgentReconnected",
    "AgentSaid",
    "AnyPacketEvent",
    "Flush",
    "GeneratorFailed",
    "Interrupted",
    "LateStep",
    "MusicStarted",
    "MusicStopped",
    "Packet",
    "PacketEvent",
    "ToolAnswered",
    "ToolCalled",
    "UserSaid",
    "describe_event",
    "event_from_dict",
    "event_to_dict",
]
