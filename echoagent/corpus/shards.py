"""Writing and reading the corpus on disk: `.npz` shards plus a `manifest.json`.

A shard holds many clips, their arrays concatenated along time, with offsets:

    audio            float16 (sum N,)          audio_offsets     int64 (clips + 1,)
    root_pos         float32 (sum T, 3)        frame_offsets     int64 (clips + 1,)
    rotations        float16 (sum T, J, 4)
    exemplar_root_pos float32 (sum Te, 3)      exemplar_offsets  int64 (clips + 1,)
    exemplar_rotations float16 (sum Te, J, 4)  (a clip without an exemplar has Te = 0)
    meta             uint8: UTF-8 JSON list, one dict per clip (kind inside)

Rotations are renormalised after float16, and `quantize_clip` applies exactly the same
rounding, so `load_corpus` returns what `quantize_clip(generate_clip(...))` returns.
The manifest lists every shard with its sha256, and the counts and seconds per kind.
"""

from __future__ import annotations

import hashlib
import io
import json
from collections.abc import Callable, Iterator, Mapping
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

import echoagent
from echoagent.constants import FPS, SAMPLE_RATE
from echoagent.errors import ConfigurationError
from echoagent.motion.clip import MotionClip

from .actions import ACTION_FAMILIES
from .clips import (
    DANCE_ARM_BLEND,
    DEFAULT_EXCLUDE,
    KINDS,
    TURN_STRETCHES,
    CorpusClip,
    check_dance_arm_blend,
    check_turn_stretches,
    generate_clip,
)
from .procedural import procedural_name

MANIFEST = "manifest.json"
FORMAT_VERSION = 1
DEFAULT_MIX: dict[str, float] = {
    "speech": 0.38, "music": 0.25, "idle": 0.13, "action_episode": 0.20, "exemplar": 0.04,
}
SHARD_SECONDS = 900.0  # ~45 MB of audio + motion per shard


def _q_motion(m: MotionClip) -> MotionClip:
    rot = m.rotations.astype(np.float16).astype(np.float32)
    rot /= np.linalg.norm(rot, axis=-1, keepdims=True)
    return MotionClip(m.root_pos.astype(np.float32), rot, m.fps)


def quantize_clip(clip: CorpusClip) -> CorpusClip:
    """The clip exactly as it comes back from a shard (float16 audio and rotations)."""
    return CorpusClip(
        clip.kind,
        clip.audio.astype(np.float16).astype(np.float32),
        _q_motion(clip.motion),
        json.loads(json.dumps(clip.meta)),
        None if clip.exemplar is None else _q_motion(clip.exemplar),
    )


def _write_shard(path: Path, clips: list[CorpusClip]) -> str:
    def offsets(lengths: list[int]) -> np.ndarray:
        return np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)

    ex = [c.exemplar for c in clips]
    empty_rot = np.zeros((0,) + clips[0].motion.rotations.shape[1:], dtype=np.float16)
    arrays: dict[str, Any] = {
        "audio": np.concatenate([c.audio for c in clips]).astype(np.float16),
        "audio_offsets": offsets([len(c.audio) for c in clips]),
        "root_pos": np.concatenate([c.motion.root_pos for c in clips]).astype(np.float32),
        "rotations": np.concatenate([c.motion.rotations for c in clips]).astype(np.float16),
        "frame_offsets": offsets([c.motion.num_frames for c in clips]),
        "exemplar_root_pos": np.concatenate(
            [e.root_pos for e in ex if e is not None] or [np.zeros((0, 3), np.float32)]
        ).astype(np.float32),
        "exemplar_rotations": np.concatenate(
            [e.rotations for e in ex if e is not None] or [empty_rot]).astype(np.float16),
        "exemplar_offsets": offsets([0 if e is None else e.num_frames for e in ex]),
        "meta": np.frombuffer(json.dumps([dict(c.meta, kind=c.kind) for c in clips]).encode(),
                              dtype=np.uint8),
        "fps": np.array(clips[0].motion.fps, dtype=np.int64),
    }
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    data = buf.getvalue()
    path.write_bytes(data)
    return hashlib.sha256(data).hexdigest()


