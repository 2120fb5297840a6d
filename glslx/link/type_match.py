"""Comparing types declared in different shaders.

Each shader's analysis builds its own struct types, whose identity is the
declaration, so two shaders' ``struct S { vec4 v; }`` are different
:class:`~glslx.types.StructType` objects.  GLSL 1.10 §4.2 ("Scoping"), on
globals shared between shaders: "Structures must have the same name,
sequence of type names, and type definitions, and field names to be
considered the same type."; unnamed structs (piglit ``glsl-link-unnamed-types``) match
by their member list.
"""

from __future__ import annotations

from ..types import ArrayType, StructType, Type


def is_anonymous(struct: StructType) -> bool:
    return struct.name.startswith("<anonymous")


def same_type(a: Type, b: Type) -> bool:
    """``a`` and ``b`` are the same type, structs compared by name and members."""
    if isinstance(a, ArrayType) and isinstance(b, ArrayType):
        return a.size == b.size and same_type(a.element, b.element)
    if isinstance(a, StructType) and isinstance(b, StructType):
        if a.name != b.name and not (is_anonymous(a) and is_anonymous(b)):
            return False
        return len(a.fields) == len(b.fields) and all(
            x.name == y.name and same_type(x.type, y.type) for x, y in zip(a.fields, b.fields))
    return a == b


def same_or_implicitly_sized(a: Type, b: Type) -> bool:
    """Like :func:`same_type`, but an unsized array matches a sized one of the
    same element type (GLSL 1.10 §4.1.9: an array declared without a size
    may be redeclared, and linking sizes it; piglit ``glsl-link-array-01``)."""
    if isinstance(a, ArrayType) and isinstance(b, ArrayType) and (a.size is None or b.size is None):
        return same_type(a.element, b.element)
    return same_type(a, b)


def describe(t: Type) -> str:
    """A type as a reader compares it: structs spell out their members."""
    if isinstance(t, ArrayType):
        inner, dims = t, ""
        while isinstance(inner, ArrayType):
            dims += f"[{'' if inner.size is None else inner.size}]"
            inner = inner.element
        return describe(inner) + dims
    if isinstance(t, StructType):
        members = " ".join(f"{describe(f.type)} {f.name};" for f in t.fields)
        name = "" if is_anonymous(t) else f" {t.name}"
        return f"struct{name} {{ {members} }}"
    return str(t)


def describe_pair(a: Type, b: Type) -> tuple[str, str]:
    """Short names when they differ, full struct spellings when they do not."""
    short_a, short_b = _short(a), _short(b)
    if short_a != short_b:
        return short_a, short_b
    return describe(a), describe(b)


def _short(t: Type) -> str:
    if isinstance(t, StructType):
        return "an unnamed struct" if is_anonymous(t) else f"struct {t.name}"
    inner = t
    while isinstance(inner, ArrayType):
        inner = inner.element
    if isinstance(inner, StructType):
        return describe(t) if is_anonymous(inner) else f"struct {t}"
    return str(t)
