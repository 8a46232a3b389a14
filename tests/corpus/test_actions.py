"""Action families: every built-in reads as itself to the action detectors, episodes
contain their action where the meta says, postures persist, the held-out gestures are held out."""

from __future__ import annotations

import numpy as np
import pytest

from echoagent.corpus import (
    ACTION_FAMILIES,
    BUILTIN_ACTIONS,
    EXTRA_ACTIONS,
    exemplar_clip,
    generate_clip,
    plan_corpus,
)
from echoagent.eval.actions import ACTION_DETECTORS, action_score, detect_action
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.skeleton import JOINT_INDEX as J

DETECTABLE = [a for a in ACTION_FAMILIES if a in ACTION_DETECTORS]


def test_families_cover_builtins_and_a_wider_set() -> None:
    assert set(BUILTIN_ACTIONS) == {
        "raise_up_left_hand", "raise_up_right_hand", "raise_up_both_hands", "look_around",
        "thinking", "disagree", "give_up", "point_to_left", "point_to_right",
        "angry", "sad", "neutral",
    }
    assert {"wave", "clap", "shrug", "nod", "beckon", "bow"} <= set(EXTRA_ACTIONS)
    assert len(EXTRA_ACTIONS) >= 15
    assert {ACTION_FAMILIES[a].kind for a in ("angry", "sad", "neutral")} == {"posture"}
    assert ACTION_FAMILIES["wave"].kind == "gesture"


@pytest.mark.parametrize("action", DETECTABLE)
def test_exemplar_variations_are_unmistakable(action: str) -> None:
    for seed in range(3):
        clip = exemplar_clip(action, seed)
        assert detect_action(action, clip, window_s=clip.duration), (action, seed)


@pytest.mark.parametrize("action", list(ACTION_FAMILIES))
def test_exemplar_lengths_and_variation(action: str) -> None:
    a, b = exemplar_clip(action, 0), exemplar_clip(action, 1)
    fam = ACTION_FAMILIES[action]
    for clip in (a, b):
        if fam.kind == "posture":
            assert clip.num_frames == 60
        else:
            assert 2.0 <= clip.duration <= 3.0
        assert np.allclose(np.linalg.norm(clip.rotations, axis=-1), 1.0, atol=1e-5)
    assert np.array_equal(exemplar_clip(action, 0).rotations, a.rotations)
    n = min(a.num_frames, b.num_frames)
    assert not np.allclose(a.rotations[:n], b.rotations[:n], atol=1e-3)


def test_raise_both_hands_and_point_right_geometry() -> None:
    clip = exemplar_clip("raise_up_both_hands", 0)
    p = forward_kinematics(clip.root_pos, clip.rotations)
    top = p[:, J["head"], 1] + 0.1
    assert np.any((p[:, J["leftHand"], 1] > top + 0.1) & (p[:, J["rightHand"], 1] > top + 0.1))
    clip = exemplar_clip("point_to_right", 0)
    p = forward_kinematics(clip.root_pos, clip.rotations)
    hand = p[:, J["rightHand"]]
    mid = clip.num_frames // 2
    assert hand[mid, 0] < -0.6  # far out on the character's right (-X)
    assert abs(hand[mid, 1] - p[mid, J["rightUpperArm"], 1]) < 0.12  # horizontal


@pytest.mark.parametrize("action", BUILTIN_ACTIONS + ("wave",))
def test_episode_performs_the_action_between_its_frames(action: str) -> None:
    clip = generate_clip("action_episode", seed=11, seconds=10.0, action=action,
                         audio="speech")
    m = clip.meta
    assert m["action"] == action
    s, e = m["action_start_frame"], m["action_end_frame"]
    assert 0 <= s < e <= clip.motion.num_frames
    window = (e - s) / 30.0
    assert action_score(action, clip.motion, start_frame=s, window_s=window) >= 0.5
    # ... and not before it starts (except neutral, which is also the resting state).
    if action != "neutral" and s >= 45:
        before = action_score(action, clip.motion.slice(0, s - 5), window_s=(s - 5) / 30.0)
        assert before < 0.5, (action, before)
    # The exemplar is a different variation of the same action.
    assert clip.exemplar is not None
    assert detect_action(action, clip.exemplar, window_s=clip.exemplar.duration)
    if ACTION_FAMILIES[action].kind == "posture":
        assert e == clip.motion.num_frames  # postures persist to the end


def test_posture_persists_to_the_end_of_the_episode() -> None:
    clip = generate_clip("action_episode", seed=3, seconds=12.0, action="sad", audio="speech")
    s = clip.meta["action_start_frame"]
    tail = clip.motion.num_frames - 60
    assert tail > s + 20
    assert detect_action("sad", clip.motion, start_frame=tail, window_s=2.0)


def test_the_held_out_gestures_are_held_out_by_default() -> None:
    from echoagent.corpus.clips import HELD_OUT_GESTURES

    assert HELD_OUT_GESTURES == ("wave", "hand_to_ear", "rolling_hands")
    picked = {generate_clip("action_episode", seed=s, seconds=6.0).meta["action"]
              for s in range(40)}
    assert not picked & set(HELD_OUT_GESTURES)
    assert len(picked) > 10
    assert picked & set(BUILTIN_ACTIONS) and picked & set(EXTRA_ACTIONS)
    plan = plan_corpus(0.5, seed=0)
    actions = {o.get("action") for _, _, o in plan}
    assert not actions & set(HELD_OUT_GESTURES)
    assert set(BUILTIN_ACTIONS) <= actions  # half an hour covers all built-ins
    included = {o.get("action") for _, _, o in plan_corpus(1.0, seed=0, exclude_actions=())}
    assert set(HELD_OUT_GESTURES) <= included


def test_example_plugin_wave_bvh_is_the_current_wave_exemplar() -> None:
    """The plugin ships exemplar_clip("wave", 0) as BVH; regenerate it with
    examples/echoagent-example-plugin/make_wave_bvh.py when the wave family changes."""
    from pathlib import Path

    from echoagent.motion.exemplars import load_exemplar

    path = (Path(__file__).parents[2] / "examples" / "echoagent-example-plugin" / "src"
            / "echoagent_example_plugin" / "wave.bvh")
    shipped = load_exemplar(str(path))
    fresh = exemplar_clip("wave", 0)
    assert shipped.num_frames == fresh.num_frames
    a = forward_kinematics(shipped.root_pos, shipped.rotations)
    b = forward_kinematics(fresh.root_pos, fresh.rotations)
    assert np.max(np.abs(a - b)) < 0.01
    assert detect_action("wave", shipped, window_s=shipped.duration)


def test_neutral_episode_lets_go_of_a_prior_mood() -> None:
    from echoagent.corpus.clips import NEUTRAL_PRIORS

    for seed in range(40):
        clip = generate_clip("action_episode", seed=seed, seconds=10.0, action="neutral",
                             audio="speech")
        assert clip.meta["prior_posture"] in NEUTRAL_PRIORS
        if clip.meta["prior_posture"] == "sad" and clip.meta["action_start_frame"] >= 45:
            break
    else:
        pytest.fail("no sad-then-neutral episode in 40 seeds")
    s = clip.meta["action_start_frame"]
    assert detect_action("sad", clip.motion, window_s=s / 30.0)
    assert not detect_action("sad", clip.motion, start_frame=s + 30)
    assert detect_action("neutral", clip.motion, start_frame=s)
