"""Dispatch: `ToolCall` in, `ToolResult` out, never an exception.

    unknown tool ─┐
    bad JSON ─────┤
    not an object ┤──▶ ToolResult(ok=False, content=<what the LLM should fix>)
    schema error ─┤
    handler error ┤
    timeout ──────┘

The handler only ever sees arguments that passed the tool's JSON Schema. A string enum
value that differs from an allowed one only in case, spaces, hyphens or underscores
("Raise up both hands") is taken as that value, and the result says so. Sync handlers
run in a worker thread so a slow one cannot stall the event loop, and so the timeout
holds for them too (a timed-out thread is abandoned, not killed).
"""

from __future__ import annotations

import inspect
import json
import math
from dataclasses import dataclass, replace
from functools import partial
from typing import Any, Literal

import anyio
import anyio.to_thread
import pydantic
from jsonschema import Draft202012Validator

from echoagent.errors import ToolError
from echoagent.events import ToolCall
from echoagent.tools._registry import ToolRegistry
from echoagent.tools._spec import ToolSpec
from echoagent.tools.context import ToolContext

ErrorKind = Literal[
    "unknown_tool",
    "invalid_json",
    "not_an_object",
    "invalid_arguments",
    "no_context",
    "tool_error",
    "handler_error",
    "timeout",
    "bad_result",
]

_MAX_MESSAGE = 800  # keep error text short enough for an LLM turn


@dataclass(frozen=True, slots=True)
class ToolResult:
    """What goes back to the agent. ``content`` is the string the LLM reads (JSON text
    for dict results, an explanation for errors); ``data`` keeps a dict result as a dict
    for in-process consumers; ``error`` says which kind of failure it was."""

    call_id: str
    ok: bool
    content: str
    data: dict[str, Any] | None = None
    error: ErrorKind | None = None
    normalized: dict[str, str] | None = None  # argument path -> the enum value used




def _fail(call_id: str, kind: ErrorKind, message: str) -> ToolResult:
    if len(message) > _MAX_MESSAGE:
        message = message[: _MAX_MESSAGE - 3] + "..."
    return ToolResult(call_id=call_id, ok=False, content=message, error=kind)


def _reject_constant(token: str) -> Any:
    raise ValueError(f"{token} is not a JSON number")


def _plain_json(value: Any, depth: int = 0) -> bool:
    """True when ``value`` is made only of JSON types (finite numbers, str keys)."""
    if depth > 64:
        return False
    if value is None or isinstance(value, bool | str | int):
        return True
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(_plain_json(v, depth + 1) for v in value)
    if isinstance(value, dict):
        return all(isinstance(k, str) and _plain_json(v, depth + 1) for k, v in value.items())
    return False


