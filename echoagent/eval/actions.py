"""Action-adherence detectors: did the avatar do the action it was asked for?

One detector per built-in action, the example plugin's ``wave`` and the two other
families held out of training (``hand_to_ear``, ``rolling_hands``). Each reads world
joint positions (T, J, 3) — plus global joint rotations where the cue is a head turn,
which positions cannot show — in the character's heading frame (+X = the character's
left, +Z = forward), so a turned or walking character still counts. A detector returns a
score in [0, 1]: how fully its cue held for long enough inside the window that starts at
`start_frame`; `detect_action` says True when the score reaches 0.5.

The cues, briefly: raised hands = wrist above the top of the head (the other hand not);
pointing = one arm straight and far out to that side (the other not out the other way,
so a T-pose is not pointing); look_around = the head turns past ~20 degrees both ways;
disagree = the head shakes (three or more alternating turns); thinking = a hand at the chin
or head; give_up = both hands out low with palms up or the shoulders shrugged; wave = a
hand above the shoulder swinging to and fro about the elbow; hand_to_ear = a hand held
beside the head; rolling_hands = both hands in front circling in antiphase; sad = head
down with slumped shoulders or a forward slouch; angry = forward lean with fists or tense bent arms; neutral = upright,
head level, shoulders at rest, no fists, calm.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS
from echoagent.eval.geometry import J, angle_between, as_positions, heading_axes, to_heading_frame
from echoagent.motion.clip import MotionClip

F64 = npt.NDArray[np.float64]
B = npt.NDArray[np.bool_]

_ARM = 0.52  # upper + lower arm length of the echoagent skeleton (m)
_MIDDLE_FINGER = 0.163  # hand joint to middle fingertip at rest (m)


@dataclass(frozen=True)
class Pose:
    """What the detectors read, for one window of frames."""

    p: F64  # (T, J, 3) positions in the heading frame
    fps: float
    head_yaw: F64 | None  # (T,) radians, + = looking to the character's left
    head_pitch: F64  # (T,) radians, - = looking down

    @property
    def n(self) -> int:
        return int(self.p.shape[0])

    def j(self, name: str) -> F64:
        return self.p[:, J[name]]


def _quat_rotate(q: F64, v: F64) -> F64:
    w, xyz = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(xyz, v)
    return v + w * t + np.cross(xyz, t)


def _make_pose(world: F64, fps: float, global_rot: F64 | None) -> Pose:
    p = to_heading_frame(world)
    left, forward = heading_axes(world)
    if global_rot is not None:
        fwd = _quat_rotate(global_rot[:, J["head"]], np.array([0.0, 0.0, 1.0]))
        yaw = np.arctan2(np.sum(fwd * left, axis=1), np.sum(fwd * forward, axis=1))
        pitch = np.arcsin(np.clip(fwd[:, 1], -1.0, 1.0))
        return Pose(p, fps, yaw, pitch)
    # without rotations, the neck's tilt stands in for the head pitch (yaw is unknowable)
    d = p[:, J["head"]] - p[:, J["neck"]]
    pitch = -np.arctan2(d[:, 2], np.maximum(d[:, 1], 1e-9))
    return Pose(p, fps, None, pitch)


def _longest_run(cond: B) -> int:
    best = run = 0
    for c in cond:
        run = run + 1 if c else 0
        best = max(best, run)
    return best


def _sustained(cond: B, seconds: float, fps: float) -> float:
    need = max(1, int(round(seconds * fps)))
    return min(1.0, _longest_run(cond) / need)


def _alternations(x: F64, threshold: float) -> int:
    """How many times `x` swings from beyond +threshold to beyond -threshold or back."""
    signs = np.sign(x) * (np.abs(x) > threshold)
    seq = [s for s in signs if s != 0]
    return sum(1 for a, b in zip(seq, seq[1:], strict=False) if a != b)


def _palm_up(pose: Pose, side: str) -> F64:
    """Up-component of the palm normal of one hand (1 = palm facing up)."""
    hand = pose.j(f"{side}Hand")
    index = pose.j(f"{side}IndexProximal") - hand
    little = pose.j(f"{side}LittleProximal") - hand
    normal = np.cross(index, little) * (-1.0 if side == "left" else 1.0)
    return normal[:, 1] / np.maximum(np.linalg.norm(normal, axis=1), 1e-12)


def _fist(pose: Pose, side: str) -> B:
    tip = pose.j(f"{side}MiddleDistal")
    # the distal joint sits 0.135 m out at rest; a fist pulls it back near the palm
    return np.linalg.norm(tip - pose.j(f"{side}Hand"), axis=1) < 0.6 * (_MIDDLE_FINGER - 0.028)


def _lean(pose: Pose) -> tuple[F64, F64]:
    """Torso lean (forward, sideways) in radians from the hips->neck line."""
    t = pose.j("neck") - pose.j("hips")
    return np.arctan2(t[:, 2], t[:, 1]), np.arctan2(t[:, 0], t[:, 1])


def _shoulder_lift(pose: Pose, side: str) -> F64:
    """Height of the upper-arm joint above the upper chest, minus its rest value 0.09 m."""
    return pose.j(f"{side}UpperArm")[:, 1] - pose.j("upperChest")[:, 1] - 0.09


def _hand_raised(pose: Pose, side: str) -> B:
    return pose.j(f"{side}Hand")[:, 1] > pose.j("head")[:, 1] + 0.05


def _raise(side: str | None) -> Callable[[Pose], float]:
    def detect(pose: Pose) -> float:
        left, right = _hand_raised(pose, "left"), _hand_raised(pose, "right")
        if side == "left":
            cond = left & ~right
        elif side == "right":
            cond = right & ~left
        else:
            cond = left & right
        # a hand held up and swinging side to side is a wave, not a raise
        waving = max(_wave_score(pose, s) for s in ("left", "right"))
        return _sustained(cond, 0.2, pose.fps) * (1.0 - waving)

    return detect


def _arm_out(pose: Pose, side: str, direction: float) -> B:
    """`side`'s arm straight and reaching far toward `direction` (+1 = +X, left)."""
    hand, shoulder = pose.j(f"{side}Hand"), pose.j(f"{side}UpperArm")
    straight = np.linalg.norm(hand - shoulder, axis=1) > 0.8 * _ARM
    far = direction * hand[:, 0] > 0.5  # within ~50 degrees of horizontal
    height_ok = (hand[:, 1] > pose.j("hips")[:, 1]) & (hand[:, 1] < pose.j("head")[:, 1] + 0.3)
    return straight & far & height_ok


