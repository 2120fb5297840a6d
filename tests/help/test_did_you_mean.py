"""Did you mean: only names visible in the file's version and stage are suggested."""

from __future__ import annotations

from glslx.checking import check_file
from glslx.rules.selection import Selection
from glslx.semantic.fixes import closest, edit_distance


def helps(source: str, stage: str, path: str = "t.vert"):
    return [(d.code, d.help) for d in check_file(path, source.encode(), stage, Selection.build()).diagnostics]


def test_a_builtin_of_a_later_version_is_not_suggested():
    found = helps("void main() { gl_Position = vec4(float(gl_VertexId)); }\n", "vertex")
    assert found and all("gl_VertexID" not in (h or "") for _, h in found), found


def test_a_builtin_of_the_other_stage_is_not_suggested():
    found = helps("void main() { gl_FragColr = vec4(1.0); gl_Position = ftransform(); }\n", "vertex")
    assert found and all("did you mean" not in (h or "") for _, h in found), found
    assert all("declare it" not in (h or "") for _, h in found), "a gl_ name is never to be declared"
    assert any("`gl_FragColor` is not a built-in of GLSL 110 vertex shaders" in (h or "") for _, h in found)


def test_a_builtin_function_is_suggested_with_its_spelling_in_this_version():
    found = helps("uniform sampler2D t;\nvoid main() { gl_FragColor = texture2d(t, vec2(0.0)); }\n", "fragment", "t.frag")
    assert ("E001", "did you mean `texture2D`?") in found


def test_closest_prefers_a_case_change_and_keeps_gl_names_apart():
    assert closest("gl_fragcolor", ["gl_FragColor", "gl_FragCoord"]) == "gl_FragColor"
    assert closest("baseColour", ["baseColor", "gl_Color"]) == "baseColor"
    assert closest("colr", ["gl_Color"]) is None
    assert closest("zzzzzz", ["normal", "color"]) is None
    assert edit_distance("kitten", "sitting", 5) == 3
    assert edit_distance("abc", "abcdefgh", 2) == 3


def test_a_direction_with_w_zero_is_never_divided_by_w():
    """`M * vec4(n, 0.0)` has w = 0: the homogeneous divide would divide by zero."""
    source = "varying vec3 e;\nvoid main() {\n    vec3 n = gl_ModelViewMatrix * vec4(gl_Normal, 0.0);\n" \
             "    e = n;\n    gl_Position = ftransform();\n}\n"
    diagnostics = check_file("d.vert", source.encode(), "vertex", Selection.build()).diagnostics
    (found,) = [d for d in diagnostics if d.code == "E028"]
    assert found.fix is None and "/ " not in found.help, found.help
