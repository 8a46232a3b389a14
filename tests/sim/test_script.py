from __future__ import annotations

import pytest

from echoagent.errors import ConfigurationError
from echoagent.sim.script import DEMO_SCRIPT, load_script, parse_script


def test_yaml_script_with_barge_in(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text('- user: "Hello"\n- user: Play music\n  at: 5\n- user: stop\n  barge_in: 1.5\n')
    lines = load_script(p)
    assert [ln.user for ln in lines] == ["Hello", "Play music", "stop"]
    assert lines[1].at == 5.0 and lines[2].barge_in == 1.5
    assert [ln.line for ln in lines] == [1, 2, 4]


def test_json_script(tmp_path):
    p = tmp_path / "s.json"
    p.write_text('[{"user": "hi"}, "just text"]')
    assert [ln.user for ln in load_script(p)] == ["hi", "just text"]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("- user: hi\n- user: ok\n  at: -2\n", "s.yaml:2: 'at' must be a non-negative"),
        ("- user: hi\n\n- say: oops\n", "s.yaml:3: unknown key(s) ['say']"),
        ("- user: hi\n- user: ''\n", "s.yaml:2: 'user' must be a non-empty string"),
        ("- user: [unclosed\n", "not valid YAML"),
        ("{}\n", "non-empty list"),
        ("- user: a\n  at: 1\n  barge_in: 2\n", "only one of"),
    ],
)
def test_bad_scripts_name_the_line(tmp_path, text, message):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    with pytest.raises(ConfigurationError) as err:
        load_script(p)
    assert message in str(err.value)


def test_bad_json_names_the_line(tmp_path):
    p = tmp_path / "s.json"
    p.write_text('[\n {"user": "a"},\n {"user": }\n]')
    with pytest.raises(ConfigurationError, match=r"s.json:3: not valid JSON"):
        load_script(p)


def test_demo_script_has_the_promised_beats():
    users = " ".join(ln.user.lower() for ln in DEMO_SCRIPT)
    assert "raise both hands" in users and "music" in users and "stop" in users and "goodbye" in users
    assert any(ln.barge_in is not None for ln in DEMO_SCRIPT)
    assert parse_script("- hi\n")[0].user == "hi"
