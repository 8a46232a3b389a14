"""The shipped JSON Schema documents: valid draft 2020-12, and one source of truth with
the specs the registry builds."""

from __future__ import annotations

import json

import pytest
from jsonschema import Draft202012Validator
from jsonschema.exceptions import SchemaError

import tools_schema
from echoagent.tools import Action, builtin_actions, builtin_registry, send_action_spec
from echoagent.tools.builtin import send_action_document, spec_document, write_send_action_json


def test_the_three_builtin_tools_ship_a_document():
    assert tools_schema.names() == ("play_music", "send_action", "stop_music")


@pytest.mark.parametrize("name", tools_schema.names())
def test_every_document_passes_the_metaschema(name: str):
    doc = tools_schema.load(name)
    assert doc["$schema"] == tools_schema.DIALECT
    Draft202012Validator.check_schema(doc)
    assert doc["title"] == name
    assert doc["$id"] == f"{tools_schema.ID_PREFIX}{name}"
    assert doc["type"] == "object"
    assert len(doc["description"]) > 80  # written for an LLM: when to call, what happens


def test_metaschema_check_catches_a_broken_schema():
    with pytest.raises(SchemaError):
        Draft202012Validator.check_schema({"type": "object", "properties": {"x": {"type": 3}}})


def test_every_registered_spec_passes_the_metaschema():
    for spec in builtin_registry():
        Draft202012Validator.check_schema(dict(spec.parameters))


@pytest.mark.parametrize("name", tools_schema.names())
def test_registered_builtin_specs_equal_their_json_files(name: str):
    """One source of truth: the JSON files are what the registry offers, byte for byte
    after parsing (send_action.json is generated from BUILTIN_ACTIONS)."""
    spec = builtin_registry()[name]
    assert spec_document(spec) == tools_schema.load(name)


def test_send_action_json_is_generated_from_the_builtin_action_library(tmp_path):
    doc = tools_schema.load("send_action")
    library = builtin_actions()
    assert doc == send_action_document(library), (
        "tools_schema/send_action.json is stale: run "
        "`python -c 'from echoagent.tools.builtin import write_send_action_json as w; w()'`"
    )
    assert doc["properties"]["action"]["enum"] == list(library.names())
    # The writer produces exactly the committed text.
    out = write_send_action_json(tmp_path / "send_action.json")
    assert out.read_text() == tools_schema.path("send_action").read_text()


def test_send_action_enum_matches_the_papers_actions():
    enum = tools_schema.load("send_action")["properties"]["action"]["enum"]
    assert enum == [
        "raise_up_left_hand", "raise_up_right_hand", "raise_up_both_hands", "look_around",
        "thinking", "disagree", "give_up", "point_to_left", "point_to_right",
        "angry", "sad", "neutral",
    ]


def test_send_action_description_lists_each_action_with_its_kind():
    description = tools_schema.load("send_action")["description"]
    for action in builtin_actions():
        assert f"- {action.name} ({action.kind}): {action.description}" in description
    assert "(posture)" in description and "(gesture)" in description


def test_send_action_spec_follows_the_library_it_is_given():
    library = builtin_actions()
    library.add(Action("bow", "a polite bow", "gesture", "/tmp/bow.bvh"))
    spec = send_action_spec(library)
    assert spec.parameters["properties"]["action"]["enum"][-1] == "bow"
    assert "- bow (gesture): a polite bow" in spec.description


def test_load_returns_a_fresh_copy_and_names_unknown_tools():
    doc = tools_schema.load("play_music")
    doc["title"] = "changed"
    assert tools_schema.load("play_music")["title"] == "play_music"
    with pytest.raises(KeyError, match="shipped: play_music, send_action, stop_music"):
        tools_schema.load("dance")
    assert tools_schema.load_all().keys() == set(tools_schema.names())


def test_documents_are_pretty_json_files():
    for name in tools_schema.names():
        text = tools_schema.path(name).read_text()
        assert text.endswith("\n")
        assert json.loads(text) == tools_schema.load(name)
