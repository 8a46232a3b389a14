"""Training the generator LM (the ``generator`` stage of ``echoagent train``).

    echoagent train generator --corpus corpus --out W

Pipeline:

1. the corpus clips are tokenized once with the trained tokenizers (audio: 75 Hz x 2,
   motion: 7.5 Hz x 3 parts x 6 layers) and cached next to the checkpoints
   (``tokens.npz``, keyed by the tokenizers' sha256), so resumed runs and variants reuse it;
2. curriculum (paper Sec. 3.2): phase 1 is audio -> motion on random windows with
   hierarchical token corruption of the motion context; phase 2 mixes in exemplar-control
   episodes: a window around an action, whose exemplar (first-layer codes of *another*
   performance of the same action) becomes visible to the latents from the action's
   start, as a streaming session sees it when `send_action` fires. Windows without an
   exemplar stay in the mix so unconditioned generation keeps working;
3. a final evaluation on the held-out clips (teacher-forced CE per RVQ layer, layer-0
   accuracy), then the weights are exported through `save_weights("generator", ...)`.

The recipes (``--variant``) are data in `echoagent.training.recipes` (``GENERATOR_RECIPES``).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.constants import FRAMES_PER_LATENT, LATENT_HZ, SAMPLES_PER_FRAME
from echoagent.corpus.procedural import PROCEDURAL_PREFIX, is_procedural
from echoagent.errors import ConfigurationError
from echoagent.training.corruption import hierarchical_corrupt, uniform_corrupt
from echoagent.training.loop import (
    TrainLoop,
    TrainOptions,
    TrainResult,
    default_ckpt_dir,
    seed_everything,
    step_decay,
    write_eval,
)
from echoagent.training.recipes import LMTrainConfig, recipe

if TYPE_CHECKING:
    import torch

    from echoagent.generator.lm import MotionLM

STAGE = "generator"

# --- tokenized corpus -----------------------------------------------------------------


@dataclass
class TokenClip:
    name: str
    kind: str
    audio: np.ndarray  # (T, 10, 2) audio codes per latent
    motion: np.ndarray  # (T, Q, P) motion codes
    actions: list[tuple[str, int, int]]  # (name, start latent, end latent)


def clip_actions(meta: dict[str, Any], num_latents: int) -> list[tuple[str, int, int]]:
    """Actions a clip performs, from its corpus metadata, as latent ranges."""
    out: list[tuple[str, int, int]] = []

    def add(name: Any, t0: Any, t1: Any) -> None:
        if not isinstance(name, str) or not name:
            return
        a = 0 if t0 is None else int(math.floor(float(t0) * LATENT_HZ))
        b = num_latents if t1 is None else int(math.ceil(float(t1) * LATENT_HZ))
        a, b = max(0, min(a, num_latents - 1)), max(1, min(b, num_latents))
        if b > a:
            out.append((name, a, b))

    if "action_start_frame" in meta and isinstance(meta.get("action"), str):
        # The corpus's format (action episodes and exemplar clips): frames at 30 fps.
        a = int(meta["action_start_frame"]) // FRAMES_PER_LATENT
        end = meta.get("action_end_frame")
        b = num_latents if end is None else -(-int(end) // FRAMES_PER_LATENT)
        a, b = max(0, min(a, num_latents - 1)), max(1, min(b, num_latents))
        return [(str(meta["action"]), a, b)] if b > a else []
    actions = meta.get("actions")
    if isinstance(actions, list):
        for item in actions:
            if isinstance(item, dict):
                add(item.get("name", item.get("action")), item.get("t0", item.get("start")),
                    item.get("t1", item.get("end")))
            elif isinstance(item, (list, tuple)) and len(item) >= 3:
                add(item[0], item[1], item[2])
            elif isinstance(item, str):
                add(item, None, None)
    elif "action" in meta:
        add(meta.get("action"), meta.get("t0"), meta.get("t1"))
    return out


def tokenize_clips(clips: list[Any], audio_tok: Any, motion_tok: Any) -> list[TokenClip]:
    import torch

    out = []
    with torch.no_grad():
        for c in clips:
            t = (c.num_frames // FRAMES_PER_LATENT) * FRAMES_PER_LATENT
            if t < FRAMES_PER_LATENT * 2:
                continue
            feats = torch.from_numpy(np.ascontiguousarray(c.features[:t]))[None]
            m = motion_tok.encode(feats)[0].numpy()  # (T/4, P, Q)
            audio = torch.from_numpy(np.ascontiguousarray(c.audio[: t * SAMPLES_PER_FRAME]))
            a = audio_tok.encode(audio[None])[0].numpy()  # (T * 2.5, 2)
            n = m.shape[0]
            out.append(TokenClip(
                name=c.name, kind=c.kind,
                audio=a.reshape(n, -1, a.shape[-1]).astype(np.int16),  # (T/4, 10, 2)
                motion=m.transpose(0, 2, 1).astype(np.int16),
                actions=clip_actions(dict(c.meta), n),
            ))
    return out


def _save_tokens(path: Path, clips: list[TokenClip], key: str) -> None:
    import json

    path.parent.mkdir(parents=True, exist_ok=True)
    arrays: dict[str, Any] = {"key": np.array(key)}
    index = []
    for i, c in enumerate(clips):
        arrays[f"a{i}"] = c.audio
        arrays[f"m{i}"] = c.motion
        index.append({"name": c.name, "kind": c.kind, "actions": c.actions})
    arrays["index"] = np.array(json.dumps(index))
    tmp = path.with_name(path.stem + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path)


def _load_tokens(path: Path, key: str) -> list[TokenClip] | None:
    import json

    if not path.exists():
        return None
    with np.load(path) as z:
        if str(z["key"]) != key:
            return None
        index = json.loads(str(z["index"]))
        return [
            TokenClip(e["name"], e["kind"], z[f"a{i}"], z[f"m{i}"],
                      [tuple(x) for x in e["actions"]])  # type: ignore[misc]
            for i, e in enumerate(index)
        ]


def tokenizer_fingerprint(weights_dir: Path | None) -> str:
    from echoagent.generator.weights import read_manifest

    files = read_manifest(weights_dir)["files"]
    parts = [files.get(n, {}).get("sha256", "?") for n in
             ("audio_tokenizer.pt", "motion_tokenizer.pt")]
    return hashlib.sha256("|".join(parts).encode()).hexdigest()[:16]


# --- batches --------------------------------------------------------------------------


@dataclass
class EpisodeBatch:
    """B training windows of T latents (numpy, what `EpisodeSampler.sample` draws)."""

    audio: np.ndarray  # (B, T, 10, 2) int64 audio codes
    motion: np.ndarray  # (B, T, Q, P) int64 motion codes (the targets)
    valid: np.ndarray  # (B, T) bool: latents that hold data (the rest is padding)
    prefix: np.ndarray  # (B, E, P) int64 exemplar codes (RVQ layer 0), E = max exemplar
    prefix_len: np.ndarray  # (B,) int64 exemplar length per row (0: no exemplar)
    visible: np.ndarray  # (B, T) bool: latents that see the exemplar (from the onset)
    span: np.ndarray  # (B, T) bool: the action's latents (exemplar episodes)

    @classmethod
    def single(cls, audio: np.ndarray, motion: np.ndarray, parts: int) -> EpisodeBatch:
        """One exemplar-free window: ``audio`` (T, 10, 2), ``motion`` (T, Q, P)."""
        n = len(motion)
        return cls(audio=audio[None].astype(np.int64), motion=motion[None].astype(np.int64),
                   valid=np.ones((1, n), bool), prefix=np.zeros((1, 1, parts), np.int64),
                   prefix_len=np.zeros(1, np.int64), visible=np.zeros((1, n), bool),
                   span=np.zeros((1, n), bool))


@dataclass
class LMInputs:
    """An `EpisodeBatch` as the model's torch inputs (see `MotionLM.forward`)."""

    ids: torch.Tensor  # (B, N, W) pattern ids, the motion context corrupted
    targets: torch.Tensor  # (B, T, Q, P) clean motion codes
    valid: torch.Tensor  # (B, T) bool
    prefix_ids: torch.Tensor | None = None  # (B, E * pp, W) exemplar prefix ids
    prefix_mask: torch.Tensor | None = None  # (B, E * pp) bool
    visible: torch.Tensor | None = None  # (B, T) bool


