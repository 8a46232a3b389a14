"""Quality evaluation of the generator (the paper's Table 2, plus echoagent's own targets).

    python -m echoagent.eval.generator --out docs/results.md --json runs/eval/generator.json

Held-out episodes are fresh corpus clips (seeds far from the corpus's own, so none was
trained on): speech (for BA_G), music (for BA_D) and idle. Every row is scored against the
ground-truth motion of the same clips with `echoagent.eval`:

* FID_k / FID_g (kinetic / geometric features, Bailando style), L1 diversity, BA_G, BA_D;
* silence calm: mean joint speed over the silent frames of speech clips (and over a pure
  silence stream) divided by the speed over the speaking frames (target < 0.3);
* dance beat alignment against the real beats and against beats shifted by half a beat
  period (alignment must clearly beat the shifted control);
* `send_action` adherence: every built-in action and the gesture families held out of
  training (the example plugin's ``wave``, ``hand_to_ear``, ``rolling_hands``) injected as
  an exemplar into a speech stream, 20 seeds each, scored with the action detectors of
  `echoagent.eval.actions`, next to the detection rate of the same streams without it.

Rows: ground truth, the tokenizer's reconstruction (the LM's ceiling), the shipped model,
its ablation when its weights exist (``tiny-nocorrupt``: no corruption), and two
trivial baselines: the static mean pose, and a real clip of the same kind paired with the
wrong audio (realistic motion that ignores the audio).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from echoagent.constants import SAMPLE_RATE, SAMPLES_PER_FRAME, SAMPLES_PER_STEP
from echoagent.generator.base import Control, GeneratorConfig
from echoagent.motion.clip import MotionClip

SEED_BASE = 7_000_000  # held-out clip seeds (the corpus uses small seeds)
START = "<!-- generator-quality:start -->"
END = "<!-- generator-quality:end -->"


@dataclass(frozen=True)
class EvalSpec:
    n_speech: int = 6
    n_music: int = 6
    n_idle: int = 2
    n_turns: int = 12  # clips with cuts (speech / music, then silence) for the stop measures
    confusion_seeds: int = 6  # clips of each confusing kind of speech (the dance detector)
    listening_seeds: int = 8  # streams with a user turn (`echoagent.eval.listening`)
    # Pure-silence streams: one 12 s draw ranged 0.45-1.67 across fine-tunes and seeds,
    # too noisy to compare models on (docs/results.md, round four).
    silence_seeds: int = 8
    turns_seconds: float = 20.0
    seconds: float = 12.0
    action_seeds: int = 20
    action_lead_steps: int = 4  # speech before the action is sent (~1.07 s)
    actions: tuple[str, ...] | None = None  # None: the 12 built-ins + the held-out gestures
    temperature: float = 0.8
    top_k: int = 0
    # Shifts every generation seed (not the clips): another draw of the same report, for
    # the noise band of a comparison (docs/benchmarks.md, issue 19 item 2).
    sampling_seed: int = 0
    exemplar_strength: float = GeneratorConfig.exemplar_strength
    exemplar_guidance: float = GeneratorConfig.exemplar_guidance
    # The temperature quiet stretches fall to (GeneratorConfig.quiet_temperature); set it
    # to `temperature` for the report of before round four (the same draw everywhere).
    quiet_temperature: float = GeneratorConfig.quiet_temperature
    # The pose low-pass (GeneratorConfig.smoothing_hz, off by default); 6.5 is round five's
    # measured setting.
    smoothing_hz: float = GeneratorConfig.smoothing_hz
    workers: int = 2


@dataclass
class HeldOut:
    kind: str
    audio: np.ndarray
    motion: MotionClip
    meta: dict[str, Any]


def heldout_clips(spec: EvalSpec) -> list[HeldOut]:
    from echoagent.corpus import generate_clip

    out = []
    for kind, n in (("speech", spec.n_speech), ("music", spec.n_music), ("idle", spec.n_idle)):
        for i in range(n):
            c = generate_clip(kind, SEED_BASE + 1000 * len(out) + i, seconds=spec.seconds)
            steps = c.motion.num_frames // 8
            out.append(HeldOut(kind, c.audio[: steps * SAMPLES_PER_STEP],
                               c.motion.slice(0, steps * 8), dict(c.meta)))
    return out


def causal_reference(held: list[HeldOut], seconds: float) -> list[np.ndarray | None]:
    """The held-out speech clips' joint positions with causal gestures (each phrase's
    arms rise once it is heard, `generate_clip`'s ``causal_gestures``): the best a
    generator that cannot hear ahead can do. Same seeds and audio; None for other kinds."""
    from echoagent.corpus import generate_clip

    out: list[np.ndarray | None] = []
    for h in held:
        if h.kind != "speech":
            out.append(None)
            continue
        c = generate_clip("speech", int(h.meta["seed"]), seconds=seconds, causal_gestures=True)
        if not np.array_equal(c.audio[: h.audio.size], h.audio):
            raise RuntimeError(f"causal reference of speech clip {h.meta['seed']} is not "
                               "the same clip")
        out.append(_positions(c.motion.slice(0, h.motion.num_frames)))
    return out


# --- running a model ------------------------------------------------------------------


def generate(
    engine: Any, audio: np.ndarray, seed: int, spec: EvalSpec,
    controls: Callable[[int], Control | None] | None = None,
) -> MotionClip:
    """Stream ``audio`` through one fresh session; the concatenated motion."""
    return generate_many(engine, [audio], [seed], spec, [controls])[0]


def generate_many(
    engine: Any, audios: list[np.ndarray], seeds: list[int], spec: EvalSpec,
    controls: list[Callable[[int], Control | None] | None] | None = None,
    batch: int = 24,
) -> list[MotionClip]:
    """Stream several audios through fresh sessions, stepped as batches."""
    out: list[MotionClip] = []
    ctls = controls or [None] * len(audios)
    for lo in range(0, len(audios), batch):
        idx = list(range(lo, min(lo + batch, len(audios))))
        states = [engine.new_session(GeneratorConfig(
            seed=seeds[i] + spec.sampling_seed * 1_000_003, temperature=spec.temperature,
            top_k=spec.top_k, face=False,
            exemplar_strength=spec.exemplar_strength,
            exemplar_guidance=spec.exemplar_guidance, quiet_temperature=spec.quiet_temperature,
            smoothing_hz=spec.smoothing_hz))
            for i in idx]
        steps = [audios[i].reshape(-1, SAMPLES_PER_STEP) for i in idx]
        chunks: list[list[MotionClip]] = [[] for _ in idx]
        for t in range(max(len(x) for x in steps)):
            live = [j for j in range(len(idx)) if t < len(steps[j])]
            c = [ctls[idx[j]](t) if ctls[idx[j]] else None for j in live]  # type: ignore[misc]
            res = engine.step_batch([states[j] for j in live], [steps[j][t] for j in live], c)
            for j, r in zip(live, res, strict=True):
                chunks[j].append(r.to_clip())
        out.extend(MotionClip.concat(c) for c in chunks)
    return out


def reconstruct(engine: Any, clip: MotionClip) -> MotionClip:
    """The tokenizer's round trip of a clip (features -> codes -> features -> poses)."""
    import torch

    from echoagent.motion.features import clip_start_state, clip_to_features, features_to_clip

    mt = engine.motion_tokenizer
    feats = torch.from_numpy(clip_to_features(clip))[None]
    with torch.no_grad():
        rec = mt.decode(mt.encode(feats))[0].numpy()
    pos, heading = clip_start_state(clip)
    return features_to_clip(rec, pos, heading)


