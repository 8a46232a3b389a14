from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from echoagent.eval.metrics import (
    GEOMETRIC_FEATURE_NAMES,
    beat_align_dance,
    beat_align_gesture,
    fid_g,
    fid_k,
    frechet_distance,
    geometric_features,
    idleness,
    kinetic_features,
    l1_diversity,
    motion_beats_dance,
    silent_frames,
)
from echoagent.motion.fk import forward_kinematics

_spec = importlib.util.spec_from_file_location("motion_builders", Path(__file__).with_name("motion_builders.py"))
mb = importlib.util.module_from_spec(_spec)  # type: ignore[arg-type]
sys.modules["motion_builders"] = mb
_spec.loader.exec_module(mb)  # type: ignore[union-attr]

FPS = 30


def _positions(c) -> np.ndarray:
    return forward_kinematics(c.root_pos, c.rotations)


def test_frechet_distance_matches_closed_forms() -> None:
    rng = np.random.default_rng(0)
    a = rng.standard_normal((6, 6))
    s = a @ a.T + 0.1 * np.eye(6)
    mu = rng.standard_normal(6)
    assert frechet_distance(mu, s, mu, s) == pytest.approx(0.0, abs=1e-8)
    # diagonal covariances: sum of (sqrt(a) - sqrt(b))^2 plus the mean term
    d1, d2 = rng.random(6) + 0.1, rng.random(6) + 0.1
    m2 = mu + 1.5
    expected = np.sum((mu - m2) ** 2) + np.sum((np.sqrt(d1) - np.sqrt(d2)) ** 2)
    assert frechet_distance(mu, np.diag(d1), m2, np.diag(d2)) == pytest.approx(expected, rel=1e-9)
    # 1-D: (mu1 - mu2)^2 + (s1 - s2)^2 with s the standard deviations
    assert frechet_distance([0.0], [[4.0]], [1.0], [[1.0]]) == pytest.approx(1.0 + 1.0)
    # a non-commuting pair, against a brute-force sqrtm of S1 S2 via eigenvalues
    b = rng.standard_normal((6, 6))
    s2 = b @ b.T
    ev = np.linalg.eigvals(s @ s2)
    brute = np.trace(s) + np.trace(s2) - 2 * np.sum(np.sqrt(np.abs(ev.real)))
    assert frechet_distance(mu, s, mu, s2) == pytest.approx(brute, rel=1e-8)
    # singular covariances are fine and the result is never negative
    z = np.zeros((6, 6))
    assert frechet_distance(mu, z, mu, z) == 0.0
    assert frechet_distance(mu, np.outer(mu, mu), mu, np.outer(mu, mu)) >= 0.0
    with pytest.raises(ValueError):
        frechet_distance(mu, s, mu[:3], s[:3, :3])


def test_beat_align_dance_rewards_motion_on_the_beat() -> None:
    beats = np.arange(0.5, 9.5, 0.5)
    pos = mb.beat_arms(300, FPS, beats)
    on_beat = beat_align_dance(pos, beats, FPS)
    shifted = beat_align_dance(pos, beats + 0.23, FPS)
    off_tempo = beat_align_dance(mb.beat_arms(300, FPS, np.arange(0.5, 9.5, 0.37)), beats, FPS)
    assert on_beat > 0.8
    assert shifted < 0.3 and off_tempo < on_beat - 0.2
    # the deceleration peaks sit on (or next to) the beat frames
    peaks = motion_beats_dance(pos) / FPS
    assert np.median([np.min(np.abs(peaks - b)) for b in beats]) <= 1.5 / FPS
    assert np.isnan(beat_align_dance(pos, [], FPS))
    frozen = np.repeat(pos[:1], 300, axis=0)
    assert beat_align_dance(frozen, beats, FPS) == 0.0


def test_beat_align_gesture_rewards_pauses_on_onsets() -> None:
    onsets = np.array([0.6, 1.3, 1.7, 2.6, 3.1, 4.0, 4.4, 5.5, 6.1, 7.0, 7.8, 8.5])
    pos = mb.beat_arms(300, FPS, onsets)
    good = beat_align_gesture(pos, onsets, FPS)
    shifted = beat_align_gesture(pos, onsets + 0.2, FPS)
    frozen = beat_align_gesture(np.repeat(pos[:1], 300, axis=0), onsets, FPS)
    assert good > 0.7
    assert good > shifted + 0.3
    assert frozen == 0.0
    # (shuffled frames are not "bad" for BA_G: jitter puts a speed minimum every few
    # frames, the inflation the paper notes for its no-corruption ablation)
    assert np.isnan(beat_align_gesture(pos, [], FPS))


