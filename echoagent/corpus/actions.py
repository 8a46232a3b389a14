"""The action families: every built-in action and a wider set of procedural gestures and
postures, each a seeded generator of variations.

An action is a layer applied to `Channels` between `t0` and `t1` (seconds). Gestures
blend toward their key poses under a smooth envelope and let go again; postures ramp in
at `t0` and hold until the end of the clip (a mood persists until replaced). Variations
(amplitude, timing, speed, repetitions, small pose offsets) come from the seed; the
handedness and the shape of each action never change, so any two variations of one
family show the same action.

Hand placements (hand to chin, to the heart, clapping) are solved with a small numeric
arm IK (`solve_arm`) in the upper-chest frame, so contacts land where they should on
this skeleton.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
import numpy.typing as npt

from echoagent.motion.skeleton import JOINT_INDEX, OFFSETS

from . import _quat as Q
from ._layers import D, envelope, hand_shape, noise, smoothstep
from ._pose import FINGERS, REST, Channels

F64 = npt.NDArray[np.float64]

Apply = Callable[[Channels, np.random.Generator, float, float], None]


@dataclass(frozen=True)
class ActionFamily:
    """One action: `kind` is "gesture" (done, then over) or "posture" (held until
    replaced); `builtin` marks the twelve actions of the built-in library."""

    name: str
    kind: Literal["gesture", "posture"]
    builtin: bool
    description: str
    seconds: tuple[float, float]  # how long one performance takes
    apply: Apply
    # What an episode of it hears (None: mostly speech, as `generate_clip` draws it).
    episode_audio: Literal["speech", "music", "idle"] | None = None


# --- arm IK -----------------------------------------------------------------------------

_J = JOINT_INDEX
_CLAV = OFFSETS[_J["leftShoulder"]]  # upperChest -> shoulder
_UA = OFFSETS[_J["leftUpperArm"]]  # shoulder -> upper arm
_LA = OFFSETS[_J["leftLowerArm"]]
_HA = OFFSETS[_J["leftHand"]]


def _arm_points(p: F64, end: F64, shrug: float = 0.0, protract: float = 0.0
                ) -> tuple[F64, F64]:
    """(hand point `end`, elbow) of the left arm in the upper-chest frame, for a batch of
    params p (B, 6) = (flex, abd, twist, bend, pron, wrist_flex)."""
    flex, abd, twist, bend, pron, wflex = p.T
    qc = Q.mul(Q.rz(shrug), Q.ry(-protract))
    g1 = Q.mul(qc, Q.mul(Q.mul(Q.rx(-flex), Q.rz(abd)), Q.rx(twist)))
    g2 = Q.mul(g1, Q.mul(Q.ry(-bend), Q.rx(pron)))
    g3 = Q.mul(g2, Q.rz(-wflex))
    shoulder = _CLAV + Q.rotate(qc, _UA)
    elbow = shoulder + Q.rotate(g1, np.broadcast_to(_LA, (len(p), 3)))
    hand = elbow + Q.rotate(g2, np.broadcast_to(_HA, (len(p), 3)))
    return hand + Q.rotate(g3, np.broadcast_to(end, (len(p), 3))), elbow


def _arm_point(p: F64, end: F64, shrug: float = 0.0, protract: float = 0.0) -> F64:
    """One parameter vector's hand point (see `_arm_points`)."""
    return _arm_points(np.asarray(p, dtype=np.float64)[None], end, shrug, protract)[0][0]


@lru_cache(maxsize=512)
def _solve_cached(target: tuple[float, float, float], init: tuple[float, ...],
                  end: tuple[float, float, float], shrug: float, protract: float) -> tuple[float, ...]:
    tgt = np.array(target)
    e = np.array(end)
    p = np.array(init, dtype=np.float64)
    p0 = p.copy()
    lo = np.radians([-60, -95, -90, 0, -90, -60])
    hi = np.radians([170, 95, 90, 150, 120, 70])

    def costs(x: F64) -> F64:
        hand, elbow = _arm_points(x, e, shrug, protract)
        d = hand - tgt
        # People keep the elbow low: a mild pull down on it picks the natural swivel.
        return np.sum(d * d, axis=1) + 2e-4 * np.sum((x - p0) ** 2, axis=1) + 0.006 * elbow[:, 1]

    best = float(costs(p[None])[0])
    # Coordinate search over the four arm joints (forearm roll and wrist stay at init),
    # all eight candidate moves evaluated as one batch.
    moves = np.zeros((8, 6))
    for k in range(4):
        moves[2 * k, k], moves[2 * k + 1, k] = 1.0, -1.0
    step = np.radians(16.0)
    while step > np.radians(0.4):
        cand = np.clip(p[None] + step * moves, lo, hi)
        c = costs(cand)
        i = int(np.argmin(c))
        if c[i] < best:
            best, p = float(c[i]), cand[i]
        else:
            step *= 0.5
    return tuple(float(v) for v in p)


