"""Weights files: fp16 + sha256 manifest, clear errors, loaders, the shipped files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from echoagent.errors import WeightsError
from echoagent.generator.audio_tokenizer import AudioTokenizer, AudioTokenizerConfig
from echoagent.generator.motion_tokenizer import MotionTokenizer, MotionTokenizerConfig
from echoagent.generator.weights import (
    MANIFEST,
    WEIGHTS_DIR,
    load_audio_tokenizer,
    load_motion_tokenizer,
    load_weights,
    read_manifest,
    save_weights,
    weights_size,
)
from echoagent.motion.features import clip_to_features
from echoagent.motion.testing import random_walk_clip

TINY_MOTION = MotionTokenizerConfig(dim=16, heads=2, enc_layers=1, lat_layers=1, dec_layers=1,
                                    window=8, latent_dim=8, codebook_size=16)
TINY_AUDIO = AudioTokenizerConfig(dim=16, layers=1, latent_dim=8, codebook_size=32, n_mels=16)


def _motion(tmp: Path) -> tuple[MotionTokenizer, torch.Tensor]:
    torch.manual_seed(0)
    m = MotionTokenizer(TINY_MOTION)
    x = torch.from_numpy(clip_to_features(random_walk_clip(64, seed=1)))[None]
    m.set_normalization(x[0].mean(0), x[0].std(0).clamp(min=1e-2))
    m.train()
    m(x + torch.randn(4, 64, x.shape[-1]) * m.feat_std)
    m.eval()
    save_weights("motion_tokenizer", m.state_dict(), m.config.to_dict(), tmp, meta={"steps": 1})
    return m, x


def test_roundtrip_motion_tokenizer(tmp_path: Path) -> None:
    m, x = _motion(tmp_path)
    loaded = load_motion_tokenizer(tmp_path)
    assert not loaded.training
    assert loaded.config == m.config
    # Weights are fp16 on disk: the loaded model is the fp16-rounded one.
    torch.testing.assert_close(loaded.decode(m.encode(x)), m.decode(m.encode(x)),
                               atol=0.05, rtol=0.05)
    torch.testing.assert_close(loaded.feat_mean, m.feat_mean)  # 1-D buffers stay fp32


def test_roundtrip_audio_tokenizer(tmp_path: Path) -> None:
    torch.manual_seed(0)
    m = AudioTokenizer(TINY_AUDIO)
    m.train()
    m(torch.randn(2, 6400) * 0.1)
    save_weights("audio_tokenizer", m.state_dict(), m.config.to_dict(), tmp_path)
    loaded = load_audio_tokenizer(tmp_path)
    assert loaded.config == m.config
    assert loaded.encode(torch.randn(1, 6400) * 0.1).shape == (1, 20, 2)


def test_manifest_records_sha256_and_size(tmp_path: Path) -> None:
    _motion(tmp_path)
    manifest = json.loads((tmp_path / MANIFEST).read_text())
    entry = manifest["files"]["motion_tokenizer.pt"]
    data = (tmp_path / "motion_tokenizer.pt").read_bytes()
    import hashlib

    assert entry["sha256"] == hashlib.sha256(data).hexdigest()
    assert entry["bytes"] == len(data) == weights_size(tmp_path)
    assert "echoagent train motion-tokenizer" in entry["command"]
    assert entry["meta"] == {"steps": 1}
    payload = torch.load(tmp_path / "motion_tokenizer.pt", weights_only=True)
    dtypes = {v.dtype for k, v in payload["state_dict"].items() if v.ndim >= 2}
    assert dtypes <= {torch.float16, torch.long}
    assert not any(k.endswith((".ema_sum", ".ema_count")) for k in payload["state_dict"])


def test_missing_file_names_the_file_and_the_command(tmp_path: Path) -> None:
    _motion(tmp_path)
    (tmp_path / "motion_tokenizer.pt").unlink()
    with pytest.raises(WeightsError) as err:
        load_motion_tokenizer(tmp_path)
    msg = str(err.value)
    assert "motion_tokenizer.pt" in msg and "missing" in msg
    assert "echoagent train motion-tokenizer --corpus" in msg


def test_corrupt_file_is_detected(tmp_path: Path) -> None:
    _motion(tmp_path)
    path = tmp_path / "motion_tokenizer.pt"
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(WeightsError, match=r"motion_tokenizer\.pt is corrupt.*echoagent train"):
        load_weights("motion_tokenizer", tmp_path)


def test_truncated_file_is_detected(tmp_path: Path) -> None:
    _motion(tmp_path)
    path = tmp_path / "motion_tokenizer.pt"
    path.write_bytes(path.read_bytes()[:100])
    with pytest.raises(WeightsError, match="corrupt"):
        load_motion_tokenizer(tmp_path)


def test_missing_manifest_and_unlisted_file(tmp_path: Path) -> None:
    with pytest.raises(WeightsError, match=r"manifest.*missing.*echoagent train audio-tokenizer"):
        load_audio_tokenizer(tmp_path)
    _motion(tmp_path)
    with pytest.raises(WeightsError, match="not listed"):
        load_audio_tokenizer(tmp_path)


def test_weights_of_another_shape_are_refused(tmp_path: Path) -> None:
    m, _ = _motion(tmp_path)
    payload = load_weights("motion_tokenizer", tmp_path)
    cfg = dict(payload["config"])
    cfg["dim"] = 32
    save_weights("motion_tokenizer", payload["state_dict"], cfg, tmp_path)
    with pytest.raises(WeightsError, match="do not fit"):
        load_motion_tokenizer(tmp_path)


def test_shipped_weights_match_their_manifest() -> None:
    manifest = read_manifest(WEIGHTS_DIR)
    if "motion_tokenizer.pt" not in manifest["files"]:
        pytest.skip("no shipped motion tokenizer yet")
    for name, entry in manifest["files"].items():
        assert (WEIGHTS_DIR / name).stat().st_size == entry["bytes"], name
    # the package budget: tokenizers ~5.5 MB + the tiny LM ~27 MB (fp16), stated in the README
    assert weights_size(WEIGHTS_DIR) < 40 * 1024 * 1024
    audio = load_audio_tokenizer()
    motion = load_motion_tokenizer()
    assert audio.config.num_quantizers == 2
    assert motion.config.parts == ("upper", "lower", "hands")
    assert motion.config.num_quantizers == 6


def test_unreadable_manifest(tmp_path: Path) -> None:
    _motion(tmp_path)
    (tmp_path / MANIFEST).write_text("{not json")
    with pytest.raises(WeightsError, match="unreadable"):
        load_motion_tokenizer(tmp_path)
