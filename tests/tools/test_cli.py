"""``echoagent tools ...``: thin shells over the library, exit code 2 for usage errors."""

from __future__ import annotations

import json
import subprocess
import sys

from typer.testing import CliRunner

from echoagent.cli import app
from echoagent.tools import default_registry, export_json

runner = CliRunner()


def test_tools_list_shows_tools_and_actions_with_their_plugin():
    result = runner.invoke(app, ["tools", "list"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    row = next(line for line in lines if " send_action " in line)
    assert "tool" in row and "builtin" in row
    row = next(line for line in lines if " sad " in line)
    assert "posture" in row and "builtin" in row
    row = next(line for line in lines if " thinking " in line)
    assert "gesture" in row


def test_plugin_warnings_go_to_stderr_and_the_rest_works(install_dist):
    install_dist("broken", entry_points={"broken": "no_such_module_abc:plugin"})
    result = runner.invoke(app, ["tools", "list"])
    assert result.exit_code == 0
    assert result.stderr.startswith(
        "warning: echoagent plugin 'broken' (no_such_module_abc:plugin) failed to import"
    )
    assert " send_action " in result.stdout


def test_tools_export_prints_and_writes(tmp_path):
    result = runner.invoke(app, ["tools", "export", "--format", "anthropic"])
    assert result.exit_code == 0
    assert json.loads(result.stdout)[0]["name"] == "play_music"
    out = tmp_path / "tools.json"
    result = runner.invoke(app, ["tools", "export", "--format", "elevenlabs", "--out", str(out)])
    assert result.exit_code == 0 and f"wrote {out}" in result.stderr
    assert out.read_text() == export_json("elevenlabs", default_registry())


def test_unknown_format_exits_2_with_the_choices():
    result = runner.invoke(app, ["tools", "export", "--format", "gemini"])
    assert result.exit_code == 2
    assert "unknown format 'gemini'; choose one of: openai-realtime, openai-chat" in result.stderr


def test_tools_call_prints_exactly_the_agents_result():
    result = runner.invoke(app, ["tools", "call", "send_action", '{"action": "thinking"}'])
    assert result.exit_code == 0
    assert json.loads(result.stdout) == {
        "status": "started", "action": "thinking", "kind": "gesture", "duration_s": 3.0,
        "then": "back to posture 'neutral'",
    }


def test_tools_call_error_result_exits_1_and_prints_the_message():
    result = runner.invoke(app, ["tools", "call", "send_action", '{"action": "fly"}'])
    assert result.exit_code == 1
    assert result.stdout.startswith("Invalid arguments for send_action: field 'action': 'fly'")
    result = runner.invoke(app, ["tools", "call", "stop_music", "not json"])
    assert result.exit_code == 1 and "not valid JSON" in result.stdout


def test_tools_call_unknown_tool_exits_2():
    result = runner.invoke(app, ["tools", "call", "fly", "{}"])
    assert result.exit_code == 2
    assert "unknown tool 'fly'; available: play_music, stop_music, " in result.stderr
    assert "send_action" in result.stderr


def test_console_script_in_a_subprocess_without_torch():
    code = (
        "import sys; from echoagent.cli import main; sys.argv = ['echoagent', 'tools', 'call', "
        "'stop_music']; import echoagent.tools\n"
        "try:\n    main()\nexcept SystemExit as e:\n    code = e.code\n"
        "print('torch' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.splitlines() == ['{"status": "not_playing"}', "False"]


def test_help_texts_list_exactly_the_values_the_commands_take():
    from adapters.sdk_demo import SDK_AGENTS
    from echoagent.sim.run import AGENTS
    from echoagent.tools import EXPORT_FORMATS

    wide = {"COLUMNS": "400"}
    export_help = runner.invoke(app, ["tools", "export", "--help"], env=wide).output
    assert all(name in export_help for name in EXPORT_FORMATS)
    simulate_help = " ".join(runner.invoke(app, ["simulate", "--help"], env=wide).output.split())
    assert all(agent in simulate_help for agent in AGENTS + SDK_AGENTS)
    for generator in ("local", "fake", "random", "ws://host:port"):
        assert generator in simulate_help