PROCEDURAL_GROUP = PROCEDURAL_PREFIX + "*"  # `family_weights` key of all procedural families


class EpisodeSampler:
    """Training windows and exemplar episodes from tokenized clips (numpy only)."""

    def __init__(self, clips: list[TokenClip], window: int, max_exemplar: int,
                 exemplars: dict[str, list[np.ndarray]] | None = None,
                 plain_exclude: tuple[str, ...] = (),
                 family_weights: dict[str, float] | None = None) -> None:
        self.clips = [c for c in clips if len(c.motion) >= 4]
        if not self.clips:
            raise ConfigurationError("no tokenized clip is long enough to train on")
        self.window = window
        self.max_exemplar = max_exemplar
        lengths = np.array([0 if c.kind in plain_exclude else len(c.motion)
                            for c in self.clips], dtype=np.float64)
        if lengths.sum() == 0:
            raise ConfigurationError(f"every clip is of an excluded kind {plain_exclude}")
        self.probs = lengths / lengths.sum()
        # Every performance of every action: (clip index, start, end).
        self.occurrences: dict[str, list[tuple[int, int, int]]] = {}
        for i, c in enumerate(self.clips):
            for name, a, b in c.actions:
                self.occurrences.setdefault(name, []).append((i, a, b))
        self.extra = exemplars or {}  # e.g. the built-in exemplar clips, tokenized
        weights = family_weights or {}
        if any(w <= 0 for w in weights.values()):
            raise ConfigurationError(f"family weights must be positive, got {weights}")
        # Procedural families (hundreds, two performances each) are drawn as one group,
        # `PROCEDURAL_GROUP` in `family_weights`, then one of them alike.
        self.procedural = [n for n in self.action_names if is_procedural(n)]
        self._drawn = [n for n in self.action_names if not is_procedural(n)]
        if self.procedural:
            self._drawn.append(PROCEDURAL_GROUP)
        w = np.array([weights.get(n, 1.0) for n in self._drawn], dtype=np.float64)
        self.family_probs = None if not weights else w / w.sum()  # None: drawn alike

    @property
    def action_names(self) -> list[str]:
        return sorted(self.occurrences)

    @property
    def named_actions(self) -> list[str]:
        """The families with names (what a client can send), without procedural ones."""
        return [n for n in self.action_names if not is_procedural(n)]

    def _window(self, rng: np.random.Generator, ci: int,
                start: int | None = None) -> tuple[TokenClip, int, int]:
        c = self.clips[ci]
        n = len(c.motion)
        w = min(self.window, n)
        if start is None:
            start = int(rng.integers(0, n - w + 1))
        start = max(0, min(start, n - w))
        return c, start, w

    def exemplar_codes(self, rng: np.random.Generator, name: str, avoid: int) -> np.ndarray:
        """First-layer codes (Te, P) of another performance of ``name``."""
        occ = [o for o in self.occurrences.get(name, []) if o[0] != avoid]
        pool: list[np.ndarray] = [self.clips[i].motion[a:b, 0] for i, a, b in occ]
        pool += [e for e in self.extra.get(name, [])]
        if not pool:  # only one performance exists: fall back to the same one
            pool = [self.clips[i].motion[a:b, 0] for i, a, b in self.occurrences[name]]
        ex = pool[int(rng.integers(0, len(pool)))]
        return np.asarray(ex[: self.max_exemplar], dtype=np.int64)

    def sample(self, rng: np.random.Generator, batch: int,
               exemplar_fraction: float) -> EpisodeBatch:
        w = self.window
        lay_q, lay_p = self.clips[0].motion.shape[1:]
        audio_shape = self.clips[0].audio.shape[1:]
        out = EpisodeBatch(
            audio=np.zeros((batch, w, *audio_shape), dtype=np.int64),
            motion=np.zeros((batch, w, lay_q, lay_p), dtype=np.int64),
            valid=np.zeros((batch, w), dtype=bool),
            prefix=np.zeros((batch, self.max_exemplar, lay_p), dtype=np.int64),
            prefix_len=np.zeros(batch, dtype=np.int64),
            visible=np.zeros((batch, w), dtype=bool),
            span=np.zeros((batch, w), dtype=bool),
        )
        n_ex = int(round(batch * exemplar_fraction)) if self.occurrences else 0
        names = self._drawn
        for b in range(batch):
            if b < n_ex:
                pick = (rng.integers(0, len(names)) if self.family_probs is None
                        else rng.choice(len(names), p=self.family_probs))
                name = names[int(pick)]
                if name == PROCEDURAL_GROUP:
                    name = self.procedural[int(rng.integers(0, len(self.procedural)))]
                ci, a0, a1 = self.occurrences[name][
                    int(rng.integers(0, len(self.occurrences[name])))]
                # The action starts 0.5-3 s into the window (context before it).
                lead = int(rng.integers(4, 23))
                c, start, n = self._window(rng, ci, a0 - lead)
                ex = self.exemplar_codes(rng, name, ci)
                out.prefix[b, : len(ex)] = ex
                out.prefix_len[b] = len(ex)
                onset = max(0, a0 - start - int(rng.integers(0, 3)))  # sent a moment early
                out.visible[b, onset:n] = True
                out.span[b, max(0, a0 - start):max(0, min(a1 - start, n))] = True
            else:
                ci = int(rng.choice(len(self.clips), p=self.probs))
                c, start, n = self._window(rng, ci)
            out.audio[b, :n] = c.audio[start : start + n]
            out.motion[b, :n] = c.motion[start : start + n]
            out.valid[b, :n] = True
        return out


