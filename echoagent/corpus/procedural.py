"""Procedural gesture families: an unbounded supply of gestures no one named.

A model trained on a fixed set of action families can learn to recognise the family from
the exemplar and replay its memory of it; given a plugin's gesture it has no family for,
the hand rises and does nothing (docs/results.md). A corpus that also performs random
families, each seen in only a couple of clips, rewards reading the exemplar instead:
``proc:<k>`` is family number ``k``, whose *shape* (which arm, where the hand goes, what
oscillates, how the head and torso follow) is drawn from ``k`` alone, and whose
performances vary only in amplitude, timing and small offsets, like the named families.
The distribution is of generic primitives (reach a point, sweep between two, swing a
joint, loop a hand, hands together or opposed, a head turn or tilt), not of the held-out
families: `hand_to_ear`, `rolling_hands` and `wave` are not drawn from it.

`action_family` resolves both kinds of name, so the corpus code has one lookup.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache, partial

import numpy as np

from ._layers import D, hand_shape
from ._pose import Channels
from .actions import ACTION_FAMILIES, ActionFamily, _blend_pose, _gesture_env, solve_arm

PROCEDURAL_PREFIX = "proc:"
_SHAPES = ("open", "flat", "relaxed", "fist", "point", "cup", "pinch")
_ARM_OSC = ("elbow", "arm_abd", "arm_flex", "arm_twist", "wrist_flex", "wrist_dev", "pron")
_HEAD_OSC = ("head_yaw", "head_pitch", "head_roll")


def procedural_name(k: int) -> str:
    return f"{PROCEDURAL_PREFIX}{int(k)}"


def is_procedural(name: str) -> bool:
    return name.startswith(PROCEDURAL_PREFIX)


@dataclass(frozen=True)
class _Oscillation:
    channel: str  # an arm channel (without side) or a head channel
    amplitude: float  # radians
    freq: float  # Hz
    # A second arm channel a quarter cycle behind: the hand goes round in a loop.
    partner: str | None = None


@dataclass(frozen=True)
class _Spec:
    """The fixed shape of one procedural family."""

    sides: tuple[str, ...]
    # Both hands: the right hand's oscillations half a cycle behind the left's (hands
    # going opposite ways) or in step.
    opposed: bool
    targets: tuple[tuple[float, float, float], ...]  # 1 or 2 hand targets (own-side frame)
    sweeps: int  # with two targets: how many times the hand goes A -> B -> A
    shape: str
    oscillations: tuple[_Oscillation, ...]
    head: tuple[float, float, float]  # pitch, yaw, roll offsets (radians)
    torso: tuple[float, float]  # upper pitch, upper yaw
    seconds: tuple[float, float]


def _draw_target(rng: np.random.Generator) -> tuple[float, float, float]:
    """A hand target in the upper-chest frame (+X the arm's own side): anywhere from
    across the body to out to the side, from the hips to above the head, from a little
    behind the body's plane (beside the head, on the hip) to arm's length in front."""
    return (float(rng.uniform(-0.15, 0.5)), float(rng.uniform(-0.4, 0.55)),
            float(rng.uniform(-0.12, 0.45)))


def _draw_spec(k: int) -> _Spec:
    rng = np.random.default_rng(np.random.SeedSequence([int(k), 0x9A0C]))
    sides = (("l",), ("r",), ("l", "r"))[int(rng.choice(3, p=[0.4, 0.4, 0.2]))]
    two = rng.random() < 0.35
    targets = (_draw_target(rng),) + ((_draw_target(rng),) if two else ())
    osc: list[_Oscillation] = []
    if rng.random() < 0.65:
        channel = str(rng.choice(_ARM_OSC))
        partner = (str(rng.choice([c for c in _ARM_OSC if c != channel]))
                   if rng.random() < 0.35 else None)
        osc.append(_Oscillation(channel, float(rng.uniform(10, 30)) * D,
                                float(rng.uniform(1.2, 3.5)), partner))
    if rng.random() < 0.25:
        osc.append(_Oscillation(str(rng.choice(_HEAD_OSC)), float(rng.uniform(6, 14)) * D,
                                float(rng.uniform(1.0, 3.0))))
    lo = float(rng.uniform(1.6, 2.6))
    return _Spec(
        sides=sides, opposed=bool(rng.random() < 0.5), targets=targets,
        sweeps=int(rng.integers(1, 3)),
        shape=str(rng.choice(_SHAPES)), oscillations=tuple(osc),
        head=tuple(float(v) for v in rng.uniform(-18, 18, 3) * D),  # type: ignore[arg-type]
        torso=(float(rng.uniform(-6, 8)) * D, float(rng.uniform(-10, 10)) * D),
        seconds=(lo, lo + 0.8),
    )


def _perform(spec: _Spec, ch: Channels, rng: np.random.Generator, t0: float, t1: float) -> None:
    w = _gesture_env(ch, rng, t0, t1, (0.3, 0.5), (0.35, 0.55))
    amp = rng.uniform(0.85, 1.15)
    poses = []
    for tgt in spec.targets:
        jitter = rng.uniform(-0.02, 0.02, 3)
        poses.append(solve_arm(np.asarray(tgt) + jitter, {"arm_flex": 30 * D, "arm_abd": -50 * D,
                                                         "elbow": 90 * D, "pron": 20 * D}))
    if len(poses) == 2:
        # A -> B -> A, `sweeps` times over the held part of the gesture.
        ph = np.clip((ch.t - t0) / max(t1 - t0, 1e-3), 0.0, 1.0)
        mix = np.sin(np.pi * spec.sweeps * ph) ** 2
        pose = {k: poses[0][k] + (poses[1][k] - poses[0][k]) * mix for k in poses[0]}
    else:
        pose = {k: np.full_like(ch.t, v) for k, v in poses[0].items()}
    for s in spec.sides:
        _blend_pose(ch, w, s, pose)
        hand_shape(ch, w, s, spec.shape)
    for o in spec.oscillations:
        f = o.freq * rng.uniform(0.9, 1.1)
        phase = 2 * np.pi * f * (ch.t - t0) + rng.uniform(0, 0.5)
        size = w * amp * o.amplitude
        if o.channel in _HEAD_OSC:
            ch.add(o.channel, size * np.sin(phase))
            continue
        for i, s in enumerate(spec.sides):
            lag = np.pi if (i == 1 and spec.opposed) else 0.0
            ch.add(f"{s}_{o.channel}", size * np.sin(phase - lag))
            if o.partner is not None:
                ch.add(f"{s}_{o.partner}", size * np.sin(phase - lag - np.pi / 2))
    for name, v in zip(("head_pitch", "head_yaw", "head_roll"), spec.head, strict=True):
        ch.add(name, w * amp * v)
    ch.add("upper_pitch", w * amp * spec.torso[0])
    ch.add("upper_yaw", w * amp * spec.torso[1])


@lru_cache(maxsize=4096)
def procedural_family(name: str) -> ActionFamily:
    """The family ``proc:<k>`` (a gesture; never a built-in)."""
    if not is_procedural(name):
        raise KeyError(f"not a procedural family name: {name!r} (expected 'proc:<k>')")
    try:
        k = int(name[len(PROCEDURAL_PREFIX):])
    except ValueError:
        raise KeyError(f"procedural family names are 'proc:<integer>', got {name!r}") from None
    if k < 0:
        raise KeyError(f"procedural family numbers are >= 0, got {name!r}")
    spec = _draw_spec(k)
    where = "both hands" if len(spec.sides) == 2 else ("the left hand" if spec.sides == ("l",)
                                                     else "the right hand")
    return ActionFamily(name, "gesture", False, f"procedural gesture {k} with {where}",
                        spec.seconds, partial(_perform, spec))


def action_family(name: str) -> ActionFamily:
    """A named family (`ACTION_FAMILIES`) or a procedural one (``proc:<k>``)."""
    fam = ACTION_FAMILIES.get(name)
    if fam is not None:
        return fam
    if is_procedural(name):
        return procedural_family(name)
    raise KeyError(f"unknown action {name!r}; known: {sorted(ACTION_FAMILIES)} and 'proc:<k>'")
