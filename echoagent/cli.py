"""The `echoagent` command line. Each command is a thin shell over one library call;
library errors become a message and an exit code (2 for usage errors).

This is the only module that wires the parts together. Heavy imports (torch, the model)
happen inside the commands that need them, so `echoagent --help` stays fast.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, get_args

import typer

import echoagent
from echoagent.constants import PatternName
from echoagent.training.recipes import STAGE_RECIPES, variants_help  # plain data, no torch

if TYPE_CHECKING:
    from collections.abc import Awaitable, Callable

    from rich.console import Console

app = typer.Typer(
    name="echoagent",
    help="Turn any voice agent into a live 3D avatar.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


def _fail(message: str, code: int = 2) -> typer.Exit:
    typer.secho(f"error: {message}", err=True, fg=typer.colors.RED)
    return typer.Exit(code)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"echoagent {echoagent.__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Show the version.")
    ] = False,
) -> None:
    """echoagent: a voice agent's audio in, time-aligned avatar motion out."""


# --- tools (echoagent.tools) ----------------------------------------------------------
tools_app = typer.Typer(help="The tools the agent's LLM can call, and the actions they offer.")
app.add_typer(tools_app, name="tools")


def _tools_registry() -> echoagent.tools.ToolRegistry:
    """The default registry; plugin warnings go to stderr as one line each."""
    import warnings

    from echoagent.tools import default_registry

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        registry = default_registry()
    for message in registry.warnings:
        typer.secho(f"warning: {message}", err=True, fg=typer.colors.YELLOW)
    return registry


@tools_app.command("list")
def tools_list() -> None:
    """List the tools and actions: name, kind (tool, gesture or posture), source plugin."""
    from rich.console import Console
    from rich.table import Table

    registry = _tools_registry()
    table = Table("name", "kind", "plugin", "description")
    for spec in registry:
        table.add_row(spec.name, "tool", spec.plugin, spec.description.split(". ")[0])
    for action in registry.actions:
        table.add_row(action.name, action.kind, action.plugin, action.description)
    Console(width=160).print(table)


@tools_app.command("export")
def tools_export(
    format: Annotated[
        str,
        typer.Option(
            "--format",
            "-f",
            help="openai-realtime | openai-chat | openai-responses | elevenlabs | anthropic | mcp",
        ),
    ],
    out: Annotated[
        str | None, typer.Option("--out", "-o", help="Write to this file instead of stdout.")
    ] = None,
) -> None:
    """Print (or write) every tool in one provider's format, ready to paste."""
    from pathlib import Path

    from echoagent.tools import EXPORT_FORMATS, export_json

    if format not in EXPORT_FORMATS:
        raise _fail(f"unknown format {format!r}; choose one of: {', '.join(EXPORT_FORMATS)}")
    text = export_json(format, _tools_registry())
    if out is None:
        typer.echo(text, nl=False)
    else:
        Path(out).write_text(text, encoding="utf-8")
        typer.echo(f"wrote {out}", err=True)


@tools_app.command("call")
def tools_call(
    name: Annotated[str, typer.Argument(help="Tool name, e.g. send_action.")],
    arguments: Annotated[
        str, typer.Argument(help='Arguments as JSON text, e.g. \'{"action": "thinking"}\'.')
    ] = "{}",
    timeout: Annotated[float, typer.Option(help="Handler timeout in seconds.")] = 10.0,
) -> None:
    """Dispatch one call against a headless avatar; print what the agent would get back.

    The output is exactly the result text sent to the agent. Exit code 1 means it is an
    error result; 2 means the tool does not exist."""
    from echoagent.events import ToolCall
    from echoagent.tools import HeadlessAvatar, ToolContext, dispatch_sync

    registry = _tools_registry()
    if name not in registry:
        raise _fail(f"unknown tool {name!r}; available: {', '.join(registry.names())}")
    context = ToolContext(avatar=HeadlessAvatar(registry.actions))
    call = ToolCall(call_id="cli", name=name, arguments=arguments)
    result = dispatch_sync(registry, call, context=context, timeout=timeout)
    typer.echo(result.content)
    if not result.ok:
        raise typer.Exit(1)


# --- corpus (echoagent.corpus) --------------------------------------------------------
corpus_app = typer.Typer(help="The procedural training corpus of paired audio and motion.")
app.add_typer(corpus_app, name="corpus")


