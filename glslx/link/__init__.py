"""The program linker: checks that need every shader of a program.

``link(program)`` returns the link diagnostics (codes ``L001``-``L099``, see
:mod:`.codes`).  Each check lives in its own module:

* :mod:`.varyings` -- the vertex -> fragment interface;
* :mod:`.invariance` -- ES 1.00 invariance of gl_FragCoord / gl_PointCoord;
* :mod:`.limits` -- resources used against each language's guaranteed minimums;
* :mod:`.uniforms` -- one uniform per name across the program;
* :mod:`.globals` -- globals shared by the shaders of one stage;
* :mod:`.functions` -- ``main``, functions defined twice or nowhere;
* :mod:`.stage_rules` -- gl_Position, fragment outputs, versions;
* :mod:`.builtin_varyings` -- fixed-function varyings read but never written;
* :mod:`.geometry` -- the vertex -> geometry interface (GL_EXT_geometry_shader4).

A program whose shaders did not all get a semantic analysis (a shader with
a syntax error, say) is not linked: its compile errors come first, and
linking a partial program would report problems that are not there.
``attribute`` in a fragment shader is a compile error already (E021).
"""

from __future__ import annotations

from ..diagnostics import Diagnostic
from .builtin_varyings import check_builtin_varyings
from .codes import CODES
from .functions import check_functions
from .geometry import check_geometry_interface
from .globals import check_stage_globals
from .invariance import check_builtin_invariance
from .limits import check_resource_limits
from .stage_rules import check_fragment_outputs, check_position_written, check_versions
from .uniforms import check_uniforms
from .varyings import check_varyings

CHECKS = (check_versions, check_functions, check_stage_globals, check_uniforms,
          check_varyings, check_builtin_invariance, check_position_written, check_fragment_outputs,
          check_builtin_varyings, check_resource_limits, check_geometry_interface)

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:  # the program model imports the link checks
    from ..program import Program

__all__ = ["CODES", "CHECKS", "link"]


def link(program: Program) -> list[Diagnostic]:
    """Every link diagnostic of ``program`` (empty when it cannot be linked)."""
    if not program.is_analysed or any(s.has_errors for s in program.shaders):
        return []
    if check_versions(program):
        return check_versions(program)
    found: list[Diagnostic] = []
    for check in CHECKS[1:]:
        found += check(program)
    return found
