"""How the body follows what it hears in a recording: joint speed and gesture space per
stretch (talking, silence, music, gestures sent by tool calls).

    python -m echoagent.eval.demo RECORDING_DIR [RECORDING_DIR ...]

A recording is what `echoagent simulate` (or a `Recorder`) writes: ``motion.bvh``,
``audio.wav`` and ``timeline.jsonl``. Every motion frame gets one label:

* ``gesture``: inside an action sent with ``send_action`` (``action_started`` to its end);
* ``music``: between ``music_started`` and ``music_stopped``;
* ``talking``: audible audio (over -45 dBFS) and the pauses shorter than ``pause_s``
  between audible frames;
* ``silence``: quiet for at least ``pause_s``; its first ``settle_s`` (the time the body is
  given to calm down after a stop) is labelled ``settling`` instead.

Speeds are the mean joint speed of the body joints (`echoagent.eval.metrics.idleness`),
in cm/s. Gesture space: wrist height above the hips and wrist distance in front of the
chest, in the body's own heading frame, in cm.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, FRAMES_PER_STEP
from echoagent.motion.clip import MotionClip

LABELS = ("talking", "silence", "settling", "music", "gesture")


@dataclass(frozen=True)
class StretchStats:
    seconds: float
    speed_cm_s: float
    wrist_height_cm: float  # above the hips
    wrist_forward_cm: float  # in front of the chest


def _steps_between(timeline: Path, start: str, stop: str) -> list[tuple[int, int]]:
    """(first step, step after the last) of each span opened by an event of kind ``start``
    and closed by ``stop`` (or by the span's own ``until_seq``)."""
    spans: list[tuple[int, int]] = []
    open_at: int | None = None
    open_until: int | None = None
    last = 0
    for line in timeline.read_text().splitlines():
        rec = json.loads(line)
        if rec.get("type") != "packet":
            continue
        seq = int(rec["seq"])
        last = seq
        if open_at is not None and open_until is not None and seq >= open_until:
            spans.append((open_at, open_until))
            open_at = open_until = None
        for ev in rec.get("events", []):
            if ev.get("kind") == start:
                if open_at is not None:
                    spans.append((open_at, seq))
                open_at, open_until = seq, ev.get("until_seq")
            elif ev.get("kind") == stop and open_at is not None:
                spans.append((open_at, int(ev.get("seq", seq))))
                open_at = open_until = None
    if open_at is not None:
        spans.append((open_at, open_until if open_until is not None else last + 1))
    return spans


def frame_labels(audio: npt.NDArray[np.float32], sr: int, timeline: Path, n_frames: int,
                 pause_s: float = 1.0, settle_s: float = 0.6) -> npt.NDArray[np.str_]:
    """One label of `LABELS` per motion frame (see the module docstring)."""
    from echoagent.eval.metrics import silent_frames

    quiet = silent_frames(audio, sr, n_frames)
    labels = np.where(quiet, "silence", "talking").astype("<U8")
    # a quiet run shorter than pause_s between sounds is a pause in the talking
    runs = np.flatnonzero(np.diff(np.r_[0, quiet.astype(np.int8), 0]))
    pause = int(round(pause_s * FPS))
    settle = int(round(settle_s * FPS))
    for a, b in zip(runs[::2], runs[1::2], strict=True):
        if b - a < pause and a > 0 and b < n_frames:
            labels[a:b] = "talking"
        elif a > 0:
            labels[a : min(b, a + settle)] = "settling"
    for kind, (start, stop) in (("music", ("music_started", "music_stopped")),
                                ("gesture", ("action_started", "action_ended"))):
        for s0, s1 in _steps_between(timeline, start, stop):
            labels[s0 * FRAMES_PER_STEP : s1 * FRAMES_PER_STEP] = kind
    return labels


def stretch_stats(recording: Path | str) -> dict[str, StretchStats]:
    """`StretchStats` per label present in ``recording`` (a directory)."""
    from echoagent.audio.wav import read_wav
    from echoagent.avatar.export import load_recording

    rec = Path(recording)
    played = load_recording(rec)  # the generated 30 fps frames (the BVH is upsampled)
    clip = MotionClip(played.root_pos.astype(np.float32), played.rotations.astype(np.float32))
    audio, sr = read_wav(rec / "audio.wav")
    labels = frame_labels(audio, sr, rec / "timeline.jsonl", clip.num_frames)
    return {label: _clip_stats(clip, labels == label) for label in LABELS
            if (labels == label).sum() >= 2}


def _clip_stats(clip: MotionClip, mask: npt.NDArray[np.bool_] | None = None) -> StretchStats:
    """`StretchStats` of the frames of ``clip`` (30 fps) where ``mask`` is true (all)."""
    from echoagent.eval.geometry import gesture_space
    from echoagent.eval.metrics import idleness
    from echoagent.motion.fk import forward_kinematics

    m = np.ones(clip.num_frames, bool) if mask is None else mask
    pos = forward_kinematics(clip.root_pos, clip.rotations)
    height, forward = gesture_space(pos, m)
    return StretchStats(
        seconds=float(m.sum()) / FPS,
        speed_cm_s=100.0 * idleness(pos, mask=m),
        wrist_height_cm=height,
        wrist_forward_cm=forward,
    )


def _longest_run(mask: npt.NDArray[np.bool_]) -> tuple[int, int]:
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(np.int8), 0]))
    runs = list(zip(edges[::2], edges[1::2], strict=True))
    return max(runs, key=lambda r: r[1] - r[0]) if runs else (0, 0)


