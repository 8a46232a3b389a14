from __future__ import annotations

import pytest

from echoagent.tools import (
    BUILTIN_ACTIONS,
    Action,
    ActionLibrary,
    ToolDefinitionError,
    builtin_actions,
)


def test_builtin_actions_are_the_papers_gestures_and_postures():
    library = builtin_actions()
    assert [a.name for a in library.postures()] == ["angry", "sad", "neutral"]
    assert len(library.gestures()) == 9
    for action in BUILTIN_ACTIONS:
        assert action.exemplar == f"builtin:{action.name}"
        assert action.is_builtin_exemplar
        assert action.plugin == "builtin"
        assert action.duration_s > 0


def test_left_and_right_are_the_characters_own_sides():
    library = builtin_actions()
    assert "avatar's own left" in library["point_to_left"].description
    assert "avatar's own right" in library["point_to_right"].description


def test_duplicates_are_refused_unless_replace():
    library = builtin_actions()
    clone = Action("sad", "very sad", "posture", "/clips/sad.npz", plugin="mine")
    with pytest.raises(ToolDefinitionError, match="'sad' is already registered by plugin 'builtin'"):
        library.add(clone)
    library.add(clone, replace=True)
    assert library["sad"].exemplar == "/clips/sad.npz"
    assert library.names().index("sad") == 10  # replacing keeps the enum order


def test_view_is_read_only_and_live():
    library = ActionLibrary()
    view = library.view()
    with pytest.raises(TypeError):
        view["x"] = Action("x", "x", "gesture", "builtin:x")  # type: ignore[index]
    library.add(Action("nod", "nod yes", "gesture", "/n.bvh"))
    assert "nod" in view and len(library) == 1


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"name": "Wave"}, "snake_case"),
        ({"name": "wave hello"}, "snake_case"),
        ({"kind": "dance"}, "kind must be 'gesture' or 'posture'"),
        ({"description": ""}, "one non-empty line"),
        ({"description": "two\nlines"}, "one non-empty line"),
        ({"exemplar": ""}, "exemplar reference is empty"),
        ({"duration_s": 0.0}, "duration_s must be > 0"),
    ],
)
def test_malformed_actions_are_refused(kwargs, message):
    fields = {"name": "wave", "description": "wave", "kind": "gesture", "exemplar": "w.bvh"}
    with pytest.raises(ToolDefinitionError, match=message):
        Action(**{**fields, **kwargs})


def test_unknown_action_lookup_names_the_known_ones():
    with pytest.raises(KeyError, match="known: raise_up_left_hand"):
        builtin_actions()["dance"]
    assert builtin_actions().get("dance") is None