def drop_audio(batch: EpisodeBatch, room_tone: list[np.ndarray], share: float,
               rng: np.random.Generator) -> np.ndarray:
    """Replace the audio codes of ``share`` of the plain (exemplar-free) rows, in place,
    with a window of room tone (idle clips' codes); returns the rows it replaced."""
    rows = np.flatnonzero((batch.prefix_len == 0) & (rng.random(len(batch.audio)) < share))
    t = batch.audio.shape[1]
    for r in rows:
        src = room_tone[int(rng.integers(0, len(room_tone)))]
        reps = int(np.ceil(t / len(src)))
        tiled = np.concatenate([src] * reps) if reps > 1 else src
        s = int(rng.integers(0, len(tiled) - t + 1))
        batch.audio[r] = tiled[s : s + t]
    return rows


def onset_mask(span: np.ndarray, n: int) -> np.ndarray:
    """(B, T) action span -> its first ``n`` latents per row."""
    return span & (np.cumsum(span, axis=1) <= n)


def build_tensors(model: MotionLM, batch: EpisodeBatch, corruption: str, rate: float,
                  rng: np.random.Generator, device: Any,
                  span_corruption: float = 0.0) -> LMInputs:
    """Pattern ids (with the motion context corrupted) and targets as torch tensors."""
    import torch

    pattern = model.pattern
    k = model.cfg.layout.motion_codebook
    motion = batch.motion
    if corruption == "hierarchical":
        ctx = hierarchical_corrupt(motion, rate, k, rng)
    elif corruption == "uniform":
        ctx = uniform_corrupt(motion, rate, k, rng)
    else:
        ctx = motion
    if span_corruption > 0.0 and batch.span.any():
        inside = batch.span[:, :, None, None]
        ctx = np.where(inside, uniform_corrupt(ctx, span_corruption, k, rng), ctx)
    ids = pattern.build(batch.audio, ctx)  # (B, N, W)
    pad_latent = ~batch.valid
    if pad_latent.any():  # padded latents: empty positions (zero embedding)
        ppl = pattern.positions_per_latent
        ids[np.repeat(pad_latent, ppl, axis=1)] = pattern.vocab.pad
    out = LMInputs(ids=torch.from_numpy(ids).to(device),
                   targets=torch.from_numpy(motion).to(device),
                   valid=torch.from_numpy(batch.valid).to(device))
    plen = batch.prefix_len
    if plen.max() > 0:
        pmax = int(plen.max())
        pre = pattern.prefix(batch.prefix[:, :pmax])  # (B, pmax * pp, W)
        pp = pattern.prefix_positions_per_latent
        mask = np.arange(pmax * pp)[None] < (plen * pp)[:, None]
        out.prefix_ids = torch.from_numpy(pre).to(device)
        out.prefix_mask = torch.from_numpy(mask).to(device)
        out.visible = torch.from_numpy(batch.visible).to(device)
    return out