def solve_arm(target: F64 | tuple[float, float, float], init: dict[str, float],
              end: tuple[float, float, float] = (0.0, 0.0, 0.0),
              shrug: float = 0.0, protract: float = 0.0) -> dict[str, float]:
    """Arm angles (left-arm convention) that put hand point `end` at `target`, given in
    the upper-chest frame with +X = the arm's own side. `init` seeds the solve (and
    keeps the elbow where a person would put it)."""
    keys = ("arm_flex", "arm_abd", "arm_twist", "elbow", "pron", "wrist_flex")
    x0 = tuple(float(init.get(k, REST.get(k, 0.0))) for k in keys)
    tgt = tuple(round(float(v), 3) for v in target)
    sol = _solve_cached(tgt, tuple(round(v, 3) for v in x0), end, round(shrug, 3),
                        round(protract, 3))
    return dict(zip(keys, sol, strict=True))


# Landmarks in the upper-chest frame (left side +X), for the rest skeleton.
CHIN = (0.0, 0.185, 0.10)
MOUTH = (0.0, 0.225, 0.11)
FOREHEAD = (0.04, 0.33, 0.10)
HEAD_TOP = (0.03, 0.42, 0.0)
HEART = (0.08, 0.0, 0.13)
EAR = (0.10, 0.24, -0.03)
CHEST_FRONT = (0.0, 0.0, 0.25)
KNUCKLES = (0.09, 0.0, 0.0)  # middle knuckles, hand frame (left)


# --- building blocks ----------------------------------------------------------------------


def _blend_pose(ch: Channels, w: F64, side: str, pose: dict[str, float]) -> None:
    for k, v in pose.items():
        ch.blend(f"{side}_{k}", v, w)


def _gesture_env(ch: Channels, rng: np.random.Generator, t0: float, t1: float,
                 attack: tuple[float, float] = (0.35, 0.55),
                 release: tuple[float, float] = (0.4, 0.6)) -> F64:
    att = rng.uniform(*attack)
    rel = rng.uniform(*release)
    return envelope(ch.t, t0, max(t0 + att, t1 - rel), att, rel)


def _posture_env(ch: Channels, rng: np.random.Generator, t0: float) -> F64:
    return smoothstep((ch.t - t0) / rng.uniform(0.5, 0.8))


def _keys(t: F64, times: list[float], values: list[float]) -> F64:
    """A smooth curve through keyframes (smoothstep between neighbours)."""
    out = np.full_like(t, values[0])
    for k in range(1, len(times)):
        s = smoothstep((t - times[k - 1]) / max(times[k] - times[k - 1], 1e-3))
        out = out + (values[k] - values[k - 1]) * s
    return out


def _own_head(ch: Channels, w: F64) -> None:
    """The action takes over the head: glances and idle head turns fade out under `w`."""
    for k in ("head_yaw", "neck_yaw", "head_pitch", "neck_pitch"):
        ch.blend(k, 0.0, w)


def _side_sign(side: str) -> float:
    return 1.0 if side == "l" else -1.0  # +X is the character's left


# --- built-in gestures --------------------------------------------------------------------


