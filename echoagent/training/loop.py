"""Training framework: a registry of stages and one seeded, resumable training loop.

    echoagent train audio-tokenizer  --corpus corpus --out W
    echoagent train motion-tokenizer --corpus corpus --out W
    echoagent train generator        --corpus corpus --out W

``--out`` is required: training writes where the user says, never into the installed
package unless that is named (``--out echoagent/generator/weights`` re-creates the shipped
files in a source checkout). ``LocalGenerator(weights="W")`` then runs the result.

A *stage* is a function ``run(options: TrainOptions) -> TrainResult`` registered by name
with a ``"module:function"`` target, imported only when the stage runs (so the CLI and
this module stay light, and a stage living in another file, like the generator's in
``echoagent/training/generator.py``, needs no import here). A stage builds its model, data and optimizer and
hands a per-step function to `TrainLoop`, which owns what every stage needs the same:

* seeding (torch and the numpy data generator both come from ``--seed``);
* checkpoints every ``ckpt_every`` steps with model, optimizer, scheduler, both RNG
  states and the elapsed time, so ``--resume`` continues exactly where a straight run
  would be (tested: same parameters after N steps either way);
* a rich progress bar with the running loss and an ETA (plain log lines when stdout is
  not a terminal, e.g. under nohup), and a JSONL log of every logged step.

Checkpoints go to ``--ckpt-dir``, by default ``<out>/ckpt/<stage>``; when ``--out`` is the
package's own weights directory they go to ``runs/ckpt/<stage>`` instead, so optimizer
state never ends up inside the installed package.
"""

from __future__ import annotations

import importlib
import json
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from echoagent.errors import ConfigurationError

if TYPE_CHECKING:
    import torch


@dataclass
class TrainOptions:
    out: Path  # where the final weights (and manifest) are written
    corpus: Path | None = None  # a built corpus (`echoagent corpus build`)
    data: Path | None = None  # or/and a directory of paired .bvh + .wav files
    joint_map: str | None = None  # JSON/YAML mapping of the BVH joint names onto ours
    steps: int | None = None  # None: the stage's default
    resume: bool = False
    seed: int = 0
    batch_size: int | None = None
    lr: float | None = None
    variant: str | None = None  # a recipe of `echoagent.training.recipes` (None: the default)
    ckpt_dir: Path | None = None
    ckpt_every: int = 250
    log_every: int = 25
    threads: int | None = None  # torch threads (None: leave torch's default)
    progress: bool = True
    export: bool = True  # write the final weights into `out`
    extra: dict[str, Any] = field(default_factory=dict)  # stage-specific knobs


@dataclass
class TrainResult:
    stage: str
    steps: int
    seconds: float  # total training time, summed over resumed runs
    losses: dict[str, float]  # running averages at the end
    eval: dict[str, float]
    weights: list[Path] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {
            "stage": self.stage,
            "steps": self.steps,
            "seconds": round(self.seconds, 1),
            "losses": self.losses,
            "eval": self.eval,
            "weights": [str(p) for p in self.weights],
        }


@dataclass(frozen=True)
class Stage:
    name: str
    target: str  # "package.module:function"
    help: str

    def load(self) -> Callable[[TrainOptions], TrainResult]:
        module_name, _, func = self.target.partition(":")
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as err:
            if err.name == module_name:
                raise ConfigurationError(
                    f"training stage {self.name!r} is not available ({module_name} missing)"
                ) from err
            raise
        fn: Callable[[TrainOptions], TrainResult] = getattr(module, func)
        return fn


STAGES: dict[str, Stage] = {}


def register_stage(name: str, target: str, help: str) -> Stage:
    stage = Stage(name, target, help)
    STAGES[name] = stage
    return stage