# --- the stage ------------------------------------------------------------------------

# LMTrainConfig fields a caller may set through ``TrainOptions.extra`` (tests, notebooks).
_EXTRA_KNOBS = ("window_latents", "corruption", "corruption_max", "exemplar_phase",
                "exemplar_fraction", "weights_name", "pattern", "init", "action_weight",
                "onset_latents", "span_corruption", "plain_exclude", "audio_dropout")


def _train_config(opts: TrainOptions) -> LMTrainConfig:
    cfg: LMTrainConfig = recipe(STAGE, opts.variant).settings
    changes: dict[str, Any] = {}
    if opts.steps is not None:
        changes["steps"] = opts.steps
    if opts.batch_size is not None:
        changes["batch_size"] = opts.batch_size
    if opts.lr is not None:
        changes["lr"] = opts.lr
    for key in _EXTRA_KNOBS:
        if key in opts.extra:
            changes[key] = opts.extra[key]
    if "overrides" in opts.extra:
        changes["overrides"] = dict(opts.extra["overrides"])
    return replace(cfg, **changes)


def _builtin_exemplars(motion_tok: Any, names: list[str]) -> dict[str, list[np.ndarray]]:
    """The shipped built-in exemplar clips of ``names``, tokenized (layer-0 codes)."""
    from echoagent.motion.exemplars import builtin_names, load_exemplar

    shipped = set(builtin_names())
    return {name: [np.asarray(motion_tok.encode_exemplar(load_exemplar(f"builtin:{name}")),
                              dtype=np.int64)]
            for name in names if name in shipped}