def _raise(sides: tuple[str, ...]) -> Apply:
    def apply(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
        w = _gesture_env(ch, rng, t0, t1, (0.45, 0.65), (0.5, 0.7))
        a = rng.uniform(0.9, 1.05)
        for s in sides:
            # Up through the front (flexion), a little out to the side: never straight out
            # sideways on the way, which would read as pointing.
            _blend_pose(ch, w, s, {
                "arm_abd": -rng.uniform(58, 68) * D, "arm_flex": rng.uniform(158, 168) * D * a,
                "arm_twist": rng.uniform(-10, 10) * D, "elbow": rng.uniform(6, 18) * D,
                "pron": rng.uniform(-15, 15) * D, "wrist_flex": rng.uniform(-10, 5) * D,
            })
            hand_shape(ch, w, s, "open")
            ch.add(f"{s}_shrug", w * rng.uniform(6, 12) * D)
            ch.add(f"{s}_arm_abd", w * noise(rng, ch.t, 0.5, 2.5 * D))
        if len(sides) == 1:
            sgn = _side_sign(sides[0])
            ch.add("spine_roll", w * sgn * rng.uniform(2, 5) * D)  # lean away a little
            ch.add("head_yaw", w * sgn * rng.uniform(3, 10) * D)
        ch.add("head_pitch", -w * rng.uniform(3, 9) * D)
    return apply


def _point(side: str) -> Apply:
    def apply(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
        w = _gesture_env(ch, rng, t0, t1, (0.35, 0.5))
        sgn = _side_sign(side)
        _blend_pose(ch, w, side, {
            "arm_abd": rng.uniform(-4, 6) * D, "arm_flex": rng.uniform(8, 22) * D,
            "arm_twist": 0.0, "elbow": rng.uniform(2, 10) * D, "pron": rng.uniform(-10, 10) * D,
            "wrist_flex": rng.uniform(-8, 2) * D, "wrist_dev": 0.0,
        })
        hand_shape(ch, w, side, "point")
        # Emphasis: one or two small pushes along the point.
        n = int(rng.integers(1, 3))
        for k in range(n):
            c = t0 + (0.55 + 0.35 * k) * (t1 - t0) / (n + 0.6)
            ch.add(f"{side}_elbow", -w * 6 * D * np.exp(-0.5 * ((ch.t - c) / 0.08) ** 2))
        look = rng.uniform(25, 40) * D * sgn
        ch.add("head_yaw", w * look * 0.6)
        ch.add("neck_yaw", w * look * 0.4)
        ch.add("upper_yaw", w * sgn * rng.uniform(6, 12) * D)
        ch.add("spine_roll", -w * sgn * rng.uniform(1, 3) * D)
    return apply


def _look_around(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    dur = t1 - t0
    _own_head(ch, envelope(ch.t, t0, t1, 0.25, 0.3))
    amp = rng.uniform(50, 68) * D
    amp2 = rng.uniform(50, 68) * D
    times = [t0, t0 + 0.28 * dur, t0 + 0.42 * dur, t0 + 0.72 * dur, t0 + 0.84 * dur, t1]
    yaw = _keys(ch.t, times, [0.0, amp, amp, -amp2, -amp2, 0.0])
    ch.add("head_yaw", 0.55 * yaw)
    ch.add("neck_yaw", 0.3 * yaw)
    ch.add("upper_yaw", 0.15 * yaw)
    w = envelope(ch.t, t0, t1, 0.3, 0.3)
    ch.add("head_pitch", w * rng.uniform(-8, 2) * D)
    ch.add("spine_yaw", 0.05 * yaw)


def _thinking(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.5, 0.7), (0.5, 0.7))
    tgt = np.array(CHIN) + np.array([rng.uniform(-0.01, 0.02), rng.uniform(-0.015, 0.0),
                                     rng.uniform(0.0, 0.02)])
    pose = solve_arm(tgt, {"arm_flex": 25 * D, "arm_abd": -40 * D, "arm_twist": 20 * D,
                           "elbow": 135 * D, "pron": 70 * D, "wrist_flex": 20 * D},
                     end=(0.08, -0.01, 0.02))
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "relaxed")
    ch.blend("r_curl_Index", 50 * D, w)
    ch.add("head_roll", -w * rng.uniform(3, 8) * D)
    ch.add("head_pitch", w * rng.uniform(-6, 4) * D)
    ch.add("head_yaw", w * rng.uniform(-8, 8) * D)
    if rng.random() < 0.5:  # the other arm folds across the belly, holding the elbow
        support = solve_arm((-0.06, -0.22, 0.17), {"arm_flex": 20 * D, "arm_abd": -70 * D,
                                                   "elbow": 100 * D, "pron": 20 * D})
        _blend_pose(ch, w, "l", support)
    # Thinking is slow: tap the chin once or twice with a small nod.
    ch.add("head_pitch", w * 2 * D * np.sin(2 * np.pi * 0.7 * (ch.t - t0)))


def _disagree(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45))
    _own_head(ch, envelope(ch.t, t0, t1, 0.2, 0.3))
    dur = t1 - t0
    freq = rng.uniform(2.2, 3.0)
    shake_w = envelope(ch.t, t0 + 0.1 * dur, t0 + 0.75 * dur, 0.2, 0.3)
    ch.add("head_yaw", shake_w * rng.uniform(11, 15) * D * np.sin(2 * np.pi * freq * (ch.t - t0)))
    ch.add("head_pitch", w * rng.uniform(0, 5) * D)
    # Hand wave-off: right forearm up in front, palm out, wagging side to side.
    _blend_pose(ch, w, "r", {
        "arm_flex": rng.uniform(25, 38) * D, "arm_abd": rng.uniform(-55, -45) * D,
        "arm_twist": rng.uniform(-10, 10) * D, "elbow": rng.uniform(88, 105) * D,
        "pron": rng.uniform(-20, 0) * D, "wrist_flex": -rng.uniform(10, 25) * D,
    })
    hand_shape(ch, w, "r", "open")
    wag = envelope(ch.t, t0 + 0.15 * dur, t1 - 0.25 * dur, 0.2, 0.2)
    wf = rng.uniform(2.0, 3.0)
    ch.add("r_arm_twist", w * wag * 20 * D * np.sin(2 * np.pi * wf * (ch.t - t0)))
    ch.add("r_wrist_dev", w * wag * 15 * D * np.sin(2 * np.pi * wf * (ch.t - t0) + 0.5))


def _give_up(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45), (0.5, 0.7))
    up = rng.uniform(14, 20) * D
    tgt = (rng.uniform(0.38, 0.44), rng.uniform(-0.09, -0.03), rng.uniform(0.2, 0.27))
    pose = solve_arm(tgt, {"arm_abd": -55 * D, "arm_flex": 15 * D, "arm_twist": -20 * D,
                           "elbow": 80 * D, "pron": 90 * D, "wrist_flex": -10 * D},
                     end=KNUCKLES, shrug=up)
    for s in ("l", "r"):
        _blend_pose(ch, w, s, pose)
        hand_shape(ch, w, s, "open")
        ch.add(f"{s}_shrug", w * up)
    ch.add("head_roll", w * rng.choice([-1, 1]) * rng.uniform(6, 12) * D)
    ch.add("head_pitch", w * rng.uniform(-4, 4) * D)
    ch.add("neck_pitch", -w * 3 * D)


# --- built-in postures --------------------------------------------------------------------


