"""One program model for every consumer (issue 11, items 1-2).

* no module reaches into another package's private names (an import of
  ``_name``, ``module._name``, or a private attribute that only another
  package's classes define, as ``target._cache = None`` was);
* the front end's entry points are called only from :mod:`glslx.program`
  and the front end itself, so no consumer builds a program of its own;
* ``glslx check`` and :func:`glslx.check` run one orchestration module
  (:mod:`glslx.checking`); that they agree on every corpus program is
  ``tests/test_api_check.py``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "glslx"
MODULES = sorted(PACKAGE.rglob("*.py"))

#: the front end: bytes to preprocessed text to AST to Analysis
FRONT_END = {PACKAGE / "frontend.py"} | set((PACKAGE / "syntax").rglob("*.py")) | set(
    (PACKAGE / "semantic").rglob("*.py"))
#: the entry points of the front end, by the module that defines them
ENTRY_POINTS = {
    "glslx.frontend": {"run_front_end", "front_end_bytes", "preprocess_with", "align_program_dialect",
                       "source_from_bytes"},
    "glslx.syntax.preprocess": {"preprocess"},
    "glslx.syntax.parser": {"parse", "parse_text"},
    "glslx.semantic": {"analyze"},
    "glslx.semantic.checker": {"analyze"},
}


def _module_name(path: Path) -> list[str]:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return parts[:-1] if parts[-1] == "__init__" else parts


def _area(dotted: str) -> str:
    """The package (or top-level module) of ``glslx.x.y``: ``x``."""
    parts = dotted.split(".")
    return parts[1] if len(parts) > 1 else ""


def _is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def _imports(path: Path):
    """``(line, target module, imported name or None, alias)`` of every glslx import of ``path``."""
    tree = ast.parse(path.read_text(), str(path))
    parts = _module_name(path)
    package = parts if path.name == "__init__.py" else parts[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target == "glslx" or target.startswith("glslx."):
                for alias in node.names:
                    yield node.lineno, target, alias.name, alias.asname or alias.name
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("glslx"):
                    yield node.lineno, alias.name, None, alias.asname or alias.name.split(".")[0]


def _private_attributes_by_area() -> dict[str, set[str]]:
    """The private attributes each package's classes set on themselves (``self._x = ...``)."""
    table: dict[str, set[str]] = {}
    for path in MODULES:
        area = _area(".".join(_module_name(path)))
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store) and _is_private(node.attr)
                    and isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")):
                table.setdefault(area, set()).add(node.attr)
    return table


def _private_reaches() -> list[str]:
    found = []
    own_attributes = _private_attributes_by_area()
    for path in MODULES:
        here = ".".join(_module_name(path))
        area = _area(here)
        rel = path.relative_to(ROOT)
        modules = {}  # local name -> glslx module it names
        for line, target, name, alias in _imports(path):
            full = f"{target}.{name}" if name else target
            if name is not None and _is_private(name) and _area(full) != area:
                found.append(f"{rel}:{line}: from {target} import {name}")
            modules[alias] = full
        elsewhere = set().union(*(names for other, names in own_attributes.items() if other != area))
        mine = own_attributes.get(area, set())
        for node in ast.walk(ast.parse(path.read_text())):
            if not (isinstance(node, ast.Attribute) and _is_private(node.attr)):
                continue
            if isinstance(node.value, ast.Name) and node.value.id in modules:
                if _area(modules[node.value.id]) != area:
                    found.append(f"{rel}:{node.lineno}: {node.value.id}.{node.attr}")
            elif not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")):
                if node.attr in elsewhere and node.attr not in mine:
                    found.append(f"{rel}:{node.lineno}: .{node.attr} (a private attribute of another package)")
    return found


def test_no_module_reaches_into_another_packages_private_names():
    assert _private_reaches() == []


def test_the_private_name_check_finds_a_reach(tmp_path, monkeypatch):
    """The check above can fail: a module importing another package's
    private name, or setting its private attribute, is found."""
    fake = tmp_path / "glslx"
    (fake / "bench").mkdir(parents=True)
    (fake / "gl").mkdir()
    (fake / "bench" / "x.py").write_text(
        "from ..verify.run import _set_interp_uniforms\nfrom ..gl import render\n"
        "render._helper()\ndef f(target):\n    target._cache = None\n")
    (fake / "gl" / "render.py").write_text("class T:\n    def __init__(self):\n        self._cache = 1\n")
    monkeypatch.setitem(globals(), "ROOT", tmp_path)
    monkeypatch.setitem(globals(), "MODULES", sorted(fake.rglob("*.py")))
    found = _private_reaches()
    assert len(found) == 3, found
    assert "_set_interp_uniforms" in found[0] and "render._helper" in found[1] and "_cache" in found[2]


