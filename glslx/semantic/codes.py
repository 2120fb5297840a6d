"""Diagnostic codes of the semantic checker (group ``E``).

A code is never reused: retire a code by leaving its row here and no longer
reporting it.  ``CODES`` maps a code to its kebab-case name and a one-line
summary; :func:`glslx.codes.all_codes` gathers it with the other phases.
"""

from __future__ import annotations

from ..codes import declare

CODES: dict[str, tuple[str, str]] = declare(__name__, {
    # -- names and scopes ------------------------------------------------
    "E001": ("undeclared-identifier", "a name is used but never declared"),
    "E002": ("redeclaration", "a name is declared twice in the same scope"),
    "E003": ("reserved-gl-prefix", "a user name starts with `gl_`"),
    "E004": ("reserved-double-underscore", "a name contains `__` (reserved for the implementation)"),
    "E005": ("not-a-variable", "a function or type name is used as a variable"),
    "E006": ("not-a-function", "a variable or type name is called like a function"),
    "E007": ("undeclared-type", "a type name is neither built in nor a declared struct"),
    "E008": ("type-not-available", "a type keyword does not exist in this version or needs an extension"),
    "E009": ("builtin-not-available", "a built-in variable does not exist in this stage or version"),
    "E010": ("invalid-builtin-redeclaration", "a built-in variable is redeclared in a way the spec does not allow"),
    # -- declarations ----------------------------------------------------
    "E020": ("invalid-qualifier", "a qualifier is not allowed on this declaration"),
    "E021": ("qualifier-wrong-stage", "a storage qualifier is not allowed in this shader stage"),
    "E022": ("qualifier-not-global", "a storage qualifier is used below global scope"),
    "E023": ("invalid-attribute-type", "an attribute has a type other than float, vec or mat"),
    "E024": ("invalid-varying-type", "a varying has a type other than float, vec, mat or arrays of them"),
    "E025": ("const-without-initializer", "a `const` variable has no initializer"),
    "E026": ("initializer-not-constant", "an initializer that must be a constant expression is not one"),
    "E027": ("initializer-not-allowed", "a uniform, attribute or varying has an initializer"),
    "E028": ("initializer-type-mismatch", "the initializer's type differs from the declared type"),
    "E029": ("array-size-not-constant", "an array size is not an integral constant expression"),
    "E030": ("array-size-not-positive", "an array size is zero or negative"),
    "E031": ("unsized-array-not-allowed", "an array without a size where one is required"),
    "E032": ("array-type-not-allowed", "an array type form or array of arrays not available in this version"),
    "E033": ("invalid-sampler-use", "a sampler is declared other than as a uniform or parameter"),
    "E034": ("invalid-void-use", "`void` used as the type of a variable, parameter or member"),
    "E035": ("invalid-struct", "a struct definition breaks a structure rule"),
    "E036": ("invalid-precision", "a precision qualifier or statement is not allowed here"),
    "E037": ("missing-default-precision", "a float in an ES fragment shader has no precision"),
    "E038": ("invalid-invariant", "`invariant` on something that is not an output"),
    "E039": ("invalid-centroid", "`centroid` on something that is not a varying"),
    "E040": ("conflicting-qualifiers", "two qualifiers that may not be combined"),
    "E041": ("invalid-parameter-qualifier", "a parameter qualifier breaks a parameter rule"),
    "E042": ("array-implicit-size-conflict", "an unsized array is used past the size it is later given"),
    # -- functions -------------------------------------------------------
    "E049": ("invalid-qualifier-redeclaration", "a qualifier other than `invariant` added to a declared name"),
    "E050": ("function-redefinition", "a function with this signature already has a body"),
    "E051": ("prototype-mismatch", "a declaration disagrees with an earlier one of the same signature"),
    "E052": ("return-type-overload", "functions differ only by return type"),
    "E053": ("recursion", "a function calls itself, directly or through others"),
    "E054": ("invalid-main", "`main` is not declared as `void main()`"),
    "E055": ("return-value-in-void", "`return value;` in a function that returns void"),
    "E056": ("missing-return-value", "`return;` in a function that returns a value"),
    "E057": ("return-type-mismatch", "the returned value's type differs from the return type"),
    "E058": ("function-not-global", "a function is declared below global scope"),
    "E059": ("undefined-function", "a function is called but has no definition"),
    "E060": ("builtin-function-redeclared", "a built-in function is redeclared where the spec forbids it"),
    "E062": ("function-redeclared", "a function prototype is repeated (GLSL ES 1.00)"),
    "E063": ("unnamed-parameter-in-definition", "a parameter of a function definition has no name (Mesa rejects it)"),
    "E061": ("invalid-return-type", "a function returns an array or sampler where the spec forbids it"),
    # -- calls and constructors --------------------------------------------
    "E070": ("no-matching-overload", "no overload takes the argument types given"),
    "E071": ("ambiguous-call", "more than one overload matches after implicit conversions"),
    "E072": ("argument-not-lvalue", "an `out` or `inout` argument is not an l-value"),
    "E073": ("constructor-argument-count", "a constructor has too few or too many arguments"),
    "E074": ("constructor-argument-type", "a constructor argument has a type it cannot take"),
    "E075": ("builtin-function-wrong-stage", "a built-in function exists only in another stage"),
    "E076": ("builtin-function-not-available", "a built-in function needs another version or an extension"),
    "E077": ("invalid-method", "a method other than `.length()` on an array, or `.length()` where unavailable"),
    # -- expressions -----------------------------------------------------
    "E100": ("reserved-operator", "an operator reserved in this version (`%`, `<<`, `&`, `~` ...)"),
    "E101": ("invalid-operand-types", "an operator does not take these operand types"),
    "E102": ("condition-not-bool", "a condition is not a scalar bool"),
    "E103": ("conditional-branch-mismatch", "the two branches of `?:` have different types"),
    "E104": ("not-an-lvalue", "an assignment or `++`/`--` target cannot be written"),
    "E105": ("read-only-variable", "a write to a const, uniform, attribute, input or read-only built-in"),
    "E106": ("assignment-type-mismatch", "the assigned value's type differs from the target's"),
    "E107": ("invalid-swizzle", "a swizzle names components the vector does not have"),
    "E108": ("no-such-field", "a struct has no field of this name"),
    "E109": ("invalid-field-access", "`.` on a value that is neither a struct nor a vector"),
    "E110": ("invalid-index-base", "`[]` on a value that is not an array, vector or matrix"),
    "E111": ("index-not-integer", "an index is not a scalar int"),
    "E112": ("index-out-of-range", "a constant index is outside the array, vector or matrix"),
    "E113": ("invalid-array-operation", "an operator that does not take arrays in this version"),
    "E114": ("void-value", "a void value used where a value is needed"),
    "E115": ("fragment-output-conflict", "a shader writes both gl_FragColor and gl_FragData"),
    "E116": ("sampler-not-constant-index", "a sampler array is indexed with a non-constant expression"),
    "E117": ("invalid-sequence-operand", "a comma operand is not a value"),
    # -- statements ------------------------------------------------------
    "E150": ("discard-outside-fragment", "`discard` outside a fragment shader"),
    "E151": ("break-outside-loop", "`break` outside a loop"),
    "E152": ("continue-outside-loop", "`continue` outside a loop"),
    "E153": ("return-outside-function", "`return` outside a function"),
    "E154": ("switch-not-available", "`switch` before GLSL 1.30"),
    "E155": ("statement-not-allowed", "a statement that this version does not have"),
    "E156": ("missing-return", "a non-void function can end without returning a value (warning)"),
    "E401": ("extension-not-implemented", "glslx knows the extension's directive but does not check its additions (warning)"),
    "E400": ("extension-use-warned", "a feature of an extension under `#extension NAME : warn` is used (warning)"),
    "E158": ("no-return-statement", "a non-void function has no return statement at all"),
    "E157": ("builtin-from-later-version", "a call resolves only to a built-in overload of the translation target's later version"),
    # -- GL_EXT_geometry_shader4 (glslx.semantic.geometry) ----------------
    "E430": ("geometry-shader4-not-enabled", "a geometry shader uses `varying in`/`varying out` or a built-in of GL_EXT_geometry_shader4 without enabling it"),
    "E431": ("geometry-input-not-array", "a geometry shader's `varying in` is not an array"),
    "E432": ("geometry-input-size", "a geometry input array's size is no vertex count of an input primitive, or differs from another input's"),
    "E433": ("geometry-varying-outside-geometry", "`varying in`/`varying out` in a vertex or fragment shader"),
    "E435": ("geometry-plain-varying", "`varying` without `in`/`out` in a geometry shader, read as `varying out` (warning)"),
    # -- constants -------------------------------------------------------
    "E200": ("constant-expression-error", "a constant expression cannot be evaluated (e.g. division by zero)"),
    # -- internal --------------------------------------------------------
    "E299": ("analysis-limit", "the checker gave up on a construct it cannot analyse (nesting too deep)"),
})
