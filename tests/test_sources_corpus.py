"""The real-world-style corpus (``corpus/sources/``): each program's
``expected.txt`` holds the commands run on it with their exact output and
exit status; every translation it lists must also be accepted, compiled and
linked, by glslangValidator (the driver's text: ``-D`` macros and
``#include`` lines expanded, as an engine hands it over).

``expected.txt``::

    $ glslx check --output-format concise corpus/sources/x/a.vert corpus/sources/x/a.frag
    <standard output>
    [exit 0]

Every configuration of a translation (each combination of the macros its
inputs test and never define, each stage build of a one-file program) is
compiled and linked by glslangValidator and by the GL core context's driver
(Mesa llvmpipe through EGL here; it takes `#version 300 es` too).

``{out}`` in a command is a fresh directory; ``pytest --update-goldens``
rewrites the outputs and exit statuses.
"""

from __future__ import annotations

import io
import json
import os
import re
import shlex
import shutil
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

from glslx.cli import main
from glslx.source_cli import options_for_args
from glslx.source_options import for_driver
from glslx.stages import stage_from_filename

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "corpus" / "sources"
PROGRAMS = sorted(p.name for p in CORPUS.iterdir() if (p / "expected.txt").is_file())


def _commands(text: str) -> list[tuple[str, str, int]]:
    """(command, output, exit status) of each block."""
    blocks = []
    for chunk in text.split("$ glslx ")[1:]:
        command, _, rest = chunk.partition("\n")
        body, _, status = rest.rpartition("[exit ")
        blocks.append((command, body, int(status.split("]")[0])))
    return blocks


def _run(command: str, out_dir: Path) -> tuple[str, int]:
    args = [a.replace("{out}", str(out_dir)) for a in shlex.split(command)]
    stdout, stderr = io.StringIO(), io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with redirect_stdout(stdout), redirect_stderr(stderr):
            code = main(args)
    finally:
        os.chdir(cwd)
    output = stdout.getvalue()
    if args[0] == "translate":
        output += stderr.getvalue()  # the M-code report
    return output.replace(str(out_dir), "{out}"), code


def _inputs_of(command: str) -> list[Path]:
    return [ROOT / a for a in shlex.split(command)[1:] if (ROOT / a).is_file() and not a.endswith(".toml")
            and a.endswith((".vert", ".frag", ".glsl"))]


def _configurations(command: str, given: set[str]) -> list[tuple[str, dict, list]]:
    """(name, macros, builds) of every configuration the translation must
    compile in: each combination of the macros the inputs test and never
    define (``--variant`` ones when given), a one-file program's stage
    builds in each."""
    from glslx.conventions import convention_for
    from glslx.variants import derive, parse_variant

    inputs = _inputs_of(command)
    texts = [p.read_text() for p in inputs]
    convention = convention_for(str(inputs[0]), texts[0]) if len(inputs) == 1 and \
        stage_from_filename(inputs[0].name) is None else None
    builds = list(convention.builds) if convention else []
    given = given | {n for b in builds for n, _ in b.defines}
    words = shlex.split(command)
    variants = [parse_variant(words[i + 1]) for i, w in enumerate(words) if w == "--variant"]
    if not variants and "--one-configuration" not in words:
        variants = derive(texts, given)[0]
    if not variants:
        variants = derive([], given)[0]
    return [(v.name, dict(v.defines), builds) for v in variants]


