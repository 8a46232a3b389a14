"""echoagent.eval.domains: per-domain measures and the clean-stop measures."""

from __future__ import annotations

import numpy as np
import pytest

from echoagent.corpus import generate_clip
from echoagent.eval.domains import domain_rows, heldout_turns, stop_events, stop_rows, time_to_idle
from echoagent.eval.metrics import idleness
from echoagent.motion.fk import forward_kinematics


def _pos(motion):  # type: ignore[no-untyped-def]
    return forward_kinematics(motion.root_pos, motion.rotations)


@pytest.fixture(scope="module")
def turns():  # type: ignore[no-untyped-def]
    clips = heldout_turns(8, 16.0, 123_000)
    return [(_pos(m), meta) for _a, m, meta in clips]


@pytest.fixture(scope="module")
def idle_speed() -> float:
    return float(np.mean([idleness(_pos(generate_clip("idle", 900 + i, seconds=8.0).motion))
                          for i in range(2)]))


def test_stop_events_are_cuts_followed_by_silence(turns) -> None:  # type: ignore[no-untyped-def]
    n = 0
    for pos, meta in turns:
        stretches = meta["stretches"]
        for ev in stop_events(meta, pos.shape[0]):
            i = next(k for k, s in enumerate(stretches) if round(s[2] * 30) == ev.frame)
            assert stretches[i][0] == ev.kind != "silence"
            assert stretches[i + 1][0] == "silence" and stretches[i + 1][2] - stretches[i][2] >= 1.0
            n += 1
    assert n >= 3


def test_ground_truth_stops_cleanly_and_a_pop_does_not(turns, idle_speed) -> None:  # type: ignore[no-untyped-def]
    gt = [p for p, _ in turns]
    metas = [m for _, m in turns]
    clean = stop_rows(gt, gt, metas, idle_speed)
    popped = []
    for pos, meta in turns:  # freeze the pose at each cut for 0.3 s, then snap to idle
        p = pos.copy()
        for ev in stop_events(meta, p.shape[0]):
            p[ev.frame : ev.frame + 9] = p[ev.frame - 1]
        popped.append(p)
    bad = stop_rows(popped, gt, metas, idle_speed)
    rows = [k for k in clean if k.endswith("model")]
    assert rows
    stops = sum(clean[k]["stops"] for k in rows)
    # a stop in the middle of the dance's hardest move keeps that move for a frame or two
    assert sum(clean[k]["under_gt_p99"] * clean[k]["stops"] for k in rows) >= 0.75 * stops
    assert sum(clean[k]["idle_within_0_6"] * clean[k]["stops"] for k in rows) >= 0.6 * stops
    assert min(bad[k]["under_gt_p99"] for k in rows) < max(clean[k]["under_gt_p99"] for k in rows)
    assert max(bad[k]["peak_acc_median"] for k in rows) > max(clean[k]["peak_acc_median"] for k in rows)


def test_time_to_idle_is_infinite_for_a_body_that_keeps_moving() -> None:
    t = np.arange(90) / 30.0
    pos = np.zeros((90, 52, 3))
    pos[..., 0] = 0.2 * np.sin(2 * np.pi * 2.0 * t)[:, None]
    assert time_to_idle(pos, 0, 0.01, 30) == float("inf")
    assert time_to_idle(np.zeros((90, 52, 3)), 0, 0.01, 30) == 0.0


def test_domain_rows_compare_each_domain_with_its_own_ground_truth() -> None:
    clips = [generate_clip(k, 4000 + i, seconds=6.0) for i, k in enumerate(["speech", "speech", "music", "music"])]
    gt = [_pos(c.motion) for c in clips]
    kinds = [c.kind for c in clips]
    same = domain_rows(gt, gt, kinds)
    assert set(same) == {"speech", "music"}
    for rows in same.values():
        assert rows["model"] == rows["ground truth"] and abs(rows["model"].fid_k) < 1e-6
    still = [np.repeat(p[:1], p.shape[0], axis=0) for p in gt]
    frozen = domain_rows(still, gt, kinds)
    assert frozen["music"]["model"].speed_cm_s == 0.0
    assert frozen["music"]["model"].fid_k > 1.0 and frozen["speech"]["model"].fid_k > 1.0


def test_jolts_count_frames_over_the_domains_ground_truth_p99() -> None:
    clips = [generate_clip("music", 4100 + i, seconds=6.0) for i in range(2)]
    gt = [_pos(c.motion) for c in clips]
    same = domain_rows(gt, gt, ["music", "music"])["music"]
    assert 0.005 < same["ground truth"].jolt_share < 0.015  # 1 % by construction
    # A pop every 4 frames (the latent seams): a 15 cm jump of the right hand for one frame
    popped = [p.copy() for p in gt]
    for p in popped:
        p[3::4, 13] += np.array([0.15, 0.0, 0.0])
    jolts = domain_rows(popped, gt, ["music", "music"])["music"]["model"].jolt_share
    assert jolts > 0.4


def test_a_reference_gets_a_row_only_in_the_domains_where_it_has_every_clip() -> None:
    """A second ground truth (causal gestures) is scored like the model against ``gt``,
    in the domains it covers; a domain with a missing clip gets no row."""
    clips = [generate_clip(k, 4200 + i, seconds=6.0) for i, k in enumerate(["speech", "speech", "music"])]
    gt = [_pos(c.motion) for c in clips]
    still = [np.repeat(p[:1], p.shape[0], axis=0) for p in gt]
    rows = domain_rows(gt, gt, [c.kind for c in clips], {"other": [still[0], still[1], None]})
    assert set(rows["speech"]) == {"model", "ground truth", "other"}
    assert set(rows["music"]) == {"model", "ground truth"}
    assert rows["speech"]["other"].speed_cm_s == 0.0 and rows["speech"]["other"].fid_k > 1.0


def test_the_causal_reference_is_the_held_out_speech_with_gestures_that_trail_it() -> None:
    from echoagent.eval.generator import EvalSpec, causal_reference, heldout_clips
    from echoagent.eval.geometry import gesture_space

    spec = EvalSpec(n_speech=3, n_music=1, n_idle=0, seconds=8.0)
    held = heldout_clips(spec)
    ref = causal_reference(held, spec.seconds)
    assert [r is None for r in ref] == [h.kind != "speech" for h in held]
    for h, r in zip(held, ref, strict=True):
        if r is not None:
            assert r.shape == _pos(h.motion).shape
            assert not np.allclose(r, _pos(h.motion))  # the gestures moved
    # at the first frame the causal arms are at rest; the default's may be up already
    first = [gesture_space(r[:15])[0] for r in ref if r is not None]
    anticip = [gesture_space(_pos(h.motion)[:15])[0] for h in held if h.kind == "speech"]
    assert np.mean(first) <= np.mean(anticip)
