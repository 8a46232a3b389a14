"""echoagent.eval.demo: per-stretch labels and measures of a recording."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from echoagent.constants import FPS, FRAMES_PER_STEP
from echoagent.eval.demo import corpus_reference, frame_labels, main, stretch_stats

SR = 24_000


def _timeline(path: Path, steps: int, events: dict[int, list[dict[str, object]]]) -> Path:
    path.write_text("".join(json.dumps({"type": "packet", "seq": s, "pts": s * 0.2667,
                                        "events": events.get(s, [])}) + "\n"
                            for s in range(steps)))
    return path


def test_labels_follow_the_audio_and_the_timeline(tmp_path: Path) -> None:
    seconds = 8.0
    t = np.arange(int(seconds * SR)) / SR
    audio = np.zeros_like(t, dtype=np.float32)
    loud = ((t < 1.0) | ((t >= 1.5) & (t < 2.0))).astype(np.float32)  # a 0.5 s pause
    audio += 0.3 * np.sin(2 * np.pi * 220 * t).astype(np.float32) * loud
    steps = int(seconds * FPS) // FRAMES_PER_STEP
    tl = _timeline(tmp_path / "timeline.jsonl", steps, {
        15: [{"kind": "music_started", "title": "x", "seq": 15}],
        20: [{"kind": "music_stopped", "title": "x", "seq": 20}],
        24: [{"kind": "action_started", "action": "wave", "seq": 24, "until_seq": 27}],
    })
    n = steps * FRAMES_PER_STEP
    labels = frame_labels(audio, SR, tl, n)
    assert set(labels[:55]) == {"talking"}  # the short pause counts as talking
    assert set(labels[62:75]) == {"settling"} and set(labels[85:118]) == {"silence"}
    assert set(labels[120:160]) == {"music"} and labels[160] == "silence"
    assert set(labels[192:216]) == {"gesture"} and labels[216] == "silence"


def test_a_simulated_recording_moves_more_while_it_talks(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from echoagent.cli import app

    out = tmp_path / "rec"
    res = CliRunner().invoke(app, ["simulate", "--generator", "fake", "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    stats = stretch_stats(out)
    assert {"talking", "silence", "music", "gesture"} <= set(stats)
    # the fake generator's sway follows the audio energy; its raised hands are in gestures
    assert stats["talking"].speed_cm_s > 1.5 * stats["silence"].speed_cm_s
    assert stats["gesture"].wrist_height_cm > stats["silence"].wrist_height_cm + 10
    assert main([str(out), "--json", str(tmp_path / "s.json")]) == 0
    assert "talking" in json.loads((tmp_path / "s.json").read_text())["rec"]


def test_corpus_reference_is_calm_in_idle_and_dances_with_raised_arms() -> None:
    ref = corpus_reference(clips_per_kind=2, seconds=6.0)
    assert ref["silence"].speed_cm_s < 0.5 * ref["talking"].speed_cm_s
    assert ref["music"].speed_cm_s > ref["talking"].speed_cm_s
    assert ref["music"].wrist_height_cm > ref["silence"].wrist_height_cm + 10


def test_contact_sheets_of_each_stretch(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from echoagent.cli import app
    from echoagent.eval.demo import contact_sheets

    out = tmp_path / "rec"
    res = CliRunner().invoke(app, ["simulate", "--generator", "fake", "--out", str(out), "-q"])
    assert res.exit_code == 0, res.output
    sheets = contact_sheets(out, tmp_path / "sheets", name="demo")
    assert [p.name for p in sheets] == ["demo-talking.png", "demo-silence.png", "demo-music.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in sheets)
