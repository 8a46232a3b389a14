"""Dispatch: every bad call becomes an error result an LLM can act on; a handler only
ever sees valid arguments."""

from __future__ import annotations

import json
import threading
from typing import Annotated, Any, Literal

import anyio
import anyio.from_thread
import pydantic
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from echoagent.errors import ToolError
from echoagent.events import ToolCall
from echoagent.tools import (
    HeadlessAvatar,
    ToolContext,
    ToolRegistry,
    ToolResult,
    builtin_registry,
    dispatch,
    dispatch_sync,
    tool,
)


@pytest.fixture
def registry() -> ToolRegistry:
    return builtin_registry()


@pytest.fixture
def avatar(registry: ToolRegistry) -> HeadlessAvatar:
    return HeadlessAvatar(registry.actions, tracks=["Blue Danube", "Rock Anthem"])


@pytest.fixture
def ctx(avatar: HeadlessAvatar) -> ToolContext:
    return ToolContext(avatar=avatar)


def call(registry: ToolRegistry, name: str, arguments: Any, ctx: ToolContext | None = None,
         **kw: Any) -> ToolResult:
    return dispatch_sync(registry, ToolCall("c1", name, arguments), context=ctx, **kw)


# --- success --------------------------------------------------------------------------

def test_send_action_reaches_the_avatar_and_returns_json_text(registry, ctx, avatar):
    result = call(registry, "send_action", {"action": "thinking"}, ctx)
    assert result.ok and result.error is None and result.call_id == "c1"
    assert json.loads(result.content) == result.data
    assert result.data is not None and result.data["status"] == "started"
    assert result.data["action"] == "thinking" and result.data["kind"] == "gesture"
    assert avatar.calls[-1].method == "send_action"
    assert avatar.calls[-1].arguments == {"action": "thinking"}


def test_arguments_as_a_json_string_are_parsed(registry, ctx, avatar):
    result = call(registry, "play_music", '{"title": "danube"}', ctx)
    assert result.ok and result.data == {"status": "playing", "track": "Blue Danube"}
    assert call(registry, "stop_music", "", ctx).data == {"status": "stopped", "track": "Blue Danube"}


def test_an_explicit_null_for_an_optional_argument_means_omitted(registry, ctx, avatar):
    result = call(registry, "play_music", {"title": None}, ctx)
    assert result.ok and avatar.calls[-1].arguments == {"title": None}
    assert result.data == {"status": "playing", "track": "Blue Danube"}


# --- every kind of bad call ------------------------------------------------------------

def test_unknown_tool_lists_the_available_ones(registry, ctx):
    result = call(registry, "dance", {}, ctx)
    assert not result.ok and result.error == "unknown_tool"
    assert result.content == (
        "Unknown tool 'dance'. Available tools: play_music, stop_music, send_action."
    )


def test_arguments_that_are_not_json(registry, ctx, avatar):
    result = call(registry, "send_action", '{"action": thinking}', ctx)
    assert not result.ok and result.error == "invalid_json"
    assert result.content.startswith("Arguments for send_action are not valid JSON (Expecting value")
    assert 'e.g. {"action": "raise_up_left_hand"}' in result.content
    assert avatar.calls == []


def test_nan_is_not_json(registry, ctx):
    result = call(registry, "send_action", '{"action": NaN}', ctx)
    assert result.error == "invalid_json" and "NaN is not a JSON number" in result.content


@pytest.mark.parametrize(
    ("arguments", "kind"),
    [("[1, 2]", "an array"), ('"thinking"', "a string"), ("3", "a number"), ("null", "null"),
     (("thinking",), "a tuple")],
)
def test_arguments_that_are_not_an_object(registry, ctx, arguments, kind):
    result = call(registry, "send_action", arguments, ctx)
    assert not result.ok and result.error == "not_an_object"
    assert f"Arguments for send_action must be a JSON object, not {kind}." in result.content


def test_non_json_values_inside_an_object_are_refused(registry, ctx):
    result = call(registry, "send_action", {"action": float("nan")}, ctx)
    assert result.error == "not_an_object" and "plain JSON values" in result.content
    result = call(registry, "send_action", {1: "thinking"}, ctx)
    assert result.error == "not_an_object"


