"""The 3D avatar in headless Chromium (software WebGL): playback frame rate of a long
recording, `echoagent render` speed, and the live viewer's lateness over packet pts.

    .venv/bin/python benchmarks/bench_avatar_page.py [--minutes 10] [--seconds 10]
        [--render-frames 150] [--parts play,render,live]

play:   a ``--minutes`` long recording (random-walk motion, a moving jaw, audio) is written
        as replay.html and played (``?autoplay``) at its start and in its middle; for
        ``--seconds`` each the page's own requestAnimationFrame intervals are collected.
render: `render_video` of ``--render-frames`` frames of that recording at two sizes.
live:   the live viewer gets 20 s of packets in real time (each sent at its pts, as a
        session sends them); the page records, for every motion frame it shows, how late
        on its playout clock it drew it.

Chromium runs headless with SwiftShader (no GPU); numbers depend on the CPU and on what
else runs on it.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import anyio
import numpy as np

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.motion.face import ARKIT_BLENDSHAPES
from echoagent.motion.testing import random_walk_clip
from echoagent.sinks.chromium import HeadlessChromium
from echoagent.sinks.replay import write_replay_html

JAW = ARKIT_BLENDSHAPES.index("jawOpen")


def write_recording(folder: Path, minutes: float) -> Path:
    from echoagent.audio.wav import write_wav

    frames = int(minutes * 60 * FPS)
    clip = random_walk_clip(frames, seed=1)
    t = np.arange(frames) / FPS
    face = np.zeros((frames, 52), np.float32)
    face[:, JAW] = 0.5 + 0.5 * np.sin(2 * np.pi * 3.0 * t)  # a mouth that keeps moving
    n = frames * SAMPLE_RATE // FPS
    audio = (0.2 * np.sin(2 * np.pi * 180.0 * np.arange(n) / SAMPLE_RATE)).astype(np.float32)
    write_wav(folder / "audio.wav", audio, SAMPLE_RATE)
    return write_replay_html(folder / "replay.html", clip, face, audio, SAMPLE_RATE)


def frame_stats(dts: list[float]) -> dict[str, Any]:
    dts = sorted(dts)
    mean = statistics.fmean(dts)
    return {
        "frames": len(dts),
        "fps": round(1000.0 / mean, 1),
        "p50_ms": round(dts[len(dts) // 2], 1),
        "p95_ms": round(dts[int(len(dts) * 0.95)], 1),
        "over_20ms": f"{100.0 * sum(d > 20.0 for d in dts) / len(dts):.0f} %",  # missed 60 Hz
    }


def bench_play(page: Path, seconds: float, size: tuple[int, int],
               middle_s: float) -> list[dict[str, Any]]:
    rows = []
    with HeadlessChromium(*size) as browser:
        for label, start in (("start", 0.0), ("middle", middle_s)):
            t0 = time.monotonic()
            query = f"?autoplay&t={start:.1f}"
            browser.goto(page.resolve().as_uri() + query)
            browser.wait_for("window.echoagentReplay && window.echoagentReplay.ready", timeout=300)
            load_s = time.monotonic() - t0
            browser.pump(2.0)  # warm up (shader compile, first frames)
            browser.evaluate("window.echoagentReplay.frameTimes.length = 0")
            f0 = browser.evaluate("window.echoagentReplay.frame")
            browser.pump(seconds)
            dts = browser.evaluate("window.echoagentReplay.frameTimes")
            f1 = browser.evaluate("window.echoagentReplay.frame")
            row = {"where": label, "size": f"{size[0]}x{size[1]}", "load_s": round(load_s, 1),
                   **frame_stats(dts), "motion_frames_advanced": f1 - f0,
                   "errors": browser.errors()}
            rows.append(row)
    return rows


def bench_render(page: Path, frames: int) -> list[dict[str, Any]]:
    from echoagent.sinks.video import render_video

    rows = []
    for w, h in ((640, 360), (1280, 720)):
        with tempfile.TemporaryDirectory() as tmp:
            res = render_video(page.parent, Path(tmp) / "out.mp4", w, h, max_frames=frames)
            rows.append({"size": f"{w}x{h}", "frames": res.frames, "seconds": round(res.seconds, 1),
                         "frames_per_s": round(res.frames / res.seconds, 1),
                         "x_real_time": round(res.frames / FPS / res.seconds, 2)})
    return rows


def bench_live(seconds: float) -> dict[str, Any]:
    from echoagent.generator.base import MotionChunk
    from echoagent.packets import Packet
    from echoagent.sinks.viewer import LiveViewer

    steps = int(seconds * FPS / 8)
    clip = random_walk_clip(steps * 8, seed=2)
    face = np.zeros((steps * 8, 52), np.float32)

    async def go(browser: HeadlessChromium) -> list[float]:
        viewer = await LiveViewer(port=0).start()
        try:
            await anyio.to_thread.run_sync(browser.goto, viewer.url)
            await anyio.to_thread.run_sync(
                browser.wait_for, "window.echoagentViewer && window.echoagentViewer.ready", 120.0)
            await viewer.wait_for_client(10)
            await viewer.reset()
            t0 = time.monotonic()
            for seq in range(steps):
                pts = seq * 8 / FPS
                await anyio.sleep(max(0.0, t0 + pts - time.monotonic()))
                sl = slice(seq * 8, seq * 8 + 8)
                chunk = MotionChunk(clip.root_pos[sl], clip.rotations[sl], face[sl])
                await viewer.on_packet(Packet(seq, pts, np.zeros(6400, np.float32), chunk))
            await anyio.sleep(0.5)
            return list(await anyio.to_thread.run_sync(
                browser.evaluate, "window.echoagentViewer.lateness"))
        finally:
            await viewer.close()

    with HeadlessChromium(960, 540) as browser:
        late = sorted(anyio.run(go, browser))
    ms = [1000.0 * x for x in late]
    return {"frames_shown": len(ms), "p50_ms": round(ms[len(ms) // 2], 1),
            "p95_ms": round(ms[int(len(ms) * 0.95)], 1), "max_ms": round(ms[-1], 1),
            "one_frame_ms": round(1000.0 / FPS, 1),
            "within_one_frame": f"{100.0 * sum(x <= 1000.0 / FPS for x in ms) / len(ms):.0f} %"}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=10.0)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--render-frames", type=int, default=150)
    ap.add_argument("--parts", default="play,render,live")
    args = ap.parse_args()
    parts = set(args.parts.split(","))
    with tempfile.TemporaryDirectory(prefix="echoagent-bench-page-") as tmp:
        t0 = time.monotonic()
        page = write_recording(Path(tmp), args.minutes)
        print(json.dumps({"recording_minutes": args.minutes,
                          "page_mb": round(page.stat().st_size / 1e6, 1),
                          "write_s": round(time.monotonic() - t0, 1)}))
        if "play" in parts:
            for size in ((960, 540), (1280, 720)):
                for row in bench_play(page, args.seconds, size, args.minutes * 30.0):
                    print(json.dumps({"play": row}))
        if "render" in parts:
            for row in bench_render(page, args.render_frames):
                print(json.dumps({"render": row}))
    if "live" in parts:
        print(json.dumps({"live": bench_live(20.0)}))


if __name__ == "__main__":
    main()
