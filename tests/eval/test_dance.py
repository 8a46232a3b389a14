"""echoagent.eval.dance: the dance detector and the confusing kinds of speech."""

from __future__ import annotations

import numpy as np

from echoagent.constants import SAMPLE_RATE
from echoagent.corpus import generate_clip
from echoagent.eval.dance import VARIANTS, dance_features, is_dancing, speech_variants
from echoagent.motion.fk import forward_kinematics


def _pos(kind: str, seed: int):  # type: ignore[no-untyped-def]
    c = generate_clip(kind, seed, seconds=10.0)
    return forward_kinematics(c.motion.root_pos, c.motion.rotations)


def test_the_detector_fires_on_dance_not_on_talking_or_idling() -> None:
    assert all(is_dancing(_pos("music", 8_100_000 + i)) for i in range(6))
    assert not any(is_dancing(_pos(k, 8_200_000 + i)) for k in ("speech", "idle") for i in range(6))


def test_a_bounce_at_a_dance_tempo_is_dancing_and_a_slow_sway_is_not() -> None:
    t = np.arange(300) / 30.0
    still = _pos("idle", 8_300_000)
    bounce, sway = still.copy(), still.copy()
    legs = slice(0, 9)  # hips and legs lead the index order
    bounce[:, legs, 1] += (0.05 * np.cos(2 * np.pi * 2.0 * t))[:, None]  # 120 bpm knee bounce
    sway[:, legs, 0] += (0.10 * np.sin(2 * np.pi * 0.25 * t))[:, None]
    sway[:, legs, 1] += (0.02 * np.sin(2 * np.pi * 0.25 * t))[:, None]
    assert is_dancing(bounce) and not is_dancing(sway) and not is_dancing(still)
    assert dance_features(bounce).periodicity > 0.9


def test_speech_variants_are_speech_of_the_given_length_and_differ() -> None:
    v = speech_variants(6.0, seed=1)
    assert list(v) == list(VARIANTS)
    for audio in v.values():
        assert audio.dtype == np.float32 and audio.size == 6 * SAMPLE_RATE
        assert float(np.sqrt(np.mean(audio**2))) > 0.01 and np.abs(audio).max() <= 1.0
    assert len({a.tobytes() for a in v.values()}) == len(VARIANTS)
    assert np.array_equal(speech_variants(6.0, seed=1)["fast"], v["fast"])  # seeded
