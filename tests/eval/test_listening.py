"""The listening measure: the nod counter and the streams it runs."""

from __future__ import annotations

import numpy as np

from echoagent.constants import FPS, SAMPLES_PER_STEP
from echoagent.corpus import generate_clip
from echoagent.eval.listening import (
    LISTEN,
    SPEAK,
    count_nods,
    head_pitch,
    listening_streams,
    stretch_stats,
)
from echoagent.motion.exemplars import load_exemplar


def dips(times: list[float], depth: float, width: float, seconds: float = 6.0) -> np.ndarray:
    t = np.arange(int(seconds * FPS)) / FPS
    x = np.full_like(t, -3.0)
    for t0 in times:
        ph = np.clip((t - t0) / width, 0.0, 1.0)
        x -= depth * np.sin(np.pi * ph) ** 2
    return x


def test_nods_are_quick_dips_of_the_head() -> None:
    assert count_nods(dips([0.5, 2.0, 3.5], depth=8.0, width=0.45)) == 3
    assert count_nods(dips([0.5, 2.0], depth=3.0, width=0.45)) == 0  # too small
    assert count_nods(dips([1.0], depth=12.0, width=3.0)) == 0  # looking down and up: slow
    rng = np.random.default_rng(0)
    assert count_nods(-3.0 + rng.normal(0.0, 0.8, 300)) == 0  # jitter
    assert count_nods(np.linspace(0.0, -30.0, 300)) == 0  # a drift
    assert count_nods(dips([5.7], depth=8.0, width=0.45)) == 0  # cut off by the clip's end
    assert count_nods([]) == 0


def test_the_corpus_listens_with_nods_and_calm_hands() -> None:
    listen, idle, speech = [], [], []
    for i in range(3):
        c = generate_clip("action_episode", 70 + i, seconds=12.0, action="listen", audio="idle",
                          exclude_actions=())
        assert c.meta["audio"] == "idle" and not np.abs(c.audio).max() > 0.05  # room tone
        listen.append(c.motion.slice(c.meta["action_start_frame"] + FPS,
                                     c.meta["action_end_frame"]))
        idle.append(generate_clip("idle", 80 + i, seconds=8.0).motion)
        speech.append(generate_clip("speech", 90 + i, seconds=8.0, voice="babble").motion)
    lis, idl, spk = stretch_stats(listen), stretch_stats(idle), stretch_stats(speech)
    assert lis["nods_per_4s"] >= 1.0 and idl["nods_per_4s"] == 0.0
    assert lis["wrist_cm_s"] <= 1.5 * idl["wrist_cm_s"] < spk["wrist_cm_s"] / 4
    assert count_nods(head_pitch(load_exemplar("builtin:listen"))) >= 2  # in its 3 s


def test_streams_speak_then_listen_then_speak() -> None:
    (audio, (lo, hi)), = listening_streams(1)
    steps = audio.reshape(-1, SAMPLES_PER_STEP)
    assert (lo, hi) == (round(SPEAK * FPS / 8), round((SPEAK + LISTEN) * FPS / 8))
    loud = np.abs(steps).max(axis=1) > 0.05
    assert loud[:lo].mean() > 0.5 and loud[hi:].mean() > 0.5 and not loud[lo:hi].any()