def contact_sheets(recording: Path | str, out_dir: Path | str, name: str | None = None,
                   labels: tuple[str, ...] = ("talking", "silence", "music"),
                   frames: int = 6) -> list[Path]:
    """A stick-figure contact sheet (front and side views, the audio underneath) of the
    longest stretch of each label in ``recording``: ``out_dir/NAME-LABEL.png``. Needs
    matplotlib (`echoagent.corpus.preview`)."""
    from echoagent.audio.wav import read_wav
    from echoagent.avatar.export import load_recording
    from echoagent.corpus.preview import render_preview

    rec = Path(recording)
    played = load_recording(rec)
    clip = MotionClip(played.root_pos.astype(np.float32), played.rotations.astype(np.float32))
    audio, sr = read_wav(rec / "audio.wav")
    marks = frame_labels(audio, sr, rec / "timeline.jsonl", clip.num_frames)
    out = []
    for label in labels:
        a, b = _longest_run(marks == label)
        if b - a < frames:
            continue
        picks = [int(v) for v in np.linspace(a, b - 1, frames)]
        lo, hi = max(0, a - FPS), min(clip.num_frames, b + FPS)  # a second either side
        sub = clip.slice(lo, hi)
        out.append(render_preview(
            sub, Path(out_dir) / f"{name or rec.name}-{label}.png", [f - lo for f in picks],
            audio=audio[lo * sr // FPS : hi * sr // FPS],
            title=f"{name or rec.name}: {label}, {a / FPS:.1f}-{b / FPS:.1f} s"))
    return out


def corpus_reference(clips_per_kind: int = 6, seconds: float = 12.0) -> dict[str, StretchStats]:
    """The same measures on held-out corpus ground truth: speech clips as ``talking``,
    idle clips as ``silence``, music clips as ``music`` (what the model learnt from)."""
    from echoagent.corpus import generate_clip
    from echoagent.eval.generator import SEED_BASE

    out: dict[str, StretchStats] = {}
    for kind, label in (("speech", "talking"), ("idle", "silence"), ("music", "music")):
        stats = [_clip_stats(generate_clip(kind, SEED_BASE + 90_000 + i, seconds=seconds).motion)
                 for i in range(clips_per_kind)]
        out[label] = StretchStats(
            seconds=sum(s.seconds for s in stats),
            **{f: float(np.mean([getattr(s, f) for s in stats]))
               for f in ("speed_cm_s", "wrist_height_cm", "wrist_forward_cm")})
    return out


def markdown(rows: dict[str, dict[str, StretchStats]]) -> str:
    lines = ["| recording | stretch | seconds | joint speed (cm/s) | silence / talking | "
             "wrist above hips (cm) | wrist in front of chest (cm) |",
             "|---|---|---|---|---|---|---|"]
    for name, stats in rows.items():
        talking = stats.get("talking")
        for label, s in stats.items():
            ratio = s.speed_cm_s / talking.speed_cm_s if talking and talking.speed_cm_s else float("nan")
            lines.append(f"| {name} | {label} | {s.seconds:.1f} | {s.speed_cm_s:.1f} | "
                         f"{ratio:.2f} | {s.wrist_height_cm:.1f} | {s.wrist_forward_cm:.1f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m echoagent.eval.demo", description=__doc__.split("\n")[0])
    ap.add_argument("recordings", nargs="*", help="recording directories")
    ap.add_argument("--corpus-reference", action="store_true",
                    help="also measure held-out corpus clips (speech, idle, music)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--sheets", default=None,
                    help="also write a contact sheet of each stretch here (needs matplotlib)")
    args = ap.parse_args(argv)
    for r in args.recordings if args.sheets else ():
        for path in contact_sheets(r, args.sheets):
            print(f"wrote {path}")
    rows = {str(Path(r).name): stretch_stats(r) for r in args.recordings}
    if args.corpus_reference:
        rows["corpus ground truth"] = corpus_reference()
    print(markdown(rows))
    if args.json:
        Path(args.json).write_text(json.dumps(
            {k: {lab: vars(s) for lab, s in v.items()} for k, v in rows.items()}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
