"""Stick-figure previews (matplotlib is a dev tool: skipped where it is not installed)."""

from __future__ import annotations

from pathlib import Path

import pytest

from echoagent.corpus import generate_clip


def test_preview_png_of_a_clip_and_an_action_sheet(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    from echoagent.corpus.preview import preview_frames, render_action_sheet, render_preview

    clip = generate_clip("action_episode", seed=2, seconds=6.0, action="thinking")
    frames = preview_frames(clip.meta, clip.motion.num_frames)
    s, e = clip.meta["action_start_frame"], clip.meta["action_end_frame"]
    assert sum(s <= f < e for f in frames) >= 3  # most frames show the action
    out = render_preview(clip.motion, tmp_path / "clip.png", frames=frames, audio=clip.audio)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    sheet = render_action_sheet(["wave", "sad"], tmp_path / "sheet.png")
    assert sheet.stat().st_size > 5000
