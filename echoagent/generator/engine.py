"""The streaming engine: one 266.7 ms step of audio in, 8 frames + 8x52 face weights out.

Per step (paper Sec. 4 / Table 6 stages):

1. **audio encoder**: the causal audio tokenizer turns 6400 new samples into 20 frames x
   2 codes (it keeps its own short history);
2. **audio-to-motion model**: for each of the step's two latents, the new audio codes are
   prefilled into the LM's KV cache and the latent's 18 motion codes are decoded (the
   codebook pattern decides how: 18 sequential passes, or one pass + a depth head). No
   recomputation of the context: the cache is a preallocated ring written in place, and
   the 4 s window slides by masking;
3. **motion decoder**: the streaming tokenizer decoder turns 2 x 18 codes into 8 feature
   frames, integrated to root positions + local rotations;
4. **IK**: the hand/torso penetration fix (`echoagent.motion.ik.PenetrationFix`);
5. **face**: the face animator turns the same audio into 8 x 52 ARKit weights.

The context starts empty (as every training window does), so the first packet comes
after one step. Sampling is seeded per session. `rollback(n)` restores the state before
the last ``n`` steps exactly: the KV ring is large enough that resetting its length
pointer suffices; everything else small is snapshotted per step.
"""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import torch

from echoagent.audio.noise import pink_noise
from echoagent.constants import (
    LATENT_HZ,
    NUM_BLENDSHAPES,
    SAMPLES_PER_STEP,
)
from echoagent.generator.base import Control, Exemplar, GeneratorConfig, MotionChunk
from echoagent.generator.lm import KVCache, MotionLM, Sampler
from echoagent.generator.motion_tokenizer import DecodeState

PrefixKV = tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]

if TYPE_CHECKING:
    from echoagent.generator.audio_tokenizer import AudioTokenizer
    from echoagent.generator.motion_tokenizer import MotionTokenizer
    from echoagent.motion.clip import MotionClip
    from echoagent.motion.face import FaceAnimator, FaceState
    from echoagent.motion.features import FeatureIntegrator, IntegratorState
    from echoagent.motion.ik import PenetrationFix
    from echoagent.motion.smoothing import FeatureLowpass, LowpassState

STAGES = ("audio_encoder", "model", "decoder", "ik", "face")

# Digital silence (exact zeros, what a client sends while the agent is quiet) never occurs
# in the training audio, whose quietest parts are room tone (pink noise, -58 to -42 dBFS).
# A fixed, deterministic room tone is added to the audio the *tokenizer* sees (not to the
# face animator's), so silence looks like the quiet rooms of the corpus. It must be pink
# like them (a white floor gets audio codes no training clip has), and quiet: the corpus
# also performs actions over room tone (its exemplar clips), and at -50 dBFS the shipped
# model raised a hand in 12 of 12 silent starts; at -56 dBFS in 0 of 12 (docs/results.md).
DITHER_DBFS = -56.0


_DITHER = (pink_noise(SAMPLES_PER_STEP, np.random.default_rng(0))
           * 10 ** (DITHER_DBFS / 20)).astype(np.float32)


def _dithered(audio: npt.NDArray[np.float32], steps_done: int) -> npt.NDArray[np.float32]:
    """The step's audio plus its part of the room tone: a 4-frame step takes the halves in
    turn, so two of them hear exactly what one 8-frame step hears."""
    n = audio.shape[0]
    start = (steps_done * n) % SAMPLES_PER_STEP
    return np.asarray(audio, dtype=np.float32) + _DITHER[start : start + n]


class _MixedSampler:
    """Rows of one batch with different temperature / top-k settings."""

    def __init__(self, states: list[SessionState], temperatures: list[float],
                 fast: bool) -> None:
        self.samplers = [Sampler([s.generator], t, s.config.top_k, fast)
                         for s, t in zip(states, temperatures, strict=True)]

    def __call__(self, logits: torch.Tensor) -> torch.Tensor:
        return torch.cat([f(logits[i : i + 1]) for i, f in enumerate(self.samplers)])