@corpus_app.command("build")
def corpus_build(
    hours: Annotated[float, typer.Option("--hours", help="How many hours of clips.")],
    out: Annotated[str, typer.Option("--out", "-o", help="Output directory.")],
    seed: Annotated[int, typer.Option("--seed", help="Corpus seed.")] = 0,
    workers: Annotated[int, typer.Option("--workers", help="Worker processes.")] = 1,
    include_wave: Annotated[
        bool, typer.Option("--include-wave", help="Do not hold out the 'wave' action.")
    ] = False,
    include_listen: Annotated[
        bool, typer.Option("--include-listen", help="Add the 'listen' family (nods while "
                           "the user talks; held out by default, like 'wave').")
    ] = False,
    mix: Annotated[
        list[str] | None,
        typer.Option("--mix", help="KIND=SHARE, repeatable: change one kind's share of the "
                     "seconds (the others keep the default's), e.g. --mix turns=0.25."),
    ] = None,
    music_bed: Annotated[
        float, typer.Option("--music-bed", help="Share of speech clips with quiet music "
                            "under the voice (16-26 dB down; the motion stays co-speech).")
    ] = 0.0,
    include: Annotated[
        list[str] | None,
        typer.Option("--include", help="A held-out family to include, repeatable (held out "
                     "by default: wave, listen, hand_to_ear, rolling_hands)."),
    ] = None,
    procedural: Annotated[
        float, typer.Option("--procedural", help="Share of action clips performing a random "
                            "procedural gesture family (proc:<k>), each family in two clips.")
    ] = 0.0,
    causal_gestures: Annotated[
        bool, typer.Option("--causal-gestures", help="Co-speech gestures start once their "
                           "phrase is heard, not 0.25-0.45 s before it.")
    ] = False,
    turn_stretches: Annotated[
        str, typer.Option("--turn-stretches", help="Comma-separated kinds of stretch a turns "
                          "clip strings together (speech, silence, music).")
    ] = "speech,silence,music",
    dance_arm_blend: Annotated[
        float, typer.Option("--dance-arm-blend", help="Beats over which a dance's arm "
                            "pattern crossfades into the next (short: fast whole-arm swings).")
    ] = 0.4,
) -> None:
    """Generate shards + manifest.json of seeded speech, music, idle and action clips."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    from echoagent.corpus import DEFAULT_EXCLUDE, DEFAULT_MIX, build_corpus
    from echoagent.errors import EchoAgentError

    included = set(include or ()) | {n for n, on in (("wave", include_wave),
                                                     ("listen", include_listen)) if on}
    unknown = included - set(DEFAULT_EXCLUDE)
    if unknown:
        raise _fail(f"--include takes a held-out family ({', '.join(DEFAULT_EXCLUDE)}), "
                    f"got {', '.join(sorted(unknown))}")
    exclude = tuple(name for name in DEFAULT_EXCLUDE if name not in included)
    shares = dict(DEFAULT_MIX)
    for item in mix or ():
        kind, sep, value = item.partition("=")
        try:
            shares[kind.strip()] = float(value)
        except ValueError:
            raise _fail(f"--mix takes KIND=SHARE (e.g. turns=0.25), got {item!r}") from None
        if not sep:
            raise _fail(f"--mix takes KIND=SHARE (e.g. turns=0.25), got {item!r}")
    stretches = tuple(k.strip() for k in turn_stretches.split(",") if k.strip())
    with Progress(TextColumn("corpus"), BarColumn(), TextColumn("{task.fields[done]}"),
                  TimeRemainingColumn(), transient=False) as bar:
        task = bar.add_task("build", total=hours * 3600.0, done="")

        def report(done: float, total: float) -> None:
            bar.update(task, completed=done, done=f"{done / 60:.1f}/{total / 60:.1f} min")

        try:
            manifest = build_corpus(out, hours, seed=seed, exclude_actions=exclude,
                                    mix=shares if mix else None, workers=workers,
                                    progress=report, music_bed=music_bed,
                                    procedural=procedural, causal_gestures=causal_gestures,
                                    turn_stretches=stretches,
                                    dance_arm_blend=dance_arm_blend)
        except EchoAgentError as err:
            raise _fail(str(err)) from err
    typer.echo(f"wrote {manifest}")


@corpus_app.command("show")
def corpus_show(corpus_dir: Annotated[str, typer.Argument(help="A built corpus directory.")]) -> None:
    """Counts and seconds per kind, and the shards."""
    from rich.console import Console
    from rich.table import Table

    from echoagent.corpus import read_manifest
    from echoagent.errors import EchoAgentError

    try:
        m = read_manifest(corpus_dir)
    except EchoAgentError as err:
        raise _fail(str(err)) from err
    table = Table("kind", "clips", "seconds")
    for kind, n in m["counts"].items():
        table.add_row(kind, str(n), f"{m['seconds'][kind]:.1f}")
    table.add_row("total", str(m["clips"]), f"{m['total_seconds']:.1f}")
    console = Console()
    console.print(table)
    console.print(f"seed {m['seed']}, {len(m['shards'])} shard(s), held out: "
                  f"{', '.join(m['exclude_actions']) or 'nothing'}")


@corpus_app.command("export-clip")
def corpus_export_clip(
    corpus_dir: Annotated[str, typer.Argument(help="A built corpus directory.")],
    index: Annotated[int, typer.Option("--index", "-i", help="Clip number (0-based).")] = 0,
    out_bvh: Annotated[str | None, typer.Option("--out-bvh", help="Write the motion here.")] = None,
    out_wav: Annotated[str | None, typer.Option("--out-wav", help="Write the audio here.")] = None,
    out_png: Annotated[
        str | None, typer.Option("--out-png", help="Stick-figure preview (needs matplotlib).")
    ] = None,
) -> None:
    """Write one clip's motion (BVH), audio (WAV) and/or a preview PNG, to check by eye."""
    import json

    from echoagent.corpus import load_clip
    from echoagent.errors import EchoAgentError

    try:
        clip = load_clip(corpus_dir, index)
        if out_bvh:
            from echoagent.motion.bvh import write_bvh

            write_bvh(out_bvh, clip.motion)
            typer.echo(f"wrote {out_bvh}")
        if out_wav:
            from echoagent.audio.wav import write_wav
            from echoagent.constants import SAMPLE_RATE

            write_wav(out_wav, clip.audio, SAMPLE_RATE)
            typer.echo(f"wrote {out_wav}")
        if out_png:
            from echoagent.corpus.preview import preview_frames, render_preview

            marks = clip.meta.get("beat_times") or [
                t for t, s in zip(clip.meta.get("syllable_times", []),
                                  clip.meta.get("stressed", []), strict=True) if s]
            render_preview(clip.motion, out_png, audio=clip.audio, marks=marks,
                           frames=preview_frames(clip.meta, clip.motion.num_frames),
                           title=f"clip {index}: {clip.kind} {clip.meta.get('action', '')}"
                                 f"{clip.meta.get('genre', '')}")
            typer.echo(f"wrote {out_png}")
    except EchoAgentError as err:
        raise _fail(str(err)) from err
    summary = {k: v for k, v in clip.meta.items() if not isinstance(v, list)}
    typer.echo(json.dumps(dict(summary, seconds=round(clip.seconds, 3))))


# --- avatar and exports (echoagent.avatar) --------------------------------------------
avatar_app = typer.Typer(help="The default 3D avatar (VRM 1.0) and the test models.")
app.add_typer(avatar_app, name="avatar")


