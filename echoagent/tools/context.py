"""What a tool handler can reach: the live avatar.

A handler that declares a parameter annotated ``ToolContext`` gets one injected by
dispatch; that parameter is not part of the tool's schema.

    @tool
    async def cheer(ctx: ToolContext) -> dict[str, Any]:
        '''Celebrate with both hands up.'''
        return await ctx.avatar.send_action("raise_up_both_hands")

The session implements `AvatarControl` on top of the motion client; `HeadlessAvatar` is
the stand-in used by ``echoagent tools call`` and by tests.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from echoagent.errors import ToolError
from echoagent.tools._actions import ActionLibrary


@runtime_checkable
class AvatarControl(Protocol):
    """The avatar as tools see it. Each method returns a JSON-able dict that goes back to
    the LLM (e.g. ``{"status": "started", "action": "thinking", "starts_at_pts": 4.27}``)
    and raises `echoagent.errors.ToolError` with an LLM-readable message on failure."""

    async def play_music(self, title: str | None) -> dict[str, Any]:
        """Start a track matching ``title`` (any track when None); ToolError if none matches."""
        ...

    async def stop_music(self) -> dict[str, Any]:
        """Stop the music; harmless when nothing plays."""
        ...

    async def send_action(self, action: str) -> dict[str, Any]:
        """Play a gesture, or switch to a posture, from the action library."""
        ...


@dataclass(frozen=True)
class ToolContext:
    """Injected into handlers that ask for it. ``extras`` carries whatever the host app
    wants its own tools to see (a database handle, the user id, ...)."""

    avatar: AvatarControl
    extras: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class AvatarCall:
    """One call `HeadlessAvatar` received (failed ones included)."""

    method: str
    arguments: dict[str, Any]


class HeadlessAvatar:
    """An `AvatarControl` with no body: it checks each request, acknowledges it and
    records it in ``calls``.

    ``tracks`` lists the music it knows; ``None`` accepts any title. Matching is a
    case-insensitive substring test, like a search box.
    """

    def __init__(self, actions: ActionLibrary, *, tracks: Sequence[str] | None = None) -> None:
        self.actions = actions
        self.tracks = tuple(tracks) if tracks is not None else None
        self.calls: list[AvatarCall] = []
        self.posture = "neutral" if "neutral" in actions else None
        self.playing: str | None = None

    async def play_music(self, title: str | None) -> dict[str, Any]:
        self.calls.append(AvatarCall("play_music", {"title": title}))
        track = self._pick_track(title)
        self.playing = track
        return {"status": "playing", "track": track}

    async def stop_music(self) -> dict[str, Any]:
        self.calls.append(AvatarCall("stop_music", {}))
        if self.playing is None:
            return {"status": "not_playing"}
        track, self.playing = self.playing, None
        return {"status": "stopped", "track": track}

    async def send_action(self, action: str) -> dict[str, Any]:
        self.calls.append(AvatarCall("send_action", {"action": action}))
        entry = self.actions.get(action)
        if entry is None:
            raise ToolError(
                f"unknown action {action!r}; available actions: {', '.join(self.actions.names())}"
            )
        if entry.kind == "posture":
            self.posture = entry.name
            return {"status": "started", "action": entry.name, "kind": "posture", "persists": True}
        return {
            "status": "started",
            "action": entry.name,
            "kind": "gesture",
            "duration_s": entry.duration_s,
            "then": f"back to posture {self.posture!r}" if self.posture else "back to idle",
        }

    def _pick_track(self, title: str | None) -> str:
        if self.tracks is None:
            return title if title is not None else "any"
        if not self.tracks:
            raise ToolError("no music is available on this avatar")
        if title is None:
            return self.tracks[0]
        needle = title.casefold()
        for track in self.tracks:
            if needle in track.casefold():
                return track
        raise ToolError(
            f"no track matches {title!r}; available tracks: {', '.join(self.tracks)}. "
            "Call play_music again with one of these, or without a title for any track."
        )


__all__ = ["AvatarCall", "AvatarControl", "HeadlessAvatar", "ToolContext"]
