"""Training of the reference generator: ``echoagent train`` and what it needs.

The runtime (`echoagent.generator`) never imports this package; this package uses the
runtime's models and weights format, the corpus (`echoagent.corpus`) and the metrics
(`echoagent.eval`).

- `echoagent.training.loop`: the stage registry, `TrainOptions` and the seeded, resumable
  `TrainLoop` every stage runs in;
- `echoagent.training.recipes`: every stage's recipes (``--variant``), as data;
- `echoagent.training.tokenizers` / `echoagent.training.generator`: the three stages;
- `echoagent.training.data`: paired audio + motion clips from a corpus or BVH/WAV files;
- `echoagent.training.corruption`: the token corruption of the LM's motion context.

Importing this package imports nothing heavy; the stages load torch when they run.
"""