@avatar_app.command("export")
def avatar_export(
    out: Annotated[
        str | None, typer.Argument(help="Where to write it, e.g. default.vrm.")
    ] = None,
    flavour: Annotated[
        str, typer.Option("--flavour", help="vrm1 (VRM 1.0), vrm0 (VRM 0.x), glb (plain glTF) "
                                            "or mixamo (a Mixamo-named A-pose rig).")
    ] = "vrm1",
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
    rebuild: Annotated[
        bool, typer.Option("--rebuild", help="Rebuild the package's shipped default.vrm from "
                                             "the code (developers; needs pygltflib).")
    ] = False,
) -> None:
    """Write the default avatar: a skinned body with 52 ARKit face morphs, made by
    echoagent's own code (licence: see docs/avatar.md). VRM 1.0 is the shipped file."""
    from pathlib import Path

    from echoagent.avatar.vrm import FLAVOURS, ModelOptions, build_model, default_vrm_path

    if flavour not in FLAVOURS:
        raise _fail(f"unknown flavour {flavour!r}; choose one of: {', '.join(FLAVOURS)}")
    if rebuild:
        if out is not None or flavour != "vrm1":
            raise _fail("--rebuild rewrites the shipped default.vrm; give no path or --flavour")
        target = default_vrm_path()
    elif out is None:
        raise _fail("give the file to write, e.g. `echoagent avatar export default.vrm`")
    else:
        target = Path(out)
        if target.exists() and not force:
            raise _fail(f"{target} exists; pass --force to overwrite it")
    try:
        if flavour == "vrm1" and not rebuild:
            data = default_vrm_path().read_bytes()  # what build_model() makes (a test checks)
        else:
            data = build_model(ModelOptions(flavour=flavour))  # type: ignore[arg-type]
    except ModuleNotFoundError as err:
        if err.name != "pygltflib":
            raise
        raise _fail("building models needs pygltflib: pip install 'echoagent[avatar]'") from None
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    except OSError as err:
        raise _fail(f"cannot write {target}: {err}", code=1) from None
    typer.echo(f"wrote {target} ({len(data) / 1e6:.1f} MB, {flavour})")


@avatar_app.command("fixtures")
def avatar_fixtures(
    out_dir: Annotated[str, typer.Argument(help="Directory to write the test models into.")],
) -> None:
    """Write the test models our code builds (VRM 1.0 and 0.x, Mixamo-named and plain GLB,
    no fingers/expressions, and the broken ones: no humanoid, truncated) for trying a
    loader or renderer. Needs pygltflib."""
    from pathlib import Path

    from echoagent.avatar.fixtures import FIXTURES

    target = Path(out_dir)
    try:
        target.mkdir(parents=True, exist_ok=True)
        for name, build in FIXTURES.items():
            (target / name).write_bytes(build())
            typer.echo(f"wrote {target / name}")
    except ModuleNotFoundError as err:
        if err.name != "pygltflib":
            raise
        raise _fail("building models needs pygltflib: pip install 'echoagent[avatar]'") from None
    except OSError as err:
        raise _fail(f"cannot write to {target}: {err}", code=1) from None


