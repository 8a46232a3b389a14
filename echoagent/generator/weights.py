"""Shipped (and user) model weights: fp16 files plus a sha256 manifest.

A weights directory holds ``<name>.pt`` files and one ``manifest.json``::

    {"format": 1,
     "files": {"motion_tokenizer.pt": {"sha256": "...", "bytes": 123, "name": "motion_tokenizer",
                                       "command": "echoagent train motion-tokenizer ...",
                                       "created": "2026-...", "meta": {...}}}}

Each ``.pt`` file is a ``torch.save`` of ``{"name", "config", "state_dict", "meta"}`` with
floating tensors stored as fp16 (1-D tensors such as normalisation statistics stay fp32).
Training-only buffers (EMA codebook statistics) are not shipped. Loading checks the
manifest first, so a truncated or edited file fails with a `WeightsError` that names
the file and the command that re-creates it, instead of a pickle traceback.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import torch

from echoagent.errors import WeightsError

if TYPE_CHECKING:
    from echoagent.generator.audio_tokenizer import AudioTokenizer
    from echoagent.generator.motion_tokenizer import MotionTokenizer

WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"
MANIFEST = "manifest.json"
FORMAT = 1

# How to re-create a weights file whose manifest entry is missing (a listed file's own
# entry records the exact command that made it). ``--out`` names the directory to write.
RECREATE_COMMANDS: dict[str, str] = {
    name: (f"echoagent corpus build --hours 12 --out corpus && "
           f"echoagent train {name.replace('_', '-')} --corpus corpus --out WEIGHTS_DIR")
    for name in ("audio_tokenizer", "motion_tokenizer", "generator")
}

# Buffers that only matter while training; dropped from shipped files.
_TRAINING_ONLY_SUFFIXES = (".ema_sum", ".ema_count")


def recreate_command(name: str) -> str:
    return RECREATE_COMMANDS.get(name, "echoagent train generator --corpus DIR --out DIR")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _to_storage(state_dict: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    out: dict[str, torch.Tensor] = {}
    for key, value in state_dict.items():
        if key.endswith(_TRAINING_ONLY_SUFFIXES):
            continue
        t = value.detach().cpu()
        if t.is_floating_point() and t.ndim >= 2:
            t = t.to(torch.float16)
        out[key] = t.clone()
    return out


def read_manifest(directory: Path | str | None = None) -> dict[str, Any]:
    d = Path(directory) if directory is not None else WEIGHTS_DIR
    path = d / MANIFEST
    if not path.exists():
        return {"format": FORMAT, "files": {}}
    try:
        manifest: dict[str, Any] = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise WeightsError(f"weights manifest {path} is unreadable: {err}") from err
    if not isinstance(manifest.get("files"), dict):
        raise WeightsError(f"weights manifest {path} has no 'files' table")
    return manifest


def save_weights(
    name: str,
    state_dict: dict[str, torch.Tensor],
    config: dict[str, Any],
    directory: Path | str,
    *,
    command: str | None = None,
    meta: dict[str, Any] | None = None,
) -> Path:
    """Write ``<directory>/<name>.pt`` (fp16) and record its sha256 in the manifest.

    There is no default directory: weights are written where the caller says, never into
    the installed package unless it is named."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    payload = {
        "name": name,
        "config": config,
        "state_dict": _to_storage(state_dict),
        "meta": meta or {},
    }
    buf = io.BytesIO()
    torch.save(payload, buf)
    data = buf.getvalue()
    path = d / f"{name}.pt"
    tmp = path.with_suffix(".pt.tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    manifest = read_manifest(d)
    manifest["format"] = FORMAT
    manifest["files"][path.name] = {
        "name": name,
        "sha256": _sha256(data),
        "bytes": len(data),
        "command": command or recreate_command(name),
        "created": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "meta": meta or {},
    }
    manifest["files"] = dict(sorted(manifest["files"].items()))
    (d / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=False) + "\n")
    return path