def _angry(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    lean = rng.uniform(8, 13) * D
    ch.add("spine_pitch", w * lean * 0.5)
    ch.add("chest_pitch", w * lean * 0.5)
    ch.add("upper_pitch", w * lean * 0.2)
    ch.add("neck_pitch", -w * lean * 0.9)  # keep the eyes on the target
    ch.add("head_pitch", w * rng.uniform(-2, 2) * D)
    ch.add("hips_pitch", w * rng.uniform(2, 4) * D)
    for s in ("l", "r"):
        _blend_pose(ch, w, s, {
            "arm_abd": rng.uniform(-68, -60) * D, "arm_flex": rng.uniform(10, 20) * D,
            "elbow": rng.uniform(70, 88) * D, "pron": rng.uniform(20, 40) * D,
            "wrist_flex": rng.uniform(0, 10) * D,
        })
        hand_shape(ch, w, s, "fist")
        ch.add(f"{s}_shrug", w * rng.uniform(6, 10) * D)
        ch.add(f"{s}_protract", w * rng.uniform(6, 10) * D)
        # Tension: a faint tremor in the arms.
        ch.add(f"{s}_elbow", w * noise(rng, ch.t, 3.0, 1.5 * D))
    ch.add("root_z", -w * 0.02)


def _sad(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    ch.add("neck_pitch", w * rng.uniform(16, 22) * D)
    ch.add("head_pitch", w * rng.uniform(14, 20) * D)
    ch.add("upper_pitch", w * rng.uniform(7, 11) * D)
    ch.add("chest_pitch", w * rng.uniform(4, 7) * D)
    ch.add("head_roll", w * rng.uniform(-4, 4) * D)
    for s in ("l", "r"):
        ch.add(f"{s}_shrug", -w * rng.uniform(6, 10) * D)
        ch.add(f"{s}_protract", w * rng.uniform(10, 16) * D)
        _blend_pose(ch, w, s, {"arm_abd": -84 * D, "arm_flex": rng.uniform(6, 12) * D,
                               "elbow": rng.uniform(8, 16) * D, "pron": 15 * D})
        hand_shape(ch, w, s, "relaxed")
    ch.add("root_y", -w * 0.006)


def _neutral(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    """Back to the relaxed rest: undo whatever attitude the body is in."""
    w = _posture_env(ch, rng, t0)
    for k in ("spine", "chest", "upper", "neck", "head"):
        for a in ("pitch", "roll"):
            ch.blend(f"{k}_{a}", 0.0, w * 0.8)
    for s in ("l", "r"):
        for k in ("arm_abd", "arm_flex", "elbow", "pron", "wrist_flex"):
            ch.blend(f"{s}_{k}", REST.get(k, 0.0), w * 0.85)
        ch.blend(f"{s}_shrug", 0.0, w * 0.85)
        ch.blend(f"{s}_protract", 0.0, w * 0.85)
        hand_shape(ch, w * 0.85, s, "relaxed")


# --- the wider family ---------------------------------------------------------------------


def _wave(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    """Elbow out to the side, forearm up, the hand swinging side to side in the frontal
    plane (the elbow opens and closes)."""
    w = _gesture_env(ch, rng, t0, t1, (0.35, 0.5), (0.4, 0.55))
    _blend_pose(ch, w, "r", {
        "arm_abd": -rng.uniform(22, 30) * D, "arm_flex": rng.uniform(12, 20) * D,
        "arm_twist": -rng.uniform(78, 88) * D, "elbow": rng.uniform(95, 105) * D,
        "pron": rng.uniform(-10, 10) * D, "wrist_flex": -rng.uniform(0, 10) * D,
    })
    hand_shape(ch, w, "r", "open")
    dur = t1 - t0
    wv = envelope(ch.t, t0 + 0.2 * dur, t1 - 0.2 * dur, 0.12, 0.2)
    f = rng.uniform(2.0, 3.0)
    ph = 2 * np.pi * f * (ch.t - t0)
    ch.add("r_elbow", wv * rng.uniform(15, 20) * D * np.sin(ph))
    ch.add("r_wrist_dev", wv * 12 * D * np.sin(ph - 0.6))
    ch.add("head_roll", -w * rng.uniform(2, 6) * D)


def _clap(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.4), (0.35, 0.5))
    dur = t1 - t0
    f = rng.uniform(2.2, 3.2)
    y, z = rng.uniform(-0.08, 0.02), rng.uniform(0.28, 0.34)
    together = solve_arm((0.015, y, z), {"arm_flex": 45 * D, "arm_abd": -55 * D,
                                        "elbow": 95 * D, "pron": 80 * D},
                         end=(0.05, 0.0, 0.0))
    apart = solve_arm((0.17, y + 0.02, z - 0.03), {"arm_flex": 45 * D, "arm_abd": -50 * D,
                                                   "elbow": 90 * D, "pron": 80 * D},
                      end=(0.05, 0.0, 0.0))
    c = envelope(ch.t, t0 + 0.2 * dur, t1 - 0.25 * dur, 0.1, 0.15)
    osc = 0.5 + 0.5 * np.cos(2 * np.pi * f * (ch.t - t0))  # 1 = hands together
    mix = 1.0 - c * (1.0 - osc**3)
    for s in ("l", "r"):
        for k in together:
            v = apart[k] + (together[k] - apart[k]) * mix
            ch.blend(f"{s}_{k}", v, w)
        hand_shape(ch, w, s, "flat")


def _shrug(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    dur = t1 - t0
    w = envelope(ch.t, t0, t1 - 0.45 * dur, 0.25 * dur, 0.4 * dur)
    for s in ("l", "r"):
        ch.add(f"{s}_shrug", w * rng.uniform(16, 22) * D)
        ch.add(f"{s}_elbow", w * rng.uniform(25, 40) * D)
        ch.add(f"{s}_pron", w * rng.uniform(40, 60) * D)
        ch.add(f"{s}_arm_abd", w * 8 * D)
        hand_shape(ch, w, s, "open")
    ch.add("head_roll", w * rng.uniform(4, 9) * D)
    ch.add("neck_pitch", -w * 4 * D)


def _nod(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    n = int(rng.integers(2, 4))
    dur = t1 - t0
    w = envelope(ch.t, t0, t1, 0.15, 0.3)
    _own_head(ch, w)
    ph = np.clip((ch.t - t0) / (0.8 * dur), 0, 1)
    ch.add("head_pitch", w * rng.uniform(10, 15) * D * np.sin(np.pi * n * ph) ** 2)
    ch.add("neck_pitch", w * 4 * D * np.sin(np.pi * n * ph) ** 2)


def _head_shake(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = envelope(ch.t, t0, t1, 0.15, 0.35)
    _own_head(ch, w)
    f = rng.uniform(2.0, 2.8)
    ch.add("head_yaw", w * rng.uniform(18, 26) * D * np.sin(2 * np.pi * f * (ch.t - t0)))
    ch.add("neck_yaw", w * 5 * D * np.sin(2 * np.pi * f * (ch.t - t0)))


def _beckon(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1)
    _blend_pose(ch, w, "r", {
        "arm_flex": rng.uniform(35, 50) * D, "arm_abd": rng.uniform(-62, -52) * D,
        "elbow": rng.uniform(60, 80) * D, "pron": rng.uniform(80, 95) * D,
        "wrist_flex": -5 * D,
    })
    dur = t1 - t0
    f = rng.uniform(1.6, 2.4)
    osc = envelope(ch.t, t0 + 0.2 * dur, t1 - 0.2 * dur, 0.15, 0.2)
    curl = (0.5 - 0.5 * np.cos(2 * np.pi * f * (ch.t - t0))) * osc
    for fn in FINGERS[1:]:
        ch.blend(f"r_curl_{fn}", (5 + 80 * curl) * D, w)
    ch.add("r_elbow", w * curl * 15 * D)
    ch.add("head_pitch", w * 3 * D)


def _bow(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    dur = t1 - t0
    depth = rng.uniform(25, 40) * D
    hold = rng.uniform(0.15, 0.3) * dur
    w = envelope(ch.t, t0, t0 + 0.4 * dur + hold, 0.35 * dur, 0.35 * dur)
    ch.add("hips_pitch", w * depth * 0.75)
    ch.add("spine_pitch", w * depth * 0.2)
    ch.add("neck_pitch", w * depth * 0.15)
    ch.add("root_z", -w * 0.06 * depth / (35 * D))  # hips back to stay over the feet
    ch.add("root_y", -w * 0.01)
    for s in ("l", "r"):
        ch.blend(f"{s}_arm_abd", -84 * D, w)
        ch.add(f"{s}_arm_flex", -w * depth * 0.6)  # arms keep hanging under gravity


def _thumbs_up(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1)
    _blend_pose(ch, w, "r", {
        "arm_flex": rng.uniform(22, 34) * D, "arm_abd": -rng.uniform(70, 78) * D,
        "elbow": rng.uniform(80, 95) * D, "pron": rng.uniform(-5, 10) * D,
        "arm_twist": rng.uniform(-5, 5) * D, "wrist_flex": 0.0,
    })
    hand_shape(ch, w, "r", "thumbs_up")
    ch.add("head_pitch", -w * 3 * D)


def _salute(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.4))
    pose = solve_arm((FOREHEAD[0] + 0.02, FOREHEAD[1], FOREHEAD[2] + 0.01),
                     {"arm_flex": 10 * D, "arm_abd": 0.0, "elbow": 130 * D, "pron": 0.0,
                      "arm_twist": 40 * D}, end=(0.16, 0.0, 0.0))
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "flat")
    ch.add("head_pitch", -w * 3 * D)


def _hand_on_heart(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.45, 0.6))
    pose = solve_arm((-HEART[0], HEART[1] + rng.uniform(-0.02, 0.02), HEART[2]),
                     {"arm_flex": 20 * D, "arm_abd": -65 * D, "elbow": 120 * D, "pron": 10 * D},
                     end=KNUCKLES)
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "flat")
    ch.add("head_pitch", w * rng.uniform(3, 8) * D)
    ch.add("head_roll", w * rng.uniform(-5, 5) * D)


def _facepalm(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45))
    pose = solve_arm((0.0, 0.30, 0.14), {"arm_flex": 45 * D, "arm_abd": -40 * D,
                                         "elbow": 135 * D, "pron": 20 * D},
                     end=KNUCKLES)
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "cup")
    ch.add("neck_pitch", w * rng.uniform(8, 14) * D)
    ch.add("head_pitch", w * rng.uniform(6, 10) * D)


def _shh(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45))
    pose = solve_arm((0.0, MOUTH[1] - 0.03, MOUTH[2] + 0.03),
                     {"arm_flex": 30 * D, "arm_abd": -45 * D, "elbow": 140 * D,
                      "pron": 0.0, "arm_twist": 30 * D}, end=(0.13, 0.0, 0.0))
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "point")
    ch.add("head_pitch", w * 3 * D)


