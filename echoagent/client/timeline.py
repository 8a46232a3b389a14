"""The timeline of requests: what a step depends on besides speech, as a pure reducer.

`send_action`, `play_music`, `stop_music`, a barge-in's end of the running gesture and the
user starting or stopping to talk are typed requests; `apply_requests(state, requests, seq,
player)` applies the requests queued before step ``seq`` to the state of the previous step
and returns the step's state and the packet events that say what changed. No clock, no
generator, no I/O: the client snapshots
the state per step, so a rollback rewinds it exactly.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any, Literal, assert_never

from echoagent.audio.player import MusicPlayer, MusicState
from echoagent.constants import StepSize
from echoagent.generator.base import Exemplar
from echoagent.packets import ActionEnded, ActionStarted, AnyPacketEvent, MusicStarted, MusicStopped

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

    from echoagent.audio.library import Track


@dataclass(frozen=True, eq=False)
class RunningAction:
    name: str
    kind: Literal["gesture", "posture"]
    exemplar: Exemplar
    steps: int  # gesture length in steps
    start_seq: int = -1
    end_seq: int | None = None  # gestures: first seq after it; postures: None


@dataclass(frozen=True, eq=False)
class StartAction:
    action: RunningAction


@dataclass(frozen=True, eq=False)
class StartMusic:
    track: Track
    audio: npt.NDArray[np.float32]  # the whole track at 24 kHz


@dataclass(frozen=True)
class StopMusic:
    pass


@dataclass(frozen=True)
class EndGesture:
    """A barge-in ends the running gesture (it belonged to the interrupted response)."""


@dataclass(frozen=True)
class UserSpeaking:
    """The user started (True) or stopped talking: the avatar listens meanwhile."""

    speaking: bool


Request = StartAction | StartMusic | StopMusic | EndGesture | UserSpeaking


@dataclass(frozen=True, eq=False)
class StepState:
    """What a step depends on besides speech."""

    music: MusicState
    gesture: RunningAction | None = None
    posture: RunningAction | None = None
    user_speaking: bool = False

    @property
    def running(self) -> RunningAction | None:
        """The action whose exemplar drives this step: the gesture, else the posture."""
        return self.gesture or self.posture


def start_action(name: str, kind: Literal["gesture", "posture"], duration_s: float,
                 exemplar: Exemplar, step: StepSize = StepSize()) -> StartAction:
    """The request that starts action ``name``; a gesture lasts whole steps covering its
    ``duration_s``, a posture until it is replaced."""
    steps = max(1, math.ceil(duration_s / step.seconds - 1e-9))
    return StartAction(RunningAction(name, kind, exemplar, steps))


def action_result(request: StartAction, seq: int, step: StepSize = StepSize()) -> dict[str, Any]:
    """What `send_action` answers (the LLM reads it): the action, when it starts, how long."""
    action = request.action
    return {
        "action": action.name,
        "kind": action.kind,
        "seq": seq,
        "starts_at_pts": round(step.pts(seq), 6),
        "duration_s": round(action.steps * step.seconds, 6) if action.kind == "gesture" else None,
    }


def gesture_ended(gesture: RunningAction, posture: RunningAction | None,
                  reason: Literal["interrupted"] | None = None) -> ActionEnded:
    """``action_ended`` of a gesture that stops: the posture it falls back to, and why."""
    return ActionEnded(gesture.name, fallback=posture.name if posture else None, reason=reason)


def apply_requests(state: StepState, requests: Sequence[Request], seq: int,
                   player: MusicPlayer) -> tuple[StepState, list[AnyPacketEvent]]:
    """The state of step ``seq`` and the events its packet carries."""
    gesture, posture, music = state.gesture, state.posture, state.music
    user_speaking = state.user_speaking
    events: list[AnyPacketEvent] = []
    for request in requests:
        match request:
            case StartAction(action=action):
                end = seq + action.steps if action.kind == "gesture" else None
                run = replace(action, start_seq=seq, end_seq=end)
                old = gesture if run.kind == "gesture" else posture
                if old is not None and not (run.kind == "posture" and old.name == run.name):
                    events.append(ActionEnded(old.name, replaced_by=run.name))
                if run.kind == "gesture":
                    gesture = run
                else:
                    posture = run
                events.append(ActionStarted(run.name, run.kind, seq, end))
            case StartMusic(track=track, audio=audio):
                music = player.start(music, track, audio)
                events.append(MusicStarted(track.title, seq))
            case EndGesture():
                if gesture is not None:
                    events.append(gesture_ended(gesture, posture, reason="interrupted"))
                    gesture = None
            case StopMusic():
                if music.playing:
                    events.append(MusicStopped(music.title, seq))
                    music = player.stop(music)
            case UserSpeaking(speaking=speaking):
                user_speaking = speaking
            case _:
                assert_never(request)
    if gesture is not None and gesture.end_seq is not None and seq >= gesture.end_seq:
        events.append(gesture_ended(gesture, posture))
        gesture = None
    return StepState(music, gesture, posture, user_speaking), events


def music_title_after(state: StepState, requests: Sequence[Request]) -> str | None:
    """What is (or is about to be) playing once ``requests`` apply."""
    title = state.music.title if state.music.playing else None
    for request in requests:
        match request:
            case StartMusic(track=track):
                title = track.title
            case StopMusic():
                title = None
            case StartAction() | EndGesture() | UserSpeaking():
                pass
            case _:
                assert_never(request)
    return title
