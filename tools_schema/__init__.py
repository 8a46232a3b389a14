"""JSON Schema (draft 2020-12) documents of echoagent's built-in tools, shipped as data.

Each ``<tool>.json`` is the schema of one tool's arguments. Its ``title`` is the tool
name and its ``description`` is the text the LLM reads. ``echoagent.tools`` builds the
built-in tool specs from these files; ``send_action.json`` is generated from the built-in
action library and a test keeps the two identical.

    >>> import tools_schema
    >>> tools_schema.load("play_music")["title"]
    'play_music'

This package depends on nothing in echoagent, so it can be read by any tool.
"""

from __future__ import annotations

import json
from importlib.resources import files
from importlib.resources.abc import Traversable
from typing import Any

DIALECT = "https://json-schema.org/draft/2020-12/schema"
"""The ``$schema`` every document declares."""

ID_PREFIX = "urn:echoagent:tool:"
"""``$id`` of a document is ``ID_PREFIX + <tool name>``."""

ToolSchema = dict[str, Any]


def path(name: str) -> Traversable:
    """Where the document of tool ``name`` lives inside the installed package."""
    return files(__name__) / f"{name}.json"


def names() -> tuple[str, ...]:
    """The tools that have a shipped document, sorted."""
    return tuple(
        sorted(p.name[: -len(".json")] for p in files(__name__).iterdir() if p.name.endswith(".json"))
    )


def load(name: str) -> ToolSchema:
    """A fresh copy of the document of tool ``name`` (mutating it changes nothing shared).

    Raises ``KeyError`` naming the known tools when there is no such document.
    """
    doc_path = path(name)
    if not doc_path.is_file():
        raise KeyError(f"no schema for tool {name!r}; shipped: {', '.join(names())}")
    doc = json.loads(doc_path.read_text(encoding="utf-8"))
    if not isinstance(doc, dict):
        raise ValueError(f"{name}.json is not a JSON object")
    return doc


def load_all() -> dict[str, ToolSchema]:
    """Every shipped document, by tool name."""
    return {name: load(name) for name in names()}


__all__ = ["DIALECT", "ID_PREFIX", "ToolSchema", "load", "load_all", "names", "path"]
