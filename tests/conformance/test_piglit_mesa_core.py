"""Every translation to 330 core compiles and links on Mesa's core profile.

glslangValidator (``test_piglit_translate.py``) is strict about core GLSL;
this is the second half of the translator's acceptance: the same programs,
translated with the stages of each kind merged into one source (moderngl
takes one source per stage), are compiled and linked by the GL driver on a
headless 3.3 core context (Mesa llvmpipe).  Known failures are listed in
``expected_failures/mesa_core.txt``; a reason starting ``not run:`` marks a
program the driver's compiler cannot survive (it is not compiled).
"""

from __future__ import annotations

import pytest

from glslx.piglit import piglit_root, shader_tests
from glslx.translate.validate import piglit_program

from .expected import judge, load_expected_failures

pytestmark = pytest.mark.piglit

TREES = ("tests/spec/glsl-1.10/execution", "generated_tests/spec/glsl-1.10/execution")
ROOT = piglit_root()
TESTS = shader_tests(ROOT, *TREES) if ROOT is not None else []
IDS = [str(t.path.relative_to(ROOT)) for t in TESTS]


@pytest.fixture(scope="module")
def core_context():
    from glslx.gl.context import shared_context

    return shared_context()


def compile_on_core(ctx, test) -> tuple[bool, str]:
    """Translate ``test``'s program (stages merged) and link it on ``ctx``."""
    from glslx.translate import translate

    result = translate(piglit_program(test), "330 core", merge_stages=True)
    if not result.ok:
        return False, "translate: " + "; ".join(f"{d.code} {d.message}" for d in result.diagnostics if d.is_error)
    by_stage: dict[str, list[str]] = {}
    stage_of = {name: stage for name, _, stage in piglit_program(test)}
    for name, text in result.sources.items():
        stage = stage_of.get(name) or ("vertex" if name.endswith(".vert") else "fragment")
        by_stage.setdefault(stage, []).append(text)
    if any(len(texts) != 1 for texts in by_stage.values()):
        return False, f"not one source per stage: { {k: len(v) for k, v in by_stage.items()} }"
    try:
        program = ctx.program(vertex_shader=by_stage["vertex"][0], fragment_shader=by_stage["fragment"][0])
    except Exception as error:  # moderngl reports compile and link errors as plain Exceptions
        return False, f"driver: {str(error).strip()[:400]}"
    program.release()
    return True, ""


@pytest.mark.parametrize("index", range(len(TESTS)), ids=IDS)
def test_translation_links_on_mesa_core(index, core_context):
    expected = load_expected_failures("mesa_core")
    if expected.get(IDS[index], "").startswith("not run:"):
        pytest.xfail(expected[IDS[index]])
    ok, detail = compile_on_core(core_context, TESTS[index])
    judge("mesa_core", IDS[index], ok, detail)
