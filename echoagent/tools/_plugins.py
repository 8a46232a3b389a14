"""Plugins: installed packages that add tools and actions through the entry-point group
``echoagent.plugins``. The built-ins register through the same path.

A plugin is a callable taking a `Registrar`, or an object with a ``register(registrar)``
method::

    # pyproject.toml of your package
    [project.entry-points."echoagent.plugins"]
    mine = "my_package:plugin"

    def plugin(registrar: Registrar) -> None:
        registrar.add_action("bow", "a polite bow", kind="gesture", exemplar="/path/bow.bvh")
        registrar.add_tool(my_tool)

Loading is forgiving: a plugin that fails to import, raises, or registers something
invalid or duplicated yields one `PluginWarning` naming it, and everything else loads.
Within a plugin, valid items still load when a sibling is refused; a plugin that raises
is dropped entirely (what it registered before raising is rolled back).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from importlib.metadata import EntryPoint, entry_points
from typing import Any, Protocol, runtime_checkable

from echoagent.tools._actions import Action, ActionKind, ActionLibrary
from echoagent.tools._decorator import tool
from echoagent.tools._errors import PluginWarning, ToolDefinitionError
from echoagent.tools._registry import ToolRegistry
from echoagent.tools._spec import ToolSpec

ENTRY_POINT_GROUP = "echoagent.plugins"
BUILTIN_ENTRY_POINT = EntryPoint(
    name="builtin", value="echoagent.tools.builtin:plugin", group=ENTRY_POINT_GROUP
)

ToolFactory = Callable[[ActionLibrary], ToolSpec]
"""Builds a tool from the final action library (after every plugin has loaded)."""


@runtime_checkable
class PluginObject(Protocol):
    def register(self, registrar: Registrar) -> None: ...


Plugin = Callable[["Registrar"], None] | PluginObject


@dataclass
class Registrar:
    """What a plugin receives. Methods never raise: a refused item is recorded and
    reported in the plugin's warning, and the plugin's other items still load."""

    plugin: str
    tools: list[tuple[ToolSpec, bool]] = field(default_factory=list)
    actions: list[tuple[Action, bool]] = field(default_factory=list)
    factories: list[ToolFactory] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)

    def add_tool(self, spec: ToolSpec | Callable[..., Any], *, replace: bool = False) -> None:
        """Add a `ToolSpec`, or a typed function (turned into one with ``@tool``)."""
        try:
            built = spec if isinstance(spec, ToolSpec) else tool(spec)
        except ToolDefinitionError as err:
            self.problems.append(str(err))
            return
        self.tools.append((_owned(built, self.plugin), replace))

    def add_action(
        self,
        name: str,
        description: str,
        *,
        kind: ActionKind,
        exemplar: str,
        duration_s: float = 2.0,
        replace: bool = False,
    ) -> None:
        """Add an action to the library (and so to ``send_action``'s enum)."""
        try:
            action = Action(name, description, kind, exemplar, duration_s, plugin=self.plugin)
        except (ToolDefinitionError, TypeError) as err:
            self.problems.append(str(err))
            return
        self.actions.append((action, replace))

    def add_tool_factory(self, factory: ToolFactory) -> None:
        """Add a tool whose definition depends on the final action library."""
        self.factories.append(factory)


def _owned(spec: ToolSpec, plugin: str) -> ToolSpec:
    return spec if spec.plugin == plugin else replace(spec, plugin=plugin)


@dataclass(frozen=True)
class PluginSource:
    """A plugin to load: a name, and how to get the plugin object (lazily, so an import
    error is caught and reported)."""

    name: str
    load: Callable[[], Any]
    origin: str = ""  # e.g. "my_package:plugin", for messages

    @classmethod
    def from_entry_point(cls, ep: EntryPoint) -> PluginSource:
        return cls(name=ep.name, load=ep.load, origin=ep.value)

    @classmethod
    def from_object(cls, name: str, plugin: Plugin) -> PluginSource:
        return cls(name=name, load=lambda: plugin, origin=repr(plugin))


def _entry_point_order(ep: EntryPoint) -> tuple[str, str, str]:
    # Two distributions claiming one plugin name: the first by distribution name wins.
    dist = getattr(ep, "dist", None)
    return (ep.name, dist.name if dist is not None else "", ep.value)


def _discover() -> tuple[list[PluginSource], list[str]]:
    chosen: dict[str, EntryPoint] = {"builtin": BUILTIN_ENTRY_POINT}
    problems: list[str] = []
    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=_entry_point_order):
        taken = chosen.get(ep.name)
        if taken is None:
            chosen[ep.name] = ep
        elif taken.value != ep.value:  # the same entry point seen twice is harmless
            problems.append(
                f"echoagent plugin {ep.name!r} ({ep.value}) ignored: the name is already "
                f"used by {taken.value}"
            )
    ordered = sorted(chosen.values(), key=lambda ep: (ep.name != "builtin", ep.name))
    return [PluginSource.from_entry_point(ep) for ep in ordered], problems


