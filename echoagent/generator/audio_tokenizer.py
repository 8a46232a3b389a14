"""The causal audio tokenizer: 24 kHz audio -> 75 Hz tokens, 2 residual VQ layers.

It stands in for the paper's causal EnCodec at a size that runs on a CPU. It is a
VQ-VAE over log-mel frames (not over the waveform: the motion model needs rhythm,
loudness and timbre, not a decodable waveform):

    audio (B, N) ──causal STFT (window ends at the hop's last sample)──▶ log-mel (B, T, 64)
      ──normalise──▶ causal conv stack ──▶ latent (B, T, 32) ──RVQ(2 x 512)──▶ codes (B, T, 2)
      ──causal conv stack──▶ reconstructed log-mel (training target)

with T = N / 320. Token ``t`` depends only on samples ``< 320 * (t + 1)``: every STFT
window and every convolution looks only backwards. The whole encoder is computed
"valid" on audio preceded by a fixed stretch of zeros, which is exactly what the
streaming encoder keeps as its history, so streaming and batch encoding agree.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn

from echoagent.constants import SAMPLE_RATE, SAMPLES_PER_STEP
from echoagent.generator.rvq import ResidualVQ


@dataclass(frozen=True)
class AudioTokenizerConfig:
    sample_rate: int = SAMPLE_RATE
    hop: int = 320  # 75 Hz at 24 kHz
    n_fft: int = 1024  # causal window: the hop's own 320 samples + 704 before
    n_mels: int = 64
    f_min: float = 30.0
    f_max: float = 11_000.0
    dim: int = 80  # conv channels
    layers: int = 4  # causal conv blocks in the encoder (and in the decoder)
    kernel: int = 3
    latent_dim: int = 32
    codebook_size: int = 512
    num_quantizers: int = 2

    @property
    def context_frames(self) -> int:
        """Past frames the encoder's convolutions look at beyond the current one."""
        return self.layers * (self.kernel - 1)

    @property
    def history_samples(self) -> int:
        """Samples of past audio one token's computation needs besides its own hop."""
        return (self.n_fft - self.hop) + self.context_frames * self.hop

    def to_dict(self) -> dict[str, object]:
        return asdict(self)


