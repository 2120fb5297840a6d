"""``glslx server`` end to end: pygls's client starts ``python -m glslx server`` and
asks for every feature on the lecture program (copied, so edits stay in the test)."""

from __future__ import annotations

import asyncio
import shutil
from pathlib import Path

import pytest

pytest.importorskip("pygls")

from lsprotocol import types as lsp  # noqa: E402

from tests.server.client import Client, position_of  # noqa: E402

CORPUS = Path(__file__).resolve().parents[2] / "corpus" / "lambert"


@pytest.fixture
def program(tmp_path: Path) -> tuple[Path, Path]:
    for name in ("lambert-broken.vert", "lambert-broken.frag"):
        shutil.copyfile(CORPUS / name, tmp_path / name)
    return tmp_path / "lambert-broken.vert", tmp_path / "lambert-broken.frag"


def run(coroutine):
    return asyncio.run(asyncio.wait_for(coroutine, 60))


def test_diagnostics_on_open_change_and_save_with_link_information_into_the_other_stage(program):
    vert, frag = program
    (vert.parent / "glslx.toml").write_text('extend-select = ["W007"]\n')  # the opt-in rule, from the configuration

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)
            codes = sorted(d.code for d in client.diagnostics[uri])
            assert codes == sorted(["W006", "W006", "W007", "W001", "W002", "L004", "W003", "W005", "W004",
                                    "W004"])
            (l004,) = [d for d in client.diagnostics[uri] if d.code == "L004"]
            assert l004.related_information and l004.related_information[0].location.uri.endswith("lambert-broken.frag")
            # A change that breaks the vertex shader: an error, no lint noise from a broken AST.
            text = vert.read_text().replace("vec3 myvert = myvert4.xyz;", "vec3 myvert = myvert4.xyz")
            await client.change(uri, text, 2)
            assert any(d.severity == lsp.DiagnosticSeverity.Error for d in client.diagnostics[uri])
            # Opening the fragment stage while the vertex one is open: the link sees the unsaved text.
            frag_uri = await client.open(frag)
            assert "W006" in {d.code for d in client.diagnostics[frag_uri]}
            # A save re-reads the configuration: ignoring W006 in glslx.toml takes effect.
            (vert.parent / "glslx.toml").write_text('extend-select = ["W007"]\nignore = ["W006"]\n')
            event = client.expect(frag_uri)
            client.client.text_document_did_save(lsp.DidSaveTextDocumentParams(client.doc(frag_uri)))
            await client.wait(event)
            assert "W006" not in {d.code for d in client.diagnostics[frag_uri]}

    run(scenario())


def test_hover_shows_types_qualifiers_builtin_signatures_spec_text_and_legacy_state(program):
    vert, _ = program
    text = vert.read_text()

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)

            async def hover(needle, delta=1, occurrence=0):
                result = await client.client.text_document_hover_async(
                    lsp.HoverParams(client.doc(uri), position_of(text, needle, delta, occurrence)))
                return result.contents.value if result else ""

            assert "uniform vec3 lightColor" in await hover("lightColor", occurrence=1)
            assert "vec4 myvert4" in await hover("myvert4.xyz")
            mv = await hover("gl_ModelViewMatrix * gl_Vertex")
            assert "uniform mat4 gl_ModelViewMatrix" in mv and "GL_MODELVIEW matrix" in mv
            dot = await hover("dot(lightdir")
            assert "float dot(vec3, vec3)" in dot and "Returns the dot product" in dot and "§8.4" in dot
            assert "varying vec4 eyePosition" in await hover("eyePosition =")
            # The normal matrix's legacy meaning, on a document that uses it.
            fixed = text.replace("vec3(gl_ModelViewMatrix * vec4(gl_Normal, 0.0))", "gl_NormalMatrix * gl_Normal")
            await client.change(uri, fixed, 2)
            result = await client.client.text_document_hover_async(
                lsp.HoverParams(client.doc(uri), position_of(fixed, "gl_NormalMatrix", 3)))
            assert "transpose(inverse(upper-left 3x3 of GL_MODELVIEW matrix))" in result.contents.value

    run(scenario())


