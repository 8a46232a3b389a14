"""Listening (issue 18, item 3): while the user talks, small nods and calm hands; not
while the avatar talks itself.

`MotionClient` sends the ``listen`` exemplar on the steps in which the user speaks and
the agent is quiet (`MotionClient.user_speaking`). The measure streams the same way: per
seed, ``SPEAK`` s of the avatar's own speech, ``LISTEN`` s of silence with the exemplar
sent (the user's turn: the avatar hears nothing of it), then ``SPEAK`` s of speech again;
and the same streams without the exemplar (what the avatar did before: stand there).
Per stretch, after ``SETTLE`` s: nods per 4 s (`count_nods`) and wrist speed, next to
the ground truth's idle, speech and listening clips.

    python -m echoagent.eval.generator --listening-clips 12
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, LISTEN_EXEMPLAR, LISTEN_GUIDANCE, SAMPLES_PER_STEP
from echoagent.generator.base import Control
from echoagent.motion.clip import MotionClip

if TYPE_CHECKING:
    from echoagent.eval.actions import Pose

F64 = npt.NDArray[np.float64]

SPEAK = 4.0  # seconds of the avatar's own speech before and after the user's turn
LISTEN = 8.0  # seconds of the user's turn
SETTLE = 1.0  # seconds left out at the start of each stretch (the switch itself)
NOD_DEGREES = 4.0  # a nod: the head dips at least this far and comes back as far
NOD_SECONDS = 0.8  # ... within this long (at half its depth)
SEED_BASE = 9_700_000  # held out: corpus seeds are drawn far from here


def _pose(clip: MotionClip) -> Pose:
    """What the action detectors read: FK once, positions in the heading frame."""
    from echoagent.eval.actions import _make_pose, _prepare

    pos, glob, rate = _prepare(clip, None, None)
    return _make_pose(pos, rate, glob)


def head_pitch(clip: MotionClip) -> F64:
    """The head's world pitch per frame, degrees (negative = looking down)."""
    return np.degrees(_pose(clip).head_pitch)


def count_nods(pitch_deg: npt.ArrayLike, fps: float = FPS, degrees: float = NOD_DEGREES,
               seconds: float = NOD_SECONDS) -> int:
    """Nods in a head-pitch curve (degrees): dips at least ``degrees`` below the highest
    level on both sides, down and back up within ``seconds`` (measured between the two
    crossings of half the dip's depth, so the flat stretches around it do not count).
    Turning points are found with ``degrees`` of hysteresis on a 3-frame average: jitter
    and slow drifts make none."""
    p = np.asarray(pitch_deg, dtype=np.float64).reshape(-1)
    if p.size < 3:
        return 0
    x = np.convolve(p, np.ones(3) / 3, mode="valid")
    turns: list[int] = []  # frames of alternating maxima and minima, a maximum first
    rising = True
    extreme_i, extreme_v = 0, x[0]
    for i, v in enumerate(x):
        if (v > extreme_v) if rising else (v < extreme_v):
            extreme_i, extreme_v = i, v
        elif abs(v - extreme_v) >= degrees:
            turns.append(extreme_i)
            rising, extreme_i, extreme_v = not rising, i, v
    if rising and turns:  # climbing since the last minimum: the clip ends on its top
        turns.append(extreme_i)
    nods = 0
    for k in range(1, len(turns) - 1, 2):  # minima sit at odd places
        lo = turns[k]
        half = x[lo] + 0.5 * (min(x[turns[k - 1]], x[turns[k + 1]]) - x[lo])
        down = lo
        while down > turns[k - 1] and x[down] < half:
            down -= 1
        up = lo
        while up < turns[k + 1] and x[up] < half:
            up += 1
        nods += (up - down) / fps <= seconds
    return nods


def _wrist_speed(pose: Pose) -> float:
    if pose.n < 2:
        return 0.0
    w = np.stack([pose.j("leftHand"), pose.j("rightHand")], axis=1)
    return float(np.linalg.norm(np.diff(w, axis=0), axis=-1).mean() * pose.fps * 100.0)


def wrist_speed(clip: MotionClip) -> float:
    """Mean speed of the two wrists (hand joints), cm/s, in the body's heading frame."""
    return _wrist_speed(_pose(clip))


def stretch_stats(clips: list[MotionClip]) -> dict[str, float]:
    """Nods per 4 s and wrist speed (cm/s), averaged over clips."""
    poses = [_pose(c) for c in clips]
    nods = [count_nods(np.degrees(p.head_pitch), p.fps) / (p.n / p.fps) * 4.0 for p in poses]
    return {"nods_per_4s": float(np.mean(nods)),
            "wrist_cm_s": float(np.mean([_wrist_speed(p) for p in poses]))}


