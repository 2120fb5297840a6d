"""Scenes, meshes and the image comparison of glslx verify."""

from __future__ import annotations

import numpy as np
import pytest

from glslx.verify import meshes
from glslx.verify.compare import Tolerance, compare
from glslx.verify.scene import LECTURE_LIGHT, SceneError, default_scene, load_scene


@pytest.mark.parametrize("mesh, vertices, triangles", [
    (meshes.square(), 4, 2), (meshes.sphere(8, 4), 45, 48), (meshes.torus(0.25, 0.75, 6, 8), 63, 96)])
def test_built_in_meshes_have_the_glut_counts(mesh, vertices, triangles):
    assert mesh.vertex_count == vertices
    assert mesh.triangle_count == triangles


@pytest.mark.parametrize("mesh", [meshes.square(), meshes.sphere(), meshes.torus(), meshes.teapot()],
                         ids=lambda m: m.name)
def test_normals_are_unit_length_and_triangles_face_them(mesh):
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1)
    p = mesh.positions[mesh.triangles]
    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(np.einsum("ij,ij->i", face, mesh.normals[mesh.triangles].sum(axis=1)) > 0)


def test_the_square_lies_in_the_xy_plane_with_normal_z():
    sq = meshes.square()
    assert np.all(sq.positions[:, 2] == 0)
    assert np.all(sq.normals == [0, 0, 1])


def test_the_teapot_has_32_patches_and_sits_upright():
    assert len(meshes.teapot_patches()) == 32
    pot = meshes.teapot(1.0, grid=6)
    assert pot.triangle_count > 32 * 6 * 6
    assert np.ptp(pot.positions[:, 1]) < np.ptp(pot.positions[:, 0])  # wider (spout to handle) than tall


def test_sphere_normals_point_outwards():
    s = meshes.sphere(16, 8)
    assert np.allclose(s.normals, s.positions)


def test_obj_files_load_with_normals_computed_when_missing(tmp_path):
    path = tmp_path / "quad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    mesh = meshes.load_obj(path)
    assert mesh.triangle_count == 2
    assert np.allclose(mesh.normals, [0, 0, 1])


def test_the_default_scene_is_the_lecture_s_four_objects_lit_from_minus_1_2_3():
    scene = default_scene()
    assert [o.mesh.name.split("(")[0] for o in scene.objects] == ["square", "sphere", "torus", "teapot"]
    assert tuple(scene.light.position[:3]) == LECTURE_LIGHT