register_stage(
    "audio-tokenizer",
    "echoagent.training.tokenizers:train_audio_tokenizer",
    "causal 75 Hz audio tokenizer (log-mel VQ-VAE, 2 RVQ layers)",
)
register_stage(
    "motion-tokenizer",
    "echoagent.training.tokenizers:train_motion_tokenizer",
    "causal attention motion tokenizer (3 body parts x 6 RVQ layers, FK losses)",
)
register_stage(
    "generator",
    "echoagent.training.generator:train_generator",
    "autoregressive audio-to-motion transformer on the tokenizers' codes",
)


register_stage(
    "reward-quality",
    "echoagent.training.rewards:train_quality_reward",
    "motion-quality reward: scores how natural a 2 s window is (real vs graded degradations)",
)
register_stage(
    "reward-align",
    "echoagent.training.rewards:train_alignment_reward",
    "audio-motion alignment reward: contrastive audio and motion embeddings",
)
register_stage(
    "align",
    "echoagent.training.align:train_align",
    "RL alignment of the generator LM on the rewards: --method grpo or dpo",
)


def run_stage(name: str, options: TrainOptions) -> TrainResult:
    if name not in STAGES:
        raise ConfigurationError(f"unknown training stage {name!r}; one of {sorted(STAGES)}")
    return STAGES[name].load()(options)


def default_ckpt_dir(out: Path, stage: str) -> Path:
    from echoagent.generator.weights import WEIGHTS_DIR

    if Path(out).resolve() == WEIGHTS_DIR:
        return Path("runs") / "ckpt" / stage
    return Path(out) / "ckpt" / stage


def seed_everything(seed: int) -> np.random.Generator:
    """Seed torch's global RNG (model init, codebook restarts); return the data RNG."""
    import torch

    torch.manual_seed(seed)
    return np.random.default_rng(seed)


class RunningMean:
    """Exponential running averages of named losses (for display and the result)."""

    def __init__(self, decay: float = 0.95) -> None:
        self.decay = decay
        self.values: dict[str, float] = {}

    def update(self, metrics: dict[str, float]) -> None:
        for k, v in metrics.items():
            old = self.values.get(k)
            self.values[k] = v if old is None else self.decay * old + (1 - self.decay) * v

    def state(self) -> dict[str, float]:
        return dict(self.values)


