"""The 3D avatar in a real browser (Debian's chromium, headless, software WebGL).

Models are built by our own code (`echoagent.avatar.vrm.build_model`), never downloaded.
Poses are checked on the *rendered* model: the world positions of its bones in the
three.js scene graph after three-vrm / our retargeting has run, and the pixels.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import time
from functools import cache
from pathlib import Path

import anyio
import numpy as np
import pytest

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.motion.clip import MotionClip
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.rotations import axis_angle_to_quat
from echoagent.motion.skeleton import JOINT_INDEX, NUM_JOINTS
from echoagent.sinks.replay import embed_avatar, write_replay_html

pytestmark = pytest.mark.browser

JAW = ARKIT_BLENDSHAPES.index("jawOpen")


@cache
def model_bytes(flavour: str, **options: bool) -> bytes:
    from echoagent.avatar.vrm import ModelOptions, build_model

    return build_model(ModelOptions(flavour=flavour, **options))  # type: ignore[arg-type]


def model_file(tmp_path: Path, name: str, flavour: str, **options: bool) -> Path:
    path = tmp_path / name
    path.write_bytes(model_bytes(flavour, **options))
    return path


def arms_clip(frames: int = 30, up: tuple[int, int] = (10, 20)) -> MotionClip:
    """Arms hanging down, except frames up[0]..up[1]-1: both arms straight up."""
    rot = np.zeros((frames, NUM_JOINTS, 4), np.float64)
    rot[..., 0] = 1.0
    for side, sign in (("left", 1.0), ("right", -1.0)):  # the character's left is +X
        j = JOINT_INDEX[f"{side}UpperArm"]
        rot[:, j] = axis_angle_to_quat(np.array([0.0, 0.0, -sign * 1.3]))
        rot[up[0]:up[1], j] = axis_angle_to_quat(np.array([0.0, 0.0, sign * 1.45]))
    root = np.tile(np.array([[0.0, 0.95, 0.0]]), (frames, 1))
    return MotionClip(root.astype(np.float32), rot.astype(np.float32), FPS)


def write_page(tmp_path: Path, clip: MotionClip, face: np.ndarray | None = None,
               audio: np.ndarray | None = None, avatar: Path | None = None) -> Path:
    if face is None:
        face = np.zeros((clip.num_frames, 52), np.float32)
    path = write_replay_html(tmp_path / "replay.html", clip, face, audio, SAMPLE_RATE)
    if avatar is not None:
        embed_avatar(path, avatar)
    return path


def open_page(browser, page: Path | str, query: str = "") -> None:
    browser.goto((page.as_uri() if isinstance(page, Path) else page) + query)
    browser.wait_ready()


def bones(browser, frame: int) -> dict[str, list[float]]:
    browser.evaluate(f"window.echoagentReplay.seekFrame({frame})")
    return browser.evaluate("window.echoagentReplay.stage.boneWorldPositions()")


def top_row(rows: list[int]) -> int:
    """The first image row with a few avatar pixels in it."""
    return next(y for y, n in enumerate(rows) if n >= 3)


def test_default_avatar_loads_without_errors(tmp_path, browser):
    open_page(browser, write_page(tmp_path, arms_clip()))
    avatar = browser.evaluate("window.echoagentReplay.avatar")
    assert avatar == {"kind": "vrm1", "name": "default avatar", "bones": NUM_JOINTS, "face": "arkit"}
    assert browser.evaluate("window.echoagentReplay.messages") == []
    browser.evaluate("document.getElementById('play').click()")
    browser.pump(1.0)
    assert browser.evaluate("window.echoagentReplay.frame") > 5
    assert browser.errors() == []
    assert not [t for level, t in browser.console if level == "warning"]


@pytest.mark.parametrize(("flavour", "kind"), [("vrm1", "vrm1"), ("vrm0", "vrm0"), ("mixamo", "mixamo")])
def test_raised_hands_render_above_the_head(tmp_path, browser, flavour, kind):
    """The pose reaches the rendered model: its hand bones (scene graph) go above its
    head bone, and the picture's top edge moves up by the arms' length."""
    model = model_file(tmp_path, f"model.{'glb' if flavour == 'mixamo' else 'vrm'}", flavour)
    # ?render: the canvas alone fills the window (no timeline or bar in the picture)
    open_page(browser, write_page(tmp_path, arms_clip(), avatar=model), "?render")
    assert browser.evaluate("window.echoagentReplay.avatar.kind") == kind
    assert browser.evaluate("window.echoagentReplay.messages") == []
    down, up = bones(browser, 5), bones(browser, 15)
    for hand in ("leftHand", "rightHand"):
        assert up[hand][1] > up["head"][1] + 0.25, (hand, up[hand], up["head"])
        assert down[hand][1] < down["hips"][1] + 0.15, (hand, down[hand], down["hips"])
    # mirror image: left hand on the character's left (+X), right on -X
    assert up["leftHand"][0] > 0.1 > -0.1 > up["rightHand"][0]
    browser.evaluate("window.echoagentReplay.seekFrame(5)")
    top_down = top_row(browser.avatar_rows())
    browser.evaluate("window.echoagentReplay.seekFrame(15)")
    top_up = top_row(browser.avatar_rows())
    head_y = browser.evaluate("window.echoagentReplay.stage.screenPosition('head')[1]")
    assert top_up < head_y - 60 and top_down > top_up + 60, (top_up, top_down, head_y)
    assert browser.errors() == []


def test_jaw_open_is_visible_on_the_face(tmp_path, browser):
    """Same pose, jawOpen 0 then 1: the pixels around the mouth change."""
    clip = arms_clip(frames=4, up=(0, 0))
    face = np.zeros((4, 52), np.float32)
    face[2:, JAW] = 1.0
    open_page(browser, write_page(tmp_path, clip, face))
    browser.evaluate("(() => { const s = window.echoagentReplay.stage; s.distance = 1.2;"
                     " s.follow = false; s.target.set(0, 1.55, 0); s.pitch = 0; s.yaw = 0; })()")
    browser.evaluate("window.echoagentReplay.seekFrame(0)")
    closed = browser.pixels()
    weights_closed = sum(browser.evaluate("window.echoagentReplay.stage.morphWeights()"))
    browser.evaluate("window.echoagentReplay.seekFrame(2)")
    opened = browser.pixels()
    weights_open = sum(browser.evaluate("window.echoagentReplay.stage.morphWeights()"))
    assert weights_open > weights_closed + 0.5
    width, height, a = closed
    _, _, b = opened
    changed = sum(
        1 for y in range(height) for x in range(0, width, 2)
        if max(abs(a[y][3 * x + c] - b[y][3 * x + c]) for c in range(3)) > 30
    )
    assert changed > 200, changed  # an open mouth, not a rounding difference
    assert browser.errors() == []


def test_a_recording_with_speech_moves_the_mouth(tmp_path, browser):
    """A real simulation: the frames the agent speaks in open the rendered mouth."""
    from echoagent.sim import ScriptLine, SimulationOptions, run_simulation

    result = anyio.run(lambda: run_simulation(SimulationOptions(
        script=[ScriptLine("Tell me something nice", after=0.2)], generator="fake",
        out=tmp_path / "rec")))
    face = np.loadtxt(result.files["face"], delimiter=",", skiprows=1)[:, 1:]
    loud, quiet = int(np.argmax(face[:, JAW])), int(np.argmin(face[:, JAW]))
    assert face[loud, JAW] > 0.3 and face[quiet, JAW] < 0.05
    open_page(browser, result.files["replay"])
    browser.evaluate(f"window.echoagentReplay.seekFrame({quiet})")
    shut = browser.evaluate("window.echoagentReplay.stage.morphInfluences()")
    browser.evaluate(f"window.echoagentReplay.seekFrame({loud})")
    talking = browser.evaluate("window.echoagentReplay.stage.morphInfluences()")
    # the mesh's jawOpen morph target (what the GPU draws), not our face track
    assert talking["jawOpen"] > shut["jawOpen"] + 0.3, (shut["jawOpen"], talking["jawOpen"])
    assert browser.errors() == []


@pytest.mark.parametrize(("case", "expect"), [
    ("truncated", "not a readable glTF/VRM file"),
    ("no humanoid", "no humanoid bones"),
    ("not a rig", "no humanoid bones"),
])
def test_unusable_models_say_why_and_the_default_keeps_playing(tmp_path, browser, case, expect):
    if case == "truncated":
        blob = model_bytes("vrm1")
        (tmp_path / "bad.vrm").write_bytes(blob[: len(blob) // 2])
    elif case == "no humanoid":
        (tmp_path / "bad.vrm").write_bytes(model_bytes("vrm1", humanoid=False))
    else:
        # a plain glTF with a mesh, and node names no rig mapping knows
        def rename(doc):
            for i, node in enumerate(doc.get("nodes", [])):
                node["name"] = f"node{i}"

        (tmp_path / "bad.vrm").write_bytes(_edited(model_bytes("glb"), rename))
    open_page(browser, write_page(tmp_path, arms_clip(), avatar=tmp_path / "bad.vrm"))
    messages = browser.evaluate("window.echoagentReplay.messages")
    assert any(expect in m and "still showing default avatar" in m for m in messages), messages
    assert browser.evaluate("window.echoagentReplay.avatar.name") == "default avatar"
    assert browser.evaluate("document.getElementById('avatar-msg').textContent").startswith("bad.vrm")
    up = bones(browser, 15)
    assert up["leftHand"][1] > up["head"][1] + 0.25  # the default avatar plays on
    assert browser.exceptions == []


def _edited(glb: bytes, edit) -> bytes:
    """The GLB with ``edit(document)`` applied to its JSON chunk (binary chunk kept)."""
    import struct

    n = struct.unpack_from("<I", glb, 12)[0]
    doc = json.loads(glb[20:20 + n])
    edit(doc)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    rest = glb[20 + n:]
    return b"glTF" + struct.pack("<II", 2, 20 + len(text) + len(rest)) + struct.pack("<I", len(text)) + b"JSON" + text + rest


def test_missing_fingers_and_expressions_load_with_a_note(tmp_path, browser):
    model = model_file(tmp_path, "bare.vrm", "vrm1", fingers=False, expressions=False)
    open_page(browser, write_page(tmp_path, arms_clip(), avatar=model))
    assert browser.evaluate("window.echoagentReplay.avatar.name") == "bare.vrm"
    messages = browser.evaluate("window.echoagentReplay.messages")
    assert any("no finger bones" in m for m in messages), messages
    assert any("no expressions" in m or "no mouth expressions" in m for m in messages), messages
    up = bones(browser, 15)
    assert up["leftHand"][1] > up["head"][1] + 0.25
    assert browser.errors() == []


def test_a_model_with_only_preset_expressions_lip_syncs_through_them(tmp_path, browser):
    """Without ARKit-named expressions the ARKit weights drive the VRM presets: jawOpen
    reaches the mouth through `aa` (whose morph bind is the model's own, weight 0.8)."""
    def presets_only(doc):
        del doc["extensions"]["VRMC_vrm"]["expressions"]["custom"]

    (tmp_path / "presets.vrm").write_bytes(_edited(model_bytes("vrm1"), presets_only))
    clip = arms_clip(frames=4, up=(0, 0))
    face = np.zeros((4, 52), np.float32)
    face[2:, JAW] = 1.0
    open_page(browser, write_page(tmp_path, clip, face, avatar=tmp_path / "presets.vrm"), "?render")
    assert browser.evaluate("window.echoagentReplay.avatar.face") == "presets"
    assert browser.evaluate("window.echoagentReplay.messages") == []
    browser.evaluate("window.echoagentReplay.seekFrame(0)")
    shut = browser.evaluate("window.echoagentReplay.stage.morphInfluences()")["jawOpen"]
    browser.evaluate("window.echoagentReplay.seekFrame(2)")
    talking = browser.evaluate("window.echoagentReplay.stage.morphInfluences()")["jawOpen"]
    assert shut < 0.05 and abs(talking - 0.8) < 0.05, (shut, talking)
    assert browser.errors() == []


def test_file_picker_and_url_parameter_load_a_model(tmp_path, browser):
    """The Avatar… button loads a file; ``?avatar=URL`` (the page served over HTTP) loads
    a model by URL, and one that cannot be fetched is named while the default plays on."""
    import functools
    import http.server
    import threading

    page = write_page(tmp_path, arms_clip())
    model = model_file(tmp_path, "picked.vrm", "vrm0")
    open_page(browser, page)
    doc = browser.call("DOM.getDocument")
    node = browser.call("DOM.querySelector", nodeId=doc["root"]["nodeId"], selector="#avatar-file")
    browser.call("DOM.setFileInputFiles", files=[str(model)], nodeId=node["nodeId"])
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and browser.evaluate("window.echoagentReplay.avatar.name") != "picked.vrm":
        browser.pump(0.2)
    assert browser.evaluate("window.echoagentReplay.avatar") == {
        "kind": "vrm0", "name": "picked.vrm", "bones": NUM_JOINTS, "face": "arkit"}

    model_file(tmp_path, "rig.glb", "mixamo")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(tmp_path))
    handler.log_message = lambda *args: None  # type: ignore[attr-defined]
    with http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler) as server:
        threading.Thread(target=server.serve_forever, daemon=True).start()
        base = f"http://127.0.0.1:{server.server_address[1]}/replay.html"
        try:
            open_page(browser, base, "?avatar=rig.glb")
            assert browser.evaluate("window.echoagentReplay.avatar") == {
                "kind": "mixamo", "name": "rig.glb", "bones": NUM_JOINTS, "face": "morphs"}
            open_page(browser, base, "?avatar=missing.vrm")
            assert browser.evaluate("window.echoagentReplay.avatar.name") == "default avatar"
            assert any("missing.vrm: could not be fetched (HTTP 404)" in m
                       for m in browser.evaluate("window.echoagentReplay.messages"))
        finally:
            server.shutdown()
    assert browser.exceptions == []


