"""Procedural gesture families (`echoagent.corpus.procedural`) and their place in a corpus."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from echoagent.corpus import plan_corpus
from echoagent.corpus.clips import exemplar_clip, generate_clip
from echoagent.corpus.procedural import action_family, procedural_family
from echoagent.eval.geometry import J, to_heading_frame
from echoagent.motion.fk import forward_kinematics


def _hands(clip) -> np.ndarray:  # (T, 2, 3) wrists in the heading frame
    p = to_heading_frame(np.asarray(forward_kinematics(clip.root_pos, clip.rotations)))
    return p[:, [J["leftHand"], J["rightHand"]]]


def test_a_family_keeps_its_shape_across_performances_and_differs_from_others() -> None:
    """Two performances of one family put the hands in about the same place at the
    gesture's peak; another family's peak is elsewhere (so an exemplar says which)."""
    def peak(name: str, seed: int) -> np.ndarray:
        h = _hands(exemplar_clip(name, seed))
        return h[len(h) // 2].ravel()

    same = [np.linalg.norm(peak(f"proc:{k}", 1) - peak(f"proc:{k}", 2)) for k in range(12)]
    other = [np.linalg.norm(peak(f"proc:{k}", 1) - peak(f"proc:{k + 1}", 1)) for k in range(12)]
    assert np.median(same) < 0.5 * np.median(other), (same, other)
    assert procedural_family("proc:3") is procedural_family("proc:3")  # drawn once
    assert procedural_family("proc:3").kind == "gesture" and not procedural_family("proc:3").builtin


def test_a_gesture_moves_and_lets_go() -> None:
    for k in range(6):
        h = _hands(exemplar_clip(f"proc:{k}", 0))
        moved = np.linalg.norm(h - h[:1], axis=-1).max()
        assert moved > 0.05, k  # the hands go somewhere
        assert np.linalg.norm(h[-1] - h[0], axis=-1).max() < moved  # and come back toward rest


@pytest.mark.parametrize("bad", ["proc:", "proc:x", "proc:-1", "wavey"])
def test_bad_family_names_are_refused_clearly(bad: str) -> None:
    with pytest.raises(KeyError, match="proc:|unknown action"):
        action_family(bad)


def test_an_episode_performs_a_procedural_family() -> None:
    c = generate_clip("action_episode", 4, seconds=10.0, action="proc:17")
    assert c.meta["action"] == "proc:17" and c.exemplar is not None
    a, b = c.meta["action_start_frame"], c.meta["action_end_frame"]
    h = _hands(c.motion)
    inside = np.linalg.norm(np.diff(h[a:b], axis=0), axis=-1).mean()
    assert inside > 0


def test_plan_pairs_each_procedural_family_and_leaves_old_plans_alone() -> None:
    plain = plan_corpus(1.0, seed=3)
    assert plan_corpus(1.0, seed=3, procedural=0.0) == plain
    mixed = plan_corpus(1.0, seed=3, procedural=0.5)
    actions = [o["action"] for _, _, o in mixed if "action" in o]
    procs = Counter(a for a in actions if a.startswith("proc:"))
    assert 0.3 < sum(procs.values()) / len(actions) < 0.7
    assert sorted(Counter(procs.values()).items())[-1][0] == 2  # in pairs (the last may be odd)
    assert sum(1 for n in procs.values() if n == 1) <= 1
    other_seed = {o["action"] for _, _, o in plan_corpus(1.0, seed=4, procedural=0.5)
                  if "action" in o and o["action"].startswith("proc:")}
    assert not other_seed & set(procs)  # another corpus seed, other families
    with pytest.raises(Exception, match="procedural must be a share"):
        plan_corpus(1.0, seed=3, procedural=1.5)