@app.command("export")
def export(
    recording: Annotated[str, typer.Argument(help="A recording directory (what simulate wrote).")],
    format: Annotated[
        str, typer.Option("--format", "-f", help="vrma (VRM Animation), glb (the default avatar "
                                                 "animated) or bvh (the recording's motion.bvh).")
    ],
    out: Annotated[
        str | None, typer.Option("--out", "-o", help="Output file (default: motion.vrma / "
                                                     "motion.glb in the recording).")
    ] = None,
    expressions: Annotated[
        str, typer.Option("--expressions", help="vrma: arkit (the 52 ARKit names, for models "
                                                "with perfect-sync expressions) or presets "
                                                "(VRM presets aa/ih/ou/ee/oh, blink, happy...).")
    ] = "arkit",
    force: Annotated[bool, typer.Option("--force", help="Overwrite an existing file.")] = False,
) -> None:
    """Export a recording for other tools: VRM Animation, glTF binary, or BVH.

    The audio stays in the recording's audio.wav; the exports' key n is at n/30 s, so
    they line up with it from sample 0."""
    from pathlib import Path

    from echoagent.avatar.export import EXPORT_FORMATS, EXPRESSION_SETS, export_recording
    from echoagent.errors import ConfigurationError

    if format not in EXPORT_FORMATS:
        raise _fail(f"unknown format {format!r}; choose one of: {', '.join(EXPORT_FORMATS)}")
    if expressions not in EXPRESSION_SETS:
        raise _fail(f"unknown expressions {expressions!r}; choose one of: "
                    f"{', '.join(EXPRESSION_SETS)}")
    if out is None:
        if format == "bvh":
            raise _fail("the recording's motion.bvh is the BVH export; give --out to copy it")
        base = Path(recording)
        out = str((base.parent if base.is_file() else base) / f"motion.{format}")
    try:
        path = export_recording(recording, format, out, expressions=expressions,  # type: ignore[arg-type]
                                overwrite=force)
    except ConfigurationError as err:
        raise _fail(str(err)) from None
    except OSError as err:
        raise _fail(f"export: {err}", code=1) from None
    typer.echo(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")


# --- eval (echoagent.eval) ------------------------------------------------------------
eval_app = typer.Typer(help="Motion-quality metrics of a recording (echoagent eval --motion "
                       "...), and side-by-side preference pages (echoagent eval compare).")
app.add_typer(eval_app, name="eval")


@eval_app.callback(invoke_without_command=True)
def eval_motion(
    ctx: typer.Context,
    motion: Annotated[
        str | None, typer.Option("--motion", help="Recorded motion (.bvh or .npz).")
    ] = None,
    audio: Annotated[
        str | None, typer.Option("--audio", help="The audio the motion was made from (.wav).")
    ] = None,
    reference: Annotated[
        str | None,
        typer.Option("--reference", help="A directory of real motion (.bvh/.npz) for FID."),
    ] = None,
    action: Annotated[
        list[str] | None,
        typer.Option("--action", help="Check an action was done: NAME@SECONDS (repeatable)."),
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the report as JSON.")] = False,
) -> None:
    """Motion-quality metrics for a recording: FID_k/FID_g (with --reference), BA_D and
    BA_G (with --audio), L1 diversity, idleness, and action adherence (with --action)."""
    if ctx.invoked_subcommand is not None:
        return
    if motion is None:
        raise _fail("echoagent eval needs --motion FILE (or a command: compare)")
    import json
    import math

    from echoagent.errors import EchoAgentError
    from echoagent.eval.report import evaluate_files

    try:
        report = evaluate_files(motion, audio, reference, action)
    except EchoAgentError as err:
        raise _fail(str(err)) from err
    data = report.to_dict()
    if as_json:
        typer.echo(json.dumps(data, indent=2))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table("metric", "value")
    for key, value in data.items():
        if key == "actions":
            for spec, score in value.items():
                verdict = "done" if score >= 0.5 else "NOT done"
                table.add_row(f"action {spec}", f"{score:.2f} ({verdict})")
        elif value is not None:
            shown = f"{value:.4g}" if isinstance(value, float) and math.isfinite(value) else value
            table.add_row(key, str(shown))
    Console(width=100).print(table)


# --- train (echoagent.training) / bench (echoagent.eval.latency) -----------------------
_TRAIN_STAGES = tuple(STAGE_RECIPES)


@app.command("train")
def train(
    stage: Annotated[str, typer.Argument(help=f"{', '.join(_TRAIN_STAGES[:-1])} or "
                                              f"{_TRAIN_STAGES[-1]}.")],
    out: Annotated[
        str,
        typer.Option("--out", help="Weights directory to write (run it with "
                                   "LocalGenerator(weights=OUT) or serve --weights OUT)."),
    ],
    corpus: Annotated[
        str | None, typer.Option("--corpus", help="A corpus built by `echoagent corpus build`.")
    ] = None,
    data: Annotated[
        str | None, typer.Option("--data", help="A directory of paired NAME.bvh + NAME.wav.")
    ] = None,
    joint_map: Annotated[
        str | None,
        typer.Option("--joint-map", help="JSON/YAML file: BVH joint name -> echoagent joint."),
    ] = None,
    steps: Annotated[int | None, typer.Option("--steps", help="Training steps.")] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Continue from the last checkpoint.")
    ] = False,
    seed: Annotated[int, typer.Option("--seed", help="Seed of init and data order.")] = 0,
    batch_size: Annotated[int | None, typer.Option("--batch-size")] = None,
    lr: Annotated[float | None, typer.Option("--lr")] = None,
    variant: Annotated[
        str | None, typer.Option("--variant", help=variants_help())
    ] = None,
    ckpt_dir: Annotated[
        str | None, typer.Option("--ckpt-dir", help="Checkpoints (default OUT/ckpt/STAGE).")
    ] = None,
    ckpt_every: Annotated[int, typer.Option("--ckpt-every")] = 250,
    threads: Annotated[int | None, typer.Option("--threads", help="torch CPU threads.")] = None,
    method: Annotated[
        str, typer.Option("--method", help="align: grpo (group rollouts) or dpo (pairs).")
    ] = "grpo",
    rewards: Annotated[
        str | None, typer.Option("--rewards", help="align: the directory `train reward-*` wrote.")
    ] = None,
    init: Annotated[
        str | None, typer.Option("--init", help="align: the weights to start from (default: shipped).")
    ] = None,
    pairs: Annotated[
        str | None, typer.Option("--pairs", help="align --method dpo: labelled pairs "
                                                 "(echoagent.pairs/1 .npz) instead of rewards.")
    ] = None,
) -> None:
    """Train a model of the reference generator; writes fp16 weights + manifest to OUT
    (checkpoints to OUT/ckpt/STAGE unless --ckpt-dir)."""
    from pathlib import Path

    from echoagent.errors import EchoAgentError

    if stage not in _TRAIN_STAGES:
        raise _fail(f"unknown stage {stage!r}; one of {', '.join(_TRAIN_STAGES)}")
    if corpus is None and data is None and not (stage == "align" and pairs):
        raise _fail("give --corpus DIR (from `echoagent corpus build`) or --data DIR")
    align_only = {"--rewards": rewards, "--init": init, "--pairs": pairs}
    if stage != "align" and (method != "grpo" or any(align_only.values())):
        raise _fail("--method, --rewards, --init and --pairs belong to `train align`")
    from echoagent.training.loop import TrainOptions, run_stage

    options = TrainOptions(
        out=Path(out),
        corpus=Path(corpus) if corpus else None,
        data=Path(data) if data else None,
        joint_map=joint_map,
        steps=steps,
        resume=resume,
        seed=seed,
        batch_size=batch_size,
        lr=lr,
        variant=variant,
        ckpt_dir=Path(ckpt_dir) if ckpt_dir else None,
        ckpt_every=ckpt_every,
        threads=threads,
        extra={"method": method, **{k[2:]: v for k, v in align_only.items() if v}}
        if stage == "align" else {},
    )
    try:
        result = run_stage(stage, options)
    except EchoAgentError as err:
        raise _fail(str(err), code=1) from err
    typer.echo(f"{stage}: {result.steps} steps in {result.seconds:.0f}s")
    for key, value in result.eval.items():
        typer.echo(f"  eval {key}: {value:.4g}")
    for path in result.weights:
        typer.echo(f"  wrote {path}")


# The model shapes of `echoagent.generator.lm.PRESETS` (a test keeps them equal; naming
# them here keeps torch out of `echoagent --help`), and the token patterns.
_BENCH_PRESETS = ("tiny", "paper")
_PATTERNS: tuple[str, ...] = get_args(PatternName)


@app.command("bench")
def bench(
    preset: Annotated[
        str, typer.Option("--preset", help=f"{' or '.join(_BENCH_PRESETS)} (tiny is shipped).")
    ] = "tiny",
    pattern: Annotated[
        str | None, typer.Option("--pattern", help=f"{' or '.join(_PATTERNS)} "
                                                   "(default: the weights').")
    ] = None,
    device: Annotated[str, typer.Option("--device", help="cpu or cuda.")] = "cpu",
    steps: Annotated[int, typer.Option("--steps", help="Measured steps (>= 50 for the table).")] = 60,
    warmup: Annotated[int, typer.Option("--warmup")] = 5,
    sessions: Annotated[
        str, typer.Option("--sessions", help="Comma-separated concurrent session counts.")
    ] = "1,4",
    weights: Annotated[
        str | None,
        typer.Option("--weights", help="A weights directory, or 'random' for random init."),
    ] = None,
    threads: Annotated[
        int, typer.Option("--threads", help="torch CPU threads (1 is fastest for tiny).")
    ] = 1,
    json_out: Annotated[str | None, typer.Option("--json", help="Also write JSON here.")] = None,
    mode: Annotated[
        str, typer.Option("--mode", help="Several sessions: 'batched' (one pass) or 'threads' "
                                         "(one worker thread each).")
    ] = "batched",
    limits: Annotated[
        bool, typer.Option("--limits/--no-limits",
                           help="Also: FLOPs, kernels and matmul bytes per stage against this "
                                "machine's BLAS and copy speed, measured in the same run.")
    ] = True,
    reference: Annotated[
        bool, typer.Option("--reference", help="The old path (whole-history motion "
                                               "decoding, reference LM ops), for A/B runs.")
    ] = False,
    step_frames: Annotated[
        int, typer.Option("--step-frames", help="Frames per step: 8 (266.7 ms) or 4 (133.3 ms).")
    ] = 8,
) -> None:
    """Per-stage latency per 266.7 ms step (the paper's Table 6) on this machine."""
    import json
    from pathlib import Path

    from echoagent.errors import EchoAgentError

    try:
        counts = tuple(int(x) for x in sessions.split(",") if x.strip())
    except ValueError:
        raise _fail(f"--sessions takes numbers like 1,4,8; got {sessions!r}") from None
    if not counts or min(counts) < 1:
        raise _fail("--sessions needs at least one count >= 1")
    if pattern is not None and pattern not in _PATTERNS:
        raise _fail(f"unknown --pattern {pattern!r}; use {' or '.join(_PATTERNS)}")
    if preset not in _BENCH_PRESETS:
        raise _fail(f"unknown --preset {preset!r}; use {' or '.join(_BENCH_PRESETS)}")
    from echoagent.eval.latency import BENCH_MODES

    if mode not in BENCH_MODES:
        raise _fail(f"unknown --mode {mode!r}; use {' or '.join(BENCH_MODES)}")
    if device.startswith("cuda"):
        import torch

        if not torch.cuda.is_available():
            raise _fail("--device cuda: no CUDA GPU is available here", code=1)
    from echoagent.eval.latency import run_bench

    try:
        report = run_bench(preset, pattern=pattern, device=device, steps=steps, warmup=warmup,
                           sessions=counts, weights=weights, threads=threads, mode=mode,
                           limits=limits, reference=reference, step_frames=step_frames)
    except (EchoAgentError, ValueError) as err:
        raise _fail(str(err), code=1) from err
    typer.echo(report.markdown())
    if json_out:
        Path(json_out).write_text(json.dumps(report.to_dict(), indent=2) + "\n")


# --- serve (echoagent.server) ---------------------------------------------------------
@app.command("serve")
def serve(
    host: Annotated[str, typer.Option(help="Address to bind; anything but loopback needs a token.")] = "127.0.0.1",
    port: Annotated[int, typer.Option(help="TCP port (0 picks a free one).")] = 8765,
    token: Annotated[
        str | None, typer.Option(help="Bearer token clients must send (default: $ECHOAGENT_TOKEN).")
    ] = None,
    generator: Annotated[
        str, typer.Option(help="'local' (the shipped reference model) or 'fake' (for tests).")
    ] = "local",
    weights: Annotated[str | None, typer.Option(help="A weights directory for 'local'.")] = None,
    device: Annotated[str, typer.Option(help="Torch device for 'local'.")] = "cpu",
    max_sessions: Annotated[int, typer.Option(help="Concurrent sessions allowed.")] = 64,
    idle_timeout: Annotated[float, typer.Option(help="Seconds before an idle session is closed.")] = 120.0,
    viewer: Annotated[
        int | None,
        typer.Option("--viewer", help="Also serve the live viewer page on this port (loopback)."),
    ] = None,
    allow_origin: Annotated[
        list[str] | None,
        typer.Option("--allow-origin", help="A web page origin (https://app.example) allowed to "
                     "open the websockets; repeatable. Other pages are refused (403)."),
    ] = None,
    certfile: Annotated[
        str | None, typer.Option("--certfile", help="TLS certificate (PEM): serve wss://.")
    ] = None,
    keyfile: Annotated[
        str | None, typer.Option("--keyfile", help="The certificate's private key (PEM).")
    ] = None,
    ray: Annotated[
        bool, typer.Option("--ray", help="Run on Ray Serve: replicas behind one address "
                           "(needs echoagent\\[ray]; docs/deploy.md). --max-sessions is per replica.")
    ] = False,
    replicas: Annotated[int | None, typer.Option(help="--ray: a fixed number of replicas (default 1).")] = None,
    autoscale: Annotated[
        str | None, typer.Option(help="--ray: MIN:MAX replicas, scaled on open connections.")
    ] = None,
    num_gpus: Annotated[float, typer.Option(help="--ray: GPUs per replica (may be fractional; "
                                            "a GPU replica runs on cuda).")] = 0.0,
    num_cpus: Annotated[float, typer.Option(help="--ray: CPUs each replica reserves.")] = 1.0,
    ray_address: Annotated[
        str | None, typer.Option(help="--ray: join this Ray cluster (default: $RAY_ADDRESS, "
                                 "else start a local instance).")
    ] = None,
) -> None:
    """Serve the motion generator over websockets (protocol: docs/protocol.md)."""
    import logging

    import anyio

    from echoagent.errors import EchoAgentError
    from echoagent.server import (
        MotionServer,
        ServerLimits,
        serve_until_signalled,
        server_ssl_context,
        token_from_env,
    )

    if keyfile and not certfile:
        raise _fail("--keyfile goes with --certfile")
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s")
    if ray:
        _serve_ray(host=host, port=port, token=token_from_env(token), generator=generator,
                   weights=weights, device=device, max_sessions=max_sessions,
                   idle_timeout=idle_timeout, replicas=replicas, autoscale=autoscale,
                   num_gpus=num_gpus, num_cpus=num_cpus, address=ray_address, viewer=viewer,
                   allow_origins=tuple(allow_origin or ()), tls=certfile is not None)
        return
    if replicas is not None or autoscale is not None or num_gpus or ray_address is not None:
        raise _fail("--replicas, --autoscale, --num-gpus and --ray-address need --ray")
    if generator == "fake":
        from echoagent.testing import FakeGenerator

        gen: echoagent.MotionGenerator = FakeGenerator(record=False)  # runs for days
    elif generator == "local":
        from echoagent.generator.local import LocalGenerator

        gen = LocalGenerator(weights, device=device, threads=1)  # this process is ours
    else:
        raise _fail(f"unknown generator {generator!r}; use 'local' or 'fake'")
    try:
        if generator == "local":
            gen.load()  # type: ignore[attr-defined]  # load now: fail before listening
        live = None
        if viewer is not None:
            from echoagent.sinks.viewer import LiveViewer
            from echoagent.tap import ViewerTap
            from echoagent.tools import default_registry

            actions = default_registry().actions
            live = LiveViewer("127.0.0.1", viewer, actions=list(actions.names()),
                              allow_origins=allow_origin or ())
            gen = ViewerTap(gen, live, actions)
            live.avatar = gen  # the page's action buttons steer the newest session
        server = MotionServer(
            gen, host=host, port=port, token=token_from_env(token),
            limits=ServerLimits(max_sessions=max_sessions, idle_timeout=idle_timeout),
            allow_origins=allow_origin or (),
            ssl=server_ssl_context(certfile, keyfile) if certfile else None,
        )

        def ready(url: str) -> None:
            typer.echo(f"echoagent motion server on {url} (generator {gen.info.name}); "
                       "Ctrl-C to stop")
            if live is not None:
                typer.echo(f"live viewer on {live.url}")

        async def run() -> None:
            if live is not None:
                await live.start()
            try:
                await serve_until_signalled(server, ready)
            finally:
                if live is not None:
                    await live.close()

        anyio.run(run)
    except EchoAgentError as err:
        raise _fail(str(err)) from err
    except OSError as err:
        raise _fail(f"cannot listen on {host}:{port}: {err}", 1) from err


def _serve_ray(*, host: str, port: int, token: str | None, generator: str,
               weights: str | None, device: str, max_sessions: int, idle_timeout: float,
               replicas: int | None, autoscale: str | None, num_gpus: float, num_cpus: float,
               address: str | None, viewer: int | None, allow_origins: tuple[str, ...] = (),
               tls: bool = False) -> None:
    """``echoagent serve --ray``: the motion server as a Ray Serve application."""
    from echoagent.errors import EchoAgentError

    if tls:
        raise _fail("--certfile does not go with --ray: terminate TLS in front of Ray Serve's "
                    "proxy (docs/deploy.md, docs/security.md)")
    if viewer is not None:
        raise _fail("--viewer taps one process's sessions; it does not work with --ray")
    if replicas is not None and autoscale is not None:
        raise _fail("pass --replicas N or --autoscale MIN:MAX, not both")
    try:
        from echoagent import serve_ray
    except ImportError as err:
        raise _fail(f"--ray needs Ray Serve: pip install 'echoagent[ray]' ({err})", 1) from err
    try:
        config = serve_ray.RayServeConfig(
            generator=generator, weights=weights,
            device=None if device == "cpu" and num_gpus > 0 else device,
            sessions=max_sessions, replicas=replicas or 1,
            autoscale=serve_ray.parse_autoscale(autoscale) if autoscale else None,
            num_gpus=num_gpus, num_cpus=num_cpus, host=host, token=token,
            idle_timeout=idle_timeout, allow_origins=allow_origins,
        )

        def ready(url: str) -> None:
            shape = (f"autoscaling {config.autoscale[0]}-{config.autoscale[1]} replicas"
                     if config.autoscale else f"{config.replicas} replica(s)")
            typer.echo(f"echoagent motion server on Ray Serve at {url} ({shape}, "
                       f"{config.sessions} connections each, generator {generator}); "
                       "Ctrl-C to stop")

        serve_ray.run_local(config, port=port, address=address, ready=ready)
    except EchoAgentError as err:
        raise _fail(str(err)) from err


# --- simulate (echoagent.sim) ---------------------------------------------------------
_LINE_STYLES = {
    "user": "bold cyan", "barge_in": "bold magenta", "agent": "green", "tool_call": "yellow",
    "tool_result": "yellow", "music": "blue", "action": "blue", "flush": "magenta",
    "note": "red",
}


@app.command("simulate")
def simulate(
    script: Annotated[
        str | None, typer.Option("--script", help="YAML/JSON list of user lines with times.")
    ] = None,
    interactive: Annotated[
        bool, typer.Option("--interactive", help="Type the user's lines as you go (real time).")
    ] = False,
    agent: Annotated[
        str, typer.Option("--agent", help="sim (offline), elevenlabs or openai (keys from env), "
                          "or elevenlabs-sdk / openai-agents (the official SDK against a fake "
                          "server, offline).")
    ] = "sim",
    llm: Annotated[
        str | None,
        typer.Option("--llm", help="OpenAI-compatible chat URL (…/v1) as the sim agent's brain."),
    ] = None,
    llm_model: Annotated[str, typer.Option("--llm-model", help="Model name for --llm.")] = "gpt-4o-mini",
    generator: Annotated[
        str, typer.Option("--generator", help="local (reference model), fake, random (untrained "
                          "model: timing only), or ws://host:port / wss://host:port.")
    ] = "local",
    weights: Annotated[
        str | None, typer.Option("--weights", help="A weights directory for --generator "
                                 "local (default: the shipped weights).")
    ] = None,
    realtime: Annotated[
        bool | None,
        typer.Option("--realtime/--fast",
                     help="Play on the wall clock, or as fast as compute allows (default: fast, "
                          "except with --live, --interactive or a real agent)."),
    ] = None,
    seed: Annotated[int, typer.Option("--seed", help="Seeds the voices and the motion.")] = 0,
    step_frames: Annotated[
        int, typer.Option("--step-frames", help="Motion frames per step: 8 (266.7 ms) or 4 "
                                                "(133.3 ms: lower latency, twice the steps).")
    ] = 8,
    out: Annotated[
        str | None, typer.Option("--out", "-o", help="Recording directory (default ./echoagent-out/TIME).")
    ] = None,
    live: Annotated[bool, typer.Option("--live", help="Serve the live viewer page while it runs.")] = False,
    port: Annotated[int, typer.Option("--port", help="Live viewer port (0 picks one).")] = 8780,
    avatar: Annotated[
        str | None,
        typer.Option("--avatar", help="Your own VRM 1.0 / 0.x or Mixamo-rigged GLB, shown in "
                                      "the live viewer, replay.html and --video."),
    ] = None,
    video: Annotated[
        bool, typer.Option("--video", help="Render the recording to video.mp4 at the end.")
    ] = False,
    allow_origin: Annotated[
        list[str] | None,
        typer.Option("--allow-origin", help="--live: another web page origin allowed to watch "
                     "(repeatable); commands still need the viewer's own page."),
    ] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="Only the summary.")] = False,
) -> None:
    """Talk to the avatar: a simulated (or real) voice agent, recorded to replay.html & co.

    With no options it plays the built-in demo offline: a greeting with a gesture, an
    action, music and dance, a barge-in, stopping the music and a goodbye."""
    import functools
    import os
    import signal
    from collections.abc import AsyncIterator

    import anyio
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    from echoagent.errors import ConfigurationError, EchoAgentError
    from echoagent.sim import LiveLine, SimulationOptions, run_simulation
    from echoagent.sim.run import default_out_dir

    console = Console(highlight=False, soft_wrap=True)
    out = out if out is not None else str(default_out_dir())  # known, to name it if stopped
    if avatar is not None:
        _check_avatar_file(avatar)
    rt = realtime if realtime is not None else (live or interactive or agent != "sim")
    options = SimulationOptions(
        script=script, interactive=interactive, agent=agent, llm=llm, llm_model=llm_model,
        llm_api_key=os.environ.get("ECHOAGENT_LLM_API_KEY") or os.environ.get("OPENAI_API_KEY")
        if llm else None,
        generator=generator, weights=weights, realtime=rt, seed=seed, step_frames=step_frames,
        out=out, live=live, live_port=port,
        live_allow_origins=tuple(allow_origin or ()),
        live_wait=60.0 if live else 0.0, linger=live and not interactive and sys.stdin.isatty(),
        avatar=avatar,
    )
    progress = Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                        console=console, transient=True, disable=quiet)
    task = progress.add_task("starting", total=None)

    def on_line(line: LiveLine) -> None:
        if quiet and line.kind != "note":
            return
        style = _LINE_STYLES.get(line.kind, "")
        text = line.text if len(line.text) <= 160 else line.text[:157] + "..."
        progress.console.print(f"{line.pts:7.2f}s  {text}", style=style, markup=False,
                               highlight=False)

    def on_progress(played: float) -> None:
        progress.update(task, description=f"playout {played:6.1f} s")

    async def stdin_lines() -> AsyncIterator[str]:
        while True:
            line = await anyio.to_thread.run_sync(sys.stdin.readline, abandon_on_cancel=True)
            if not line or line.strip().lower() in ("quit", "exit", "bye!"):
                return
            yield line

    def on_live(url: str) -> None:
        progress.console.print(f"live viewer: {url}  (open it in a browser; the conversation "
                               "starts when it connects, or in 60 s)", style="bold")
        if options.linger:
            progress.console.print("after the script: type more lines, or Ctrl-D to end",
                                   style="bold")

    if agent in ("elevenlabs-sdk", "openai-agents"):
        _simulate_sdk(agent, generator, weights, out, quiet, console)
        return
    if interactive and not quiet:
        console.print("Type what the user says, Enter to send (while the agent talks: a "
                      "barge-in). Ctrl-D or 'quit' ends.", style="bold")
    stopped_by: list[int] = []  # signals caught: the first finishes early, a second gives up
    run = functools.partial(
        run_simulation, options, on_line=on_line, on_progress=on_progress,
        input_lines=stdin_lines() if interactive or options.linger else None,
        on_live_url=on_live, agent_factory=_real_agent(agent),
    )

    try:
        with progress:
            result = anyio.run(_until_signalled, run, stopped_by, progress.console)
    except ConfigurationError as err:
        raise _fail(str(err)) from None
    except EchoAgentError as err:
        raise _fail(str(err), code=1) from None
    except OSError as err:
        raise _fail(f"simulate: {err}", code=1) from None
    if result is None:  # a second signal: the media files were not written
        typer.secho(f"stopped before the recording was finished; `echoagent recover "
                    f"{options.out}` writes it from what was played", err=True, fg=typer.colors.RED)
        raise typer.Exit(128 + stopped_by[-1])
    _print_result(console, result)
    if stopped_by:
        console.print(f"stopped by {signal.Signals(stopped_by[0]).name}; the recording above is "
                      "complete up to that point", style="bold")
        raise typer.Exit(128 + stopped_by[0])
    if video:
        _render_with_progress(result.out_dir, result.out_dir / "video.mp4", console=console)


