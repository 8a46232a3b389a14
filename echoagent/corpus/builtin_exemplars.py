"""Build the built-in exemplar clips that ship as data with the runtime.

``builtin:<name>`` exemplar references (`echoagent.motion.exemplars`) resolve to the seed-0
variation of every corpus action family (`exemplar_clip(name, seed=0)`). The runtime does
not import the corpus: it reads them from ``echoagent/motion/data/builtin_exemplars.npz``,
which this module writes::

    python -m echoagent.corpus.builtin_exemplars            # rewrite the shipped file
    python -m echoagent.corpus.builtin_exemplars --out X.npz

``tests/corpus/test_builtin_exemplars.py`` checks that the shipped file equals a fresh
build, so a change to an action family fails there until the file is rebuilt.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from echoagent.constants import FPS
from echoagent.corpus.actions import ACTION_FAMILIES
from echoagent.corpus.clips import exemplar_clip
from echoagent.motion.clip import MotionClip
from echoagent.motion.exemplars import BUILTIN_EXEMPLARS_PATH

EXEMPLAR_SEED = 0


def build_builtin_exemplars() -> dict[str, MotionClip]:
    """Every action family's seed-0 exemplar clip, by name (sorted)."""
    return {name: exemplar_clip(name, seed=EXEMPLAR_SEED) for name in sorted(ACTION_FAMILIES)}


def write_builtin_exemplars(path: Path | str = BUILTIN_EXEMPLARS_PATH) -> Path:
    """Write the clips in the layout `echoagent.motion.exemplars` reads: arrays
    ``<name>.root_pos`` (T, 3) and ``<name>.rotations`` (T, J, 4), float32, at 30 fps."""
    clips = build_builtin_exemplars()
    arrays: dict[str, np.ndarray] = {"fps": np.array(FPS)}
    for name, clip in clips.items():
        if clip.fps != FPS:  # pragma: no cover - the corpus renders at 30 fps
            raise ValueError(f"exemplar {name} is at {clip.fps} fps, not {FPS}")
        arrays[f"{name}.root_pos"] = np.asarray(clip.root_pos, dtype=np.float32)
        arrays[f"{name}.rotations"] = np.asarray(clip.rotations, dtype=np.float32)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.stem + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(out)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m echoagent.corpus.builtin_exemplars",
                                 description="Write the built-in exemplar clips (.npz).")
    ap.add_argument("--out", type=Path, default=BUILTIN_EXEMPLARS_PATH,
                    help="where to write (default: the package's shipped file)")
    args = ap.parse_args(argv)
    path = write_builtin_exemplars(args.out)
    print(f"wrote {path} ({path.stat().st_size} bytes, {len(ACTION_FAMILIES)} clips)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
