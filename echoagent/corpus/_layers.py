"""Motion layers: smooth noise, envelopes, and the idle / co-speech / dance generators.

Every layer adds (or blends) curves onto a `Channels` object; nothing here touches
quaternions. Angles in radians, times in seconds, `rng` a numpy Generator.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ._pose import FINGERS, SIDES, STANCE_X, STANCE_YAW, Channels

F64 = npt.NDArray[np.float64]
D = np.pi / 180.0


# --- curve primitives ---------------------------------------------------------------------


def noise(rng: np.random.Generator, t: F64, freq: float, amp: float, n: int = 3) -> F64:
    """Smooth band-limited noise: a few sinusoids around `freq` Hz with random phases."""
    out = np.zeros_like(t)
    for _ in range(n):
        f = freq * rng.uniform(0.6, 1.6)
        out += np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi)) * rng.uniform(0.5, 1.0)
    return out * (amp / np.sqrt(n * 0.6))


def smoothstep(x: F64) -> F64:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def envelope(t: F64, t0: float, t1: float, attack: float, release: float) -> F64:
    """0 before t0, smooth rise over `attack`, 1 until t1, smooth fall over `release`."""
    up = smoothstep((t - t0) / max(attack, 1e-3))
    down = 1.0 - smoothstep((t - t1) / max(release, 1e-3))
    return up * down


def bump(t: F64, center: float, width: float) -> F64:
    """A Gaussian pulse peaking at `center` (value 1) with standard deviation `width`."""
    return np.exp(-0.5 * ((t - center) / width) ** 2)


def pulse_train(t: F64, times: F64, width: float, amps: F64 | None = None) -> F64:
    """Sum of Gaussian bumps at `times` (only the near ones are evaluated)."""
    out = np.zeros_like(t)
    if len(times) == 0:
        return out
    fps = 1.0 / (t[1] - t[0]) if len(t) > 1 else 30.0
    half = int(np.ceil(4 * width * fps))
    for k, c in enumerate(times):
        i = int(round(c * fps))
        lo, hi = max(0, i - half), min(len(t), i + half + 1)
        if lo >= hi:
            continue
        a = 1.0 if amps is None else float(amps[k])
        out[lo:hi] += a * np.exp(-0.5 * ((t[lo:hi] - c) / width) ** 2)
    return out


def held_targets(
    t: F64, times: list[float], values: list[float], transition: float, initial: float = 0.0
) -> F64:
    """A piecewise-constant target that eases to `values[k]` starting at `times[k]`."""
    out = np.full_like(t, initial)
    prev = initial
    for tk, v in zip(times, values, strict=True):
        s = smoothstep((t - tk) / transition)
        out = out + (v - prev) * s
        prev = v
    return out


def hand_shape(ch: Channels, w: F64, side: str, shape: str) -> None:
    """Blend a hand shape: open, relaxed, fist, point, thumbs_up, cup."""
    curls = {
        "open": (4, 4, 4, 4, 0.0, 1.2),
        "flat": (2, 2, 2, 2, 5.0, 0.0),
        "relaxed": (18, 20, 22, 24, 12, 0.3),
        "fist": (100, 102, 102, 100, 55, 0.0),
        "point": (0, 95, 98, 95, 50, 0.0),
        "thumbs_up": (100, 102, 102, 100, -15, 0.0),
        "cup": (35, 35, 38, 40, 25, 0.5),
        "pinch": (45, 30, 30, 30, 40, 0.2),
    }[shape]
    for f, c in zip(FINGERS[1:], curls[:4], strict=True):
        ch.blend(f"{side}_curl_{f}", c * D, w)
    ch.blend(f"{side}_thumb_curl", curls[4] * D, w)
    ch.blend(f"{side}_spread", curls[5], w)



# --- idle: breathing, sway, weight shifts, glances ---------------------------------------


def add_idle(ch: Channels, rng: np.random.Generator, energy: float = 1.0,
             glances: bool = True, weight_shifts: bool = True) -> None:
    """The layer under everything: a person standing, breathing, never perfectly still."""
    t = ch.t
    dur = t[-1] + 1.0 / ch.fps if len(t) else 0.0
    # Breathing: ~0.25 Hz; the chest lifts, shoulders rise a touch.
    br = rng.uniform(0.2, 0.3)
    breath = np.sin(2 * np.pi * br * t + rng.uniform(0, 2 * np.pi))
    breath += 0.15 * np.sin(4 * np.pi * br * t)
    ch.add("upper_pitch", -0.012 * breath)
    ch.add("chest_pitch", -0.006 * breath)
    ch.add("neck_pitch", 0.010 * breath)
    for s in SIDES:
        ch.add(f"{s}_shrug", 0.012 * breath)
    # Postural sway of the body over planted feet.
    e = energy
    ch.add("root_x", noise(rng, t, 0.12, 0.006 * e))
    ch.add("root_z", noise(rng, t, 0.09, 0.006 * e))
    ch.add("root_y", noise(rng, t, 0.15, 0.002 * e))
    ch.add("hips_yaw", noise(rng, t, 0.1, 1.5 * D * e))
    ch.add("spine_yaw", noise(rng, t, 0.12, 1.5 * D * e))
    ch.add("spine_pitch", noise(rng, t, 0.1, 1.0 * D * e))
    ch.add("chest_roll", noise(rng, t, 0.1, 1.0 * D * e))
    ch.add("head_yaw", noise(rng, t, 0.15, 3.0 * D * e))
    ch.add("head_pitch", noise(rng, t, 0.17, 2.0 * D * e))
    ch.add("head_roll", noise(rng, t, 0.13, 1.5 * D * e))
    for s in SIDES:
        ch.add(f"{s}_arm_flex", noise(rng, t, 0.15, 2.0 * D * e))
        ch.add(f"{s}_arm_abd", noise(rng, t, 0.13, 1.5 * D * e))
        ch.add(f"{s}_elbow", noise(rng, t, 0.17, 3.0 * D * e))
        ch.add(f"{s}_pron", noise(rng, t, 0.1, 4.0 * D * e))
        ch.add(f"{s}_wrist_flex", noise(rng, t, 0.2, 3.0 * D * e))
        for f in FINGERS[1:]:
            ch.add(f"{s}_curl_{f}", noise(rng, t, 0.2, 3.0 * D * e, n=2))
    if weight_shifts:
        add_weight_shifts(ch, rng, 0.03 * min(1.0, e + 0.3))
    if glances:
        add_glances(ch, rng, dur)


def add_weight_shifts(ch: Channels, rng: np.random.Generator, amount: float) -> None:
    """Shift the weight from foot to foot every few seconds: the pelvis moves over the
    loaded foot, the free hip drops, the spine counter-tilts to keep the head level."""
    t = ch.t
    dur = t[-1] if len(t) else 0.0
    times, values = [], []
    tk = rng.uniform(0.5, 4.0)
    side = rng.choice([-1.0, 1.0])
    while tk < dur:
        times.append(tk)
        values.append(side * amount * rng.uniform(0.5, 1.0))
        side = -side if rng.random() < 0.8 else side
        tk += rng.uniform(3.0, 8.0)
    shift = held_targets(t, times, values, transition=rng.uniform(0.8, 1.4))
    ch.add("root_x", shift)
    ch.add("hips_roll", -shift * 3.0)  # weight on the left (+x): left hip hikes up
    ch.add("spine_roll", shift * 2.0)
    ch.add("chest_roll", shift * 1.0)


def add_glances(ch: Channels, rng: np.random.Generator, dur: float) -> None:
    """Look somewhere else now and then: a quick head turn, a hold, a return."""
    t = ch.t
    tk = rng.uniform(0.5, 3.0)
    times, yaws, pitches = [], [], []
    while tk < dur:
        look = rng.random() < 0.55
        times.append(tk)
        yaws.append(rng.uniform(-35, 35) * D if look else 0.0)
        pitches.append(rng.uniform(-8, 10) * D if look else 0.0)
        tk += rng.uniform(0.8, 3.5)
    yaw = held_targets(t, times, yaws, transition=0.3)
    pitch = held_targets(t, times, pitches, transition=0.3)
    ch.add("head_yaw", 0.65 * yaw)
    ch.add("neck_yaw", 0.35 * yaw)
    ch.add("head_pitch", pitch)


# --- co-speech gestures ------------------------------------------------------------------


@dataclass(frozen=True)
class SpeechTiming:
    syllable_times: F64  # nucleus onset times (s)
    stressed: npt.NDArray[np.bool_]
    pauses: list[tuple[float, float]]  # silent stretches (s)
    loudness: F64  # per motion frame, 0..1


def speech_phrases(timing: SpeechTiming, dur: float) -> list[tuple[float, float]]:
    """Stretches of speech between pauses."""
    out: list[tuple[float, float]] = []
    start = 0.0
    for p0, p1 in sorted(timing.pauses):
        if p0 > start:
            out.append((start, p0))
        start = max(start, p1)
    if start < dur:
        out.append((start, dur))
    syl = timing.syllable_times
    return [(a, b) for a, b in out if np.any((syl >= a) & (syl < b))]


def add_cospeech(ch: Channels, rng: np.random.Generator, timing: SpeechTiming,
                 energy: float = 1.0, causal: bool = False) -> None:
    """Beat gestures on stressed syllables inside gesture phrases, head nods, hand shapes,
    amplitude from loudness. Gesture strokes peak on the stressed syllable.

    By default a phrase's arms rise 0.25-0.45 s before the phrase starts (as people
    prepare a gesture before they speak), and the talking posture follows a centred
    1 s average of the loudness. ``causal``: nothing starts before it can be heard: the
    arms rise 0-0.1 s after the phrase's first syllable and the posture follows the past
    second only. A streaming generator hears a phrase only once it starts; trained on
    anticipated gestures, it learns that arms still at rest when speech starts mean a
    phrase without gestures (docs/results.md, round six)."""
    t = ch.t
    dur = t[-1] + 1.0 / ch.fps if len(t) else 0.0
    syl = timing.syllable_times
    stressed = timing.stressed
    loud = timing.loudness
    fps = ch.fps

    def loud_at(x: float) -> float:
        return float(loud[min(len(loud) - 1, max(0, int(x * fps)))]) if len(loud) else 0.5

    # Speaking posture: slight forward engagement while talking.
    k = max(1, min(fps, len(loud)))
    if not len(loud):
        talk: F64 | float = 0.0
    elif causal:
        talk = np.clip(np.convolve(loud, np.ones(k) / k)[: len(loud)], 0, 1)
    else:
        talk = np.clip(np.convolve(loud, np.ones(k) / k, mode="same"), 0, 1)
    ch.add("spine_pitch", 2.5 * D * talk * energy)
    ch.add("head_pitch", -1.5 * D * talk)

    for p0, p1 in speech_phrases(timing, dur):
        r = rng.random()
        mode = "none" if r < 0.18 * (2 - energy) else ("both" if r < 0.45 else
                                                      ("right" if r < 0.78 else "left"))
        in_phrase = (syl >= p0) & (syl < p1)
        # Where the phrase can first be heard (speech_phrases keeps only phrases with one).
        onset = float(syl[in_phrase].min()) if causal else p0
        beats = syl[in_phrase & stressed]
        amps = np.array([loud_at(b) for b in beats])
        # Head: nods on stressed syllables, a new head orientation per phrase.
        ch.add("head_pitch", 5.0 * D * energy * pulse_train(t, beats + 0.02, 0.07, amps))
        tilt = envelope(t, onset if causal else p0 - 0.2, p1, 0.4, 0.5)
        ch.add("head_yaw", rng.uniform(-10, 10) * D * tilt)
        ch.add("head_roll", rng.uniform(-5, 5) * D * tilt)
        ch.add("spine_yaw", rng.uniform(-4, 4) * D * tilt)
        if mode == "none" or p1 - p0 < 0.4:
            continue
        sides = ("l", "r") if mode == "both" else (("r",) if mode == "right" else ("l",))
        lead = rng.uniform(0.25, 0.45)  # drawn either way: the same clip otherwise
        start = onset + 0.5 * (lead - 0.25) if causal else p0 - lead
        hold = envelope(t, start, p1 + 0.05, 0.35, rng.uniform(0.4, 0.7))
        lift = rng.uniform(0.6, 1.0) * energy
        palm_up = rng.random() < 0.4
        for s in sides:
            # Gesture space: upper arm a little forward and out, forearm raised in front.
            ch.add(f"{s}_arm_flex", hold * lift * rng.uniform(18, 35) * D)
            ch.add(f"{s}_arm_abd", hold * lift * rng.uniform(6, 20) * D)
            ch.add(f"{s}_elbow", hold * lift * rng.uniform(50, 80) * D)
            ch.add(f"{s}_pron", hold * (rng.uniform(50, 80) if palm_up else rng.uniform(-10, 25)) * D)
            ch.add(f"{s}_wrist_flex", hold * rng.uniform(-12, 0) * D)
            # A hand shape per phrase: mostly open palms, sometimes a precision grip,
            # a loose hand or an index finger out.
            shape = str(rng.choice(["open", "open", "open", "pinch", "relaxed", "point"]))
            hand_shape(ch, hold * rng.uniform(0.7, 1.0), s, shape)
            # Beats: a quick downward stroke whose extreme sits on the stressed syllable.
            a = amps * rng.uniform(0.8, 1.2) * energy
            stroke = pulse_train(t, beats, rng.uniform(0.07, 0.1), a)
            ch.add(f"{s}_elbow", -stroke * rng.uniform(14, 22) * D)
            ch.add(f"{s}_arm_flex", -stroke * rng.uniform(3, 7) * D)
            ch.add(f"{s}_wrist_flex", stroke * rng.uniform(6, 14) * D)
        ch.add("chest_pitch", 1.5 * D * pulse_train(t, beats, 0.09, amps))


# --- dance -------------------------------------------------------------------------------


@dataclass(frozen=True)
class DanceStyle:
    bounce: float  # metres of knee dip per beat
    steps: tuple[str, ...]  # step patterns this style uses
    arms: tuple[str, ...]  # arm patterns
    head_nod: float  # degrees
    hip_roll: float  # degrees of hip sway per beat pair
    turn_prob: float  # chance of a turn per 8-beat phrase
    energy: float


DANCE_STYLES: dict[str, DanceStyle] = {
    "house": DanceStyle(0.035, ("step_touch", "side_step", "in_place"), ("swing", "pump", "hands_up"),
                        5.0, 3.0, 0.25, 1.0),
    "hiphop": DanceStyle(0.055, ("in_place", "step_touch", "rock_step"), ("groove", "pump", "swing"),
                         9.0, 2.0, 0.1, 0.9),
    "pop": DanceStyle(0.03, ("step_touch", "side_step", "in_place"), ("swing", "clap", "hands_up"),
                      4.0, 4.0, 0.35, 1.0),
    "ballad": DanceStyle(0.012, ("sway",), ("sway", "groove"), 2.0, 5.0, 0.0, 0.45),
    "latin": DanceStyle(0.02, ("rock_step", "side_step", "step_touch"), ("salsa", "swing"),
                        3.0, 9.0, 0.3, 0.9),
    "rock": DanceStyle(0.04, ("in_place", "stomp"), ("headbang", "pump", "air_guitar"),
                       14.0, 2.0, 0.0, 1.0),
}


def _foot_track(t: F64, starts: list[tuple[float, float, float, float, float]],
                x0: float, z0: float, yaw0: float, lift: float) -> tuple[F64, F64, F64, F64]:
    """Foot (x, y, z, yaw) curves from steps (t_lift, t_land, x, z, yaw): planted between
    steps, an arc during the swing. Nothing moves outside swings (no skating)."""
    x = np.full_like(t, x0)
    z = np.full_like(t, z0)
    yaw = np.full_like(t, yaw0)
    y = np.zeros_like(t)
    px, pz, pyaw = x0, z0, yaw0
    for ta, tb, nx, nz, nyaw in starts:
        u = np.clip((t - ta) / max(tb - ta, 1e-3), 0.0, 1.0)
        s = smoothstep(u)
        after = t >= ta
        x = np.where(after, px + (nx - px) * s, x)
        z = np.where(after, pz + (nz - pz) * s, z)
        yaw = np.where(after, pyaw + (nyaw - pyaw) * s, yaw)
        moved = abs(nx - px) + abs(nz - pz) > 1e-4
        y += (lift if moved else lift * 0.5) * np.sin(np.pi * u) * ((u > 0) & (u < 1))
        px, pz, pyaw = nx, nz, nyaw
    return x, y, z, yaw


DANCE_ARM_BLEND = 0.4  # beats over which one arm pattern crossfades into the next


def add_dance(ch: Channels, rng: np.random.Generator, beat_times: F64, downbeat_times: F64,
              genre: str, bpm: float, turns: bool = True,
              arm_blend: float = DANCE_ARM_BLEND) -> None:
    """Dance locked to the beats: steps that land on beats, knee bounces with the lowest
    point on the beat, arm patterns, head nods, hip sway, occasional turns (``turns``).
    ``arm_blend``: the beats over which an arm pattern crossfades into the next; a short
    blend swings the whole arm in a few frames."""
    style = DANCE_STYLES.get(genre, DANCE_STYLES["pop"])
    if not turns:
        style = replace(style, turn_prob=0.0)
    t = ch.t
    spb = 60.0 / bpm
    beats = np.asarray(beat_times, dtype=np.float64)
    e = style.energy * rng.uniform(0.8, 1.15)
    # Knee bounce: down on every beat (the lowest point is the beat itself).
    ph = np.zeros_like(t)
    if len(beats) > 1:
        ph = np.interp(t, beats, np.arange(len(beats)), left=np.nan, right=np.nan)
        ext = (t - beats[0]) / spb
        ph = np.where(np.isnan(ph), ext, ph)
    on = np.clip(smoothstep((t - (beats[0] - spb if len(beats) else 0)) / max(spb, 0.3)), 0, 1)
    # 1 on the beat: a slow rise after each beat, a quick drop into the next one, so the
    # hardest deceleration lands on the beat (not symmetrically on the off-beat too).
    u = np.mod(ph, 1.0) ** 1.6
    bounce = 0.5 * (1 + np.cos(2 * np.pi * u))
    ch.add("root_y", -style.bounce * e * bounce * on)
    ch.add("spine_pitch", 2.0 * D * e * bounce * on)
    ch.add("head_pitch", style.head_nod * D * e * pulse_train(t, beats + 0.03, 0.06) * on)
    # Hip sway: one side per beat pair, the extremes on the beats.
    ch.add("hips_roll", style.hip_roll * D * e * np.cos(np.pi * ph) * on)
    ch.add("spine_roll", -0.6 * style.hip_roll * D * e * np.cos(np.pi * ph) * on)
    ch.add("upper_roll", 2.0 * D * e * np.cos(np.pi * ph + 0.3) * on)

    _add_steps(ch, rng, beats, spb, style, e)
    _add_dance_arms(ch, rng, beats, spb, style, e, ph, on, arm_blend)


def _add_steps(ch: Channels, rng: np.random.Generator, beats: F64, spb: float,
               style: DanceStyle, e: float) -> None:
    t = ch.t
    steps: dict[str, list[tuple[float, float, float, float, float]]] = {"l": [], "r": []}
    pos = {"l": [STANCE_X, 0.0, STANCE_YAW], "r": [-STANCE_X, 0.0, -STANCE_YAW]}
    center = np.array([0.0, 0.0])
    heading = 0.0
    swing = min(0.45, 0.55 * spb)
    i = 0
    n = len(beats)
    while i < n:
        pattern = str(rng.choice(style.steps))
        bars = 8 if n - i >= 8 else n - i
        turn = rng.random() < style.turn_prob and bars == 8
        for k in range(bars):
            b = beats[i + k]
            foot, dx, dz = _pattern_step(pattern, k, rng)
            if turn and k < 4:
                heading += (np.pi / 4) * (1 if (i // 8) % 2 == 0 else -1)
                foot = "l" if k % 2 == 0 else "r"
                dx, dz = 0.0, 0.0
            if foot is None:
                continue
            c, s = np.cos(heading), np.sin(heading)
            yaw = heading + (STANCE_YAW if foot == "l" else -STANCE_YAW)
            if turn and k < 4:
                # Step around the planted foot to stance width in the new heading (so the
                # feet never cross); the planted foot pivots in place.
                other = "r" if foot == "l" else "l"
                ox, oz, _ = pos[other]
                side = 2 * STANCE_X * (1.0 if foot == "l" else -1.0)
                wx, wz = ox + c * side, oz - s * side
                oyaw = heading + (STANCE_YAW if other == "l" else -STANCE_YAW)
                steps[other].append((b - swing, b, ox, oz, oyaw))
                pos[other] = [ox, oz, oyaw]
            else:
                local_x = (STANCE_X if foot == "l" else -STANCE_X) + dx
                wx = center[0] + c * local_x + s * dz
                wz = center[1] - s * local_x + c * dz
            steps[foot].append((b - swing, b, wx, wz, yaw))
            pos[foot] = [wx, wz, yaw]
            if turn and k == 3:  # later steps of the phrase are about the new stance
                center = np.array([(pos["l"][0] + pos["r"][0]) / 2,
                                   (pos["l"][1] + pos["r"][1]) / 2])
        # Keep the dancer near the origin: next phrase's centre is where the feet are.
        center = np.array([(pos["l"][0] + pos["r"][0]) / 2, (pos["l"][1] + pos["r"][1]) / 2])
        i += bars
    tracks = {}
    for s, x0, yaw0 in (("l", STANCE_X, STANCE_YAW), ("r", -STANCE_X, -STANCE_YAW)):
        tracks[s] = _foot_track(t, steps[s], x0, 0.0, yaw0, lift=0.07 * e)
        x, y, z, yaw = tracks[s]
        ch[f"{s}_foot_x"] = x
        ch.add(f"{s}_foot_y", y)
        ch[f"{s}_foot_z"] = z
        ch[f"{s}_foot_yaw"] = yaw
    # The pelvis rides over the feet, leaning toward the supporting foot during a swing.
    lx, ly, lz, lyaw = tracks["l"]
    rx, ry, rz, ryaw = tracks["r"]
    wl = 0.5 + 2.5 * (ry - ly)  # the lifted foot carries less weight
    wl = np.clip(wl, 0.15, 0.85)
    cx = wl * lx + (1 - wl) * rx
    cz = wl * lz + (1 - wl) * rz
    k = max(1, int(0.12 * ch.fps))
    kern = np.ones(k) / k
    cx = np.convolve(np.pad(cx, (k, k), mode="edge"), kern, mode="same")[k:-k]
    cz = np.convolve(np.pad(cz, (k, k), mode="edge"), kern, mode="same")[k:-k]
    ch.add("root_x", cx)
    ch.add("root_z", cz)
    ch.add("hips_yaw", 0.5 * (lyaw + ryaw))
    ch.add("root_y", -0.012 * np.abs(ly - ry) / 0.07)


def _pattern_step(pattern: str, k: int, rng: np.random.Generator) -> tuple[str | None, float, float]:
    """Which foot steps on beat k of an 8-beat phrase, and its offset from its stance spot
    in the body frame (dx out to the left, dz forward)."""
    w = 0.2
    if pattern == "step_touch":  # out left, close, out right, close ...
        return [("l", w, 0.0), ("r", w, 0.0), ("r", 0.0, 0.0), ("l", 0.0, 0.0)][k % 4]
    if pattern == "side_step":
        return [("l", w, 0.0), ("r", w - 0.0, 0.0), ("l", 2 * w, 0.0), ("r", 2 * w, 0.0),
                ("r", w, 0.0), ("l", w, 0.0), ("r", 0.0, 0.0), ("l", 0.0, 0.0)][k % 8]
    if pattern == "rock_step":  # forward-back basic (salsa-like)
        return [("l", 0.0, 0.18), ("r", 0.0, 0.0), ("l", 0.0, 0.0), (None, 0, 0),
                ("r", 0.0, -0.16), ("l", 0.0, 0.0), ("r", 0.0, 0.0), (None, 0, 0)][k % 8]
    if pattern == "stomp":
        return [("l", 0.0, 0.0), (None, 0, 0), ("r", 0.0, 0.0), (None, 0, 0)][k % 4]
    if pattern == "sway":
        return (None, 0.0, 0.0)
    # in_place: alternate small weight-changing taps
    return [("l", 0.0, 0.0), ("r", 0.0, 0.0)][k % 2] if rng.random() < 0.6 else (None, 0.0, 0.0)


def _add_dance_arms(ch: Channels, rng: np.random.Generator, beats: F64, spb: float,
                    style: DanceStyle, e: float, ph: F64, on: F64, blend: float) -> None:
    t = ch.t
    n = len(beats)
    i = 0
    while i < n:
        pattern = str(rng.choice(style.arms))
        bars = min(8, n - i)
        t0 = beats[i] - 0.5 * spb
        t1 = beats[min(n - 1, i + bars - 1)] + 0.5 * spb
        # a pattern fades out over the same frames as the next one fades in
        w = envelope(t, t0, t1, blend * spb, blend * spb) * on
        sw = np.cos(np.pi * ph)  # +1/-1 on alternate beats: swings reach their ends on beats
        pk = pulse_train(t, beats[i:i + bars], 0.08)
        amp = rng.uniform(0.8, 1.2) * e
        if pattern == "swing":
            for s, sign in (("l", 1.0), ("r", -1.0)):
                ch.add(f"{s}_arm_flex", w * amp * (15 + 25 * sign * sw) * D)
                ch.add(f"{s}_elbow", w * amp * 50 * D)
                ch.add(f"{s}_arm_abd", w * amp * 8 * D)
        elif pattern == "pump":
            for s in SIDES:
                ch.add(f"{s}_arm_flex", w * amp * 35 * D)
                ch.add(f"{s}_elbow", w * amp * (85 - 25 * pk) * D)
                ch.add(f"{s}_arm_abd", w * amp * 15 * D)
                for f in FINGERS[1:]:
                    ch.add(f"{s}_curl_{f}", w * 60 * D)
                ch.add(f"{s}_thumb_curl", w * 40 * D)
        elif pattern == "hands_up":
            for s, sign in (("l", 1.0), ("r", -1.0)):
                ch.blend(f"{s}_arm_abd", (70 + 10 * sign * sw) * D, w * 0.9)
                ch.add(f"{s}_arm_flex", w * 15 * D)
                ch.add(f"{s}_elbow", w * (25 + 10 * pk) * D)
        elif pattern == "clap":
            # Hands meet in front of the chest on every other beat.
            for s in SIDES:
                ch.add(f"{s}_arm_flex", w * 40 * D)
                ch.add(f"{s}_arm_abd", w * 22 * D)
                ch.add(f"{s}_elbow", w * 95 * D)
                ch.add(f"{s}_arm_twist", w * 0 * D)
                ch.add(f"{s}_protract", w * (10 + 8 * (0.5 + 0.5 * np.cos(np.pi * ph))) * D)
                ch.add(f"{s}_pron", w * 75 * D)
        elif pattern == "groove":
            for s, sign in (("l", 1.0), ("r", -1.0)):
                ch.add(f"{s}_arm_flex", w * amp * (20 + 8 * sign * sw) * D)
                ch.add(f"{s}_elbow", w * amp * (60 + 15 * pk) * D)
                ch.add(f"{s}_shrug", w * amp * 4 * pk * D)
        elif pattern == "sway":
            for s, sign in (("l", 1.0), ("r", -1.0)):
                ch.add(f"{s}_arm_abd", w * amp * (10 + 8 * sign * np.sin(0.5 * np.pi * ph)) * D)
                ch.add(f"{s}_elbow", w * amp * 30 * D)
                ch.add(f"{s}_arm_flex", w * amp * 12 * D)
        elif pattern == "salsa":
            for s, sign in (("l", 1.0), ("r", -1.0)):
                ch.add(f"{s}_arm_flex", w * amp * (25 + 10 * sign * sw) * D)
                ch.add(f"{s}_arm_abd", w * amp * 20 * D)
                ch.add(f"{s}_elbow", w * amp * 80 * D)
            ch.add("upper_yaw", w * amp * 8 * D * sw)
        elif pattern == "headbang":
            ch.add("neck_pitch", w * amp * 12 * D * pk)
            ch.add("head_pitch", w * amp * 10 * D * pk)
            for s in SIDES:
                ch.add(f"{s}_elbow", w * 40 * D)
                for f in FINGERS[1:]:
                    ch.add(f"{s}_curl_{f}", w * 60 * D)
        elif pattern == "air_guitar":
            ch.add("l_arm_flex", w * 40 * D)
            ch.add("l_arm_abd", w * 30 * D)
            ch.add("l_elbow", w * 50 * D)
            ch.add("r_arm_flex", w * 30 * D)
            ch.add("r_elbow", w * (95 - 30 * pk) * D)
            ch.add("spine_pitch", w * 4 * D)
        i += bars
