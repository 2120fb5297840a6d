"""Building programs from inline shader text for the link tests."""

from __future__ import annotations

from glslx.frontend import run_front_end
from glslx.link import link
from glslx.program import Program
from glslx.source import SourceFile

SUFFIX = {"vertex": "vert", "fragment": "frag"}


def program(*shaders: tuple[str, str]) -> Program:
    """``program(("vertex", text), ("vertex", text2), ("fragment", text3))``;
    the files are named ``s0.vert``, ``s1.vert`` ... in order."""
    fronts = []
    for index, (stage, text) in enumerate(shaders):
        front = run_front_end(SourceFile(f"s{index}.{SUFFIX[stage]}", text), stage)
        assert not front.has_errors, [(d.code, d.message) for d in front.diagnostics]
        fronts.append(front)
    return Program(fronts)


def link_codes(*shaders: tuple[str, str]) -> list[str]:
    return sorted(d.code for d in link(program(*shaders)))


VS = "void main() { gl_Position = ftransform(); }\n"
FS = "void main() { gl_FragColor = vec4(1.0); }\n"
