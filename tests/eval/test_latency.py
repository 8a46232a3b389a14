"""`echoagent bench`: the Table 6 report (structure only; no timed assertions)."""

from __future__ import annotations

import json
import subprocess
import sys

from echoagent.eval.latency import STAGE_ROWS, bench_audio, run_bench


def test_bench_report_has_every_stage_and_session_count() -> None:
    report = run_bench("tiny", weights="random", steps=3, warmup=1, sessions=(1, 2), threads=None)
    assert [r.sessions for r in report.runs] == [1, 2]
    for run in report.runs:
        assert run.steps == 3 and set(run.stages) == {k for k, _ in STAGE_ROWS}
        mean_total = run.stages["total"][0]
        parts = sum(run.stages[k][0] for k, _ in STAGE_ROWS if k != "total")
        assert parts <= mean_total * 1.01 + 0.5  # stages add up to (about) the total
        assert run.tick_p99 >= run.tick_mean * 0.99 - 1e-6
    md = report.markdown()
    for _, label in STAGE_ROWS:
        assert f"| {label} |" in md
    assert report.weights == "random init" and report.memory_per_session_bytes > 0
    d = report.to_dict()
    assert json.loads(json.dumps(d))["runs"][1]["sessions"] == 2


def test_bench_audio_is_deterministic_speech_like() -> None:
    a, b = bench_audio(4), bench_audio(4)
    assert a.shape == (4 * 6400,) and (a == b).all()
    assert 0.01 < float(abs(a).mean()) < 0.5


def test_bench_cli_rejects_bad_arguments() -> None:
    out = subprocess.run([sys.executable, "-m", "echoagent.cli", "bench", "--sessions", "x"],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "--sessions" in out.stderr
    out = subprocess.run([sys.executable, "-m", "echoagent.cli", "bench", "--preset", "huge"],
                         capture_output=True, text=True)
    assert out.returncode == 2
