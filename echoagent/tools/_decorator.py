"""``@tool``: a typed function (or one taking a pydantic model) becomes a `ToolSpec`.

    @tool
    async def set_mood(ctx: ToolContext, mood: Literal["sad", "angry"], intensity: float = 0.5):
        '''Change the avatar's mood.

        Args:
            mood: the mood to take on.
            intensity: how strongly, 0 to 1.
        '''

The docstring's first part is the tool description; its ``Args:`` section (Google style,
or Sphinx ``:param x:``) describes the parameters. Pydantic builds the schema, which is
then made portable: no titles, no ``$defs``/``$ref``, optional ``X | None = None``
written as plain ``X`` (left out means None).
"""

from __future__ import annotations

import inspect
import re
import sys
import types
import typing
from collections.abc import Callable, Mapping
from typing import Any, overload

import pydantic

from echoagent.tools._errors import ToolDefinitionError
from echoagent.tools._spec import Handler, Prepare, ToolSpec, inline_refs, map_subschemas
from echoagent.tools.context import ToolContext

_SECTION = re.compile(r"^\s*(Args|Arguments|Parameters|Params)\s*:\s*$")
_OTHER_SECTION = re.compile(r"^\s*(Returns?|Raises|Yields|Examples?|Notes?)\s*:\s*$")
_ARG_LINE = re.compile(r"^\s*\*{0,2}(\w+)\s*(?:\([^)]*\))?\s*:\s*(.*)$")
_SPHINX = re.compile(r"^\s*:param\s+(?:[^:]*\s)?(\w+)\s*:\s*(.*)$")


def parse_docstring(doc: str | None) -> tuple[str, dict[str, str]]:
    """(description, {parameter: description}) from a Google- or Sphinx-style docstring."""
    if not doc:
        return "", {}
    summary: list[str] = []
    params: dict[str, str] = {}
    current: str | None = None
    arg_indent: int | None = None
    mode = "summary"
    for line in inspect.cleandoc(doc).splitlines():
        indent = len(line) - len(line.lstrip())
        sphinx = _SPHINX.match(line)
        if sphinx:
            mode, current = "sphinx", sphinx.group(1)
            params[current] = sphinx.group(2).strip()
        elif _SECTION.match(line):
            mode, current, arg_indent = "args", None, None
        elif _OTHER_SECTION.match(line) or line.lstrip().startswith(":"):
            mode, current = "skip", None
        elif mode == "summary":
            summary.append(line)
        elif mode in ("args", "sphinx") and line.strip():
            arg = _ARG_LINE.match(line) if mode == "args" else None
            if arg and (arg_indent is None or indent <= arg_indent):
                arg_indent = indent
                current = arg.group(1)
                params[current] = arg.group(2).strip()
            elif current is not None:  # a continuation line
                params[current] = f"{params[current]} {line.strip()}".strip()
    return " ".join(" ".join(summary).split()), params


def portable_schema(schema: Mapping[str, Any]) -> dict[str, Any]:
    """Pydantic's schema made portable across providers (see the module docstring)."""

    def clean(node: Any) -> Any:
        if not isinstance(node, Mapping):
            return node
        node = dict(node)
        node.pop("title", None)
        branches = node.get("anyOf")
        if (
            isinstance(branches, list)
            and len(branches) == 2
            and {"type": "null"} in branches
            and "default" in node
            and node["default"] is None
        ):
            other = next(b for b in branches if b != {"type": "null"})
            node.pop("anyOf")
            node.pop("default")
            node = {**other, **node}
        return map_subschemas(node, clean)

    cleaned = clean(inline_refs(schema))
    assert isinstance(cleaned, dict)
    cleaned.setdefault("properties", {})
    if not cleaned.get("required"):
        cleaned.pop("required", None)
    return cleaned


