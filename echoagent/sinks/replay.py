"""`replay.html`: one self-contained page that plays a recording in sync with its audio.

No network and no CDN, and it opens from the file system: the page carries three.js and
three-vrm (the pinned bundle in `web/vendor/`), our avatar renderer (`web/avatar3d.js`),
the default avatar (a VRM, base64), the motion as the renderer stream has it (hips
position, local x y z w joint rotations, 52 ARKit weights per frame, with the stream's
``hello`` describing the skeleton), the audio as a WAV data URI, and a timeline of
transcripts, tool calls and barge-ins. `embed_avatar` puts a user's own model in.
"""

from __future__ import annotations

import base64
import io
import json
import wave
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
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


def three_d_scripts(page: str) -> str:
    """A page with the 3D renderer's scripts inlined at their placeholders (classic
    scripts: a page opened from file:// cannot import modules from other files)."""
    bundle = web_asset("vendor/echoagent-three.js").replace("</script", "<\\/script")
    page = page.replace("/*__THREE_JS__*/", bundle)
    return page.replace("/*__AVATAR_JS__*/", web_asset("avatar3d.js"))


@lru_cache(maxsize=1)
def default_avatar_bytes() -> bytes:
    """The default avatar as VRM 1.0 bytes: the shipped ``echoagent/avatar/assets/default.vrm``
    (built by `echoagent.avatar.vrm`; a test checks that it is up to date)."""
    return resources.files("echoagent.avatar").joinpath("assets", "default.vrm").read_bytes()


def wav_bytes(audio: npt.NDArray[np.float32], sample_rate: int) -> bytes:
    pcm = (np.clip(audio, -1.0, 1.0) * 32767.0).round().astype("<i2")
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(sample_rate)
        w.writeframes(pcm.tobytes())
    return buf.getvalue()


def b64_float32(a: npt.NDArray[Any]) -> str:
    """Little-endian float32 bytes as base64: how the pages carry frames (replay, compare)."""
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
    from echoagent.avatar.stream import hello_message, wxyz_to_xyzw

    hello = hello_message()
    hello["fps"] = clip.fps
    data = {
        "title": title,
        "hello": hello,
        "root": b64_float32(clip.root_pos),
        "rot": b64_float32(wxyz_to_xyzw(clip.rotations)),
        "face": b64_float32(face),
        "duration": clip.duration,
        "avatar": base64.b64encode(default_avatar_bytes()).decode("ascii"),
        "user_avatar": None,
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
    page = three_d_scripts(web_asset("replay.html"))
    page = page.replace("<title>echoagent replay</title>", f"<title>{_html_escape(title)}</title>")
    return embed_page_data(page, data)


_DATA_OPEN = '<script id="echoagent-data" type="application/json">'


def embed_page_data(page: str, data: dict[str, Any]) -> str:
    """``page`` with ``data`` as the JSON of its data script element (replay, compare)."""
    # `</` inside a <script> element would end it early; JSON allows escaping the slash.
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    head, rest = page.split(_DATA_OPEN, 1)
    return head + _DATA_OPEN + payload + "</script>" + rest.split("</script>", 1)[1]


def embed_avatar(replay: str | Path, model: str | Path) -> Path:
    """Put a user's own avatar (VRM 1.0 / 0.x, or a Mixamo-rigged GLB) into a written
    replay page. The page loads it over the default avatar, or says why it cannot and
    keeps the default. Raises ValueError for a file that is not glTF at all."""
    replay, model = Path(replay), Path(model)
    blob = model.read_bytes()
    if blob[:4] != b"glTF":
        raise ValueError(f"{model}: not a binary glTF/VRM file (a .vrm or .glb starts with 'glTF')")
    page = replay.read_text(encoding="utf-8")
    if _DATA_OPEN not in page:
        raise ValueError(f"{replay}: not an echoagent replay page")
    data = json.loads(page.split(_DATA_OPEN, 1)[1].split("</script>", 1)[0])
    data["user_avatar"] = {"name": model.name, "data": base64.b64encode(blob).decode("ascii")}
    replay.write_text(embed_page_data(page, data), encoding="utf-8")
    return replay


def write_replay_html(path: str | Path, *args: Any, **kwargs: Any) -> Path:
    path = Path(path)
    path.write_text(render_replay_html(*args, **kwargs), encoding="utf-8")
    return path


def _html_escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
