"""generate_clip: determinism, alignment, plausible bodies, audio-locked motion."""

from __future__ import annotations

import json

import numpy as np
import pytest

from echoagent.audio.features import detect_onsets, onset_strength
from echoagent.constants import FPS, SAMPLES_PER_FRAME
from echoagent.corpus import KINDS, generate_clip
from echoagent.eval.metrics import beat_align_dance, beat_align_gesture
from echoagent.motion.fk import forward_kinematics
from echoagent.motion.skeleton import JOINT_INDEX as J


def _pos(clip):  # world joint positions (T, J, 3)
    return forward_kinematics(clip.motion.root_pos, clip.motion.rotations)


@pytest.mark.parametrize("kind", KINDS)
def test_same_seed_same_clip_and_lengths_align(kind: str) -> None:
    a = generate_clip(kind, seed=5, seconds=6.0)
    b = generate_clip(kind, seed=5, seconds=6.0)
    c = generate_clip(kind, seed=6, seconds=6.0)
    assert np.array_equal(a.audio, b.audio)
    assert np.array_equal(a.motion.rotations, b.motion.rotations)
    assert np.array_equal(a.motion.root_pos, b.motion.root_pos)
    assert a.meta == b.meta
    assert not np.array_equal(a.motion.rotations, c.motion.rotations)
    assert a.audio.dtype == np.float32 and a.audio.ndim == 1
    assert len(a.audio) == a.motion.num_frames * SAMPLES_PER_FRAME
    assert a.motion.fps == 30
    assert np.max(np.abs(a.audio)) <= 1.0
    norms = np.linalg.norm(a.motion.rotations, axis=-1)
    assert np.allclose(norms, 1.0, atol=1e-5)
    assert np.all(np.isfinite(a.motion.root_pos))
    json.dumps(a.meta)  # JSON-able
    assert a.meta["seed"] == 5 and a.meta["kind"] == kind
    if kind != "exemplar":
        assert a.motion.num_frames == 180


def test_default_length_is_8_to_20_seconds() -> None:
    for s in range(6):
        clip = generate_clip("idle", seed=s)
        assert 8.0 <= clip.seconds <= 20.0


def test_unknown_kind_and_options_fail_clearly() -> None:
    with pytest.raises(ValueError, match="unknown corpus kind"):
        generate_clip("karaoke", seed=0)
    with pytest.raises(ValueError, match="unknown genre"):
        generate_clip("music", seed=0, seconds=4.0, genre="polka")
    with pytest.raises(KeyError, match="unknown action"):
        generate_clip("action_episode", seed=0, seconds=6.0, action="moonwalk")


@pytest.mark.parametrize("kind", ["speech", "idle"])
def test_body_stands_on_planted_feet(kind: str) -> None:
    """Hands hang at the sides at rest, the head is up, and the feet do not skate."""
    clip = generate_clip(kind, seed=2, seconds=10.0)
    p = _pos(clip)
    head = p[:, J["head"]]
    assert np.all(head[:, 1] > 1.35)
    for foot in ("leftFoot", "rightFoot", "leftToes", "rightToes"):
        f = p[:, J[foot]]
        assert np.all(f[:, 1] > -0.01) and np.all(f[:, 1] < 0.08)  # on the floor
        slide = np.linalg.norm(np.diff(f[:, [0, 2]], axis=0), axis=1).sum()
        assert slide < 0.02, f"{foot} skated {slide:.3f} m"
    # left hand on the left (+X), right on the right, both below the chest at frame 0
    assert p[0, J["leftHand"], 0] > 0.15 and p[0, J["rightHand"], 0] < -0.15
    assert p[0, J["leftHand"], 1] < p[0, J["chest"], 1]


def test_music_dance_steps_on_the_beat_and_beats_match_audio() -> None:
    clip = generate_clip("music", seed=3, seconds=16.0, genre="house", bpm=124.0)
    beats = np.array(clip.meta["beat_times"])
    assert clip.meta["genre"] == "house" and clip.meta["bpm"] == 124.0
    assert np.allclose(np.diff(beats), 60.0 / 124.0, atol=1e-3)
    # The audio's onsets fall on the beat grid (kick on every beat in house).
    onsets = detect_onsets(clip.audio)
    d = np.min(np.abs(beats[:, None] - onsets[None, :]), axis=1)
    assert np.mean(d < 0.05) > 0.8
    # And the motion is locked to the beats: much better than to a shifted grid.
    p = _pos(clip)
    aligned = beat_align_dance(p, beats)
    shifted = np.mean([beat_align_dance(p, beats + f * 60.0 / 124.0) for f in (0.25, 0.5, 0.75)])
    assert aligned > 0.8 and aligned > shifted + 0.15, (aligned, shifted)