def _point(direction: float) -> Callable[[Pose], float]:
    def detect(pose: Pose) -> float:
        toward = _arm_out(pose, "left", direction) | _arm_out(pose, "right", direction)
        away = _arm_out(pose, "left", -direction) | _arm_out(pose, "right", -direction)
        # a hand raised overhead means the arm only swept through the side on its way up
        overhead = _hand_raised(pose, "left") | _hand_raised(pose, "right")
        if _sustained(overhead, 0.2, pose.fps) >= 1.0:
            return 0.0
        return _sustained(toward & ~away, 0.4, pose.fps)

    return detect


def _need_yaw(pose: Pose, action: str) -> F64:
    if pose.head_yaw is None:
        raise ValueError(f"detecting {action!r} needs joint rotations (a head turn leaves "
                         "the joint positions unchanged): pass a MotionClip or rotations=")
    return pose.head_yaw


def _look_around(pose: Pose) -> float:
    yaw = _need_yaw(pose, "look_around")
    # full marks for 25 degrees each way, half for 17.5 (a head shake stays under that)
    lo, hi = np.radians(10.0), np.radians(25.0)
    left = float(np.clip((yaw.max() - lo) / (hi - lo), 0.0, 1.0))
    right = float(np.clip((-yaw.min() - lo) / (hi - lo), 0.0, 1.0))
    return min(left, right)


def _disagree(pose: Pose) -> float:
    yaw = _need_yaw(pose, "disagree")
    swings = _alternations(yaw - np.median(yaw), np.radians(6.0))
    # a shake is at least three quick reversals (left-right-left-right); one slow look to
    # each side (two reversals) is look_around, not disagreement
    return 1.0 if swings >= 3 else swings / 6.0


def _thinking(pose: Pose) -> float:
    head = pose.j("head")
    chin = head + np.array([0.0, -0.02, 0.08])
    crown = head + np.array([0.0, 0.12, 0.0])
    near = np.zeros(pose.n, dtype=bool)
    for side in ("left", "right"):
        hand = pose.j(f"{side}Hand")
        d = np.minimum(np.linalg.norm(hand - chin, axis=1), np.linalg.norm(hand - crown, axis=1))
        near |= d < 0.22
    return _sustained(near, 0.5, pose.fps)


def _give_up(pose: Pose) -> float:
    out_low = np.ones(pose.n, dtype=bool)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        hand = pose.j(f"{side}Hand")
        out_low &= sign * hand[:, 0] > 0.25
        out_low &= hand[:, 1] > pose.j("hips")[:, 1] - 0.15
        out_low &= hand[:, 1] < pose.j(f"{side}UpperArm")[:, 1] + 0.1
    palms = (_palm_up(pose, "left") > 0.4) & (_palm_up(pose, "right") > 0.4)
    shrug = (_shoulder_lift(pose, "left") > 0.025) & (_shoulder_lift(pose, "right") > 0.025)
    return _sustained(out_low & (palms | shrug), 0.3, pose.fps)