def quiet_temperatures(config: GeneratorConfig, audio: npt.NDArray[np.float32], quiet_run: int,
                       acting: bool) -> tuple[list[float], int]:
    """The sampling temperature of each latent of a step, and the quiet run after it.

    A latent is quiet when its share of ``audio`` is under ``config.quiet_dbfs`` RMS and
    no exemplar is running (``acting``: an action or listening keeps its temperature);
    ``quiet_run`` counts quiet latents in a row, across steps, so 4- and 8-frame steps
    sample alike. Over a quiet run the temperature falls from ``temperature`` toward
    ``quiet_temperature`` with time constant ``quiet_settle_s``."""
    base, low = config.temperature, config.quiet_temperature
    temps = []
    for chunk in np.array_split(np.asarray(audio, dtype=np.float64), config.step.latents):
        power = float(np.mean(np.square(chunk))) if chunk.size else 0.0
        quiet = not acting and 10.0 * np.log10(power + 1e-20) < config.quiet_dbfs
        quiet_run = quiet_run + 1 if quiet else 0
        if quiet_run == 0 or low == base:
            temps.append(base)
        elif config.quiet_settle_s <= 0:
            temps.append(low)
        else:
            fall = math.exp(-quiet_run / (LATENT_HZ * config.quiet_settle_s))
            temps.append(low + (base - low) * fall)
    return temps, quiet_run


def _load_ik() -> PenetrationFix | None:
    try:
        from echoagent.motion.ik import PenetrationFix
    except ImportError:  # the IK module is optional at import time
        return None
    return PenetrationFix()


def _apply_ik(ik: PenetrationFix, root_pos: np.ndarray, rotations: np.ndarray) -> np.ndarray:
    """Run the penetration fix on one step; returns corrected local rotations."""
    return np.asarray(ik.apply(root_pos, rotations), dtype=np.float32)


@dataclass
class _Snapshot:
    """Everything a step changes except the KV ring contents."""

    length: int
    pending: torch.Tensor | None
    rng: torch.Tensor
    audio_state: torch.Tensor
    decode_state: DecodeState
    integrator: IntegratorState
    lowpass: LowpassState
    face: FaceState | None
    exemplar: Exemplar | None
    steps_done: int
    shadow: KVCache | None
    shadow_length: int
    guidance: float
    quiet_run: int


@dataclass
class SessionState:
    config: GeneratorConfig
    cache: KVCache
    generator: torch.Generator
    audio_state: torch.Tensor
    decode_state: DecodeState
    integrator: FeatureIntegrator
    lowpass: FeatureLowpass
    face: FaceAnimator | None
    ik: PenetrationFix | None
    pending: torch.Tensor | None = None
    exemplar: Exemplar | None = None
    # The unconditioned twin of `cache` while an exemplar is guided (guidance != 1), and
    # that guidance (the control's, else the config's exemplar_guidance).
    shadow: KVCache | None = None
    guidance: float = 1.0
    steps_done: int = 0
    quiet_run: int = 0  # quiet latents in a row (`quiet_temperatures`)
    history: deque[_Snapshot] = field(default_factory=deque)
    # id(exemplar) -> (exemplar, its prefix K, V (L, P_cap, Hkv, D), mask (P_cap,), summary)
    prefix_cache: dict[int, tuple[Exemplar, PrefixKV]] = field(
        default_factory=dict
    )