def test_definition_and_references_cross_the_stages_for_varyings(program):
    vert, frag = program
    text = vert.read_text()

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)
            where = position_of(text, "eyePosition = myvert4", 2)
            found = await client.client.text_document_definition_async(lsp.DefinitionParams(client.doc(uri), where))
            assert sorted(Path(l.uri).name for l in found) == ["lambert-broken.frag", "lambert-broken.vert"]
            references = await client.client.text_document_references_async(lsp.ReferenceParams(
                context=lsp.ReferenceContext(include_declaration=True), text_document=client.doc(uri),
                position=where))
            by_file = sorted((Path(l.uri).name, l.range.start.line) for l in references)
            assert by_file == [("lambert-broken.frag", 7), ("lambert-broken.vert", 10), ("lambert-broken.vert", 22)]
            # A local: its declaration and its uses, in this file only.
            local = await client.client.text_document_references_async(lsp.ReferenceParams(
                context=lsp.ReferenceContext(include_declaration=True), text_document=client.doc(uri),
                position=position_of(text, "lambcos", 2)))
            assert len(local) == 4 and all(l.uri == uri for l in local)

    run(scenario())


def test_completion_offers_builtins_of_the_stage_names_in_scope_and_swizzles(program):
    vert, _ = program
    text = vert.read_text()

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)
            items = await client.client.text_document_completion_async(lsp.CompletionParams(
                client.doc(uri), position_of(text, "lightpos - myvert", 0)))
            labels = {item.label for item in items.items}
            assert {"gl_Vertex", "gl_NormalMatrix", "ftransform", "normalize", "myvert4", "lightColor", "tint"} <= labels
            assert "gl_FragCoord" not in labels and "gl_FragColor" not in labels  # fragment-only
            assert "lambcos" not in labels  # declared further down
            swizzles = await client.client.text_document_completion_async(lsp.CompletionParams(
                client.doc(uri), position_of(text, "myvert4.xyz;", 8)))
            labels = {item.label for item in swizzles.items}
            assert {"x", "y", "z", "w", "xyz", "rgba"} <= labels and "gl_Vertex" not in labels

    run(scenario())


def test_code_actions_offer_the_fixes_and_the_translation(program):
    vert, _ = program
    text = vert.read_text()

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)
            line = position_of(text, "float lambcos").line
            actions = await client.client.text_document_code_action_async(lsp.CodeActionParams(
                client.doc(uri), lsp.Range(lsp.Position(line, 0), lsp.Position(line, 80)),
                lsp.CodeActionContext(diagnostics=[])))
            titles = [a.title for a in actions]
            assert "W005: clamp the cosine with max(0.0, ...)" in titles
            assert titles.count("W004: wrap `lightdir` in normalize()") == 1
            clamp = next(a for a in actions if a.title.startswith("W005"))
            (edits,) = clamp.edit.changes.values()
            assert [e.new_text for e in edits] == ["max(0.0, ", ")"]
            translate = next(a for a in actions if a.title.startswith("Translate this program"))
            assert translate.kind == lsp.CodeActionKind.RefactorRewrite
            new_vert = translate.edit.changes[uri][0].new_text
            assert "#version 330" in new_vert and "gl_ModelViewMatrix" not in new_vert
            assert len(translate.edit.changes) == 2  # both stages
            # The W001 fix spans both stages.
            line = position_of(text, "varying vec4 eyePosition").line
            actions = await client.client.text_document_code_action_async(lsp.CodeActionParams(
                client.doc(uri), lsp.Range(lsp.Position(line, 0), lsp.Position(line, 30)),
                lsp.CodeActionContext(diagnostics=[])))
            w001 = next(a for a in actions if a.title.startswith("W001"))
            assert "(unsafe)" in w001.title and len(w001.edit.changes) == 2

    run(scenario())


