"""The timeline reducer on its own: no clock, no generator, no event loop."""

from __future__ import annotations

import numpy as np

from echoagent.audio.library import Track
from echoagent.audio.player import MusicPlayer
from echoagent.client.timeline import (
    EndGesture,
    RunningAction,
    StartAction,
    StartMusic,
    StepState,
    StopMusic,
    action_result,
    apply_requests,
    music_title_after,
    start_action,
)
from echoagent.generator.base import Exemplar
from echoagent.packets import ActionEnded, ActionStarted, MusicStarted, MusicStopped

PLAYER = MusicPlayer()


def _action(name: str, kind: str = "gesture", steps: int = 3) -> StartAction:
    exemplar = Exemplar(name, np.zeros((4, 3), np.int64))
    return StartAction(RunningAction(name, kind, exemplar, steps))  # type: ignore[arg-type]


def _start() -> StepState:
    return StepState(PLAYER.initial_state())


def test_a_gesture_runs_its_steps_then_falls_back_to_the_posture() -> None:
    state, events = apply_requests(_start(), [_action("sad", "posture"), _action("wave")], 4, PLAYER)
    assert events == [ActionStarted("sad", "posture", 4, None), ActionStarted("wave", "gesture", 4, 7)]
    assert state.running is not None and state.running.name == "wave"
    for seq in (5, 6):
        state, events = apply_requests(state, [], seq, PLAYER)
        assert events == [] and state.running is not None and state.running.name == "wave"
    state, events = apply_requests(state, [], 7, PLAYER)
    assert events == [ActionEnded("wave", fallback="sad")]
    assert state.running is not None and state.running.name == "sad" and state.gesture is None


def test_a_new_gesture_replaces_the_running_one_and_the_same_posture_is_not_restarted() -> None:
    state, _ = apply_requests(_start(), [_action("wave"), _action("sad", "posture")], 0, PLAYER)
    state, events = apply_requests(state, [_action("nod"), _action("sad", "posture")], 1, PLAYER)
    assert ActionEnded("wave", replaced_by="nod") in events
    assert not any(isinstance(e, ActionEnded) and e.action == "sad" for e in events)
    assert state.gesture is not None and state.gesture.name == "nod"


def test_a_barge_in_ends_the_gesture_but_keeps_the_posture() -> None:
    state, _ = apply_requests(_start(), [_action("sad", "posture"), _action("wave")], 0, PLAYER)
    state, events = apply_requests(state, [EndGesture()], 1, PLAYER)
    assert events == [ActionEnded("wave", fallback="sad", reason="interrupted")]
    assert state.gesture is None and state.posture is not None


def test_music_starts_and_stops_at_step_boundaries() -> None:
    track = Track("Tiny Tune", "pop", 110, ("happy",), "builtin:pop", 1.0)
    start = StartMusic(track, np.full(24_000, 0.3, np.float32))
    assert music_title_after(_start(), [start]) == "Tiny Tune"
    assert music_title_after(_start(), [start, StopMusic()]) is None
    state, events = apply_requests(_start(), [start], 2, PLAYER)
    assert events == [MusicStarted("Tiny Tune", 2)] and state.music.playing
    state, events = apply_requests(state, [StopMusic()], 5, PLAYER)
    assert events == [MusicStopped("Tiny Tune", 5)] and not state.music.playing
    _, events = apply_requests(state, [StopMusic()], 6, PLAYER)
    assert events == []  # nothing playing: nothing to say


def test_start_action_covers_the_duration_in_whole_steps() -> None:
    exemplar = Exemplar("wave", np.zeros((4, 3), np.int64))
    request = start_action("wave", "gesture", 2.0, exemplar)
    assert request.action.steps == 8  # 2.0 s / 0.2667 s, rounded up
    assert start_action("wave", "gesture", 8 * 0.26666666666666666, exemplar).action.steps == 8
    assert action_result(request, 3) == {"action": "wave", "kind": "gesture", "seq": 3,
                                         "starts_at_pts": 0.8, "duration_s": 2.133333}
    posture = start_action("sad", "posture", 2.0, exemplar)
    assert action_result(posture, 0)["duration_s"] is None
