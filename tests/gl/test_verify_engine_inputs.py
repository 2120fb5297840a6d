"""What verify feeds a program of its own attributes and matrices (WebGL
1, three.js): user attributes bound to the mesh's streams and the engine's
matrix uniforms set to the object's fixed-function matrices."""

from __future__ import annotations

import numpy as np
import pytest

from glslx.program import Program
from glslx.verify import meshes
from glslx.verify.cli import main
from glslx.verify.engine import bind
from glslx.verify.scene import Camera, Scene, SceneError, SceneObject, rotation, scaling, scene_from_dict, translation

ENGINE_VERT = """
attribute vec3 position;
attribute vec3 aNormal;
attribute vec2 a_texcoord;
attribute float weight;
uniform mat4 modelViewMatrix;
uniform mat4 u_projection;
uniform mat3 normalMatrix;
uniform mat4 uModelView;
uniform float tint;
varying vec3 n;
varying vec2 t;
void main() {
    n = normalMatrix * aNormal + vec3(weight * tint);
    t = a_texcoord;
    gl_Position = u_projection * (modelViewMatrix * vec4(position, 1.0));
}
"""
FRAG = "varying vec3 n;\nvarying vec2 t;\nvoid main() { gl_FragColor = vec4(normalize(n) * 0.5 + 0.5, 1.0); }\n"
FIXED_VERT = """
varying vec3 n;
varying vec2 t;
void main() {
    n = gl_NormalMatrix * gl_Normal;
    t = gl_MultiTexCoord0.xy;
    gl_Position = gl_ProjectionMatrix * (gl_ModelViewMatrix * gl_Vertex);
}
"""


def _program(vert: str, frag: str = FRAG) -> Program:
    return Program.from_sources([("engine.vert", vert, "vertex"), ("engine.frag", frag, "fragment")])


def _scene(**tables) -> Scene:
    scene = Scene([SceneObject(meshes.sphere(12, 6), translation(0.3, -0.2, 0) @ rotation(30, 1, 1, 0)
                               @ scaling(1, 0.7, 1.2), (1, 1, 1, 1))], 48, 48,
                  camera=Camera(eye=(0.5, 0.4, 4.0), fovy=50.0))
    for key, value in tables.items():
        setattr(scene, key, value)
    return scene


def test_engine_names_bind_the_attributes_and_matrices_the_program_declares():
    bound = bind(_scene(), _program(ENGINE_VERT))
    assert bound.bound_attributes == {"position": "position", "aNormal": "normal", "a_texcoord": "texcoord"}
    assert bound.bound_uniforms == {"modelViewMatrix": "modelview", "u_projection": "projection",
                                    "normalMatrix": "normal", "uModelView": "modelview"}


def test_a_scene_table_overrides_the_convention_and_a_scene_uniform_keeps_its_value():
    scene = _scene(attributes={"weight": "texcoord", "position": "normal"})
    scene.uniforms = {"uModelView": [0.0] * 16}
    bound = bind(scene, _program(ENGINE_VERT))
    assert bound.bound_attributes["weight"] == "texcoord" and bound.bound_attributes["position"] == "normal"
    assert "uModelView" not in bound.bound_uniforms


def test_bound_attributes_carry_the_mesh_streams_padded_as_gl_pads_them():
    scene = bind(_scene(), _program(ENGINE_VERT))
    obj = scene.objects[0]
    attrs = scene.object_attributes(obj)
    index = obj.mesh.triangles.reshape(-1)
    assert np.array_equal(attrs["position"][:, :3], obj.mesh.positions[index])
    assert np.all(attrs["position"][:, 3] == 1)
    assert np.array_equal(attrs["aNormal"][:, :3], obj.mesh.normals[index])
    assert np.array_equal(attrs["a_texcoord"], np.concatenate(
        [obj.mesh.texcoords[index], np.zeros((index.size, 1)), np.ones((index.size, 1))], axis=1))
    assert "weight" not in attrs


