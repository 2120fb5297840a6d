"""The lint rules' data flow evaluates no body again for nothing.

Counted, not timed (``Flow.nodes_evaluated``, ``Flow.summaries``): a plain
assignment's target is written, not read, so writing a varying or a local
with ``=`` starts no second round or pass; a function that reads only
constants keeps its summary when another global makes a second round; and
the cycle collector, paused while the flow is computed, is left as the caller
had it.
"""

from __future__ import annotations

import gc

from glslx.frontend import front_end_bytes
from glslx.rules.flow import flow_of


def _front(text: str, stage: str):
    front = front_end_bytes(f"generated.{stage[:4]}", text.encode(), stage)
    assert not front.has_errors, [d.message for d in front.diagnostics]
    return front


def _expression_nodes(front) -> int:
    return len(front.analysis.types)


def test_writing_varyings_and_locals_with_plain_assignments_evaluates_each_expression_once():
    front = _front(
        "varying vec3 eyePosition;\nvarying vec3 eyeNormal;\n"
        "void main() {\n"
        "    vec4 p;\n    p = gl_ModelViewMatrix * gl_Vertex;\n"
        "    vec3 n;\n    n = normalize(gl_NormalMatrix * gl_Normal);\n"
        "    eyePosition = p.xyz / p.w;\n    eyeNormal = n;\n"
        "    gl_Position = ftransform();\n}\n", "vertex")
    flow = flow_of(front.analysis, front.unit)
    assert flow.summaries == 1
    assert flow.nodes_evaluated == _expression_nodes(front)


def test_a_member_written_with_a_plain_assignment_is_not_a_read():
    front = _front(
        "struct Light { vec3 direction; vec3 colour; };\nuniform vec3 lightDirection;\n"
        "varying vec3 colour;\nLight light;\n"
        "void main() {\n    light.direction = normalize(lightDirection);\n    light.colour = vec3(1.0);\n"
        "    colour = light.colour * max(0.0, dot(gl_Normal, light.direction));\n"
        "    gl_Position = ftransform();\n}\n", "vertex")
    flow = flow_of(front.analysis, front.unit)
    assert flow.summaries == 1
    assert flow.nodes_evaluated == _expression_nodes(front)


def test_a_function_reading_only_constants_keeps_its_summary_in_a_second_round():
    # ``total`` is read before ``accumulate`` adds to it, so a second round
    # runs; ``scale`` reads only the constant ``GAIN`` and is not summarised again.
    front = _front(
        "const float GAIN = 2.0;\nuniform vec3 direction;\nvec3 total;\n"
        "vec3 scale(vec3 x) { return x * GAIN; }\n"
        "void accumulate(vec3 x) { total += x; }\n"
        "void main() {\n    vec3 before = total;\n    accumulate(scale(gl_NormalMatrix * direction));\n"
        "    gl_FragColor = vec4(before, 1.0);\n}\n", "fragment")
    flow = flow_of(front.analysis, front.unit)
    # main and accumulate in both rounds; scale once.
    assert flow.summaries == 5


def test_the_cycle_collector_is_left_as_the_caller_had_it():
    front = _front("void main() { gl_FragColor = vec4(1.0); }\n", "fragment")
    assert gc.isenabled()
    flow_of(front.analysis, front.unit)
    assert gc.isenabled()
    other = _front("void main() { gl_FragColor = vec4(0.5); }\n", "fragment")
    gc.disable()
    try:
        flow_of(other.analysis, other.unit)
        assert not gc.isenabled()
    finally:
        gc.enable()
