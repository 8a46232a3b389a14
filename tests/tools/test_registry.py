from __future__ import annotations

import pytest

from echoagent.tools import ToolDefinitionError, ToolRegistry, ToolSpec


def _spec(name: str, plugin: str = "") -> ToolSpec:
    return ToolSpec(
        name=name,
        description=f"the {name} tool",
        parameters={"type": "object", "properties": {}},
        handler=lambda: "ok",
        plugin=plugin,
    )


def test_duplicates_are_refused_unless_replace():
    registry = ToolRegistry()
    registry.add(_spec("wave", plugin="a"))
    with pytest.raises(ToolDefinitionError, match="'wave' is already registered by plugin 'a'"):
        registry.add(_spec("wave", plugin="b"))
    registry.add(_spec("wave", plugin="b"), replace=True)
    assert registry["wave"].plugin == "b"
    assert len(registry) == 1


def test_view_is_read_only_and_iteration_keeps_registration_order():
    registry = ToolRegistry()
    for name in ("b", "a", "c"):
        registry.add(_spec(name))
    assert registry.names() == ("b", "a", "c")
    assert [s.name for s in registry] == ["b", "a", "c"]
    view = registry.view()
    with pytest.raises(TypeError):
        view["d"] = _spec("d")  # type: ignore[index]
    registry.remove("a")
    assert "a" not in view and "a" not in registry


def test_only_tool_specs_are_accepted():
    with pytest.raises(ToolDefinitionError, match="expected a ToolSpec"):
        ToolRegistry().add({"name": "x"})  # type: ignore[arg-type]


def test_unknown_lookup_names_known_tools():
    registry = ToolRegistry()
    registry.add(_spec("a"))
    assert registry.get("z") is None
    with pytest.raises(KeyError, match="known: a"):
        registry["z"]


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"name": "has space"}, "1-64 characters"),
        ({"name": "x" * 65}, "1-64 characters"),
        ({"description": "  "}, "needs a description"),
        ({"parameters": {"type": "array"}}, '"type": "object"'),
        ({"parameters": {"type": "object", "properties": {"a": {"type": "nope"}}}},
         "invalid JSON Schema at properties/a/type"),
        ({"handler": 42}, "handler is not callable"),
    ],
)
def test_malformed_specs_are_refused(fields, message):
    base = {
        "name": "ok",
        "description": "fine",
        "parameters": {"type": "object"},
        "handler": lambda: None,
    }
    with pytest.raises(ToolDefinitionError, match=message):
        ToolSpec(**{**base, **fields})
