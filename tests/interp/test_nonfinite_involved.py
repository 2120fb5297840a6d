"""Which program inputs reach the operation where the original first
computes NaN or an infinity (:func:`glslx.interp.nonfinite.inputs_involved`):
uniforms and attributes, through locals, parameters, return values and,
from the fragment stage, the varyings the vertex stage writes."""

from __future__ import annotations

from glslx.ast import nodes as ast
from glslx.ast.visit import walk
from glslx.frontend import run_front_end
from glslx.interp.nonfinite import inputs_involved, uniforms_involved
from glslx.source import SourceFile

VERT = """attribute vec3 axis;
attribute vec3 other;
uniform float gain;
uniform float unrelated;
varying vec3 t;
varying vec3 u;
vec3 scaled(vec3 v) { return v * gain; }
void main() {
    vec3 s = scaled(axis);
    t = s;
    u = other * unrelated;
    gl_Position = ftransform();
}
"""
FRAG = """uniform float bias;
varying vec3 t;
varying vec3 u;
void main() {
    vec3 d = t + vec3(bias);
    gl_FragColor = vec4(normalize(d), 1.0) + vec4(u, 0.0);
}
"""


def _front(text: str, stage: str):
    fe = run_front_end(SourceFile(f"p.{stage[:4]}", text), stage)
    assert not [d for d in fe.diagnostics if d.is_error]
    return fe


def _normalize_call(fe):
    return next(n for n in walk(fe.unit) if isinstance(n, ast.Call) and n.callee.name == "normalize")


def test_a_fragment_operation_reaches_vertex_attributes_and_uniforms_through_its_varyings():
    vert, frag = _front(VERT, "vertex"), _front(FRAG, "fragment")
    involved = inputs_involved(_normalize_call(frag), frag.analysis, frag.unit, [(vert.analysis, vert.unit)])
    # `t` came from `axis` through `scaled()`'s parameter and its return value, scaled by `gain`;
    # `u`, `other` and `unrelated` do not reach normalize(d)
    assert involved.attributes == ["axis"]
    assert involved.uniforms == ["bias", "gain"]


def test_without_the_vertex_stage_only_the_fragment_uniforms_are_found():
    frag = _front(FRAG, "fragment")
    involved = inputs_involved(_normalize_call(frag), frag.analysis, frag.unit)
    assert involved.attributes == [] and involved.uniforms == ["bias"]
    assert uniforms_involved(_normalize_call(frag), frag.analysis, frag.unit) == ["bias"]


def test_a_vertex_operation_reaches_the_attribute_through_a_varying_it_writes_and_reads_back():
    vert = _front("attribute vec3 axis;\nvarying vec3 t;\n"
                  "void main() { t = axis; gl_Position = vec4(normalize(t), 1.0); }\n", "vertex")
    involved = inputs_involved(_normalize_call(vert), vert.analysis, vert.unit)
    assert involved.attributes == ["axis"] and involved.uniforms == []