def test_exported_vrm_and_vrma_play_back_in_three_vrm(tmp_path, browser):
    """`echoagent avatar export` writes a VRM the page loads as a user model; a VRMA of a
    hands-up recording with an open jaw, played by three-vrm-animation's own mixer on it
    (not our retargeting), raises its hands and opens its mouth at the right times."""
    from typer.testing import CliRunner

    from echoagent.avatar.export import Recording, vrma_bytes
    from echoagent.cli import app

    out = CliRunner().invoke(app, ["avatar", "export", str(tmp_path / "exported.vrm")])
    assert out.exit_code == 0, out.output
    clip = arms_clip(frames=30, up=(10, 20))
    face = np.zeros((30, 52))
    face[10:20, JAW] = 1.0
    rec = Recording(clip.root_pos.astype(np.float64), clip.rotations.astype(np.float64), face)
    (tmp_path / "talk.vrma").write_bytes(vrma_bytes(rec))
    # ?render: no animation loop posing the model from the page's own (arms down) clip
    open_page(browser, write_page(tmp_path, arms_clip(frames=2, up=(0, 0)),
                                  avatar=tmp_path / "exported.vrm"), "?render")
    assert browser.evaluate("window.echoagentReplay.avatar") == {
        "kind": "vrm1", "name": "exported.vrm", "bones": NUM_JOINTS, "face": "arkit"}
    assert browser.evaluate("window.echoagentReplay.messages") == []
    vrma = (tmp_path / "talk.vrma").read_bytes()
    info = browser.evaluate(f"""(async () => {{
        const r = window.echoagentReplay, bin = atob("{base64.b64encode(vrma).decode()}");
        const bytes = new Uint8Array(bin.length);
        for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
        window.anim = await r.stage.loadAnimation(bytes.buffer, "talk.vrma");
        return {{ duration: window.anim.duration, tracks: window.anim.tracks }};
    }})()""")
    assert abs(info["duration"] - 29 / FPS) < 1e-3 and info["tracks"] > NUM_JOINTS

    def at(frame: int) -> tuple[dict[str, list[float]], float]:
        browser.evaluate(f"window.anim.seek({frame / FPS})")
        pos = browser.evaluate("window.echoagentReplay.stage.boneWorldPositions()")
        return pos, browser.evaluate("window.echoagentReplay.stage.morphInfluences()")["jawOpen"]

    (down, shut), (up, talking) = at(5), at(15)
    for hand in ("leftHand", "rightHand"):
        assert down[hand][1] < down["hips"][1] + 0.15 and up[hand][1] > up["head"][1] + 0.25
    assert shut < 0.05 and talking > 0.9
    assert browser.errors() == []