async def _until_signalled(run: Callable[..., Awaitable[Any]], stopped_by: list[int],
                           console: Console) -> Any:
    """``run(stop=event)`` with SIGINT/SIGTERM wired to it: the first signal sets ``stop``
    (the recording is finished as at a normal end), a second cancels at once (None)."""
    import signal

    import anyio

    stop = anyio.Event()
    result: Any = None
    failed: Exception | None = None  # raised past the task group, not as an ExceptionGroup
    async with anyio.create_task_group() as tg:

        async def watch_signals() -> None:
            with anyio.open_signal_receiver(signal.SIGINT, signal.SIGTERM) as signals:
                async for signum in signals:
                    stopped_by.append(signum)
                    if len(stopped_by) > 1:
                        tg.cancel_scope.cancel()
                        return
                    console.print(f"{signal.Signals(signum).name}: finishing the recording "
                                  "(again to stop at once)", style="bold")
                    stop.set()

        tg.start_soon(watch_signals)
        try:
            result = await run(stop=stop)
        except Exception as err:
            failed = err
        tg.cancel_scope.cancel()
    if failed is not None:
        raise failed
    return result


def _print_result(console: Console, result: Any) -> None:
    from rich.table import Table

    table = Table("summary", "", title="echoagent simulate", show_header=False)
    for key, value in result.summary_rows():
        table.add_row(key, value)
    console.print(table)
    for name, path in result.files.items():
        console.print(f"  {name:9s} {path.resolve()}")
    if "replay" in result.files:
        console.print(f"open {result.files['replay'].resolve()} in a browser to watch it",
                      style="bold")
    if result.fallback:
        typer.secho("warning: motion from FakeGenerator (reference weights missing)", err=True,
                    fg=typer.colors.YELLOW)


