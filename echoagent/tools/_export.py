"""Provider tool formats, each a small pure function of the same `ToolSpec`s.

| format            | one tool                                                        |
|-------------------|-----------------------------------------------------------------|
| openai-realtime   | {type: function, name, description, parameters}  (no strict)    |
| openai-chat       | {type: function, function: {name, description, parameters}}     |
| openai-responses  | {type: function, name, description, parameters, strict: false}  |
| elevenlabs        | {type: client, name, description, parameters, expects_response, |
|                   |  response_timeout_secs}, parameters in ElevenLabs' subset       |
| anthropic         | {name, description, input_schema}                               |
| mcp               | {"tools": [{name, description, inputSchema}]}  (tools/list)     |

``strict`` is never turned on: OpenAI's strict mode needs every property required, and
``play_music``'s title is optional. Dispatch validates every call client-side anyway.
ElevenLabs accepts only a JSON Schema subset (types, string enums, descriptions,
properties/required, items), so other constraints are moved into the description text.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from echoagent.tools._spec import ToolSpec, inline_refs, strip_meta

Exported = Any  # a JSON-able value
Exporter = Callable[[Iterable[ToolSpec]], Exported]


def _parameters(spec: ToolSpec) -> dict[str, Any]:
    return copy.deepcopy(strip_meta(spec.parameters))


def to_openai_realtime(specs: Iterable[ToolSpec]) -> list[dict[str, Any]]:
    """``session.tools`` of an OpenAI Realtime ``session.update`` (GA and beta)."""
    return [
        {"type": "function", "name": s.name, "description": s.description, "parameters": _parameters(s)}
        for s in specs
    ]


def to_openai_chat(specs: Iterable[ToolSpec]) -> list[dict[str, Any]]:
    """``tools`` of a Chat Completions request (the nested ``function`` shape)."""
    return [
        {
            "type": "function",
            "function": {"name": s.name, "description": s.description, "parameters": _parameters(s)},
        }
        for s in specs
    ]


def to_openai_responses(specs: Iterable[ToolSpec]) -> list[dict[str, Any]]:
    """``tools`` of a Responses API request (flat; ``strict`` is a required key)."""
    return [
        {
            "type": "function",
            "name": s.name,
            "description": s.description,
            "parameters": _parameters(s),
            "strict": False,
        }
        for s in specs
    ]


def to_anthropic(specs: Iterable[ToolSpec]) -> list[dict[str, Any]]:
    """``tools`` of an Anthropic Messages request."""
    return [{"name": s.name, "description": s.description, "input_schema": _parameters(s)} for s in specs]


def to_mcp(specs: Iterable[ToolSpec]) -> dict[str, Any]:
    """An MCP ``tools/list`` result."""
    return {
        "tools": [
            {"name": s.name, "description": s.description, "inputSchema": _parameters(s)}
            for s in specs
        ]
    }


# --- ElevenLabs -------------------------------------------------------------------------

_LEAF_TYPES = ("string", "integer", "number", "boolean")


def _fmt(value: Any) -> str:
    return json.dumps(value, ensure_ascii=False)


def _constraint_notes(node: Mapping[str, Any]) -> list[str]:
    """Plain-words versions of the keywords the ElevenLabs subset cannot carry."""
    notes: list[str] = []
    lo, hi = node.get("minimum"), node.get("maximum")
    if lo is not None and hi is not None:
        notes.append(f"from {_fmt(lo)} to {_fmt(hi)}")
    elif lo is not None:
        notes.append(f"at least {_fmt(lo)}")
    elif hi is not None:
        notes.append(f"at most {_fmt(hi)}")
    if "exclusiveMinimum" in node:
        notes.append(f"greater than {_fmt(node['exclusiveMinimum'])}")
    if "exclusiveMaximum" in node:
        notes.append(f"less than {_fmt(node['exclusiveMaximum'])}")
    if "multipleOf" in node:
        notes.append(f"a multiple of {_fmt(node['multipleOf'])}")
    if "minLength" in node and node["minLength"] > 1:  # 1 ("not empty") goes without saying
        notes.append(f"at least {node['minLength']} characters")
    if "maxLength" in node:
        notes.append(f"at most {node['maxLength']} characters")
    if "pattern" in node:
        notes.append(f"matching the regex {node['pattern']}")
    if "format" in node:
        notes.append(f"format {node['format']}")
    if "minItems" in node:
        notes.append(f"at least {node['minItems']} items")
    if "maxItems" in node:
        notes.append(f"at most {node['maxItems']} items")
    if "enum" in node and not all(isinstance(v, str) for v in node["enum"]):
        notes.append("one of " + ", ".join(_fmt(v) for v in node["enum"]))
    if "const" in node:
        notes.append(f"always {_fmt(node['const'])}")
    return notes


def _describe(node: Mapping[str, Any], fallback: str) -> str:
    text = str(node.get("description") or fallback).strip()
    notes = _constraint_notes(node)
    if notes:
        text = f"{text.rstrip('.')}. Constraints: {'; '.join(notes)}."
    if "default" in node:
        text = f"{text.rstrip('.')}. Default: {_fmt(node['default'])}."
    return text


def _leaf_type(node: Mapping[str, Any]) -> str | None:
    kind = node.get("type")
    if isinstance(kind, list):  # ["string", "null"]: the non-null one
        kinds = [k for k in kind if k != "null"]
        kind = kinds[0] if len(kinds) == 1 else None
    if kind is None and "enum" in node and all(isinstance(v, str) for v in node["enum"]):
        kind = "string"
    if kind is None and "const" in node and isinstance(node["const"], str):
        kind = "string"
    return kind if isinstance(kind, str) else None


def _elevenlabs_node(node: Mapping[str, Any], name: str) -> dict[str, Any]:
    for key in ("anyOf", "oneOf"):  # X | None collapses to X; other unions become strings
        branches = node.get(key)
        if isinstance(branches, list):
            real = [b for b in branches if b != {"type": "null"}]
            rest = {k: v for k, v in node.items() if k != key}
            node = {**real[0], **rest} if len(real) == 1 else {**rest, "type": "string"}
    kind = _leaf_type(node)
    if kind == "object":
        props = node.get("properties", {})
        out: dict[str, Any] = {"type": "object"}
        if name:
            out["description"] = _describe(node, name.replace("_", " "))
        out["required"] = [r for r in node.get("required", []) if r in props]
        out["properties"] = {k: _elevenlabs_node(v, k) for k, v in props.items()}
        return out
    if kind == "array":
        items = node.get("items")
        return {
            "type": "array",
            "description": _describe(node, name.replace("_", " ")),
            "items": _elevenlabs_node(items if isinstance(items, Mapping) else {}, f"{name} item"),
        }
    leaf: dict[str, Any] = {"type": kind if kind in _LEAF_TYPES else "string"}
    enum = node.get("enum")
    if leaf["type"] == "string" and isinstance(enum, list) and all(isinstance(v, str) for v in enum):
        leaf["enum"] = list(enum)
    elif leaf["type"] == "string" and isinstance(node.get("const"), str):
        leaf["enum"] = [node["const"]]
    leaf["description"] = _describe(node, name.replace("_", " "))
    return leaf


def elevenlabs_parameters(schema: Mapping[str, Any]) -> dict[str, Any]:
    """A tool's argument schema rewritten into the ElevenLabs client-tool subset."""
    return _elevenlabs_node(inline_refs(strip_meta(schema)), "")


