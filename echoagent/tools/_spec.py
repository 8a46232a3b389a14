"""`ToolSpec`: one provider-neutral tool definition (name, description, JSON Schema of
its arguments, handler, origin). Every provider format is exported from it."""

from __future__ import annotations

import inspect
import re
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from jsonschema import Draft202012Validator
from jsonschema.exceptions import SchemaError

from echoagent.tools._errors import ToolDefinitionError
from echoagent.tools.context import ToolContext

# Inside both the OpenAI and the Anthropic name rules.
_TOOL_NAME = re.compile(r"^[a-zA-Z0-9_-]{1,64}$")

Handler = Callable[..., Any]
"""Sync or async; receives the validated arguments as keywords (plus the context)."""

Prepare = Callable[[dict[str, Any]], dict[str, Any]]
"""Turns validated JSON arguments into handler keywords (e.g. builds a pydantic model)."""


def context_parameter(handler: Handler) -> str | None:
    """The name of the handler's parameter annotated `ToolContext`, if any."""
    try:
        signature = inspect.signature(handler)
    except (TypeError, ValueError):
        return None
    try:
        hints = typing.get_type_hints(handler)
    except Exception:  # unresolvable forward refs: fall back to the raw annotation text
        hints = {}
    for name, param in signature.parameters.items():
        annotation = hints.get(name, param.annotation)
        if annotation is ToolContext:
            return name
        if isinstance(annotation, str) and annotation.split(".")[-1] == "ToolContext":
            return name
    return None


@dataclass(frozen=True, eq=False)
class ToolSpec:
    """A tool: what the LLM is told (``name``, ``description``, ``parameters``) and what
    runs (``handler``). ``parameters`` is a draft 2020-12 JSON Schema whose top-level type
    is ``object``; it never mentions the `ToolContext` parameter."""

    name: str
    description: str
    parameters: Mapping[str, Any]
    handler: Handler
    plugin: str = ""  # the plugin that registered it ("builtin" for the built-ins)
    prepare: Prepare | None = field(default=None, repr=False, compare=False)
    context_param: str | None = field(default=None, init=False, compare=False)
    validator: Draft202012Validator = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not _TOOL_NAME.fullmatch(self.name):
            raise ToolDefinitionError(
                f"tool name {self.name!r} must be 1-64 characters of a-z, A-Z, 0-9, '_' or '-'"
            )
        if not isinstance(self.description, str) or not self.description.strip():
            raise ToolDefinitionError(f"tool {self.name!r} needs a description for the LLM")
        if not callable(self.handler):
            raise ToolDefinitionError(f"tool {self.name!r}: handler is not callable")
        if not isinstance(self.parameters, Mapping):
            raise ToolDefinitionError(f"tool {self.name!r}: parameters must be a JSON Schema object")
        if self.parameters.get("type") != "object":
            raise ToolDefinitionError(
                f"tool {self.name!r}: the parameters schema must have \"type\": \"object\" "
                "(every provider passes arguments as one JSON object)"
            )
        try:
            Draft202012Validator.check_schema(self.parameters)
        except SchemaError as err:
            where = "/".join(str(p) for p in err.absolute_path) or "(root)"
            raise ToolDefinitionError(
                f"tool {self.name!r}: invalid JSON Schema at {where}: {err.message}"
            ) from err
        object.__setattr__(self, "context_param", context_parameter(self.handler))
        object.__setattr__(self, "validator", Draft202012Validator(self.parameters))

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        """Call the handler directly (no validation): handy in unit tests."""
        return self.handler(*args, **kwargs)


# --- schema utilities shared by the decorator and the exporters -------------------------

_META_KEYS = ("$schema", "$id", "title", "description")


def strip_meta(schema: Mapping[str, Any]) -> dict[str, Any]:
    """The schema without its top-level document metadata (name and description travel
    next to it in every provider format)."""
    return {k: v for k, v in schema.items() if k not in _META_KEYS}


_SUBSCHEMA_MAPS = ("properties", "patternProperties", "$defs", "definitions", "dependentSchemas")
_SUBSCHEMA_LISTS = ("anyOf", "oneOf", "allOf", "prefixItems")
_SUBSCHEMA_ONE = (
    "items", "additionalProperties", "not", "if", "then", "else", "contains",
    "propertyNames", "unevaluatedProperties", "unevaluatedItems",
)


def map_subschemas(node: Any, fn: Callable[[Any], Any]) -> Any:
    """A copy of ``node`` with ``fn`` applied to each direct subschema (never to
    property *names*, so a property called ``title`` survives title stripping)."""
    if not isinstance(node, Mapping):
        return node
    out: dict[str, Any] = {}
    for key, value in node.items():
        if key in _SUBSCHEMA_MAPS and isinstance(value, Mapping):
            out[key] = {k: fn(v) for k, v in value.items()}
        elif key in _SUBSCHEMA_LISTS and isinstance(value, list):
            out[key] = [fn(v) for v in value]
        elif key in _SUBSCHEMA_ONE and isinstance(value, Mapping):
            out[key] = fn(value)
        else:
            out[key] = value
    return out


def inline_refs(schema: Mapping[str, Any]) -> dict[str, Any]:
    """Replace local ``#/$defs/X`` refs by the definitions they point to, and drop
    ``$defs``. Recursive definitions cannot be inlined and raise ToolDefinitionError."""
    defs: Mapping[str, Any] = schema.get("$defs", {})

    def resolve(node: Any, seen: tuple[str, ...]) -> Any:
        all_of = node.get("allOf") if isinstance(node, Mapping) else None
        if (
            isinstance(all_of, list)
            and len(all_of) == 1
            and isinstance(all_of[0], Mapping)
            and set(all_of[0]) == {"$ref"}
        ):
            # Older pydantic (2.5) wraps a $ref that has siblings (a default, a
            # description) in a one-item allOf; newer releases put the siblings next to it.
            node = {**{k: v for k, v in node.items() if k != "allOf"}, **all_of[0]}
        if isinstance(node, Mapping) and isinstance(node.get("$ref"), str):
            ref: str = node["$ref"]
            prefix = "#/$defs/"
            if not ref.startswith(prefix) or ref[len(prefix):] not in defs:
                raise ToolDefinitionError(f"cannot inline $ref {ref!r}: only local #/$defs refs")
            key = ref[len(prefix):]
            if key in seen:
                raise ToolDefinitionError(f"recursive schema definition {key!r} cannot be inlined")
            siblings = {k: v for k, v in node.items() if k != "$ref"}
            return {**resolve(defs[key], (*seen, key)), **siblings}
        return map_subschemas(node, lambda child: resolve(child, seen))

    resolved = resolve({k: v for k, v in schema.items() if k != "$defs"}, ())
    assert isinstance(resolved, dict)
    return resolved
