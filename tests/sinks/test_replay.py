from __future__ import annotations

import json
import re

import numpy as np
import pytest

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.motion.clip import MotionClip
from echoagent.motion.skeleton import JOINT_INDEX, NUM_JOINTS
from echoagent.sinks.replay import TimelineEntry, render_replay_html, write_replay_html


def waving_clip(seconds: float = 3.0) -> MotionClip:
    t = np.arange(int(seconds * FPS)) / FPS
    rot = np.zeros((t.size, NUM_JOINTS, 4), np.float32)
    rot[..., 0] = 1.0
    # left upper arm swings around Z (character's left is +X)
    angle = 0.6 * np.sin(2 * np.pi * 1.0 * t)
    j = JOINT_INDEX["leftUpperArm"]
    rot[:, j, 0] = np.cos(angle / 2)
    rot[:, j, 3] = np.sin(angle / 2)
    root = np.tile(np.array([[0.0, 0.95, 0.0]], np.float32), (t.size, 1))
    return MotionClip(root, rot)


def _page(tmp_path, with_audio=True):
    clip = waving_clip()
    face = np.zeros((clip.num_frames, 52), np.float32)
    face[:, 24] = 0.5
    audio = (0.1 * np.sin(2 * np.pi * 220 * np.arange(int(clip.duration * SAMPLE_RATE)) / SAMPLE_RATE)).astype(np.float32)
    events = [TimelineEntry(0.5, "user_transcript", "user: hello </script><b>x</b>"),
              TimelineEntry(1.0, "tool_call", "tool call send_action")]
    return write_replay_html(tmp_path / "replay.html", clip, face, audio if with_audio else None,
                             SAMPLE_RATE, events)


def test_page_is_self_contained(tmp_path):
    page = _page(tmp_path).read_text()
    # no network: no external scripts, stylesheets or fetches
    assert not re.search(r"""(src|href)=["']https?://""", page)
    assert "http://" not in page and "https://" not in page  # (base64 never contains ':')
    assert "fetch(" not in page
    # the embedded JSON survives a transcript containing </script>
    data = page.split('<script id="echoagent-data" type="application/json">')[1].split("</script>")[0]
    parsed = json.loads(data)
    assert parsed["events"][0]["text"].endswith("</script><b>x</b>")
    assert parsed["fps"] == FPS and len(parsed["names"]) == NUM_JOINTS


def test_positions_match_forward_kinematics():
    from echoagent.motion.fk import forward_kinematics
    from echoagent.sinks.replay import _b64_f32

    clip = waving_clip(1.0)
    page = render_replay_html(clip, np.zeros((clip.num_frames, 52), np.float32), None, SAMPLE_RATE)
    expected = _b64_f32(forward_kinematics(clip.root_pos, clip.rotations))
    assert f'"positions":"{expected}"' in page


@pytest.mark.browser
def test_replay_plays_in_browser(tmp_path, browser):
    path = _page(tmp_path)
    browser.goto(path.as_uri())
    browser.pump(0.5)
    assert browser.evaluate("window.echoagentReplay.frames") == 90
    start = browser.evaluate("Number(document.getElementById('frame').textContent)")
    browser.evaluate("document.getElementById('play').click()")
    browser.pump(1.2)
    assert browser.evaluate("window.echoagentReplay.playing") is True
    later = browser.evaluate("Number(document.getElementById('frame').textContent)")
    assert later > start + 5, (start, later)
    # seeking moves the counter
    browser.evaluate("document.getElementById('play').click()")
    browser.evaluate("const s=document.getElementById('seek'); s.value=900; s.dispatchEvent(new Event('input'))")
    assert browser.evaluate("window.echoagentReplay.frame") >= 75
    assert browser.errors() == []
    width, height, rows = browser.screenshot()
    # the body is drawn in light grey / blue / orange over a dark background: count bright
    # pixels in the middle of the canvas
    bright = 0
    for y in range(height // 4, 3 * height // 4):
        row = rows[y]
        for x in range(width // 4, width // 2, 2):
            r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
            if max(r, g, b) > 150:
                bright += 1
    assert bright > 200, bright


@pytest.mark.browser
def test_replay_of_a_real_simulation(tmp_path, browser):
    """A `run_simulation` recording: loads clean, plays, draws the body, lists the turns."""
    import anyio

    from echoagent.sim import ScriptLine, SimulationOptions, run_simulation

    script = [ScriptLine("Hi there!", after=0.2), ScriptLine("Raise both hands", after=0.3)]
    result = anyio.run(lambda: run_simulation(SimulationOptions(
        script=script, generator="fake", out=tmp_path / "rec")))
    browser.goto(result.files["replay"].as_uri())
    browser.pump(0.5)
    frames = browser.evaluate("window.echoagentReplay.frames")
    assert frames == int(round(result.duration_s * FPS))
    rows = browser.evaluate("[...document.querySelectorAll('#events > *')].map(e => e.textContent)")
    assert any("Raise both hands" in r for r in rows)
    assert any("send_action" in r for r in rows)
    browser.evaluate("document.getElementById('play').click()")
    browser.pump(1.0)
    assert browser.evaluate("window.echoagentReplay.frame") > 5
    assert browser.errors() == []
    width, height, rows_px = browser.screenshot()
    bright = sum(
        1
        for y in range(height // 4, 3 * height // 4)
        for x in range(width // 4, width // 2, 2)
        if max(rows_px[y][3 * x:3 * x + 3]) > 150
    )
    assert bright > 200, bright
