"""Each link check on inline programs: the finding, and the clean
counterpart that must not warn.  Several shaders of one stage link together
(GLSL 1.x)."""

from __future__ import annotations

import pytest

from glslx.link import CODES, link

from .util import FS, VS, link_codes, program

V, F = "vertex", "fragment"


def test_codes_are_link_codes_with_kebab_case_names():
    import re

    for code, (name, summary) in CODES.items():
        assert re.fullmatch(r"L0\d\d", code) and re.fullmatch(r"[a-z0-9]+(-[a-z0-9]+)*", name) and summary


# -- varyings --------------------------------------------------------------

def test_varying_declared_in_fragment_but_unused_needs_no_vertex_declaration():
    assert link_codes((V, VS), (F, "varying vec3 spare;\n" + FS)) == []


def test_varying_array_size_must_match():
    vs = "varying float w[2];\nvoid main() { w[0] = 1.0; w[1] = 2.0; gl_Position = ftransform(); }\n"
    fs = "varying float w[3];\nvoid main() { gl_FragColor = vec4(w[0]); }\n"
    assert link_codes((V, vs), (F, fs)) == ["L002"]


def test_varying_written_in_a_second_vertex_shader_counts_as_written():
    vs1 = "varying vec4 c;\nvoid paint();\nvoid main() { paint(); gl_Position = ftransform(); }\n"
    vs2 = "varying vec4 c;\nvoid paint() { c = gl_Color; }\n"
    fs = "varying vec4 c;\nvoid main() { gl_FragColor = c; }\n"
    assert link_codes((V, vs1), (V, vs2), (F, fs)) == []


def test_fragment_only_program_has_no_interface_checks():
    assert link_codes((F, "varying vec4 c;\nvoid main() { gl_FragColor = c; }\n")) == []


def test_builtin_texcoord_may_have_different_sizes_per_stage():
    vs = "varying vec4 gl_TexCoord[2];\nvoid main() { gl_TexCoord[0] = vec4(1.0); gl_Position = ftransform(); }\n"
    fs = "varying vec4 gl_TexCoord[3];\nvoid main() { gl_FragColor = gl_TexCoord[0]; }\n"
    assert link_codes((V, vs), (F, fs)) == []


def test_invariant_added_by_a_later_redeclaration_matches():
    vs = "#version 120\nvarying vec4 c;\ninvariant c;\nvoid main() { c = gl_Color; gl_Position = ftransform(); }\n"
    fs = "#version 120\ninvariant varying vec4 c;\nvoid main() { gl_FragColor = c; }\n"
    assert link_codes((V, vs), (F, fs)) == []


# -- uniforms ----------------------------------------------------------------

def test_uniform_declared_in_two_stages_with_one_type_is_clean():
    vs = "uniform vec4 tint;\nvoid main() { gl_FrontColor = tint; gl_Position = ftransform(); }\n"
    fs = "uniform vec4 tint;\nvoid main() { gl_FragColor = tint; }\n"
    assert link_codes((V, vs), (F, fs)) == []


def test_uniform_type_mismatch_between_shaders_of_one_stage():
    vs1 = "uniform float k;\nvoid main() { gl_Position = ftransform() * k; }\n"
    vs2 = "uniform int k;\nvoid unused() { }\n"
    (diagnostic,) = link(program((V, vs1), (V, vs2), (F, FS)))
    assert diagnostic.code == "L010" and "in another vertex shader" in diagnostic.message


def test_unnamed_struct_uniforms_match_by_members():
    vs = "uniform struct { vec4 x; } a;\nvoid main() { gl_FrontColor = a.x; gl_Position = ftransform(); }\n"
    fs = "uniform struct { vec4 x; } a;\nvoid main() { gl_FragColor = a.x; }\n"
    assert link_codes((V, vs), (F, fs)) == []


def test_struct_uniforms_with_different_names_do_not_match():
    vs = "struct A { vec4 x; };\nuniform A a;\nvoid main() { gl_FrontColor = a.x; gl_Position = ftransform(); }\n"
    fs = "struct B { vec4 x; };\nuniform B a;\nvoid main() { gl_FragColor = a.x; }\n"
    (diagnostic,) = link(program((V, vs), (F, fs)))
    assert diagnostic.code == "L010" and "struct B" in diagnostic.message and "struct A" in diagnostic.message


def test_es_uniform_precision_from_default_precision_statements():
    vs = "#version 100\nprecision mediump float;\nuniform float k;\nvoid main() { gl_Position = vec4(k); }\n"
    fs = "#version 100\nprecision mediump float;\nuniform float k;\nvoid main() { gl_FragColor = vec4(k); }\n"
    assert link_codes((V, vs), (F, fs)) == []


# -- globals shared in one stage ------------------------------------------------

MAIN_VS = "void main() { gl_Position = ftransform(); }\n"


@pytest.mark.parametrize(
    "first,second,codes",
    [
        ("float g = 1.0;", "float g = 1.0;", []),
        ("float g;", "float g = 1.0;", []),
        ("float g = 1.0;", "float g = 2.0;", ["L021"]),
        ("const float g = 1.0;", "const float g = 2.0;", ["L021"]),
        ("uniform float u; float g = sin(u);", "uniform float u; float g = sin(u);", ["L022"]),
        ("float g;", "int g;", ["L020"]),
        ("vec4 g[2];", "vec4 g[];", []),
        ("vec4 g[2];", "vec4 g[3];", ["L020"]),
        ("float g;", "varying float g;", ["L023"]),
        ("struct S { vec4 v; }; S g;", "struct S { vec4 v; }; S g;", []),
        ("struct S { vec4 v; }; S g;", "struct S { vec3 v; }; S g;", ["L020"]),
    ],
)
def test_shared_globals_of_one_stage(first, second, codes):
    assert link_codes((V, first + "\n" + MAIN_VS), (V, second + "\nvoid other() { }\n"), (F, FS)) == codes


