"""glslx's modules import each other without cycles.

The graph is built from the source with :mod:`ast`, not by importing:

* every ``import`` and ``from ... import`` counts, at module level or inside
  a function (a function-level import is still a dependency; it only defers
  it), except those under ``if TYPE_CHECKING:``, which never run;
* ``from package import name`` is an edge to ``package.name`` when that is a
  module, else to ``package``;
* the implicit import of a module's parent packages is not an edge (every
  module would depend on ``glslx/__init__.py``), and neither are imports by
  a computed name (``importlib.import_module``): the lint rules and the
  diagnostic-code phases are loaded that way, as plug-ins, by the registries
  that list them.

Two graphs are checked: the modules, and the packages (each subpackage of
``glslx`` one node; each top-level module its own node), so that two
packages do not lean on each other through different modules.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import glslx

ROOT = Path(glslx.__file__).parent

#: Cycles that are known and owned by an open issue item; each is removed
#: here when it is broken (none is left).
KNOWN_PACKAGE_CYCLES: list[set[str]] = []


def _modules() -> dict[str, Path]:
    found = {}
    for path in sorted(ROOT.rglob("*.py")):
        parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


class _Imports(ast.NodeVisitor):
    """The import statements of one module, less those under ``if TYPE_CHECKING:``."""

    def __init__(self):
        self.found: list[ast.Import | ast.ImportFrom] = []

    def visit_If(self, node: ast.If) -> None:
        if "TYPE_CHECKING" in ast.unparse(node.test):
            for child in node.orelse:
                self.visit(child)
        else:
            self.generic_visit(node)

    def visit_Import(self, node: ast.Import) -> None:
        self.found.append(node)

    visit_ImportFrom = visit_Import

    # no import hides in an expression: skip walking them
    def visit_Expr(self, node: ast.Expr) -> None:
        pass


def _imports(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    collector = _Imports()
    collector.visit(ast.parse(path.read_text(encoding="utf-8")))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    targets: set[str] = set()
    for node in collector.found:
        if isinstance(node, ast.Import):
            targets.update(alias.name for alias in node.names)
        else:
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                origin = ".".join(base + ([node.module] if node.module else []))
            else:
                origin = node.module or ""
            for alias in node.names:
                submodule = f"{origin}.{alias.name}"
                targets.add(submodule if submodule in modules else origin)
    return {t for t in targets if t in modules and t != name}


@cache
def _graph() -> dict[str, set[str]]:
    modules = _modules()
    return {name: _imports(name, path, modules) for name, path in modules.items()}


def _package_of(module: str) -> str:
    parts = module.split(".")
    if len(parts) >= 2 and (ROOT / parts[1]).is_dir():
        return ".".join(parts[:2])
    return module


def _package_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    packages: dict[str, set[str]] = {}
    for module, targets in graph.items():
        edges = packages.setdefault(_package_of(module), set())
        edges.update(_package_of(t) for t in targets if _package_of(t) != _package_of(module))
    return packages


def _cycles(graph: dict[str, set[str]]) -> list[set[str]]:
    """The strongly connected components of more than one node (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[set[str]] = []
    counter = 0

    def visit(node: str) -> None:
        nonlocal counter
        index[node] = low[node] = counter
        counter += 1
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = set()
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.add(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(component)

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def _describe(cycle: set[str], graph: dict[str, set[str]]) -> str:
    edges = [f"{a} -> {b}" for a in sorted(cycle) for b in sorted(graph[a] & cycle)]
    return "; ".join(edges)


def test_the_graph_sees_function_level_and_relative_imports():
    graph = _graph()
    assert "glslx.semantic.constant" in graph["glslx.semantic.exprs"]  # inside a try at module level
    assert "glslx.usage" in graph["glslx.fix.cli"]  # inside a function
    assert "glslx.translate.plan" in graph["glslx.translate.context"]


def test_the_cycle_finder_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [{"a", "b", "c"}]


def test_no_module_import_cycle():
    graph = _graph()
    assert [_describe(c, graph) for c in _cycles(graph)] == []


def test_no_package_import_cycle_but_the_known_ones():
    graph = _package_graph(_graph())
    cycles = _cycles(graph)
    unknown = [_describe(c, graph) for c in cycles if c not in KNOWN_PACKAGE_CYCLES]
    assert unknown == []


def test_known_cycles_still_exist():
    # a known cycle that is gone must leave the list (so it cannot come back unseen)
    cycles = _cycles(_package_graph(_graph()))
    for known in KNOWN_PACKAGE_CYCLES:
        assert known in cycles, f"{sorted(known)} is no longer a cycle: remove it from KNOWN_PACKAGE_CYCLES"
