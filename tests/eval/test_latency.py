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


def test_limits_count_each_stage_and_add_up() -> None:
    """FLOPs, kernels and matmul bytes are counted per stage of one real step: the torch
    stages have work, the numpy ones none, and the stages add up to the whole step."""
    import torch
    from torch.utils.flop_counter import FlopCounterMode

    from echoagent.eval.latency import count_step, make_engine, measure_limits
    from echoagent.generator.base import GeneratorConfig

    engine, _ = make_engine("tiny", None, "cpu", "random")
    audio = bench_audio(4).reshape(4, -1)
    state = engine.new_session(GeneratorConfig(seed=0))
    engine.step(state, audio[0])
    counts = count_step(engine, state, audio[1])
    for stage in ("audio_encoder", "model", "decoder"):
        flops, kernels, nbytes, mm_ms, ms, _ = counts[stage]
        assert flops > 0 and kernels > 0 and nbytes > 0 and 0 < mm_ms <= ms, stage
    assert counts["ik"][:4] == (0.0, 0, 0, 0.0) and counts["face"][:4] == (0.0, 0, 0, 0.0)
    assert engine.stage_hook is None  # the counter leaves the engine as it was
    # The per-stage FLOPs add up to what one counter over the whole step sees.
    engine.rollback(state, 1)
    with FlopCounterMode(display=False) as whole:
        engine.step(state, audio[1])
    assert sum(c[0] for c in counts.values()) == whole.get_total_flops()
    # The LM's matmuls are at least its linear layers' 2 * in * out per position fed.
    lm = engine.lm
    block_macs = sum(p.numel() for n, p in lm.blocks.named_parameters() if p.ndim == 2)
    positions = 2 * lm.pattern.positions_per_latent  # two latents per step
    assert counts["model"][0] >= 2 * block_macs * (positions - 1)

    report = measure_limits(engine, steps=2, warmup=1)
    assert report.blas_gflops > 0 and report.copy_gbps > 0
    assert [s.stage for s in report.stages] == [k for k, _ in STAGE_ROWS]
    assert {s.stage: s.bound for s in report.stages}["ik"] == "numpy"
    assert "of BLAS" in report.markdown() and torch.get_num_threads() == report.threads


def test_classify_names_the_binding_limit() -> None:
    from echoagent.eval.latency import classify

    assert classify(60.0, 0.9, 10, blas_gflops=100.0) == "compute"
    assert classify(5.0, 0.7, 10, blas_gflops=100.0, bytes_per_matmul=1e6) == "weights"
    assert classify(5.0, 0.7, 10, blas_gflops=100.0, bytes_per_matmul=4e4) == "small matmuls"
    assert classify(5.0, 0.2, 10, blas_gflops=100.0) == "overhead"
    assert classify(0.0, 0.0, 0, blas_gflops=100.0) == "numpy"


def test_bench_report_carries_the_limits_table() -> None:
    report = run_bench("tiny", weights="random", steps=2, warmup=1, sessions=(1,),
                       threads=None, limits=True)
    assert report.limits is not None
    assert "One session, per stage against this machine's limits" in report.markdown()
    assert json.loads(json.dumps(report.to_dict()))["limits"]["stages"][0]["stage"] == (
        "audio_encoder")


def test_bench_cli_reference_path_without_limits() -> None:
    """`--reference` benchmarks the old path; `--no-limits` leaves the limits table out."""
    from echoagent.eval.latency import make_engine

    assert make_engine("tiny", None, "cpu", "random", reference=True)[0].reference
    assert not make_engine("tiny", None, "cpu", "random")[0].reference
    out = subprocess.run([sys.executable, "-m", "echoagent.cli", "bench", "--weights", "random",
                          "--steps", "2", "--warmup", "1", "--sessions", "1", "--reference",
                          "--no-limits"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert "| total |" in out.stdout and "of BLAS" not in out.stdout
