"""## What it does
Flags `uniform` declarations of type `bool`, `bvec2`, `bvec3` or `bvec4`.

Opt-in: the rule is not in the default selection, since it fires on every
boolean uniform of a correct program.  Turn it on with
`glslx check --extend-select W007` (or `bool-uniform`), with
`extend-select = ["W007"]` in `glslx.toml` or `[tool.glslx]`, or with a
`--select`/`select` that matches it (`W007`, `W`, `ALL`).

## Why is this bad?
OpenGL has no `glUniform*b` setter, so the application code that feeds a
boolean uniform is easy to get wrong.  GL 2.0 §2.15.3 lets either the integer
or the float setters load a boolean (zero is false, anything else true), but
the component count must match: `glUniform1i` on a `bvec3` is a
`GL_INVALID_OPERATION` error that leaves the uniform unchanged.  The lecture's
advice is to use the integer setters, `glUniform1i` (`glUniform1iv` for an
array; `glUniform2i`..`glUniform4i` for `bvec2`..`bvec4`):
`bool b; glUniform1iARB(locd, b); // Use "1i" for bool`.

The declaration is valid GLSL; the warning is a reminder for the code that
feeds it.

## Example
```glsl
uniform bool useTexture;
```

## Use instead
Keep the declaration and set it with the integer setter:
```c
glUniform1i(glGetUniformLocation(program, "useTexture"), GL_TRUE);
```
or suppress the warning once the application does:
```glsl
uniform bool useTexture; // glslx: ignore[bool-uniform]
```

## Fix safety
Display-only: the change belongs in the application, not in the shader.  The
fix shows the suppression comment to add once the application sets the
uniform with the integer setter (`--fix` never applies it; an editor offers
it as a code action).
"""

from __future__ import annotations

from ...ast.nodes import VariableDeclaration
from .. import fixes
from ..context import RuleContext

CODE = "W007"
NAME = "bool-uniform"
#: not in the default selection (glslx.rules.selection.OPT_IN)
OPT_IN = True

_COMPONENTS = {"bool": 1, "bvec2": 2, "bvec3": 3, "bvec4": 4}


def check(ctx: RuleContext) -> None:
    # Uniforms are global (GLSL 1.10 §4.3.5: "The uniform qualifier is used to
    # declare global variables"), so only external declarations are looked at.
    for declaration in ctx.unit.declarations:
        if not isinstance(declaration, VariableDeclaration) or "uniform" not in declaration.type.words:
            continue
        specifier = declaration.type.specifier
        components = _COMPONENTS.get(specifier.name or "")
        if components is None:
            continue
        for declarator in declaration.declarators:
            is_array = declarator.array is not None or specifier.array is not None
            setter = f"glUniform{components}i{'v' if is_array else ''}"
            ctx.report(
                declarator.name_span,
                f"`{declarator.name}` is a `uniform {specifier.name}`: set it with {setter}",
                help=f"there is no glUniform*b; set booleans with the integer setter {setter} (0 is false)",
                fix=fixes.bool_uniform_note(ctx, declarator),
            )