def test_enum_violation_names_the_field_and_the_rule(registry, ctx, avatar):
    result = call(registry, "send_action", {"action": "dance"}, ctx)
    assert not result.ok and result.error == "invalid_arguments"
    assert result.content.startswith(
        "Invalid arguments for send_action: field 'action': 'dance' is not one of the allowed "
        "values: 'raise_up_left_hand', 'raise_up_right_hand',"
    )
    assert result.content.endswith("'sad', 'neutral' (rule: enum). Fix and call again.")
    assert avatar.calls == []


def test_missing_required_field(registry, ctx):
    result = call(registry, "send_action", {}, ctx)
    assert result.content == (
        "Invalid arguments for send_action: field 'action' is required but missing "
        "(rule: required). Fix and call again."
    )


def test_unexpected_field(registry, ctx):
    result = call(registry, "send_action", {"action": "sad", "speed": 2}, ctx)
    assert result.error == "invalid_arguments"
    assert "field 'speed' is not allowed (rule: additionalProperties; allowed fields: action)" in result.content


def test_wrong_type_and_min_length(registry, ctx):
    result = call(registry, "play_music", {"title": 5}, ctx)
    assert "field 'title': 5 is not of type 'string' (rule: type)" in result.content
    result = call(registry, "play_music", {"title": ""}, ctx)
    assert "field 'title'" in result.content and "(rule: minLength)" in result.content


def test_numeric_range_violation_in_a_derived_schema():
    @tool
    def volume(level: Annotated[int, pydantic.Field(ge=0, le=10)]) -> str:
        """Set the volume."""
        return f"volume {level}"

    registry = ToolRegistry()
    registry.add(volume)
    result = call(registry, "volume", {"level": 11})
    assert result.content == (
        "Invalid arguments for volume: field 'level': 11 is greater than the maximum of 10 "
        "(rule: maximum). Fix and call again."
    )
    assert call(registry, "volume", {"level": 3}).content == "volume 3"


class Booking(pydantic.BaseModel):
    """Book a seat."""

    seat: str

    @pydantic.field_validator("seat")
    @classmethod
    def _row_exists(cls, value: str) -> str:
        if not value.startswith("A"):
            raise ValueError("only row A is open")
        return value


def test_a_pydantic_validator_beyond_the_schema_becomes_an_argument_error():
    seen: list[Booking] = []

    @tool
    def book(req: Booking) -> str:
        seen.append(req)
        return f"booked {req.seat}"

    registry = ToolRegistry()
    registry.add(book)
    result = call(registry, "book", {"seat": "B2"})
    assert result.error == "invalid_arguments" and seen == []
    assert result.content == (
        "Invalid arguments for book: field 'seat': Value error, only row A is open "
        "(rule: value_error). Fix and call again."
    )
    assert call(registry, "book", {"seat": "A1"}).content == "booked A1"
    assert seen == [Booking(seat="A1")]


def test_handler_tool_error_message_goes_to_the_llm(registry, ctx):
    result = call(registry, "play_music", {"title": "jazz"}, ctx)
    assert not result.ok and result.error == "tool_error"
    assert result.content.startswith("play_music failed: no track matches 'jazz'; available tracks: Blue Danube, Rock Anthem.")


def test_handler_crash_becomes_an_error_result():
    @tool
    def explode() -> None:
        """Always fails."""
        raise RuntimeError("boom")

    registry = ToolRegistry()
    registry.add(explode)
    result = call(registry, "explode", {})
    assert not result.ok and result.error == "handler_error"
    assert result.content == (
        "Tool explode failed with an internal error (RuntimeError: boom). Do not retry the same call."
    )


def test_a_tool_needing_the_avatar_without_a_context(registry):
    result = call(registry, "stop_music", {})
    assert result.error == "no_context"
    assert result.content == "Tool stop_music needs the live avatar, but none is attached right now."


def test_async_handler_timeout():
    @tool
    async def hang() -> str:
        """Never returns."""
        await anyio.sleep_forever()
        return "unreachable"

    registry = ToolRegistry()
    registry.add(hang)
    result = call(registry, "hang", {}, timeout=0.05)
    assert not result.ok and result.error == "timeout"
    assert result.content.startswith("Tool hang did not finish within 0.05 s and was abandoned")


