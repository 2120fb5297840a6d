"""Fixed-function GL state behind the built-in uniforms (GLSL 1.10 §7.5).

Matrices are kept in GL's mathematical (row, column) convention and handed
to the shader column-major.  Defaults are OpenGL 2.1's (Table 6.x):
"Light 0 ... DIFFUSE (1, 1, 1, 1) ... SPECULAR (1, 1, 1, 1); other lights
(0, 0, 0, 1)", POSITION (0, 0, 1, 0), SPOT_DIRECTION (0, 0, -1),
SPOT_CUTOFF 180, attenuation (1, 0, 0); material AMBIENT (0.2, 0.2, 0.2, 1),
DIFFUSE (0.8, 0.8, 0.8, 1), SPECULAR and EMISSION (0, 0, 0, 1), SHININESS 0;
LIGHT_MODEL_AMBIENT (0.2, 0.2, 0.2, 1); fog colour (0, 0, 0, 0), density 1,
start 0, end 1; depth range [0, 1]; eye and object planes S = (1, 0, 0, 0),
T = (0, 1, 0, 0), R = Q = 0.

Derived state (§7.5): "gl_NormalMatrix ... the transpose of the inverse of
the upper leftmost 3x3 of gl_ModelViewMatrix"; the light's ``halfVector`` is
the normalised sum of the light direction and the eye direction (0, 0, 1)
for a directional light; ``spotCosCutoff`` is cos(spotCutoff);
``gl_FrontLightProduct[i].ambient = gl_FrontMaterial.ambient *
gl_LightSource[i].ambient`` (and diffuse, specular); the scene colour is
``emission + ambient * gl_LightModel.ambient``.
"""

from __future__ import annotations

import numpy as np

from ..records import field, record

MAX_LIGHTS = 8
MAX_TEXTURE_COORDS = 8
MAX_CLIP_PLANES = 6


def _light(index: int) -> dict:
    on = index == 0
    return {
        "ambient": np.array([0, 0, 0, 1.0]),
        "diffuse": np.array([1.0, 1, 1, 1]) if on else np.array([0, 0, 0, 1.0]),
        "specular": np.array([1.0, 1, 1, 1]) if on else np.array([0, 0, 0, 1.0]),
        "position": np.array([0, 0, 1.0, 0]),
        "spotDirection": np.array([0, 0, -1.0]),
        "spotExponent": 0.0, "spotCutoff": 180.0,
        "constantAttenuation": 1.0, "linearAttenuation": 0.0, "quadraticAttenuation": 0.0,
    }


def _material() -> dict:
    return {"emission": np.array([0, 0, 0, 1.0]), "ambient": np.array([0.2, 0.2, 0.2, 1]),
            "diffuse": np.array([0.8, 0.8, 0.8, 1]), "specular": np.array([0, 0, 0, 1.0]),
            "shininess": 0.0}


def ortho_matrix(l, r, b, t, n, f) -> np.ndarray:
    """glOrtho (OpenGL 2.1 §2.11.2)."""
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (r - l), 2 / (t - b), -2 / (f - n)
    m[0, 3], m[1, 3], m[2, 3] = -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)
    return m


def frustum_matrix(l, r, b, t, n, f) -> np.ndarray:
    """glFrustum (OpenGL 2.1 §2.11.2)."""
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = 2 * n / (r - l), 2 * n / (t - b)
    m[0, 2], m[1, 2] = (r + l) / (r - l), (t + b) / (t - b)
    m[2, 2], m[2, 3] = -(f + n) / (f - n), -2 * f * n / (f - n)
    m[3, 2] = -1
    return m


