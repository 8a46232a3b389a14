"""`render_video`: a recording as an MP4, drawn by the replay page itself.

The recording's ``replay.html`` opens in headless Chromium (software WebGL) in its
``?render`` mode (the canvas only). Frames are stepped, not played: for each motion frame
n the page is told to show exactly frame n (`seekFrame`, no clock, no interpolation) and
a screenshot is taken, so frame n of the video is motion frame n whatever the render
speed. ffmpeg encodes the screenshots at the recording's frame rate and muxes the
recording's ``audio.wav``; both streams start at pts 0.
"""

from __future__ import annotations

import contextlib
import shutil
import subprocess
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from echoagent.errors import EchoAgentError
from echoagent.sinks.chromium import HeadlessChromium


class RenderError(EchoAgentError):
    """The recording cannot be rendered (missing files, ffmpeg or chromium failures)."""


@dataclass(frozen=True)
class RenderResult:
    path: Path
    frames: int
    fps: float
    seconds: float  # wall time spent


def _recording_files(recording: Path) -> tuple[Path, Path | None]:
    page = recording / "replay.html" if recording.is_dir() else recording
    if not page.is_file():
        raise RenderError(f"{recording}: no replay.html (give a recording folder or its replay.html)")
    audio = page.parent / "audio.wav"
    return page, audio if audio.is_file() else None


def render_video(
    recording: str | Path,
    out: str | Path,
    width: int = 1280,
    height: int = 720,
    avatar: str | Path | None = None,
    on_frame: Callable[[int, int], None] | None = None,
    max_frames: int | None = None,
) -> RenderResult:
    """Render ``recording`` (a folder with replay.html and audio.wav, or the page) to
    ``out`` (MP4: H.264 + AAC). ``avatar`` replaces the default avatar (VRM / Mixamo
    GLB). ``on_frame(done, total)`` reports progress."""
    import time

    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise RenderError("ffmpeg is not installed (Debian: apt-get install ffmpeg)")
    if width % 2 or height % 2:
        raise RenderError(f"video size must be even for H.264, got {width}x{height}")
    page, audio = _recording_files(Path(recording))
    out = Path(out)
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="echoagent-render-") as tmp:
        if avatar is not None:
            from echoagent.sinks.replay import embed_avatar

            page = Path(shutil.copy(page, Path(tmp) / "replay.html"))
            try:
                embed_avatar(page, avatar)
            except (OSError, ValueError) as err:
                raise RenderError(str(err)) from None
        with HeadlessChromium(width, height) as browser:
            browser.goto(page.resolve().as_uri() + "?render")
            browser.wait_for("window.echoagentReplay && window.echoagentReplay.ready", timeout=120)
            if browser.errors():
                raise RenderError(f"the replay page failed: {browser.errors()[0]}")
            avatar_errors = browser.evaluate(
                "window.echoagentReplay.messages.filter(m => m.includes('still showing'))")
            if avatar is not None and avatar_errors:
                raise RenderError(f"the avatar cannot be used: {avatar_errors[0]}")
            total = int(browser.evaluate("window.echoagentReplay.frames"))
            fps = float(browser.evaluate("window.echoagentReplay.fps"))
            if max_frames is not None:
                total = min(total, max_frames)
            _encode(browser, ffmpeg, total, fps, audio, out, on_frame)
    return RenderResult(out, total, fps, time.monotonic() - t0)


def _encode(browser: HeadlessChromium, ffmpeg: str, total: int, fps: float, audio: Path | None,
            out: Path, on_frame: Callable[[int, int], None] | None) -> None:
    cmd = [ffmpeg, "-y", "-hide_banner", "-loglevel", "error",
           "-f", "image2pipe", "-framerate", f"{fps:g}", "-c:v", "mjpeg", "-i", "-"]
    if audio is not None:
        cmd += ["-i", str(audio), "-map", "0:v", "-map", "1:a", "-c:a", "aac", "-b:a", "128k"]
    # One output frame per input image (no duplication or dropping), both streams at pts 0.
    cmd += ["-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
            "-fps_mode", "passthrough", "-movflags", "+faststart", "-t", f"{total / fps:.6f}",
            str(out)]
    with subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE) as proc:
        assert proc.stdin is not None and proc.stderr is not None
        try:
            for n in range(total):
                shown = browser.evaluate(f"window.echoagentReplay.seekFrame({n})")
                if shown != n:
                    raise RenderError(f"the page showed frame {shown} when asked for {n}")
                proc.stdin.write(browser.screenshot("jpeg", quality=90))
                if on_frame is not None:
                    on_frame(n + 1, total)
        except BrokenPipeError:
            pass  # ffmpeg failed: its message follows
        except BaseException:
            proc.kill()
            raise
        finally:
            if proc.stdin and not proc.stdin.closed:
                with contextlib.suppress(BrokenPipeError):
                    proc.stdin.close()
        err = proc.stderr.read().decode(errors="replace")
        if proc.wait() != 0:
            raise RenderError(f"ffmpeg failed: {err.strip() or 'exit status ' + str(proc.returncode)}")


__all__ = ["RenderError", "RenderResult", "render_video"]
