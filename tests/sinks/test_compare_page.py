"""`echoagent eval compare`: the side-by-side preference page, in headless Chromium."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from echoagent.audio.wav import read_wav, write_wav
from echoagent.cli import app
from echoagent.errors import ConfigurationError
from echoagent.eval.compare import read_preference, render_compare_html, write_compare_html


@pytest.fixture(scope="module")
def recordings(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    root = tmp_path_factory.mktemp("cmp")
    runner = CliRunner()
    for name in ("a", "b"):
        res = runner.invoke(app, ["simulate", "--generator", "fake", "--seed", "3", "-q",
                                  "--out", str(root / name)])
        assert res.exit_code == 0, res.output
    return root / "a", root / "b"


@pytest.mark.parametrize(("left", "button", "score"), [("b", "2", 2), ("a", "2", -2),
                                                        ("a", "-1", 1), ("b", "0", 0)])
def test_the_rating_is_stored_as_the_preference_for_a(tmp_path, browser, recordings,
                                                      left, button, score) -> None:
    """The button the rater presses is about left/right; the file says A over B."""
    a, b = recordings
    page = write_compare_html(tmp_path / "compare.html", a, b, left=left)
    browser.goto(page.as_uri())
    browser.wait_ready("window.echoagentCompare")
    assert browser.errors() == []
    browser.evaluate("document.getElementById('play').click()")
    browser.pump(0.6)
    assert browser.evaluate("window.echoagentCompare.frame") > 3  # both play on one clock
    browser.evaluate(f"document.querySelector('#rate button[data-side=\"{button}\"]').click()")
    browser.evaluate("document.getElementById('rater').value = 'kim'")
    browser.evaluate("document.getElementById('save').click()")
    result = browser.evaluate("window.echoagentCompare.result")
    # pressed for the right one (+) or the left one (-); A is on `left`
    to_right = int(button)
    assert result["score"] == (to_right if left == "b" else -to_right) == score
    assert result["shown_left"] == left and result["rater"] == "kim"
    saved = tmp_path / "pref.json"
    saved.write_text(json.dumps(result))
    pref = read_preference(saved)
    assert pref.score == score and pref.preferred == ("a" if score > 0 else "b" if score < 0 else None)
    assert pref.a["name"] == "a" and pref.b["name"] == "b"


def test_recordings_of_different_audio_are_refused(tmp_path, recordings) -> None:
    a, b = recordings
    other = tmp_path / "other"
    shutil.copytree(b, other)
    audio, sr = read_wav(other / "audio.wav")
    write_wav(other / "audio.wav", np.roll(audio, sr), sr)  # the same speech, a second late
    with pytest.raises(ConfigurationError, match="not made from the same audio"):
        render_compare_html(a, other)
    res = CliRunner().invoke(app, ["eval", "compare", str(a), str(other), "-o", str(tmp_path / "x.html")])
    assert res.exit_code == 2 and "same audio" in res.output
    assert not (tmp_path / "x.html").exists()


@pytest.mark.parametrize(("patch", "why"), [({"score": 3}, "score"), ({"score": True}, "score"),
                                            ({"format": "x"}, "not an"), ({"shown_left": "c"}, "shown_left"),
                                            ({"a": {"name": "a"}}, "motion_sha256")])
def test_bad_preference_files_say_what_is_wrong(tmp_path, patch, why) -> None:
    good = {"format": "echoagent.preference/1", "a": {"name": "a", "motion_sha256": "1"},
            "b": {"name": "b", "motion_sha256": "2"}, "audio_sha256": "3", "score": 1,
            "shown_left": "a", "rater": None, "created": ""}
    path = tmp_path / "p.json"
    path.write_text(json.dumps(good))
    assert read_preference(path).preferred == "a"
    path.write_text(json.dumps({**good, **patch}))
    with pytest.raises(ConfigurationError, match=why):
        read_preference(path)


def test_eval_without_a_command_or_motion_says_what_it_needs() -> None:
    res = CliRunner().invoke(app, ["eval"])
    assert res.exit_code == 2 and "--motion" in res.output