def test_engine_matrices_are_the_objects_fixed_function_matrices_column_major():
    scene = bind(_scene(), _program(ENGINE_VERT))
    obj = scene.objects[0]
    state = scene.fixed_function_state(obj)
    values = scene.object_uniforms(obj, state)
    modelview = scene.camera.view_matrix() @ obj.model
    assert np.allclose(np.reshape(values["modelViewMatrix"], (4, 4)).T, modelview)
    assert np.allclose(np.reshape(values["u_projection"], (4, 4)).T, scene.camera.projection_matrix(1.0))
    normal = np.reshape(values["normalMatrix"], (3, 3)).T
    assert np.allclose(normal, np.linalg.inv(modelview[:3, :3]).T)
    assert not np.allclose(normal, modelview[:3, :3])  # the scaling makes them differ: the inverse transpose


@pytest.mark.parametrize("backend", ["interpreter", "gl"])
def test_both_back_ends_draw_the_engine_program_as_its_fixed_function_twin(backend):
    """The same picture from the program of user attributes and engine
    matrices as from the one of gl_Vertex, gl_Normal and the built-in
    matrices: the streams and matrices reach the back end (a blank or a
    random-matrix picture would differ)."""
    from glslx.verify.run import render_gl, render_interpreter

    render = render_interpreter if backend == "interpreter" else render_gl
    engine = render(ENGINE_VERT, FRAG, bind(_scene(), _program(ENGINE_VERT)))
    fixed = render(FIXED_VERT, FRAG, _scene())
    assert len(np.unique(fixed.reshape(-1, 4), axis=0)) > 20
    assert np.abs(engine.astype(int) - fixed.astype(int)).max() <= 2