# -- the live viewer ----------------------------------------------------------------------


def _packet(seq: int, hands_up: bool):
    from echoagent.generator.base import MotionChunk
    from echoagent.packets import Packet

    clip = arms_clip(frames=8, up=(0, 8) if hands_up else (0, 0))
    chunk = MotionChunk(clip.root_pos, clip.rotations, np.zeros((8, 52), np.float32))
    return Packet(seq, seq * 6400 / SAMPLE_RATE, np.zeros(6400, np.float32), chunk)


def test_live_viewer_flush_replaces_the_dropped_packets(tmp_path, browser):
    """Packets 0-11 arrive ahead of time with the arms down; a flush from 4 drops 4-11 and
    only 4-7 come again, hands raised. The page must show the new 4-7 and then hold their
    last frame: had it kept the dropped 8-11, the hands would come down again."""
    from echoagent.sinks.viewer import LiveViewer

    model = model_file(tmp_path, "user.vrm", "vrm0")

    async def go():
        viewer = await LiveViewer(port=0, avatar_model=model).start()
        try:
            await anyio.to_thread.run_sync(browser.goto, viewer.url)  # the server runs here
            await anyio.to_thread.run_sync(browser.wait_ready, "window.echoagentViewer")
            assert await viewer.wait_for_client(10)
            await viewer.reset()
            for seq in range(12):
                await viewer.on_packet(_packet(seq, hands_up=False))
            await viewer.on_flush(4)
            for seq in range(4, 8):
                await viewer.on_packet(_packet(seq, hands_up=True))
            seen = []
            # 12 packets of 8 frames at 30 fps (3.2 s) and the page's 0.1 s buffer, plus slack
            deadline = time.monotonic() + 4.5
            while time.monotonic() < deadline:
                await anyio.sleep(0.1)
                seen.append(await anyio.to_thread.run_sync(browser.evaluate, (
                    "[window.echoagentViewer.frame, window.echoagentViewer.flushes,"
                    " window.echoagentViewer.stage.boneWorldPositions(['leftHand', 'head'])]")))
            return seen
        finally:
            await viewer.close()

    seen = anyio.run(go)
    assert browser.evaluate("window.echoagentViewer.avatar.name") == "user.vrm"
    assert seen[-1][1] == 1
    early = [s for s in seen if 0 < s[0] < 3 * 8]
    late = [s for s in seen if s[0] >= 5 * 8]
    assert early and late, [s[0] for s in seen]
    assert all(s[2]["leftHand"][1] < s[2]["head"][1] for s in early)
    assert all(s[2]["leftHand"][1] > s[2]["head"][1] + 0.25 for s in late), [s[0] for s in late]
    assert max(s[0] for s in seen) == 8 * 8 - 1  # the last frame of packet 7, held
    assert browser.errors() == []


