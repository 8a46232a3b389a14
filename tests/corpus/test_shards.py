"""build_corpus / load_corpus round trips, the manifest, and the corpus CLI."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from echoagent.corpus import (
    build_corpus,
    generate_clip,
    load_clip,
    load_corpus,
    plan_corpus,
    quantize_clip,
    read_manifest,
)
from echoagent.errors import ConfigurationError


def _same(a, b) -> None:  # noqa: ANN001 - two CorpusClips
    assert a.kind == b.kind and a.meta == b.meta
    assert np.array_equal(a.audio, b.audio)
    assert np.array_equal(a.motion.root_pos, b.motion.root_pos)
    assert np.array_equal(a.motion.rotations, b.motion.rotations)
    assert (a.exemplar is None) == (b.exemplar is None)
    if a.exemplar is not None:
        assert np.array_equal(a.exemplar.rotations, b.exemplar.rotations)


def test_build_then_load_gives_back_exactly_the_planned_clips(tmp_path: Path) -> None:
    mix = {"speech": 1, "music": 1, "idle": 1, "action_episode": 1, "exemplar": 1}
    manifest_path = build_corpus(tmp_path, hours=0.02, seed=7, mix=mix, shard_seconds=30)
    manifest = json.loads(manifest_path.read_text())
    assert manifest["version"] == 1 and manifest["seed"] == 7
    assert len(manifest["shards"]) >= 2
    assert set(manifest["counts"]) >= {"speech", "music", "idle", "action_episode", "exemplar"}
    assert all(n > 0 for n in manifest["counts"].values())
    assert manifest["total_seconds"] >= 0.02 * 3600 - 1e-6
    for shard in manifest["shards"]:
        data = (tmp_path / shard["file"]).read_bytes()
        assert hashlib.sha256(data).hexdigest() == shard["sha256"]
    plan = plan_corpus(0.02, seed=7, mix=mix)
    clips = list(load_corpus(tmp_path))
    assert len(clips) == len(plan) == manifest["clips"]
    for clip, (kind, seed, opts) in zip(clips, plan, strict=True):
        o = dict(opts)
        expected = quantize_clip(generate_clip(kind, seed, o.pop("seconds"), **o))
        _same(clip, expected)
        assert len(clip.audio) == clip.motion.num_frames * 800
    _same(load_clip(tmp_path, 3), clips[3])
    assert [c.kind for c in load_corpus(tmp_path, kinds=("music",))] == ["music"] * sum(
        c.kind == "music" for c in clips)


def test_episodes_keep_their_exemplar_through_a_shard(tmp_path: Path) -> None:
    build_corpus(tmp_path, hours=0.01, seed=1, mix={"action_episode": 1.0})
    clips = list(load_corpus(tmp_path))
    assert clips and all(c.kind == "action_episode" for c in clips)
    for c in clips:
        assert c.exemplar is not None and c.exemplar.num_frames >= 60
        assert "action" in c.meta and c.meta["action_end_frame"] <= c.motion.num_frames


def test_corrupt_or_missing_corpus_is_reported(tmp_path: Path) -> None:
    with pytest.raises(ConfigurationError, match="no corpus manifest"):
        read_manifest(tmp_path)
    build_corpus(tmp_path, hours=0.003, seed=0)
    shard = tmp_path / "shard-00000.npz"
    data = bytearray(shard.read_bytes())
    data[-10] ^= 0xFF
    shard.write_bytes(bytes(data))
    with pytest.raises(ConfigurationError, match="sha256"):
        list(load_corpus(tmp_path))
    with pytest.raises(ConfigurationError, match="no clip 99"):
        load_clip(tmp_path, 99)
    with pytest.raises(ConfigurationError, match="unknown corpus kinds"):
        build_corpus(tmp_path / "x", hours=0.01, mix={"karaoke": 1.0})
    with pytest.raises(ConfigurationError, match="hours"):
        build_corpus(tmp_path / "y", hours=0.0)


def test_cli_build_show_export_round_trip(tmp_path: Path) -> None:
    out = tmp_path / "corpus"
    exe = [sys.executable, "-m", "echoagent.cli"]
    r = subprocess.run(exe + ["corpus", "build", "--hours", "0.005", "--out", str(out),
                              "--seed", "3"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    manifest = read_manifest(out)
    assert manifest["seed"] == 3 and manifest["exclude_actions"] == [
        "wave", "listen", "hand_to_ear", "rolling_hands"]
    r = subprocess.run(exe + ["corpus", "build", "--hours", "0.001", "--out", str(tmp_path / "b"),
                              "--include", "hand_to_ear", "--include-wave", "--include", "bow"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "--include takes a held-out family" in r.stderr + r.stdout
    assert not (tmp_path / "b").exists()  # refused before anything was written
    r = subprocess.run(exe + ["corpus", "show", str(out)], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0 and "total" in r.stdout
    bvh, wav = tmp_path / "c.bvh", tmp_path / "c.wav"
    r = subprocess.run(exe + ["corpus", "export-clip", str(out), "--index", "0",
                              "--out-bvh", str(bvh), "--out-wav", str(wav)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    from echoagent.audio.wav import read_wav
    from echoagent.motion.bvh import read_bvh

    clip = load_clip(out, 0)
    audio, sr = read_wav(wav)
    assert sr == 24000 and len(audio) == len(clip.audio)
    motion = read_bvh(bvh)
    assert motion.num_frames == clip.motion.num_frames
    assert np.allclose(motion.root_pos, clip.motion.root_pos, atol=1e-3)
    r = subprocess.run(exe + ["corpus", "show", str(tmp_path / "nothing")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "no corpus manifest" in r.stderr


def test_parallel_build_writes_the_same_shards(tmp_path: Path) -> None:
    a = json.loads(build_corpus(tmp_path / "a", hours=0.004, seed=2).read_text())
    b = json.loads(build_corpus(tmp_path / "b", hours=0.004, seed=2, workers=2).read_text())
    assert [s["sha256"] for s in a["shards"]] == [s["sha256"] for s in b["shards"]]
    assert a["counts"] == b["counts"]


def test_listen_is_held_out_unless_asked_for_and_its_episodes_hear_room_tone() -> None:
    from echoagent.corpus import plan_corpus

    held = plan_corpus(4.0, seed=0)
    assert not any(o.get("action") == "listen" for _k, _s, o in held)
    with_listen = plan_corpus(4.0, seed=0, exclude_actions=("wave",))
    episodes = [o for k, _s, o in with_listen if k == "action_episode" and o["action"] == "listen"]
    assert episodes and all(o["audio"] == "idle" for o in episodes)
    others = [o for k, _s, o in with_listen if k == "action_episode" and o["action"] != "listen"]
    assert others and not any("audio" in o for o in others)  # drawn as before