def _stop(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.25, 0.35))
    _blend_pose(ch, w, "r", {
        # Arm straight ahead (flexed from hanging), palm turned out, fingers up.
        "arm_flex": rng.uniform(80, 90) * D, "arm_abd": -rng.uniform(76, 84) * D,
        "elbow": rng.uniform(10, 25) * D, "pron": rng.uniform(85, 95) * D,
        "wrist_flex": -rng.uniform(60, 72) * D,
    })
    hand_shape(ch, w, "r", "flat")
    ch.add("spine_pitch", -w * 2 * D)


def _fist_pump(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.2, 0.3))
    dur = t1 - t0
    n = int(rng.integers(1, 4))
    ph = np.clip((ch.t - t0 - 0.2 * dur) / (0.6 * dur), 0, 1)
    pump = np.sin(np.pi * n * ph) ** 2
    _blend_pose(ch, w, "r", {"arm_flex": 30 * D, "arm_abd": -50 * D, "elbow": 110 * D,
                             "pron": 20 * D, "arm_twist": 30 * D})
    ch.add("r_elbow", -w * pump * 35 * D)
    ch.add("r_arm_flex", -w * pump * 10 * D)
    hand_shape(ch, w, "r", "fist")
    ch.add("spine_pitch", w * pump * 4 * D)