def _validate_translation(command: str, out_dir: Path, no_gl: list) -> int:
    """glslangValidator (strict, the target version) compiles and links the
    translation in ``out_dir`` under every configuration, and so does the
    driver of a GL core context (Mesa llvmpipe here; without one, the
    command goes to ``no_gl``); the number of configurations checked."""
    from glslx.translate.validate import validate

    if shutil.which("glslangValidator") is None:
        pytest.fail("glslangValidator is not installed (scripts/setup installs it)")
    import argparse

    from glslx.source_cli import add_arguments

    parser = argparse.ArgumentParser()
    add_arguments(parser)
    known, _ = parser.parse_known_args([a for a in shlex.split(command)[1:]])
    # the engine's preludes as the translation wrote them (the manifest names
    # each output and the stages it goes before, after their #version)
    manifest = json.loads((out_dir / "interface.json").read_text())
    prelude_files = {entry["output"] for entry in manifest.get("preludes", [])}
    translated = {entry["file"]: (out_dir / entry["output"]).read_text() for entry in manifest.get("preludes", [])}
    beside = tuple(sorted({str(p.parent) for p in _inputs_of(command)}))
    input_of = {p.name: p for p in _inputs_of(command)}
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        finder = options_for_args(known)  # the nearest configuration of each file, as translate reads it

        def options_of(name: str, preludes: dict):
            given = finder.for_path(os.path.relpath(input_of[name], ROOT) if name in input_of else "x")
            # an #include "lib/x.glsl" relative to the input is found next to it
            # (the translation is written elsewhere, {out})
            return type(given)(given.default_version, given.defines,
                               tuple(os.path.abspath(d) for d in given.include_dirs) + beside,
                               given.preludes).with_preludes(preludes)
        options = options_of("x", {})
        per_file = {path.name: options_of(path.name, translated) for path in sorted(out_dir.iterdir())}
        legacy = {path.name: options_of(path.name, {}) for path in _inputs_of(command)}
    finally:
        os.chdir(cwd)
    if any(p for o in per_file.values() for p in o.preludes):
        assert translated, "the inputs have preludes, the translation wrote none"
    configurations = _configurations(command, {n for n, _ in options.defines})
    context = _gl_context()  # Mesa takes `#version 300 es` in a core context too (ARB_ES3_compatibility)
    if context is None:
        no_gl.append(command)
    checked = 0
    for name, macros, builds in configurations:
        here = options.merged(type(options)(defines=tuple(macros.items())))
        if not _compiles_before(command, {n: o.merged(type(o)(defines=tuple(macros.items()))) for n, o in legacy.items()},
                                builds):
            continue  # the contract covers the configurations that compile before translation (note M051)
        sources = []
        for path in sorted(out_dir.iterdir()):
            stage = stage_from_filename(path.name)
            if path.name in prelude_files:
                continue  # put before its stages by for_driver
            if stage is not None:
                file_options = per_file[path.name].merged(type(options)(defines=tuple(macros.items())))
                sources.append((stage, for_driver(path.read_text(), str(path), file_options)))
            elif builds and path.suffix == ".glsl":
                for build in builds:
                    built = here.merged(type(options)(defines=build.defines))
                    sources.append((build.stage, for_driver(path.read_text(), str(path), built)))
        assert sources, "the translation wrote no shaders"
        verdict = validate(sources)
        assert verdict.ok, f"configuration {name}: {verdict.detail}"
        if context is not None:
            from glslx.gl.backend import link_on_context

            stages = dict(sources)
            link_on_context(context, stages["vertex"], stages["fragment"])  # raises with the driver's log
        checked += 1
    assert checked, f"no configuration of `glslx {command}` compiles before translation: nothing was checked"
    return checked


def _compiles_before(command: str, options_of: dict, builds) -> bool:
    """Whether glslx compiles the inputs of ``command`` under their options
    (``options_of``: by file name, the engine's legacy preludes in them; a
    one-file program: under each stage build's macros too)."""
    from glslx.frontend import run_front_end
    from glslx.source import SourceFile

    for path in _inputs_of(command):
        text = path.read_text()
        stage = stage_from_filename(path.name)
        options = options_of[path.name]
        runs = [(stage, options)] if stage else [
            (b.stage, options.merged(type(options)(defines=b.defines))) for b in builds]
        for stage_name, here in runs:
            front = run_front_end(SourceFile(str(path), text), stage_name, options=here)
            if front.has_errors:
                return False
    return True


def _gl_context():
    from glslx.gl.context import shared_context

    return shared_context()


@pytest.mark.parametrize("program", PROGRAMS)
def test_corpus_program_gives_its_expected_results(program, tmp_path, request):
    expected_path = CORPUS / program / "expected.txt"
    blocks = _commands(expected_path.read_text())
    assert blocks, f"{expected_path} lists no command"
    update = request.config.getoption("--update-goldens")
    written = []
    no_gl: list[str] = []
    for number, (command, output, status) in enumerate(blocks):
        out_dir = tmp_path / f"out{number}"
        out_dir.mkdir()
        got, code = _run(command, out_dir)
        written.append(f"$ glslx {command}\n{got}[exit {code}]\n")
        if not update:
            assert (got, code) == (output, status), f"{program}: `glslx {command}`"
        if command.startswith("translate") and code == 0 and "{out}" in command:
            _validate_translation(command, out_dir, no_gl)
    if update:
        expected_path.write_text("\n".join(written))
    if no_gl:  # glslangValidator compiled and linked them; the driver's half was not done
        pytest.skip(f"no GL core context (Mesa EGL; scripts/setup installs it): {len(no_gl)} translation(s) of "
                    f"{program} compiled and linked by glslangValidator only")


def test_every_corpus_program_has_expected_results():
    programs = [p.name for p in CORPUS.iterdir() if p.is_dir()]
    assert sorted(programs) == PROGRAMS