def listening_streams(n: int) -> list[tuple[np.ndarray, tuple[int, int]]]:
    """Per seed: (audio, (first, last) step of the user's turn): speech, silence, speech."""
    from echoagent.corpus import generate_clip

    out = []
    speak, listen = (int(round(s * FPS / 8)) for s in (SPEAK, LISTEN))
    for i in range(n):
        voice = generate_clip("speech", SEED_BASE + i, seconds=2 * SPEAK + 1.0).audio
        a = voice[: speak * SAMPLES_PER_STEP]
        b = voice[speak * SAMPLES_PER_STEP : 2 * speak * SAMPLES_PER_STEP]
        quiet = np.zeros(listen * SAMPLES_PER_STEP, dtype=np.float32)
        out.append((np.concatenate([a, quiet, b]).astype(np.float32), (speak, speak + listen)))
    return out


def listening_rows(engine: Any, generate: Callable[..., list[MotionClip]], spec: Any,
                   n: int) -> dict[str, dict[str, float]]:
    """The model's listening, no-control and speaking stretches, and the ground truth's
    idle, speech and listening clips: nods per 4 s and wrist speed."""
    from echoagent.corpus import generate_clip
    from echoagent.motion.exemplars import load_exemplar

    streams = listening_streams(n)
    ex = engine.encode_exemplar("listen", load_exemplar(LISTEN_EXEMPLAR))
    skip = int(round(SETTLE * FPS))
    listen = Control(exemplar=ex, guidance=LISTEN_GUIDANCE)  # as `MotionClient` sends it

    def ctl(turn: tuple[int, int]) -> Callable[[int], Control | None]:
        return lambda i: listen if turn[0] <= i < turn[1] else None

    def cut(clips: list[MotionClip], lo: int, hi: int) -> list[MotionClip]:
        return [c.slice(lo * 8 + skip, hi * 8) for c in clips]

    seeds = list(range(n))
    audios = [a for a, _ in streams]
    lo, hi = streams[0][1]
    end = len(audios[0]) // SAMPLES_PER_STEP
    with_ctl = generate(engine, audios, seeds, spec, [ctl(t) for _, t in streams])
    without = generate(engine, audios, seeds, spec)
    rows = {
        "model, user talking (listen sent)": stretch_stats(cut(with_ctl, lo, hi)),
        "model, user talking (nothing sent)": stretch_stats(cut(without, lo, hi)),
        "model, speaking after listening": stretch_stats(cut(with_ctl, hi, end)),
        "model, speaking before (no listening yet)": stretch_stats(cut(with_ctl, 0, lo)),
    }
    gt_listen = []
    for i in range(n):
        c = generate_clip("action_episode", SEED_BASE + 50_000 + i, seconds=12.0,
                          action="listen", audio="idle", exclude_actions=())
        a, b = c.meta["action_start_frame"], c.meta["action_end_frame"]
        gt_listen.append(c.motion.slice(a + skip, b))
    rows["ground truth, listening"] = stretch_stats(gt_listen)
    for kind in ("idle", "speech"):
        rows[f"ground truth, {kind}"] = stretch_stats(
            [generate_clip(kind, SEED_BASE + 60_000 + i, seconds=12.0).motion for i in range(n)])
    return rows


def barge_in_controls(engine: Any, metas: list[dict[str, Any]]
                      ) -> list[Callable[[int], Control | None]]:
    """Per held-out ``turns`` clip: the `listen` exemplar on the steps of each silence
    that follows a speech cut, as `MotionClient` sends it when the cut is a barge-in
    (the user talks over the silence), from the first step after the cut."""
    from echoagent.motion.exemplars import load_exemplar

    listen = Control(exemplar=engine.encode_exemplar("listen", load_exemplar(LISTEN_EXEMPLAR)),
                     guidance=LISTEN_GUIDANCE)
    out = []
    for meta in metas:
        spans = []
        stretches = meta.get("stretches", [])
        for (kind, _t0, cut), nxt in zip(stretches, stretches[1:], strict=False):
            if kind == "speech" and nxt[0] == "silence":
                spans.append((int(np.ceil(cut * FPS / 8)), int(nxt[2] * FPS // 8)))

        def ctl(i: int, spans: list[tuple[int, int]] = spans) -> Control | None:
            return listen if any(a <= i < b for a, b in spans) else None

        out.append(ctl)
    return out


__all__ = ["barge_in_controls", "count_nods", "head_pitch", "listening_rows",
           "listening_streams", "stretch_stats", "wrist_speed"]