def test_document_symbols_and_semantic_tokens(program):
    vert, _ = program
    text = vert.read_text()

    async def scenario():
        async with Client(vert.parent) as client:
            uri = await client.open(vert)
            symbols = await client.client.text_document_document_symbol_async(
                lsp.DocumentSymbolParams(client.doc(uri)))
            assert [(s.name, s.kind) for s in symbols] == [
                ("ambient", lsp.SymbolKind.Variable), ("lightColor", lsp.SymbolKind.Variable),
                ("twoSided", lsp.SymbolKind.Variable), ("eyePosition", lsp.SymbolKind.Variable),
                ("tint", lsp.SymbolKind.Function), ("main", lsp.SymbolKind.Function)]
            assert symbols[0].detail == "uniform float"
            tokens = await client.client.text_document_semantic_tokens_full_async(
                lsp.SemanticTokensParams(client.doc(uri)))
            data = tokens.data
            assert len(data) % 5 == 0 and data
            decoded, line, char = [], 0, 0
            for i in range(0, len(data), 5):
                line += data[i]
                char = data[i + 1] if data[i] else char + data[i + 1]
                start = sum(len(l) + 1 for l in text.split("\n")[:line]) + char
                decoded.append((text[start:start + data[i + 2]], data[i + 3], data[i + 4]))
            assert ("ambient", 0, 1 | 2) in decoded          # variable, declaration + readonly (uniform)
            assert ("gl_ModelViewMatrix", 0, 2 | 4) in decoded  # built-in uniform
            assert ("c", 1, 1) in decoded                    # parameter declaration
            assert ("dot", 2, 4) in decoded                  # built-in function

    run(scenario())


def test_server_without_pygls_is_a_usage_error(monkeypatch, capsys):
    import builtins

    from glslx.cli import main

    real_import = builtins.__import__

    def no_pygls(name, *args, **kwargs):
        if name.startswith("pygls"):
            raise ImportError(name=name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pygls)
    import sys

    for module in [m for m in sys.modules if m.startswith(("pygls", "glslx.server.lsp"))]:
        monkeypatch.delitem(sys.modules, module)
    assert main(["server"]) == 2
    assert "pip install 'glslx[server]'" in capsys.readouterr().err


def test_check_and_fix_paths_import_neither_the_server_nor_numpy(tmp_path):
    import os
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    shader = tmp_path / "a.frag"
    shader.write_text("#version 110\nvoid main() { gl_FragColor = vec4(0.5f); }\n")
    code = (
        "import sys; from glslx.cli import main; main(['check', '--no-summary', '--fix', %r]); "
        "print(sorted({m.split('.')[0] if not m.startswith('glslx.server') else 'glslx.server' for m in sys.modules "
        "if m.split('.')[0] in ('numpy', 'moderngl', 'pygls', 'lsprotocol') or m.startswith('glslx.server')}))"
        % str(shader)
    )
    env = dict(os.environ, PYTHONPATH=str(root))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert result.stdout.strip().splitlines()[-1] == "[]", result.stdout + result.stderr
    assert "0.5f" not in shader.read_text()  # the fix ran


def test_references_of_a_uniform_cross_the_stages(tmp_path):
    vert, frag = tmp_path / "u.vert", tmp_path / "u.frag"
    vert.write_text("#version 110\nuniform float scale;\nvoid main() { gl_Position = ftransform() * scale; }\n")
    frag.write_text("#version 110\nuniform float scale;\nvoid main() { gl_FragColor = vec4(scale); }\n")
    text = frag.read_text()

    async def scenario():
        async with Client(tmp_path) as client:
            uri = await client.open(frag)
            found = await client.client.text_document_references_async(lsp.ReferenceParams(
                context=lsp.ReferenceContext(include_declaration=False), text_document=client.doc(uri),
                position=position_of(text, "scale)", 1)))
            assert sorted((Path(l.uri).name, l.range.start.line) for l in found) == [("u.frag", 2), ("u.vert", 2)]

    run(scenario())
