"""The cameras a raster pass may render from: the scene's, or a light's.

A directional light's camera is orthographic, fitted to the scene's bounds (every object inside, so
every shadow caster is seen); a point light's is one of the six 90° faces of a cube around it, out to
its radius (OpenGL's cube-map face order and orientation, so the faces could fill a cube texture).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .data import SceneData, look_at, perspective, projection_matrix, view_matrix

__all__ = ["CameraView", "scene_camera", "light_camera", "CUBE_FACES", "orthographic"]

# (direction, up) of the cube faces +X, -X, +Y, -Y, +Z, -Z as OpenGL's cube maps orient them
CUBE_FACES: tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...] = (
    ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0)), ((-1.0, 0.0, 0.0), (0.0, -1.0, 0.0)),
    ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)), ((0.0, -1.0, 0.0), (0.0, 0.0, -1.0)),
    ((0.0, 0.0, 1.0), (0.0, -1.0, 0.0)), ((0.0, 0.0, -1.0), (0.0, -1.0, 0.0)),
)


@dataclass(frozen=True)
class CameraView:
    """World -> view and view -> clip, with what the ``Frame`` block says about the projection."""

    view: np.ndarray  # (4, 4) float64
    proj: np.ndarray  # (4, 4) float64
    near: float
    far: float
    fov: float  # vertical field of view, radians; 0 for orthographic
    extent: tuple[float, float]  # world size of the view (orthographic) or 2 tan(fov/2) per axis

    @property
    def view_proj(self) -> np.ndarray:
        out: np.ndarray = self.proj @ self.view
        return out


def orthographic(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """OpenGL clip-space orthographic projection (depth in [-1, 1] before the viewport transform)."""
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (right - left), 2 / (top - bottom), -2 / (far - near)
    m[0, 3], m[1, 3], m[2, 3] = -(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near)
    return m


def scene_camera(scene: SceneData, size: tuple[int, int]) -> CameraView:
    c = scene.camera
    t = 2 * math.tan(math.radians(c.fov) / 2)
    return CameraView(view_matrix(scene), projection_matrix(scene, size), c.near, c.far, math.radians(c.fov),
                      (t * size[0] / size[1], t))


def light_camera(scene: SceneData, light: int, face: int = 0) -> CameraView:
    """The camera of ``scene.lights[light]`` (``face`` 0..5 picks a point light's cube face)."""
    li = scene.lights[light]
    if li.kind == "directional":
        return _fitted_orthographic(scene, np.asarray(li.direction, np.float64))
    direction, up = CUBE_FACES[face]
    eye = np.asarray(li.position, np.float64)
    far = li.radius
    near = max(far * 1e-3, 1e-4)
    return CameraView(look_at(eye, eye + np.asarray(direction), up), perspective(90.0, 1.0, near, far), near, far,
                      math.pi / 2, (2.0, 2.0))


def _fitted_orthographic(scene: SceneData, direction: np.ndarray) -> CameraView:
    """An orthographic view along ``direction`` that holds the scene's bounding box, with a margin of
    1% of its size in depth (nothing clipped at the near or far plane)."""
    lo, hi = scene.bounds()
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):  # no objects: any unit box will do
        lo, hi = np.full(3, -1.0), np.full(3, 1.0)
    centre = (lo + hi) / 2
    radius = max(float(np.linalg.norm(hi - lo)) / 2, 1e-6)
    up = (0.0, 1.0, 0.0) if abs(direction[1]) < 0.99 else (1.0, 0.0, 0.0)
    view = look_at(centre - direction * 2 * radius, centre, up)
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    v = corners @ view.T
    x0, x1 = float(v[:, 0].min()), float(v[:, 0].max())
    y0, y1 = float(v[:, 1].min()), float(v[:, 1].max())
    margin = 0.01 * radius
    x0, x1, y0, y1 = x0 - margin, x1 + margin, y0 - margin, y1 + margin
    near, far = max(float(-v[:, 2].max()) - margin, 0.0), float(-v[:, 2].min()) + margin
    return CameraView(view, orthographic(x0, x1, y0, y1, near, far), near, far, 0.0, (x1 - x0, y1 - y0))
