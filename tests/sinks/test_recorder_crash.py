"""Crash-safe recordings: the journal as it is written, and real signals sent to a real
``echoagent simulate --realtime`` process (SIGINT and SIGTERM finish the files; after
SIGKILL ``echoagent recover`` rebuilds them)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import anyio
import numpy as np
import pytest

from echoagent.audio.wav import read_wav
from echoagent.constants import FRAMES_PER_STEP, SAMPLE_RATE, SAMPLES_PER_STEP, step_pts
from echoagent.motion.bvh import read_bvh
from echoagent.packets import AgentSaid, Packet
from echoagent.sinks.journal import JOURNAL_NAME, iter_played, read_journal
from echoagent.sinks.recorder import Recorder, recover_recording
from echoagent.testing import FakeGenerator

EXE = [sys.executable, "-m", "echoagent.cli"]
MEDIA = ("motion.bvh", "audio.wav", "face.csv", "replay.html")


async def _packets(n: int, start: int = 0) -> list[Packet]:
    session = await FakeGenerator().open()
    rng = np.random.default_rng(start)
    out = []
    for seq in range(start, start + n):
        audio = rng.uniform(-0.5, 0.5, SAMPLES_PER_STEP).astype(np.float32)
        chunk = await session.step(audio)
        out.append(Packet(seq, step_pts(seq), audio, chunk,
                          (AgentSaid(f"step {seq}"),)))
    return out


def _timeline_packets(path: Path) -> list[int]:
    if not path.exists():
        return []
    seqs = []
    for row in path.read_text(encoding="utf-8").splitlines():
        try:
            record = json.loads(row)
        except ValueError:  # a row cut short by SIGKILL
            continue
        if record.get("type") == "packet":
            seqs.append(int(record["seq"]))
    return seqs


def _check_media(out: Path, n: int) -> None:
    """The media hold exactly ``n`` packets: audio and motion equally long, and each
    stream file frame-exact against the journal's packets (audio samples, face rows; the
    BVH is resampled to 60 fps, so only its length is checked)."""
    audio, sr = read_wav(out / "audio.wav")
    clip = read_bvh(out / "motion.bvh")
    face_rows = (out / "face.csv").read_text().strip().splitlines()[1:]
    assert audio.size == n * SAMPLES_PER_STEP
    assert len(face_rows) == n * FRAMES_PER_STEP
    packets = list(iter_played(out / JOURNAL_NAME))[:n]
    expected_audio = np.concatenate([p.audio for p in packets])
    assert np.abs(audio - expected_audio).max() < 1.0 / 32767 + 1e-6
    expected_face = np.concatenate([p.face for p in packets])
    got_face = np.array([[float(v) for v in row.split(",")[1:]] for row in face_rows])
    assert np.abs(got_face - expected_face).max() <= 5e-5 + 1e-7  # 4 decimals in the CSV
    assert clip.num_frames == 2 * n * FRAMES_PER_STEP  # 60 fps from 30 fps
    assert audio.size / sr == pytest.approx(clip.num_frames / clip.fps, abs=1e-9)
    assert not list(out.glob(".*.tmp")), "a temporary file was left behind"


# --- the journal, in-process ------------------------------------------------------------


def test_played_packets_reads_back_what_was_played_with_typed_events(tmp_path):
    async def go():
        rec = Recorder(tmp_path)
        first, again = await _packets(5), await _packets(2, start=3)
        for p in first:
            await rec.on_packet(p)
        await rec.on_flush(3)
        for p in again:
            await rec.on_packet(p)
        played = rec.played_packets()
        await rec.close()
        return played, first[:3] + again

    played, expected = anyio.run(go)
    assert [p.seq for p in played] == [0, 1, 2, 3, 4]
    assert [p.events for p in played] == [p.events for p in expected]  # typed AgentSaid back
    for got, want in zip(played, expected, strict=True):
        assert np.array_equal(got.audio, want.audio)
        assert np.array_equal(got.motion.rotations, want.motion.rotations)


def test_every_packet_reaches_the_os_as_it_arrives_and_close_writes_atomically(tmp_path):
    async def go():
        rec = Recorder(tmp_path)
        packets = await _packets(6)
        for k, p in enumerate(packets):
            await rec.on_packet(p)
            # another reader sees it at once: a killed process would lose nothing
            assert [q.seq for q in iter_played(tmp_path / JOURNAL_NAME)] == list(range(k + 1))
        await rec.on_flush(4)
        again = await _packets(3, start=4)
        for p in again:
            await rec.on_packet(p)
        assert not (tmp_path / "motion.bvh").exists()  # the media come at close
        await rec.close()
        return packets[:4] + again

    played = anyio.run(go)
    _check_media(tmp_path, 7)
    audio, _ = read_wav(tmp_path / "audio.wav")
    expected = np.concatenate([p.audio for p in played])
    assert np.abs(audio - expected).max() < 1.0 / 32767 + 1e-6  # the regenerated ones


def test_a_torn_record_is_dropped_and_every_finished_one_recovered(tmp_path):
    async def go():
        rec = Recorder(tmp_path)
        for p in await _packets(5):
            await rec.on_packet(p)
        rec.sync()  # then the process "dies": no close

    anyio.run(go)
    journal = tmp_path / JOURNAL_NAME
    data = journal.read_bytes()
    journal.write_bytes(data[: len(data) - 1000])  # the last record cut mid-write
    found = recover_recording(tmp_path)
    assert (found.packets, found.records) == (4, 4)
    assert found.seconds == pytest.approx(4 * SAMPLES_PER_STEP / SAMPLE_RATE)
    assert found.torn_bytes > 0
    _check_media(tmp_path, 4)
    journal.write_bytes(data[:-1] + bytes([data[-1] ^ 0xFF]))  # a flipped bit: CRC catches it
    assert read_journal(journal)[0][-1].seq == 3  # type: ignore[union-attr]


def test_recover_needs_a_journal(tmp_path):
    from echoagent.errors import ConfigurationError

    with pytest.raises(ConfigurationError, match="packets.journal"):
        recover_recording(tmp_path)
    proc = subprocess.run([*EXE, "recover", str(tmp_path)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and "packets.journal" in proc.stderr


# --- real signals to a real process ---------------------------------------------------


def _start_simulate(tmp_path: Path) -> tuple[subprocess.Popen[str], Path]:
    script = tmp_path / "script.json"
    script.write_text(json.dumps([
        {"user": "hello there, tell me about yourself", "at": 0.3},
        {"user": "and what can you do for me today", "after": 0.3},
        {"user": "please tell me a long story", "after": 0.3},
    ]))
    out = tmp_path / "rec"
    proc = subprocess.Popen(
        [*EXE, "simulate", "--realtime", "--generator", "fake", "--script", str(script),
         "--out", str(out), "--quiet"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "COLUMNS": "200"},
    )
    return proc, out


def _wait_for_packets(proc: subprocess.Popen[str], out: Path, n: int) -> list[int]:
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        seqs = _timeline_packets(out / "timeline.jsonl")
        if len(seqs) >= n:
            return seqs
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.05)
    proc.kill()
    raise AssertionError("the simulation played too little")


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_sigint_and_sigterm_finish_the_recording(tmp_path, sig):
    proc, out = _start_simulate(tmp_path)
    before = _wait_for_packets(proc, out, 20)  # ~5 s of playout
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 128 + sig, stderr[-3000:]
    assert "Traceback" not in stderr
    assert f"stopped by {sig.name}" in stdout
    for name in MEDIA:
        assert str(out / name) in stdout.replace("\n", "")  # it says where they are
    played = list(iter_played(out / JOURNAL_NAME))
    seqs = [p.seq for p in played]
    assert seqs == list(range(len(seqs)))
    assert set(before) <= set(seqs)  # everything played before the signal is in the files
    _check_media(out, len(played))
    audio, _ = read_wav(out / "audio.wav")  # frame-exact: the same samples, in order
    head = np.concatenate([p.audio for p in played[: len(before)]])
    assert np.abs(audio[: head.size] - head).max() < 1.0 / 32767 + 1e-6


@pytest.mark.slow
def test_after_sigkill_recover_rebuilds_every_finished_packet(tmp_path):
    proc, out = _start_simulate(tmp_path)
    before = _wait_for_packets(proc, out, 20)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert not (out / "motion.bvh").exists() and not (out / "audio.wav").exists()
    on_disk = _timeline_packets(out / "timeline.jsonl")
    rec = subprocess.run([*EXE, "recover", str(out)], capture_output=True, text=True, timeout=120)
    assert rec.returncode == 0, rec.stderr
    assert "recovered" in rec.stdout and str(out / "replay.html") in rec.stdout.replace("\n", "")
    played = list(iter_played(out / JOURNAL_NAME))
    # the journal is written before the timeline row: it holds at least what the timeline
    # does (the script has no barge-in, so nothing was flushed)
    assert set(before) <= set(on_disk) <= {p.seq for p in played}
    assert [p.seq for p in played] == list(range(len(played)))
    _check_media(out, len(played))