def _front_end_calls(paths) -> list[str]:
    """Calls of a front-end entry point (imported by name, or as an
    attribute of the module that defines it) in ``paths``."""
    found = []
    for path in paths:
        rel = path.relative_to(ROOT)
        names = {}  # local name -> entry point
        modules = {}  # local name -> module with entry points
        for _line, target, name, alias in _imports(path):
            if name is not None and name in ENTRY_POINTS.get(target, ()):
                names[alias] = f"{target}.{name}"
            full = f"{target}.{name}" if name else target
            if full in ENTRY_POINTS:
                modules[alias] = full
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.Call):
                continue
            func = node.func
            if isinstance(func, ast.Name) and func.id in names:
                found.append(f"{rel}:{node.lineno}: {names[func.id]}")
            elif (isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name)
                  and func.value.id in modules and func.attr in ENTRY_POINTS[modules[func.value.id]]):
                found.append(f"{rel}:{node.lineno}: {modules[func.value.id]}.{func.attr}")
    return found


def test_only_the_program_model_runs_the_front_end():
    consumers = [p for p in MODULES if p not in FRONT_END and p != PACKAGE / "program.py"]
    assert _front_end_calls(consumers) == []


def test_the_front_end_check_finds_a_call(tmp_path, monkeypatch):
    fake = tmp_path / "glslx" / "verify"
    fake.mkdir(parents=True)
    (fake / "x.py").write_text(
        "from ..frontend import run_front_end\nfrom ..syntax import parser\n"
        "def f(s):\n    run_front_end(s)\n    parser.parse_text('')\n")
    monkeypatch.setitem(globals(), "ROOT", tmp_path)
    assert [line.split(": ")[1] for line in _front_end_calls([fake / "x.py"])] == [
        "glslx.frontend.run_front_end", "glslx.syntax.parser.parse_text"]


def test_the_program_model_runs_the_front_end_once_per_shader(monkeypatch):
    import glslx.frontend as frontend
    from glslx.program import Program

    runs = []
    real = frontend.run_front_end
    monkeypatch.setattr(frontend, "run_front_end", lambda *a, **kw: runs.append(a[0].path) or real(*a, **kw))
    import glslx.program as model

    monkeypatch.setattr(model, "run_front_end", frontend.run_front_end)
    program = Program.from_sources({
        "a.vert": "varying vec2 uv;\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }",
        "a.frag": "varying vec3 uv;\nvoid main() { gl_FragColor = vec4(uv, 1.0); }"})
    assert runs == ["a.vert", "a.frag"]
    assert [d.code for d in program.diagnostics] == ["L002"]
    assert program.link_diagnostics is program.link_diagnostics  # linked once
    assert program.stages == ["vertex", "fragment"] and len(program.analyses("fragment")) == 1


def test_the_api_takes_a_program():
    import glslx
    from glslx.program import Program

    sources = {"a.vert": "varying vec2 uv;\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }",
               "a.frag": "varying vec3 uv;\nvoid main() { gl_FragColor = vec4(uv, 1.0); }"}
    program = Program.from_sources(sources)
    assert [d.code for d in glslx.check(program, isolated=True)] == ["L002"]
    assert glslx.translate(program, "330 core").sources == glslx.translate(sources, "330 core").sources


@pytest.mark.parametrize("entry", ["cli", "api"])
def test_check_runs_one_orchestration_module(entry, monkeypatch):
    """The command line and the API both go through glslx.checking.check_files."""
    import glslx
    import glslx.checking as checking
    from glslx.cli import main

    calls = []
    real = checking.check_files
    monkeypatch.setattr(checking, "check_files", lambda *a, **kw: calls.append(1) or real(*a, **kw))
    if entry == "api":
        glslx.check("void main() { gl_FragColor = vec4(1.0); }", "a.frag", isolated=True)
    else:
        main(["check", "--isolated", "--no-summary", str(ROOT / "corpus" / "lambert" / "lambert-broken.vert")])
    assert calls == [1]


def test_the_language_server_view_is_a_program(tmp_path):
    from glslx.server.documents import Workspace, path_to_uri

    vert, frag = tmp_path / "a.vert", tmp_path / "a.frag"
    vert.write_text("varying vec2 uv;\nvoid main() { uv = vec2(0.0); gl_Position = ftransform(); }\n")
    frag.write_text("varying vec3 uv;\nvoid main() { gl_FragColor = vec4(uv, 1.0); }\n")
    workspace = Workspace()
    workspace.open(path_to_uri(str(frag)), frag.read_text(), 1)
    program = workspace.program(path_to_uri(str(frag))).program
    assert sorted(program.stages) == ["fragment", "vertex"]
    assert [d.code for d in program.link_diagnostics] == ["L002"]


def test_verify_reads_the_program_once_for_both_back_ends(tmp_path, monkeypatch, capsys):
    """``glslx verify`` builds the Program that its compile check reads and
    hands it to both renderers: the interpreter does not read the shaders
    again (the GL back end's translation reads them for the target)."""
    import glslx.verify.run as run
    from glslx.verify.cli import main

    def again(*args, **kwargs):
        raise AssertionError("the shaders were read a second time")

    monkeypatch.setattr(run, "verify_program", again)
    corpus = ROOT / "corpus" / "lambert"
    status = main([str(corpus / "lambert.vert"), str(corpus / "lambert.frag"), "--out", str(tmp_path),
                   "--size", "16x16", "--quiet"])
    assert status == 0, capsys.readouterr()
