"""load_exemplar: builtin refs, .npz and .bvh files, and clear errors."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from echoagent.corpus import exemplar_clip
from echoagent.errors import ConfigurationError
from echoagent.motion.bvh import write_bvh
from echoagent.motion.exemplars import load_exemplar


def test_builtin_is_the_seed_zero_variation() -> None:
    clip = load_exemplar("builtin:thinking")
    assert np.array_equal(clip.rotations, exemplar_clip("thinking", 0).rotations)
    assert load_exemplar("builtin:wave").num_frames > 0  # extras resolve too


def test_npz_and_bvh_files(tmp_path: Path) -> None:
    src = exemplar_clip("clap", 2)
    np.savez(tmp_path / "clap.npz", root_pos=src.root_pos, rotations=src.rotations, fps=30)
    got = load_exemplar(str(tmp_path / "clap.npz"))
    assert np.array_equal(got.rotations, src.rotations) and got.fps == 30
    write_bvh(tmp_path / "clap.bvh", src, fps=60)
    got = load_exemplar(str(tmp_path / "clap.bvh"))
    assert got.fps == 30 and abs(got.num_frames - src.num_frames) <= 1


@pytest.mark.parametrize("ref", ["builtin:moonwalk", "nothing.bvh", "clip.txt"])
def test_unknown_refs_raise_configuration_error_naming_them(ref: str) -> None:
    with pytest.raises(ConfigurationError, match=ref.split(":")[-1].split(".")[0]):
        load_exemplar(ref)


def test_bad_npz(tmp_path: Path) -> None:
    np.savez(tmp_path / "bad.npz", positions=np.zeros((3, 3)))
    with pytest.raises(ConfigurationError, match="root_pos"):
        load_exemplar(str(tmp_path / "bad.npz"))
