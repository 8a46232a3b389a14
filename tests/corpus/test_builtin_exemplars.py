"""The built-in exemplar clips ship as data; the shipped file equals a fresh build."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from echoagent.corpus import ACTION_FAMILIES, exemplar_clip
from echoagent.corpus.builtin_exemplars import build_builtin_exemplars, write_builtin_exemplars
from echoagent.motion import exemplars
from echoagent.motion.exemplars import builtin_names, load_exemplar


def test_shipped_exemplars_equal_a_fresh_build() -> None:
    # If this fails, an action family changed: run `python -m echoagent.corpus.builtin_exemplars`.
    fresh = build_builtin_exemplars()
    assert builtin_names() == tuple(sorted(ACTION_FAMILIES)) == tuple(fresh)
    for name, clip in fresh.items():
        shipped = load_exemplar(f"builtin:{name}")
        assert shipped.fps == clip.fps == 30, name
        assert shipped.rotations.shape == clip.rotations.shape, name
        np.testing.assert_allclose(shipped.root_pos, clip.root_pos, atol=1e-6, err_msg=name)
        np.testing.assert_allclose(shipped.rotations, clip.rotations, atol=1e-6, err_msg=name)


def test_written_file_is_what_the_runtime_reads(tmp_path: Path, monkeypatch) -> None:
    path = write_builtin_exemplars(tmp_path / "ex.npz")
    monkeypatch.setattr(exemplars, "BUILTIN_EXEMPLARS_PATH", path)
    exemplars._builtin_clips.cache_clear()
    try:
        got = load_exemplar("builtin:clap")
        assert np.array_equal(got.rotations, exemplar_clip("clap", 0).rotations)
    finally:
        exemplars._builtin_clips.cache_clear()


def test_missing_data_file_is_a_clear_error(tmp_path: Path, monkeypatch) -> None:
    import pytest

    from echoagent.errors import ConfigurationError

    monkeypatch.setattr(exemplars, "BUILTIN_EXEMPLARS_PATH", tmp_path / "gone.npz")
    exemplars._builtin_clips.cache_clear()
    try:
        with pytest.raises(ConfigurationError, match="python -m echoagent.corpus.builtin_exemplars"):
            load_exemplar("builtin:sad")
    finally:
        exemplars._builtin_clips.cache_clear()