def _short(value: Any, limit: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _parse_arguments(spec: ToolSpec, call_id: str, raw: Any) -> dict[str, Any] | ToolResult:
    if isinstance(raw, str | bytes | bytearray):
        text = raw.decode("utf-8", "replace") if isinstance(raw, bytes | bytearray) else raw
        if not text.strip():
            return {}  # providers send "" for a call without arguments
        try:
            raw = json.loads(text, parse_constant=_reject_constant)
        except (ValueError, RecursionError) as err:
            return _fail(
                call_id,
                "invalid_json",
                f"Arguments for {spec.name} are not valid JSON ({err}). Send one JSON object, "
                f"e.g. {_example(spec)}.",
            )
    if not isinstance(raw, dict):
        return _fail(
            call_id,
            "not_an_object",
            f"Arguments for {spec.name} must be a JSON object, not {_json_type(raw)}. "
            f"Send e.g. {_example(spec)}.",
        )
    if not _plain_json(raw):
        return _fail(
            call_id,
            "not_an_object",
            f"Arguments for {spec.name} must be plain JSON values (string keys, finite "
            f"numbers). Send e.g. {_example(spec)}.",
        )
    return raw


def _json_type(value: Any) -> str:
    names = {list: "an array", str: "a string", bool: "a boolean", int: "a number", float: "a number"}
    if value is None:
        return "null"
    return names.get(type(value), f"a {type(value).__name__}")


def _example(spec: ToolSpec) -> str:
    """A minimal valid-looking object for the error message."""
    props: dict[str, Any] = dict(spec.parameters.get("properties", {}))
    required = [r for r in spec.parameters.get("required", []) if r in props]
    example: dict[str, Any] = {}
    for key in required:
        sub = props[key] if isinstance(props[key], dict) else {}
        if "enum" in sub and sub["enum"]:
            example[key] = sub["enum"][0]
        else:
            example[key] = {"string": "...", "integer": 1, "number": 0.5, "boolean": True}.get(
                str(sub.get("type")), "..."
            )
    return json.dumps(example, default=str)


def _drop_optional_nulls(spec: ToolSpec, arguments: dict[str, Any]) -> dict[str, Any]:
    """LLMs often send ``null`` for an optional argument they mean to omit: treat it as
    omitted when the property does not accept null."""
    props = spec.parameters.get("properties", {})
    required = set(spec.parameters.get("required", []))
    out = dict(arguments)
    for key, value in arguments.items():
        sub = props.get(key) if isinstance(props, dict) else None
        if (
            value is None
            and key not in required
            and isinstance(sub, dict | bool)
            and not Draft202012Validator(sub).is_valid(None)
        ):
            del out[key]
    return out


def _fold(text: str) -> str:
    """The spelling-insensitive key of an enum value: case, spaces, hyphens and
    underscores do not count ("Raise-Up both_hands" -> "raiseupbothhands")."""
    return "".join(ch for ch in text.casefold() if ch not in " -_\t")


def _fold_enums(
    schema: Any, value: Any, path: str, used: dict[str, tuple[str, str]]
) -> Any:
    """``value`` with every near-miss of a string enum replaced by the one canonical
    value it folds to. A value that folds to none, or to several, is left as it is, so
    validation reports it with the full list of allowed values."""
    if not isinstance(schema, dict):
        return value
    enum = schema.get("enum")
    if isinstance(value, str) and isinstance(enum, list) and value not in enum:
        key = _fold(value)
        matches = [v for v in enum if isinstance(v, str) and _fold(v) == key]
        if len(matches) == 1:
            used[path] = (value, matches[0])
            return matches[0]
        return value
    if isinstance(value, dict):
        props = schema.get("properties")
        if not isinstance(props, dict):
            return value
        return {
            k: _fold_enums(props.get(k), v, f"{path}.{k}" if path else k, used)
            for k, v in value.items()
        }
    if isinstance(value, list) and isinstance(schema.get("items"), dict):
        items = schema["items"]
        return [_fold_enums(items, v, f"{path}[{i}]", used) for i, v in enumerate(value)]
    return value


def _note_normalized(result: ToolResult, used: dict[str, tuple[str, str]]) -> ToolResult:
    """Tell the LLM which canonical value ran, so it can use that spelling next time."""
    if not used:
        return result
    mapping = {path: canonical for path, (_, canonical) in used.items()}
    words = "; ".join(f"{path}: {sent!r} was taken as {canon!r}" for path, (sent, canon) in used.items())
    if result.data is not None and "normalized_arguments" not in result.data:
        data = {**result.data, "normalized_arguments": mapping}
        content = json.dumps(data, ensure_ascii=False, allow_nan=False, default=str)
        return replace(result, content=content, data=data, normalized=mapping)
    return replace(result, content=f"{result.content} (note: {words})", normalized=mapping)


def _describe_violation(spec: ToolSpec, arguments: dict[str, Any]) -> str | None:
    """None when valid, else which field broke which rule, worded for the LLM."""
    errors = sorted(spec.validator.iter_errors(arguments), key=lambda e: (len(e.path), str(e.path)))
    if not errors:
        return None
    problems: list[str] = []
    for err in errors[:3]:
        path = ".".join(str(p) for p in err.absolute_path)
        rule = str(err.validator)
        if rule == "required" and isinstance(err.instance, dict):
            missing = [r for r in err.validator_value if r not in err.instance]
            field = ".".join(filter(None, [path, *missing[:1]]))
            problems.append(f"field '{field}' is required but missing (rule: required)")
        elif rule in ("additionalProperties", "unevaluatedProperties") and isinstance(
            err.instance, dict
        ):
            known = set(err.schema.get("properties", {}))
            extra = [k for k in err.instance if k not in known]
            field = ".".join(filter(None, [path, *extra[:1]]))
            allowed = ", ".join(sorted(known)) or "none"
            problems.append(
                f"field '{field}' is not allowed (rule: {rule}; allowed fields: {allowed})"
            )
        elif rule == "enum" and isinstance(err.validator_value, list):
            allowed = ", ".join(_short(v, 40) for v in err.validator_value)
            problems.append(
                f"field '{path or '(arguments)'}': {_short(err.instance, 40)} is not one of the "
                f"allowed values: {allowed} (rule: enum)"
            )
        else:
            field = path or "(arguments)"
            message = err.message if len(err.message) < 300 else err.message[:297] + "..."
            problems.append(f"field '{field}': {message} (rule: {rule})")
    more = f" (+{len(errors) - 3} more)" if len(errors) > 3 else ""
    return f"Invalid arguments for {spec.name}: " + "; ".join(problems) + more + ". Fix and call again."


def _to_content(spec: ToolSpec, call_id: str, value: Any) -> ToolResult:
    if isinstance(value, pydantic.BaseModel):
        value = value.model_dump(mode="json")
    if value is None:
        value = {"status": "ok"}
    if isinstance(value, str):
        return ToolResult(call_id=call_id, ok=True, content=value)
    try:
        content = json.dumps(value, ensure_ascii=False, allow_nan=False)
    except (TypeError, ValueError) as err:
        return _fail(
            call_id, "bad_result", f"Tool {spec.name} returned a result that is not JSON ({err})."
        )
    data = value if isinstance(value, dict) else None
    return ToolResult(call_id=call_id, ok=True, content=content, data=data)


async def _run_handler(spec: ToolSpec, kwargs: dict[str, Any]) -> Any:
    if inspect.iscoroutinefunction(spec.handler):
        value = await spec.handler(**kwargs)
    else:
        value = await anyio.to_thread.run_sync(
            partial(spec.handler, **kwargs), abandon_on_cancel=True
        )
    if inspect.isawaitable(value):  # a sync function that returned a coroutine
        value = await value
    return value


async def dispatch(
    registry: ToolRegistry,
    call: ToolCall,
    *,
    context: ToolContext | None = None,
    timeout: float = 10.0,
) -> ToolResult:
    """Validate ``call`` against its tool's schema, run the handler, wrap the outcome.
    Never raises (cancellation of the caller still propagates)."""
    call_id = str(call.call_id)
    spec = registry.get(call.name) if isinstance(call.name, str) else None
    if spec is None:
        available = ", ".join(registry.names()) or "none"
        return _fail(
            call_id, "unknown_tool", f"Unknown tool {_short(call.name)}. Available tools: {available}."
        )
    parsed = _parse_arguments(spec, call_id, call.arguments)
    if isinstance(parsed, ToolResult):
        return parsed
    used: dict[str, tuple[str, str]] = {}
    arguments = _fold_enums(spec.parameters, _drop_optional_nulls(spec, parsed), "", used)
    try:
        violation = _describe_violation(spec, arguments)
    except Exception as err:  # a schema the validator cannot apply to this instance
        violation = f"Invalid arguments for {spec.name}: {err}."
    if violation is not None:
        return _fail(call_id, "invalid_arguments", violation)
    try:
        kwargs = spec.prepare(arguments) if spec.prepare is not None else dict(arguments)
    except pydantic.ValidationError as err:
        first = err.errors()[0]
        field = ".".join(str(p) for p in first["loc"]) or "(arguments)"
        return _fail(
            call_id,
            "invalid_arguments",
            f"Invalid arguments for {spec.name}: field '{field}': {first['msg']} "
            f"(rule: {first['type']}). Fix and call again.",
        )
    except Exception as err:
        return _fail(call_id, "handler_error", f"Tool {spec.name} failed: {err}")
    if spec.context_param is not None:
        if context is None:
            return _fail(
                call_id,
                "no_context",
                f"Tool {spec.name} needs the live avatar, but none is attached right now.",
            )
        kwargs[spec.context_param] = context
    value: Any = None
    try:
        with anyio.move_on_after(timeout) as scope:
            value = await _run_handler(spec, kwargs)
    except ToolError as err:
        return _fail(call_id, "tool_error", f"{spec.name} failed: {err}")
    except Exception as err:
        return _fail(
            call_id,
            "handler_error",
            f"Tool {spec.name} failed with an internal error ({type(err).__name__}: {err}). "
            "Do not retry the same call.",
        )
    if scope.cancelled_caught:
        return _fail(
            call_id,
            "timeout",
            f"Tool {spec.name} did not finish within {timeout:g} s and was abandoned; "
            "its effect is unknown. Tell the user and go on.",
        )
    result = _to_content(spec, call_id, value)
    return _note_normalized(result, used) if result.ok else result


def dispatch_sync(
    registry: ToolRegistry,
    call: ToolCall,
    *,
    context: ToolContext | None = None,
    timeout: float = 10.0,
) -> ToolResult:
    """`dispatch` for code without an event loop (the CLI, scripts)."""

    async def run() -> ToolResult:
        return await dispatch(registry, call, context=context, timeout=timeout)

    return anyio.run(run)
