"""`replay.html`: one self-contained page that plays a recording in sync with its audio.

No network and no CDN: the page carries our own Canvas 2D renderer (`web/avatar.js`),
the joint positions (forward kinematics done here, in Python), the face weights, the
audio as a WAV data URI, and a timeline of transcripts, tool calls and barge-ins.
"""

from __future__ import annotations

import base64
import io
import json
import wave
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.motion.clip import MotionClip

# Which timeline rows get which colour in the page.
_EVENT_CLASSES = {
    "user_transcript": "user",
    "agent_transcript": "agent",
    "tool_call": "tool",
    "tool_result": "tool",
    "action_started": "tool",
    "action_ended": "tool",
    "interruption": "barge",
    "flush": "barge",
    "music_started": "music",
    "music_stopped": "music",
}


@dataclass(frozen=True)
class TimelineEntry:
    t: float  # seconds on the playout clock
    kind: str
    text: str


def web_asset(name: str) -> str:
    return resources.files("echoagent.sinks").joinpath("web", name).read_text(encoding="utf-8")


def wav_bytes(audio: npt.NDArray[np.float32], sample_rate: int) -> bytes:
    pcm = (np.clip(audio, -1.0, 1.0) * 32767.0).round().astype("<i2")
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(sample_rate)
        w.writeframes(pcm.tobytes())
    return buf.getvalue()


def _b64_f32(a: npt.NDArray[Any]) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f4").tobytes()).decode("ascii")


def render_replay_html(
    clip: MotionClip,
    face: npt.NDArray[np.float32],
    audio: npt.NDArray[np.float32] | None,
    sample_rate: int,
    timeline: Sequence[TimelineEntry] = (),
    title: str = "echoagent replay",
) -> str:
    """The page as a string. `face` is (T, 52) at the clip's frame rate."""
    from echoagent.motion.face import ARKIT_BLENDSHAPES
    from echoagent.motion.fk import forward_kinematics
    from echoagent.motion.skeleton import JOINT_NAMES, PARENTS

    positions = forward_kinematics(clip.root_pos, clip.rotations).astype(np.float32)
    data = {
        "title": title,
        "fps": clip.fps,
        "names": list(JOINT_NAMES),
        "parents": list(PARENTS),
        "blendshapes": list(ARKIT_BLENDSHAPES),
        "positions": _b64_f32(positions),
        "face": _b64_f32(face),
        "duration": clip.duration,
        "audio": (
            base64.b64encode(wav_bytes(audio, sample_rate)).decode("ascii")
            if audio is not None and audio.size
            else ""
        ),
        "events": [
            {"t": round(e.t, 3), "kind": e.kind, "text": e.text, "cls": _EVENT_CLASSES.get(e.kind, "")}
            for e in timeline
        ],
    }
    # `</` inside a <script> element would end it early; JSON allows escaping the slash.
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    page = web_asset("replay.html")
    page = page.replace("/*__AVATAR_JS__*/", web_asset("avatar.js"))
    return page.replace("__ECHOAGENT_DATA__", payload).replace(
        "<title>echoagent replay</title>", f"<title>{_html_escape(title)}</title>"
    )


def write_replay_html(path: str | Path, *args: Any, **kwargs: Any) -> Path:
    path = Path(path)
    path.write_text(render_replay_html(*args, **kwargs), encoding="utf-8")
    return path


def _html_escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
