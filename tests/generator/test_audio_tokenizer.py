"""Audio tokenizer: shapes, 75 Hz, streaming equals batch, causality, training."""

from __future__ import annotations

import pytest
import torch

from echoagent.constants import SAMPLES_PER_STEP
from echoagent.generator.audio_tokenizer import AudioTokenizer, AudioTokenizerConfig

TINY = AudioTokenizerConfig(dim=16, layers=2, latent_dim=8, codebook_size=32, n_mels=16)


def _audio(n: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    t = torch.arange(n) / 24_000
    tone = torch.sin(2 * torch.pi * 220 * t) * (0.5 + 0.5 * torch.sin(2 * torch.pi * 3 * t))
    return (0.3 * tone + 0.05 * torch.randn(n, generator=g)).float()


@pytest.fixture(scope="module")
def model() -> AudioTokenizer:
    torch.manual_seed(0)
    m = AudioTokenizer(TINY)
    m.train()
    m(_audio(4 * SAMPLES_PER_STEP)[None])  # initialise the codebooks from data
    return m.eval()


def test_encode_shape_is_75hz(model: AudioTokenizer) -> None:
    codes = model.encode(_audio(24_000)[None].repeat(2, 1))
    assert codes.shape == (2, 75, 2)
    assert codes.dtype == torch.long
    assert int(codes.max()) < TINY.codebook_size
    with pytest.raises(ValueError, match="multiple of 320"):
        model.encode(torch.zeros(1, 1000))


def test_streaming_equals_batch(model: AudioTokenizer) -> None:
    audio = _audio(6 * SAMPLES_PER_STEP, seed=1)
    batch = model.encode(audio[None])[0]
    state = model.init_state()
    steps = []
    for i in range(6):
        codes, state = model.encode_step(state, audio[i * SAMPLES_PER_STEP : (i + 1) * SAMPLES_PER_STEP])
        assert codes.shape == (20, 2)
        steps.append(codes)
    assert torch.equal(torch.cat(steps), batch)


def test_codes_do_not_depend_on_future_audio(model: AudioTokenizer) -> None:
    audio = _audio(3 * SAMPLES_PER_STEP, seed=2)
    cut = 100 * 320 // 2  # token 50's last sample is 320 * 51 - 1
    altered = audio.clone()
    altered[cut:] = torch.randn(altered.shape[0] - cut)
    a = model.encode_latent(audio[None])[0]
    b = model.encode_latent(altered[None])[0]
    first_changed = cut // 320
    torch.testing.assert_close(a[:first_changed], b[:first_changed])
    assert not torch.allclose(a[first_changed], b[first_changed])


def test_default_config_is_small() -> None:
    m = AudioTokenizer()
    assert m.config.num_quantizers == 2 and m.config.hop == 320
    assert 100_000 <= m.num_params() <= 300_000


def test_a_few_training_steps_reduce_the_loss() -> None:
    torch.manual_seed(0)
    m = AudioTokenizer(TINY)
    opt = torch.optim.Adam(m.parameters(), lr=3e-3)
    x = torch.stack([_audio(9600, seed=s) for s in range(4)])
    losses = []
    for _ in range(30):
        out = m(x)
        loss = out["recon"] + 0.25 * out["commit"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(out["recon"].detach()))
    assert losses[-1] < 0.7 * losses[0]


def test_encode_step_rejects_partial_hops(model: AudioTokenizer) -> None:
    with pytest.raises(ValueError, match="encode_step takes"):
        model.encode_step(model.init_state(), torch.zeros(1000))
    codes, state = model.encode_step(model.init_state(), torch.zeros(640))  # any k * 320
    assert codes.shape == (2, 2) and state.shape == (TINY.history_samples,)