def test_music_feet_only_move_when_stepping() -> None:
    clip = generate_clip("music", seed=4, seconds=12.0, genre="pop")
    p = _pos(clip)
    for foot in ("leftToes", "rightToes"):
        y = p[:, J[foot], 1]
        v = np.linalg.norm(np.diff(p[:, J[foot], :][:, [0, 2]], axis=0), axis=1)
        grounded = (y[1:] < 0.012) & (y[:-1] < 0.012)
        # Sliding while on the ground stays tiny (pivots allowed): < 4 mm per frame.
        assert np.all(v[grounded] < 0.004), np.max(v[grounded])


def test_gestures_peak_on_stressed_syllables() -> None:
    """Speed minima of the upper body (the stroke extremes) sit on stressed syllables:
    alignment with the true syllable times beats alignment with shifted ones."""
    true_scores, shifted_scores = [], []
    for seed in range(4):
        clip = generate_clip("speech", seed=seed, seconds=14.0)
        syl = np.array(clip.meta["syllable_times"])
        stressed = syl[np.array(clip.meta["stressed"], dtype=bool)]
        p = _pos(clip)
        true_scores.append(beat_align_gesture(p, stressed))
        shifted_scores.append(beat_align_gesture(p, stressed + 0.1))
    assert np.mean(true_scores) > np.mean(shifted_scores) + 0.03, (true_scores, shifted_scores)