def _read_shard(path: Path) -> Iterator[CorpusClip]:
    with np.load(path, allow_pickle=False) as z:
        a = {k: z[k] for k in z.files}
    metas = json.loads(a["meta"].tobytes().decode())
    fps = int(a["fps"])
    ao, fo, eo = a["audio_offsets"], a["frame_offsets"], a["exemplar_offsets"]
    for i, meta in enumerate(metas):
        audio = a["audio"][ao[i]:ao[i + 1]].astype(np.float32)
        motion = _q_motion(MotionClip(a["root_pos"][fo[i]:fo[i + 1]],
                                      a["rotations"][fo[i]:fo[i + 1]].astype(np.float32), fps))
        exemplar = None
        if eo[i + 1] > eo[i]:
            exemplar = _q_motion(MotionClip(
                a["exemplar_root_pos"][eo[i]:eo[i + 1]],
                a["exemplar_rotations"][eo[i]:eo[i + 1]].astype(np.float32), fps))
        yield CorpusClip(str(meta["kind"]), audio, motion, meta, exemplar)


def clip_seed(seed: int, index: int) -> int:
    """The seed of clip `index` of a corpus built with `seed` (stable across versions)."""
    return int(np.random.SeedSequence([int(seed), int(index), 0xC0DE]).generate_state(1)[0])