def discover() -> list[PluginSource]:
    """Installed plugins: ``builtin`` first (so a plugin cannot shadow a built-in by
    accident), then the others by name. The name ``builtin`` always means echoagent's."""
    return _discover()[0]


def _label(source: PluginSource) -> str:
    origin = f" ({source.origin})" if source.origin else ""
    return f"echoagent plugin {source.name!r}{origin}"


def _warn(registry: ToolRegistry, message: str) -> None:
    registry.warnings.append(message)
    warnings.warn(message, PluginWarning, stacklevel=3)


def _run_plugin(source: PluginSource) -> Registrar | str:
    """The plugin's registrations, or why it could not run at all."""
    try:
        obj = source.load()
    except Exception as err:
        return f"failed to import: {type(err).__name__}: {err}"
    registrar = Registrar(plugin=source.name)
    register = obj.register if isinstance(obj, PluginObject) else obj
    if not callable(register):
        return f"is not callable and has no register() method (got {type(obj).__name__})"
    try:
        register(registrar)
    except Exception as err:
        return f"raised {type(err).__name__}: {err}"
    return registrar


def load_plugins(registry: ToolRegistry, sources: Iterable[PluginSource]) -> ToolRegistry:
    """Load ``sources`` in order into ``registry`` (and its action library), then build
    the deferred tools. Problems become `PluginWarning`s and ``registry.warnings``."""
    factories: list[tuple[PluginSource, ToolFactory]] = []
    for source in sources:
        outcome = _run_plugin(source)
        if isinstance(outcome, str):
            _warn(registry, f"{_label(source)} {outcome}; none of its tools or actions loaded")
            continue
        problems = list(outcome.problems)
        for action, replace_ in outcome.actions:
            try:
                registry.actions.add(action, replace=replace_)
            except ToolDefinitionError as err:
                problems.append(str(err))
        for spec, replace_ in outcome.tools:
            try:
                registry.add(spec, replace=replace_)
            except ToolDefinitionError as err:
                problems.append(str(err))
        factories.extend((source, f) for f in outcome.factories)
        if problems:
            _warn(
                registry,
                f"{_label(source)} loaded in part; refused: " + "; ".join(problems),
            )
    for source, factory in factories:
        try:
            registry.add(_owned(factory(registry.actions), source.name))
        except Exception as err:
            _warn(registry, f"{_label(source)}: a deferred tool failed: {type(err).__name__}: {err}")
    return registry


def default_registry() -> ToolRegistry:
    """A fresh registry with every installed plugin loaded (built-ins included).
    Nothing is cached: each call builds new objects."""
    sources, problems = _discover()
    registry = ToolRegistry()
    for message in problems:
        _warn(registry, message)
    return load_plugins(registry, sources)


def builtin_registry() -> ToolRegistry:
    """Only the built-ins, whatever is installed: for docs, goldens and reproducible tests."""
    return load_plugins(ToolRegistry(), [PluginSource.from_entry_point(BUILTIN_ENTRY_POINT)])


def build_registry(plugins: Iterable[tuple[str, Plugin]], *, builtins: bool = True) -> ToolRegistry:
    """A registry from plugin objects in hand (no entry points), e.g. in an app or a test."""
    sources = [PluginSource.from_entry_point(BUILTIN_ENTRY_POINT)] if builtins else []
    sources += [PluginSource.from_object(name, p) for name, p in plugins]
    return load_plugins(ToolRegistry(), sources)