def mel_filterbank(
    n_fft: int, n_mels: int, sample_rate: int, f_min: float, f_max: float
) -> torch.Tensor:
    """Triangular HTK-scale mel filters, (n_fft // 2 + 1, n_mels)."""

    def hz_to_mel(f: torch.Tensor) -> torch.Tensor:
        return 2595.0 * torch.log10(1.0 + f / 700.0)

    def mel_to_hz(m: torch.Tensor) -> torch.Tensor:
        return 700.0 * (10.0 ** (m / 2595.0) - 1.0)

    freqs = torch.linspace(0, sample_rate / 2, n_fft // 2 + 1, dtype=torch.float64)
    mels = torch.linspace(
        hz_to_mel(torch.tensor(f_min, dtype=torch.float64)).item(),
        hz_to_mel(torch.tensor(f_max, dtype=torch.float64)).item(),
        n_mels + 2,
        dtype=torch.float64,
    )
    edges = mel_to_hz(mels)  # (n_mels + 2,)
    lower = edges[:-2][None, :]
    centre = edges[1:-1][None, :]
    upper = edges[2:][None, :]
    f = freqs[:, None]
    up = (f - lower) / (centre - lower)
    down = (upper - f) / (upper - centre)
    fb = torch.clamp(torch.minimum(up, down), min=0.0)
    return fb.float()


class CausalConvBlock(nn.Module):
    """Residual block: left-padded (or valid) conv + GELU + pointwise conv."""

    def __init__(self, dim: int, kernel: int) -> None:
        super().__init__()
        self.kernel = kernel
        self.conv = nn.Conv1d(dim, dim, kernel)
        self.proj = nn.Conv1d(dim, dim, 1)

    def forward(self, x: torch.Tensor, valid: bool) -> torch.Tensor:
        """x (B, C, T) -> (B, C, T) if not valid else (B, C, T - kernel + 1)."""
        h = x
        if not valid:
            h = F.pad(h, (self.kernel - 1, 0))
        h = self.proj(F.gelu(self.conv(h)))
        skip = x if not valid else x[..., self.kernel - 1 :]
        result: torch.Tensor = skip + h
        return result


class AudioTokenizer(nn.Module):
    """Causal 75 Hz audio tokenizer (VQ-VAE over log-mel)."""

    def __init__(self, config: AudioTokenizerConfig | None = None) -> None:
        super().__init__()
        self.config = c = config or AudioTokenizerConfig()
        assert SAMPLES_PER_STEP % c.hop == 0
        self.register_buffer(
            "mel_fb", mel_filterbank(c.n_fft, c.n_mels, c.sample_rate, c.f_min, c.f_max)
        )
        self.register_buffer("window", torch.hann_window(c.n_fft, periodic=True))
        # Log-mel normalisation, fitted on the training corpus and stored with the weights.
        self.register_buffer("mel_mean", torch.full((c.n_mels,), -6.0))
        self.register_buffer("mel_std", torch.full((c.n_mels,), 3.0))
        self.enc_in = nn.Conv1d(c.n_mels, c.dim, 1)
        self.enc_blocks = nn.ModuleList(CausalConvBlock(c.dim, c.kernel) for _ in range(c.layers))
        self.enc_out = nn.Conv1d(c.dim, c.latent_dim, 1)
        self.rvq = ResidualVQ(c.latent_dim, c.codebook_size, c.num_quantizers)
        self.dec_in = nn.Conv1d(c.latent_dim, c.dim, 1)
        self.dec_blocks = nn.ModuleList(CausalConvBlock(c.dim, c.kernel) for _ in range(c.layers))
        self.dec_out = nn.Conv1d(c.dim, c.n_mels, 1)

    mel_fb: torch.Tensor
    window: torch.Tensor
    mel_mean: torch.Tensor
    mel_std: torch.Tensor

    # --- features ---------------------------------------------------------------------
    def log_mel(self, audio: torch.Tensor) -> torch.Tensor:
        """Causal log-mel of audio whose first ``n_fft - hop`` samples are context only.

        audio (B, N + n_fft - hop) -> (B, N // hop, n_mels); frame t covers the samples
        that end with the t-th hop.
        """
        c = self.config
        frames = audio.unfold(-1, c.n_fft, c.hop)  # (B, T, n_fft)
        spec = torch.fft.rfft(frames * self.window, dim=-1)  # (B, T, n_fft/2+1)
        power = spec.real.pow(2) + spec.imag.pow(2)
        return torch.log(power @ self.mel_fb + 1e-6)  # (B, T, n_mels)

    def target_features(self, audio: torch.Tensor) -> torch.Tensor:
        """Normalised log-mel of audio (B, N) with silence before it: (B, N/hop, n_mels)."""
        c = self.config
        padded = F.pad(audio, (c.n_fft - c.hop, 0))
        return (self.log_mel(padded) - self.mel_mean) / self.mel_std

    # --- encoder ----------------------------------------------------------------------
    def _encode_latent_valid(self, audio: torch.Tensor) -> torch.Tensor:
        """audio (B, history_samples + N) -> latent (B, N // hop, latent_dim), all valid."""
        mel = (self.log_mel(audio) - self.mel_mean) / self.mel_std  # (B, T + ctx, M)
        h = self.enc_in(mel.transpose(1, 2))  # (B, C, T + ctx)
        for block in self.enc_blocks:
            h = block(h, valid=True)
        result: torch.Tensor = self.enc_out(h).transpose(1, 2)  # (B, T, latent)
        return result

    def encode_latent(self, audio: torch.Tensor) -> torch.Tensor:
        """audio (B, N), N a multiple of 320 -> pre-quantization latent (B, N/320, latent)."""
        c = self.config
        if audio.shape[-1] % c.hop:
            raise ValueError(f"audio length must be a multiple of {c.hop}, got {audio.shape[-1]}")
        return self._encode_latent_valid(F.pad(audio, (c.history_samples, 0)))

    @torch.no_grad()
    def encode(self, audio: torch.Tensor) -> torch.Tensor:
        """audio (B, N) float32 at 24 kHz -> codes (B, N / 320, 2) int64."""
        return self.rvq.encode(self.encode_latent(audio))

    def decode_features(self, latent: torch.Tensor) -> torch.Tensor:
        """quantized latent (B, T, latent) -> normalised log-mel (B, T, n_mels)."""
        h = self.dec_in(latent.transpose(1, 2))
        for block in self.dec_blocks:
            h = block(h, valid=False)
        result: torch.Tensor = self.dec_out(h).transpose(1, 2)
        return result

    @torch.no_grad()
    def decode(self, codes: torch.Tensor) -> torch.Tensor:
        """codes (B, T, q) -> reconstructed normalised log-mel (B, T, n_mels)."""
        return self.decode_features(self.rvq.decode(codes))

    def forward(self, audio: torch.Tensor) -> dict[str, torch.Tensor]:
        """Training pass: reconstruction and commitment losses for audio (B, N)."""
        latent = self.encode_latent(audio)
        quantized, codes, commit = self.rvq(latent)
        recon = self.decode_features(quantized)
        target = self.target_features(audio)
        rec = F.l1_loss(recon, target)
        return {"recon": rec, "commit": commit, "codes": codes}

    # --- streaming --------------------------------------------------------------------
    def init_state(self) -> torch.Tensor:
        """Streaming state: the last ``history_samples`` samples (silence at the start)."""
        return torch.zeros(self.config.history_samples, device=self.mel_fb.device)

    @torch.no_grad()
    def encode_step(
        self, state: torch.Tensor, audio: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """One step: (state, audio (6400,)) -> (codes (20, 2), new state). Equals `encode`."""
        c = self.config
        if audio.ndim != 1 or audio.shape[0] % c.hop:
            raise ValueError(f"encode_step takes (k*{c.hop},) audio, got {tuple(audio.shape)}")
        buf = torch.cat([state, audio.to(state)])
        latent = self._encode_latent_valid(buf[None])[0]  # (n/hop, latent)
        codes = self.rvq.encode(latent)
        return codes, buf[-c.history_samples :].clone()

    def num_params(self) -> int:
        return sum(p.numel() for p in self.parameters())
