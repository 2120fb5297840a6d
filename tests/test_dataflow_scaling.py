"""The lint rules' data flow does linear work on generated programs.

Doubling a program's number of functions, or the number of call sites of
one function, at most doubles the work of its data flow.  The work is
counted, not timed (the machine is shared and noisy): ``Flow.nodes_evaluated``
(expression nodes evaluated, every round and pass included) and
``Flow.summaries`` (function summaries computed), counters the data flow
keeps.  Allowed: a factor 2 plus 5 % for the parts that do not grow
(``main``, the declarations).  One CPU-time hang guard (a generous bound,
far from today's cost) covers the whole check of the largest programs,
where the old exponential re-walk of a chain of calls never finished.
"""

from __future__ import annotations

import time

import pytest

from glslx.api import check
from glslx.frontend import front_end_bytes
from glslx.rules import flow_eval
from glslx.rules.flow import flow_of

DOUBLING = 2.1


def chain(functions: int) -> str:
    """``functions`` lighting helpers, each calling the one before twice with
    other argument facts (a normalised normal, a negated light vector)."""
    parts = ["varying vec3 normal;\nvarying vec3 eyePos;\nuniform vec3 lightPos;\n",
             "float f0(vec3 n, vec3 l) { return max(0.0, dot(n, l)); }\n"]
    for i in range(1, functions):
        parts.append(f"float f{i}(vec3 n, vec3 l) {{ vec3 m = normalize(n); "
                     f"return f{i - 1}(m, l) * 0.5 + f{i - 1}(n, -l); }}\n")
    parts.append("void main() { vec3 l = normalize(lightPos - eyePos); "
                 f"gl_FragColor = vec4(f{functions - 1}(normal, l)); }}\n")
    return "".join(parts)


def call_sites(sites: int) -> str:
    """One helper called at ``sites`` places, each with another Lambert cosine
    (other argument facts at every call)."""
    parts = ["varying vec3 normal;\nvarying vec3 eyePos;\nuniform vec3 lightPos[4];\n",
             "float sat(float x) { float y = x * 0.5 + 0.5; return clamp(y, 0.0, 1.0); }\n",
             "void main() {\n    vec3 n = normalize(normal);\n    float s = 0.0;\n"]
    for i in range(sites):
        parts.append(f"    s += sat(dot(n, normalize(lightPos[{i % 4}] - eyePos * {i}.0)));\n")
    parts.append("    gl_FragColor = vec4(s);\n}\n")
    return "".join(parts)


def flow(text: str):
    front = front_end_bytes("generated.frag", text.encode(), "fragment")
    assert not front.has_errors, [d.message for d in front.diagnostics]
    return flow_of(front.analysis, front.unit)


@pytest.mark.parametrize("program,size", [(chain, 20), (chain, 40), (call_sites, 50), (call_sites, 100)])
def test_doubling_functions_or_call_sites_at_most_doubles_the_data_flow_work(program, size):
    small, large = flow(program(size)), flow(program(2 * size))
    assert not small.bounded and not large.bounded
    assert small.nodes_evaluated > 0 and small.summaries > 0
    assert large.nodes_evaluated <= DOUBLING * small.nodes_evaluated
    assert large.summaries <= DOUBLING * small.summaries


def test_each_function_is_summarised_once_per_argument_pattern_not_per_call():
    # f_i is called twice from f_{i+1}: re-walking at every call site would
    # evaluate f0 2**39 times; a summary per argument pattern keeps it to a few.
    result = flow(chain(40))
    assert result.summaries <= 5 * 40


def test_a_shared_summary_still_reports_at_every_call_site():
    # sat() clamps each of the 8 cosines passed to it: each dot is clamped (no W005).
    found = [d.code for d in check(call_sites(8), stage="fragment")]
    assert "W005" not in found
    assert "W005" in [d.code for d in check(call_sites(8).replace("clamp(y, 0.0, 1.0)", "y"), stage="fragment")]


def test_the_work_bound_stops_the_context_sensitivity_and_says_so(monkeypatch):
    monkeypatch.setattr(flow_eval, "_WORK_FLOOR", 50)
    monkeypatch.setattr(flow_eval, "_WORK_PER_NODE", 0)
    text = call_sites(100)
    result = flow(text)
    assert result.bounded
    # Past the bound every call reuses the helper's latest summary: the
    # work is one evaluation of main and of sat (and the pass in progress).
    unbounded = len(front_end_bytes("generated.frag", text.encode(), "fragment").analysis.types)
    assert result.nodes_evaluated <= 3 * unbounded
    # The rules that flag a missing fact stay quiet on a bounded flow.
    assert "W005" not in [d.code for d in check(text.replace("clamp(y, 0.0, 1.0)", "y"), stage="fragment")]


def test_check_of_deep_call_chains_and_many_call_sites_finishes_far_below_a_hang():
    # A guard, not a speed assertion: about 1 s of CPU today for both; the
    # exponential re-walk of chain(200) would never end.
    check(chain(5), stage="fragment")
    start = time.process_time()
    check(chain(200), stage="fragment")
    check(call_sites(400), stage="fragment")
    assert time.process_time() - start < 60.0