def _stretch(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.6, 0.8), (0.6, 0.8))
    for s in ("l", "r"):
        _blend_pose(ch, w, s, {"arm_abd": 80 * D, "arm_flex": -rng.uniform(15, 25) * D,
                               "elbow": rng.uniform(20, 35) * D, "pron": 60 * D})
        hand_shape(ch, w, s, "open")
    ch.add("upper_pitch", -w * rng.uniform(6, 10) * D)
    ch.add("head_pitch", -w * rng.uniform(8, 14) * D)


def _scratch_head(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1)
    pose = solve_arm((-0.07, 0.40, 0.02), {"arm_flex": 20 * D, "arm_abd": 35 * D,
                                           "elbow": 135 * D, "pron": 0.0},
                     end=KNUCKLES)
    _blend_pose(ch, w, "r", pose)
    hand_shape(ch, w, "r", "cup")
    f = rng.uniform(3, 5)
    ch.add("r_wrist_flex", w * 12 * D * np.sin(2 * np.pi * f * (ch.t - t0)))
    ch.add("head_roll", w * 6 * D)


def _open_arms(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.4, 0.55))
    for s in ("l", "r"):
        _blend_pose(ch, w, s, {"arm_abd": -rng.uniform(35, 45) * D,
                               "arm_flex": rng.uniform(30, 42) * D,
                               "elbow": rng.uniform(20, 35) * D, "pron": 85 * D})
        hand_shape(ch, w, s, "open")
    ch.add("upper_pitch", -w * 4 * D)
    ch.add("head_pitch", -w * 4 * D)


def _point_forward(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45))
    _blend_pose(ch, w, "r", {"arm_flex": rng.uniform(80, 92) * D,
                             "arm_abd": -rng.uniform(74, 82) * D,
                             "elbow": rng.uniform(3, 12) * D, "pron": 0.0, "wrist_flex": 0.0})
    hand_shape(ch, w, "r", "point")


