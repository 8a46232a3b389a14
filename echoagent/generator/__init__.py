"""Motion generators: the interface, the bundled reference model, and the remote client.

Importing this package does not import torch; the reference model loads it lazily.
"""

from echoagent.generator.base import (
    Control,
    Exemplar,
    GeneratorConfig,
    GeneratorInfo,
    GeneratorSession,
    MotionChunk,
    MotionGenerator,
)

__all__ = [
    "Control",
    "Exemplar",
    "GeneratorConfig",
    "GeneratorInfo",
    "GeneratorSession",
    "MotionChunk",
    "MotionGenerator",
]