def test_a_good_scene_file_loads(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('size = [64, 32]\n[camera]\neye = [0, 0, 5]\n[light]\nposition = [1, 1, 1]\n'
                    '[uniforms]\ntint = [1, 0.5, 0.5]\n[[objects]]\nmesh = "torus"\nsides = 8\nrings = 12\n'
                    'rotate = [30, 1, 0, 0]\ncolor = [1, 0, 0]\n')
    scene = load_scene(path)
    assert (scene.width, scene.height) == (64, 32)
    assert scene.objects[0].mesh.triangle_count == 8 * 12 * 2
    assert scene.objects[0].color == (1.0, 0.0, 0.0, 1.0)
    assert scene.uniforms == {"tint": [1.0, 0.5, 0.5]}


@pytest.mark.parametrize("text, message", [
    ("sise = [1, 2]\n", "has no key 'sise'"),
    ("size = [0, 2]\n", "size must be"),
    ("[camera]\nfov = 3\n", "[camera] has no key 'fov'"),
    ("[camera]\nnear = 5\nfar = 1\n", "near < far"),
    ("[light]\nposition = [1, 2]\n", "[light] position must be a list of 3 or 4 numbers"),
    ("[[objects]]\nmesh = \"cube\"\n", "neither a built-in mesh"),
    ("[[objects]]\nmesh = \"sphere\"\nslices = 1\n", "slices must be an integer of at least 2"),
    ("[[objects]]\nmesh = \"missing.obj\"\n", "does not exist"),
    ("size = [1, \n", "not valid TOML"),
])
def test_a_bad_scene_file_says_what_to_fix(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(SceneError) as error:
        load_scene(path)
    assert message in str(error.value)


def test_identical_images_have_zero_error():
    image = np.random.default_rng(1).integers(0, 256, (8, 8, 4), dtype=np.uint8)
    result = compare(image, image)
    assert result.max_abs == (0, 0, 0, 0) and result.share_over == 0 and result.passed


def test_errors_are_per_channel_in_steps_and_the_share_counts_pixels_over_the_threshold():
    a = np.zeros((10, 10, 4), np.uint8)
    b = a.copy()
    b[0, 0, 0] = 10  # over a threshold of 3
    b[1, 1, 1] = 2  # within it
    result = compare(a, b, Tolerance(3, 0.005))
    assert result.max_abs == (10, 2, 0, 0)
    assert result.mean_abs[0] == pytest.approx(0.1)
    assert result.pixels_over == 1 and result.share_over == pytest.approx(0.01)
    assert not result.passed
    assert compare(a, b, Tolerance(3, 0.02)).passed
    assert tuple(result.diff[0, 0]) == (255, 0, 0, 255)


def test_tolerance_parses_steps_and_a_share():
    assert Tolerance.parse("3") == Tolerance(3, 0.005)
    assert Tolerance.parse("2,1%") == Tolerance(2, 0.01)
    with pytest.raises(ValueError):
        Tolerance.parse("lots")


@pytest.mark.parametrize("mesh", [meshes.square(), meshes.sphere(), meshes.torus(), meshes.teapot()],
                         ids=lambda m: m.name)
def test_the_tangent_frame_is_orthonormal_with_a_handedness_of_one(mesh):
    frame = mesh.tangents()
    t, w, b = frame[:, :3], frame[:, 3], mesh.bitangents()
    assert np.all(np.isfinite(frame)) and set(np.unique(w)) <= {-1.0, 1.0}
    assert np.allclose(np.linalg.norm(t, axis=1), 1) and np.allclose(np.linalg.norm(b, axis=1), 1)
    assert np.allclose(np.einsum("ij,ij->i", t, mesh.normals), 0, atol=1e-9)
    assert np.allclose(np.einsum("ij,ij->i", b, mesh.normals), 0, atol=1e-9)
    assert np.allclose(np.einsum("ij,ij->i", b, t), 0, atol=1e-9)


def test_the_tangent_points_where_u_grows_and_the_bitangent_where_v_grows():
    sq = meshes.square()
    assert np.allclose(sq.tangents(), [1, 0, 0, 1]) and np.allclose(sq.bitangents(), [0, 1, 0])
    flipped = meshes.square()
    flipped.texcoords = flipped.texcoords * [1, -1]  # v runs down: a left-handed frame
    assert np.allclose(flipped.tangents(), [1, 0, 0, -1]) and np.allclose(flipped.bitangents(), [0, -1, 0])
    s = meshes.sphere(16, 8)
    equator = np.abs(s.positions[:, 2]) < 1e-9
    # u = phi / 2pi around the z axis: the tangent is d/dphi, (-sin phi, cos phi, 0)
    phi = np.arctan2(s.positions[equator, 1], s.positions[equator, 0])
    expected = np.stack([-np.sin(phi), np.cos(phi), 0 * phi], axis=1)
    assert np.allclose(s.tangents()[equator, :3], expected, atol=1e-6)


def test_a_mesh_without_texture_coordinates_still_gets_a_perpendicular_tangent(tmp_path):
    path = tmp_path / "quad.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n")
    frame = meshes.load_obj(path).tangents()
    assert np.allclose(np.linalg.norm(frame[:, :3], axis=1), 1) and np.allclose(frame[:, 2], 0)
    assert np.all(frame[:, 3] == 1)
