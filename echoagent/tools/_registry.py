"""`ToolRegistry`: the explicit set of tools (and the action library) a session offers."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from types import MappingProxyType

from echoagent.tools._actions import ActionLibrary
from echoagent.tools._errors import ToolDefinitionError
from echoagent.tools._spec import ToolSpec


class ToolRegistry:
    """Tools by name, in registration order, plus the `ActionLibrary` that
    ``send_action`` draws from. Nothing registers itself: build one with
    `default_registry()` (all installed plugins) or fill it by hand.

    Iterating yields the `ToolSpec`s; exporters take a registry or any iterable of specs.
    """

    def __init__(self, actions: ActionLibrary | None = None) -> None:
        self._tools: dict[str, ToolSpec] = {}
        self.actions = actions if actions is not None else ActionLibrary()
        self.warnings: list[str] = []  # plugin problems met while building this registry

    def add(self, spec: ToolSpec, *, replace: bool = False) -> ToolSpec:
        """Register ``spec``; a name already present is refused unless ``replace``."""
        if not isinstance(spec, ToolSpec):
            raise ToolDefinitionError(f"expected a ToolSpec, got {type(spec).__name__}")
        existing = self._tools.get(spec.name)
        if existing is not None and not replace:
            owner = f" by plugin {existing.plugin!r}" if existing.plugin else ""
            raise ToolDefinitionError(
                f"a tool named {spec.name!r} is already registered{owner}; "
                "pass replace=True to override it"
            )
        self._tools[spec.name] = spec
        return spec

    def remove(self, name: str) -> ToolSpec:
        return self._tools.pop(name)

    def get(self, name: str) -> ToolSpec | None:
        return self._tools.get(name)

    def __getitem__(self, name: str) -> ToolSpec:
        try:
            return self._tools[name]
        except KeyError:
            raise KeyError(f"unknown tool {name!r}; known: {', '.join(self._tools)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._tools

    def __iter__(self) -> Iterator[ToolSpec]:
        return iter(tuple(self._tools.values()))

    def __len__(self) -> int:
        return len(self._tools)

    def names(self) -> tuple[str, ...]:
        return tuple(self._tools)

    def view(self) -> Mapping[str, ToolSpec]:
        """A read-only live view by name."""
        return MappingProxyType(self._tools)

    def __repr__(self) -> str:
        return f"ToolRegistry(tools=[{', '.join(self._tools)}], actions={len(self.actions)})"
