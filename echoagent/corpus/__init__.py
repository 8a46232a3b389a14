"""The procedural corpus: seeded generators of paired audio and motion.

    clip = generate_clip("speech", seed=3)          # CorpusClip(kind, audio, motion, meta)
    ex = exemplar_clip("thinking", seed=0)          # MotionClip, one variation of an action
    manifest = build_corpus("data/corpus", hours=1.0, seed=0)
    for clip in load_corpus("data/corpus"): ...

See docs/corpus.md for the kinds, the mix, the shard format and the held-out actions.
"""

from echoagent.corpus.actions import (
    ACTION_FAMILIES,
    BUILTIN_ACTIONS,
    EXTRA_ACTIONS,
    ActionFamily,
)
from echoagent.corpus.clips import (
    DEFAULT_EXCLUDE,
    KINDS,
    CorpusClip,
    exemplar_clip,
    generate_clip,
)
from echoagent.corpus.shards import (
    DEFAULT_MIX,
    build_corpus,
    clip_seed,
    load_clip,
    load_corpus,
    plan_corpus,
    quantize_clip,
    read_manifest,
)

__all__ = [
    "ACTION_FAMILIES",
    "BUILTIN_ACTIONS",
    "DEFAULT_EXCLUDE",
    "DEFAULT_MIX",
    "EXTRA_ACTIONS",
    "KINDS",
    "ActionFamily",
    "CorpusClip",
    "build_corpus",
    "clip_seed",
    "exemplar_clip",
    "generate_clip",
    "load_clip",
    "load_corpus",
    "plan_corpus",
    "quantize_clip",
    "read_manifest",
]