#: a configuration of each corpus program that renders something with the
#: verify scenes' fixed-function state, or, for the programs of their own
#: attributes and matrices (WebGL, libretro), the streams and matrices verify
#: binds to the names engines use (glslx.verify.engine); gles-compat's
#: full-screen pass names its corner in a scene file, terrain's height field
#: a grid in the x,z-plane under a textured (checkerboard) detail map
#: repeated 32 times (a sphere's hemispheres fold onto one another in it).
#: threejs-material's attributes and matrices come from its engine preludes
#: (the configuration's per-file-options), translated with it.
#: Not here: the broken-* programs (they do not compile).
RENDERED = {
    "threejs-material": ["corpus/sources/threejs-material/rim.vert", "corpus/sources/threejs-material/rim.frag"],
    "webgl-toon": ["corpus/sources/webgl-toon/toon.vert", "corpus/sources/webgl-toon/toon.frag"],
    "webgl-phong": ["corpus/sources/webgl-phong/phong.vert", "corpus/sources/webgl-phong/phong.frag"],
    "uber": ["corpus/sources/uber/surface.vert", "corpus/sources/uber/surface.frag"],
    "libretro-scanlines": ["corpus/sources/libretro-scanlines/scanlines.glsl"],
    "terrain": ["-I", "corpus/sources/terrain/include", "--scene", "corpus/sources/terrain/verify-scene.toml",
                "corpus/sources/terrain/terrain.vert", "corpus/sources/terrain/terrain.frag"],
    "gles-compat": ["--scene", "corpus/sources/gles-compat/verify-scene.toml",
                    "corpus/sources/gles-compat/bloom.vert", "corpus/sources/gles-compat/bloom.frag"],
    "forward-uber": ["-D", "USE_SPECULAR", "-D", "USE_DIFFUSE_MAP", "-D", "USE_VERTEX_COLOR", "-D", "USE_RIM",
                     "corpus/sources/forward-uber/forward.vert", "corpus/sources/forward-uber/forward.frag"],
    "forward-uber (default)": ["corpus/sources/forward-uber/forward.vert", "corpus/sources/forward-uber/forward.frag"],
    "pbr-include": ["-D", "USE_OCCLUSION_MAP", "corpus/sources/pbr-include/material.vert",
                    "corpus/sources/pbr-include/material.frag"],
    "crt-legacy": ["corpus/sources/crt-legacy/crt-aperture.glsl"],
}


@pytest.mark.parametrize("program", sorted(RENDERED))
def test_verify_passes_on_a_configuration_of_each_program_that_renders(program, tmp_path):
    """The original on the interpreter against the merged translation of
    every configuration, linked in this one, on GL; the picture is not
    empty (a blank image on both sides would pass and prove nothing)."""
    import json

    import numpy as np
    from PIL import Image

    args = ["verify", *RENDERED[program], "--size", "48x48", "--sets", "1", "--quiet", "--json",
            "--out", str(tmp_path)]
    stdout = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        with redirect_stdout(stdout):
            code = main(args)
    finally:
        os.chdir(cwd)
    result = json.loads(stdout.getvalue().splitlines()[-1])
    assert code == 0 and result["verdict"] == "pass", result
    image = np.asarray(Image.open(result["images"]["original"]))
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 10, "the original renders (next to) nothing"


#: the programs that are broken on purpose (their expected results are the
#: errors); every other program must check clean and translate
BROKEN = {"broken-include", "broken-uber"}


def test_every_program_checks_clean_translates_to_330_core_and_renders():
    """The acceptance of the real-world sources, per program: a check with
    no error (exit 0), a translation to 330 core (the default target, or
    named) that exits 0 (and so is compiled and linked above), and a verify
    configuration (:data:`RENDERED`)."""
    for program in PROGRAMS:
        blocks = _commands((CORPUS / program / "expected.txt").read_text())
        checks = [(c, out, s) for c, out, s in blocks if c.startswith("check")]
        translations = [(c, s) for c, _, s in blocks if c.startswith("translate") and "{out}" in c]
        if program in BROKEN:
            assert any(s == 1 for _, _, s in checks), f"{program} is broken on purpose: a check must say so"
            continue
        # (a check may show an error on purpose first: terrain's without -I)
        assert any(s == 0 and " error: " not in out for _, out, s in checks), f"{program}: no clean check"
        assert any(s == 0 and ("--target" not in c or '--target "330 core"' in c) for c, s in translations), \
            f"{program}: no translation to 330 core that exits 0"
        assert program in RENDERED, f"{program}: no configuration that verify renders"


#: the programs of ES 1.00 files without #version (WebGL 1, three.js)
ES_PROGRAMS = {"webgl-toon", "webgl-phong", "threejs-material"}