def to_elevenlabs(
    specs: Iterable[ToolSpec], *, expects_response: bool = True, response_timeout_secs: int = 15
) -> list[dict[str, Any]]:
    """ElevenLabs client tool configs (``tool_config`` bodies for ``POST /v1/convai/tools``).

    ``expects_response`` is on so the LLM hears back (e.g. "no track matches"); the
    timeout leaves room for dispatch's own 10 s handler timeout.
    """
    if not 1 <= response_timeout_secs <= 120 and response_timeout_secs != -1:
        raise ValueError("response_timeout_secs must be 1..120, or -1 to wait indefinitely")
    return [
        {
            "type": "client",
            "name": s.name,
            "description": s.description,
            "parameters": elevenlabs_parameters(s.parameters),
            "expects_response": expects_response,
            "response_timeout_secs": response_timeout_secs,
        }
        for s in specs
    ]


EXPORT_FORMATS: Mapping[str, Exporter] = {
    "openai-realtime": to_openai_realtime,
    "openai-chat": to_openai_chat,
    "openai-responses": to_openai_responses,
    "elevenlabs": to_elevenlabs,
    "anthropic": to_anthropic,
    "mcp": to_mcp,
}


def export_tools(format: str, specs: Iterable[ToolSpec]) -> Exported:
    """Export ``specs`` in ``format`` (a key of `EXPORT_FORMATS`); ValueError otherwise."""
    exporter = EXPORT_FORMATS.get(format)
    if exporter is None:
        raise ValueError(
            f"unknown export format {format!r}; choose one of: {', '.join(EXPORT_FORMATS)}"
        )
    return exporter(list(specs))


def export_json(format: str, specs: Iterable[ToolSpec]) -> str:
    """`export_tools` as the pretty JSON text committed under docs/tools/."""
    return json.dumps(export_tools(format, specs), indent=2, ensure_ascii=False) + "\n"
