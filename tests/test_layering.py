"""The dependency rule, checked on the source (ast, nothing is imported).

    tools_schema  <-  echoagent runtime  <-  echoagent offline packages  <-  adapters  <-  cli

* (a) the core package (``echoagent`` except ``echoagent.cli``) never imports ``adapters``;
* (b) no runtime module reaches the offline packages (training, evaluation, corpus), not
  even through other modules (transitively, counting imports inside functions too);
* (c) ``import echoagent`` does not load torch: no module-level import chain from
  ``echoagent/__init__.py`` reaches torch (``tests/test_package.py`` confirms it in a
  subprocess).

The rules are data (below); extend them there. `import_graph` is reusable.
"""

from __future__ import annotations

import ast
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("echoagent", "adapters", "tools_schema")  # the graph's nodes: their modules

# Packages a runtime module may not reach (rule b). Everything in `echoagent` that is not
# listed here and is not `OFFLINE_ENTRY_POINTS` is runtime.
OFFLINE_PACKAGES = ("echoagent.training", "echoagent.eval", "echoagent.corpus")
OFFLINE_ENTRY_POINTS = ("echoagent.cli",)  # the command line wires every layer

# Layers and the layers each may import (rule a and its extensions). A module belongs to
# the layer of its longest matching prefix.
LAYERS: dict[str, str] = {
    "tools_schema": "schema",
    "echoagent": "core",
    "echoagent.cli": "cli",
    "adapters": "adapters",
}
ALLOWED: dict[str, set[str]] = {
    "schema": {"schema"},
    "core": {"schema", "core"},
    "adapters": {"schema", "core", "adapters"},
    "cli": {"schema", "core", "adapters", "cli"},
}
# Known violations of ALLOWED, to be removed: (importing package, imported package); each
# covers every module under the first that imports any module under the second.
KNOWN_VIOLATIONS: set[tuple[str, str]] = set()

# Modules that must not be loaded by `import echoagent` (rule c): torch, and the optional
# Ray Serve stack (`echoagent.serve_ray`, the `ray` extra).
HEAVY = ("torch", "ray", "fastapi")


@dataclass
class Imports:
    eager: set[str] = field(default_factory=set)  # executed when the module is imported
    lazy: set[str] = field(default_factory=set)  # inside functions or `if TYPE_CHECKING:`

    @property
    def all(self) -> set[str]:
        return self.eager | self.lazy


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _targets(node: ast.Import | ast.ImportFrom, module: str, is_package: bool,
             known: set[str]) -> list[str]:
    """The modules an import statement loads (the named module, or a submodule that a
    ``from package import name`` names)."""
    if isinstance(node, ast.Import):
        return [alias.name for alias in node.names]
    base = node.module or ""
    if node.level:  # relative: resolve against this module's package
        package = module.split(".") if is_package else module.split(".")[:-1]
        anchor = package[: len(package) - (node.level - 1)]
        base = ".".join([*anchor, base] if base else anchor)
    out = [base]
    out += [f"{base}.{alias.name}" for alias in node.names if f"{base}.{alias.name}" in known]
    return out


def _with_parents(name: str) -> Iterable[str]:
    """Importing ``a.b.c`` runs ``a`` and ``a.b`` first."""
    parts = name.split(".")
    for i in range(1, len(parts) + 1):
        yield ".".join(parts[:i])


def import_graph(packages: Iterable[str] = PACKAGES) -> dict[str, Imports]:
    """module -> the modules it imports (ours and third-party, parents included)."""
    files = {module_name(p): p for pkg in packages for p in (ROOT / pkg).rglob("*.py")
             if ".venv" not in p.parts and "build" not in p.parts}
    known = set(files)
    graph: dict[str, Imports] = {}
    for module, path in files.items():
        imports = Imports()
        tree = ast.parse(path.read_text(), filename=str(path))
        _collect(tree, True, imports, module, path.name == "__init__.py", known)
        imports.eager.discard(module)
        imports.lazy.discard(module)
        graph[module] = imports
    return graph


def _collect(node: ast.AST, eager: bool, imports: Imports, module: str, is_package: bool,
             known: set[str]) -> None:
    """Add the imports under ``node`` to ``imports``; function bodies and ``if
    TYPE_CHECKING:`` blocks are lazy (not run when the module is imported)."""
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        bucket = imports.eager if eager else imports.lazy
        for target in _targets(node, module, is_package, known):
            bucket.update(_with_parents(target))
        return
    if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
        eager = False
    if isinstance(node, ast.If) and _is_type_checking(node.test):
        for child in node.body:
            _collect(child, False, imports, module, is_package, known)
        for child in node.orelse:
            _collect(child, eager, imports, module, is_package, known)
        return
    for child in ast.iter_child_nodes(node):
        _collect(child, eager, imports, module, is_package, known)


def _within(name: str, prefixes: Iterable[str]) -> bool:
    return any(name == p or name.startswith(p + ".") for p in prefixes)