def load_weights(name: str, directory: Path | str | None = None) -> dict[str, Any]:
    """Verified contents of ``<name>.pt``: ``{"name", "config", "state_dict", "meta"}``,
    floating tensors as float32. Raises `WeightsError` naming the file and the command."""
    d = Path(directory) if directory is not None else WEIGHTS_DIR
    path = d / f"{name}.pt"
    manifest_path = d / MANIFEST
    fix = f"re-create it with: {recreate_command(name)}"
    if not manifest_path.exists():
        raise WeightsError(f"weights manifest {manifest_path} is missing ({name}.pt: {fix})")
    entry = read_manifest(d)["files"].get(path.name)
    if entry is None:
        raise WeightsError(f"weights file {path} is not listed in {manifest_path}; {fix}")
    if entry.get("command"):
        fix = f"re-create it with: {entry['command']}"
    if not path.exists():
        raise WeightsError(f"weights file {path} is missing; {fix}")
    data = path.read_bytes()
    digest = _sha256(data)
    if digest != entry.get("sha256"):
        raise WeightsError(
            f"weights file {path} is corrupt (sha256 {digest[:12]}... does not match the "
            f"manifest's {str(entry.get('sha256'))[:12]}...); {fix}"
        )
    try:
        payload: dict[str, Any] = torch.load(io.BytesIO(data), weights_only=True)
        state = {
            k: (v.float() if v.is_floating_point() else v) for k, v in payload["state_dict"].items()
        }
    except Exception as err:  # a file with the right hash but the wrong layout
        raise WeightsError(f"weights file {path} cannot be read ({err}); {fix}") from err
    payload["state_dict"] = state
    return payload


def load_state_into(module: torch.nn.Module, state: dict[str, torch.Tensor], name: str) -> None:
    """Load a (possibly shipped, training-buffer-free) state dict; other mismatches fail."""
    try:
        result = module.load_state_dict(state, strict=False)
    except RuntimeError as err:  # tensor shapes differ from the model's
        raise WeightsError(
            f"weights {name} do not fit the model ({str(err).splitlines()[-1].strip()}); "
            f"re-create them with: {recreate_command(name)}"
        ) from err
    missing = [k for k in result.missing_keys if not k.endswith(_TRAINING_ONLY_SUFFIXES)]
    if missing or result.unexpected_keys:
        raise WeightsError(
            f"weights {name} do not fit the model (missing {missing[:5]}, unexpected "
            f"{result.unexpected_keys[:5]}); re-create them with: {recreate_command(name)}"
        )
    if not any(k.endswith(".ema_sum") for k in result.missing_keys):
        return
    from echoagent.generator.rvq import VectorQuantizer

    with torch.no_grad():
        # Shipped codebooks carry no EMA statistics: restart them from the codes.
        for sub in module.modules():
            if isinstance(sub, VectorQuantizer):
                sub.ema_sum.copy_(sub.embed)
                sub.ema_count.fill_(1.0)


def load_audio_tokenizer(directory: Path | str | None = None) -> AudioTokenizer:
    """The shipped (or a user's) audio tokenizer, in eval mode."""
    from echoagent.generator.audio_tokenizer import AudioTokenizer, AudioTokenizerConfig

    payload = load_weights("audio_tokenizer", directory)
    model = AudioTokenizer(AudioTokenizerConfig(**payload["config"]))
    load_state_into(model, payload["state_dict"], "audio_tokenizer")
    return model.eval()


def load_motion_tokenizer(
    directory: Path | str | None = None, name: str = "motion_tokenizer"
) -> MotionTokenizer:
    """The shipped (or a user's) motion tokenizer, in eval mode."""
    from echoagent.generator.motion_tokenizer import MotionTokenizer, MotionTokenizerConfig

    payload = load_weights(name, directory)
    cfg = MotionTokenizerConfig.from_dict(payload["config"])
    sd = payload["state_dict"]
    indices = {p: sd[f"idx_{p}"].tolist() for p in cfg.parts}
    model = MotionTokenizer(cfg, indices)
    load_state_into(model, sd, name)
    return model.eval()


def weights_size(directory: Path | str | None = None) -> int:
    """Total bytes of the files listed in the manifest."""
    return sum(int(e["bytes"]) for e in read_manifest(directory)["files"].values())