def plan_corpus(hours: float, seed: int = 0, mix: Mapping[str, float] | None = None,
                exclude_actions: tuple[str, ...] = DEFAULT_EXCLUDE, music_bed: float = 0.0,
                procedural: float = 0.0, causal_gestures: bool = False,
                turn_stretches: tuple[str, ...] = TURN_STRETCHES,
                dance_arm_blend: float = DANCE_ARM_BLEND
                ) -> list[tuple[str, int, dict[str, Any]]]:
    """The (kind, seed, options) of every clip, before generating any. Kinds are picked
    so the seconds follow `mix`; action episodes and exemplars cycle through all actions
    (built-ins and extras alternating) so even a small corpus covers many of them.
    ``music_bed``: the share of speech and episode clips with quiet music under the
    voice (`generate_clip`'s option; 0 leaves the plan as it was). ``procedural``: the
    share of action clips that perform a procedural family (``proc:<k>``,
    `echoagent.corpus.procedural`) instead of a named one; each such family is performed
    in exactly two clips, so training can take one as the other's exemplar.
    ``causal_gestures``: co-speech gestures start only once their phrase is heard
    (`echoagent.corpus._layers.add_cospeech`). ``turn_stretches``: the kinds of stretch
    a turns clip strings together (default: speech, silence and music).
    ``dance_arm_blend``: the beats over which a dance's arm pattern crossfades into the
    next (default 0.4, which swings the whole arm in a few frames)."""
    try:
        turn_stretches = check_turn_stretches(turn_stretches)
        check_dance_arm_blend(dance_arm_blend)
    except ValueError as err:
        raise ConfigurationError(str(err)) from None
    if not 0.0 <= music_bed <= 1.0:
        raise ConfigurationError(f"music_bed must be a share in [0, 1], got {music_bed}")
    if not 0.0 <= procedural <= 1.0:
        raise ConfigurationError(f"procedural must be a share in [0, 1], got {procedural}")
    mix = dict(DEFAULT_MIX if mix is None else mix)
    bad = set(mix) - set(KINDS)
    if bad:
        raise ConfigurationError(f"unknown corpus kinds in mix: {sorted(bad)}; known: {KINDS}")
    total = sum(mix.values())
    if total <= 0 or any(v < 0 for v in mix.values()):
        raise ConfigurationError(f"mix shares must be >= 0 with a positive sum, got {mix}")
    share = {k: v / total for k, v in mix.items() if v > 0}
    if hours <= 0:
        raise ConfigurationError(f"hours must be positive, got {hours}")
    rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x91A4]))
    builtin = [n for n, f in ACTION_FAMILIES.items() if f.builtin and n not in exclude_actions]
    extra = [n for n, f in ACTION_FAMILIES.items() if not f.builtin and n not in exclude_actions]
    rng.shuffle(builtin)
    rng.shuffle(extra)
    cycle: list[str] = []
    for i in range(max(len(builtin), len(extra))):
        for pool in (builtin, extra):
            if i < len(pool):
                cycle.append(pool[i])
    if not cycle and ({"action_episode", "exemplar"} & set(share)):
        raise ConfigurationError("every action is excluded, but the mix asks for action clips")
    target = hours * 3600.0
    done = {k: 0.0 for k in share}
    plan: list[tuple[str, int, dict[str, Any]]] = []
    elapsed = 0.0
    n_action = 0
    # Own stream, so that a plan without procedural families is the plan it always was.
    proc_rng = np.random.default_rng(np.random.SeedSequence([int(seed), 0x5EED9]))
    proc_base = (int(seed) % 10_000) * 100_000  # another corpus seed, other families
    n_proc = 0
    while elapsed < target:
        # The kind furthest behind its share of the seconds so far.
        kind = max(share, key=lambda k: share[k] * (elapsed + 14.0) - done[k])
        s = clip_seed(seed, len(plan))
        opts: dict[str, Any] = {"exclude_actions": tuple(exclude_actions)}
        if kind in ("action_episode", "exemplar") and procedural > 0 \
                and proc_rng.random() < procedural:
            opts["action"] = procedural_name(proc_base + n_proc // 2)
            n_proc += 1
        elif kind in ("action_episode", "exemplar"):
            opts["action"] = cycle[n_action % len(cycle)]
            n_action += 1
            heard = ACTION_FAMILIES[opts["action"]].episode_audio
            if kind == "action_episode" and heard is not None:
                opts["audio"] = heard
        if music_bed > 0 and kind in ("speech", "action_episode"):
            opts["music_bed"] = music_bed
        if causal_gestures and kind in ("speech", "action_episode", "turns"):
            opts["causal_gestures"] = True
        if kind == "turns" and turn_stretches != TURN_STRETCHES:
            opts["turn_stretches"] = turn_stretches
        if dance_arm_blend != DANCE_ARM_BLEND and kind in ("music", "action_episode", "turns"):
            opts["dance_arm_blend"] = float(dance_arm_blend)
        # Length is known without generating: mirror generate_clip's seeded draw.
        if kind == "exemplar":
            seconds = 2.6
            opts["seconds"] = None
        else:
            seconds = float(rng.uniform(8.0, 20.0))
            opts["seconds"] = round(seconds, 3)
        plan.append((kind, s, opts))
        done[kind] += seconds
        elapsed += seconds
    return plan


def _make(item: tuple[str, int, dict[str, Any]]) -> CorpusClip:
    kind, s, opts = item
    o = dict(opts)
    seconds = o.pop("seconds", None)
    return generate_clip(kind, s, seconds, **o)


def build_corpus(out_dir: str | Path, hours: float, seed: int = 0,
                 mix: Mapping[str, float] | None = None,
                 exclude_actions: tuple[str, ...] = DEFAULT_EXCLUDE,
                 workers: int = 1, shard_seconds: float = SHARD_SECONDS,
                 progress: Callable[[float, float], None] | None = None,
                 music_bed: float = 0.0, procedural: float = 0.0,
                 causal_gestures: bool = False,
                 turn_stretches: tuple[str, ...] = TURN_STRETCHES,
                 dance_arm_blend: float = DANCE_ARM_BLEND) -> Path:
    """Generate `hours` of corpus into `out_dir` (shards + manifest); returns the
    manifest path. `exclude_actions` are held out of every clip (default: ``wave``, the
    example plugin's action, so exemplar control can be tested on an unseen action).
    `progress(seconds_done, seconds_total)` is called after each clip; ``music_bed``,
    ``procedural``, ``causal_gestures``, ``turn_stretches`` and ``dance_arm_blend``: see
    `plan_corpus`."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    plan = plan_corpus(hours, seed, mix, tuple(exclude_actions), music_bed, procedural,
                       causal_gestures, turn_stretches, dance_arm_blend)
    stretches = check_turn_stretches(turn_stretches)  # valid (plan_corpus checked), ordered
    total = hours * 3600.0
    shards: list[dict[str, Any]] = []
    shares = DEFAULT_MIX if mix is None else mix
    kinds = [k for k in KINDS if shares.get(k, 0) > 0]  # the manifest lists the mix's kinds
    counts = {k: 0 for k in kinds}
    seconds = {k: 0.0 for k in kinds}
    batch: list[CorpusClip] = []
    batch_s = 0.0
    done = 0.0

    def flush() -> None:
        nonlocal batch, batch_s
        if not batch:
            return
        name = f"shard-{len(shards):05d}.npz"
        digest = _write_shard(out / name, batch)
        shards.append({"file": name, "clips": len(batch), "seconds": round(batch_s, 3),
                       "sha256": digest})
        batch, batch_s = [], 0.0

    def take(clip: CorpusClip) -> None:
        nonlocal batch_s, done
        batch.append(clip)
        batch_s += clip.seconds
        counts[clip.kind] += 1
        seconds[clip.kind] += clip.seconds
        done += clip.seconds
        if progress is not None:
            progress(min(done, total), total)
        if batch_s >= shard_seconds:
            flush()

    if workers > 1:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            for clip in pool.map(_make, plan, chunksize=4):
                take(clip)
    else:
        for item in plan:
            take(_make(item))
    flush()
    manifest = {
        "version": FORMAT_VERSION,
        "generator": f"echoagent {echoagent.__version__}",
        "seed": int(seed),
        "hours": float(hours),
        "mix": dict(DEFAULT_MIX if mix is None else mix),
        "exclude_actions": list(exclude_actions),
        "music_bed": float(music_bed),
        "procedural": float(procedural),
        "causal_gestures": bool(causal_gestures),
        "turn_stretches": list(stretches),
        "dance_arm_blend": float(dance_arm_blend),
        "espeak_ng": _espeak_version(),
        "sample_rate": SAMPLE_RATE,
        "fps": FPS,
        "clips": len(plan),
        "counts": counts,
        "seconds": {k: round(v, 3) for k, v in seconds.items()},
        "total_seconds": round(sum(seconds.values()), 3),
        "shards": shards,
    }
    path = out / MANIFEST
    path.write_text(json.dumps(manifest, indent=2) + "\n")
    return path


def _espeak_version() -> str | None:
    """espeak-ng's version when installed: speech clips depend on it, so it is recorded."""
    import shutil
    import subprocess

    exe = shutil.which("espeak-ng")
    if exe is None:
        return None
    try:
        out = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    parts = out.stdout.split()
    return parts[3] if len(parts) > 3 else out.stdout.strip()


def read_manifest(corpus_dir: str | Path) -> dict[str, Any]:
    path = Path(corpus_dir) / MANIFEST
    try:
        manifest: dict[str, Any] = json.loads(path.read_text())
    except FileNotFoundError as err:
        raise ConfigurationError(f"no corpus manifest at {path}") from err
    except json.JSONDecodeError as err:
        raise ConfigurationError(f"corrupt corpus manifest {path}: {err}") from err
    if manifest.get("version") != FORMAT_VERSION:
        raise ConfigurationError(
            f"corpus {corpus_dir} has format version {manifest.get('version')}, "
            f"this echoagent reads version {FORMAT_VERSION}")
    return manifest


def load_corpus(corpus_dir: str | Path, verify: bool = True,
                kinds: tuple[str, ...] | None = None) -> Iterator[CorpusClip]:
    """Every clip of a built corpus, in build order (optionally only some `kinds`).
    `verify` checks each shard's sha256 against the manifest first."""
    root = Path(corpus_dir)
    manifest = read_manifest(root)
    for shard in manifest["shards"]:
        path = root / shard["file"]
        if not path.exists():
            raise ConfigurationError(f"corpus shard missing: {path}")
        if verify:
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
            if digest != shard["sha256"]:
                raise ConfigurationError(f"corpus shard {path} is corrupt (sha256 mismatch)")
        for clip in _read_shard(path):
            if kinds is None or clip.kind in kinds:
                yield clip


def load_clip(corpus_dir: str | Path, index: int) -> CorpusClip:
    """Clip number `index` (0-based, build order) of a built corpus."""
    root = Path(corpus_dir)
    manifest = read_manifest(root)
    if index < 0:
        raise ConfigurationError(f"clip index must be >= 0, got {index}")
    start = 0
    for shard in manifest["shards"]:
        if index < start + shard["clips"]:
            for k, clip in enumerate(_read_shard(root / shard["file"])):
                if start + k == index:
                    return clip
        start += shard["clips"]
    raise ConfigurationError(f"corpus {corpus_dir} has {start} clips; no clip {index}")
