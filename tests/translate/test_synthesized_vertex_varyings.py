"""The vertex stage generated for a fragment-only program declares and
zeroes every user varying the fragment stage reads, arrays and matrices
included, so the translation links in every target.

GLSL 1.10 §4.3.6: "The varying qualifier can be used only with the data
types float, vec2, vec3, vec4, mat2, mat3, and mat4, or arrays of these."
"""

from __future__ import annotations

import pytest

from glslx.cli import main
from glslx.translate import translate
from glslx.translate.validate import validate

TARGETS = ["330 core", "410 core", "450 core", "300 es"]
ARRAY_VARYING = "varying vec3 dirs[2];\nvoid main() { gl_FragColor = vec4(dirs[0] + dirs[1], 1.0); }\n"


def _linked(source: str, target: str):
    """The translation of the fragment-only ``a.frag``; glslangValidator
    compiles and links it."""
    result = translate({"a.frag": source}, target)
    assert result.ok, [f"{d.code} {d.message}" for d in result.diagnostics]
    assert result.generated == ["a.vert"]
    stages = [("vertex" if n.endswith(".vert") else "fragment", t) for n, t in result.sources.items()]
    verdict = validate(stages)
    assert verdict.ok, verdict.detail
    return result


def _types(entries) -> dict[str, str]:
    return {e["name"]: e["type"] for e in entries}


@pytest.mark.parametrize("target", TARGETS)
def test_an_array_varying_read_by_a_fragment_only_program_is_declared_and_zeroed_by_each_element(target):
    result = _linked(ARRAY_VARYING, target)
    vertex = result.sources["a.vert"]
    assert "out vec3 dirs[2];" in vertex
    assert "    dirs[0] = vec3(0.0);\n    dirs[1] = vec3(0.0);\n" in vertex
    assert "// `dirs`: no vertex stage wrote it (undefined in the original): zero" in vertex


@pytest.mark.parametrize("target", TARGETS)
def test_the_manifest_lists_a_generated_array_output_with_the_type_of_the_fragment_input(target):
    stages = _linked(ARRAY_VARYING, target).manifest["stages"]
    assert stages["vertex"]["generated"] is True
    assert _types(stages["vertex"]["outputs"])["dirs"] == "vec3[2]" == _types(stages["fragment"]["inputs"])["dirs"]


@pytest.mark.parametrize("target", TARGETS)
def test_an_unsized_array_varying_gets_the_size_its_largest_constant_index_implies(target):
    source = "varying vec3 d[];\nvoid main() { gl_FragColor = vec4(d[0] + d[3], 1.0); }\n"
    result = _linked(source, target)
    vertex, fragment = result.sources["a.vert"], result.sources["a.frag"]
    assert "".join(f"    d[{i}] = vec3(0.0);\n" for i in range(4)) in vertex
    assert "d[4] = " not in vertex
    if target == "300 es":  # ES 3.00 has no implicitly sized arrays: both stages sized alike
        assert "out vec3 d[4];" in vertex and "in vec3 d[4];" in fragment
    else:  # declared as the fragment stage declares it: both imply four elements
        assert "out vec3 d[];" in vertex and "in vec3 d[];" in fragment


@pytest.mark.parametrize("target", TARGETS)
def test_an_array_sized_by_a_constant_expression_is_declared_with_its_value(target):
    source = ("const int N = 3;\nvarying float f[N];\n"
              "void main() { gl_FragColor = vec4(f[0], f[1], f[2], 1.0); }\n")
    vertex = _linked(source, target).sources["a.vert"]
    assert "out float f[3];" in vertex and "f[2] = float(0.0);" in vertex


@pytest.mark.parametrize("target", TARGETS)
def test_matrix_varyings_and_arrays_of_them_are_written_as_zero_matrices(target):
    source = ("varying mat2 n;\nvarying mat3 m[2];\nvarying mat4 q[2];\n"
              "void main() { gl_FragColor = vec4(m[1][2] + vec3(n[0], 0.0), 1.0) + q[0][3] + q[1][0]; }\n")
    vertex = _linked(source, target).sources["a.vert"]
    assert "out mat2 n;" in vertex and "out mat3 m[2];" in vertex and "out mat4 q[2];" in vertex
    assert "n = mat2(0.0);" in vertex
    assert "m[0] = mat3(0.0);" in vertex and "m[1] = mat3(0.0);" in vertex
    assert "q[0] = mat4(0.0);" in vertex and "q[1] = mat4(0.0);" in vertex


@pytest.mark.parametrize("target", TARGETS)
def test_a_flat_integer_array_varying_stays_flat_and_is_zeroed_with_integers(target):
    source = ("#extension GL_EXT_gpu_shader4 : require\nflat varying int k[2];\n"
              "void main() { gl_FragColor = vec4(float(k[1])); }\n")
    vertex = _linked(source, target).sources["a.vert"]
    assert "flat out int k[2];" in vertex and "k[0] = int(0);" in vertex and "k[1] = int(0);" in vertex


@pytest.mark.parametrize("target", ["330 core", "300 es"])
def test_translate_writes_a_fragment_only_program_with_an_array_varying(tmp_path, target):
    (tmp_path / "lights.frag").write_text(ARRAY_VARYING)
    out = tmp_path / "out"
    assert main(["translate", str(tmp_path / "lights.frag"), "--target", target, "-o", str(out)]) == 0
    assert "out vec3 dirs[2];" in (out / "lights.vert").read_text()
    assert "in vec3 dirs[2];" in (out / "lights.frag").read_text()
