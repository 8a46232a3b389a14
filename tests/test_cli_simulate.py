"""`echoagent simulate` end to end: a real subprocess, the real adapter and fake server."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from echoagent.constants import FPS, RENDER_FPS
from echoagent.eval.metrics import idleness
from echoagent.motion.bvh import read_bvh
from echoagent.motion.fk import forward_kinematics
from echoagent.sinks.recorder import read_timeline

EXE = [sys.executable, "-m", "echoagent.cli"]
FILES = ("motion.bvh", "audio.wav", "face.csv", "timeline.jsonl", "replay.html")


def run_cli(*args: str, env: dict[str, str] | None = None, cwd: Path | None = None,
            timeout: float = 240) -> subprocess.CompletedProcess[str]:
    full_env = {**os.environ, "COLUMNS": "120", **(env or {})}
    return subprocess.run([*EXE, *args], capture_output=True, text=True, timeout=timeout,
                          env=full_env, cwd=cwd)


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, subprocess.CompletedProcess[str]]:
    out = tmp_path_factory.mktemp("demo") / "rec"
    proc = run_cli("simulate", "--fast", "--out", str(out))
    assert proc.returncode == 0, proc.stderr[-3000:] + proc.stdout[-3000:]
    return out, proc


def test_demo_writes_every_file(demo):
    out, proc = demo
    for name in FILES:
        assert (out / name).stat().st_size > 1000, name
    assert str(out / "replay.html") in proc.stdout  # says where the files are
    for row in ("real-time factor", "steps", "tool calls", "interruptions", "latency"):
        assert row in proc.stdout, row
    assert "Traceback" not in proc.stderr


def test_bvh_rereads_at_60_fps(demo):
    out, _ = demo
    clip = read_bvh(out / "motion.bvh")
    assert clip.fps == RENDER_FPS == 60
    face_rows = (out / "face.csv").read_text().strip().splitlines()
    # 60 fps BVH of the 30 fps stream: twice the face frames (give or take the last one)
    assert abs(clip.num_frames - 2 * (len(face_rows) - 1)) <= 2
    assert np.isfinite(clip.rotations).all()


def _final_events(out: Path) -> tuple[list[dict], list[int]]:
    packets, flushes = read_timeline(out / "timeline.jsonl")
    events = [dict(e, pts=p["pts"], seq=p["seq"]) for p in packets for e in p["events"]]
    return events, flushes


def test_each_tool_call_answered_once(demo):
    out, _ = demo
    events, _ = _final_events(out)
    calls = [e for e in events if e["kind"] == "tool_call"]
    results = [e for e in events if e["kind"] == "tool_result"]
    names = [c["name"] for c in calls]
    assert names.count("send_action") >= 2 and "play_music" in names and "stop_music" in names
    assert sorted(c["call_id"] for c in calls) == sorted(r["call_id"] for r in results)
    assert len({c["call_id"] for c in calls}) == len(calls)
    assert all(r["ok"] for r in results), results
    started = [e["action"] for e in events if e["kind"] == "action_started"]
    assert "raise_up_both_hands" in started
    assert [e["kind"] for e in events if e["kind"].startswith("music_")] == [
        "music_started", "music_stopped"]


def test_barge_in_flushes_and_the_avatar_settles(demo):
    out, _ = demo
    events, flushes = _final_events(out)
    assert len(flushes) == 1
    barge = [e for e in events if e["kind"] == "user_transcript" and e.get("barge_in")]
    assert len(barge) == 1
    cut = [e for e in events if e["kind"] == "agent_transcript" and e.get("corrected")]
    assert cut and "story" not in cut[0]["text"] and len(cut[0]["text"]) < 120  # mid-sentence
    assert any(e["kind"] == "flush" for e in events)
    clip = read_bvh(out / "motion.bvh")
    pos = forward_kinematics(clip.root_pos, clip.rotations)[::2]  # back to 30 fps
    t_flush = flushes[0] * 8 / FPS
    f = int(round(t_flush * FPS))

    def speed(a: float, b: float) -> float:
        return idleness(pos[int(a * FPS):int(b * FPS)], FPS)

    # The reply to the barge-in starts 1 s later (the agent's response delay), and the
    # music fades out at once: for that second the only input is silence, so the motion
    # must calm down over it.
    before = speed(t_flush - 1.0, t_flush)
    early = speed(t_flush, t_flush + 0.5)
    late = speed(t_flush + 0.5, t_flush + 1.0)
    assert late < 0.8 * early, (before, early, late)
    tail = idleness(pos[-int(0.8 * FPS):], FPS)  # after the goodbye: quiet
    assert tail < before, (before, tail)
    assert f < len(pos)


def test_same_seed_same_recording(demo, tmp_path):
    out, _ = demo
    again = tmp_path / "again"
    proc = run_cli("simulate", "--fast", "--out", str(again), "-q")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (again / "motion.bvh").read_bytes() == (out / "motion.bvh").read_bytes()
    assert (again / "audio.wav").read_bytes() == (out / "audio.wav").read_bytes()


def test_bad_script_names_its_line(tmp_path):
    script = tmp_path / "talk.yaml"
    script.write_text('- user: "Hello"\n  after: 0.5\n- user: "Dance"\n  after: soon\n')
    proc = run_cli("simulate", "--fast", "--script", str(script), "--out", str(tmp_path / "o"))
    assert proc.returncode == 2
    assert f"{script}:3" in proc.stderr and "'after'" in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout


@pytest.mark.parametrize(("agent", "variable"), [("elevenlabs", "ELEVENLABS_AGENT_ID"),
                                                  ("openai", "OPENAI_API_KEY")])
def test_missing_key_is_a_clear_error(tmp_path, agent, variable):
    env = {k: "" for k in ("ELEVENLABS_AGENT_ID", "ELEVENLABS_API_KEY", "OPENAI_API_KEY")}
    proc = run_cli("simulate", "--agent", agent, "--out", str(tmp_path / "o"), env=env,
                   timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert variable in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout
    assert not (tmp_path / "o").exists()


def test_timeline_has_every_packet_header(demo):
    out, _ = demo
    rows = [json.loads(r) for r in (out / "timeline.jsonl").read_text().splitlines()]
    kinds = {r["type"] for r in rows}
    assert kinds == {"packet", "flush"}
    packets, _ = read_timeline(out / "timeline.jsonl")
    assert [p["seq"] for p in packets] == list(range(len(packets)))


def test_unreachable_llm_fails_cleanly(tmp_path):
    proc = run_cli("simulate", "--fast", "--generator", "fake", "--llm", "http://127.0.0.1:9/v1",
                   "--out", str(tmp_path / "o"), "-q", timeout=60)
    assert proc.returncode == 1
    assert "http://127.0.0.1:9/v1/chat/completions unreachable" in proc.stderr
    assert "Traceback" not in proc.stderr + proc.stdout


@pytest.mark.parametrize("agent", ["elevenlabs-sdk", "openai-agents"])
def test_demo_through_an_official_sdk(agent: str, tmp_path: Path) -> None:
    from echoagent.audio.wav import read_wav

    out = tmp_path / agent
    proc = run_cli("simulate", "--agent", agent, "--generator", "fake", "--out", str(out))
    assert proc.returncode == 0, proc.stderr[-3000:] + proc.stdout[-3000:]
    for name in FILES:
        assert (out / name).stat().st_size > 1000, name
    assert "tool calls" in proc.stdout and "1 (1 ok): send_action" in proc.stdout
    assert "interruptions │ 1" in proc.stdout or "interruptions | 1" in proc.stdout
    audio, rate = read_wav(out / "audio.wav")
    clip = read_bvh(out / "motion.bvh")
    assert abs(audio.size / rate - clip.num_frames / clip.fps) < 1 / 30
    packets, flushes = read_timeline(out / "timeline.jsonl")
    cut = [(p["seq"], e["from_seq"]) for p in packets for e in p["events"]
           if e["kind"] == "interruption"]
    assert len(cut) == 1 and cut[0][0] == cut[0][1], cut  # it rides on the first new packet
    # The recording was flushed where the barge-in took packets back; a barge-in in the
    # last milliseconds of a packet lets the next one play as made and takes nothing back
    # (the client's regeneration margin), and then there is nothing to flush.
    assert flushes in ([cut[0][1]], [])


def test_weights_option_uses_the_given_weights_or_fails_clearly(tmp_path):
    """``--weights DIR``: the user's own weights, never a silent fallback to the fake."""
    missing = run_cli("simulate", "--fast", "--weights", str(tmp_path / "nope"),
                      "--out", str(tmp_path / "o1"), timeout=120)
    assert missing.returncode != 0
    assert "nope" in missing.stderr + missing.stdout
    assert "Traceback" not in missing.stderr + missing.stdout
    wrong = run_cli("simulate", "--fast", "--generator", "fake", "--weights", str(tmp_path),
                    "--out", str(tmp_path / "o2"), timeout=120)
    assert wrong.returncode == 2 and "--weights goes with --generator local" in wrong.stderr
