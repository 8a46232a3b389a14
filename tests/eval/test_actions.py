from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from echoagent.eval.actions import ACTION_DETECTORS, action_score, detect_action
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.rotations import axis_angle

_spec = importlib.util.spec_from_file_location("motion_builders", Path(__file__).with_name("motion_builders.py"))
mb = importlib.util.module_from_spec(_spec)  # type: ignore[arg-type]
sys.modules["motion_builders"] = mb
_spec.loader.exec_module(mb)  # type: ignore[union-attr]

BUILTIN = (
    "raise_up_left_hand", "raise_up_right_hand", "raise_up_both_hands", "look_around",
    "thinking", "disagree", "give_up", "point_to_left", "point_to_right", "angry", "sad",
    "neutral",
)
J, X, Y, Z = mb.J, mb.X, mb.Y, mb.Z


def raise_left(q, t):
    mb.arms_down(q)
    mb.arm(q, "left", (0.2, 1, 0), (0, 1, 0))


def raise_right(q, t):
    mb.arms_down(q)
    mb.arm(q, "right", (-0.2, 1, 0), (0, 1, 0))


def raise_both(q, t):
    raise_left(q, t)
    mb.arm(q, "right", (-0.2, 1, 0), (0, 1, 0))


def point_left(q, t):
    mb.arms_down(q)
    mb.arm(q, "left", (1, 0.1, 0.2), (1, 0.1, 0.2))


def point_right(q, t):
    mb.arms_down(q)
    mb.arm(q, "right", (-1, 0.1, 0.2), (-1, 0.1, 0.2))


def look_around(q, t):
    mb.arms_down(q)
    q[J["neck"]] = axis_angle(Y, np.radians(35) * np.sin(2 * np.pi * t / 2.5))


def disagree(q, t):
    mb.arms_down(q)
    q[J["head"]] = axis_angle(Y, np.radians(14) * np.sin(2 * np.pi * 2.5 * t))


def thinking(q, t):
    mb.arms_down(q)
    # upper arm down and forward, forearm up to the chin
    mb.arm(q, "right", (0.05, -0.75, 0.65), (0.35, 0.85, 0.15))


def give_up(q, t):
    for side, s in (("left", 1.0), ("right", -1.0)):
        q[J[f"{side}Shoulder"]] = axis_angle(Z, s * np.radians(20))
        mb.arm(q, side, (s * 0.5, -1, 0.3), (s * 0.6, 0.1, 1), palm_up=True)


def wave(q, t):
    mb.arms_down(q)
    swing = 0.5 * np.sin(2 * np.pi * 2.0 * t)
    mb.arm(q, "right", (-1, -0.3, 0), (-swing, 1, 0.1))


def sad(q, t):
    mb.arms_down(q)
    q[J["chest"]] = axis_angle(X, np.radians(12))
    q[J["neck"]] = axis_angle(X, np.radians(25))
    for side, s in (("left", 1.0), ("right", -1.0)):
        q[J[f"{side}Shoulder"]] = axis_angle(Z, -s * np.radians(15))


def angry(q, t):
    q[J["spine"]] = axis_angle(X, np.radians(12))
    for side, s in (("left", 1.0), ("right", -1.0)):
        mb.arm(q, side, (s * 0.3, -1, 0), (s * 0.1, 0, 1))
    mb.fists(q)


def neutral(q, t):
    mb.arms_down(q)


POSES = {
    "raise_up_left_hand": raise_left,
    "raise_up_right_hand": raise_right,
    "raise_up_both_hands": raise_both,
    "point_to_left": point_left,
    "point_to_right": point_right,
    "look_around": look_around,
    "disagree": disagree,
    "thinking": thinking,
    "give_up": give_up,
    "wave": wave,
    "sad": sad,
    "angry": angry,
    "neutral": neutral,
}


def test_every_builtin_action_and_held_out_gesture_has_a_detector() -> None:
    from echoagent.corpus.clips import HELD_OUT_GESTURES

    assert set(ACTION_DETECTORS) == set(BUILTIN) | set(HELD_OUT_GESTURES)


@pytest.mark.parametrize("action", sorted(POSES))
@pytest.mark.parametrize("heading", [0.0, 2.4])
def test_detector_accepts_its_action_and_rejects_the_others(action: str, heading: float) -> None:
    c = mb.clip(90, POSES[action], heading=heading)
    assert detect_action(action, c), action_score(action, c)
    # idle motion is not this action (except neutral, which idle is)
    idle = mb.clip(90, mb.idle, heading=heading)
    assert detect_action(action, idle) == (action == "neutral")
    confusions = {
        other for other in POSES
        if other != action and detect_action(other, c)
    }
    # the only expected overlap: an upright, calm gesture also passes as a neutral posture
    allowed = {"neutral"} if action not in ("sad", "angry", "neutral") else set()
    assert confusions <= allowed, confusions


def test_pointing_follows_the_characters_side_not_the_world() -> None:
    # turned half a turn, the character's right is world +X: still "point_to_right"
    c = mb.clip(60, point_right, heading=np.pi)
    pos = forward_kinematics(c.root_pos, c.rotations)
    assert pos[0, J["rightHand"], 0] > pos[0, J["hips"], 0] + 0.4
    assert detect_action("point_to_right", c) and not detect_action("point_to_left", c)


def test_tpose_is_not_pointing_and_frozen_motion_does_not_wave() -> None:
    tpose = mb.clip(60, lambda q, t: None)
    assert not detect_action("point_to_left", tpose)
    assert not detect_action("point_to_right", tpose)
    frozen = mb.clip(90, lambda q, t: wave(q, 0.1))
    assert not detect_action("wave", frozen)


def test_window_and_start_frame() -> None:
    # arms down for 2 s, then both hands go up
    def late(q, t):
        (raise_both if t >= 2.0 else neutral)(q, t)

    c = mb.clip(120, late)
    assert not detect_action("raise_up_both_hands", c, start_frame=0)
    assert detect_action("raise_up_both_hands", c, start_frame=50)
    assert detect_action("raise_up_both_hands", c, start_frame=0, window_s=3.0)


def test_positions_input_and_yaw_needs_rotations() -> None:
    c = mb.clip(60, raise_left)
    pos = forward_kinematics(c.root_pos, c.rotations)
    assert detect_action("raise_up_left_hand", pos, fps=30)
    la = mb.clip(90, look_around)
    la_pos = forward_kinematics(la.root_pos, la.rotations)
    with pytest.raises(ValueError, match="rotations"):
        detect_action("look_around", la_pos, fps=30)
    assert detect_action("look_around", la_pos, fps=30, rotations=la.rotations)
    with pytest.raises(KeyError):
        detect_action("moonwalk", c)


def test_detectors_agree_with_the_corpus_exemplars() -> None:
    # a cross-check, not a dependency: the procedural exemplar of each action must pass its
    # own detector and no other (neutral excepted, as above)
    corpus = pytest.importorskip("echoagent.corpus")
    for action in sorted(ACTION_DETECTORS):
        if action not in corpus.ACTION_FAMILIES:
            continue
        c = corpus.exemplar_clip(action, 0)
        window = c.duration
        hits = {a for a in ACTION_DETECTORS if action_score(a, c, window_s=window) >= 0.5}
        assert action in hits, action
        assert hits - {action, "neutral"} == set(), (action, hits)