class TrainLoop:
    """Runs ``step_fn(step) -> metrics`` from the last checkpoint up to ``total_steps``."""

    def __init__(
        self,
        stage: str,
        model: torch.nn.Module,
        optimizer: torch.optim.Optimizer,
        options: TrainOptions,
        total_steps: int,
        data_rng: np.random.Generator,
        scheduler: Any | None = None,
    ) -> None:
        self.stage = stage
        self.model = model
        self.optimizer = optimizer
        self.scheduler = scheduler
        self.options = options
        self.total_steps = total_steps
        self.data_rng = data_rng
        self.ckpt_dir = options.ckpt_dir or default_ckpt_dir(options.out, stage)
        self.step = 0
        self.seconds = 0.0
        self.running = RunningMean()

    @property
    def ckpt_path(self) -> Path:
        return self.ckpt_dir / "latest.pt"

    # --- checkpoints ------------------------------------------------------------------
    def save_checkpoint(self) -> Path:
        import torch

        self.ckpt_dir.mkdir(parents=True, exist_ok=True)
        state = {
            "stage": self.stage,
            "step": self.step,
            "seconds": self.seconds,
            "model": self.model.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "scheduler": self.scheduler.state_dict() if self.scheduler is not None else None,
            "torch_rng": torch.get_rng_state(),
            "data_rng": self.data_rng.bit_generator.state,
            "running": self.running.state(),
            "seed": self.options.seed,
        }
        tmp = self.ckpt_path.with_suffix(".tmp")
        torch.save(state, tmp)
        tmp.replace(self.ckpt_path)
        return self.ckpt_path

    def load_checkpoint(self) -> bool:
        import torch

        if not self.ckpt_path.exists():
            return False
        # Our own file, written by save_checkpoint: it holds numpy RNG state, not just tensors.
        state = torch.load(self.ckpt_path, weights_only=False)
        if state["stage"] != self.stage:
            raise ConfigurationError(
                f"checkpoint {self.ckpt_path} is from stage {state['stage']!r}, not {self.stage!r}"
            )
        self.model.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        if self.scheduler is not None and state["scheduler"] is not None:
            self.scheduler.load_state_dict(state["scheduler"])
        torch.set_rng_state(state["torch_rng"])
        self.data_rng.bit_generator.state = state["data_rng"]
        self.running.values = dict(state["running"])
        self.step = int(state["step"])
        self.seconds = float(state["seconds"])
        return True

    # --- loop -------------------------------------------------------------------------
    def _log(self, record: dict[str, Any]) -> None:
        self.ckpt_dir.mkdir(parents=True, exist_ok=True)
        with (self.ckpt_dir / "log.jsonl").open("a") as f:
            f.write(json.dumps(record) + "\n")

    def run(self, step_fn: Callable[[int], dict[str, float]]) -> dict[str, float]:
        opts = self.options
        if opts.resume and self.load_checkpoint():
            _say(f"{self.stage}: resumed from {self.ckpt_path} at step {self.step}", opts)
        if self.step >= self.total_steps:
            return self.running.state()
        live = opts.progress and sys.stdout.isatty()
        progress = None
        task = None
        if live:
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            progress = Progress(
                TextColumn("[bold]{task.description}"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("loss {task.fields[loss]}"),
                TimeElapsedColumn(),
                TextColumn("ETA"),
                TimeRemainingColumn(),
            )
            progress.start()
            task = progress.add_task(self.stage, total=self.total_steps, completed=self.step,
                                     loss="-")
        self.model.train()
        started = time.perf_counter()
        base_seconds = self.seconds
        first_step = self.step
        try:
            while self.step < self.total_steps:
                metrics = step_fn(self.step)
                self.running.update(metrics)
                self.step += 1
                self.seconds = base_seconds + time.perf_counter() - started
                loss = self.running.values.get("loss", float("nan"))
                if progress is not None and task is not None:
                    progress.update(task, completed=self.step, loss=f"{loss:.4f}")
                if self.step % opts.log_every == 0 or self.step == self.total_steps:
                    rate = (self.step - first_step) / max(1e-9, self.seconds - base_seconds)
                    eta = (self.total_steps - self.step) / max(rate, 1e-9)
                    record = {"step": self.step, "seconds": round(self.seconds, 1),
                              "eta_s": round(eta), **{k: round(v, 5) for k, v in
                                                      self.running.values.items()}}
                    self._log(record)
                    if not live and opts.progress:
                        losses = " ".join(f"{k}={v:.4f}" for k, v in self.running.values.items())
                        print(f"{self.stage} step {self.step}/{self.total_steps} {losses} "
                              f"elapsed={self.seconds:.0f}s eta={eta:.0f}s", flush=True)
                if self.step % opts.ckpt_every == 0 or self.step == self.total_steps:
                    self.save_checkpoint()
        finally:
            if progress is not None:
                progress.stop()
        return self.running.state()


def _say(message: str, opts: TrainOptions) -> None:
    if opts.progress:
        print(message, flush=True)


def write_eval(out: Path, stage: str, result: TrainResult) -> Path:
    """``<ckpt or out>/eval-<stage>.json`` with the result (for docs and reproducibility)."""
    path = Path(out) / f"eval-{stage}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(result.to_dict(), indent=2) + "\n")
    return path


def step_decay(total_steps: int, warmup: int = 100, milestones: tuple[float, ...] = (0.6, 0.85),
               gamma: float = 0.3) -> Callable[[int], float]:
    """Linear warm-up, then the paper's step decay (x gamma at each milestone fraction)."""

    def factor(step: int) -> float:
        if step < warmup:
            return (step + 1) / warmup
        f = 1.0
        for m in milestones:
            if step >= m * total_steps:
                f *= gamma
        return f

    return factor
