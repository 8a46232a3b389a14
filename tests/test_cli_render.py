"""`echoagent render` / `simulate --avatar`: the command line refuses bad input before it
starts a browser (the rendering itself is tested in tests/sinks/test_avatar_page.py)."""

from __future__ import annotations

from typer.testing import CliRunner

from echoagent.cli import app


def test_render_refuses_a_model_that_is_not_gltf(tmp_path):
    (tmp_path / "model.vrm").write_text("not a model")
    out = CliRunner().invoke(app, ["render", str(tmp_path), "--avatar", str(tmp_path / "model.vrm")])
    assert out.exit_code == 2
    assert "is not a binary glTF/VRM file" in out.output
    out = CliRunner().invoke(app, ["simulate", "--avatar", str(tmp_path / "missing.vrm")])
    assert out.exit_code == 2 and "missing.vrm does not exist" in out.output


def test_render_refuses_a_bad_size_and_a_folder_without_a_recording(tmp_path):
    out = CliRunner().invoke(app, ["render", str(tmp_path), "--size", "big"])
    assert out.exit_code == 2 and "--size must be WIDTHxHEIGHT" in out.output
    out = CliRunner().invoke(app, ["render", str(tmp_path), "--size", "641x360"])
    assert out.exit_code == 1 and "even" in out.output
    out = CliRunner().invoke(app, ["render", str(tmp_path), "--out", str(tmp_path / "x.mp4")])
    assert out.exit_code == 1 and "no replay.html" in out.output
    assert not (tmp_path / "x.mp4").exists()
