"""Per-domain measures and clean stops (issue 18's items 1 and 2).

* `domain_rows`: FID_k / FID_g against the ground truth of the same domain, and the body's
  joint speed, gesture space (wrist height above the hips, wrist distance in front of the
  chest) and hip bounce per domain, so a model that is right on average but wrong in every
  domain shows; and its jolts: the share of frames whose largest body-joint acceleration
  exceeds the same domain's ground-truth 99th percentile (the ground truth's own share is
  1 % by construction), which counts the pops a viewer sees.
* `stop_rows`: held-out ``turns`` clips (speech and music cut abruptly, then silence). For
  every cut followed by at least ``after_s`` of silence: the largest joint acceleration in
  the second after the cut (against the ground truth's 99th percentile over the same
  clips) and the time until the body's speed is back at idle level (1.25x the ground
  truth's mean speed on idle clips, smoothed over 0.2 s).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLES_PER_STEP

F64 = npt.NDArray[np.float64]
IDLE_FACTOR = 1.25  # idle level: this times the ground truth's mean idle-clip speed


@dataclass(frozen=True)
class DomainStats:
    fid_k: float
    fid_g: float
    speed_cm_s: float
    wrist_height_cm: float
    wrist_forward_cm: float
    hip_bounce_cm: float  # std of the hips' height
    jolt_share: float  # frames over the domain's ground-truth p99 acceleration


def _body(pos: F64) -> F64:
    from echoagent.eval.geometry import BODY_JOINTS

    return pos[:, BODY_JOINTS]


def _space(pos: F64) -> tuple[float, float, float]:
    """Gesture space (cm) and hip bounce: the std of the hips' height (cm)."""
    from echoagent.eval.geometry import gesture_space
    from echoagent.motion.skeleton import JOINT_INDEX as J

    height, forward = gesture_space(pos)
    return height, forward, 100.0 * float(pos[:, J["hips"], 1].std())


def domain_rows(gen: Sequence[F64], gt: Sequence[F64], kinds: Sequence[str],
                references: dict[str, Sequence[F64 | None]] | None = None
                ) -> dict[str, dict[str, DomainStats]]:
    """{kind: {"model": stats, "ground truth": stats, **references}} over clips' joint
    positions. A reference (another ground truth of the same clips, e.g. causal gestures)
    gets a row in each domain where it has every clip; FID and jolts are against ``gt``."""
    from echoagent.eval import fid_g, fid_k, idleness

    out: dict[str, dict[str, DomainStats]] = {}
    for kind in sorted(set(kinds)):
        idx = [i for i, k in enumerate(kinds) if k == kind]
        p99 = float(np.percentile(np.concatenate([_acceleration(gt[i]) for i in idx]), 99))
        sets: dict[str, Sequence[F64 | None]] = {"model": gen, "ground truth": gt}
        sets.update({name: ref for name, ref in (references or {}).items()
                     if all(ref[i] is not None for i in idx)})
        rows = {}
        for name, clips in sets.items():
            sel = [c for c in (clips[i] for i in idx) if c is not None]
            space = np.array([_space(p) for p in sel]).mean(axis=0)
            acc = np.concatenate([_acceleration(p) for p in sel])
            rows[name] = DomainStats(
                fid_k=fid_k(sel, [gt[i] for i in idx], norm=list(gt)),
                fid_g=fid_g(sel, [gt[i] for i in idx], norm=list(gt)),
                speed_cm_s=100.0 * float(np.mean([idleness(p) for p in sel])),
                wrist_height_cm=float(space[0]), wrist_forward_cm=float(space[1]),
                hip_bounce_cm=float(space[2]),
                jolt_share=float(np.mean(acc > p99)))
        out[kind] = rows
    return out


# --- clean stops ------------------------------------------------------------------------


@dataclass(frozen=True)
class StopEvent:
    kind: str  # what was cut: "speech" or "music"
    frame: int  # the cut, in motion frames


