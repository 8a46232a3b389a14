"""Regenerate `src/echoagent_example_plugin/wave.bvh`, the plugin's exemplar clip.

The clip is the seed-0 variation of the procedural corpus's ``wave`` family. ``wave`` is
held out of the default training corpus (``build_corpus(exclude_actions=("wave",))``);
the shipped reference generator's second stage trains on a corpus that includes the
family (other seeds), because an unseen gesture does not come out of its exemplar
(docs/results.md).

    python examples/echoagent-example-plugin/make_wave_bvh.py
"""

from __future__ import annotations

from pathlib import Path

from echoagent.corpus import exemplar_clip
from echoagent.motion.bvh import write_bvh

OUT = Path(__file__).parent / "src" / "echoagent_example_plugin" / "wave.bvh"


def main() -> None:
    write_bvh(OUT, exemplar_clip("wave", seed=0))
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