@dataclass
class PreparedData:
    train: list[TokenClip]
    val: list[TokenClip]
    audio_tok: Any
    motion_tok: Any


def prepare_data(opts: TrainOptions, tokenizer_dir: Path | None, ckpt_dir: Path) -> PreparedData:
    """Load the clips and tokenize them once (cached in ``ckpt_dir/../tokens-<key>.npz``)."""
    from echoagent.generator.weights import load_audio_tokenizer, load_motion_tokenizer
    from echoagent.training.data import load_training_clips, split_clips

    audio_tok = load_audio_tokenizer(tokenizer_dir)
    motion_tok = load_motion_tokenizer(tokenizer_dir)
    given = opts.extra.get("clips")
    source = f"{opts.corpus}|{opts.data}|" + (
        ",".join(f"{c.name}:{c.num_frames}" for c in given) if given is not None else "")
    key = tokenizer_fingerprint(tokenizer_dir) + "-" + hashlib.sha256(
        source.encode()).hexdigest()[:8]
    base = ckpt_dir.parent / f"tokens-{key}"
    paths = (base.with_name(base.name + "-train.npz"), base.with_name(base.name + "-val.npz"))
    train, val = (_load_tokens(p, key) for p in paths)
    if train is None or val is None:
        given = opts.extra.get("clips")  # PairedClips handed in directly (tests, notebooks)
        clips = list(given) if given is not None else load_training_clips(
            opts.corpus, opts.data, opts.joint_map)
        raw_train, raw_val = split_clips(clips)
        _say(opts, f"generator: tokenizing {len(clips)} clips (cached in {paths[0]}) ...")
        train = tokenize_clips(raw_train, audio_tok, motion_tok)
        val = tokenize_clips(raw_val, audio_tok, motion_tok)
        _save_tokens(paths[0], train, key)
        _save_tokens(paths[1], val, key)
    return PreparedData(train, val, audio_tok, motion_tok)


def default_tokenizer_dir(opts: TrainOptions) -> Path | None:
    """Tokenizers next to the output when they are there, else the shipped ones."""
    explicit = opts.extra.get("tokenizers")
    if explicit:
        return Path(explicit)
    if (Path(opts.out) / "motion_tokenizer.pt").exists():
        return Path(opts.out)
    return None


def _say(opts: TrainOptions, msg: str) -> None:
    if opts.progress:
        print(msg, flush=True)


def evaluate_lm(model: MotionLM, clips: list[TokenClip], window: int, device: Any) -> dict[str, float]:
    """Teacher-forced CE per RVQ layer and layer-0 accuracy on non-overlapping windows."""
    import torch

    model.eval()
    totals = np.zeros(model.cfg.layout.motion_layers)
    correct0 = 0.0
    count = 0.0
    rng = np.random.default_rng(0)
    with torch.no_grad():
        for c in clips:
            for s in range(0, max(1, len(c.motion) - 4), window):
                n = min(window, len(c.motion) - s)
                if n < 2:
                    continue
                batch = EpisodeBatch.single(c.audio[s:s + n], c.motion[s:s + n],
                                            model.cfg.layout.motion_parts)
                t = build_tensors(model, batch, "none", 0.0, rng, device)
                logits = model(t.ids, t.targets)
                _, per_layer = model.loss(logits, t.targets)
                totals += per_layer.cpu().numpy() * n
                correct0 += float((logits[..., 0, :, :].argmax(-1) ==
                                   t.targets[..., 0, :]).float().mean()) * n
                count += n
    model.train()
    if count == 0:
        return {}
    ce = totals / count
    out = {f"val_ce_q{q}": float(v) for q, v in enumerate(ce)}
    out["val_ce"] = float(ce.mean())
    out["val_acc_q0"] = correct0 / count
    return out


