"""Built-in functions, variables and constants of GLSL 1.10-4.60 and GLSL
ES 1.00-3.20, as data tables (rows with ``since`` / ``deprecated_in`` /
``removed_in`` / ``es_since`` / ``es_until`` / ``stages`` / ``extension``
columns) and dict-backed lookups over them.

* :mod:`.functions` (rows in :mod:`.functions_common` and
  :mod:`.functions_texture`): GLSL 1.10/1.20 §8, ES 1.00 §8 and the 1.30+
  function chapters.
* :mod:`.variables`: GLSL 1.10 §7.1-7.6, ES 1.00 §7, the built-in structs.
* :mod:`.constants`: GLSL 1.10/1.20/1.30/1.50 §7.4, ES 1.00 §7.4, ES 3.00 §7.3.
"""

from .constants import BuiltinConstant, constant_value, constants_for, lookup_constant
from .functions import (
    FUNCTION_ROWS,
    all_overloads,
    all_signatures,
    builtin_function_names,
    is_builtin_function_name,
    is_constant_foldable,
    lookup_functions,
)
from .signatures import ALL, FRAGMENT, GEOMETRY, VERTEX, Builtin, FunctionSignature, Param, Stage
from .variables import (
    STRUCTS,
    Access,
    BuiltinVariable,
    is_builtin_variable_name,
    lookup_variable,
    variables_for,
)

__all__ = [
    "ALL", "FRAGMENT", "GEOMETRY", "VERTEX", "Access", "Builtin", "BuiltinConstant",
    "BuiltinVariable", "FUNCTION_ROWS", "FunctionSignature", "Param", "STRUCTS", "Stage",
    "all_overloads", "all_signatures", "builtin_function_names", "constant_value",
    "constants_for", "is_builtin_function_name", "is_builtin_variable_name",
    "is_constant_foldable", "lookup_constant", "lookup_functions", "lookup_variable",
    "variables_for",
]
