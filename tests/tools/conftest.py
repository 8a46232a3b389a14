"""Shared fixtures: the example plugin importable from its source tree, and fake
installed distributions so tests exercise the real ``importlib.metadata`` entry points."""

from __future__ import annotations

import sys
import textwrap
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_SRC = REPO / "examples" / "echoagent-example-plugin" / "src"


@pytest.fixture
def example_plugin_path(monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """Put the example plugin's source on sys.path (as an editable install would)."""
    monkeypatch.syspath_prepend(str(EXAMPLE_SRC))
    yield EXAMPLE_SRC
    sys.modules.pop("echoagent_example_plugin", None)


InstallDist = Callable[..., Path]


@pytest.fixture
def install_dist(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[InstallDist]:
    """``install_dist(name, entry_points={ep_name: "module:attr"}, modules={"m.py": src})``
    writes a minimal installed distribution (a ``.dist-info`` with ``entry_points.txt``)
    into a fresh sys.path entry, so `importlib.metadata.entry_points` discovers it."""
    site = tmp_path / "site"
    site.mkdir()
    monkeypatch.syspath_prepend(str(site))
    added_modules: list[str] = []

    def install(
        name: str, *, entry_points: dict[str, str], modules: dict[str, str] | None = None
    ) -> Path:
        # Wheel-style folder name: '-' in the project name becomes '_' (importlib.metadata
        # reads the name from the folder and de-duplicates distributions by it).
        info = site / f"{name.replace('-', '_')}-0.0.1.dist-info"
        info.mkdir()
        (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.0.1\n")
        lines = ["[echoagent.plugins]", *(f"{k} = {v}" for k, v in entry_points.items())]
        (info / "entry_points.txt").write_text("\n".join(lines) + "\n")
        for filename, source in (modules or {}).items():
            (site / filename).write_text(textwrap.dedent(source))
            added_modules.append(filename.removesuffix(".py"))
        return info

    yield install
    for module in added_modules:
        sys.modules.pop(module, None)
