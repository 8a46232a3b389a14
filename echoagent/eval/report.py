"""Evaluate recorded motion (+ its audio) in one call: the glue behind `echoagent eval`.

Audio sample 0 is taken to be motion frame 0 (what the recorder writes). Motion is brought
to 30 fps first so that every file, generated or reference, is measured alike.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.errors import ConfigurationError
from echoagent.eval import metrics as M
from echoagent.eval.actions import action_score
from echoagent.motion.clip import MotionClip

F64 = npt.NDArray[np.float64]


@dataclass
class EvalReport:
    """Every metric for one recording; None where an input was missing (no audio, no
    reference) and NaN where it is undefined (no beats found in the audio)."""

    frames: int
    duration_s: float
    fps: int = FPS
    l1_diversity: float = math.nan
    idleness: float = math.nan  # mean joint speed, m/s, all frames
    idleness_silent: float | None = None  # ... over frames where the audio is silent
    silent_fraction: float | None = None
    tempo_bpm: float | None = None
    music_beats: int | None = None
    audio_onsets: int | None = None
    ba_dance: float | None = None  # BA_D: music beats vs. motion deceleration peaks
    ba_gesture: float | None = None  # BA_G: audio onsets vs. upper-body speed minima
    fid_k: float | None = None
    fid_g: float | None = None
    reference_clips: int | None = None
    actions: dict[str, float] = field(default_factory=dict)  # "name@seconds" -> score

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in out.items()}


def clip_positions(clip: MotionClip) -> tuple[F64, MotionClip]:
    """(world positions at 30 fps, the 30 fps clip)."""
    from echoagent.motion.fk import forward_kinematics

    if clip.fps != FPS:
        from echoagent.motion.resample import resample_clip

        clip = resample_clip(clip, FPS)
    return np.asarray(forward_kinematics(clip.root_pos, clip.rotations), np.float64), clip


def load_motion(path: str | Path) -> MotionClip:
    """A `.bvh` file, or a `.npz` with ``root_pos``, ``rotations`` and ``fps``."""
    p = Path(path)
    if not p.is_file():
        raise ConfigurationError(f"motion file not found: {p}")
    if p.suffix.lower() == ".npz":
        with np.load(p) as data:
            return MotionClip(
                data["root_pos"].astype(np.float32),
                data["rotations"].astype(np.float32),
                int(data["fps"]) if "fps" in data else FPS,
            )
    from echoagent.motion.bvh import read_bvh

    return read_bvh(p)


def load_audio(path: str | Path) -> F64:
    """A WAV file as mono float at 24 kHz."""
    from echoagent.audio.resample import resample
    from echoagent.audio.wav import read_wav

    p = Path(path)
    if not p.is_file():
        raise ConfigurationError(f"audio file not found: {p}")
    x, sr = read_wav(p)
    if sr != SAMPLE_RATE:
        x = resample(x, sr, SAMPLE_RATE)
    return x.astype(np.float64)


def load_reference(directory: str | Path) -> list[F64]:
    """World positions (30 fps) of every `.bvh` / `.npz` motion file in `directory`."""
    d = Path(directory)
    if not d.is_dir():
        raise ConfigurationError(f"reference directory not found: {d}")
    files = sorted(f for f in d.iterdir() if f.suffix.lower() in (".bvh", ".npz"))
    if not files:
        raise ConfigurationError(f"no .bvh or .npz motion files in {d}")
    return [clip_positions(load_motion(f))[0] for f in files]


def parse_action_spec(spec: str) -> tuple[str, float]:
    """``"wave@2.5"`` -> ("wave", 2.5): the action was requested 2.5 s into the recording."""
    from echoagent.eval.actions import ACTION_DETECTORS

    name, _, at = spec.partition("@")
    name = name.strip()
    if name not in ACTION_DETECTORS:
        raise ConfigurationError(
            f"no detector for action {name!r}; known: {', '.join(sorted(ACTION_DETECTORS))}"
        )
    try:
        return name, float(at) if at else 0.0
    except ValueError as err:
        raise ConfigurationError(f"bad action spec {spec!r}: expected NAME@SECONDS") from err


def evaluate(
    clip: MotionClip,
    audio: npt.ArrayLike | None = None,
    reference: list[F64] | None = None,
    actions: list[tuple[str, float]] | None = None,
) -> EvalReport:
    """All metrics for `clip` (any fps; measured at 30) with its 24 kHz `audio`."""
    pos, clip30 = clip_positions(clip)
    n = pos.shape[0]
    rep = EvalReport(frames=n, duration_s=n / FPS)
    rep.l1_diversity = M.l1_diversity(pos)
    rep.idleness = M.idleness(pos, FPS)
    if audio is not None:
        from echoagent.audio.features import detect_onsets, track_beats

        a = np.asarray(audio, dtype=np.float64).reshape(-1)
        silent = M.silent_frames(a, SAMPLE_RATE, n, FPS)
        rep.silent_fraction = float(silent.mean()) if n else 0.0
        rep.idleness_silent = M.idleness(pos, FPS, silent) if silent.any() else None
        tempo, beats = track_beats(a, SAMPLE_RATE)
        onsets = detect_onsets(a, SAMPLE_RATE)
        rep.tempo_bpm, rep.music_beats, rep.audio_onsets = tempo, int(beats.size), int(onsets.size)
        rep.ba_dance = M.beat_align_dance(pos, beats, FPS)
        rep.ba_gesture = M.beat_align_gesture(pos, onsets, FPS)
    if reference:
        rep.reference_clips = len(reference)
        rep.fid_k = M.fid_k([pos], reference, FPS)
        rep.fid_g = M.fid_g([pos], reference)
    for name, at in actions or []:
        start = min(max(0, int(round(at * FPS))), max(0, n - 1))
        rep.actions[f"{name}@{at:g}"] = action_score(name, clip30, start_frame=start)
    return rep


def evaluate_files(
    motion: str | Path,
    audio: str | Path | None = None,
    reference_dir: str | Path | None = None,
    actions: list[str] | None = None,
) -> EvalReport:
    """`evaluate` on files: a BVH/NPZ motion, an optional WAV, an optional reference dir."""
    clip = load_motion(motion)
    wav = load_audio(audio) if audio is not None else None
    ref = load_reference(reference_dir) if reference_dir is not None else None
    specs = [parse_action_spec(s) for s in actions or []]
    return evaluate(clip, wav, ref, specs)


__all__ = [
    "EvalReport",
    "clip_positions",
    "evaluate",
    "evaluate_files",
    "load_audio",
    "load_motion",
    "load_reference",
    "parse_action_spec",
]