# -- video --------------------------------------------------------------------------------


@pytest.fixture
def video_tools() -> None:
    """chromium and ffmpeg, for `render_video` (skipped without them, except in CI)."""
    from echoagent.sinks.chromium import chromium_path

    missing = [n for n, ok in (("chromium", chromium_path()), ("ffmpeg", shutil.which("ffmpeg"))) if not ok]
    if missing:
        if os.environ.get("CI"):
            pytest.fail(f"{', '.join(missing)} not installed (.ci/run installs them)")
        pytest.skip(f"{', '.join(missing)} not installed")


def test_render_video_is_frame_exact(tmp_path, video_tools):
    """Hands go up in motion frames 10-19 only: exactly video frames 10-19 show it."""
    from echoagent.audio.wav import write_wav
    from echoagent.sinks.video import render_video

    clip = arms_clip(frames=30, up=(10, 20))
    rec = tmp_path / "rec"
    rec.mkdir()
    write_page(rec, clip)
    write_wav(rec / "audio.wav", np.full(30 * 800, 0.25, np.float32), SAMPLE_RATE)
    done: list[int] = []
    result = render_video(rec, tmp_path / "out.mp4", 320, 240, on_frame=lambda n, total: done.append(n))
    assert result.frames == 30 and done == list(range(1, 31))
    probe = json.loads(subprocess.run(
        ["ffprobe", "-v", "error", "-show_streams", "-count_frames", "-of", "json", str(result.path)],
        check=True, capture_output=True).stdout)
    streams = {s["codec_type"]: s for s in probe["streams"]}
    assert int(streams["video"]["nb_read_frames"]) == 30
    assert streams["video"]["r_frame_rate"] == "30/1"
    assert float(streams["video"]["start_time"]) == 0.0 and float(streams["audio"]["start_time"]) == 0.0
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", str(result.path), "-f", "rawvideo",
                          "-pix_fmt", "gray", "-"], check=True, capture_output=True).stdout
    video = np.frombuffer(raw, np.uint8).reshape(30, 240, 320)
    background = video[:, 2:6, 2:6].mean(axis=(1, 2))
    tops = []
    for n in range(30):
        fg = np.abs(video[n, :160].astype(int) - background[n]) > 25
        rows = np.nonzero(fg.sum(axis=1) >= 2)[0]
        tops.append(int(rows[0]) if rows.size else 240)
    up = [n for n in range(30) if tops[n] < min(tops[:10]) - 15]
    assert up == list(range(10, 20)), tops


def test_render_refuses_an_unusable_avatar(tmp_path, video_tools):
    """`render_video(avatar=...)` refuses a model the page cannot use (with its reason)."""
    from echoagent.sinks.video import RenderError, render_video

    rec = tmp_path / "rec"
    rec.mkdir()
    write_page(rec, arms_clip(frames=4))
    (tmp_path / "bad.vrm").write_bytes(model_bytes("vrm1", humanoid=False))
    with pytest.raises(RenderError, match="no humanoid bones"):
        render_video(rec, tmp_path / "out.mp4", 320, 240, avatar=tmp_path / "bad.vrm")
    assert not (tmp_path / "out.mp4").exists()
