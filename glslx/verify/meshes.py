"""Meshes for verify scenes: the lecture's shapes and OBJ files.

Every mesh is a triangle list with a unit normal per vertex (the lecture:
"We want our normals to have length 1 ... point toward the outside of an
object") and texture coordinates, triangles counter-clockwise seen from
the side the normals point to (OpenGL's default front face, §2.14.1).

* :func:`square`: the lecture's square in the x,y-plane, normal <0,0,1>;
* :func:`sphere`: ``glutSolidSphere(radius, slices, stacks)``;
* :func:`torus`: ``glutSolidTorus(inner, outer, sides, rings)`` — ``inner``
  is the tube's radius, ``outer`` the distance from the centre to the tube;
* :func:`teapot`: ``glutSolidTeapot(size)``: the 32 bicubic Bézier patches
  of the 1975 Utah teapot (public-domain data, :data:`TEAPOT_PATCHES` with
  their mirror images), evaluated on a ``grid`` x ``grid`` lattice with
  normals dP/du x dP/dv (``GL_AUTO_NORMAL``), rotated -90° about x, scaled
  by ``size / 2`` and centred as GLUT does;
* :func:`load_obj`: ``v``/``vt``/``vn``/``f`` of a Wavefront OBJ file
  (polygons split into fans; missing normals averaged from the faces).

Every mesh also gives a tangent frame for tangent-space (normal, parallax)
mapping: :meth:`Mesh.tangents`, a unit vector perpendicular to the normal
along the direction in which the texture's u coordinate grows, with the
handedness of the frame as w, and :meth:`Mesh.bitangents`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..records import record


@record
class Mesh:
    name: str
    positions: np.ndarray  # (n, 3)
    normals: np.ndarray  # (n, 3), unit length
    texcoords: np.ndarray  # (n, 2)
    triangles: np.ndarray  # (t, 3) vertex indices

    @property
    def vertex_count(self) -> int:
        return int(self.positions.shape[0])

    @property
    def triangle_count(self) -> int:
        return int(self.triangles.shape[0])

    def unindexed(self) -> dict:
        """Per-corner arrays for a ``GL_TRIANGLES`` draw: legacy attribute
        name -> (3t, k)."""
        index = self.triangles.reshape(-1)
        position = np.concatenate([self.positions[index], np.ones((index.size, 1))], axis=1)
        tex = np.concatenate([self.texcoords[index], np.zeros((index.size, 1)), np.ones((index.size, 1))], axis=1)
        return {"gl_Vertex": position, "gl_Normal": self.normals[index], "gl_MultiTexCoord0": tex}

    def tangents(self) -> np.ndarray:
        """(n, 4): per vertex, the unit tangent (x, y, z) and the handedness
        w (+1 or -1) of the frame tangent, bitangent, normal.

        Each triangle's dP/du and dP/dv (from its positions and texture
        coordinates) are summed at its corners, weighted by the triangle's
        area in texture space; the tangent is the sum of dP/du made
        perpendicular to the vertex normal (Gram-Schmidt), and w says
        whether cross(normal, tangent) points along the sum of dP/dv (+1)
        or against it (-1), as glTF's TANGENT attribute stores it.  Where
        the texture coordinates give no direction (degenerate, or none in
        an OBJ file) the tangent is cross(a, normal) for the coordinate axis
        ``a`` least aligned with the normal, w = +1."""
        n = self.normals
        tris = self.triangles
        p, uv = self.positions[tris], self.texcoords[tris]
        e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
        d1, d2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
        # dP/du * det and dP/dv * det, det = the triangle's signed (twice) area in texture space
        det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
        sign = np.where(det < 0, -1.0, 1.0)[:, None]
        du = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * sign
        dv = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * sign
        sum_u, sum_v = np.zeros_like(self.positions), np.zeros_like(self.positions)
        for k in range(3):
            np.add.at(sum_u, tris[:, k], du)
            np.add.at(sum_v, tris[:, k], dv)
        t = sum_u - n * np.einsum("ij,ij->i", n, sum_u)[:, None]
        length = np.linalg.norm(t, axis=1)
        scale = np.maximum(np.linalg.norm(sum_u, axis=1), 1e-30)
        bad = length <= 1e-6 * scale
        if bad.any():
            axes = np.eye(3)[np.argmin(np.abs(n[bad]), axis=1)]
            t[bad] = np.cross(axes, n[bad])
        t = _unit(t)
        w = np.where(np.einsum("ij,ij->i", np.cross(n, t), sum_v) < 0, -1.0, 1.0)
        w[bad] = 1.0
        return np.concatenate([t, w[:, None]], axis=1)

    def bitangents(self) -> np.ndarray:
        """(n, 3): cross(normal, tangent) * w, the unit vector perpendicular
        to both on the side where the texture's v grows."""
        frame = self.tangents()
        return np.cross(self.normals, frame[:, :3]) * frame[:, 3:]


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(length == 0, 1, length)