def test_sync_handler_timeout_does_not_block_the_loop():
    release = threading.Event()

    @tool
    def block() -> str:
        """Blocks a thread."""
        release.wait(10)
        return "late"

    registry = ToolRegistry()
    registry.add(block)
    try:
        result = call(registry, "block", {}, timeout=0.05)
    finally:
        release.set()
    assert result.error == "timeout" and "block did not finish within 0.05 s" in result.content


def test_unserialisable_result():
    @tool
    def weird() -> object:
        """Returns a set."""
        return {"x": {1, 2}}

    registry = ToolRegistry()
    registry.add(weird)
    result = call(registry, "weird", {})
    assert result.error == "bad_result" and "not JSON" in result.content


def test_a_huge_bad_value_is_abbreviated_but_the_allowed_values_survive(registry, ctx):
    result = call(registry, "send_action", {"action": "x" * 5000}, ctx)
    assert len(result.content) <= 800
    assert "field 'action': '" + "x" * 36 + "... is not one of" in result.content
    assert "'neutral' (rule: enum)" in result.content


def test_error_text_is_bounded():
    @tool
    def many(a: int, b: int, c: int, d: int) -> str:
        """Four numbers."""
        return "ok"

    registry = ToolRegistry()
    registry.add(many)
    result = call(registry, "many", {k: "y" * 2000 for k in "abcd"})
    assert len(result.content) <= 800 and result.content.endswith("...")


# --- handler kinds and results ---------------------------------------------------------

def test_sync_and_async_handlers_and_result_shapes():
    class Out(pydantic.BaseModel):
        n: int

    @tool
    def text() -> str:
        """Plain text."""
        return "done"

    @tool
    async def nothing() -> None:
        """No result."""

    @tool
    def model(n: int) -> Out:
        """A model result."""
        return Out(n=n)

    @tool
    def items(mood: Literal["a", "b"]) -> list[str]:
        """A list result."""
        return [mood]

    registry = ToolRegistry()
    for spec in (text, nothing, model, items):
        registry.add(spec)
    assert call(registry, "text", {}) == ToolResult("c1", True, "done")
    assert call(registry, "nothing", {}).data == {"status": "ok"}
    assert call(registry, "model", {"n": 2}).data == {"n": 2}
    result = call(registry, "items", {"mood": "b"})
    assert result.content == '["b"]' and result.data is None


def test_a_sync_handler_reaches_the_avatar_through_from_thread(registry, avatar, ctx):
    @tool
    def sulk(ctx: ToolContext) -> dict[str, Any]:
        """Sulk."""
        return anyio.from_thread.run(ctx.avatar.send_action, "sad")

    registry.add(sulk)
    result = call(registry, "sulk", {}, ctx)
    assert result.ok and result.data is not None and result.data["action"] == "sad"
    assert avatar.posture == "sad"


@pytest.mark.anyio
async def test_async_dispatch_inside_a_running_loop(registry, ctx, avatar):
    results: list[ToolResult] = []

    async def one(i: int, action: str) -> None:
        call = ToolCall(str(i), "send_action", {"action": action})
        results.append(await dispatch(registry, call, context=ctx))

    async with anyio.create_task_group() as tg:
        for i, action in enumerate(("sad", "thinking", "neutral")):
            tg.start_soon(one, i, action)
    assert all(r.ok for r in results) and sorted(r.call_id for r in results) == ["0", "1", "2"]
    assert sorted(c.arguments["action"] for c in avatar.calls) == ["neutral", "sad", "thinking"]


# --- property: dispatch never raises, never runs a handler on invalid arguments ---------

json_leaf = (
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=True) | st.text(max_size=12)
)
json_values = st.recursive(
    json_leaf,
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner, max_size=3),
    max_leaves=8,
)
known_keys = st.sampled_from(["action", "title", "mood", "intensity", "level", "x"])
payloads = st.one_of(
    st.dictionaries(known_keys | st.text(max_size=6), json_values, max_size=3),
    st.fixed_dictionaries({"action": st.sampled_from(["sad", "thinking", "wave", ""])}),
    st.fixed_dictionaries({"mood": st.sampled_from(["sad", "angry", "joy"]),
                           "intensity": st.floats(allow_nan=True, allow_infinity=True)}),
    st.text(max_size=30),
    json_values.map(json.dumps),
    st.binary(max_size=10),
    st.builds(object),
    st.integers(),
)


