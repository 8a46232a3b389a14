"""The action library: every body action `send_action` can trigger.

A *gesture* plays once (its exemplar clip's length, about `duration_s`) and the avatar
falls back to its current posture. A *posture* is a mood (angry, sad, neutral) that
changes how the avatar holds itself and persists until another posture replaces it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

from echoagent.tools._errors import ToolDefinitionError

ActionKind = Literal["gesture", "posture"]

BUILTIN_EXEMPLAR_PREFIX = "builtin:"
"""Exemplar refs of built-in actions are ``"builtin:<name>"`` (procedural clips)."""

_ACTION_NAME = re.compile(r"^[a-z][a-z0-9_]{0,63}$")


@dataclass(frozen=True, slots=True)
class Action:
    """One entry of the action library.

    ``exemplar`` points at the reference clip that conditions the generator:
    ``"builtin:<name>"`` for built-ins, a ``.bvh``/``.npz`` file path for plugins (resolved
    by ``echoagent.motion.exemplars.load_exemplar`` when the action first plays, so the
    file need not exist when the plugin registers).
    """

    name: str
    description: str  # one line, written for the LLM
    kind: ActionKind
    exemplar: str
    duration_s: float = 2.0  # default play length; postures: the transition into the mood
    plugin: str = ""  # the plugin that registered it

    def __post_init__(self) -> None:
        if not _ACTION_NAME.fullmatch(self.name):
            raise ToolDefinitionError(
                f"action name {self.name!r} must be snake_case: a lowercase letter, then "
                "lowercase letters, digits or '_' (at most 64)"
            )
        if self.kind not in ("gesture", "posture"):
            raise ToolDefinitionError(
                f"action {self.name!r}: kind must be 'gesture' or 'posture', not {self.kind!r}"
            )
        if not self.description.strip() or "\n" in self.description:
            raise ToolDefinitionError(f"action {self.name!r}: description must be one non-empty line")
        if not self.exemplar:
            raise ToolDefinitionError(f"action {self.name!r}: exemplar reference is empty")
        if not self.duration_s > 0:
            raise ToolDefinitionError(f"action {self.name!r}: duration_s must be > 0")

    @property
    def is_builtin_exemplar(self) -> bool:
        return self.exemplar.startswith(BUILTIN_EXEMPLAR_PREFIX)


class ActionLibrary:
    """An ordered, explicit collection of actions (registration order is enum order)."""

    def __init__(self, actions: Iterable[Action] = ()) -> None:
        self._actions: dict[str, Action] = {}
        for action in actions:
            self.add(action)

    def add(self, action: Action, *, replace: bool = False) -> Action:
        """Register ``action``; a name already present is refused unless ``replace``."""
        existing = self._actions.get(action.name)
        if existing is not None and not replace:
            owner = f" by plugin {existing.plugin!r}" if existing.plugin else ""
            raise ToolDefinitionError(
                f"an action named {action.name!r} is already registered{owner}; "
                "pass replace=True to override it"
            )
        self._actions[action.name] = action
        return action

    def get(self, name: str) -> Action | None:
        return self._actions.get(name)

    def __getitem__(self, name: str) -> Action:
        try:
            return self._actions[name]
        except KeyError:
            raise KeyError(f"unknown action {name!r}; known: {', '.join(self._actions)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._actions

    def __iter__(self) -> Iterator[Action]:
        return iter(tuple(self._actions.values()))

    def __len__(self) -> int:
        return len(self._actions)

    def names(self) -> tuple[str, ...]:
        return tuple(self._actions)

    def gestures(self) -> tuple[Action, ...]:
        return tuple(a for a in self._actions.values() if a.kind == "gesture")

    def postures(self) -> tuple[Action, ...]:
        return tuple(a for a in self._actions.values() if a.kind == "posture")

    def view(self) -> Mapping[str, Action]:
        """A read-only live view by name."""
        return MappingProxyType(self._actions)

    def copy(self) -> ActionLibrary:
        return ActionLibrary(self._actions.values())

    def __repr__(self) -> str:
        return f"ActionLibrary({', '.join(self._actions)})"
