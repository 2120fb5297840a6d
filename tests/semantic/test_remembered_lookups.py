"""What the checker remembers across shaders: built-in calls resolved once
per (version, stage, extensions), and the built-in type keywords of a
version's core language.  What a shader of one version, stage or extension
set resolved never decides one of another, and a failure is reported again
every time."""

from __future__ import annotations

from glslx.semantic.calls import resolved_calls

from .test_basics import analyze_text, error_codes

MIXED = "void main() { float x = max(1, 2.0); gl_FragColor = vec4(x); }\n"


def test_a_call_resolved_by_conversion_in_120_is_still_an_error_in_110():
    assert error_codes("#version 120\n" + MIXED) == []
    assert error_codes(MIXED) == ["E070"]
    assert error_codes("#version 120\n" + MIXED) == []


def test_a_call_failing_in_110_does_not_decide_120():
    text = "void main() { float x = min(3, 4.0); gl_FragColor = vec4(x); }\n"
    assert error_codes(text) == ["E070"]
    assert error_codes(text) == ["E070"]  # reported again, not remembered
    assert error_codes("#version 120\n" + text) == []


def test_a_stage_only_builtin_resolved_in_one_stage_is_refused_in_the_other():
    vertex = ("uniform sampler2D s; void main() { gl_Position = texture2DLod(s, vec2(0.0), 0.0); }\n")
    fragment = ("uniform sampler2D s; void main() { gl_FragColor = texture2DLod(s, vec2(0.0), 0.0); }\n")
    assert error_codes(vertex, stage="vertex") == []
    assert error_codes(fragment) == ["E075"]


def test_a_user_function_hides_a_remembered_builtin():
    assert error_codes("void main() { gl_FragColor = vec4(sin(1.0)); }\n") == []
    text = "float sin(int x) { return 1.0; }\nvoid main() { gl_FragColor = vec4(sin(1.0)); }\n"
    assert error_codes(text) == ["E070"]


def test_a_remembered_call_records_its_callee_and_constant_value_in_each_analysis():
    text = "#version 120\nconst float c = max(1.0, 2.0);\nvoid main() { gl_FragColor = vec4(c); }\n"
    first, second = analyze_text(text), analyze_text(text)
    for analysis in (first, second):
        calls = [node for node in analysis.callee_of if getattr(node.callee, "name", "") == "max"]
        assert len(calls) == 1
        assert str(analysis.callee_of[calls[0]]) == "float max(float, float)"
        assert float(analysis.constants[calls[0]].data[0]) == 2.0


def test_the_memory_is_shared_per_version_stage_and_extensions():
    from glslx.version import GLSL_110, GLSL_120

    assert resolved_calls(GLSL_110, "fragment", frozenset()) is resolved_calls(GLSL_110, "fragment", frozenset())
    assert resolved_calls(GLSL_110, "fragment", frozenset()) is not resolved_calls(GLSL_120, "fragment", frozenset())
    assert resolved_calls(GLSL_110, "fragment", frozenset()) is not resolved_calls(GLSL_110, "vertex", frozenset())


def test_a_type_of_120_remembered_there_is_still_unavailable_in_110():
    text = "uniform mat2x3 m;\nvoid main() { gl_FragColor = vec4(1.0); }\n"
    assert error_codes("#version 120\n" + text) == []
    assert error_codes(text) == ["E008"]


def test_a_type_from_an_extension_under_warn_is_warned_at_every_use():
    text = ("#extension GL_ARB_texture_rectangle : warn\nuniform sampler2DRect a;\nuniform sampler2DRect b;\n"
            "void main() { gl_FragColor = vec4(1.0); }\n")
    for _ in range(2):
        warnings = [d.code for d in analyze_text(text).diagnostics if not d.is_error]
        assert warnings.count("E400") == 2, warnings


def test_an_operator_result_of_120_does_not_decide_110():
    text = "void main() { float x = 1 + 2.0; gl_FragColor = vec4(x); }\n"
    assert error_codes("#version 120\n" + text) == []
    assert error_codes(text) == ["E101"]
    assert error_codes(text) == ["E101"]


def test_a_swizzle_remembered_on_a_vec4_is_still_refused_on_a_vec2():
    assert error_codes("void main() { vec4 v = vec4(1.0); gl_FragColor = vec4(v.z); }\n") == []
    assert error_codes("void main() { vec2 v = vec2(1.0); gl_FragColor = vec4(v.z); }\n") == ["E107"]
    assert error_codes("void main() { vec4 v = vec4(1.0); gl_FragColor = vec4(v.zx, v.z, 1.0); }\n") == []


def test_user_globals_follow_symbols_added_after_a_first_question():
    text = "uniform float u;\nvarying vec3 v;\nfloat g;\nvoid main() { gl_FragColor = vec4(u); }\n"
    analysis = analyze_text(text)
    assert [s.name for s in analysis.user_globals("uniform")] == ["u"]
    assert [s.name for s in analysis.user_globals()] == ["u", "v", "g"]
    assert [s.name for s in analysis.user_globals("uniform")] == ["u"]
    extra = analyze_text("uniform vec2 w;\nvoid main() { gl_FragColor = vec4(w, 0.0, 1.0); }\n").user_globals()[0]
    analysis.symbols.append(extra)
    assert [s.name for s in analysis.uniforms] == ["u", "w"]
    analysis.symbols = analysis.symbols[:1]
    assert [s.name for s in analysis.user_globals()] == ["u"] and analysis.varyings == []
    analysis.user_globals("uniform").clear()  # a caller's list is its own
    assert [s.name for s in analysis.uniforms] == ["u"]


def test_literals_equal_as_python_values_keep_their_own_constants():
    text = ("#version 120\nconst bool b = true;\nconst int i = 1;\nconst float f = 1.0;\n"
            "void main() { gl_FragColor = vec4(float(b), float(i), f, 1.0); }\n")
    for _ in range(2):
        analysis = analyze_text(text)
        values = {s.name: analysis.constants[s.declaration.initializer] for s in analysis.user_globals("const")}
        assert [(str(v.type), v.data) for v in values.values()] == [("bool", (True,)), ("int", (1,)),
                                                                    ("float", (1.0,))]
        assert type(values["b"].data[0]) is bool and type(values["i"].data[0]) is int