def mean_pose_clip(clips: list[MotionClip], like: MotionClip) -> MotionClip:
    """The static mean pose (sign-aligned quaternion average) for as long as ``like``."""
    rot = np.concatenate([c.rotations for c in clips]).astype(np.float64)
    ref = rot[:1]
    rot = rot * np.where(np.sum(rot * ref, -1, keepdims=True) < 0, -1.0, 1.0)
    mean = rot.mean(0)
    mean /= np.linalg.norm(mean, axis=-1, keepdims=True)
    root = np.concatenate([c.root_pos for c in clips]).mean(0)
    t = like.num_frames
    return MotionClip(np.tile(root, (t, 1)).astype(np.float32),
                      np.tile(mean, (t, 1, 1)).astype(np.float32))


# --- metrics --------------------------------------------------------------------------


def _positions(clip: MotionClip) -> np.ndarray:
    from echoagent.motion.fk import forward_kinematics

    return np.asarray(forward_kinematics(clip.root_pos, clip.rotations), dtype=np.float64)


def _nanmean(xs: list[float]) -> float:
    v = [x for x in xs if x == x]
    return float(np.mean(v)) if v else float("nan")


def score_row(gen: list[MotionClip], held: list[HeldOut], gt_pos: list[np.ndarray]
              ) -> dict[str, float]:
    from echoagent.eval import (
        beat_align_dance,
        beat_align_gesture,
        fid_g,
        fid_k,
        idleness,
        l1_diversity,
    )
    from echoagent.eval.metrics import silent_frames

    pos = [_positions(c) for c in gen]
    row: dict[str, float] = {
        "fid_k": fid_k(pos, gt_pos),
        "fid_g": fid_g(pos, gt_pos),
        "diversity": _nanmean([l1_diversity(p) for p in pos]),
    }
    ba_g, ba_d, ba_d_shift, pauses, speech_speed, idle_speed = [], [], [], [], [], []
    for p, h in zip(pos, held, strict=True):
        if h.kind == "idle":
            idle_speed.append(idleness(p))
        if h.kind == "speech":
            ba_g.append(beat_align_gesture(p, h.meta.get("onset_times", [])))
            speech_speed.append(idleness(p))
            quiet = silent_frames(h.audio, SAMPLE_RATE, p.shape[0])
            if quiet.any() and (~quiet).any():
                pauses.append(idleness(p, mask=quiet) / max(idleness(p, mask=~quiet), 1e-9))
        elif h.kind == "music":
            beats = np.asarray(h.meta.get("beat_times", []), dtype=np.float64)
            ba_d.append(beat_align_dance(p, beats))
            if beats.size > 1:
                half = 0.5 * float(np.median(np.diff(beats)))
                ba_d_shift.append(beat_align_dance(p, beats + half))
    row.update({
        "ba_g": _nanmean(ba_g), "ba_d": _nanmean(ba_d), "ba_d_shifted": _nanmean(ba_d_shift),
        "speech_speed": _nanmean(speech_speed), "idle_speed": _nanmean(idle_speed),
        "pause_speech_ratio": _nanmean(pauses),
    })
    row["idle_speech_ratio"] = row["idle_speed"] / max(row["speech_speed"], 1e-9)
    return row


