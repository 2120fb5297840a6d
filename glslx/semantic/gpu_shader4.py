"""Declarations of GL_EXT_gpu_shader4 in desktop GLSL below 1.30.

The extension is written against GLSL 1.10; its language additions that
concern declarations:

* §4.3.3 Attribute: "Attribute variables ... can be declared as ... signed
  and unsigned integer scalars and vectors" (besides float, vec and mat);
  they still "cannot be declared as arrays or structures".
* §4.3.6 Varying: "Varying variables can be ... signed and unsigned
  integer scalars, vectors or arrays of them"; "If a varying is ... of a
  signed or unsigned integer type, then it must be qualified with the
  interpolation qualifier flat" (E403).
* §4.3.6 "varying out": "A fragment shader can declare ... user-defined
  output variables with the keywords varying out ... of type float, vec,
  int, ivec, unsigned int or uvec", which "are only available in fragment
  shaders" (E402 elsewhere; E405 for another type).  glslx records such a
  variable as a fragment ``out`` (as Mesa does), so the linker and the
  translator see a fragment output.
* §4.3.8 Interpolation: "flat", "noperspective" (and "centroid") qualify
  varyings only (E404 on anything else).

The operators, the ``u`` literal suffix and the new types are gated in
:mod:`.exprs` and :mod:`glslx.types`; the built-in functions and variables
are table rows (:mod:`glslx.builtins.functions_gpu_shader4`,
:mod:`glslx.builtins.variables`).
"""

from __future__ import annotations

from ..ast import nodes as ast
from ..types import ArrayType, ScalarKind, Type

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing at run time
if TYPE_CHECKING:
    from typing import Optional

EXTENSION = "GL_EXT_gpu_shader4"


def _integer_scalar_or_vector(t: Type) -> bool:
    return t.base in (ScalarKind.INT, ScalarKind.UINT) and (t.is_scalar or t.is_vector)


def _float_scalar_vector_or_matrix(t: Type) -> bool:
    return t.base is ScalarKind.FLOAT and (t.is_scalar or t.is_vector or t.is_matrix)


def _output_type(t: Type) -> bool:
    return t.base in (ScalarKind.INT, ScalarKind.UINT, ScalarKind.FLOAT) and (t.is_scalar or t.is_vector)


class GpuShader4Checks:
    """Mixin of :class:`~glslx.semantic.checker.Checker`."""

    def varying_out_words(self, full: ast.FullySpecifiedType, words: tuple[str, ...],
                          is_global: bool) -> tuple[str, ...]:
        """``varying out`` (with the extension) as the fragment ``out`` it
        declares; records ``full`` in ``varying_outs``.  Other stages get
        E402 and keep the words (a geometry stage may give them a meaning of
        its own)."""
        if self.gpu_shader4 and is_global and self.stage == "fragment" and "out" in words \
                and "varying" not in words:
            # a plain global `out`, which Mesa takes as `varying out` under
            # the extension (piglit's execution test open-coded-bitfieldReverse)
            self.varying_outs.add(full)
            return words
        if not (self.gpu_shader4 and is_global and "varying" in words and "out" in words):
            return words
        span = full.span
        if self.stage == "fragment":
            self.extension_used(EXTENSION, span, "`varying out`")
            self.varying_outs.add(full)
            return tuple(w for w in words if w != "varying")
        if self.stage == "vertex":
            self.error("E402", span, "`varying out` declares a fragment output; it is not allowed in a vertex shader",
                       help="write `varying` for a vertex output (GL_EXT_gpu_shader4 §4.3.6)")
        return words

    def gpu_shader4_storage(self, full: ast.FullySpecifiedType, words: tuple[str, ...],
                            storage: Optional[str], base: Type) -> bool:
        """The extension's rules for attribute, varying and ``varying out``
        types and interpolation qualifiers; True when they replace the GLSL
        1.10 type rules of :meth:`check_storage`."""
        interpolation = [q for q in full.qualifiers
                         if getattr(q, "word", None) in ("flat", "noperspective")]
        if interpolation and storage != "varying":
            word = interpolation[0].word
            self.error("E404", interpolation[0].span, f"`{word}` can only qualify a varying",
                       help=f"write `{word} varying`, or remove `{word}` (GL_EXT_gpu_shader4 §4.3.8)")
        if storage == "attribute":
            if not (_float_scalar_vector_or_matrix(base) or _integer_scalar_or_vector(base)):
                self.error("E023", full.specifier.span, f"an attribute cannot have type `{base}`",
                           help="use float, vec2-4, mat2-4, or (GL_EXT_gpu_shader4) int, ivec, unsigned int or uvec")
            return True
        if storage == "varying":
            element = base.element if isinstance(base, ArrayType) else base
            if _integer_scalar_or_vector(element):
                if "flat" not in words:
                    self.error("E403", full.span, f"an integer varying (`{base}`) must be qualified `flat`",
                               help="write `flat varying`: integers are not interpolated (GL_EXT_gpu_shader4 §4.3.6)")
            elif not _float_scalar_vector_or_matrix(element):
                self.error("E024", full.specifier.span, f"a varying cannot have type `{base}`",
                           help="use float, vec2-4, mat2-4, flat int/ivec/unsigned int/uvec, or arrays of them")
            return True
        if storage == "out" and full in self.varying_outs:
            if not _output_type(base):
                self.error("E405", full.specifier.span, f"a `varying out` cannot have type `{base}`",
                           help="use float, vec2-4, int, ivec2-4, unsigned int or uvec2-4 (GL_EXT_gpu_shader4 §4.3.6)")
            return True
        return False