def test_speech_clip_audio_matches_its_syllables() -> None:
    clip = generate_clip("speech", seed=9, seconds=12.0)
    syl = np.array(clip.meta["syllable_times"])
    assert 3.0 < len(syl) / 12.0 < 6.5
    env = onset_strength(clip.audio)
    times = np.arange(len(env)) * 0.01
    # There is acoustic energy change near syllable onsets, and silence in pauses.
    near = np.interp(syl, times, env)
    assert np.mean(near) > np.mean(env)
    frames = clip.audio[: len(clip.audio) // 800 * 800].reshape(-1, 800)
    rms = np.sqrt((frames.astype(np.float64) ** 2).mean(axis=1))
    for a, b in clip.meta["pauses"]:
        if b - a > 0.3:
            mid = int((a + b) / 2 * 30)
            assert rms[mid] < 0.05 * rms.max()


def test_espeak_voice_clips_are_aligned_and_fall_back_to_babble(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import shutil

    import echoagent.corpus.clips as clips_mod

    if shutil.which("espeak-ng"):
        clip = generate_clip("speech", seed=4, seconds=9.0, voice="espeak")
        assert clip.meta["voice"] == "espeak" and clip.meta["text"]
        assert len(clip.audio) == clip.motion.num_frames * SAMPLES_PER_FRAME
        syl = np.array(clip.meta["syllable_times"])
        assert len(syl) > 10 and syl.max() < 9.0
        again = generate_clip("speech", seed=4, seconds=9.0, voice="espeak")
        assert np.array_equal(clip.audio, again.audio)
    monkeypatch.setattr(clips_mod, "espeak_available", lambda: False)
    clip = generate_clip("speech", seed=4, seconds=9.0, voice="espeak")
    assert clip.meta["voice"] == "babble"
    with pytest.raises(ValueError, match="unknown voice"):
        generate_clip("speech", seed=4, seconds=3.0, voice="opera")


@pytest.mark.parametrize("kind", ["speech", "music", "idle", "action_episode"])
@pytest.mark.parametrize("seconds", [0.3, 1.0])
def test_very_short_clips_still_align(kind: str, seconds: float) -> None:
    clip = generate_clip(kind, seed=1, seconds=seconds)
    assert len(clip.audio) == clip.motion.num_frames * SAMPLES_PER_FRAME
    assert np.all(np.isfinite(clip.motion.rotations)) and np.all(np.isfinite(clip.audio))
    if kind == "action_episode":
        assert 0 <= clip.meta["action_start_frame"] < clip.meta["action_end_frame"]
        assert clip.meta["action_end_frame"] <= clip.motion.num_frames


def _joint_speed(clip):  # mean joint speed per frame (m/s), (T-1,)
    pos = _pos(clip)
    return np.linalg.norm(np.diff(pos, axis=0), axis=-1).mean(-1) * clip.motion.fps


def test_turns_clips_follow_what_is_heard_now() -> None:
    """Stretches of speech, silence and music one after another: loud where something
    plays, room tone in silence; the body moves with the loud stretches, is calm in the
    silences, and after a cut it decelerates to idle (no pop) within 0.6 s."""
    loud_speed, calm_speed, settled, jerks, inside = [], [], [], [], []
    for seed in range(8):
        clip = generate_clip("turns", seed=seed, seconds=20.0)
        stretches = clip.meta["stretches"]
        assert stretches[0][1] == 0.0 and stretches[-1][2] == pytest.approx(20.0)
        assert all(a[2] == b[1] for a, b in zip(stretches, stretches[1:], strict=False))
        assert not any(a[0] == b[0] == "silence" for a, b in zip(stretches, stretches[1:], strict=False))
        speed = _joint_speed(clip)
        acc = np.abs(np.diff(speed)) * 30
        for i, (kind, t0, t1) in enumerate(stretches):
            a, b = int(t0 * 30) + 9, int(t1 * 30)
            rms = float(np.sqrt(np.mean(clip.audio[a * 800 : b * 800] ** 2))) if b > a else 0.0
            if kind == "silence":
                assert rms < 10 ** (-38 / 20)  # room tone only
                if b - a > 24:  # past the previous stretch's 0.6 s settling
                    calm_speed.append(speed[a + 9 : b].mean())
                continue
            if b - a > 30:  # (a stretch cut short by the clip's end may be a breath)
                assert rms > 10 ** (-36 / 20), (seed, kind)
                loud_speed.append(speed[a:b].mean())
                inside.append(np.percentile(acc[a:b], 99))
            nxt = stretches[i + 1][0] if i + 1 < len(stretches) else None
            if nxt == "silence" and stretches[i + 1][2] - t1 > 1.0:
                settled.append(speed[b + 18 : b + 30].mean())  # 0.6-1.0 s after the cut
                jerks.append(acc[b - 2 : b + 30].max())
    idle = float(np.median(calm_speed))
    assert np.median(loud_speed) > 3.0 * idle
    assert np.median(settled) < 1.5 * idle
    assert max(jerks) < 2.0 * max(inside)  # the stop is no harder than the motion itself


def test_corpus_build_mix_and_music_bed_options(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from typer.testing import CliRunner

    from echoagent.cli import app
    from echoagent.corpus import load_corpus, read_manifest

    runner = CliRunner()
    out = tmp_path / "c"
    res = runner.invoke(app, ["corpus", "build", "--hours", "0.05", "--out", str(out),
                              "--mix", "turns=0.5", "--music-bed", "0.2",
                              "--turn-stretches", "speech, silence", "--dance-arm-blend", "1"])
    assert res.exit_code == 0, res.output
    m = read_manifest(out)
    assert m["counts"]["turns"] > 0 and m["mix"]["turns"] == 0.5
    assert m["music_bed"] == 0.2 and m["turn_stretches"] == ["speech", "silence"]
    assert m["dance_arm_blend"] == 1.0
    for clip in load_corpus(out):
        if clip.kind == "turns":
            assert {k for k, _a, _b in clip.meta["stretches"]} <= {"speech", "silence"}
    odd = runner.invoke(app, ["corpus", "build", "--hours", "0.05", "--out", str(out),
                              "--turn-stretches", "silence"])
    assert odd.exit_code != 0 and "speech or music" in odd.output
    assert m["mix"]["speech"] == 0.38  # the other kinds keep the default's shares
    bad = runner.invoke(app, ["corpus", "build", "--hours", "0.05", "--out", str(out),
                              "--mix", "turns"])
    assert bad.exit_code != 0 and "KIND=SHARE" in bad.output


def test_music_bed_puts_quiet_music_under_the_voice_and_keeps_the_motion() -> None:
    """A speech clip with a music bed has the same voice and motion as the same clip
    without it; the difference is music 16-26 dB under the voice; share 0 is the default
    clip, a share outside [0, 1] is refused."""
    from echoagent.corpus.clips import MUSIC_BED_DB

    plain = generate_clip("speech", seed=3, seconds=6.0, voice="babble")
    bed = generate_clip("speech", seed=3, seconds=6.0, voice="babble", music_bed=1.0)
    assert np.array_equal(bed.motion.rotations, plain.motion.rotations)
    assert np.array_equal(bed.motion.root_pos, plain.motion.root_pos)
    music = bed.audio.astype(np.float64) - plain.audio
    db = 10 * np.log10(np.mean(music**2) / np.mean(plain.audio.astype(np.float64) ** 2))
    assert MUSIC_BED_DB[0] - 0.5 <= db <= MUSIC_BED_DB[1] + 0.5
    assert bed.meta["music_bed"]["genre"] and abs(bed.meta["music_bed"]["db"] - db) < 0.5
    none = generate_clip("speech", seed=3, seconds=6.0, voice="babble", music_bed=0.0)
    assert np.array_equal(none.audio, plain.audio) and "music_bed" not in none.meta
    shares = [("music_bed" in generate_clip("speech", seed=s, seconds=2.0, voice="babble",
                                            music_bed=0.5).meta) for s in range(24)]
    assert 4 <= sum(shares) <= 20  # about half
    with pytest.raises(ValueError, match="music_bed"):
        generate_clip("speech", seed=3, seconds=2.0, music_bed=1.5)


def _wrist_height(clip) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Per frame: the higher wrist above the hips (m)."""
    pos = _pos(clip)
    return np.maximum(pos[:, J["leftHand"], 1], pos[:, J["rightHand"], 1]) - pos[:, J["hips"], 1]


def test_causal_gestures_rise_only_once_their_phrase_is_heard() -> None:
    """With ``causal_gestures`` a phrase's arms are still at rest until its first
    syllable, then rise as in the default clip; the audio and the rest of the clip are
    the default's (the same draws)."""
    risen_early = 0
    for seed in range(6):
        plain = generate_clip("speech", seed=seed, seconds=6.0, voice="babble")
        causal = generate_clip("speech", seed=seed, seconds=6.0, voice="babble",
                               causal_gestures=True)
        assert np.array_equal(causal.audio, plain.audio)
        first = int(plain.meta["syllable_times"][0] * FPS)
        rest = _wrist_height(generate_clip("idle", seed=seed, seconds=6.0)).max()
        # before anything is heard the arms hang as in an idle clip
        assert _wrist_height(causal)[: first + 1].max() < rest + 0.03
        risen_early += int(_wrist_height(plain)[: first + 1].max() > rest + 0.05)
        # the same gestures, each a moment later: still raised, and up no longer than before
        if _wrist_height(plain).max() > rest + 0.1:
            assert _wrist_height(causal).max() > rest + 0.07
        up = [float(np.mean(_wrist_height(c) > rest + 0.05)) for c in (causal, plain)]
        assert up[0] <= up[1] + 0.01
    assert risen_early >= 2  # the default anticipates: some clips start with the arms up


def test_corpus_plan_passes_causal_gestures_to_speaking_kinds_only() -> None:
    from echoagent.corpus.shards import plan_corpus

    mix = {"speech": 1.0, "music": 1.0, "turns": 1.0, "action_episode": 1.0, "idle": 1.0}
    plain = plan_corpus(0.1, seed=1, mix=mix)
    causal = plan_corpus(0.1, seed=1, mix=mix, causal_gestures=True)
    assert plain == [(k, s, {o: v for o, v in opts.items() if o != "causal_gestures"})
                     for k, s, opts in causal]
    for kind, _seed, opts in causal:
        assert ("causal_gestures" in opts) == (kind in ("speech", "action_episode", "turns"))


def test_turn_stretches_limit_a_turns_clip_to_the_kinds_asked_for() -> None:
    """Without music among the stretches a turns clip is speech and silence only: no music
    stretch, no beats, and still never two silences in a row; the default is unchanged."""
    from echoagent.corpus.clips import TURN_STRETCHES

    kinds_seen: set[str] = set()
    for seed in range(6):
        clip = generate_clip("turns", seed=seed, seconds=20.0, voice="babble",
                             turn_stretches=("speech", "silence"))
        kinds = [k for k, _a, _b in clip.meta["stretches"]]
        kinds_seen |= set(kinds)
        assert clip.meta["beat_times"] == []
        assert not any(a == b == "silence" for a, b in zip(kinds, kinds[1:], strict=False))
        default = generate_clip("turns", seed=seed, seconds=20.0, voice="babble")
        same = generate_clip("turns", seed=seed, seconds=20.0, voice="babble",
                             turn_stretches=TURN_STRETCHES)
        assert np.array_equal(same.audio, default.audio)
        assert same.meta["stretches"] == default.meta["stretches"]
    assert kinds_seen == {"speech", "silence"}
    only_music = generate_clip("turns", seed=0, seconds=20.0, turn_stretches=("music", "silence"))
    assert {k for k, _a, _b in only_music.meta["stretches"]} <= {"music", "silence"}
    for bad in (("silence",), ("speech", "singing")):
        with pytest.raises(ValueError, match="turn stretches"):
            generate_clip("turns", seed=0, seconds=8.0, turn_stretches=bad)


def test_corpus_plan_passes_turn_stretches_to_turns_clips_only() -> None:
    from echoagent.corpus.shards import plan_corpus
    from echoagent.errors import ConfigurationError

    mix = {"speech": 1.0, "turns": 1.0, "idle": 1.0}
    plain = plan_corpus(0.1, seed=2, mix=mix)
    narrow = plan_corpus(0.1, seed=2, mix=mix, turn_stretches=("silence", "speech"))
    assert plain == [(k, s, {o: v for o, v in opts.items() if o != "turn_stretches"})
                     for k, s, opts in narrow]
    for kind, _seed, opts in narrow:
        assert opts.get("turn_stretches") == (("speech", "silence") if kind == "turns" else None)
    with pytest.raises(ConfigurationError, match="turn stretches"):
        plan_corpus(0.1, seed=2, mix=mix, turn_stretches=("dance",))


def _arm_turn_per_frame(clip) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Degrees each upper arm turns between consecutive frames, (T-1, 2)."""
    from echoagent.motion.rotations import quat_angle

    q = clip.motion.rotations[:, [J["leftUpperArm"], J["rightUpperArm"]]]
    return np.degrees(quat_angle(q[1:], q[:-1]))


def test_a_longer_dance_arm_blend_slows_the_arm_pattern_changes_only() -> None:
    """The dance's arm patterns crossfade over `dance_arm_blend` beats: a one-beat blend
    takes the fastest whole-arm swings down, keeps the audio, the beats and the legs, and
    the default (0.4 beat) is the clip it always was."""
    from echoagent.corpus.clips import DANCE_ARM_BLEND

    fast, slow = [], []
    for seed in range(4):
        default = generate_clip("music", seed=seed, seconds=16.0)
        same = generate_clip("music", seed=seed, seconds=16.0, dance_arm_blend=DANCE_ARM_BLEND)
        blended = generate_clip("music", seed=seed, seconds=16.0, dance_arm_blend=1.0)
        assert np.array_equal(same.motion.rotations, default.motion.rotations)
        assert np.array_equal(blended.audio, default.audio)
        assert blended.meta["beat_times"] == default.meta["beat_times"]
        legs = [J[n] for n in ("leftUpperLeg", "rightUpperLeg", "leftLowerLeg", "rightLowerLeg")]
        assert np.array_equal(blended.motion.rotations[:, legs], default.motion.rotations[:, legs])
        fast.append(_arm_turn_per_frame(default).max())
        slow.append(_arm_turn_per_frame(blended).max())
    assert max(slow) < 0.7 * max(fast), (fast, slow)
    turns = generate_clip("turns", seed=1, seconds=20.0, turn_stretches=("music", "silence"),
                          dance_arm_blend=2.0)
    assert turns.meta["beat_times"]  # the option reaches a turns clip's music too
    with pytest.raises(ValueError, match="dance_arm_blend"):
        generate_clip("music", seed=0, seconds=6.0, dance_arm_blend=0.0)


def test_corpus_plan_passes_the_dance_arm_blend_to_dancing_kinds_only() -> None:
    from echoagent.corpus.shards import plan_corpus
    from echoagent.errors import ConfigurationError

    plain = plan_corpus(0.3, seed=3)
    blended = plan_corpus(0.3, seed=3, dance_arm_blend=1.0)
    assert plain == [(k, s, {o: v for o, v in opts.items() if o != "dance_arm_blend"})
                     for k, s, opts in blended]
    for kind, _seed, opts in blended:
        dancing = kind in ("music", "action_episode", "turns")
        assert opts.get("dance_arm_blend") == (1.0 if dancing else None)
    with pytest.raises(ConfigurationError, match="dance_arm_blend"):
        plan_corpus(0.1, seed=3, dance_arm_blend=-1.0)


def test_corpus_plan_passes_the_music_bed_to_speech_clips_only() -> None:
    from echoagent.corpus.shards import plan_corpus
    from echoagent.errors import ConfigurationError

    assert plan_corpus(0.2, seed=1) == [
        (k, s, {o: v for o, v in opts.items() if o != "music_bed"})
        for k, s, opts in plan_corpus(0.2, seed=1, music_bed=0.3)]
    for kind, _seed, opts in plan_corpus(0.2, seed=1, music_bed=0.3):
        assert ("music_bed" in opts) == (kind in ("speech", "action_episode"))
    with pytest.raises(ConfigurationError, match="music_bed"):
        plan_corpus(0.2, music_bed=-0.1)