def silence_ratio(engine: Any, spec: EvalSpec, speech_speed: float) -> float:
    """Mean joint speed on pure-silence streams (``spec.silence_seeds`` sampling seeds)
    over the speed while speaking."""
    from echoagent.eval import idleness

    silent = np.zeros(int(spec.seconds / 0.2666667) * SAMPLES_PER_STEP, dtype=np.float32)
    seeds = list(range(1, spec.silence_seeds + 1))  # seed 1 alone was the old measure
    clips = generate_many(engine, [silent] * len(seeds), seeds, spec)
    speed = float(np.mean([idleness(_positions(c)) for c in clips]))
    return speed / max(speech_speed, 1e-9)


# --- actions --------------------------------------------------------------------------


def action_names(spec: EvalSpec) -> tuple[str, ...]:
    if spec.actions is not None:
        return spec.actions
    from echoagent.corpus import BUILTIN_ACTIONS
    from echoagent.corpus.clips import HELD_OUT_GESTURES

    return (*BUILTIN_ACTIONS, *HELD_OUT_GESTURES)


def action_adherence(engine: Any, spec: EvalSpec) -> dict[str, dict[str, float]]:
    """Per action: detection rate with the exemplar sent, and without (same streams)."""
    from echoagent.corpus import ACTION_FAMILIES, generate_clip
    from echoagent.eval.actions import DEFAULT_WINDOWS, detect_action
    from echoagent.motion.exemplars import load_exemplar

    names = action_names(spec)
    lead = spec.action_lead_steps
    longest = max(DEFAULT_WINDOWS.get(a, 3.0) for a in names)
    n_steps = lead + int(math.ceil(longest / 0.2666667)) + 1
    audios = []
    for seed in range(spec.action_seeds):
        c = generate_clip("speech", SEED_BASE + 500_000 + seed,
                          seconds=n_steps * 0.2666667 + 0.5)
        audios.append(c.audio[: n_steps * SAMPLES_PER_STEP])
    start = lead * 8
    exemplars = {a: engine.encode_exemplar(a, load_exemplar(f"builtin:{a}")) for a in names}

    def controller(action: str) -> Callable[[int], Control | None]:
        ex = exemplars[action]
        posture = ACTION_FAMILIES[action].kind == "posture"
        hold = int(math.ceil(len(ex.tokens) / 2))  # 2 latents per step

        def ctl(i: int) -> Control | None:
            on = i >= lead and (posture or i < lead + hold)
            return Control(exemplar=ex) if on else None

        return ctl

    seeds = list(range(spec.action_seeds))
    results: list[tuple[str | None, int, dict[str, bool]]] = []
    for action in (*names, None):
        ctls = [controller(action) if action is not None else None for _ in seeds]
        clips = generate_many(engine, audios, seeds, spec, ctls)  # type: ignore[arg-type]
        targets = names if action is None else (action,)
        for seed, clip in zip(seeds, clips, strict=True):
            results.append((action, seed, {a: bool(detect_action(a, clip, start_frame=start))
                                           for a in targets}))
    out: dict[str, dict[str, float]] = {a: {"with": 0.0, "without": 0.0} for a in names}
    for action, _, hits in results:
        for a, hit in hits.items():
            out[a]["with" if action is not None else "without"] += hit / spec.action_seeds
    return out


