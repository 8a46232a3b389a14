"""Every training recipe (``echoagent train STAGE --variant NAME``), as data, in one place.

A recipe is a name, a one-line description and its settings. The tokenizer recipes are
keyword arguments of the model's config class (`AudioTokenizerConfig`,
`MotionTokenizerConfig`), so this module stays free of torch and the CLI builds its help
text from it; the generator's are `LMTrainConfig` values.

Only recipes that the shipped weights, the documented results (``docs/results.md``) or the
tests need live here. Experiments that were tried and not shipped (``tiny-plain``,
``tiny-calm``, ``tiny-copy``, ``tiny-control*``, ...) are described in ``docs/results.md``
and kept in the git history.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Generic, Literal, TypeVar

T = TypeVar("T")


@dataclass(frozen=True)
class Recipe(Generic[T]):
    about: str  # one line, shown in `echoagent train --help`
    settings: T


Corruption = Literal["hierarchical", "uniform", "none"]


@dataclass(frozen=True)
class LMTrainConfig:
    """Settings of the generator stage (see `echoagent.training.generator`)."""

    preset: str = "tiny"  # `echoagent.generator.lm.preset` name
    pattern: str = "parallel"
    corruption: Corruption = "hierarchical"
    corruption_max: float = 0.5  # each batch draws its rate uniformly in [0.1, max]
    window_latents: int = 40  # 5.3 s training windows (> the 4 s attention window)
    batch_size: int = 12
    lr: float = 1.5e-3
    weight_decay: float = 0.1
    steps: int = 900  # sized for ~35 min on a shared 2-core CPU
    warmup: int = 50
    exemplar_phase: float = 0.35  # fraction of steps before exemplar episodes start
    exemplar_fraction: float = 0.4  # share of a phase-2 batch that are exemplar episodes
    grad_clip: float = 1.0
    weights_name: str = "generator"
    init: str | None = None  # start from these weights in --out (a fine-tuning stage)
    # Loss weight of the action's latents in exemplar episodes (1: plain mean). The span is
    # a few latents of a 40-latent window, so unweighted it barely steers the gradient.
    action_weight: float = 1.0
    # Teacher forcing lets the model continue an action from its own motion context once it
    # has begun, so the exemplar only matters where the action starts. ``onset_latents`` > 0
    # puts ``action_weight`` on the action's first latents only; ``span_corruption`` replaces
    # that share of the context codes inside the action with random codes, so the model has
    # to take the action from the exemplar rather than copy it from the context.
    onset_latents: int = 0
    span_corruption: float = 0.0
    # Clip kinds never used as plain (exemplar-free) windows. The corpus performs actions
    # in "exemplar" clips (over room tone) and "action_episode" clips; as plain windows they
    # teach the model to act unasked, e.g. to raise a hand whenever the room is quiet.
    plain_exclude: tuple[str, ...] = ()
    # Share of plain windows whose audio is replaced by room tone (codes of an idle clip)
    # while the motion stays: the model also learns what it does without hearing anything,
    # the branch that guidance on the audio contrasts with (docs/results.md, round two).
    audio_dropout: float = 0.0
    # How often each action family is drawn for an exemplar episode, relative to the
    # others' 1 (none given: all alike). A family a fine-tune adds is otherwise 1 of ~36.
    family_weights: dict[str, float] = field(default_factory=dict)
    overrides: dict[str, Any] = field(default_factory=dict)  # LMConfig overrides


# The actions `send_action` offers (`echoagent.corpus.BUILTIN_ACTIONS`, listed here so that
# `echoagent --help` does not load the corpus and numpy; a test keeps the two equal).
BUILTIN_FAMILIES = ("raise_up_left_hand", "raise_up_right_hand", "raise_up_both_hands",
                    "look_around", "thinking", "disagree", "give_up", "point_to_left",
                    "point_to_right", "angry", "sad", "neutral")

# The shipped recipe: the defaults plus the exemplar-control settings (see LMTrainConfig),
# an onset-weighted loss and corrupted context inside the action, so the action has to come
# from the exemplar. Without them the model ignores the exemplar (docs/results.md).
CONTROL = LMTrainConfig(action_weight=3.0, onset_latents=6, span_corruption=0.3)
# Its fine-tuning stage: from generator.pt in --out, exemplar episodes from the first step,
# plain (exemplar-free) windows never drawn from clips that perform an action.
FINETUNE = replace(CONTROL, lr=3e-4, warmup=20, exemplar_phase=0.0, init="generator",
                   plain_exclude=("exemplar", "action_episode"), steps=1600)

GENERATOR_RECIPES: dict[str, Recipe[LMTrainConfig]] = {
    "tiny": Recipe("shipped stage 1: exemplar-control recipe from random init", CONTROL),
    "tiny-finetune": Recipe(
        "shipped stage 2: fine-tune of generator.pt in --out (corpus with --include-wave)",
        FINETUNE),
    "tiny-audio-dropout": Recipe(
        "experiment: tiny-finetune with 15 % of plain windows hearing room tone",
        replace(FINETUNE, audio_dropout=0.15)),
    "tiny-listen": Recipe(
        "experiment: tiny-finetune (800 steps, lr 2e-4) with the listen family drawn 8x as "
        "often (corpus with --include-listen)",
        replace(FINETUNE, steps=800, lr=2e-4, family_weights={"listen": 8.0})),
    "tiny-builtins": Recipe(
        "experiment: tiny-finetune with the built-in actions (send_action's) drawn 3x as "
        "often for exemplar episodes",
        replace(FINETUNE, family_weights={name: 3.0 for name in BUILTIN_FAMILIES})),
    "tiny-procedural": Recipe(
        "experiment: tiny-finetune with procedural gesture families drawn for a third of "
        "the exemplar episodes (corpus with --procedural)",
        replace(FINETUNE, family_weights={"proc:*": 16.0})),
    "tiny-audio-dropout-stage1": Recipe(
        "experiment: the shipped stage 1 with 15 % of plain windows hearing room tone",
        replace(CONTROL, audio_dropout=0.15)),
    "tiny-nocorrupt": Recipe(
        "Table 2 ablation: no corruption of the motion context",
        replace(CONTROL, corruption="none", weights_name="generator_nocorrupt")),
    "paper": Recipe(
        "the paper's Qwen2.5-0.5B shape (for GPUs; not trained here)",
        replace(CONTROL, preset="paper", batch_size=32, lr=3e-4, weights_name="generator_paper")),
}

AUDIO_TOKENIZER_RECIPES: dict[str, Recipe[Mapping[str, Any]]] = {
    "default": Recipe("shipped: causal log-mel VQ-VAE, 2 RVQ layers x 512 codes", {}),
    "tiny": Recipe("a few thousand parameters (tests)",
                   {"dim": 16, "layers": 1, "latent_dim": 8, "codebook_size": 32, "n_mels": 16}),
}

_ALL = {"parts": ("all",), "dim": 128}  # one codebook stack over all features
MOTION_TOKENIZER_RECIPES: dict[str, Recipe[Mapping[str, Any]]] = {
    "parts": Recipe("shipped: attention + body parts (Table 1's last row)", {}),
    "attention": Recipe("Table 1: attention, no body parts", _ALL),
    "conv": Recipe("Table 1: causal conv baseline",
                   {**_ALL, "arch": "conv", "enc_layers": 3, "dec_layers": 3}),
    "attention-no-dual-path": Recipe("Table 1 ablation: no dual path",
                                     {**_ALL, "dual_path": False}),
    "attention-no-look-back-limit": Recipe("Table 1 ablation: plain causal mask",
                                           {**_ALL, "window": 100_000}),
    "tiny": Recipe("a few thousand parameters (tests)",
                   {"dim": 16, "heads": 2, "enc_layers": 1, "lat_layers": 1, "dec_layers": 1,
                    "window": 8, "latent_dim": 8, "codebook_size": 16, "num_quantizers": 6}),
}

REWARD_RECIPES: dict[str, Recipe[Mapping[str, Any]]] = {
    "default": Recipe("a causal conv net on 2 s windows (see echoagent.training.rewards)", {}),
}

ALIGN_RECIPES: dict[str, Recipe[Mapping[str, Any]]] = {
    "default": Recipe("GRPO or DPO (--method) from the shipped LM (see echoagent.training.align)", {}),
}

# stage name -> (the recipe used without --variant, the stage's recipes)
STAGE_RECIPES: dict[str, tuple[str, Mapping[str, Recipe[Any]]]] = {
    "audio-tokenizer": ("default", AUDIO_TOKENIZER_RECIPES),
    "motion-tokenizer": ("parts", MOTION_TOKENIZER_RECIPES),
    "generator": ("tiny", GENERATOR_RECIPES),
    "reward-quality": ("default", REWARD_RECIPES),
    "reward-align": ("default", REWARD_RECIPES),
    "align": ("default", ALIGN_RECIPES),
}


def recipe(stage: str, name: str | None) -> Recipe[Any]:
    """The recipe ``name`` of ``stage`` (its default for None); `ConfigurationError` if
    there is none of that name."""
    from echoagent.errors import ConfigurationError

    default, recipes = STAGE_RECIPES[stage]
    key = name or default
    if key not in recipes:
        raise ConfigurationError(
            f"unknown {stage} variant {key!r}; one of {', '.join(recipes)}")
    return recipes[key]


def variants_help() -> str:
    """``--variant``'s help: every stage's recipe names, the default first."""
    parts = []
    for stage, (default, recipes) in STAGE_RECIPES.items():
        names = [f"{default} (default)"] + [n for n in recipes if n != default]
        parts.append(f"{stage}: {', '.join(names)}")
    return "Recipe per stage; " + "; ".join(parts) + "."
