from __future__ import annotations

import base64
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


def _data(page: str) -> dict:
    return json.loads(page.split('<script id="echoagent-data" type="application/json">')[1].split("</script>")[0])


def test_page_is_self_contained(tmp_path, page_urls):
    page = _page(tmp_path).read_text()
    # no network: no external scripts, stylesheets, URL fetches, module imports
    assert not re.search(r"""(src|href)=["']https?://""", page)
    assert not page_urls(page)
    assert not re.search(r"<script[^>]*(type=[\"']module|src=)", page)
    assert "var EchoThree=" in page and "EchoAvatarStage" in page  # bundle + renderer inlined
    # the embedded JSON survives a transcript containing </script>
    parsed = _data(page)
    assert parsed["events"][0]["text"].endswith("</script><b>x</b>")
    assert parsed["hello"]["fps"] == FPS and len(parsed["hello"]["skeleton"]["joints"]) == NUM_JOINTS
    assert base64.b64decode(parsed["avatar"])[:4] == b"glTF"  # the default VRM, embedded


def test_motion_is_the_stream_s_local_rotations():
    from echoagent.avatar.stream import validate_message, wxyz_to_xyzw

    clip = waving_clip(1.0)
    data = _data(render_replay_html(clip, np.zeros((clip.num_frames, 52), np.float32), None, SAMPLE_RATE))
    validate_message(data["hello"])
    rot = np.frombuffer(base64.b64decode(data["rot"]), "<f4").reshape(clip.num_frames, NUM_JOINTS, 4)
    np.testing.assert_allclose(rot, wxyz_to_xyzw(clip.rotations), atol=1e-7)
    root = np.frombuffer(base64.b64decode(data["root"]), "<f4").reshape(clip.num_frames, 3)
    np.testing.assert_allclose(root, clip.root_pos, atol=1e-7)


def test_embed_avatar_rejects_what_is_not_gltf(tmp_path):
    from echoagent.sinks.replay import embed_avatar

    path = _page(tmp_path)
    (tmp_path / "model.vrm").write_bytes(b"PK\x03\x04 not a model")
    before = path.read_bytes()
    with pytest.raises(ValueError, match="not a binary glTF"):
        embed_avatar(path, tmp_path / "model.vrm")
    assert path.read_bytes() == before  # nothing lost


@pytest.mark.browser
def test_replay_plays_in_browser(tmp_path, browser):
    path = _page(tmp_path)
    browser.goto(path.as_uri())
    browser.wait_ready()
    assert browser.evaluate("window.echoagentReplay.frames") == 90
    assert browser.evaluate("window.echoagentReplay.avatar.name") == "default avatar"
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
    assert sum(browser.avatar_rows()) > 500  # the avatar is drawn


@pytest.mark.browser
def test_replay_of_a_real_simulation(tmp_path, browser):
    """A `run_simulation` recording: loads clean, plays, draws the body, lists the turns."""
    import anyio

    from echoagent.sim import ScriptLine, SimulationOptions, run_simulation

    script = [ScriptLine("Hi there!", after=0.2), ScriptLine("Raise both hands", after=0.3)]
    result = anyio.run(lambda: run_simulation(SimulationOptions(
        script=script, generator="fake", out=tmp_path / "rec")))
    browser.goto(result.files["replay"].as_uri())
    browser.wait_ready()
    frames = browser.evaluate("window.echoagentReplay.frames")
    assert frames == int(round(result.duration_s * FPS))
    rows = browser.evaluate("[...document.querySelectorAll('#events > *')].map(e => e.textContent)")
    assert any("Raise both hands" in r for r in rows)
    assert any("send_action" in r for r in rows)
    browser.evaluate("document.getElementById('play').click()")
    browser.pump(1.0)
    assert browser.evaluate("window.echoagentReplay.frame") > 5
    assert browser.errors() == []
    assert sum(browser.avatar_rows()) > 500


def test_bundle_is_the_pinned_versions_with_their_licences():
    """The bundled three.js / three-vrm are the versions package-lock.json pins, and every
    package in the lockfile that the bundle carries has its licence text beside it."""
    from importlib import resources

    vendor = resources.files("echoagent.sinks").joinpath("web", "vendor")
    lock = json.loads(vendor.joinpath("package-lock.json").read_text(encoding="utf-8"))
    pinned = {path.removeprefix("node_modules/"): meta["version"]
              for path, meta in lock["packages"].items() if path.startswith("node_modules/")}
    banner = vendor.joinpath("echoagent-three.js").read_text(encoding="utf-8").split("\n", 1)[0]
    for pkg in ("three", "@pixiv/three-vrm", "@pixiv/three-vrm-animation"):
        assert f"{pkg} {pinned[pkg]}" in banner, (pkg, banner)
    licences = vendor.joinpath("THIRD_PARTY_LICENSES.txt").read_text(encoding="utf-8")
    bundled = [p for p in pinned if p == "three" or p.startswith("@pixiv/")]
    assert len(bundled) >= 3
    for pkg in bundled:
        section = licences.split(f"\n{pkg} {pinned[pkg]}\n", 1)
        assert len(section) == 2, f"no licence for {pkg} {pinned[pkg]}"
        assert "MIT License" in section[1].split("=" * 64 + "\n", 2)[1]
