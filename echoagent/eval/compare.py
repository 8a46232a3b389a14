"""`echoagent eval compare A B`: a pairwise preference page, the paper's user-study protocol.

Two recordings of the same audio (e.g. two models, or a model before and after RL
alignment, each run with ``echoagent simulate --seed S``) play side by side in one
self-contained page, in an order the rater is not told. The rater answers on a 5-point
scale and saves a JSON file:

    {"format": "echoagent.preference/1",
     "a": {"name": "...", "motion_sha256": "..."}, "b": {...},
     "audio_sha256": "...",       # the audio both were made from
     "score": 1,                  # preference for A over B: -2 (B clearly) ... 2 (A clearly)
     "shown_left": "b",           # which one the rater saw on the left
     "rater": "kim", "created": "2026-12-19T21:00:00.000Z"}

`read_preference` checks such a file; a set of them is what DPO training reads as human
labels (a pair with score > 0 prefers A, < 0 prefers B, 0 is a tie and is skipped).
"""

from __future__ import annotations

import base64
import hashlib
import json
import secrets
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from echoagent.errors import ConfigurationError

FORMAT = "echoagent.preference/1"


@dataclass(frozen=True)
class Preference:
    a: dict[str, str]
    b: dict[str, str]
    audio_sha256: str
    score: int  # preference for A over B, -2 ... 2
    shown_left: str
    rater: str | None
    created: str

    @property
    def preferred(self) -> str | None:
        """"a", "b", or None for a tie."""
        return "a" if self.score > 0 else "b" if self.score < 0 else None


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _same_audio(a: np.ndarray, b: np.ndarray) -> bool:
    n = min(a.size, b.size)
    if abs(a.size - b.size) > 0.3 * 24_000 or n == 0:  # more than about a step apart
        return False
    x, y = a[:n].astype(np.float64), b[:n].astype(np.float64)
    return bool(np.sqrt(np.mean((x - y) ** 2)) <= 0.05 * (np.sqrt(np.mean(x**2)) + 1e-9))


def render_compare_html(a: str | Path, b: str | Path, left: str | None = None) -> str:
    """The page for recordings ``a`` and ``b`` (directories `echoagent simulate` or a
    `Recorder` wrote). ``left``: "a" or "b" on the left (default: chosen at random, so
    the rater cannot know). Raises `ConfigurationError` when they were not made from the
    same audio."""
    from echoagent.audio.wav import read_wav
    from echoagent.avatar.export import load_recording
    from echoagent.avatar.stream import hello_message, wxyz_to_xyzw
    from echoagent.sinks.replay import (
        b64_float32,
        default_avatar_bytes,
        embed_page_data,
        three_d_scripts,
        wav_bytes,
        web_asset,
    )

    if left not in (None, "a", "b"):
        raise ConfigurationError(f"left must be 'a' or 'b', got {left!r}")
    recs, audios, ids = {}, {}, {}
    for key, path in (("a", Path(a)), ("b", Path(b))):
        rec = load_recording(path)
        rec_dir = rec.source or path
        audio, sr = read_wav(rec_dir / "audio.wav")
        recs[key], audios[key] = rec, (audio, sr)
        ids[key] = {"name": rec_dir.name, "motion_sha256": _sha256(rec_dir / "motion.bvh")}
    (audio_a, sr_a), (audio_b, sr_b) = audios["a"], audios["b"]
    if sr_a != sr_b or not _same_audio(audio_a, audio_b):
        raise ConfigurationError(
            f"{a} and {b} were not made from the same audio: a preference between them would "
            "compare the audio too (run both with the same script and --seed)")
    hello = hello_message()
    hello["fps"] = recs["a"].fps
    frames = min(r.root_pos.shape[0] for r in recs.values())
    wav = wav_bytes(audio_a, sr_a)
    data: dict[str, Any] = {
        "format": FORMAT,
        "hello": hello,
        "left": left or secrets.choice(["a", "b"]),
        "a": ids["a"], "b": ids["b"],
        "audio_sha256": hashlib.sha256(wav).hexdigest(),
        "audio": base64.b64encode(wav).decode("ascii"),
        "duration": frames / recs["a"].fps,
        "avatar": base64.b64encode(default_avatar_bytes()).decode("ascii"),
        "file_name": f"preference-{ids['a']['motion_sha256'][:8]}-{ids['b']['motion_sha256'][:8]}.json",
        "recordings": {
            key: {"root": b64_float32(r.root_pos[:frames]),
                  "rot": b64_float32(wxyz_to_xyzw(r.rotations[:frames])),
                  "face": b64_float32(r.face[:frames])}
            for key, r in recs.items()
        },
    }
    return embed_page_data(three_d_scripts(web_asset("compare.html")), data)


def write_compare_html(out: str | Path, a: str | Path, b: str | Path, left: str | None = None) -> Path:
    out = Path(out)
    out.write_text(render_compare_html(a, b, left), encoding="utf-8")
    return out


def read_preference(path: str | Path) -> Preference:
    """A saved preference file, checked; `ConfigurationError` says what is wrong."""
    p = Path(path)
    try:
        d = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ConfigurationError(f"{p}: not a readable JSON file ({err})") from None
    if not isinstance(d, dict) or d.get("format") != FORMAT:
        raise ConfigurationError(f"{p}: not an {FORMAT} file")
    score = d.get("score")
    if isinstance(score, bool) or not isinstance(score, int) or not -2 <= score <= 2:
        raise ConfigurationError(f"{p}: 'score' must be an integer from -2 to 2, got {score!r}")
    for key in ("a", "b"):
        rec = d.get(key)
        if not isinstance(rec, dict) or not isinstance(rec.get("motion_sha256"), str):
            raise ConfigurationError(f"{p}: {key!r} must name a recording and its motion_sha256")
    if d.get("shown_left") not in ("a", "b"):
        raise ConfigurationError(f"{p}: 'shown_left' must be 'a' or 'b'")
    return Preference(a=d["a"], b=d["b"], audio_sha256=str(d.get("audio_sha256", "")),
                      score=score, shown_left=d["shown_left"], rater=d.get("rater"),
                      created=str(d.get("created", "")))