def test_a_scene_table_naming_an_attribute_the_program_lacks_is_a_usage_error(tmp_path, capsys):
    (tmp_path / "engine.vert").write_text(ENGINE_VERT)
    (tmp_path / "engine.frag").write_text(FRAG)
    scene = tmp_path / "scene.toml"
    scene.write_text('[attributes]\naPos = "position"\n')
    status = main([str(tmp_path / "engine.vert"), str(tmp_path / "engine.frag"), "--scene", str(scene),
                   "--size", "16x16", "--quiet", "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert status == 2
    assert "[attributes] aPos: the program declares no attribute 'aPos'" in err and "Traceback" not in err


@pytest.mark.parametrize("table, message", [
    ({"attributes": {"position": "colour"}}, "[attributes] position = 'colour': use one of position, normal"),
    ({"engine_uniforms": {"m": "world"}}, "[engine_uniforms] m = 'world': use one of modelview"),
    ({"attributes": ["position"]}, "[attributes] must be a table"),
])
def test_scene_tables_of_unknown_streams_or_matrices_say_what_to_use(table, message):
    with pytest.raises(SceneError) as error:
        scene_from_dict(table)
    assert message in str(error.value)


def test_an_engine_uniform_of_the_wrong_type_is_a_scene_error():
    with pytest.raises(SceneError, match=r"\[engine_uniforms\] normalMatrix: modelview is a mat4"):
        bind(_scene(engine_uniforms={"normalMatrix": "modelview"}), _program(ENGINE_VERT))


def test_verify_says_which_engine_inputs_it_bound(tmp_path, capsys):
    import json

    (tmp_path / "engine.vert").write_text(ENGINE_VERT)
    (tmp_path / "engine.frag").write_text(FRAG)
    args = [str(tmp_path / "engine.vert"), str(tmp_path / "engine.frag"), "--size", "16x16", "--sets", "1",
            "--quiet", "--out", str(tmp_path / "out")]
    assert main(args) == 0
    assert ("engine inputs: attribute position = position; attribute aNormal = normal; attribute a_texcoord = "
            "texcoord; uniform modelViewMatrix = modelview matrix;") in capsys.readouterr().out
    assert main(args + ["--json"]) == 0
    inputs = json.loads(capsys.readouterr().out.splitlines()[-1])["engine_inputs"]
    assert inputs["uniforms"]["normalMatrix"] == "normal" and "weight" not in inputs["attributes"]


@pytest.mark.parametrize("backend", ["interpreter", "gl"])
def test_a_colour_attribute_reads_the_objects_colour_as_gl_color_does(backend):
    from glslx.verify.run import render_gl, render_interpreter

    vert = ("attribute vec3 position;\nattribute vec4 a_color;\nuniform mat4 modelViewMatrix, projectionMatrix;\n"
            "varying vec4 c;\nvoid main() { c = a_color;\n"
            "  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }\n")
    fixed = "varying vec4 c;\nvoid main() { c = gl_Color; gl_Position = ftransform(); }\n"
    frag = "varying vec4 c;\nvoid main() { gl_FragColor = c; }\n"
    render = render_interpreter if backend == "interpreter" else render_gl
    scene = _scene()
    scene.objects[0].color = (0.9, 0.3, 0.6, 1.0)
    bound = bind(scene, _program(vert, frag))
    assert bound.bound_attributes["a_color"] == "color"
    engine, twin = render(vert, frag, bound), render(fixed, frag, scene)
    assert np.any(np.all(np.abs(twin.astype(int) - [230, 77, 153, 255]) <= 1, axis=-1))  # the colour, not black
    assert np.abs(engine.astype(int) - twin.astype(int)).max() <= 1


def test_an_engine_uniform_the_scene_also_sets_is_a_scene_error():
    scene = _scene(engine_uniforms={"uModelView": "modelview"})
    scene.uniforms = {"uModelView": [1.0] * 16}
    with pytest.raises(SceneError, match=r"\[engine_uniforms\] uModelView: \[uniforms\] sets uModelView too"):
        bind(scene, _program(ENGINE_VERT))


CAMERA_FRAG = """
uniform vec3 cameraPosition;
varying vec3 n;
varying vec2 t;
void main() { gl_FragColor = vec4(cameraPosition * 0.2, 1.0); }
"""


def test_camera_position_binds_to_the_cameras_place_in_world_space():
    """three.js's ``cameraPosition`` is the eye in world coordinates: the
    translation of the inverse view matrix, whatever the object's model."""
    scene = bind(_scene(), _program(ENGINE_VERT, CAMERA_FRAG))
    assert scene.bound_uniforms["cameraPosition"] == "camera"
    obj = scene.objects[0]
    values = scene.object_uniforms(obj, scene.fixed_function_state(obj))
    assert np.allclose(values["cameraPosition"], (0.5, 0.4, 4.0))


def test_a_camera_position_of_the_wrong_type_is_a_scene_error():
    frag = "uniform vec4 eye;\nvoid main() { gl_FragColor = eye; }\n"
    with pytest.raises(SceneError, match=r"\[engine_uniforms\] eye: camera is a vec3"):
        bind(_scene(engine_uniforms={"eye": "camera"}), _program(ENGINE_VERT, frag))


@pytest.mark.parametrize("backend", ["interpreter", "gl"])
def test_both_back_ends_draw_with_the_bound_camera_position(backend):
    from glslx.verify.run import render_gl, render_interpreter

    render = render_interpreter if backend == "interpreter" else render_gl
    image = render(ENGINE_VERT, CAMERA_FRAG, bind(_scene(), _program(ENGINE_VERT, CAMERA_FRAG)))
    drawn = image[np.any(image[..., :3] > 0, axis=-1)]
    assert len(drawn) and np.all(np.abs(drawn.astype(int) - [26, 20, 204, 255]) <= 1)


def test_tangent_and_bitangent_attributes_bind_to_the_meshes_tangent_frame():
    vert = ("attribute vec3 aTangent;\nattribute vec4 in_Tangent;\nattribute vec3 Bitangent;\nattribute vec3 a_binormal;\n"
            "attribute vec3 axis;\nvarying vec3 v;\n"
            "void main() { v = aTangent + in_Tangent.xyz * in_Tangent.w + Bitangent + a_binormal + axis;\n"
            "  gl_Position = ftransform(); }\n")
    frag = "varying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n"
    bound = bind(_scene(), _program(vert, frag))
    assert bound.bound_attributes == {"aTangent": "tangent", "in_Tangent": "tangent", "Bitangent": "bitangent",
                                      "a_binormal": "bitangent"}
    assert bound.unbound_attributes == ["axis"]
    obj = bound.objects[0]
    attrs = bound.object_attributes(obj)
    index = obj.mesh.triangles.reshape(-1)
    assert np.array_equal(attrs["in_Tangent"], obj.mesh.tangents()[index])  # w: the handedness
    assert np.array_equal(attrs["Bitangent"][:, :3], obj.mesh.bitangents()[index])
    assert np.all(attrs["Bitangent"][:, 3] == 1)
