"""The rewrites, in the order they run (sqlglot's optimizer RULES)."""

from __future__ import annotations

from .namer import rename_reserved
from .rewrite.attributes import attribute_to_in, builtin_attributes
from .rewrite.builtin_uniforms import builtin_uniforms, removed_constants
from .rewrite.builtin_varyings import builtin_varyings, remove_redeclarations
from .rewrite.clip_vertex import clip_vertex
from .rewrite.constant_sequences import constant_sequences
from .rewrite.directives import directives
from .rewrite.explicit_conversions import explicit_conversions
from .rewrite.extensions import drop_core_extensions
from .rewrite.frag_outputs import frag_outputs
from .rewrite.ftransform import ftransform
from .rewrite.geometry import geometry_stage
from .rewrite.global_initializers import global_initializers
from .rewrite.gpu_shader4 import gpu_shader4
from .rewrite.implicit_arrays import implicit_array_sizes
from .rewrite.precision import precision_defaults
from .rewrite.texture_calls import register_renames, texture_calls
from .rewrite.textures_1d import textures_1d
from .rewrite.uniform_initializers import uniform_initializers
from .rewrite.varyings import varying_to_in_out
from .rewrite.version import set_version

#: geometry_stage runs before builtin_varyings: both read the one varying
#: plan, and the geometry stage's inputs name the vertex stage's outputs.
#: Order matters where one rewrite asks for a built-in another declares
#: (ftransform and clip_vertex before the attribute and uniform rewrites);
#: global_initializers moves translated text, so it runs last; the
#: directive, constant-sequence and uniform-initializer edits come before it
#: (they drop the edits inside what they delete).
PIPELINE = (
    set_version,
    directives,
    drop_core_extensions,
    precision_defaults,
    rename_reserved,
    ftransform,
    clip_vertex,
    register_renames,
    textures_1d,
    texture_calls,
    gpu_shader4,
    remove_redeclarations,
    builtin_attributes,
    attribute_to_in,
    varying_to_in_out,
    geometry_stage,
    builtin_varyings,
    builtin_uniforms,
    removed_constants,
    frag_outputs,
    implicit_array_sizes,
    constant_sequences,
    explicit_conversions,
    uniform_initializers,
    global_initializers,
)
