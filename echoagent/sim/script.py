"""Conversation scripts for `echoagent simulate`: user lines with times, barge-ins included.

A script is a YAML or JSON list; each entry is a user line:

    - user: "Hello!"              # what the user says (required)
      after: 1.0                  # seconds after the agent's previous reply ends (default 1.0)
    - user: "Play some jazz"
      at: 14.5                    # or: absolute time on the playout clock, in seconds
    - user: "Wait, stop!"
      barge_in: 2.0               # or: interrupt the previous reply 2 s after it starts

Errors name the file and the line of the offending entry.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from echoagent.errors import ConfigurationError


@dataclass(frozen=True)
class ScriptLine:
    user: str
    at: float | None = None  # absolute playout time
    after: float = 1.0  # seconds after the previous agent reply finished
    barge_in: float | None = None  # seconds after the previous agent reply started
    line: int = 0  # where it came from in the file (1-based), for messages


DEMO_SCRIPT: tuple[ScriptLine, ...] = (
    ScriptLine("Hi there! Who are you?", after=0.5),
    ScriptLine("Can you raise both hands?", after=0.8),
    ScriptLine("Play some music, let's dance!", after=0.8),
    ScriptLine("Tell me a long story about where you come from.", after=6.0),
    ScriptLine("Sorry, wait. Stop the music please.", barge_in=2.0),
    ScriptLine("Thanks, that's all. Goodbye!", after=0.8),
)

_KEYS = {"user", "at", "after", "barge_in"}


def _entry_lines(text: str) -> list[int]:
    """1-based line numbers where each top-level list entry starts (YAML or JSON)."""
    try:
        node = yaml.compose(text)
    except yaml.YAMLError:
        return []
    if node is None or not isinstance(node, yaml.SequenceNode):
        return []
    return [item.start_mark.line + 1 for item in node.value]


def _number(value: Any, key: str, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
        raise ConfigurationError(f"{where}: '{key}' must be a non-negative number of seconds, got {value!r}")
    return float(value)


def parse_script(text: str, source: str = "<script>") -> list[ScriptLine]:
    try:
        data = json.loads(text) if source.endswith(".json") else yaml.safe_load(text)
    except json.JSONDecodeError as err:
        raise ConfigurationError(f"{source}:{err.lineno}: not valid JSON: {err.msg}") from err
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = f":{mark.line + 1}" if mark is not None else ""
        raise ConfigurationError(f"{source}{line}: not valid YAML: {getattr(err, 'problem', err)}") from err
    if not isinstance(data, list) or not data:
        raise ConfigurationError(f"{source}:1: a script is a non-empty list of user lines")
    starts = _entry_lines(text)
    out: list[ScriptLine] = []
    for i, entry in enumerate(data):
        lineno = starts[i] if i < len(starts) else 0
        where = f"{source}:{lineno}" if lineno else f"{source}: entry {i + 1}"
        if isinstance(entry, str):
            entry = {"user": entry}
        if not isinstance(entry, dict):
            raise ConfigurationError(f"{where}: each entry must be a mapping with a 'user' line")
        unknown = set(entry) - _KEYS
        if unknown:
            raise ConfigurationError(
                f"{where}: unknown key(s) {sorted(unknown)}; allowed: {sorted(_KEYS)}"
            )
        user = entry.get("user")
        if not isinstance(user, str) or not user.strip():
            raise ConfigurationError(f"{where}: 'user' must be a non-empty string")
        timing = [k for k in ("at", "barge_in") if k in entry]
        if len(timing) > 1:
            raise ConfigurationError(f"{where}: use only one of 'at' and 'barge_in'")
        out.append(
            ScriptLine(
                user=user.strip(),
                at=_number(entry["at"], "at", where) if "at" in entry else None,
                after=_number(entry.get("after", 1.0), "after", where),
                barge_in=_number(entry["barge_in"], "barge_in", where) if "barge_in" in entry else None,
                line=lineno,
            )
        )
    return out


def load_script(path: str | Path) -> list[ScriptLine]:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        raise ConfigurationError(f"cannot read script {p}: {err.strerror}") from err
    return parse_script(text, source=str(p))
