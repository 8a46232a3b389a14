"""Resolve an action's exemplar reference to a `MotionClip`.

A reference is one of:

- ``"builtin:<name>"``: the built-in clip of an action family, shipped as data
  (``echoagent/motion/data/builtin_exemplars.npz``: the seed-0 variation of the corpus's
  `exemplar_clip`, written by ``python -m echoagent.corpus.builtin_exemplars``; the
  runtime never imports the corpus);
- a path to a ``.bvh`` file (read onto our skeleton, resampled to 30 fps);
- a path to a ``.npz`` file with arrays ``root_pos`` (T, 3), ``rotations`` (T, J, 4) and
  optionally ``fps`` (default 30).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from echoagent.constants import FPS
from echoagent.errors import ConfigurationError
from echoagent.motion.clip import MotionClip

BUILTIN_PREFIX = "builtin:"
BUILTIN_EXEMPLARS_PATH = Path(__file__).resolve().parent / "data" / "builtin_exemplars.npz"


@lru_cache(maxsize=1)
def _builtin_clips() -> dict[str, MotionClip]:
    """Every shipped built-in clip (read once: ~35 clips of 2-3 s)."""
    try:
        with np.load(BUILTIN_EXEMPLARS_PATH, allow_pickle=False) as z:
            fps = int(z["fps"])
            names = sorted({key.rsplit(".", 1)[0] for key in z.files if key != "fps"})
            return {n: MotionClip(z[f"{n}.root_pos"], z[f"{n}.rotations"], fps) for n in names}
    except (OSError, KeyError, ValueError) as err:
        raise ConfigurationError(
            f"the built-in exemplars {BUILTIN_EXEMPLARS_PATH} are missing or unreadable ({err}); "
            "re-create them with: python -m echoagent.corpus.builtin_exemplars") from err


def builtin_names() -> tuple[str, ...]:
    """The names ``builtin:<name>`` resolves (every action family), sorted."""
    return tuple(_builtin_clips())


def _builtin(name: str) -> MotionClip:
    clips = _builtin_clips()
    if name not in clips:
        raise ConfigurationError(
            f"unknown exemplar 'builtin:{name}'; built-in clips: {', '.join(clips)}"
        )
    return clips[name]


def _to_30fps(clip: MotionClip) -> MotionClip:
    if clip.fps == FPS:
        return clip
    from echoagent.motion.resample import resample_clip

    return resample_clip(clip, FPS)


def _load_npz(path: Path, ref: str) -> MotionClip:
    try:
        with np.load(path, allow_pickle=False) as z:
            root = np.asarray(z["root_pos"], dtype=np.float32)
            rot = np.asarray(z["rotations"], dtype=np.float32)
            fps = int(z["fps"]) if "fps" in z.files else FPS
    except KeyError as err:
        raise ConfigurationError(
            f"exemplar {ref!r}: .npz needs arrays root_pos and rotations ({err})") from err
    except (OSError, ValueError) as err:
        raise ConfigurationError(f"exemplar {ref!r}: cannot read .npz: {err}") from err
    try:
        return MotionClip(root, rot, fps)
    except ValueError as err:
        raise ConfigurationError(f"exemplar {ref!r}: {err}") from err


def load_exemplar(ref: str) -> MotionClip:
    """The exemplar clip `ref` names (see the module docstring), at 30 fps.

    Raises `ConfigurationError` naming `ref` when it is unknown, missing or unreadable."""
    if ref.startswith(BUILTIN_PREFIX):
        return _builtin(ref[len(BUILTIN_PREFIX):])
    path = Path(ref).expanduser()
    suffix = path.suffix.lower()
    if suffix not in (".bvh", ".npz"):
        raise ConfigurationError(
            f"unknown exemplar {ref!r}: expected 'builtin:<action>', a .bvh or a .npz path")
    if not path.is_file():
        raise ConfigurationError(f"exemplar {ref!r}: no such file")
    if suffix == ".npz":
        clip = _load_npz(path, ref)
    else:
        from echoagent.motion.bvh import read_bvh

        try:
            clip = read_bvh(path)
        except (OSError, ValueError) as err:
            raise ConfigurationError(f"exemplar {ref!r}: cannot read BVH: {err}") from err
    if clip.num_frames == 0:
        raise ConfigurationError(f"exemplar {ref!r} has no frames")
    return _to_30fps(clip)


__all__ = ["BUILTIN_EXEMPLARS_PATH", "BUILTIN_PREFIX", "builtin_names", "load_exemplar"]
