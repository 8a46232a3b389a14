"""Provider formats: golden files per format, the committed docs/tools/ files, and the
per-provider schema rules."""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from jsonschema import Draft202012Validator

from echoagent.tools import (
    EXPORT_FORMATS,
    ToolRegistry,
    build_registry,
    builtin_registry,
    elevenlabs_parameters,
    export_json,
    export_tools,
    to_elevenlabs,
)

GOLDENS = Path(__file__).parent / "goldens"
DOCS_TOOLS = Path(__file__).resolve().parents[2] / "docs" / "tools"
UPDATE = os.environ.get("ECHOAGENT_UPDATE_GOLDENS") == "1"
FORMATS = list(EXPORT_FORMATS)


@pytest.fixture
def plugin_registry(example_plugin_path: Path) -> ToolRegistry:
    """Built-ins plus the example plugin: covers a derived schema with numeric bounds."""
    import echoagent_example_plugin

    return build_registry([("example", echoagent_example_plugin.plugin)])


def _check(path: Path, text: str) -> None:
    if UPDATE:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    assert path.exists(), f"{path} missing: rerun with ECHOAGENT_UPDATE_GOLDENS=1"
    assert json.loads(path.read_text()) == json.loads(text), (
        f"{path.name} changed: review the diff, then rerun with ECHOAGENT_UPDATE_GOLDENS=1"
    )
    assert path.read_text() == text


@pytest.mark.parametrize("fmt", FORMATS)
def test_golden(fmt: str, plugin_registry: ToolRegistry):
    _check(GOLDENS / f"{fmt}.json", export_json(fmt, plugin_registry))


@pytest.mark.parametrize("fmt", FORMATS)
def test_docs_files_are_the_builtin_export(fmt: str):
    _check(DOCS_TOOLS / f"{fmt}.json", export_json(fmt, builtin_registry()))


def test_docs_readme_lists_every_format():
    readme = (DOCS_TOOLS / "README.md").read_text()
    for fmt in FORMATS:
        assert f"`{fmt}.json`" in readme
        assert f"echoagent tools export --format {fmt}" in readme


def _tools(fmt: str, exported: Any) -> list[dict[str, Any]]:
    return exported["tools"] if fmt == "mcp" else exported


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_format_carries_every_tool_with_its_name_and_description(fmt: str):
    registry = builtin_registry()
    tools = _tools(fmt, export_tools(fmt, registry))
    names = [t.get("name") or t["function"]["name"] for t in tools]
    assert names == list(registry.names())
    for item, spec in zip(tools, registry, strict=True):
        body = item.get("function", item)
        assert body["description"] == spec.description


SCHEMA_KEY = {
    "openai-realtime": "parameters",
    "openai-responses": "parameters",
    "elevenlabs": "parameters",
    "anthropic": "input_schema",
    "mcp": "inputSchema",
}


@pytest.mark.parametrize("fmt", FORMATS)
def test_exported_schemas_are_object_schemas_without_document_metadata(fmt: str):
    for item in _tools(fmt, export_tools(fmt, builtin_registry())):
        schema = item["function"]["parameters"] if fmt == "openai-chat" else item[SCHEMA_KEY[fmt]]
        assert schema["type"] == "object"  # Anthropic requires it; all of them expect it
        assert not {"$schema", "$id", "title"} & set(schema)
        Draft202012Validator.check_schema(schema)


def test_format_shapes():
    spec = builtin_registry()["send_action"]
    realtime, = export_tools("openai-realtime", [spec])
    assert set(realtime) == {"type", "name", "description", "parameters"}  # no strict
    chat, = export_tools("openai-chat", [spec])
    assert set(chat) == {"type", "function"} and chat["type"] == "function"
    responses, = export_tools("openai-responses", [spec])
    assert responses["strict"] is False and responses["type"] == "function"
    claude, = export_tools("anthropic", [spec])
    assert set(claude) == {"name", "description", "input_schema"}
    eleven, = export_tools("elevenlabs", [spec])
    assert eleven["type"] == "client" and eleven["expects_response"] is True
    assert eleven["response_timeout_secs"] == 15
    assert set(export_tools("mcp", [spec])) == {"tools"}


def _walk(node: dict[str, Any]) -> Iterator[dict[str, Any]]:
    yield node
    for child in node.get("properties", {}).values():
        yield from _walk(child)
    if isinstance(node.get("items"), dict):
        yield from _walk(node["items"])


ELEVENLABS_KEYS = {"type", "description", "enum", "properties", "required", "items"}


def test_elevenlabs_parameters_stay_inside_its_subset(plugin_registry: ToolRegistry):
    for item in to_elevenlabs(plugin_registry):
        for node in _walk(item["parameters"]):
            assert set(node) <= ELEVENLABS_KEYS, node
            assert node["type"] in {"object", "array", "string", "integer", "number", "boolean"}
            if node["type"] not in ("object",):
                assert node["description"]  # the one value source: the LLM fills it
            if "enum" in node:
                assert all(isinstance(v, str) for v in node["enum"])


def test_elevenlabs_moves_unsupported_constraints_into_the_description():
    schema = {
        "type": "object",
        "properties": {
            "level": {"type": "integer", "minimum": 1, "maximum": 5, "default": 3,
                      "description": "How loud."},
            "code": {"type": "string", "pattern": "^[A-Z]{3}$"},
            "size": {"type": "integer", "enum": [1, 2, 3]},
            "note": {"anyOf": [{"type": "string"}, {"type": "null"}], "description": "A note"},
            "tags": {"type": "array", "items": {"$ref": "#/$defs/Tag"}, "maxItems": 2},
            "loose": {},
        },
        "required": ["level", "ghost"],
        "additionalProperties": False,
        "$defs": {"Tag": {"type": "string", "enum": ["a", "b"]}},
    }
    out = elevenlabs_parameters(schema)
    assert out["required"] == ["level"]  # "ghost" has no property
    props = out["properties"]
    assert props["level"] == {"type": "integer", "description": "How loud. Constraints: from 1 to 5. Default: 3."}
    assert props["code"]["description"] == "code. Constraints: matching the regex ^[A-Z]{3}$."
    assert props["size"] == {"type": "integer", "description": "size. Constraints: one of 1, 2, 3."}
    assert props["note"] == {"type": "string", "description": "A note"}
    assert props["tags"]["items"] == {"type": "string", "enum": ["a", "b"], "description": "tags item"}
    assert props["tags"]["description"] == "tags. Constraints: at most 2 items."
    assert props["loose"] == {"type": "string", "description": "loose"}


def test_unknown_format_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown export format 'gemini'; choose one of: openai-realtime"):
        export_tools("gemini", builtin_registry())


def test_elevenlabs_timeout_range_is_checked():
    with pytest.raises(ValueError, match="1..120"):
        to_elevenlabs(builtin_registry(), response_timeout_secs=500)
    assert to_elevenlabs(builtin_registry(), response_timeout_secs=-1)[0]["response_timeout_secs"] == -1


def test_exporters_do_not_share_state_with_the_specs():
    registry = builtin_registry()
    exported = export_tools("openai-realtime", registry)
    exported[2]["parameters"]["properties"]["action"]["enum"].append("hacked")
    assert "hacked" not in registry["send_action"].parameters["properties"]["action"]["enum"]