def _wave_score(pose: Pose, side: str) -> float:
    hand = pose.j(f"{side}Hand")
    up = hand[:, 1] > pose.j(f"{side}UpperArm")[:, 1] + 0.05
    if up.sum() < max(3, int(0.5 * pose.fps)):
        return 0.0
    # the hand's sway about the elbow, along its main horizontal direction: side to side
    # in a textbook wave, forward and back when the wave comes from upper-arm twist
    d = (hand[up] - pose.j(f"{side}LowerArm")[up])[:, [0, 2]]
    d = d - np.median(d, axis=0)
    axis = np.linalg.svd(d, full_matrices=False)[2][0]
    swings = _alternations(d @ axis, 0.03)
    return min(1.0, swings / 3.0) * min(1.0, float(up.mean()) * 2.0)


def _wave(pose: Pose) -> float:
    return max(_wave_score(pose, "left"), _wave_score(pose, "right"))


def _hand_to_ear(pose: Pose) -> float:
    """A hand held beside its own side of the head (wrist 10-30 cm out, level with the
    head, neither in front of the face nor behind it) for half a second."""
    head = pose.j("head")
    near = np.zeros(pose.n, dtype=bool)
    for side, sign in (("left", 1.0), ("right", -1.0)):
        d = pose.j(f"{side}Hand") - head
        out = (sign * d[:, 0] > 0.10) & (sign * d[:, 0] < 0.30)
        near |= out & (np.abs(d[:, 1]) < 0.10) & (np.abs(d[:, 2]) < 0.12)
    return _sustained(near, 0.5, pose.fps)