def stop_events(meta: dict[str, Any], n_frames: int, after_s: float = 1.0) -> list[StopEvent]:
    """Cuts of a ``turns`` clip followed by at least ``after_s`` of silence."""
    out = []
    stretches = meta.get("stretches", [])
    for (kind, _t0, cut), nxt in zip(stretches, stretches[1:], strict=False):
        if kind != "silence" and nxt[0] == "silence" and nxt[2] - cut >= after_s:
            frame = int(round(cut * FPS))
            if frame + int(after_s * FPS) <= n_frames:
                out.append(StopEvent(kind, frame))
    return out


def _acceleration(pos: F64) -> F64:
    """Per frame, the largest body-joint acceleration (m/s^2): (T,)."""
    body = _body(pos)
    acc = np.zeros(body.shape[0])
    if body.shape[0] >= 3:
        a = np.linalg.norm(np.diff(body, n=2, axis=0), axis=-1) * FPS * FPS
        acc[1:-1] = a.max(axis=1)
    return acc


def _smoothed_speed(pos: F64) -> F64:
    from echoagent.eval.geometry import BODY_JOINTS, joint_speeds

    speed = joint_speeds(pos, FPS)[:, BODY_JOINTS].mean(axis=1)
    k = max(1, int(round(0.2 * FPS)))
    return np.convolve(speed, np.ones(k) / k, mode="same")


def time_to_idle(pos: F64, frame: int, level: float, horizon: int) -> float:
    """Seconds from ``frame`` until the smoothed speed is at most ``level`` (inf: never
    within ``horizon`` frames)."""
    s = _smoothed_speed(pos)[frame : frame + horizon]
    below = np.flatnonzero(s <= level)
    return float(below[0]) / FPS if below.size else float("inf")


def stop_rows(gen: Sequence[F64], gt: Sequence[F64], metas: Sequence[dict[str, Any]],
              idle_speed: float, after_s: float = 1.0) -> dict[str, dict[str, float]]:
    """Per cut kind and row ("model", "ground truth"): the share of stops whose largest
    acceleration in the next ``after_s`` stays under the ground truth's 99th percentile,
    the median of that largest acceleration, and the median and share-within-0.6 s of
    the time to idle. ``idle_speed``: the ground truth's mean speed on idle clips (m/s)."""
    p99 = float(np.percentile(np.concatenate([_acceleration(p) for p in gt]), 99))
    level = IDLE_FACTOR * idle_speed
    horizon = int(round(after_s * FPS))
    out: dict[str, dict[str, float]] = {}
    for kind in ("speech", "music"):
        for name, clips in (("model", gen), ("ground truth", gt)):
            peaks, idle = [], []
            for pos, meta in zip(clips, metas, strict=True):
                acc = _acceleration(pos)
                for ev in stop_events(meta, pos.shape[0], after_s):
                    if ev.kind == kind:
                        # from the first frame whose stencil lies wholly after the cut
                        peaks.append(float(acc[ev.frame + 1 : ev.frame + horizon].max()))
                        idle.append(time_to_idle(pos, ev.frame, level, horizon))
            if not peaks:
                continue
            out[f"{kind}, {name}"] = {
                "stops": float(len(peaks)),
                "under_gt_p99": float(np.mean(np.array(peaks) <= p99)),
                "peak_acc_median": float(np.median(peaks)),
                "gt_p99": p99,
                "idle_s_median": float(np.median(idle)),
                "idle_within_0_6": float(np.mean(np.array(idle) <= 0.6)),
            }
    return out


def heldout_turns(n: int, seconds: float, seed_base: int) -> list[Any]:
    """Held-out ``turns`` clips cut to whole steps."""
    from echoagent.corpus import generate_clip

    out = []
    for i in range(n):
        c = generate_clip("turns", seed_base + i, seconds=seconds)
        steps = c.motion.num_frames // 8
        out.append((c.audio[: steps * SAMPLES_PER_STEP], c.motion.slice(0, steps * 8), c.meta))
    return out