@record
class FixedFunctionState:
    modelview: np.ndarray = field(default_factory=lambda: np.eye(4))
    projection: np.ndarray = field(default_factory=lambda: np.eye(4))
    texture_matrices: list = field(default_factory=lambda: [np.eye(4) for _ in range(MAX_TEXTURE_COORDS)])
    lights: list = field(default_factory=lambda: [_light(i) for i in range(MAX_LIGHTS)])
    front_material: dict = field(default_factory=_material)
    back_material: dict = field(default_factory=_material)
    light_model_ambient: np.ndarray = field(default_factory=lambda: np.array([0.2, 0.2, 0.2, 1]))
    fog: dict = field(default_factory=lambda: {"color": np.zeros(4), "density": 1.0, "start": 0.0, "end": 1.0})
    point: dict = field(default_factory=lambda: {
        "size": 1.0, "sizeMin": 0.0, "sizeMax": 1.0, "fadeThresholdSize": 1.0,
        "distanceConstantAttenuation": 1.0, "distanceLinearAttenuation": 0.0,
        "distanceQuadraticAttenuation": 0.0})
    depth_range: tuple = (0.0, 1.0)
    clip_planes: list = field(default_factory=lambda: [np.zeros(4) for _ in range(MAX_CLIP_PLANES)])
    clip_enabled: list = field(default_factory=lambda: [False] * MAX_CLIP_PLANES)
    texture_env_color: list = field(default_factory=lambda: [np.zeros(4) for _ in range(MAX_TEXTURE_COORDS)])
    current_color: np.ndarray = field(default_factory=lambda: np.array([1.0, 1, 1, 1]))
    flat_shading: bool = False
    two_side: bool = False
    depth_test: bool = False

    # -- the built-in uniforms ------------------------------------------
    def uniform(self, name: str):
        """The value of built-in uniform ``name`` for one invocation, in
        :mod:`.values` layout (shape (1, ...)), or None if unknown."""
        matrix = self._matrix(name)
        if matrix is not None:
            return _matrix_value(matrix)
        if name.startswith("gl_TextureMatrix"):
            suffix = name[len("gl_TextureMatrix"):]
            mats = [_derive(m, suffix) for m in self.texture_matrices]
            return np.stack([_matrix_value(m)[0] for m in mats])[None]
        if name == "gl_NormalMatrix":
            n = np.linalg.inv(self.modelview[:3, :3]).T
            return _matrix_value(n)
        if name == "gl_NormalScale":
            n = np.linalg.inv(self.modelview[:3, :3]).T
            return np.array([1 / np.linalg.norm(n[2])])
        if name == "gl_DepthRange":
            near, far = self.depth_range
            return {"near": _scalar(near), "far": _scalar(far), "diff": _scalar(far - near)}
        if name == "gl_LightSource":
            return [self._light_value(light) for light in self.lights]
        if name == "gl_LightModel":
            return {"ambient": _vec(self.light_model_ambient)}
        if name in ("gl_FrontMaterial", "gl_BackMaterial"):
            mat = self.front_material if name == "gl_FrontMaterial" else self.back_material
            return {k: (_vec(v) if k != "shininess" else _scalar(v)) for k, v in mat.items()}
        if name in ("gl_FrontLightModelProduct", "gl_BackLightModelProduct"):
            mat = self.front_material if "Front" in name else self.back_material
            return {"sceneColor": _vec(mat["emission"] + mat["ambient"] * self.light_model_ambient)}
        if name in ("gl_FrontLightProduct", "gl_BackLightProduct"):
            mat = self.front_material if "Front" in name else self.back_material
            return [{k: _vec(mat[k] * light[k]) for k in ("ambient", "diffuse", "specular")}
                    for light in self.lights]
        if name == "gl_Fog":
            fog = self.fog
            scale = 1 / (fog["end"] - fog["start"]) if fog["end"] != fog["start"] else 0.0
            return {"color": _vec(fog["color"]), "density": _scalar(fog["density"]),
                    "start": _scalar(fog["start"]), "end": _scalar(fog["end"]), "scale": _scalar(scale)}
        if name == "gl_Point":
            return {k: _scalar(v) for k, v in self.point.items()}
        if name == "gl_ClipPlane":
            return np.stack(self.clip_planes)[None]
        if name == "gl_TextureEnvColor":
            return np.stack(self.texture_env_color)[None]
        planes = {"S": [1, 0, 0, 0], "T": [0, 1, 0, 0], "R": [0, 0, 0, 0], "Q": [0, 0, 0, 0]}
        for kind in ("gl_EyePlane", "gl_ObjectPlane"):
            if name.startswith(kind) and name[len(kind):] in planes:
                return np.tile(np.array(planes[name[len(kind):]], float), (1, MAX_TEXTURE_COORDS, 1))
        return None

    def _matrix(self, name: str):
        """gl_ModelViewMatrix, gl_ProjectionMatrix, gl_ModelViewProjectionMatrix
        and their Inverse, Transpose, InverseTranspose forms; None for other names."""
        for base in ("gl_ModelViewProjectionMatrix", "gl_ModelViewMatrix", "gl_ProjectionMatrix"):
            suffix = name[len(base):] if name.startswith(base) else None
            if suffix in _MATRIX_SUFFIXES:
                m = {"gl_ModelViewMatrix": self.modelview, "gl_ProjectionMatrix": self.projection}.get(base)
                return _derive(self.projection @ self.modelview if m is None else m, suffix)
        return None

    def _light_value(self, light: dict) -> dict:
        pos = light["position"]
        direction = pos[:3] if pos[3] == 0 else pos[:3] / np.linalg.norm(pos[:3]) if np.any(pos[:3]) else pos[:3]
        half = direction / (np.linalg.norm(direction) or 1) + np.array([0, 0, 1.0])
        half = half / (np.linalg.norm(half) or 1)
        value = {k: (_vec(v) if isinstance(v, np.ndarray) else _scalar(v)) for k, v in light.items()}
        value["halfVector"] = _vec(np.append(half, 0.0))
        value["spotCosCutoff"] = _scalar(np.cos(np.radians(light["spotCutoff"])))
        return value


_MATRIX_SUFFIXES = ("", "Inverse", "Transpose", "InverseTranspose")


def _derive(m: np.ndarray, suffix: str) -> np.ndarray:
    if "Inverse" in suffix:
        try:
            m = np.linalg.inv(m)
        except np.linalg.LinAlgError:
            m = np.zeros_like(m)
    if "Transpose" in suffix:
        m = m.T
    return m


def _matrix_value(m: np.ndarray) -> np.ndarray:
    """GL's (row, column) matrix as the (1, cols, rows) column-major value."""
    return np.asarray(m, float).T[None]


def _vec(v) -> np.ndarray:
    return np.asarray(v, float)[None]


def _scalar(x) -> np.ndarray:
    return np.array([float(x)])