def _rolling_hands(pose: Pose) -> float:
    """Both hands in front of the body below the shoulders, each circling up and down
    (three or more swings) while the other goes the opposite way."""
    hips = pose.j("hips")
    front = np.ones(pose.n, dtype=bool)
    for side in ("left", "right"):
        hand = pose.j(f"{side}Hand")
        front &= (hand[:, 2] - hips[:, 2] > 0.15) & (hand[:, 1] < pose.j(f"{side}UpperArm")[:, 1])
    if front.sum() < max(3, int(0.6 * pose.fps)):
        return 0.0
    # Heights less their half-second moving average: the loops, not the rise and fall
    # of the gesture as a whole (which both hands share).
    k = max(3, int(round(0.5 * pose.fps)))
    kernel = np.ones(k) / k
    ys = []
    for side in ("left", "right"):
        y = pose.j(f"{side}Hand")[:, 1]
        ys.append((y - np.convolve(np.pad(y, k // 2, mode="edge"), kernel, "valid")[: len(y)])[front])
    swings = min(_alternations(y, 0.02) for y in ys)
    if np.std(ys[0]) < 1e-6 or np.std(ys[1]) < 1e-6:
        return 0.0
    opposed = float(np.corrcoef(ys[0], ys[1])[0, 1]) < -0.3
    return min(1.0, swings / 3.0) * min(1.0, float(front.mean()) * 2.0) * float(opposed)


def _head_down(pose: Pose) -> B:
    return pose.head_pitch < -np.radians(25.0)


def _sad(pose: Pose) -> float:
    forward, _ = _lean(pose)
    slumped = (_shoulder_lift(pose, "left") < -0.015) & (_shoulder_lift(pose, "right") < -0.015)
    slouch = forward > np.radians(8.0)
    fists = _fist(pose, "left") & _fist(pose, "right")
    return _sustained(_head_down(pose) & (slumped | slouch) & ~fists, 0.5, pose.fps)


def _elbow_angle(pose: Pose, side: str) -> F64:
    upper, lower, hand = (pose.j(f"{side}{n}") for n in ("UpperArm", "LowerArm", "Hand"))
    return angle_between(upper - lower, hand - lower)


def _angry(pose: Pose) -> float:
    forward, _ = _lean(pose)
    lean = forward > np.radians(6.0)
    fists = _fist(pose, "left") | _fist(pose, "right")
    tense = (_elbow_angle(pose, "left") < np.radians(115)) & (
        _elbow_angle(pose, "right") < np.radians(115)
    )
    return _sustained(lean & (fists | tense), 0.5, pose.fps)


def _neutral(pose: Pose) -> float:
    forward, sideways = _lean(pose)
    upright = (np.abs(forward) < np.radians(6.0)) & (np.abs(sideways) < np.radians(6.0))
    level = np.abs(pose.head_pitch) < np.radians(12.0)
    shoulders = (np.abs(_shoulder_lift(pose, "left")) < 0.015) & (
        np.abs(_shoulder_lift(pose, "right")) < 0.015
    )
    no_fists = ~(_fist(pose, "left") | _fist(pose, "right"))
    upper = pose.p[:, [J[n] for n in ("head", "leftHand", "rightHand", "upperChest")]]
    speed = np.linalg.norm(np.gradient(upper, axis=0), axis=-1).mean(axis=1) * pose.fps
    calm = speed < 0.4
    return _sustained(upright & level & shoulders & no_fists & calm, 0.5, pose.fps)


ACTION_DETECTORS: dict[str, Callable[[Pose], float]] = {
    "raise_up_left_hand": _raise("left"),
    "raise_up_right_hand": _raise("right"),
    "raise_up_both_hands": _raise(None),
    "look_around": _look_around,
    "thinking": _thinking,
    "disagree": _disagree,
    "give_up": _give_up,
    "point_to_left": _point(+1.0),
    "point_to_right": _point(-1.0),
    "angry": _angry,
    "sad": _sad,
    "neutral": _neutral,
    "wave": _wave,
    "hand_to_ear": _hand_to_ear,
    "rolling_hands": _rolling_hands,
}

# how long after the request the action must show (seconds)
DEFAULT_WINDOWS: dict[str, float] = {
    "raise_up_left_hand": 1.5,
    "raise_up_right_hand": 1.5,
    "raise_up_both_hands": 1.5,
    "look_around": 3.0,
    "thinking": 2.5,
    "disagree": 2.5,
    "give_up": 2.5,
    "point_to_left": 2.0,
    "point_to_right": 2.0,
    "angry": 2.5,
    "sad": 2.5,
    "neutral": 2.5,
    "wave": 3.0,
    "hand_to_ear": 2.5,
    "rolling_hands": 3.0,
}


def _prepare(
    motion: MotionClip | npt.ArrayLike, fps: float | None, rotations: npt.ArrayLike | None
) -> tuple[F64, F64 | None, float]:
    if isinstance(motion, MotionClip):
        from echoagent.motion.fk import forward_kinematics_with_rotations

        world, g = forward_kinematics_with_rotations(motion.root_pos, motion.rotations)
        return np.asarray(world, np.float64), np.asarray(g, np.float64), float(motion.fps)
    pos = as_positions(motion)
    glob: F64 | None = None
    if rotations is not None:
        from echoagent.motion.fk import forward_kinematics_with_rotations

        root = pos[:, J["hips"]]
        _, g = forward_kinematics_with_rotations(root, np.asarray(rotations, np.float64))
        glob = np.asarray(g, np.float64)
    return pos, glob, float(FPS if fps is None else fps)


def action_score(
    action: str,
    motion: MotionClip | npt.ArrayLike,
    fps: float | None = None,
    start_frame: int = 0,
    window_s: float | None = None,
    rotations: npt.ArrayLike | None = None,
) -> float:
    """How clearly `action` shows in the `window_s` seconds from `start_frame`: [0, 1].

    `motion` is a `MotionClip` or world positions (T, J, 3); with positions, pass the
    local `rotations` (T, J, 4) too for the head-turn actions."""
    if action not in ACTION_DETECTORS:
        raise KeyError(f"no detector for action {action!r}; known: {sorted(ACTION_DETECTORS)}")
    pos, glob, rate = _prepare(motion, fps, rotations)
    span = DEFAULT_WINDOWS[action] if window_s is None else window_s
    stop = min(pos.shape[0], start_frame + max(1, int(round(span * rate))))
    if start_frame < 0 or start_frame >= stop:
        raise ValueError(f"start_frame {start_frame} is outside the motion ({pos.shape[0]} frames)")
    window = slice(start_frame, stop)
    pose = _make_pose(pos[window], rate, None if glob is None else glob[window])
    return float(ACTION_DETECTORS[action](pose))


def detect_action(
    action: str,
    motion: MotionClip | npt.ArrayLike,
    fps: float | None = None,
    start_frame: int = 0,
    window_s: float | None = None,
    rotations: npt.ArrayLike | None = None,
) -> bool:
    """True when `action` shows clearly (score >= 0.5) in the window; see `action_score`."""
    return action_score(action, motion, fps, start_frame, window_s, rotations) >= 0.5


__all__ = ["ACTION_DETECTORS", "DEFAULT_WINDOWS", "Pose", "action_score", "detect_action"]