def train_generator(opts: TrainOptions) -> TrainResult:
    import torch

    from echoagent.generator.lm import MotionLM
    from echoagent.generator.lm import preset as lm_preset
    from echoagent.generator.patterns import CodeLayout
    from echoagent.generator.weights import save_weights

    tcfg = _train_config(opts)
    if opts.threads is not None:
        torch.set_num_threads(opts.threads)
    ckpt_dir = Path(opts.ckpt_dir or default_ckpt_dir(opts.out, STAGE))
    if opts.variant and opts.ckpt_dir is None:
        ckpt_dir = ckpt_dir.parent / f"{STAGE}-{opts.variant}"
    opts = replace(opts, ckpt_dir=ckpt_dir)
    data = prepare_data(opts, default_tokenizer_dir(opts), ckpt_dir)
    device = torch.device(opts.extra.get("device", "cpu"))

    data_rng = seed_everything(opts.seed)
    layout = CodeLayout(
        audio_codebook=data.audio_tok.config.codebook_size,
        motion_codebook=data.motion_tok.config.codebook_size,
        motion_layers=data.motion_tok.config.num_quantizers,
        motion_parts=len(data.motion_tok.config.parts),
    )
    lm_cfg = lm_preset(tcfg.preset, pattern=tcfg.pattern, layout=layout, **tcfg.overrides)
    model = MotionLM(lm_cfg).to(device)
    if tcfg.init is not None:
        from echoagent.generator.weights import load_state_into, load_weights

        payload = load_weights(tcfg.init, opts.out)
        load_state_into(model, payload["state_dict"], tcfg.init)
        _say(opts, f"generator: starting from {opts.out}/{tcfg.init}.pt "
                   f"({payload['meta'].get('steps', '?')} steps)")
    sampler = EpisodeSampler(
        data.train, tcfg.window_latents, lm_cfg.max_exemplar_latents,
        _builtin_exemplars(data.motion_tok, sorted({a for c in data.train for a, _, _ in
                                                     c.actions})),
        plain_exclude=tuple(tcfg.plain_exclude), family_weights=tcfg.family_weights,
    )
    _say(opts, f"generator: {model.num_params() / 1e6:.1f}M parameters, pattern "
               f"{lm_cfg.pattern}, corruption {tcfg.corruption}, {len(data.train)} train / "
               f"{len(data.val)} val clips, actions {sampler.named_actions}"
               f"{f' and {len(sampler.procedural)} procedural families' if sampler.procedural else ''}")
    decay, no_decay = [], []
    for n, p in model.named_parameters():
        if not p.requires_grad:
            continue
        (decay if p.ndim >= 2 and "embed" not in n else no_decay).append(p)
    optim = torch.optim.AdamW(
        [{"params": decay, "weight_decay": tcfg.weight_decay},
         {"params": no_decay, "weight_decay": 0.0}],
        lr=tcfg.lr, betas=(0.9, 0.95),
    )
    sched = torch.optim.lr_scheduler.LambdaLR(
        optim, step_decay(tcfg.steps, tcfg.warmup, (0.7, 0.9), 0.3))
    loop = TrainLoop(STAGE, model, optim, opts, tcfg.steps, data_rng, sched)
    phase2 = int(tcfg.exemplar_phase * tcfg.steps)

    room_tone = [c.audio for c in data.train if c.kind == "idle"]
    if tcfg.audio_dropout > 0 and not room_tone:
        from echoagent.errors import ConfigurationError

        raise ConfigurationError("audio_dropout needs idle clips (room tone) in the corpus")

    def step_fn(step: int) -> dict[str, float]:
        frac = tcfg.exemplar_fraction if step >= phase2 else 0.0
        batch = sampler.sample(data_rng, tcfg.batch_size, frac)
        if tcfg.audio_dropout > 0:
            drop_audio(batch, room_tone, tcfg.audio_dropout, data_rng)
        rate = float(data_rng.uniform(0.1, tcfg.corruption_max))
        t = build_tensors(model, batch, tcfg.corruption, rate, data_rng, device,
                          tcfg.span_corruption)
        logits = model(t.ids, t.targets, t.prefix_ids, t.prefix_mask, t.visible)
        weight = t.valid.float()
        if tcfg.action_weight != 1.0:
            focus = batch.span if tcfg.onset_latents <= 0 else onset_mask(
                batch.span, tcfg.onset_latents)
            span = torch.from_numpy(focus).to(device)
            weight = weight * (1.0 + (tcfg.action_weight - 1.0) * span.float())
        loss, per_layer = model.loss(logits, t.targets, weight)
        optim.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), tcfg.grad_clip)
        optim.step()
        sched.step()
        return {"loss": float(loss.detach()), "ce_q0": float(per_layer[0]),
                "ce_q5": float(per_layer[-1])}

    losses = loop.run(step_fn)
    result_eval = evaluate_lm(model, data.val, tcfg.window_latents, device)
    _say(opts, f"generator: eval {result_eval}")
    weights: list[Path] = []
    if opts.export:
        meta = {"variant": opts.variant or "tiny", "train": asdict(tcfg), "steps": loop.step,
                "seconds": round(loop.seconds, 1), "eval": result_eval, "seed": opts.seed,
                # the exemplar families it was trained to follow (`GeneratorInfo.listens`)
                "actions": sampler.named_actions,
                "procedural_families": len(sampler.procedural)}
        weights.append(save_weights(
            tcfg.weights_name, {k: v for k, v in model.state_dict().items()}, lm_cfg.to_dict(),
            opts.out,
            command=recreate_command(opts.corpus, opts.variant or "tiny", tcfg.steps, opts.seed,
                                     opts.out, lr=opts.lr),
            meta=meta,
        ))
    result = TrainResult(STAGE, loop.step, loop.seconds, losses, result_eval, weights)
    write_eval(ckpt_dir, STAGE, result)
    return result


