"""Plugins through the real ``importlib.metadata`` entry-point path: the built-ins, the
example plugin, and broken plugins that must not take anything else down."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from echoagent.events import ToolCall
from echoagent.tools import (
    ENTRY_POINT_GROUP,
    HeadlessAvatar,
    PluginWarning,
    Registrar,
    ToolContext,
    build_registry,
    builtin_registry,
    default_registry,
    discover,
    dispatch_sync,
    tool,
)

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "echoagent-example-plugin"
BUILTIN_TOOLS = ("play_music", "stop_music", "send_action")


def test_the_builtin_plugin_is_an_installed_entry_point():
    sources = discover()
    assert sources[0].name == "builtin"
    assert sources[0].origin == "echoagent.tools.builtin:plugin"
    registry = default_registry()
    assert set(BUILTIN_TOOLS) <= set(registry.names())
    assert all(registry[n].plugin == "builtin" for n in BUILTIN_TOOLS)
    assert registry.warnings == []


def test_registries_are_fresh_objects():
    a, b = builtin_registry(), builtin_registry()
    assert a is not b and a.actions is not b.actions
    assert a["send_action"] is not b["send_action"]


def test_example_plugin_loads_through_its_entry_point(install_dist, example_plugin_path):
    install_dist("echoagent-example-plugin", entry_points={"example": "echoagent_example_plugin:plugin"})
    registry = default_registry()
    assert registry.warnings == []
    assert registry["set_mood"].plugin == "example"
    wave = registry.actions["wave"]
    assert (wave.kind, wave.plugin) == ("gesture", "example")
    assert wave.exemplar == str(example_plugin_path / "echoagent_example_plugin" / "wave.bvh")
    send_action = registry["send_action"]
    assert send_action.parameters["properties"]["action"]["enum"][-1] == "wave"
    assert "- wave (gesture): wave hello" in send_action.description
    # And the call path works end to end.
    ctx = ToolContext(HeadlessAvatar(registry.actions))
    assert dispatch_sync(registry, ToolCall("1", "send_action", {"action": "wave"}), context=ctx).ok
    result = dispatch_sync(registry, ToolCall("2", "set_mood", '{"mood": "sad"}'), context=ctx)
    assert result.data == {
        "status": "started", "action": "sad", "kind": "posture", "persists": True,
        "mood": "sad", "intensity": 0.5,
    }


def test_example_plugin_loads_even_without_its_clip_file(install_dist, tmp_path, monkeypatch):
    """The exemplar is resolved when the action first plays, not at registration."""
    src = tmp_path / "src"
    shutil.copytree(
        EXAMPLE / "src" / "echoagent_example_plugin",
        src / "echoagent_example_plugin",
        ignore=shutil.ignore_patterns("*.bvh", "__pycache__"),
    )
    monkeypatch.syspath_prepend(str(src))
    sys.modules.pop("echoagent_example_plugin", None)
    install_dist("echoagent-example-plugin", entry_points={"example": "echoagent_example_plugin:plugin"})
    try:
        registry = default_registry()
    finally:
        sys.modules.pop("echoagent_example_plugin", None)
    exemplar = Path(registry.actions["wave"].exemplar)
    assert not exemplar.exists() and exemplar.parent == src / "echoagent_example_plugin"
    assert registry.warnings == []


@pytest.mark.slow
def test_example_plugin_builds_and_installs_with_pip(tmp_path, monkeypatch):
    pytest.importorskip("setuptools")  # --no-build-isolation builds with the venv's own
    pytest.importorskip("pip")
    project = tmp_path / "project"
    shutil.copytree(EXAMPLE, project, ignore=shutil.ignore_patterns("build", "*.egg-info"))
    target = tmp_path / "site"
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index",
         "--no-build-isolation", "--target", str(target), str(project)],
        check=True, capture_output=True,
    )
    monkeypatch.syspath_prepend(str(target))
    sys.modules.pop("echoagent_example_plugin", None)
    try:
        registry = default_registry()
    finally:
        sys.modules.pop("echoagent_example_plugin", None)
    assert "set_mood" in registry and "wave" in registry.actions
    assert registry.actions["wave"].exemplar.startswith(str(target))


BROKEN = {
    "broken_import.py": "import not_a_real_module_xyz\n",
    "broken_raises.py": """
        def plugin(registrar):
            registrar.add_action("spin", "spin around", kind="gesture", exemplar="s.bvh")
            raise RuntimeError("config file missing")
    """,
    "broken_schema.py": """
        from echoagent.tools import ToolSpec

        def plugin(registrar):
            registrar.add_tool(ToolSpec(
                name="bad", description="bad", handler=lambda: None,
                parameters={"type": "object", "properties": {"x": {"type": "integer", "minimum": "low"}}},
            ))
    """,
    "broken_dupes.py": """
        from echoagent.tools import tool

        @tool
        def play_music(title: str) -> str:
            '''Shadows the built-in.'''
            return title

        @tool
        def jump(height: float = 1.0) -> str:
            '''Jump.'''
            return "jumped"

        def untyped(x):
            '''No hints.'''

        def plugin(registrar):
            registrar.add_tool(play_music)
            registrar.add_tool(untyped)
            registrar.add_tool(jump)
            registrar.add_action("sad", "also sad", kind="posture", exemplar="s.bvh")
            registrar.add_action("Bad Name", "x", kind="gesture", exemplar="s.bvh")
            registrar.add_action("hop", "a little hop", kind="gesture", exemplar="h.bvh")
    """,
    "not_callable.py": "plugin = 42\n",
}


def test_broken_plugins_each_yield_one_warning_and_everything_else_loads(
    install_dist, example_plugin_path
):
    install_dist(
        "broken-plugins",
        entry_points={
            "a_import": "broken_import:plugin",
            "b_raises": "broken_raises:plugin",
            "c_schema": "broken_schema:plugin",
            "d_dupes": "broken_dupes:plugin",
            "e_not_callable": "not_callable:plugin",
            "z_example": "echoagent_example_plugin:plugin",
        },
        modules=BROKEN,
    )
    with pytest.warns(PluginWarning) as caught:
        registry = default_registry()
    messages = [str(w.message) for w in caught]
    assert messages == registry.warnings
    assert len(messages) == 5
    by_plugin = {m.split("'")[1]: m for m in messages}
    assert set(by_plugin) == {"a_import", "b_raises", "c_schema", "d_dupes", "e_not_callable"}
    assert by_plugin["a_import"] == (
        "echoagent plugin 'a_import' (broken_import:plugin) failed to import: "
        "ModuleNotFoundError: No module named 'not_a_real_module_xyz'; "
        "none of its tools or actions loaded"
    )
    assert "raised RuntimeError: config file missing" in by_plugin["b_raises"]
    assert "spin" not in registry.actions  # a plugin that raises is dropped entirely
    assert "invalid JSON Schema at properties/x/minimum" in by_plugin["c_schema"]
    dupes = by_plugin["d_dupes"]
    assert dupes.startswith("echoagent plugin 'd_dupes' (broken_dupes:plugin) loaded in part; refused:")
    assert "a tool named 'play_music' is already registered by plugin 'builtin'" in dupes
    assert "parameter 'x' needs a type hint" in dupes
    assert "an action named 'sad' is already registered by plugin 'builtin'" in dupes
    assert "action name 'Bad Name' must be snake_case" in dupes
    assert "is not callable" in by_plugin["e_not_callable"]
    # Everything valid still loaded: built-ins untouched, the broken plugin's good items,
    # and the plugin listed after the broken ones.
    assert registry["play_music"].plugin == "builtin"
    assert registry.actions["sad"].plugin == "builtin"
    assert registry["jump"].plugin == "d_dupes" and registry.actions["hop"].plugin == "d_dupes"
    assert "set_mood" in registry and "wave" in registry.actions
    enum = registry["send_action"].parameters["properties"]["action"]["enum"]
    assert enum[-2:] == ["hop", "wave"]


def test_plugin_objects_with_a_register_method_and_replacement():
    class Plugin:
        def register(self, registrar: Registrar) -> None:
            registrar.add_action(
                "wave", "a big wave", kind="gesture", exemplar="/clips/wave.npz", duration_s=1.5
            )
            registrar.add_action(
                "neutral", "calm", kind="posture", exemplar="/clips/calm.npz", replace=True
            )

    registry = build_registry([("mine", Plugin())])
    assert registry.actions["wave"].duration_s == 1.5
    assert registry.actions["neutral"].exemplar == "/clips/calm.npz"
    assert registry.actions["neutral"].plugin == "mine"
    assert registry.warnings == []


def test_tool_factories_see_every_plugins_actions_and_failures_are_contained():
    def counting(registrar: Registrar) -> None:
        registrar.add_action("bow", "a bow", kind="gesture", exemplar="b.bvh")

        @tool(name="count_actions", description="How many actions exist.")
        def count() -> int:
            return 0

        registrar.add_tool_factory(lambda library: count)

    def failing(registrar: Registrar) -> None:
        def boom(library: object) -> None:
            raise ValueError("no")

        registrar.add_tool_factory(boom)  # type: ignore[arg-type]

    with pytest.warns(PluginWarning, match="'failing'.*a deferred tool failed: ValueError: no"):
        registry = build_registry([("counting", counting), ("failing", failing)])
    assert registry["count_actions"].plugin == "counting"
    assert "bow" in registry["send_action"].parameters["properties"]["action"]["enum"]


def test_a_plugin_cannot_take_the_builtin_name_or_a_taken_name(install_dist, example_plugin_path):
    install_dist("impostor", entry_points={"builtin": "echoagent_example_plugin:plugin"})
    install_dist("twin-a", entry_points={"twin": "echoagent_example_plugin:plugin"})
    install_dist("twin-b", entry_points={"twin": "broken_import:plugin"})
    with pytest.warns(PluginWarning) as caught:
        registry = default_registry()
    messages = sorted(str(w.message) for w in caught)
    assert messages == [
        "echoagent plugin 'builtin' (echoagent_example_plugin:plugin) ignored: the name is "
        "already used by echoagent.tools.builtin:plugin",
        "echoagent plugin 'twin' (broken_import:plugin) ignored: the name is "
        "already used by echoagent_example_plugin:plugin",
    ]
    assert registry["play_music"].plugin == "builtin"
    assert registry["set_mood"].plugin == "twin"  # never imported the broken twin


def test_entry_point_group_name():
    assert ENTRY_POINT_GROUP == "echoagent.plugins"
