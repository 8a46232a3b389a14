"""Training data: paired audio + motion clips, held-out splits and window samplers.

Two sources give the same `PairedClip` list:

* `load_corpus_clips(dir)`: the output of ``echoagent corpus build``;
* `load_user_clips(dir, joint_map)`: a directory of ``name.bvh`` + ``name.wav`` pairs, the
  BVH joints mapped onto the echoagent skeleton by name (``joint_map``: their name ->
  ours, or a JSON/YAML file of that mapping), resampled to 30 fps / 24 kHz.

The samplers draw random windows with a `numpy.random.Generator` whose state is saved in
training checkpoints, so a resumed run draws exactly the batches a straight run would.
This module imports no torch: samplers return numpy arrays.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from echoagent.constants import FPS, SAMPLE_RATE, SAMPLES_PER_FRAME
from echoagent.errors import ConfigurationError

F32 = npt.NDArray[np.float32]


@dataclass(frozen=True, eq=False)
class PairedClip:
    """One clip of time-aligned audio and motion features (len(audio) == 800 * frames)."""

    name: str
    kind: str  # corpus kind ("speech", "music", "idle", "action", ...) or "user"
    audio: F32  # (N,) float32, 24 kHz mono
    features: F32  # (T, FEATURE_DIM) float32, 30 fps
    meta: dict[str, Any] = field(default_factory=dict)
    exemplar: Any = None  # MotionClip: another performance of meta["action"] (corpus episodes)

    @property
    def num_frames(self) -> int:
        return int(self.features.shape[0])


def _align(name: str, kind: str, audio: F32, features: F32, meta: dict[str, Any],
           exemplar: Any = None) -> PairedClip:
    """Trim audio and motion to the common length so frame t owns samples [800t, 800t+800)."""
    frames = min(features.shape[0], audio.shape[0] // SAMPLES_PER_FRAME)
    return PairedClip(
        name,
        kind,
        np.ascontiguousarray(audio[: frames * SAMPLES_PER_FRAME], dtype=np.float32),
        np.ascontiguousarray(features[:frames], dtype=np.float32),
        meta,
        exemplar,
    )


def clip_from_motion(
    name: str, kind: str, audio: F32, motion: Any, meta: dict[str, Any] | None = None,
    exemplar: Any = None,
) -> PairedClip:
    """A `PairedClip` from audio and an `echoagent.motion.clip.MotionClip` at 30 fps."""
    from echoagent.motion.features import clip_to_features

    if motion.fps != FPS:
        raise ValueError(f"motion must be at {FPS} fps, got {motion.fps}")
    return _align(name, kind, audio, clip_to_features(motion), dict(meta or {}), exemplar)


def load_corpus_clips(corpus_dir: Path | str) -> list[PairedClip]:
    """All clips of a built corpus (``echoagent corpus build --out DIR``)."""
    from echoagent.corpus import load_corpus

    clips = []
    for i, c in enumerate(load_corpus(Path(corpus_dir))):
        meta = dict(getattr(c, "meta", {}) or {})
        name = str(meta.get("name", f"{c.kind}-{meta.get('seed', i)}"))
        clips.append(clip_from_motion(name, c.kind, c.audio, c.motion, meta,
                                      getattr(c, "exemplar", None)))
    if not clips:
        raise ConfigurationError(f"corpus {corpus_dir} has no clips")
    return clips


def read_joint_map(joint_map: Mapping[str, str] | Path | str | None) -> dict[str, str] | None:
    """A joint-name mapping (their BVH name -> echoagent name) from a dict or a JSON/YAML file."""
    if joint_map is None or isinstance(joint_map, Mapping):
        return None if joint_map is None else dict(joint_map)
    path = Path(joint_map)
    try:
        text = path.read_text()
    except OSError as err:
        raise ConfigurationError(f"cannot read joint map {path}: {err}") from err
    if path.suffix in (".yaml", ".yml"):
        import yaml

        data = yaml.safe_load(text)
    else:
        data = json.loads(text)
    if not isinstance(data, dict) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in data.items()
    ):
        raise ConfigurationError(f"joint map {path} must be an object of name -> name")
    return dict(data)


def _resample_motion(motion: Any, fps: int) -> Any:
    if motion.fps == fps:
        return motion
    try:
        from echoagent.motion.resample import resample_clip
    except ImportError as err:  # pragma: no cover - depends on the motion package
        raise ConfigurationError(
            f"motion at {motion.fps} fps needs resampling to {fps} fps, which is unavailable"
        ) from err
    return resample_clip(motion, fps)


def load_user_clips(
    data_dir: Path | str, joint_map: Mapping[str, str] | Path | str | None = None
) -> list[PairedClip]:
    """Paired ``*.bvh`` + ``*.wav`` files of a directory (same stem), as training clips."""
    d = Path(data_dir)
    if not d.is_dir():
        raise ConfigurationError(f"training data directory {d} does not exist")
    mapping = read_joint_map(joint_map)
    clips = []
    bvhs = sorted(d.glob("*.bvh"))
    for bvh_path in bvhs:
        wav_path = bvh_path.with_suffix(".wav")
        if not wav_path.exists():
            raise ConfigurationError(f"{bvh_path} has no matching {wav_path.name}")
        clips.append(load_paired_files(bvh_path, wav_path, bvh_path.stem, mapping))
    if not clips:
        raise ConfigurationError(f"no .bvh + .wav pairs in {d}")
    return clips


def load_paired_files(bvh_path: Path, wav_path: Path, name: str,
                      mapping: dict[str, str] | None = None, kind: str = "user") -> PairedClip:
    """One BVH + WAV pair (e.g. a recording's motion.bvh and audio.wav) at 30 fps, 24 kHz."""
    from echoagent.audio.resample import resample
    from echoagent.audio.wav import read_wav
    from echoagent.motion.bvh import read_bvh

    motion = _resample_motion(read_bvh(bvh_path, mapping), FPS)
    audio, rate = read_wav(wav_path)
    if rate != SAMPLE_RATE:
        audio = resample(audio, rate, SAMPLE_RATE)
    return clip_from_motion(name, kind, audio, motion, {"bvh": str(bvh_path), "wav": str(wav_path)})


def split_clips(
    clips: Sequence[PairedClip], val_fraction: float = 0.1
) -> tuple[list[PairedClip], list[PairedClip]]:
    """Deterministic held-out split, stratified by kind: within each kind (sorted by
    name) every k-th clip is held out. Kinds with one clip stay in training only."""
    train: list[PairedClip] = []
    val: list[PairedClip] = []
    by_kind: dict[str, list[PairedClip]] = {}
    for c in clips:
        by_kind.setdefault(c.kind, []).append(c)
    for kind in sorted(by_kind):
        group = sorted(by_kind[kind], key=lambda c: c.name)
        if len(group) < 2 or val_fraction <= 0:
            train.extend(group)
            continue
        k = max(2, round(1 / val_fraction))
        held = {i for i in range(len(group)) if i % k == k - 1} or {len(group) - 1}
        for i, c in enumerate(group):
            (val if i in held else train).append(c)
    if not train:
        train, val = list(val), []
    return train, val


def feature_stats(clips: Sequence[PairedClip], min_std: float = 1e-3) -> tuple[F32, F32]:
    """Per-column mean and std of the motion features (std floored: constant columns)."""
    x = np.concatenate([c.features for c in clips]).astype(np.float64)
    mean = x.mean(axis=0)
    std = np.maximum(x.std(axis=0), min_std)
    return mean.astype(np.float32), std.astype(np.float32)


class _Sampler:
    """Picks clips with probability proportional to how many windows they hold."""

    def __init__(self, lengths: Sequence[int], window: int, what: str) -> None:
        self.window = window
        usable = np.array([max(0, n - window + 1) for n in lengths], dtype=np.float64)
        if usable.sum() == 0:
            raise ConfigurationError(f"no clip is long enough for a {what} window of {window}")
        self.probs = usable / usable.sum()
        self.usable = usable.astype(np.int64)

    def positions(self, rng: np.random.Generator, batch: int) -> list[tuple[int, int]]:
        idx = rng.choice(len(self.probs), size=batch, p=self.probs)
        starts = rng.integers(0, self.usable[idx])
        return [(int(i), int(s)) for i, s in zip(idx, starts, strict=True)]


def action_span(clip: PairedClip) -> tuple[int, int] | None:
    """The frames ``[start, end)`` where a corpus clip performs its action, if it has one."""
    if "action_start_frame" not in clip.meta:
        return None
    start = int(clip.meta["action_start_frame"])
    end = int(clip.meta.get("action_end_frame", clip.num_frames))
    return (start, min(end, clip.num_frames)) if end > start else None


class MotionWindows:
    """Random windows of motion features: ``sample(rng, B) -> (B, window, D)``.

    ``action_share`` of the windows (on average) are drawn to overlap a clip's action span.
    Actions are a few percent of the corpus frames, and a tokenizer trained on uniform
    windows reconstructs the common idle and speech poses well and the rare extreme ones
    (a pointing arm, a hand at the chin) not at all."""

    def __init__(self, clips: Sequence[PairedClip], window: int = 64,
                 action_share: float = 0.0) -> None:
        self.clips = list(clips)
        self.sampler = _Sampler([c.num_frames for c in self.clips], window, "motion")
        self.window = window
        self.action_share = float(action_share)
        # (clip index, first start, last start) of windows that overlap an action
        self.action_ranges: list[tuple[int, int, int]] = []
        for i, c in enumerate(self.clips):
            span = action_span(c)
            if span is None or c.num_frames < window:
                continue
            lo = max(0, span[0] - window // 2)
            hi = max(lo, min(c.num_frames - window, span[1] - window // 2))
            self.action_ranges.append((i, lo, hi))

    def _action_position(self, rng: np.random.Generator) -> tuple[int, int]:
        i, lo, hi = self.action_ranges[int(rng.integers(len(self.action_ranges)))]
        return i, int(rng.integers(lo, hi + 1))

    def sample(self, rng: np.random.Generator, batch: int) -> F32:
        w = self.window
        positions = self.sampler.positions(rng, batch)
        if self.action_share > 0 and self.action_ranges:
            pick = rng.random(batch) < self.action_share
            positions = [self._action_position(rng) if p else pos
                         for p, pos in zip(pick, positions, strict=True)]
        return np.stack([self.clips[i].features[s : s + w] for i, s in positions])


class AudioWindows:
    """Random windows of audio, aligned to the 320-sample token hop: ``(B, samples)``."""

    def __init__(self, clips: Sequence[PairedClip], samples: int = SAMPLE_RATE,
                 hop: int = 320) -> None:
        assert samples % hop == 0
        self.clips = list(clips)
        self.hop = hop
        self.hops = samples // hop
        self.sampler = _Sampler([c.audio.shape[0] // hop for c in self.clips], self.hops, "audio")

    def sample(self, rng: np.random.Generator, batch: int) -> F32:
        h, n = self.hop, self.hops
        return np.stack([self.clips[i].audio[s * h : (s + n) * h] for i, s in
                         self.sampler.positions(rng, batch)])


def load_training_clips(
    corpus: Path | str | None = None,
    data: Path | str | None = None,
    joint_map: Mapping[str, str] | Path | str | None = None,
) -> list[PairedClip]:
    """Clips of a built corpus and/or a user data directory (at least one is needed)."""
    clips: list[PairedClip] = []
    if corpus is not None:
        clips += load_corpus_clips(corpus)
    if data is not None:
        clips += load_user_clips(data, joint_map)
    if not clips:
        raise ConfigurationError("training needs --corpus DIR (a built corpus) or --data DIR")
    return clips