def _grid_triangles(rows: int, cols: int) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex lattice."""
    tris = []
    for i in range(rows):
        for j in range(cols):
            a, b = i * (cols + 1) + j, i * (cols + 1) + j + 1
            c, d = a + cols + 1, b + cols + 1
            tris += [(a, b, d), (a, d, c)]
    return np.array(tris, np.int64)


def _orient(mesh: Mesh) -> Mesh:
    """Make every triangle counter-clockwise about its vertices' normals."""
    p = mesh.positions[mesh.triangles]
    face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n = mesh.normals[mesh.triangles].sum(axis=1)
    flip = np.einsum("ij,ij->i", face, n) < 0
    tris = mesh.triangles.copy()
    tris[flip] = tris[flip][:, [0, 2, 1]]
    area = np.linalg.norm(face, axis=1) > 1e-12
    mesh.triangles = tris[area]
    return mesh


def square(size: float = 2.0) -> Mesh:
    """The lecture's square in the x,y-plane, centred at the origin, normal <0,0,1>."""
    h = size / 2
    positions = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], float)
    normals = np.tile([0.0, 0.0, 1.0], (4, 1))
    tex = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    return Mesh("square", positions, normals, tex, np.array([[0, 1, 2], [0, 2, 3]]))


def sphere(slices: int = 32, stacks: int = 16, radius: float = 1.0) -> Mesh:
    """glutSolidSphere: ``slices`` around the z axis, ``stacks`` along it."""
    if slices < 3 or stacks < 2:
        raise ValueError("a sphere needs slices >= 3 and stacks >= 2")
    theta = np.linspace(0, np.pi, stacks + 1)[:, None]  # from +z to -z
    phi = np.linspace(0, 2 * np.pi, slices + 1)[None, :]
    n = np.stack(np.broadcast_arrays(np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi),
                                     np.cos(theta) + 0 * phi), axis=-1).reshape(-1, 3)
    n = _unit(n)
    u, v = np.meshgrid(np.linspace(0, 1, slices + 1), np.linspace(1, 0, stacks + 1))
    tex = np.stack([u.reshape(-1), v.reshape(-1)], axis=1)
    return _orient(Mesh(f"sphere({slices}, {stacks})", n * radius, n, tex, _grid_triangles(stacks, slices)))


def torus(inner: float = 0.25, outer: float = 0.75, sides: int = 16, rings: int = 32) -> Mesh:
    """glutSolidTorus(innerRadius, outerRadius, nsides, rings) about the z axis."""
    if sides < 3 or rings < 3:
        raise ValueError("a torus needs sides >= 3 and rings >= 3")
    ring = np.linspace(0, 2 * np.pi, rings + 1)[:, None]
    side = np.linspace(0, 2 * np.pi, sides + 1)[None, :]
    cx, cy = np.cos(ring), np.sin(ring)
    normal = np.stack(np.broadcast_arrays(cx * np.cos(side), cy * np.cos(side), np.sin(side) + 0 * ring), -1)
    centre = np.stack(np.broadcast_arrays(outer * cx, outer * cy, 0 * side + 0 * ring), -1)
    positions = (centre + inner * normal).reshape(-1, 3)
    u, v = np.meshgrid(np.linspace(0, 1, sides + 1), np.linspace(0, 1, rings + 1))
    tex = np.stack([u.reshape(-1), v.reshape(-1)], axis=1)
    return _orient(Mesh(f"torus({inner}, {outer}, {sides}, {rings})", positions,
                        _unit(normal.reshape(-1, 3)), tex, _grid_triangles(rings, sides)))


def bernstein(t: np.ndarray):
    s = 1 - t
    return np.stack([s ** 3, 3 * t * s ** 2, 3 * t ** 2 * s, t ** 3], -1), \
        np.stack([-3 * s ** 2, 3 * s ** 2 - 6 * t * s, 6 * t * s - 3 * t ** 2, 3 * t ** 2], -1)


def teapot_patches() -> list[np.ndarray]:
    """The 32 patches (4x4x3 control points each): the 10 of the table and
    their mirror images (rim, body, lid and bottom in x and y; handle and
    spout in y only), as GLUT builds them."""
    from .teapot_data import TEAPOT_PATCHES, TEAPOT_VERTICES

    cp = np.asarray(TEAPOT_VERTICES, float)
    out = []
    for i, patch in enumerate(TEAPOT_PATCHES):
        idx = np.asarray(patch).reshape(4, 4)
        p = cp[idx]
        q = cp[idx[:, ::-1]] * [1, -1, 1]
        out += [p, q]
        if i < 6:
            out += [cp[idx[:, ::-1]] * [-1, 1, 1], cp[idx] * [-1, -1, 1]]
    return out