def _recording_registry() -> tuple[ToolRegistry, list[tuple[str, dict[str, Any]]]]:
    seen: list[tuple[str, dict[str, Any]]] = []

    @tool
    async def set_mood(
        mood: Literal["sad", "angry"], intensity: Annotated[float, pydantic.Field(ge=0, le=1)] = 0.5
    ) -> str:
        """Set a mood."""
        seen.append(("set_mood", {"mood": mood, "intensity": intensity}))
        return "ok"

    @tool
    def level(level: int, x: str | None = None) -> str:
        """Sync tool."""
        seen.append(("level", {"level": level} | ({} if x is None else {"x": x})))
        return "ok"

    registry = builtin_registry()
    registry.add(set_mood)
    registry.add(level)
    return registry, seen


@pytest.fixture(scope="module")
def recording() -> tuple[ToolRegistry, list[tuple[str, dict[str, Any]]]]:
    return _recording_registry()


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    name=st.sampled_from(["send_action", "play_music", "stop_music", "set_mood", "level"])
    | st.text(max_size=10),
    arguments=payloads,
)
def test_dispatch_never_raises_and_only_runs_valid_calls(recording, name, arguments):
    registry, seen = recording
    seen.clear()
    avatar = HeadlessAvatar(registry.actions)
    result = dispatch_sync(
        registry, ToolCall("id-1", name, arguments), context=ToolContext(avatar), timeout=5
    )
    assert isinstance(result, ToolResult) and result.call_id == "id-1"
    assert isinstance(result.content, str) and result.content
    assert result.ok == (result.error is None)
    ran = seen + [(c.method, c.arguments) for c in avatar.calls]
    if not result.ok:
        assert ran == [] or result.error == "tool_error"
    for tool_name, args in ran:
        clean = {k: v for k, v in args.items() if v is not None}
        assert registry[tool_name].validator.is_valid(clean), (tool_name, args)


def test_a_raising_tool_error_is_reported_verbatim():
    @tool
    def refuse() -> str:
        """Refuses."""
        raise ToolError("the stage is closed; try again after the show")

    registry = ToolRegistry()
    registry.add(refuse)
    assert call(registry, "refuse", {}).content == "refuse failed: the stage is closed; try again after the show"


# --- near-miss enum values -------------------------------------------------------------

@pytest.mark.parametrize(
    "sent", ["raise up both hands", "Raise-Up-Both-Hands", "RAISE_UP_BOTH_HANDS", "raiseUpBothHands"]
)
def test_a_near_miss_enum_value_runs_with_the_canonical_value(registry, ctx, avatar, sent):
    result = call(registry, "send_action", {"action": sent}, ctx)
    assert result.ok, result.content
    assert avatar.calls[-1].arguments == {"action": "raise_up_both_hands"}
    assert result.normalized == {"action": "raise_up_both_hands"}
    assert result.data is not None
    assert result.data["normalized_arguments"] == {"action": "raise_up_both_hands"}
    assert json.loads(result.content)["normalized_arguments"] == {"action": "raise_up_both_hands"}


def test_an_exact_enum_value_reports_no_normalisation(registry, ctx):
    result = call(registry, "send_action", {"action": "raise_up_both_hands"}, ctx)
    assert result.ok and result.normalized is None
    assert "normalized_arguments" not in json.loads(result.content)


def test_an_ambiguous_or_unrelated_value_stays_an_error_listing_every_value():
    @tool
    def pose(p: Literal["wave_hand", "wave-hand", "bow"]) -> str:
        """Two values fold to the same key."""
        raise AssertionError("must not run")

    registry = ToolRegistry()
    registry.add(pose)
    for sent in ("Wave Hand", "raise up"):
        result = call(registry, "pose", {"p": sent})
        assert result.error == "invalid_arguments"
        assert "'wave_hand', 'wave-hand', 'bow'" in result.content


def test_near_misses_fold_inside_lists_and_a_string_result_names_the_value():
    seen: list[list[str]] = []

    @tool
    def moods(names: list[Literal["very_happy", "sad"]]) -> str:
        """A list of moods."""
        seen.append(list(names))
        return "done"

    registry = ToolRegistry()
    registry.add(moods)
    result = call(registry, "moods", {"names": ["Very Happy", "sad"]})
    assert result.ok and seen == [["very_happy", "sad"]]
    assert result.normalized == {"names[0]": "very_happy"}
    assert result.content == "done (note: names[0]: 'Very Happy' was taken as 'very_happy')"