def test_es_files_without_version_check_clean_by_detection():
    """Each program of ES 1.00 files with no ``#version`` has a check with
    no ``--default-version`` that exits 0, P080 saying it read ES 1.00; a
    file of another program with no ``#version`` and precision qualifiers
    outside any ``GL_ES`` test belongs to this list."""
    for program in sorted(set(PROGRAMS) - BROKEN - ES_PROGRAMS):
        for path in (CORPUS / program).rglob("*"):
            if path.suffix in (".vert", ".frag", ".glsl"):
                text = path.read_text()
                assert re.search(r"^\s*#\s*version", text, re.M) or "GL_ES" in text or \
                    not re.search(r"\bprecision\s+(lowp|mediump|highp)\b", text), f"{path}: an ES program?"
    for program in sorted(ES_PROGRAMS):
        blocks = _commands((CORPUS / program / "expected.txt").read_text())
        assert any(c.startswith("check") and "--default-version" not in c and s == 0 and "P080" in out
                   and " error: " not in out for c, out, s in blocks), f"{program}: no clean check by detection"


def _check_programs():
    """(program, first check command) of each corpus program."""
    out = []
    for program in PROGRAMS:
        blocks = _commands((CORPUS / program / "expected.txt").read_text())
        checks = [(c, s) for c, _, s in blocks if c.startswith("check")]
        out += [(program, c) for c, s in checks if s == 0 or program in BROKEN][:1]
    return out


_PASS_THROUGH = "#version 110\nvoid main() { gl_Position = gl_Vertex; }\n"


@pytest.mark.parametrize("program, command", _check_programs(), ids=[p for p, _ in _check_programs()])
def test_no_false_error_on_a_configuration_mesa_compiles(program, command):
    """Every configuration of each corpus program (each combination of the
    macros it tests and never defines; a one-file program's stage builds)
    that Mesa compiles and links as the engine hands it over (``-D`` lines,
    includes expanded, the legacy preludes first; ES 1.00 files with
    ``#version 100``) is one ``glslx check`` reports no error in."""
    import argparse

    from glslx.conventions import convention_for
    from glslx.gl.backend import ProgramError, link_on_context
    from glslx.source_cli import add_arguments
    from glslx.variants import derive

    context = _gl_context()
    if context is None:
        pytest.skip("no GL core context (Mesa EGL; scripts/setup installs it): Mesa cannot judge the corpus")
    words = shlex.split(command)
    plain = [w for w in words if w != "--all-configurations"]
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    known, _ = parser.parse_known_args(words[1:])
    inputs = _inputs_of(command)
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        finder = options_for_args(known)
        legacy = {p: finder.for_path(os.path.relpath(p, ROOT)) for p in inputs}
    finally:
        os.chdir(cwd)
    texts = {p: p.read_text() for p in inputs}
    one_file = convention_for(str(inputs[0]), texts[inputs[0]]) if len(inputs) == 1 and \
        stage_from_filename(inputs[0].name) is None else None
    given = {n for o in legacy.values() for n, _ in o.defines}
    if one_file:
        given |= {n for b in one_file.builds for n, _ in b.defines}
    variants, _ = derive(list(texts.values()), given)
    # one file read as ES 1.00 makes the program's files without #version ES (P080)
    es = any(_read_as_es(p, texts[p], stage_from_filename(p.name) or "vertex", legacy[p]) for p in inputs)
    judged = 0
    for variant in variants:
        stages = {}
        for path in inputs:
            here = legacy[path].merged(type(legacy[path])(defines=variant.defines))
            builds = [(b.stage, here.merged(type(here)(defines=b.defines))) for b in one_file.builds] \
                if one_file else [(stage_from_filename(path.name), here)]
            for stage, options in builds:
                text = for_driver(texts[path], str(path), options)
                if not re.search(r"^\s*#\s*version", text, re.M) and es:
                    text = "#version 100\n" + text
                stages[stage] = text
        stages.setdefault("vertex", _PASS_THROUGH)
        try:
            link_on_context(context, stages["vertex"], stages["fragment"])
        except ProgramError:
            continue  # Mesa refuses this configuration: glslx may report what it likes
        args = [*plain[1:]] + [f"-D{name}={value}" for name, value in variant.defines]
        got, code = _run("check " + shlex.join(args), ROOT)
        assert " error: " not in got, f"{program} [{variant.name}]: Mesa compiles it, glslx says\n{got}"
        judged += 1
    if program not in BROKEN:
        assert judged, f"{program}: Mesa compiles no configuration of it"


def _read_as_es(path, text: str, stage: str, options) -> bool:
    """Whether glslx reads a file without #version as ES 1.00 (P080)."""
    from glslx.frontend import run_front_end
    from glslx.source import SourceFile

    front = run_front_end(SourceFile(str(path), text), stage, options=options, semantic=False)
    return front.version is not None and front.version.is_es