def test_fid_separates_real_from_broken_motion() -> None:
    beats = np.arange(0.5, 19.5, 0.5)
    ref = [mb.beat_arms(600, FPS, beats + 0.05 * s, seed=s) for s in range(3)]
    same_kind = [mb.beat_arms(600, FPS, beats + 0.11, seed=7)]
    frozen = [np.repeat(ref[0][:1], 600, axis=0)]
    rng = np.random.default_rng(0)
    shuffled = [ref[0][rng.permutation(600)]]
    assert fid_k(same_kind, ref, FPS) < 0.2 * fid_k(frozen, ref, FPS)
    assert fid_k(same_kind, ref, FPS) < 0.2 * fid_k(shuffled, ref, FPS)
    assert fid_k(ref, ref, FPS) == pytest.approx(0.0, abs=1e-6)


def _gesturing(seed: int, n: int = 450) -> np.ndarray:
    # hands go up, out and down on a random schedule
    rng = np.random.default_rng(seed)
    schedule = rng.integers(0, 3, size=n // 15 + 1)

    def pose(q: np.ndarray, t: float) -> None:
        mb.arms_down(q)
        kind = schedule[int(t * FPS) // 15]
        if kind == 1:
            mb.arm(q, "left", (0.2, 1, 0), (0, 1, 0))
        elif kind == 2:
            mb.arm(q, "right", (-1, 0, 0.3), (-1, 0, 0.3))

    return _positions(mb.clip(n, pose))


def test_fid_g_separates_varied_from_frozen_poses() -> None:
    ref = [_gesturing(s) for s in range(3)]
    similar = [_gesturing(11)]
    frozen = [np.repeat(ref[0][:1], 450, axis=0)]
    assert fid_g(similar, ref) < 0.3 * fid_g(frozen, ref)


def test_feature_shapes() -> None:
    pos = _positions(mb.clip(40, mb.idle))
    assert kinetic_features(pos, FPS).shape == (66,)
    g = geometric_features(pos)
    assert g.shape == (len(GEOMETRIC_FEATURE_NAMES),)
    names = dict(zip(GEOMETRIC_FEATURE_NAMES, g, strict=True))
    assert names["left_hand_below_hips"] == 1.0 and names["left_hand_above_head"] == 0.0
    # kinetic energy of a still pose is zero
    assert np.allclose(kinetic_features(pos, FPS), 0.0)


def test_geometric_features_are_heading_invariant() -> None:
    def raise_left(q: np.ndarray, t: float) -> None:
        mb.arms_down(q)
        mb.arm(q, "left", (0.2, 1, 0), (0, 1, 0))

    a = geometric_features(_positions(mb.clip(10, raise_left)))
    b = geometric_features(_positions(mb.clip(10, raise_left, heading=2.1)))
    assert np.array_equal(a, b)
    assert a[GEOMETRIC_FEATURE_NAMES.index("left_hand_above_head")] == 1.0


def test_l1_diversity_and_idleness() -> None:
    beats = np.arange(0.5, 9.5, 0.5)
    moving = mb.beat_arms(300, FPS, beats)
    frozen = np.repeat(moving[:1], 300, axis=0)
    assert l1_diversity(frozen) == pytest.approx(0.0, abs=1e-12)
    assert l1_diversity(moving) > 0.5
    # walking in a straight line does not count as diversity (root translation removed)
    walking = frozen + np.linspace(0, 3, 300)[:, None, None] * np.array([1.0, 0.0, 0.0])
    assert l1_diversity(walking) == pytest.approx(0.0, abs=1e-9)
    assert idleness(frozen, FPS) == pytest.approx(0.0, abs=1e-12)
    assert idleness(moving, FPS) > 0.05
    mask = np.zeros(300, dtype=bool)
    assert np.isnan(idleness(moving, FPS, mask))
    with pytest.raises(ValueError):
        idleness(moving, FPS, mask[:10])


def test_silent_frames() -> None:
    sr = 24000
    audio = np.zeros(sr * 2)
    audio[sr:] = 0.3 * np.sin(np.arange(sr) * 0.1)
    silent = silent_frames(audio, sr, 60)
    assert silent[:29].all() and not silent[31:].any()