def _known(module: str, target: str) -> bool:
    return any(_within(module, [src]) and _within(target, [dst]) for src, dst in KNOWN_VIOLATIONS)


def layer_of(module: str) -> str | None:
    matches = [p for p in LAYERS if _within(module, [p])]
    return LAYERS[max(matches, key=len)] if matches else None


def is_runtime(module: str) -> bool:
    return (_within(module, ["echoagent"])
            and not _within(module, OFFLINE_PACKAGES + OFFLINE_ENTRY_POINTS))


def reach(graph: dict[str, Imports], start: str, eager_only: bool = False,
          stop: Iterable[str] = ()) -> dict[str, str]:
    """Every module reachable from ``start``, each with the module that imported it."""
    parent: dict[str, str] = {start: ""}
    todo = [start]
    while todo:
        current = todo.pop()
        node = graph.get(current)
        if node is None or _within(current, stop):
            continue
        for nxt in sorted(node.eager if eager_only else node.all):
            if nxt not in parent:
                parent[nxt] = current
                todo.append(nxt)
    return parent


def chain(parent: dict[str, str], end: str) -> str:
    path = [end]
    while parent[path[-1]]:
        path.append(parent[path[-1]])
    return " -> ".join(reversed(path))


@pytest.fixture(scope="module")
def graph() -> dict[str, Imports]:
    return import_graph()


def test_the_graph_sees_the_packages_and_their_lazy_imports(graph: dict[str, Imports]) -> None:
    # The rules below are only as good as the graph: make sure it sees what we know is there.
    assert "echoagent.generator.local" in graph and "adapters.transport" in graph
    assert "echoagent.generator.base" in graph["echoagent.generator.local"].eager
    assert "echoagent.generator.engine" in graph["echoagent.generator.local"].lazy  # in functions
    assert "torch" in graph["echoagent.generator.engine"].eager
    assert "echoagent.training.loop" in graph["echoagent.cli"].all
    assert "echoagent.corpus.clips" in graph["echoagent.corpus.builtin_exemplars"].eager


def test_layers_import_only_the_layers_below(graph: dict[str, Imports]) -> None:
    bad = sorted(
        (module, target)
        for module, imports in graph.items()
        for target in imports.all
        if (src := layer_of(module)) is not None and (dst := layer_of(target)) is not None
        and dst not in ALLOWED[src] and not _known(module, target)
    )
    assert not bad, f"imports against the layering: {bad}"


def test_known_violations_are_still_real(graph: dict[str, Imports]) -> None:
    # Delete an entry once the import is gone, so the list never hides a new one.
    stale = sorted((src, dst) for src, dst in KNOWN_VIOLATIONS
                   if not any(_within(m, [src]) and _within(t, [dst])
                              for m, imports in graph.items() for t in imports.all))
    assert not stale, f"fixed: remove from KNOWN_VIOLATIONS: {stale}"


def test_runtime_never_reaches_training_evaluation_or_corpus(graph: dict[str, Imports]) -> None:
    bad = []
    for module in sorted(m for m in graph if is_runtime(m)):
        # Paths through a known violation are not followed (each is reported on its own).
        parent = reach(graph, module, stop=[dst for _, dst in KNOWN_VIOLATIONS])
        bad += [chain(parent, m) for m in parent if _within(m, OFFLINE_PACKAGES)]
    assert not bad, "runtime -> offline package:\n" + "\n".join(bad[:20])


def test_offline_packages_are_classified_as_such() -> None:
    assert not is_runtime("echoagent.training.generator")
    assert not is_runtime("echoagent.eval.latency")
    assert not is_runtime("echoagent.corpus.builtin_exemplars")
    assert not is_runtime("echoagent.cli")
    assert is_runtime("echoagent.generator.local") and is_runtime("echoagent")
    assert layer_of("echoagent.sim.run") == "core" and layer_of("echoagent.cli") == "cli"


def test_import_echoagent_does_not_load_torch(graph: dict[str, Imports]) -> None:
    parent = reach(graph, "echoagent", eager_only=True)
    heavy = [chain(parent, m) for m in parent if _within(m, HEAVY)]
    assert not heavy, "module-level import chain to torch:\n" + "\n".join(heavy)


def test_the_rule_catches_a_violation(tmp_path: Path) -> None:
    # The checks fail for a runtime module that reaches training through another module.
    fake = {
        "echoagent.generator.local": Imports(lazy={"echoagent.motion.helper"}),
        "echoagent.motion.helper": Imports(eager={"echoagent.training", "echoagent.training.loop"}),
        "echoagent.training.loop": Imports(eager={"torch"}),
    }
    parent = reach(fake, "echoagent.generator.local")
    assert chain(parent, "echoagent.training.loop") == (
        "echoagent.generator.local -> echoagent.motion.helper -> echoagent.training.loop")
    assert "torch" not in reach(fake, "echoagent.generator.local", eager_only=True)