def test_initializer_mismatch_labels_the_other_initializer():
    (diagnostic,) = link(program((V, "float g = 1.0;\n" + MAIN_VS), (V, "float g = 2.0;\n"), (F, FS)))
    assert "2.0" in diagnostic.message and "1.0" in diagnostic.message
    assert diagnostic.labels[0].source.path == "s0.vert"


# -- functions -----------------------------------------------------------------

def test_no_main_in_a_stage_is_an_error():
    assert link_codes((V, VS), (F, "void helper() { }\n")) == ["L030"]


def test_main_defined_in_two_shaders_of_a_stage():
    assert link_codes((V, VS), (V, VS), (F, FS)) == ["L031"]


def test_function_prototyped_and_defined_in_another_shader_is_clean():
    vs1 = "void f();\nvoid main() { f(); }\n"
    vs2 = "void g() { gl_Position = gl_Vertex; }\nvoid f() { g(); }\n"
    assert link_codes((V, vs1), (V, vs2), (F, FS)) == []


def test_function_called_from_main_but_defined_nowhere():
    vs = "vec4 position();\nvoid main() { gl_Position = position(); }\n"
    (diagnostic,) = link(program((V, vs), (F, FS)))
    assert diagnostic.code == "L032" and "position" in diagnostic.message
    assert diagnostic.labels and diagnostic.labels[0].message == "declared here, defined nowhere"


def test_undefined_function_not_reachable_from_main_is_not_reported():
    vs = "vec4 position();\nvec4 unused() { return position(); }\n" + VS
    assert link_codes((V, vs), (F, FS)) == []


def test_overridden_builtin_defined_in_another_shader_is_clean():
    fs1 = "vec4 abs(vec4 x);\nvoid main() { gl_FragColor = abs(vec4(1.0, 0.0, 0.0, 1.0)); }\n"
    fs2 = "vec4 abs(vec4 x) { return x.yxzw; }\n"
    assert link_codes((V, VS), (F, fs1), (F, fs2)) == []


def test_overridden_builtin_prototyped_but_never_defined():
    fs = "vec4 abs(vec4 x);\nvoid main() { gl_FragColor = abs(vec4(1.0)); }\n"
    assert link_codes((V, VS), (F, fs)) == ["L032"]


# -- stage rules ---------------------------------------------------------------

def test_position_written_in_a_helper_of_another_shader_counts():
    vs1 = "void place();\nvoid main() { place(); }\n"
    vs2 = "void place() { gl_Position = ftransform(); }\n"
    assert link_codes((V, vs1), (V, vs2), (F, FS)) == []


def test_frag_color_and_frag_data_in_different_shaders_of_the_stage():
    fs1 = "void other();\nvoid main() { gl_FragColor = vec4(1.0); other(); }\n"
    fs2 = "void other() { gl_FragData[0] = vec4(0.0); }\n"
    (diagnostic,) = link(program((V, VS), (F, fs1), (F, fs2)))
    assert diagnostic.code == "L041"
    assert diagnostic.source.path == "s2.frag" and diagnostic.labels[0].source.path == "s1.frag"


def test_frag_data_alone_is_clean():
    assert link_codes((V, VS), (F, "void main() { gl_FragData[0] = vec4(1.0); }\n")) == []


def test_desktop_110_and_120_shaders_may_link():
    assert link_codes((V, "#version 120\n" + VS), (F, "#version 110\n" + FS)) == []


def test_a_program_with_a_compile_error_is_not_linked():
    from glslx.frontend import run_front_end
    from glslx.program import Program
    from glslx.source import SourceFile

    broken = run_front_end(SourceFile("b.frag", "void main() { gl_FragColor = vec4(1.0) }\n"), "fragment")
    vs = run_front_end(SourceFile("a.vert", "void main() { }\n"), "vertex")
    assert link(Program([vs, broken])) == []


@pytest.mark.parametrize("index, codes", [(3, []), (1, []), (5, ["L002"])])
def test_an_unsized_varying_array_matches_the_sized_one_its_largest_index_fits(index, codes):
    """GLSL 1.10 §4.1.9: an array indexed only with constants may be declared
    without a size; glslang links it to the other stage's sized array while
    its largest index fits ("Implicit size of unsized array doesn't match"
    only past it)."""
    vs = "#version 120\nvarying vec3 d[4];\nvoid main() { d[0] = vec3(1.0); gl_Position = ftransform(); }\n"
    fs = f"#version 120\nvarying vec3 d[];\nvoid main() {{ gl_FragColor = vec4(d[{index}], 1.0); }}\n"
    assert link_codes(("vertex", vs), ("fragment", fs)) == codes
    # and the other way round: the vertex shader's output unsized
    vs_unsized = f"#version 120\nvarying vec3 d[];\nvoid main() {{ d[{index}] = vec3(1.0); gl_Position = ftransform(); }}\n"
    fs_sized = "#version 120\nvarying vec3 d[4];\nvoid main() { gl_FragColor = vec4(d[0], 1.0); }\n"
    assert [c for c in link_codes(("vertex", vs_unsized), ("fragment", fs_sized)) if c == "L002"] == codes