@eval_app.command("compare")
def eval_compare(
    a: Annotated[str, typer.Argument(help="Recording A (a folder `simulate` wrote).")],
    b: Annotated[str, typer.Argument(help="Recording B, made from the same audio.")],
    out: Annotated[str, typer.Option("--out", "-o", help="The page to write.")] = "compare.html",
) -> None:
    """Write a page that plays A and B side by side (in an order the rater is not told)
    and saves a 5-point preference (-2 ... 2, for A over B) as JSON."""
    from echoagent.errors import EchoAgentError
    from echoagent.eval.compare import write_compare_html

    try:
        page = write_compare_html(out, a, b)
    except (EchoAgentError, OSError) as err:
        raise _fail(str(err)) from err
    typer.echo(f"wrote {page}: open it in a browser, watch both, rate, save the JSON")


@app.command("recover")
def recover(
    out_dir: Annotated[str, typer.Argument(help="A recording directory (from simulate or Recorder).")],
) -> None:
    """Rebuild a recording whose process was killed: motion.bvh, audio.wav, face.csv and
    replay.html from every finished packet in its journal."""
    from echoagent.errors import EchoAgentError
    from echoagent.sinks.recorder import recover_recording

    try:
        found = recover_recording(out_dir)
    except EchoAgentError as err:
        raise _fail(str(err)) from err
    except OSError as err:
        raise _fail(f"recover: {err}", code=1) from err
    typer.echo(f"recovered {found.packets} packets ({found.seconds:.1f} s) from "
               f"{found.records} journal records"
               + (f"; {found.torn_bytes} bytes of an unfinished record dropped" if found.torn_bytes else ""))
    for name, path in found.files.items():
        typer.echo(f"  {name:9s} {path.resolve()}")