def teapot(size: float = 1.0, grid: int = 10) -> Mesh:
    """glutSolidTeapot(size), each patch on a ``grid`` x ``grid`` lattice."""
    t = np.linspace(0, 1, grid + 1)
    b, db = bernstein(t)
    positions, normals, texs, tris = [], [], [], []
    base = 0
    eps = 1e-3
    bn, dbn = bernstein(np.clip(t, eps, 1 - eps))
    for patch in teapot_patches():
        pos = np.einsum("ui,vj,ijk->uvk", b, b, patch)
        du = np.einsum("ui,vj,ijk->uvk", db, b, patch)
        dv = np.einsum("ui,vj,ijk->uvk", b, db, patch)
        n = np.cross(du, dv)
        # Degenerate corners (the lid's knob, the bottom's centre): take the
        # normal just inside the patch.
        nudged = np.cross(np.einsum("ui,vj,ijk->uvk", dbn, bn, patch), np.einsum("ui,vj,ijk->uvk", bn, dbn, patch))
        bad = np.linalg.norm(n, axis=-1) < 1e-6
        n[bad] = nudged[bad]
        positions.append(pos.reshape(-1, 3))
        normals.append(_unit(n.reshape(-1, 3)))
        uu, vv = np.meshgrid(t, t, indexing="ij")
        texs.append(np.stack([uu.reshape(-1), vv.reshape(-1)], 1))
        tris.append(_grid_triangles(grid, grid) + base)
        base += (grid + 1) ** 2
    positions = np.concatenate(positions)
    normals = np.concatenate(normals)
    # GLUT: glRotatef(270, 1, 0, 0); glScalef(0.5 * size, ...); glTranslatef(0, 0, -1.5).
    positions = positions - [0, 0, 1.5]
    rot = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]], float)  # 270° about x
    positions = positions @ rot.T * (0.5 * size)
    normals = normals @ rot.T
    centre_outward = np.einsum("ij,ij->i", normals, positions - positions.mean(axis=0))
    if np.mean(centre_outward) < 0:
        normals = -normals
    return _orient(Mesh(f"teapot({size})", positions, _unit(normals), np.concatenate(texs), np.concatenate(tris)))


def load_obj(path) -> Mesh:
    """A Wavefront OBJ file's ``v``, ``vt``, ``vn`` and ``f`` records."""
    path = Path(path)
    vs, vts, vns = [], [], []
    corners: dict[tuple, int] = {}
    positions, texcoords, normals, tris = [], [], [], []
    has_normals = True
    for number, raw in enumerate(path.read_text().splitlines(), start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        try:
            if words[0] == "v":
                vs.append([float(x) for x in words[1:4]])
            elif words[0] == "vt":
                vts.append([float(x) for x in (words[1:3] + ["0"])[:2]])
            elif words[0] == "vn":
                vns.append([float(x) for x in words[1:4]])
            elif words[0] == "f":
                face = []
                for ref in words[1:]:
                    parts = (ref.split("/") + ["", ""])[:3]
                    key = tuple(_obj_index(p, n) for p, n in zip(parts, (len(vs), len(vts), len(vns))))
                    if key not in corners:
                        corners[key] = len(positions)
                        positions.append(vs[key[0]])
                        texcoords.append(vts[key[1]] if key[1] is not None else [0.0, 0.0])
                        normals.append(vns[key[2]] if key[2] is not None else [0.0, 0.0, 0.0])
                        has_normals &= key[2] is not None
                    face.append(corners[key])
                tris += [(face[0], face[i], face[i + 1]) for i in range(1, len(face) - 1)]
        except (ValueError, IndexError) as error:
            raise ValueError(f"{path}:{number}: cannot read `{raw.strip()}` ({error})") from None
    if not tris:
        raise ValueError(f"{path}: no faces (`f` records)")
    positions, tris = np.array(positions, float), np.array(tris, np.int64)
    normals = np.array(normals, float)
    if not has_normals:
        p = positions[tris]
        face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
        normals = np.zeros_like(positions)
        for k in range(3):
            np.add.at(normals, tris[:, k], face)
    return Mesh(path.name, positions, _unit(normals), np.array(texcoords, float), tris)


def _obj_index(text: str, count: int):
    if not text:
        return None
    i = int(text)
    return i - 1 if i > 0 else count + i