def _parameter_hints(fn: Handler, localns: Mapping[str, Any] | None) -> dict[str, Any]:
    """Resolved parameter annotations. The return annotation is skipped (a tool's result
    type is free), and ``localns`` lets a tool defined inside a function use local types."""
    annotations = {k: v for k, v in getattr(fn, "__annotations__", {}).items() if k != "return"}
    holder = types.SimpleNamespace(__annotations__=annotations)
    hints = typing.get_type_hints(
        holder,
        globalns=getattr(fn, "__globals__", {}),
        localns=dict(localns) if localns is not None else None,
        include_extras=True,
    )
    return dict(hints)


def _is_model(annotation: Any) -> bool:
    return isinstance(annotation, type) and issubclass(annotation, pydantic.BaseModel)


def spec_from_function(
    fn: Handler,
    *,
    name: str | None = None,
    description: str | None = None,
    plugin: str = "",
    localns: Mapping[str, Any] | None = None,
) -> ToolSpec:
    """Derive a `ToolSpec` from a typed function; see the module docstring."""
    tool_name: str = name or str(getattr(fn, "__name__", ""))
    doc_description, arg_docs = parse_docstring(inspect.getdoc(fn))
    try:
        hints = _parameter_hints(fn, localns)
    except Exception as err:
        raise ToolDefinitionError(f"tool {tool_name!r}: cannot resolve type hints: {err}") from err
    params = [
        p for p in inspect.signature(fn).parameters.values() if hints.get(p.name) is not ToolContext
    ]
    for p in params:
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD, p.POSITIONAL_ONLY):
            raise ToolDefinitionError(
                f"tool {tool_name!r}: parameter {p.name!r} must be a plain keyword parameter"
            )
        if p.name not in hints:
            raise ToolDefinitionError(f"tool {tool_name!r}: parameter {p.name!r} needs a type hint")

    prepare: Prepare
    if len(params) == 1 and _is_model(hints[params[0].name]):
        model: type[pydantic.BaseModel] = hints[params[0].name]
        arg_name = params[0].name
        raw = model.model_json_schema()
        doc_description = doc_description or parse_docstring(model.__doc__)[0]

        def prepare_model(arguments: dict[str, Any]) -> dict[str, Any]:
            return {arg_name: model.model_validate(arguments)}

        prepare = prepare_model
    else:
        fields: dict[str, Any] = {}
        for p in params:
            default = ... if p.default is inspect.Parameter.empty else p.default
            fields[p.name] = (hints[p.name], pydantic.Field(default, description=arg_docs.get(p.name)))
        try:
            args_model = pydantic.create_model(
                f"{tool_name}_arguments",
                __config__=pydantic.ConfigDict(extra="forbid"),
                **fields,
            )
            raw = args_model.model_json_schema()
        except Exception as err:
            raise ToolDefinitionError(f"tool {tool_name!r}: cannot derive a schema: {err}") from err
        names = tuple(fields)

        def prepare_fields(arguments: dict[str, Any]) -> dict[str, Any]:
            validated = args_model.model_validate(arguments)
            return {n: getattr(validated, n) for n in names}

        prepare = prepare_fields
    schema = portable_schema(raw)
    return ToolSpec(
        name=tool_name,
        description=description or doc_description,
        parameters=schema,
        handler=fn,
        plugin=plugin,
        prepare=prepare,
    )


@overload
def tool(fn: Handler, /) -> ToolSpec: ...


@overload
def tool(
    *, name: str | None = None, description: str | None = None, plugin: str = ""
) -> Callable[[Handler], ToolSpec]: ...


def tool(
    fn: Handler | None = None,
    /,
    *,
    name: str | None = None,
    description: str | None = None,
    plugin: str = "",
) -> ToolSpec | Callable[[Handler], ToolSpec]:
    """Decorator: ``@tool`` or ``@tool(name=..., description=...)``. Returns a `ToolSpec`
    (still callable, calling the function directly)."""
    # The defining scope's locals, so `x: LocalModel` resolves under postponed annotations.
    localns = sys._getframe(1).f_locals
    if fn is not None:
        return spec_from_function(
            fn, name=name, description=description, plugin=plugin, localns=localns
        )

    def wrap(inner: Handler) -> ToolSpec:
        return spec_from_function(
            inner, name=name, description=description, plugin=plugin, localns=localns
        )

    return wrap