# --- video (echoagent.sinks.video) -------------------------------------------------------
def _check_avatar_file(path: str) -> None:
    p = Path(path)
    if not p.is_file():
        raise _fail(f"--avatar: {path} does not exist")
    with p.open("rb") as f:
        if f.read(4) != b"glTF":
            raise _fail(f"--avatar: {path} is not a binary glTF/VRM file (.vrm or .glb)")


def _render_with_progress(recording: str | Path, out: str | Path, avatar: str | None = None,
                          size: str = "1280x720", console: Console | None = None) -> None:
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    from echoagent.errors import EchoAgentError
    from echoagent.sinks.video import render_video

    try:
        width, height = (int(v) for v in size.lower().split("x"))
    except ValueError:
        raise _fail(f"--size must be WIDTHxHEIGHT, got {size!r}") from None
    with Progress("rendering", BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                  console=console, transient=True) as progress:
        task = progress.add_task("render", total=None)

        def on_frame(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total)

        try:
            result = render_video(recording, out, width, height, avatar, on_frame=on_frame)
        except EchoAgentError as err:
            raise _fail(str(err), code=1) from None
    typer.echo(f"video: {result.path.resolve()} ({result.frames} frames at {result.fps:g} fps, "
               f"rendered at {result.frames / max(result.seconds, 1e-9):.1f} frames/s)")


