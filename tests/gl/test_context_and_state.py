"""The headless context and the legacy-state derivations."""

from __future__ import annotations

import numpy as np
import pytest

from glslx.gl.context import describe, glsl_target, renderer, shared_context
from glslx.gl.legacy_state import builtin_value, manifest_uniforms
from glslx.render.state import FixedFunctionState
from glslx.verify.scene import rotation, scaling, translation


def test_an_egl_context_of_gl_3_3_or_later_is_created():
    ctx = shared_context()
    assert ctx.version_code >= 330
    assert renderer(ctx)
    assert "GL" in describe(ctx)
    assert glsl_target(ctx).endswith("core")


def _state():
    state = FixedFunctionState()
    state.modelview = translation(1, 2, -5) @ rotation(30, 1, 1, 0) @ scaling(1, 2, 3)
    state.projection = np.diag([1.5, 1.5, -1.2, 0.0]) + np.array([[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, -2.2],
                                                                  [0, 0, -1, 0]])
    return state


def _column_major(values, n):
    return np.asarray(values).reshape(n, n).T


def test_the_normal_matrix_is_the_inverse_transpose_of_the_upper_3x3():
    state = _state()
    normal = _column_major(builtin_value("gl_NormalMatrix", state), 3)
    assert np.allclose(normal, np.linalg.inv(state.modelview[:3, :3]).T)


def test_the_mvp_is_projection_times_modelview():
    state = _state()
    mvp = _column_major(builtin_value("gl_ModelViewProjectionMatrix", state), 4)
    assert np.allclose(mvp, state.projection @ state.modelview)


@pytest.mark.parametrize("suffix, derive", [("Inverse", np.linalg.inv), ("Transpose", np.transpose),
                                            ("InverseTranspose", lambda m: np.linalg.inv(m).T)])
def test_matrix_variants_are_derived_from_the_modelview(suffix, derive):
    state = _state()
    value = _column_major(builtin_value(f"gl_ModelViewMatrix{suffix}", state), 4)
    assert np.allclose(value, derive(state.modelview))


def test_light_and_material_fields_are_read_by_path():
    state = FixedFunctionState()
    state.lights[0]["diffuse"] = np.array([0.5, 0.25, 1, 1])
    state.front_material["diffuse"] = np.array([0.5, 0.5, 0.5, 1])
    assert np.allclose(builtin_value("gl_LightSource[0].diffuse", state), [0.5, 0.25, 1, 1])
    assert np.allclose(builtin_value("gl_FrontLightProduct[0].diffuse", state), [0.25, 0.125, 0.5, 1])


def test_manifest_entries_expand_struct_arrays_and_cut_arrays_to_size():
    manifest = {"stages": {"vertex": {"uniforms": [
        {"name": "glx_LightSource[i].diffuse", "builtin": "gl_LightSource[i].diffuse", "type": "vec4"},
        {"name": "glx_TextureMatrix", "builtin": "gl_TextureMatrix", "type": "mat4[2]"},
        {"name": "glx_NormalMatrix", "builtin": "gl_NormalMatrix", "type": "mat3"}]}}}
    values = manifest_uniforms(manifest, FixedFunctionState())
    assert np.allclose(values["glx_LightSource[0].diffuse"], [1, 1, 1, 1])
    assert np.allclose(values["glx_LightSource[1].diffuse"], [0, 0, 0, 1])
    assert values["glx_TextureMatrix"].size == 32
    assert values["glx_NormalMatrix"].size == 9
