from __future__ import annotations

import enum
from typing import Annotated, Any, Literal

import pydantic
import pytest
from jsonschema import Draft202012Validator

from echoagent.tools import ToolContext, ToolDefinitionError, parse_docstring, tool


def test_typed_function_becomes_a_portable_schema():
    @tool
    async def set_light(
        ctx: ToolContext,
        color: Literal["red", "green"],
        brightness: Annotated[float, pydantic.Field(ge=0, le=1)] = 0.5,
        label: str | None = None,
        tags: list[str] | None = None,
    ) -> dict[str, Any]:
        """Change the stage light.

        Call it when the scene changes.

        Args:
            color: which colour to show.
            brightness: from 0 (off) to 1 (full),
                continuing on a second line.
            label: text shown on the stage.

        Returns:
            something we do not copy.
        """
        return {}

    assert set_light.name == "set_light"
    assert set_light.description == "Change the stage light. Call it when the scene changes."
    assert set_light.context_param == "ctx"
    assert set_light.parameters == {
        "additionalProperties": False,
        "properties": {
            "color": {"description": "which colour to show.", "enum": ["red", "green"], "type": "string"},
            "brightness": {
                "default": 0.5,
                "description": "from 0 (off) to 1 (full), continuing on a second line.",
                "maximum": 1,
                "minimum": 0,
                "type": "number",
            },
            "label": {"description": "text shown on the stage.", "type": "string"},
            "tags": {"items": {"type": "string"}, "type": "array"},
        },
        "required": ["color"],
        "type": "object",
    }
    Draft202012Validator.check_schema(dict(set_light.parameters))
    assert "ctx" not in set_light.parameters["properties"]


def test_a_property_named_title_survives_title_stripping():
    @tool
    def find(title: str) -> str:
        """Find a song by title."""
        return title

    assert find.parameters["properties"] == {"title": {"type": "string"}}
    assert find("x") == "x"  # a ToolSpec still calls its function


# Module level: with postponed annotations, hints must resolve from the module globals.
class Speed(enum.Enum):
    slow = "slow"
    fast = "fast"


class Target(pydantic.BaseModel):
    x: float
    y: float


class Greeting(pydantic.BaseModel):
    """Greet someone by name."""

    name: str = pydantic.Field(description="who to greet")
    loud: bool = False


def test_enums_and_nested_models_are_inlined_without_refs():
    @tool(name="move_to", description="Walk somewhere.")
    def move(target: Target, speed: Speed = Speed.slow) -> str:
        return f"{target.x},{speed.value}"

    params = move.parameters
    assert move.name == "move_to" and move.description == "Walk somewhere."
    assert "$defs" not in params and "$ref" not in str(params)
    assert params["properties"]["speed"]["enum"] == ["slow", "fast"]
    assert params["properties"]["target"]["properties"]["x"] == {"type": "number"}
    assert move.prepare is not None
    kwargs = move.prepare({"target": {"x": 1, "y": 2}})
    assert isinstance(kwargs["target"], Target) and kwargs["speed"] is Speed.slow


def test_a_single_pydantic_model_parameter_is_the_schema():
    @tool
    def greet(args: Greeting) -> str:
        return ("HI " if args.loud else "hi ") + args.name

    assert greet.description == "Greet someone by name."
    assert greet.parameters["properties"]["name"] == {"description": "who to greet", "type": "string"}
    assert greet.parameters["required"] == ["name"]
    assert greet.prepare is not None
    assert isinstance(greet.prepare({"name": "Ada"})["args"], Greeting)


def test_sphinx_docstrings_are_understood():
    description, params = parse_docstring(
        """Do a thing.

        :param speed: how fast.
        :param str name: who.
        :returns: nothing
        """
    )
    assert description == "Do a thing."
    assert params == {"speed": "how fast.", "name": "who."}


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("def f(x):\n    '''Doc.'''", "parameter 'x' needs a type hint"),
        ("def f(*args: int):\n    '''Doc.'''", "plain keyword parameter"),
        ("def f(x: int, /):\n    '''Doc.'''", "plain keyword parameter"),
        ("def f(x: int):\n    pass", "needs a description"),
        ("def f(x: 'Missing'):\n    '''Doc.'''", "cannot resolve type hints"),
    ],
)
def test_untyped_or_undocumented_functions_are_refused(source, message):
    namespace: dict[str, Any] = {}
    exec(source, namespace)
    with pytest.raises(ToolDefinitionError, match=message):
        tool(namespace["f"])


def test_a_ref_wrapped_in_a_one_item_all_of_is_inlined_like_a_plain_ref():
    """pydantic 2.5 (our lower bound) writes ``{"allOf": [{"$ref": ...}], "default": ...}``
    for an enum parameter with a default; newer releases ``{"$ref": ..., "default": ...}``."""
    from echoagent.tools._spec import inline_refs

    defs = {"Speed": {"enum": ["slow", "fast"], "type": "string"}}
    old = {"$defs": defs, "properties": {"s": {"allOf": [{"$ref": "#/$defs/Speed"}], "default": "slow"}}}
    new = {"$defs": defs, "properties": {"s": {"$ref": "#/$defs/Speed", "default": "slow"}}}
    expected = {"properties": {"s": {"enum": ["slow", "fast"], "type": "string", "default": "slow"}}}
    assert inline_refs(old) == inline_refs(new) == expected
    # a real allOf (several parts, or more than a $ref) is left alone
    two = {"properties": {"s": {"allOf": [{"type": "string"}, {"minLength": 1}]}}}
    assert inline_refs(two) == two