@app.command("render")
def render(
    recording: Annotated[str, typer.Argument(help="A recording folder (or its replay.html).")],
    out: Annotated[str, typer.Option("--out", "-o", help="The MP4 to write.")] = "demo.mp4",
    avatar: Annotated[
        str | None, typer.Option("--avatar", help="Your own VRM / Mixamo GLB instead of the default.")
    ] = None,
    size: Annotated[str, typer.Option("--size", help="Video size, WIDTHxHEIGHT.")] = "1280x720",
) -> None:
    """Render a recording to MP4 with the replay page (headless Chromium, software WebGL)
    and the recording's audio (ffmpeg): frame n of the video is motion frame n."""
    if avatar is not None:
        _check_avatar_file(avatar)
    _render_with_progress(recording, out, avatar, size)



def _simulate_sdk(agent: str, generator: str, weights: str | None, out: str | None,
                  quiet: bool, console: Any) -> None:
    """``simulate --agent elevenlabs-sdk|openai-agents``: `adapters.sdk_demo.run_sdk_demo`."""
    import anyio
    from rich.table import Table

    from echoagent.errors import ConfigurationError, EchoAgentError
    from echoagent.sim import LiveLine
    from echoagent.sim.run import default_out_dir, open_generator

    try:
        from adapters.sdk_demo import run_sdk_demo
    except ImportError as err:
        extra = "elevenlabs" if agent == "elevenlabs-sdk" else "openai-agents"
        raise _fail(f"--agent {agent} needs the SDK: pip install 'echoagent[{extra}]' ({err})") from None

    def say(text: str) -> None:
        if not quiet:
            console.print(text, markup=False, highlight=False)

    def note(line: LiveLine) -> None:
        console.print(line.text, style="red", markup=False, highlight=False)

    async def run() -> Any:
        gen, _fallback = await open_generator(generator, note, weights)
        try:
            return await run_sdk_demo(agent, gen, out or default_out_dir(), say=say)
        finally:
            await gen.aclose()

    try:
        result = anyio.run(run)
    except ConfigurationError as err:
        raise _fail(str(err)) from None
    except (EchoAgentError, OSError, TimeoutError) as err:
        raise _fail(f"simulate --agent {agent}: {err}", code=1) from None
    table = Table("summary", "", title="echoagent simulate", show_header=False)
    for key, value in result.summary_rows():
        table.add_row(key, value)
    console.print(table)
    for name, path in result.files.items():
        console.print(f"  {name:9s} {path.resolve()}")


def _real_agent(agent: str) -> Any:
    """The adapter factory for ``--agent elevenlabs|openai`` (None for the simulated one):
    the CLI is the one place that wires the core to `adapters`."""
    if agent == "sim":
        return None
    import functools

    from adapters.environment import agent_from_environment

    return functools.partial(agent_from_environment, agent)


def main() -> None:
    try:
        app()
    except KeyboardInterrupt:
        sys.exit(130)


if __name__ == "__main__":
    main()