def _cross_arms(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    for s, dy in (("l", 0.0), ("r", 0.03)):
        pose = solve_arm((-0.12, -0.12 + dy, 0.16), {"arm_flex": 30 * D, "arm_abd": -60 * D,
                                                     "elbow": 125 * D, "pron": 10 * D})
        _blend_pose(ch, w, s, pose)
        hand_shape(ch, w, s, "relaxed")
    ch.add("upper_pitch", -w * 3 * D)
    ch.add("head_pitch", -w * 2 * D)


def _hands_on_hips(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    for s in ("l", "r"):
        pose = solve_arm((0.17, -0.30, 0.02), {"arm_flex": -10 * D, "arm_abd": -45 * D,
                                               "elbow": 100 * D, "pron": -30 * D,
                                               "arm_twist": -30 * D}, end=KNUCKLES)
        _blend_pose(ch, w, s, pose)
        hand_shape(ch, w, s, "relaxed")
    ch.add("upper_pitch", -w * 4 * D)


def _happy(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    ch.add("upper_pitch", -w * rng.uniform(4, 7) * D)
    ch.add("head_pitch", -w * rng.uniform(4, 8) * D)
    ch.add("root_y", w * 0.01 * np.abs(np.sin(2 * np.pi * rng.uniform(0.8, 1.2) * ch.t)))
    for s in ("l", "r"):
        ch.add(f"{s}_elbow", w * 15 * D)
        ch.add(f"{s}_arm_abd", w * 6 * D)
        hand_shape(ch, w, s, "open")


def _tired(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    ch.add("upper_pitch", w * rng.uniform(6, 10) * D)
    ch.add("head_pitch", w * rng.uniform(6, 10) * D)
    ch.add("hips_roll", w * rng.choice([-1, 1]) * 3 * D)
    for s in ("l", "r"):
        ch.add(f"{s}_shrug", -w * 6 * D)
        ch.blend(f"{s}_elbow", 8 * D, w)
    ch.add("root_y", -w * 0.008)


def _nervous(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _posture_env(ch, rng, t0)
    for s in ("l", "r"):
        ch.add(f"{s}_shrug", w * 8 * D)
        pose = solve_arm((0.02 if s == "l" else -0.02, -0.26, 0.22),
                         {"arm_flex": 30 * D, "arm_abd": -70 * D, "elbow": 80 * D, "pron": 60 * D})
        _blend_pose(ch, w, s, pose)
        ch.add(f"{s}_wrist_flex", w * noise(rng, ch.t, 1.5, 8 * D))
    ch.add("head_yaw", w * noise(rng, ch.t, 0.8, 10 * D))
    ch.add("head_pitch", w * 5 * D)


def _listen(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    """Listening while the user talks: a small nod every 1-2.4 s, the head tilted a
    little and slightly down, the hands let go to the rest pose (no gestures)."""
    w = envelope(ch.t, t0, t1, rng.uniform(0.35, 0.5), rng.uniform(0.4, 0.6))
    _own_head(ch, w)
    for s in ("l", "r"):
        for k in ("arm_abd", "arm_flex", "elbow", "pron", "wrist_flex"):
            ch.blend(f"{s}_{k}", REST.get(k, 0.0), w * 0.7)
        hand_shape(ch, w * 0.7, s, "relaxed")
    t = t0 + rng.uniform(0.2, 0.6)
    while t < t1 - 0.45:
        ph = np.clip((ch.t - t) / rng.uniform(0.35, 0.55), 0.0, 1.0)
        dip = np.sin(np.pi * ph) ** 2 * rng.uniform(6, 10) * D
        ch.add("head_pitch", w * dip)
        ch.add("neck_pitch", w * 0.3 * dip)
        t += rng.uniform(1.0, 2.4)
    tilt = rng.uniform(3, 6) * D * rng.choice([-1.0, 1.0])
    ch.add("head_roll", w * (tilt + noise(rng, ch.t, 0.25, 2 * D)))
    ch.add("head_pitch", w * rng.uniform(2, 4) * D)


def _hand_to_ear(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    """Cup the right hand behind the right ear, head turned and tilted toward the
    speaker: "I can't hear you". Held out of training by default (a gesture to test
    exemplars of unseen families with)."""
    w = _gesture_env(ch, rng, t0, t1, (0.35, 0.5), (0.4, 0.55))
    tgt = np.array(EAR) + np.array([rng.uniform(0.0, 0.02), rng.uniform(-0.01, 0.02),
                                    rng.uniform(-0.03, -0.01)])
    pose = solve_arm(tgt, {"arm_flex": 20 * D, "arm_abd": -10 * D, "arm_twist": 30 * D,
                           "elbow": 140 * D, "pron": 10 * D, "wrist_flex": 10 * D},
                     end=KNUCKLES)
    # The elbow bends ahead of the shoulder: blending all angles at one pace would swing
    # the hand up over the head on its way to the ear.
    early = np.sqrt(w)
    _blend_pose(ch, early, "r", {k: v for k, v in pose.items() if k in ("elbow", "pron")})
    _blend_pose(ch, w, "r", {k: v for k, v in pose.items() if k not in ("elbow", "pron")})
    hand_shape(ch, w, "r", "cup")
    _own_head(ch, w)
    ch.add("head_roll", w * rng.uniform(6, 12) * D)  # the ear toward the speaker
    ch.add("head_yaw", w * rng.uniform(8, 16) * D)
    ch.add("upper_pitch", w * rng.uniform(2, 6) * D)  # leaning in to hear


def _rolling_hands(ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    """Both forearms rolling around each other in front of the belly, in antiphase:
    "keep going". Held out of training by default, like `_hand_to_ear`."""
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.45), (0.35, 0.5))
    f = rng.uniform(1.4, 2.2)
    r = rng.uniform(0.05, 0.07)
    y0, z0 = rng.uniform(-0.2, -0.12), rng.uniform(0.26, 0.32)
    n = 9  # the loop sampled at 9 phases; the arm angles are interpolated between them
    phases = np.linspace(0.0, 2 * np.pi, n)
    for s, lag in (("l", 0.0), ("r", np.pi)):
        sols = [solve_arm((0.06, y0 + r * np.sin(p + lag), z0 + r * np.cos(p + lag)),
                          {"arm_flex": 40 * D, "arm_abd": -60 * D, "elbow": 95 * D,
                           "pron": 40 * D}) for p in phases]
        ph = np.mod(2 * np.pi * f * (ch.t - t0), 2 * np.pi)
        for k in sols[0]:
            curve = np.interp(ph, phases, [sol[k] for sol in sols])
            ch.blend(f"{s}_{k}", curve, w)
        hand_shape(ch, w, s, "relaxed")
    ch.add("head_pitch", w * rng.uniform(-2, 4) * D)


_G: Literal["gesture"] = "gesture"
_P: Literal["posture"] = "posture"

ACTION_FAMILIES: dict[str, ActionFamily] = {f.name: f for f in [
    ActionFamily("raise_up_left_hand", _G, True, "raise the left hand high above the head",
                 (2.0, 3.0), _raise(("l",))),
    ActionFamily("raise_up_right_hand", _G, True, "raise the right hand high above the head",
                 (2.0, 3.0), _raise(("r",))),
    ActionFamily("raise_up_both_hands", _G, True, "raise both hands high above the head",
                 (2.0, 3.0), _raise(("l", "r"))),
    ActionFamily("look_around", _G, True, "turn the head to look left, then right",
                 (2.4, 3.2), _look_around),
    ActionFamily("thinking", _G, True, "bring the right hand to the chin, pondering",
                 (2.4, 3.2), _thinking),
    ActionFamily("disagree", _G, True, "shake the head and wave the hand off",
                 (2.0, 3.0), _disagree),
    ActionFamily("give_up", _G, True, "shrug with both palms up and arms out",
                 (2.0, 2.8), _give_up),
    ActionFamily("point_to_left", _G, True, "point to the character's left with the left arm",
                 (2.0, 3.0), _point("l")),
    ActionFamily("point_to_right", _G, True, "point to the character's right with the right arm",
                 (2.0, 3.0), _point("r")),
    ActionFamily("angry", _P, True, "angry: lean forward, tense arms, fists", (2.0, 2.0), _angry),
    ActionFamily("sad", _P, True, "sad: head down, slumped shoulders", (2.0, 2.0), _sad),
    ActionFamily("neutral", _P, True, "neutral: relaxed rest", (2.0, 2.0), _neutral),
    ActionFamily("wave", _G, False, "wave hello with the right hand", (2.0, 3.0), _wave),
    ActionFamily("clap", _G, False, "clap the hands in front of the chest", (2.0, 3.0), _clap),
    ActionFamily("shrug", _G, False, "a quick shoulder shrug", (1.2, 1.8), _shrug),
    ActionFamily("nod", _G, False, "nod the head yes", (1.0, 1.6), _nod),
    ActionFamily("head_shake", _G, False, "shake the head no", (1.2, 1.8), _head_shake),
    ActionFamily("beckon", _G, False, "beckon: come here, palm up", (2.0, 2.8), _beckon),
    ActionFamily("bow", _G, False, "bow from the hips", (2.0, 3.0), _bow),
    ActionFamily("thumbs_up", _G, False, "thumbs up with the right hand", (1.8, 2.6), _thumbs_up),
    ActionFamily("salute", _G, False, "salute, hand to the forehead", (1.8, 2.6), _salute),
    ActionFamily("hand_on_heart", _G, False, "right hand on the heart", (2.0, 3.0),
                 _hand_on_heart),
    ActionFamily("facepalm", _G, False, "hand over the face, head down", (2.0, 2.8), _facepalm),
    ActionFamily("shh", _G, False, "index finger to the lips", (1.8, 2.6), _shh),
    ActionFamily("stop", _G, False, "palm out in front: stop", (1.6, 2.4), _stop),
    ActionFamily("fist_pump", _G, False, "pump the right fist", (1.6, 2.4), _fist_pump),
    ActionFamily("stretch", _G, False, "stretch both arms overhead", (2.4, 3.0), _stretch),
    ActionFamily("scratch_head", _G, False, "scratch the head, puzzled", (2.0, 2.8),
                 _scratch_head),
    ActionFamily("open_arms", _G, False, "open the arms wide, welcoming", (1.8, 2.6),
                 _open_arms),
    ActionFamily("point_forward", _G, False, "point straight ahead", (1.8, 2.6),
                 _point_forward),
    ActionFamily("cross_arms", _P, False, "arms folded across the chest", (2.0, 2.0),
                 _cross_arms),
    ActionFamily("hands_on_hips", _P, False, "hands on the hips", (2.0, 2.0), _hands_on_hips),
    ActionFamily("happy", _P, False, "happy: upright, open, light bounce", (2.0, 2.0), _happy),
    ActionFamily("tired", _P, False, "tired: slouched, heavy arms", (2.0, 2.0), _tired),
    ActionFamily("nervous", _P, False, "nervous: shoulders up, fidgeting hands", (2.0, 2.0),
                 _nervous),
    # Not a tool action: the client sends it while the user talks (held out by default,
    # like `wave`, so corpora built before it existed build the same).
    ActionFamily("listen", _G, False, "listen: small nods and head tilts, calm hands",
                 (4.0, 8.0), _listen, episode_audio="idle"),
    # Held out of training by default with `wave`: gestures of families a model never saw,
    # for the exemplar-following measure (docs/results.md, issue 18 item 4).
    ActionFamily("hand_to_ear", _G, False, "cup the right hand behind the ear: I can't hear you",
                 (2.0, 2.8), _hand_to_ear),
    ActionFamily("rolling_hands", _G, False, "roll the forearms around each other: keep going",
                 (2.2, 3.0), _rolling_hands),
]}

BUILTIN_ACTIONS: tuple[str, ...] = tuple(n for n, f in ACTION_FAMILIES.items() if f.builtin)
EXTRA_ACTIONS: tuple[str, ...] = tuple(n for n, f in ACTION_FAMILIES.items() if not f.builtin)
