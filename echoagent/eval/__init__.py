"""echoagent.eval: motion-quality metrics (FID_k/FID_g, BA_D, BA_G, diversity, idleness)
and action-adherence detectors, plus `evaluate` behind `echoagent eval`.

Light: importing it (and `metrics`, `actions`, `report`) is numpy only (no torch). The
reference generator's measurements live here too and load torch when they run:
`echoagent.eval.generator` (quality, the paper's Table 2), `echoagent.eval.tokenizers`
(Table 1) and `echoagent.eval.latency` (`echoagent bench`, Table 6). The runtime imports
none of this package."""

from echoagent.eval.actions import ACTION_DETECTORS, action_score, detect_action
from echoagent.eval.metrics import (
    beat_align_dance,
    beat_align_gesture,
    fid_g,
    fid_k,
    frechet_distance,
    geometric_features,
    idleness,
    kinetic_features,
    l1_diversity,
)
from echoagent.eval.report import EvalReport, evaluate, evaluate_files

__all__ = [
    "ACTION_DETECTORS",
    "EvalReport",
    "action_score",
    "beat_align_dance",
    "beat_align_gesture",
    "detect_action",
    "evaluate",
    "evaluate_files",
    "fid_g",
    "fid_k",
    "frechet_distance",
    "geometric_features",
    "idleness",
    "kinetic_features",
    "l1_diversity",
]