def recreate_command(corpus: Path | str | None, variant: str, steps: int, seed: int,
                     out: Path | str | None = None, lr: float | None = None) -> str:
    """The commands that rebuild the corpus (from its manifest) and retrain this LM
    (``lr``: given when it differs from the recipe's)."""
    build = "echoagent corpus build --hours H --out CORPUS --seed S"
    if corpus is not None:
        try:
            import json

            m = json.loads((Path(corpus) / "manifest.json").read_text())
            build = corpus_build_command(m, corpus)
        except (OSError, ValueError, KeyError):
            pass
    train = (f"echoagent train generator --corpus {corpus or 'CORPUS'} --variant {variant} "
             f"--steps {steps} --seed {seed} --threads 1")
    if lr is not None:
        train += f" --lr {lr:g}"
    if out is not None:
        train += f" --out {out}"
    return f"{build} && {train}"



def corpus_build_command(manifest: dict[str, Any], corpus: Path | str) -> str:
    """The `echoagent corpus build` command that rebuilt the corpus of ``manifest``."""
    from echoagent.corpus import DEFAULT_EXCLUDE, DEFAULT_MIX
    from echoagent.corpus.clips import DANCE_ARM_BLEND, TURN_STRETCHES

    m = manifest
    build = f"echoagent corpus build --hours {m['hours']} --out {corpus} --seed {m['seed']}"
    # A manifest from before a family existed does not list it as held out: a missing
    # name was included only if its build knew the family (listen came with the
    # ``music_bed`` key, hand_to_ear and rolling_hands with ``procedural``).
    knew = {"wave": True, "listen": "music_bed" in m}
    excluded = set(m.get("exclude_actions", ["wave"]))
    for name in DEFAULT_EXCLUDE:
        if name not in excluded and knew.get(name, "procedural" in m):
            build += f" --include {name}"
    for kind, share in sorted((m.get("mix") or {}).items()):
        if DEFAULT_MIX.get(kind) != share:  # a kind whose share was changed
            build += f" --mix {kind}={share:g}"
    for key, flag in (("music_bed", "--music-bed"), ("procedural", "--procedural")):
        if float(m.get(key, 0.0)) > 0:
            build += f" {flag} {float(m[key]):g}"
    if m.get("causal_gestures"):
        build += " --causal-gestures"
    stretches = m.get("turn_stretches")
    if stretches and tuple(stretches) != TURN_STRETCHES:
        build += f" --turn-stretches {','.join(stretches)}"
    blend = float(m.get("dance_arm_blend", DANCE_ARM_BLEND))
    if blend != DANCE_ARM_BLEND:
        build += f" --dance-arm-blend {blend:g}"
    return build