# --- the report -----------------------------------------------------------------------


@dataclass
class QualityReport:
    rows: dict[str, dict[str, float]]
    silence_stream_ratio: dict[str, float]
    actions: dict[str, dict[str, dict[str, float]]]
    spec: EvalSpec
    seconds: float
    command: str
    notes: list[str] = field(default_factory=list)
    domains: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    stops: dict[str, dict[str, dict[str, float]]] = field(default_factory=dict)
    dancing: dict[str, dict[str, float]] = field(default_factory=dict)
    listening: dict[str, dict[str, dict[str, float]]] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"rows": self.rows, "silence_stream_ratio": self.silence_stream_ratio,
                "actions": self.actions, "spec": self.spec.__dict__, "seconds": self.seconds,
                "command": self.command, "notes": self.notes,
                "domains": {m: {k: {r: vars(v) for r, v in rows.items()}
                                for k, rows in d.items()} for m, d in self.domains.items()},
                "stops": self.stops, "dancing": self.dancing, "listening": self.listening}

    def markdown(self) -> str:
        def f(x: float, nd: int = 3) -> str:
            return "–" if x != x else f"{x:.{nd}f}"

        lines = [
            "## Generator quality (Table 2 shape)", "",
            f"Command: `{self.command}` ({self.seconds / 60:.1f} min on this machine).", "",
            f"Held out: {self.spec.n_speech} speech, {self.spec.n_music} music and "
            f"{self.spec.n_idle} idle clips of {self.spec.seconds:g} s generated with seeds "
            f"never used by the corpus; sampling temperature {self.spec.temperature}, "
            f"exemplar guidance {self.spec.exemplar_guidance:g}. "
            "FID vs. the ground truth of the same clips; BA as raw scores in [0, 1] "
            "(the paper prints x10).", "",
            "| method | FID_k ↓ | FID_g ↓ | Diversity | BA_G ↑ | BA_D ↑ | BA_D, beats shifted "
            "half a beat | joint speed: idle clips / speech clips | joint speed: speech "
            "pauses / speaking |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for name, r in self.rows.items():
            lines.append(
                f"| {name} | {f(r['fid_k'], 2)} | {f(r['fid_g'], 2)} | {f(r['diversity'], 2)} "
                f"| {f(r['ba_g'])} | {f(r['ba_d'])} | {f(r['ba_d_shifted'])} "
                f"| {f(r['idle_speech_ratio'], 2)} | {f(r['pause_speech_ratio'], 2)} |")
        if self.silence_stream_ratio:
            lines += ["", f"Pure-silence streams ({self.spec.silence_seeds} of "
                      f"{self.spec.seconds:g} s of zeros) mean joint speed / speed while "
                      "speaking: " + ", ".join(f"{k}: {v:.2f}" for k, v in
                                                self.silence_stream_ratio.items()) + "."]
        for model, per_kind in self.domains.items():
            lines += ["", f"Per domain, {model} against the ground truth of the same clips "
                      "(joint speed of the body joints; wrist height above the hips and in "
                      "front of the chest; hip bounce = std of the hips' height; jolts = "
                      "frames over the domain's ground-truth p99 acceleration):", "",
                      "| domain | FID_k ↓ | FID_g ↓ | joint speed cm/s (GT) | wrist height cm "
                      "(GT) | wrist forward cm (GT) | hip bounce cm (GT) | jolts (GT) |",
                      "|---|---|---|---|---|---|---|---|"]
            causal_rows = []
            for kind, rows in per_kind.items():
                m, g = rows["model"], rows["ground truth"]
                lines.append(
                    f"| {kind} | {f(m.fid_k, 2)} | {f(m.fid_g, 2)} | {f(m.speed_cm_s, 1)} "
                    f"({f(g.speed_cm_s, 1)}) | {f(m.wrist_height_cm, 1)} ({f(g.wrist_height_cm, 1)}) "
                    f"| {f(m.wrist_forward_cm, 1)} ({f(g.wrist_forward_cm, 1)}) "
                    f"| {f(m.hip_bounce_cm, 2)} ({f(g.hip_bounce_cm, 2)}) "
                    f"| {m.jolt_share:.1%} ({g.jolt_share:.1%}) |")
                c = rows.get("causal ground truth")
                if c is not None:
                    causal_rows.append(
                        f"{kind}: {c.speed_cm_s:.1f} cm/s, wrists {c.wrist_height_cm:.1f} cm "
                        f"above the hips and {c.wrist_forward_cm:.1f} cm in front")
            if causal_rows:
                lines += ["", "The same clips with causal gestures (each phrase's arms rise "
                          "once it is heard: the best a generator that cannot hear ahead "
                          "can do): " + "; ".join(causal_rows) + "."]
        for model, stops in self.stops.items():
            lines += ["", f"Clean stops, {model}: held-out `turns` clips ({self.spec.n_turns} "
                      f"x {self.spec.turns_seconds:g} s), every cut followed by >= 1 s of "
                      "silence; largest body-joint acceleration in the second after the cut "
                      "against the ground truth's 99th percentile; time until the smoothed "
                      "speed is at idle level:", "",
                      "| cut | stops | under GT p99 | peak acceleration median (m/s²) | "
                      "GT p99 | time to idle, median (s) | idle within 0.6 s |",
                      "|---|---|---|---|---|---|---|"]
            for name, r in stops.items():
                lines.append(f"| {name} | {r['stops']:.0f} | {r['under_gt_p99']:.0%} | "
                             f"{r['peak_acc_median']:.1f} | {r['gt_p99']:.1f} | "
                             f"{r['idle_s_median']:.2f} | {r['idle_within_0_6']:.0%} |")
        if self.dancing:
            cols = max((list(r) for r in self.dancing.values()), key=len)
            lines += ["", "Domain confusion: share of clips the dance detector "
                      "(`echoagent.eval.dance`: lower-body speed and the hips' bounce at a "
                      "dance tempo) calls dancing; held-out music and speech clips, and "
                      f"{self.spec.confusion_seeds} clips of each confusing kind of speech:", "",
                      "| method | " + " | ".join(cols) + " |", "|---|" + "---|" * len(cols)]
            for name, r in self.dancing.items():
                lines.append(f"| {name} | " + " | ".join(
                    f"{r[c]:.0%}" if c in r else "–" for c in cols) + " |")
        for model, rows in self.listening.items():
            lines += ["", f"Listening, {model} ({self.spec.listening_seeds} streams: the "
                      "avatar speaks, the user talks while the client sends the `listen` "
                      "exemplar, the avatar speaks again; `echoagent.eval.listening`; the "
                      "first second of each stretch left out):", "",
                      "| stretch | nods per 4 s | wrist speed cm/s |", "|---|---|---|"]
            for name, r in rows.items():
                lines.append(f"| {name} | {r['nods_per_4s']:.2f} | {r['wrist_cm_s']:.1f} |")
        from echoagent.corpus.clips import HELD_OUT_GESTURES

        for model, acts in self.actions.items():
            lines += ["", f"`send_action` adherence, {model} ({self.spec.action_seeds} seeds; "
                      "detector hit rate in the action's window from the moment it is sent, "
                      "with the exemplar vs. the same streams without it):", "",
                      "| action | with exemplar | without |", "|---|---|---|"]
            for a, v in acts.items():
                tag = (" (the example plugin's action; held out of training unless the "
                       "corpus includes it)" if a == "wave" else
                       " (held out of training)" if a in HELD_OUT_GESTURES else "")
                lines.append(f"| {a}{tag} | {v['with']:.0%} | {v['without']:.0%} |")
        if self.notes:
            lines += ["", *[f"- {n}" for n in self.notes]]
        return "\n".join(lines)


def run_quality(
    models: dict[str, Any], spec: EvalSpec, command: str = "", action_models: tuple[str, ...]
    = (), progress: Callable[[str], None] | None = None,
) -> QualityReport:
    """Score every model (engines by row name) on the same held-out clips."""
    say = progress or (lambda m: None)
    t0 = time.perf_counter()
    held = heldout_clips(spec)
    gt = [h.motion for h in held]
    gt_pos = [_positions(c) for c in gt]
    rows: dict[str, dict[str, float]] = {"ground truth": score_row(gt, held, gt_pos)}
    first = next(iter(models.values()))
    say("tokenizer reconstruction ...")
    rows["tokenizer reconstruction (ceiling)"] = score_row(
        [reconstruct(first, c) for c in gt], held, gt_pos)
    from echoagent.eval.dance import confusion_rows
    from echoagent.eval.domains import domain_rows, heldout_turns, stop_rows

    causal_pos = causal_reference(held, spec.seconds)
    turns = heldout_turns(spec.n_turns, spec.turns_seconds, SEED_BASE + 800_000)
    turns_gt = [_positions(m) for _a, m, _meta in turns]
    ratio: dict[str, float] = {}
    domains: dict[str, dict[str, dict[str, Any]]] = {}
    stops: dict[str, dict[str, dict[str, float]]] = {}
    from echoagent.eval.dance import is_dancing

    dancing: dict[str, dict[str, float]] = {"ground truth": {
        "music": float(np.mean([is_dancing(p) for p, h in zip(gt_pos, held, strict=True) if h.kind == "music"])),
        "speech": float(np.mean([is_dancing(p) for p, h in zip(gt_pos, held, strict=True) if h.kind == "speech"])),
    }}
    for name, engine in models.items():
        say(f"generating with {name} ...")
        gen = generate_many(engine, [h.audio for h in held], list(range(len(held))), spec)
        rows[name] = score_row(gen, held, gt_pos)
        ratio[name] = silence_ratio(engine, spec, rows[name]["speech_speed"])
        domains[name] = domain_rows([_positions(c) for c in gen], gt_pos, [h.kind for h in held],
                                    {"causal ground truth": causal_pos})
        if turns:
            gen_turns = generate_many(engine, [a for a, _m, _meta in turns],
                                      list(range(len(turns))), spec)
            metas = [meta for _a, _m, meta in turns]
            stops[name] = stop_rows([_positions(c) for c in gen_turns], turns_gt, metas,
                                    rows["ground truth"]["idle_speed"])
            if spec.listening_seeds:  # a speech cut as a barge-in: the user talks after it
                from echoagent.eval.listening import barge_in_controls

                heard = generate_many(engine, [a for a, _m, _meta in turns],
                                      list(range(len(turns))), spec,
                                      barge_in_controls(engine, metas))  # type: ignore[arg-type]
                listened = stop_rows([_positions(c) for c in heard], turns_gt, metas,
                                     rows["ground truth"]["idle_speed"])
                stops[f"{name}, the listen exemplar after speech cuts"] = {
                    k: v for k, v in listened.items() if k.startswith("speech")}
        if spec.confusion_seeds:
            def made(audios: list[np.ndarray], engine: Any = engine) -> list[np.ndarray]:
                n = SAMPLES_PER_STEP * (min(a.size for a in audios) // SAMPLES_PER_STEP)
                clips = generate_many(engine, [a[:n] for a in audios], list(range(len(audios))), spec)
                return [_positions(c) for c in clips]

            gen_pos = [_positions(c) for c in gen]
            dancing[name] = confusion_rows(
                made, [p for p, h in zip(gen_pos, held, strict=True) if h.kind == "music"],
                [p for p, h in zip(gen_pos, held, strict=True) if h.kind == "speech"],
                spec.seconds, spec.confusion_seeds)
    rows["baseline: static mean pose"] = score_row([mean_pose_clip(gt, c) for c in gt], held,
                                                   gt_pos)
    shuffled = []
    for i, h in enumerate(held):  # the next clip of the same kind: real motion, wrong audio
        same = [j for j, o in enumerate(held) if o.kind == h.kind and j != i]
        src = gt[same[0]] if same else gt[i]
        n = min(src.num_frames, h.motion.num_frames)
        shuffled.append(src.slice(0, n))
    held_cut = [HeldOut(h.kind, h.audio[: c.num_frames * SAMPLES_PER_FRAME], c, h.meta) for h, c in
                zip(held, shuffled, strict=True)]
    rows["baseline: real clip, wrong audio"] = score_row(shuffled, held_cut, gt_pos)
    acts = {}
    listening: dict[str, dict[str, dict[str, float]]] = {}
    for name in action_models:
        say(f"send_action adherence with {name} ...")
        acts[name] = action_adherence(models[name], spec)
        if spec.listening_seeds:
            from echoagent.eval.listening import listening_rows

            say(f"listening with {name} ...")
            listening[name] = listening_rows(models[name], generate_many, spec,
                                             spec.listening_seeds)
    return QualityReport(rows, ratio, acts, spec, time.perf_counter() - t0, command,
                         domains=domains, stops=stops, dancing=dancing, listening=listening)


def write_section(path: Path, markdown: str) -> None:
    """Replace (or append) the generator section of ``path``, leaving the rest alone."""
    text = path.read_text() if path.exists() else "# Results\n"
    block = f"{START}\n{markdown}\n{END}"
    if START in text and END in text:
        a, b = text.index(START), text.index(END) + len(END)
        text = text[:a] + block + text[b:]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def spec_from_args(args: argparse.Namespace) -> EvalSpec:
    """The report's `EvalSpec` from `main`'s parsed flags; ValueError names a bad one."""
    spec = EvalSpec() if not args.quick else EvalSpec(n_speech=2, n_music=2, n_idle=1,
                                                       n_turns=2, confusion_seeds=2, seconds=8.0,
                                                       listening_seeds=2, silence_seeds=2,
                                                       action_seeds=4)
    spec = replace(spec, temperature=args.temperature, sampling_seed=args.sampling_seed,
                   exemplar_strength=args.exemplar_strength,
                   exemplar_guidance=args.exemplar_guidance,
                   quiet_temperature=args.quiet_temperature, smoothing_hz=args.smoothing_hz)
    for flag, value, name in (("--confusion-clips", args.confusion_clips, "confusion_seeds"),
                              ("--turns-clips", args.turns_clips, "n_turns"),
                              ("--listening-clips", args.listening_clips, "listening_seeds")):
        if value is not None:
            if value < 0:
                raise ValueError(f"{flag} must be >= 0")
            spec = replace(spec, **{name: value})
    if args.heldout_clips is not None:
        n = args.heldout_clips
        if n < 1:
            raise ValueError("--heldout-clips must be >= 1")
        spec = replace(spec, n_speech=n, n_music=n, n_idle=max(1, n // 3))
    return spec


def main(argv: list[str] | None = None) -> int:
    import torch

    from echoagent.errors import WeightsError
    from echoagent.generator.local import build_engine

    ap = argparse.ArgumentParser(prog="python -m echoagent.eval.generator")
    ap.add_argument("--weights", default=None, help="weights dir (default: shipped)")
    ap.add_argument("--lm-dir", default=None, help="the main LM's dir (default: --weights)")
    ap.add_argument("--lm-name", default="generator",
                    help="the main LM's file name without .pt (e.g. generator_onset)")
    ap.add_argument("--variants", default="runs/generator-variants",
                    help="dir with generator_nocorrupt.pt (--variant tiny-nocorrupt)")
    ap.add_argument("--out", default=None, help="markdown file to update (docs/results.md)")
    ap.add_argument("--json", default=None)
    ap.add_argument("--quick", action="store_true", help="fewer clips and seeds")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--reference", action="store_true",
                    help="the engine's reference path (the old kernels and sampler): A/B of "
                         "the fast path's quality on the same seeds")
    ap.add_argument("--sampling-seed", type=int, default=0,
                    help="another draw of the same report (generation seeds shifted)")
    ap.add_argument("--temperature", type=float, default=EvalSpec.temperature)
    ap.add_argument("--exemplar-strength", type=float, default=EvalSpec.exemplar_strength)
    ap.add_argument("--exemplar-guidance", type=float, default=EvalSpec.exemplar_guidance)
    ap.add_argument("--quiet-temperature", type=float, default=EvalSpec.quiet_temperature,
                    help="the temperature of quiet stretches (default: the config's; "
                         "--temperature's value turns it off, as before round four)")
    ap.add_argument("--smoothing-hz", type=float, default=EvalSpec.smoothing_hz,
                    help="cutoff of the pose low-pass (default: the config's, off; "
                         "round five measured 6.5)")
    ap.add_argument("--confusion-clips", type=int, default=None,
                    help="clips of each confusing kind of speech for the dance detector "
                         f"(default {EvalSpec.confusion_seeds}; 20 or more resolve 5 %%)")
    ap.add_argument("--listening-clips", type=int, default=None,
                    help="streams with a user turn for the listening measure (default: "
                         f"{EvalSpec.listening_seeds}; 0 skips it)")
    ap.add_argument("--turns-clips", type=int, default=None,
                    help="held-out `turns` clips for the clean-stop measures "
                         f"(default {EvalSpec.n_turns}: about 10 speech and 3 music cuts)")
    ap.add_argument("--heldout-clips", type=int, default=None,
                    help=f"held-out speech and music clips each, and a third as many idle "
                         f"(default {EvalSpec.n_speech}; on 6, one model's music FID_k moved "
                         "from 45 to 74 between two draws: 24 for comparing models)")
    args = ap.parse_args(argv)
    torch.set_num_threads(args.threads)
    try:
        spec = spec_from_args(args)
    except ValueError as err:
        ap.error(str(err))
    command = "python -m echoagent.eval.generator " + " ".join(argv or sys.argv[1:])
    models = {"ours (tiny, parallel pattern, hierarchical corruption)":
              build_engine(args.weights, lm_dir=args.lm_dir, lm_name=args.lm_name,
                           reference=args.reference)}
    for file, label in (("generator_nocorrupt", "ours, no corruption"),):
        try:
            models[label] = build_engine(args.weights, lm_dir=args.variants, lm_name=file,
                                         reference=args.reference)
        except WeightsError:
            continue
    report = run_quality(models, spec, command.strip(), action_models=(next(iter(models)),),
                         progress=lambda m: print(m, flush=True))
    md = report.markdown()
    print(md)
    if args.out:
        write_section(Path(args.out), md)
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(report.to_dict(), indent=2, default=str) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