class StreamingEngine:
    """Owns the models; creates, steps and rolls back sessions (not thread safe per
    session; different sessions may step concurrently from different threads)."""

    def __init__(
        self,
        lm: MotionLM,
        audio_tokenizer: AudioTokenizer,
        motion_tokenizer: MotionTokenizer,
        device: str | torch.device = "cpu",
        *,
        reference: bool = False,
    ) -> None:
        self.device = torch.device(device)
        self.lm = lm.to(self.device).eval()
        self.audio_tokenizer = audio_tokenizer.to(self.device).eval()
        self.motion_tokenizer = motion_tokenizer.to(self.device).eval()
        self.pattern = lm.pattern
        # Reference path (A/B benchmarks, the code as it was): the motion decoder decodes
        # its whole history and the LM runs its reference ops (no fused attention).
        self.reference = reference
        # Called with a stage name as `step` enters it ("" when done): per-stage counters
        # (`echoagent.eval.latency.measure_limits`); None costs one check per stage. Set
        # it only while nothing else steps this engine (every session's `step` calls it).
        self.stage_hook: Callable[[str], None] | None = None
        lay = lm.cfg.layout
        if lay.audio_codebook != audio_tokenizer.config.codebook_size:
            raise ValueError("LM audio codebook size does not match the audio tokenizer")
        if lay.motion_codebook != motion_tokenizer.config.codebook_size:
            raise ValueError("LM motion codebook size does not match the motion tokenizer")

    # --- sessions ---------------------------------------------------------------------
    def new_session(self, config: GeneratorConfig | None = None) -> SessionState:
        from echoagent.motion.face import FaceAnimator
        from echoagent.motion.features import FeatureIntegrator
        from echoagent.motion.smoothing import FeatureLowpass

        cfg = config or GeneratorConfig()  # GeneratorConfig validates its own fields
        # The trained window is the most a session can use; a shorter one is allowed.
        latents = min(self.lm.cfg.context_latents, max(1, round(cfg.context_seconds * LATENT_HZ)))
        gen = torch.Generator(device="cpu").manual_seed(int(cfg.seed))
        return SessionState(
            config=cfg,
            cache=self.lm.new_cache(1, cfg.max_rollback_steps, context_latents=latents),
            generator=gen,
            audio_state=self.audio_tokenizer.init_state().to(self.device),
            decode_state=self._fresh_decode_state(),
            integrator=FeatureIntegrator(),
            lowpass=FeatureLowpass(cfg.smoothing_hz),
            face=FaceAnimator(seed=cfg.seed) if cfg.face else None,
            ik=_load_ik() if cfg.ik else None,
        )

    def _snapshot(self, s: SessionState) -> _Snapshot:
        return _Snapshot(
            length=int(s.cache.length[0]),
            pending=s.pending,
            rng=s.generator.get_state(),
            audio_state=s.audio_state,
            decode_state=s.decode_state,
            integrator=s.integrator.state(),
            lowpass=s.lowpass.state(),
            face=s.face.state() if s.face is not None else None,
            exemplar=s.exemplar,
            steps_done=s.steps_done,
            shadow=s.shadow,
            shadow_length=0 if s.shadow is None else int(s.shadow.length[0]),
            guidance=s.guidance,
            quiet_run=s.quiet_run,
        )

    @torch.inference_mode()
    def rollback(self, s: SessionState, n_steps: int) -> None:
        if n_steps < 0:
            raise ValueError(f"cannot roll back {n_steps} steps")
        if n_steps == 0:
            return
        if n_steps > len(s.history):
            raise ValueError(
                f"can roll back at most {len(s.history)} steps now "
                f"(max_rollback_steps={s.config.max_rollback_steps}), asked for {n_steps}"
            )
        for _ in range(n_steps - 1):
            s.history.pop()
        snap = s.history.pop()
        s.cache.length[0] = snap.length  # later ring slots are stale and masked out
        s.pending = snap.pending
        s.generator.set_state(snap.rng)
        s.audio_state = snap.audio_state
        s.decode_state = snap.decode_state
        s.integrator.set_state(snap.integrator)
        s.lowpass.set_state(snap.lowpass)
        if s.face is not None and snap.face is not None:
            s.face.set_state(snap.face)
        self._set_exemplar(s, snap.exemplar, snap.guidance, fork_shadow=False)
        s.shadow = snap.shadow  # its ring, like the main one, only needs its length reset
        if s.shadow is not None:
            s.shadow.length[0] = snap.shadow_length
        s.steps_done = snap.steps_done
        s.quiet_run = snap.quiet_run

    def _fresh_decode_state(self) -> DecodeState:
        st = self.motion_tokenizer.init_decode_state()
        st.codes = st.codes.to(self.device)
        return st

    def _sync(self) -> None:
        """Wait for queued GPU work, so per-stage timings are honest on CUDA."""
        if self.device.type == "cuda":
            torch.cuda.synchronize(self.device)

    def _reset_context(self, s: SessionState) -> None:
        s.cache.reset_rows(slice(None))
        s.pending = None
        s.decode_state = self._fresh_decode_state()
        s.exemplar = None
        s.shadow = None

    def _set_exemplar(self, s: SessionState, ex: Exemplar | None,
                      guidance: float | None = None, fork_shadow: bool = True) -> None:
        s.guidance = s.config.exemplar_guidance if guidance is None else float(guidance)
        if ex is None or s.guidance == 1.0:
            s.shadow = None
        elif fork_shadow and s.shadow is None:
            # fork before this step's prefill: both branches then see the same new ids
            s.shadow = s.cache.unconditioned_copy()
        if ex is s.exemplar and (ex is not None or not bool(s.cache.pmask.any())):
            return
        if ex is None:
            s.cache.pmask[0] = False
            s.cache.pcond[0] = 0.0
        else:
            cached = s.prefix_cache.get(id(ex))
            if cached is None or cached[0] is not ex:
                k, v, mask, summary = self.lm.prefix_kv(np.asarray(ex.tokens, dtype=np.int64))
                kvm = (k, v, mask, summary * s.config.exemplar_strength)
                if len(s.prefix_cache) > 32:
                    s.prefix_cache.clear()
                s.prefix_cache[id(ex)] = (ex, kvm)
            else:
                kvm = cached[1]
            self.lm.set_prefix(s.cache, 0, kvm)
        s.exemplar = ex

    # --- stepping ---------------------------------------------------------------------
    # Stepping runs in inference mode rather than no_grad: the same kernels and results
    # bit for bit, without the version counters and view tracking a step's ~2,000 small
    # ops would otherwise pay for (docs/benchmarks.md, issue 19 item 2). A session's
    # tensors are then inference tensors, so every method that writes them (step,
    # step_batch, rollback) runs in it too.
    @torch.inference_mode()
    def step(
        self, s: SessionState, audio: npt.NDArray[np.float32], control: Control | None = None
    ) -> MotionChunk:
        """One step for one session; ``audio`` is (6400,) float32 at 24 kHz ((3200,) for a
        session with 4-frame steps)."""
        ctl = control or Control()
        s.history.append(self._snapshot(s))
        while len(s.history) > s.config.max_rollback_steps:
            s.history.popleft()
        timings: dict[str, float] = {}
        hook = self.stage_hook
        if hook is not None:
            hook("audio_encoder")
        t0 = time.perf_counter()

        if ctl.reset:
            self._reset_context(s)
        self._set_exemplar(s, ctl.exemplar, ctl.guidance)
        temps, s.quiet_run = quiet_temperatures(s.config, audio, s.quiet_run,
                                                s.exemplar is not None)

        # 1. audio encoder
        a = torch.from_numpy(_dithered(audio, s.steps_done)).to(self.device)
        codes_t, s.audio_state = self.audio_tokenizer.encode_step(s.audio_state, a)
        audio_codes = codes_t.cpu().numpy().astype(np.int64)  # (10 per latent, 2)
        self._sync()
        t1 = time.perf_counter()
        timings["audio_encoder"] = (t1 - t0) * 1e3
        if hook is not None:
            hook("model")

        # 2. audio-to-motion model
        motion = self.generate_codes(s, audio_codes, temps)  # (latents, Q, P)
        self._sync()
        t2 = time.perf_counter()
        timings["model"] = (t2 - t1) * 1e3
        if hook is not None:
            hook("decoder")

        # 3. motion decoder (codes -> features -> poses)
        codes_pq = torch.from_numpy(motion.transpose(0, 2, 1).copy()).to(self.device)  # (L, P, Q)
        feats, s.decode_state = self.motion_tokenizer.decode_step(
            s.decode_state, codes_pq, full=self.reference)
        root_pos, rotations = s.integrator.push(s.lowpass.push(feats.cpu().numpy()))
        t3 = time.perf_counter()
        timings["decoder"] = (t3 - t2) * 1e3
        if hook is not None:
            hook("ik")

        # 4. IK post-process
        if s.ik is not None:
            rotations = _apply_ik(s.ik, root_pos, rotations)
        t4 = time.perf_counter()
        timings["ik"] = (t4 - t3) * 1e3
        if hook is not None:
            hook("face")

        # 5. face
        if s.face is not None:
            face = np.asarray(s.face.step(audio), dtype=np.float32)
        else:
            face = np.zeros((s.config.step_frames, NUM_BLENDSHAPES), dtype=np.float32)
        t5 = time.perf_counter()
        timings["face"] = (t5 - t4) * 1e3
        timings["total"] = (t5 - t0) * 1e3
        if hook is not None:
            hook("")

        s.steps_done += 1
        return MotionChunk(
            root_pos=np.ascontiguousarray(root_pos, dtype=np.float32),
            rotations=np.ascontiguousarray(rotations, dtype=np.float32),
            face=face,
            timings=timings,
        )

    @torch.inference_mode()
    def step_batch(
        self,
        states: list[SessionState],
        audios: list[npt.NDArray[np.float32]],
        controls: list[Control | None] | None = None,
    ) -> list[MotionChunk]:
        """Step several sessions at once: one LM pass and one decoder pass for all.

        Same state transitions as calling `step` per session; per-stage timings are the
        batch's, shared by its sessions (they ran together). Float results can differ from
        unbatched stepping in the last bits (batched matmuls sum in another order).
        """
        n = len(states)
        if len(set(map(id, states))) != n:
            raise ValueError("a session can appear only once in a batch")
        ctls = controls or [None] * n
        t0 = time.perf_counter()
        codes_list = []
        temps_list = []
        for s, a, c in zip(states, audios, ctls, strict=True):
            ctl = c or Control()
            s.history.append(self._snapshot(s))
            while len(s.history) > s.config.max_rollback_steps:
                s.history.popleft()
            if ctl.reset:
                self._reset_context(s)
            self._set_exemplar(s, ctl.exemplar, ctl.guidance)
            temps, s.quiet_run = quiet_temperatures(s.config, a, s.quiet_run,
                                                    s.exemplar is not None)
            temps_list.append(temps)
            x = torch.from_numpy(_dithered(a, s.steps_done)).to(self.device)
            ac, s.audio_state = self.audio_tokenizer.encode_step(s.audio_state, x)
            codes_list.append(ac.cpu().numpy().astype(np.int64))
        self._sync()
        t1 = time.perf_counter()

        motion: list[np.ndarray | None] = [None] * n
        groups: dict[tuple[object, ...], list[int]] = {}
        for i, s in enumerate(states):  # caches stack only when their shapes agree
            key: tuple[object, ...] = (s.pending is None, s.cache.ring, s.cache.window,
                                       s.config.step_frames)
            if s.shadow is not None:  # guided sessions step alone (two caches each)
                key = ("guided", i)
            groups.setdefault(key, []).append(i)
        for idx in groups.values():
            out = self._generate_group([states[i] for i in idx], [codes_list[i] for i in idx],
                                       [temps_list[i] for i in idx])
            for j, i in enumerate(idx):
                motion[i] = out[j]
        self._sync()
        t2 = time.perf_counter()

        feats = self._decode_group(states, [m for m in motion if m is not None])
        poses = [s.integrator.push(s.lowpass.push(f)) for s, f in zip(states, feats, strict=True)]
        t3 = time.perf_counter()
        rots = [rot for _, rot in poses]
        with_ik = [i for i, s in enumerate(states) if s.ik is not None]
        ik = states[with_ik[0]].ik if with_ik else None
        if ik is not None:  # the fix is per frame: all sessions' frames in one vectorised call
            fixed = _apply_ik(ik,
                              np.concatenate([poses[i][0] for i in with_ik]),
                              np.concatenate([poses[i][1] for i in with_ik]))
            ends = np.cumsum([states[i].config.step_frames for i in with_ik])
            for j, i in enumerate(with_ik):
                rots[i] = fixed[ends[j] - states[i].config.step_frames : ends[j]]
        t4 = time.perf_counter()
        faces = [
            np.asarray(s.face.step(a), dtype=np.float32) if s.face is not None
            else np.zeros((s.config.step_frames, NUM_BLENDSHAPES), dtype=np.float32)
            for s, a in zip(states, audios, strict=True)
        ]
        t5 = time.perf_counter()
        timings = {"audio_encoder": (t1 - t0) * 1e3, "model": (t2 - t1) * 1e3,
                   "decoder": (t3 - t2) * 1e3, "ik": (t4 - t3) * 1e3, "face": (t5 - t4) * 1e3,
                   "total": (t5 - t0) * 1e3, "batch": float(n)}
        chunks = []
        for s, (rp, _), rot, face in zip(states, poses, rots, faces, strict=True):
            s.steps_done += 1
            chunks.append(MotionChunk(
                root_pos=np.ascontiguousarray(rp, dtype=np.float32),
                rotations=np.ascontiguousarray(rot, dtype=np.float32),
                face=face, timings=dict(timings)))
        return chunks

    def _generate_group(self, states: list[SessionState], audio_codes: list[np.ndarray],
                        temps: list[list[float]]) -> list[np.ndarray]:
        """LM for sessions with stackable caches: gather rows, decode, scatter back."""
        if len(states) == 1:
            return [self.generate_codes(states[0], audio_codes[0], temps[0])]
        lay = self.lm.cfg.layout
        caches = [s.cache for s in states]
        batch = KVCache(
            k=torch.cat([c.k for c in caches], dim=1), v=torch.cat([c.v for c in caches], dim=1),
            kpos=torch.cat([c.kpos for c in caches]), length=torch.cat([c.length for c in caches]),
            pk=torch.cat([c.pk for c in caches], dim=1), pv=torch.cat([c.pv for c in caches], dim=1),
            pmask=torch.cat([c.pmask for c in caches]), pcond=torch.cat([c.pcond for c in caches]),
            window=caches[0].window,
        )
        pendings = [s.pending for s in states if s.pending is not None]
        assert len(pendings) in (0, len(states)), "a batch's sessions are at the same phase"
        pending = torch.cat(pendings) if pendings else None
        latents = states[0].config.step.latents  # a group shares its step size
        out = np.zeros((len(states), latents, lay.motion_layers, lay.motion_parts),
                       dtype=np.int64)
        for li in range(latents):
            blocks = [self.pattern.audio_block(ac[li * lay.audio_frames:(li + 1) *
                                                  lay.audio_frames]) for ac in audio_codes]
            ids = torch.from_numpy(np.stack(blocks)).to(self.device)
            sampler: Callable[[torch.Tensor], torch.Tensor]
            settings = {(t[li], s.config.top_k) for s, t in zip(states, temps, strict=True)}
            if len(settings) == 1:
                t, k = next(iter(settings))
                sampler = Sampler([s.generator for s in states], t, k, not self.reference)
            else:
                sampler = _MixedSampler(states, [t[li] for t in temps], not self.reference)
            codes, pending = self.lm.decode_latent(batch, pending, ids, sampler,
                                                   fused=not self.reference)
            out[:, li] = codes.cpu().numpy()
        assert pending is not None
        for i, s in enumerate(states):  # scatter the rows back (in place)
            s.cache.k.copy_(batch.k[:, i : i + 1])
            s.cache.v.copy_(batch.v[:, i : i + 1])
            s.cache.kpos.copy_(batch.kpos[i : i + 1])
            s.cache.length.copy_(batch.length[i : i + 1])
            s.pending = pending[i : i + 1].clone()
        return list(out)

    def _decode_group(self, states: list[SessionState], motion: list[np.ndarray]
                      ) -> list[np.ndarray]:
        """Streaming motion decoder for several sessions (stacked when histories align)."""
        codes = [torch.from_numpy(m.transpose(0, 2, 1).copy()).to(self.device) for m in motion]
        feats, new = self.motion_tokenizer.decode_steps(
            [s.decode_state for s in states], codes, full=self.reference)
        for s, st in zip(states, new, strict=True):
            s.decode_state = st
        return [f.cpu().numpy() for f in feats]

    def generate_codes(self, s: SessionState, audio_codes: np.ndarray,
                       temperatures: list[float] | None = None) -> np.ndarray:
        """LM only: audio codes (10 per latent, 2) of one step -> motion codes (latents, Q,
        P): two latents for an 8-frame step, one for a 4-frame step; ``temperatures`` per
        latent (default: the config's)."""
        lay = self.lm.cfg.layout
        temps = temperatures or [s.config.temperature] * s.config.step.latents
        out = []
        for i in range(s.config.step.latents):
            sampler = Sampler([s.generator], temps[i], s.config.top_k, not self.reference)
            block = audio_codes[i * lay.audio_frames : (i + 1) * lay.audio_frames]
            ids = torch.from_numpy(self.pattern.audio_block(block))[None].to(self.device)
            guide = None if s.shadow is None else (s.shadow, s.guidance)
            codes, s.pending = self.lm.decode_latent(s.cache, s.pending, ids, sampler, guide,
                                                     fused=not self.reference)
            out.append(codes[0].cpu().numpy())
        return np.stack(out)

    @torch.no_grad()
    def encode_exemplar(self, name: str, clip: MotionClip) -> Exemplar:
        """First-RVQ-layer codes (T/4, P) of a reference clip (on the engine's device)."""
        from echoagent.motion.features import clip_to_features

        mt = self.motion_tokenizer
        feats = np.asarray(clip_to_features(clip), dtype=np.float32)
        t = feats.shape[0] - feats.shape[0] % mt.config.downsample
        if t == 0:
            raise ValueError(f"an exemplar clip needs at least {mt.config.downsample} frames")
        x = torch.from_numpy(feats[:t]).to(self.device)[None]
        tokens = mt.encode(x)[0][..., 0].cpu().numpy()  # (T/4, P)
        return Exemplar(name=name, tokens=np.asarray(tokens, dtype=np.int64))

    def memory_bytes(self, s: SessionState) -> int:
        """Bytes of tensors a session owns (KV ring, prefix, histories)."""
        caches = [s.cache] if s.shadow is None else [s.cache, s.shadow]
        n = sum(t.numel() * t.element_size() for c in caches
                for t in (c.k, c.v, c.kpos, c.pk, c.pv, c.pmask))
        n += s.audio_state.numel() * 4 + len(s.history) * s.audio_state.numel() * 4
        # The decoder's states (the current one and the rollback snapshots'): code
        # histories and the blocks' cached inputs, each storage once.
        storages = {t.untyped_storage().data_ptr(): t.untyped_storage().nbytes()
                    for st in (s.decode_state, *(h.decode_state for h in s.history))
                    for t in (st.codes, *(st.block_inputs or ()))}
        return int(n + sum(storages.values()))
