"""`generate_clip`: one seeded corpus clip of paired audio and motion.

Kinds:
- ``speech``: babble with co-speech gestures (beats on stressed syllables, nods, shifts);
- ``music``: drums/bass/chords with dance locked to the beats;
- ``idle``: room tone with idle motion (breathing, sway, glances);
- ``action_episode``: an action performed mid-audio (speech by default), plus an exemplar
  (a *different* seeded variation of the same action) on `CorpusClip.exemplar`;
- ``exemplar``: one variation of an action alone, over room tone;
- ``turns``: a conversation's stretches one after another (speech, silence, music) with
  abrupt cuts, as a live agent produces them: a reply cut off by a barge-in, music that
  stops mid-bar. Each stretch's motion layer fades in with it and winds down to idle
  within 0.45-0.6 s of its cut, so the motion follows what is heard *now*, not what the
  clip was about (the lesson the single-domain kinds cannot teach).

Audio is float32 at 24 kHz with exactly ``motion.num_frames * 800`` samples; motion is
30 fps. Everything is a pure function of (kind, seed, options).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.audio.music import GENRES, render_music, under_voice
from echoagent.audio.noise import pink_noise
from echoagent.audio.speech import espeak_available, synthesize_babble, synthesize_speech
from echoagent.constants import FPS, SAMPLE_RATE, SAMPLES_PER_FRAME
from echoagent.motion.clip import MotionClip

from ._layers import DANCE_ARM_BLEND as DANCE_ARM_BLEND
from ._layers import SpeechTiming, add_cospeech, add_dance, add_idle, smoothstep
from ._pose import Channels, to_motion
from .actions import ACTION_FAMILIES
from .procedural import PROCEDURAL_PREFIX, action_family, is_procedural

F32 = npt.NDArray[np.float32]

KINDS: tuple[str, ...] = ("speech", "music", "idle", "action_episode", "exemplar", "turns")
# Families held out of a corpus unless asked for: the plugin example's wave and two more
# gestures (unseen-family exemplar tests), and listening (trained only on request).
HELD_OUT_GESTURES: tuple[str, ...] = ("wave", "hand_to_ear", "rolling_hands")
DEFAULT_EXCLUDE: tuple[str, ...] = ("wave", "listen", "hand_to_ear", "rolling_hands")
DEFAULT_ESPEAK_SHARE = 0.3  # of speech audio spoken by espeak-ng (when it is installed)
_KIND_CODE = {k: i + 1 for i, k in enumerate(KINDS)}
# Moods a `neutral` episode starts in before letting go of them.
NEUTRAL_PRIORS: tuple[str, ...] = ("angry", "sad", "tired", "nervous", "happy", "cross_arms",
                                   "hands_on_hips")


@dataclass(frozen=True, eq=False)
class CorpusClip:
    """Paired audio and motion. `exemplar` is set for ``action_episode`` clips only: a
    different seeded variation of `meta["action"]`, the control input of exemplar training."""

    kind: str
    audio: F32  # (N,) float32, 24 kHz, N == motion.num_frames * 800
    motion: MotionClip  # 30 fps
    meta: dict[str, Any]
    exemplar: MotionClip | None = field(default=None)

    @property
    def seconds(self) -> float:
        return self.motion.num_frames / self.motion.fps


def _rng(seed: int, kind: str, salt: int = 0) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([int(seed), _KIND_CODE[kind], salt]))


def _times(x: npt.ArrayLike) -> list[float]:
    return [round(float(v), 4) for v in np.asarray(x).ravel()]


def _fit(audio: npt.NDArray[Any], n: int) -> F32:
    a = np.asarray(audio, dtype=np.float32)
    if len(a) >= n:
        return a[:n].copy()
    return np.concatenate([a, np.zeros(n - len(a), dtype=np.float32)])


def frame_loudness(audio: F32) -> npt.NDArray[np.float64]:
    """Per-frame loudness in [0, 1]: RMS over each 800-sample frame, on a 40 dB scale."""
    n = len(audio) // SAMPLES_PER_FRAME
    frames = audio[: n * SAMPLES_PER_FRAME].reshape(n, SAMPLES_PER_FRAME).astype(np.float64)
    rms = np.sqrt(np.mean(frames**2, axis=1) + 1e-12)
    db = 20 * np.log10(rms / (np.max(rms) + 1e-12))
    return np.clip((db + 40.0) / 40.0, 0.0, 1.0)


def room_tone(num_samples: int, rng: np.random.Generator) -> F32:
    """Quiet room noise: pink noise (1/f power, shaped in the frequency domain) at a random
    low level, sometimes a faint mains hum."""
    out = pink_noise(num_samples, rng) * 10 ** (rng.uniform(-58, -42) / 20)
    if rng.random() < 0.3:
        t = np.arange(num_samples) / SAMPLE_RATE
        hz = float(rng.choice([50.0, 60.0]))
        out += 10 ** (rng.uniform(-62, -50) / 20) * np.sin(2 * np.pi * hz * t)
    return out.astype(np.float32)


def _num_frames(rng: np.random.Generator, seconds: float | None) -> int:
    s = float(rng.uniform(8.0, 20.0)) if seconds is None else float(seconds)
    if s <= 0:
        raise ValueError(f"seconds must be positive, got {s}")
    return max(8, int(round(s * FPS)))


def _speech_layer(ch: Channels, rng: np.random.Generator, T: int,
                  meta: dict[str, Any], opts: dict[str, Any]) -> F32:
    share = float(opts.get("espeak_share", DEFAULT_ESPEAK_SHARE))
    voice = opts.get("voice") or ("espeak" if rng.random() < share else "babble")
    if voice not in ("babble", "espeak"):
        raise ValueError(f"unknown voice {voice!r}; use 'babble' or 'espeak'")
    if voice == "espeak" and not espeak_available():
        voice = "babble"  # the corpus still builds without espeak-ng, all babble
    speech_seed = int(rng.integers(0, 2**31))
    if voice == "espeak":
        speech = synthesize_speech(T / FPS, seed=speech_seed, engine="espeak")
        meta["text"] = speech.text
    else:
        speech = synthesize_babble(T / FPS, seed=speech_seed)
    meta["voice"] = voice
    audio = _fit(speech.audio, T * SAMPLES_PER_FRAME)
    loud = frame_loudness(audio)  # of the voice alone: the gestures follow it, not the bed
    audio = _music_bed(audio, meta, float(opts.get("music_bed", 0.0)))
    timing = SpeechTiming(speech.syllable_times, speech.stressed, speech.pauses, loud)
    add_idle(ch, rng, energy=0.8)
    add_cospeech(ch, rng, timing, energy=float(rng.uniform(0.7, 1.15)),
                 causal=bool(opts.get("causal_gestures", False)))
    meta.update(
        syllable_times=_times(speech.syllable_times),
        stressed=[bool(b) for b in speech.stressed],
        onset_times=_times(speech.syllable_times),
        word_starts=_times(speech.word_starts),
        word_ends=_times(speech.word_ends),
        pauses=[[round(a, 4), round(b, 4)] for a, b in speech.pauses],
    )
    return audio


MUSIC_BED_DB = (-26.0, -16.0)  # a music bed's level against the voice's RMS


def _music_bed(voice: F32, meta: dict[str, Any], share: float) -> F32:
    """With probability ``share``, quiet background music under the voice (a radio in the
    room, a jingle under a reply): speech that must not be danced to (issue 18, item 6).
    Drawn from its own random stream, so the voice and the motion are the clip's own
    either way."""
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"music_bed must be a share in [0, 1], got {share}")
    rng = np.random.default_rng(np.random.SeedSequence([int(meta["seed"]), 0xBED]))
    if share == 0.0 or rng.random() >= share:
        return voice
    genre = str(rng.choice(sorted(GENRES)))
    bpm, db = float(rng.uniform(80, 140)), float(rng.uniform(*MUSIC_BED_DB))
    bed = _fit(render_music(genre, bpm, len(voice) / SAMPLE_RATE,
                            seed=int(rng.integers(0, 2**31))).audio, len(voice))
    meta["music_bed"] = {"genre": genre, "bpm": round(bpm, 2), "db": round(db, 2)}
    return np.clip(under_voice(voice, bed, db), -1.0, 1.0).astype(np.float32)


def check_dance_arm_blend(beats: float) -> float:
    """A dance arm crossfade in beats, within (0, 4]."""
    if not 0.0 < beats <= 4.0:
        raise ValueError(f"dance_arm_blend must be in (0, 4] beats, got {beats}")
    return float(beats)


def _arm_blend(opts: dict[str, Any]) -> float:
    return check_dance_arm_blend(float(opts.get("dance_arm_blend", DANCE_ARM_BLEND)))


def _music_layer(ch: Channels, rng: np.random.Generator, T: int, meta: dict[str, Any],
                 opts: dict[str, Any]) -> F32:
    genre, bpm = opts.get("genre"), opts.get("bpm")
    g = genre if genre is not None else str(rng.choice(sorted(GENRES)))
    if g not in GENRES:
        raise ValueError(f"unknown genre {g!r}; known: {sorted(GENRES)}")
    lo, hi = GENRES[g].bpm_range
    b = float(bpm) if bpm is not None else round(float(rng.uniform(max(70, lo), min(150, hi))), 1)
    music = render_music(g, b, T / FPS, seed=int(rng.integers(0, 2**31)))
    audio = _fit(music.audio, T * SAMPLES_PER_FRAME)
    add_idle(ch, rng, energy=0.5, glances=False, weight_shifts=False)
    add_dance(ch, rng, music.beat_times, music.downbeat_times, g, b, arm_blend=_arm_blend(opts))
    meta.update(genre=g, bpm=b, beat_times=_times(music.beat_times),
                downbeat_times=_times(music.downbeat_times))
    return audio


# --- turns: stretches of speech, silence and music with abrupt cuts -------------------------

TURN_STRETCH_SECONDS = {"speech": (1.2, 5.0), "silence": (1.0, 3.5), "music": (2.5, 7.0)}
TURN_STRETCHES: tuple[str, ...] = ("speech", "silence", "music")


def check_turn_stretches(kinds: Sequence[str]) -> tuple[str, ...]:
    """The stretch kinds a turns clip may use, in `TURN_STRETCHES` order; speech or music
    must be among them (silence alone is an idle clip)."""
    bad = set(kinds) - set(TURN_STRETCHES)
    if bad:
        raise ValueError(f"unknown turn stretches {sorted(bad)}; known: {TURN_STRETCHES}")
    if not {"speech", "music"} & set(kinds):
        raise ValueError(f"turn stretches need speech or music, got {sorted(set(kinds))}")
    return tuple(k for k in TURN_STRETCHES if k in kinds)


def _stretch_kinds(rng: np.random.Generator, dur: float,
                   kinds: tuple[str, ...] = TURN_STRETCHES) -> list[tuple[str, float, float]]:
    """(kind, start, cut) of each stretch; silence never follows silence. Speech is drawn
    twice as often as each other kind."""
    pool = [k for k in ("speech", "speech", "silence", "music") if k in kinds]
    sounding = next(k for k in pool if k != "silence")
    out: list[tuple[str, float, float]] = []
    t, last = 0.0, ""
    while t < dur - 0.5:
        kind = str(rng.choice(pool))
        if kind == last == "silence":
            kind = sounding
        lo, hi = TURN_STRETCH_SECONDS[kind]
        cut = min(dur, t + float(rng.uniform(lo, hi)))
        out.append((kind, t, cut))
        t, last = cut, kind
    if out:  # the last stretch runs to the end of the clip
        out[-1] = (out[-1][0], out[-1][1], dur)
    return out


def _layer_delta(ch: Channels, apply: Any) -> dict[str, npt.NDArray[np.float64]]:
    """What ``apply(fresh_channels)`` adds to a rest pose, channel by channel."""
    fresh = Channels(ch.T, ch.fps)
    rest = fresh.copy()
    apply(fresh)
    return {k: v - rest.c[k] for k, v in fresh.c.items() if np.any(v != rest.c[k])}


def _rise_and_settle(t: npt.NDArray[np.float64], d: npt.NDArray[np.float64], t0: float,
                     cut: float, attack: float, settle: float, fps: int,
                     wrap: bool = False) -> npt.NDArray[np.float64]:
    """A stretch's layer ``d``: eased in from ``t0``; after ``cut`` the body winds down:
    the layer's own motion goes on with its clock slowing to a stop (its speed decays as
    exp(-tau / 0.12 s)), while its amplitude eases to zero over ``settle`` seconds. Position
    and velocity stay continuous at the cut (no pop), the body is idle ``settle`` later.
    Yaw offsets return the short way round."""
    out = d * smoothstep((t - t0) / max(attack, 1e-3))
    i = int(np.searchsorted(t, cut))
    if i >= len(t) or i < 1:
        return out
    tau = t[i:] - t[i - 1]
    slow = 0.12 * (1.0 - np.exp(-tau / 0.12))  # the layer's own time since the cut
    src = t[i - 1] + slow
    x = np.interp(src, t, out)  # the layer's pose at its slowed clock (d is known past the cut)
    if wrap:
        x = np.mod(x + np.pi, 2 * np.pi) - np.pi
    out[i:] = x * (1.0 - smoothstep(tau / settle))
    return out


def _turns_layer(ch: Channels, rng: np.random.Generator, T: int, meta: dict[str, Any],
                 opts: dict[str, Any]) -> F32:
    n = T * SAMPLES_PER_FRAME
    dur = T / FPS
    audio = room_tone(n, rng)
    add_idle(ch, rng, energy=float(rng.uniform(0.6, 1.0)))
    stretches = _stretch_kinds(rng, dur, check_turn_stretches(
        opts.get("turn_stretches", TURN_STRETCHES)))
    syllables: list[float] = []
    beats: list[float] = []
    downbeats: list[float] = []
    for kind, t0, cut in stretches:
        if kind == "silence":
            continue
        a, b = int(round(t0 * SAMPLE_RATE)), min(n, int(round(cut * SAMPLE_RATE)))
        length = (b - a) / SAMPLE_RATE
        track = np.zeros(n, dtype=np.float32)
        if kind == "speech":
            voice = opts.get("voice") or ("espeak" if rng.random() < DEFAULT_ESPEAK_SHARE else "babble")
            if voice == "espeak" and not espeak_available():
                voice = "babble"
            seed = int(rng.integers(0, 2**31))
            speech = (synthesize_speech(length, seed=seed, engine="espeak") if voice == "espeak"
                      else synthesize_babble(length, seed=seed))
            track[a:b] = _fit(speech.audio, b - a)
            keep = speech.syllable_times < length
            syl = speech.syllable_times[keep] + t0
            pauses = [(0.0, t0), *[(p0 + t0, p1 + t0) for p0, p1 in speech.pauses], (cut, dur + 1.0)]
            timing = SpeechTiming(syl, speech.stressed[keep], pauses, frame_loudness(track))
            energy = float(rng.uniform(0.7, 1.15))
            delta = _layer_delta(ch, lambda c, tm=timing, e=energy: add_cospeech(
                c, rng, tm, e, causal=bool(opts.get("causal_gestures", False))))
            syllables.extend(float(x) for x in syl)
        else:
            genre = str(rng.choice(sorted(GENRES)))
            lo, hi = GENRES[genre].bpm_range
            bpm = round(float(rng.uniform(max(70, lo), min(150, hi))), 1)
            music = render_music(genre, bpm, length, seed=int(rng.integers(0, 2**31)))
            track[a:b] = _fit(music.audio, b - a)
            bt = np.asarray(music.beat_times) + t0
            db = np.asarray(music.downbeat_times) + t0
            bt, db = bt[bt < cut], db[db < cut]
            # no turns: a cut while facing away would need a slow turn back, not a stop
            delta = _layer_delta(ch, lambda c, bt=bt, db=db, g=genre, bpm=bpm:
                                 add_dance(c, rng, bt, db, g, bpm, turns=False,
                                           arm_blend=_arm_blend(opts)))
            beats.extend(float(x) for x in bt)
            downbeats.extend(float(x) for x in db)
        # a 5 ms fade at the cut: abrupt to the ear, but no click
        fade = min(b - a, int(0.005 * SAMPLE_RATE))
        if fade:
            track[b - fade:b] *= np.linspace(1.0, 0.0, fade, dtype=np.float32)
        audio += track
        attack, settle = float(rng.uniform(0.15, 0.3)), float(rng.uniform(0.45, 0.6))
        for name, d in delta.items():
            ch.add(name, _rise_and_settle(ch.t, d, t0, cut, attack, settle, ch.fps,
                                          wrap="yaw" in name))
    meta.update(
        stretches=[[k, round(t0, 4), round(c, 4)] for k, t0, c in stretches],
        onset_times=_times(syllables), syllable_times=_times(syllables),
        beat_times=_times(beats), downbeat_times=_times(downbeats),
    )
    return np.clip(audio, -1.0, 1.0).astype(np.float32)


def _idle_layer(ch: Channels, rng: np.random.Generator, T: int) -> F32:
    add_idle(ch, rng, energy=float(rng.uniform(0.6, 1.2)))
    return room_tone(T * SAMPLES_PER_FRAME, rng)


def _pick_action(rng: np.random.Generator, exclude: tuple[str, ...],
                 builtin_share: float = 0.6) -> str:
    builtin = [n for n, f in ACTION_FAMILIES.items() if f.builtin and n not in exclude]
    extra = [n for n, f in ACTION_FAMILIES.items() if not f.builtin and n not in exclude]
    pool = builtin if (rng.random() < builtin_share or not extra) else extra
    if not pool:
        raise ValueError("every action is excluded")
    return str(rng.choice(pool))


def exemplar_clip(action: str, seed: int) -> MotionClip:
    """One seeded variation of an action family member, performed alone: 2-3 s for a
    gesture; for a posture ~2 s of holding it (already in the posture at frame 0)."""
    fam = action_family(action)
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0xE4E, _action_code(action)]))
    if fam.kind == "posture":
        T = int(round(2.0 * FPS))
        ch = Channels(T)
        add_idle(ch, rng, energy=0.5, glances=False, weight_shifts=False)
        fam.apply(ch, rng, -2.0, T / FPS)
        return to_motion(ch)
    lo, hi = fam.seconds
    dur = float(rng.uniform(lo, hi))
    total = float(np.clip(dur + 0.35, 2.0, 3.0))
    T = int(round(total * FPS))
    ch = Channels(T)
    add_idle(ch, rng, energy=0.5, glances=False, weight_shifts=False)
    t0 = float(rng.uniform(0.1, 0.25))
    fam.apply(ch, rng, t0, min(T / FPS - 0.05, t0 + dur))
    return to_motion(ch)


def _action_code(action: str) -> int:
    if is_procedural(action):  # "proc:<k>": the number, not the name's first 8 bytes
        return (0x50524F43 + int(action[len(PROCEDURAL_PREFIX):])) % (2**31)
    return int.from_bytes(action.encode()[:8].ljust(8, b"\0"), "little") % (2**31)


def generate_clip(kind: str, seed: int, seconds: float | None = None, **opts: Any) -> CorpusClip:
    """One corpus clip. `seconds` defaults to a seeded length in [8, 20] s (exemplar: the
    action's own length). Options:

    - speech (and speech episodes): ``voice`` ("babble" | "espeak"; default: espeak-ng
      for ``espeak_share`` (0.3) of clips when it is installed, babble otherwise),
      ``music_bed`` (default 0: the share of clips with quiet music under the voice,
      `MUSIC_BED_DB` against it; the motion stays co-speech), ``causal_gestures``
      (default False: gestures rise before their phrase is heard; `add_cospeech`);
    - turns: ``voice``, ``causal_gestures``, ``turn_stretches`` (default all of
      `TURN_STRETCHES`: the kinds of stretch the clip strings together);
    - music (and music in turns and episodes): ``genre`` (one of `GENRES`), ``bpm``,
      ``dance_arm_blend`` (default `DANCE_ARM_BLEND`, 0.4: the beats over which one arm
      pattern crossfades into the next);
    - action_episode: ``action`` (default: seeded pick, 60 % built-ins), ``audio``
      ("speech" | "music" | "idle", default mostly speech), ``exemplar_seed``;
    - action_episode / exemplar: ``exclude_actions`` (default `DEFAULT_EXCLUDE`: held out);
    - exemplar: ``action``.
    """
    if kind not in KINDS:
        raise ValueError(f"unknown corpus kind {kind!r}; known: {KINDS}")
    rng = _rng(seed, kind)
    exclude = tuple(opts.get("exclude_actions", DEFAULT_EXCLUDE))
    meta: dict[str, Any] = {"kind": kind, "seed": int(seed)}

    if kind == "exemplar":
        action = opts.get("action") or _pick_action(rng, exclude, 0.5)
        motion = exemplar_clip(action, seed)
        audio = room_tone(motion.num_frames * SAMPLES_PER_FRAME, rng)
        fam = action_family(action)
        meta.update(action=action, action_kind=fam.kind, action_start_frame=0,
                    action_end_frame=motion.num_frames)
        return CorpusClip(kind, audio, motion, meta)

    T = _num_frames(rng, seconds)
    ch = Channels(T)
    if kind == "speech":
        audio = _speech_layer(ch, rng, T, meta, opts)
    elif kind == "music":
        audio = _music_layer(ch, rng, T, meta, opts)
    elif kind == "idle":
        audio = _idle_layer(ch, rng, T)
    elif kind == "turns":
        audio = _turns_layer(ch, rng, T, meta, opts)
    else:  # action_episode
        source = opts.get("audio") or str(rng.choice(["speech", "music", "idle"],
                                                     p=[0.7, 0.15, 0.15]))
        if source == "speech":
            audio = _speech_layer(ch, rng, T, meta, opts)
        elif source == "music":
            audio = _music_layer(ch, rng, T, meta, opts)
        elif source == "idle":
            audio = _idle_layer(ch, rng, T)
        else:
            raise ValueError(f"unknown episode audio {source!r}")
        action = opts.get("action") or _pick_action(rng, exclude)
        fam = action_family(action)
        dur_s = T / FPS
        length = float(rng.uniform(*fam.seconds))
        if fam.kind == "posture":
            t0 = float(rng.uniform(0.15, 0.6)) * dur_s
            t1 = dur_s
        else:
            length = min(length, 0.8 * dur_s)
            t0 = float(rng.uniform(min(1.0, 0.1 * dur_s), max(1.0, dur_s - length - 0.8)))
            t1 = t0 + length
        if action == "neutral":
            # Neutral means "drop the mood": the episode starts in another posture that
            # lets go at t0, after which the body is back to its plain audio-driven self.
            prior = str(rng.choice(NEUTRAL_PRIORS))
            moody = ch.copy()
            ACTION_FAMILIES[prior].apply(moody, rng, -2.0, dur_s)
            release = 1.0 - smoothstep((ch.t - t0) / float(rng.uniform(0.5, 0.8)))
            for name, base in ch.c.items():
                ch.c[name] = base + (moody.c[name] - base) * release
            meta["prior_posture"] = prior
        else:
            fam.apply(ch, rng, t0, t1)
        ex_seed = int(opts.get("exemplar_seed", int(rng.integers(0, 2**31))))
        exemplar = exemplar_clip(action, ex_seed)
        meta.update(audio=source, action=action, action_kind=fam.kind,
                    action_start_frame=int(round(t0 * FPS)),
                    action_end_frame=min(T, int(round(t1 * FPS))),
                    exemplar_seed=ex_seed)
        return CorpusClip(kind, audio, to_motion(ch), meta, exemplar)
    return CorpusClip(kind, audio, to_motion(ch), meta)
