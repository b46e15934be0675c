"""The cameras a raster pass may render from: the scene's, or a light's.

A directional light's camera is orthographic, fitted to the scene's bounds (every object inside, so
every shadow caster is seen); a point light's is one of the six 90° faces of a cube around it, out to
its radius (OpenGL's cube-map face order and orientation, so the faces could fill a cube texture).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .data import SceneData, box_corners, look_at, perspective, projection_matrix, view_matrix

__all__ = ["CameraView", "scene_camera", "light_camera", "CUBE_FACES", "orthographic", "cascade_splits"]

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
    split: float = 0.0  # a cascade's far end: the scene camera's view depth up to which it is used (0: all)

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


def light_camera(scene: SceneData, light: int, face: int = 0, size: tuple[int, int] | None = None) -> CameraView:
    """The camera of ``scene.lights[light]``: ``face`` 0..5 picks a point light's cube face, or a directional
    light's cascade (fitted to that slice of the scene camera's view at output ``size``)."""
    li = scene.lights[light]
    if li.kind == "directional":
        travel = np.asarray(li.direction, np.float64)
        cascades = li.shadow.cascades if li.shadow is not None else 1
        if cascades > 1:
            return _cascade(scene, travel, face, cascades, size or (16, 9))
        return _fitted_orthographic(scene, travel)
    direction, up = CUBE_FACES[face]
    eye = np.asarray(li.position, np.float64)
    far = li.radius
    near = max(far * 1e-3, 1e-4)
    return CameraView(look_at(eye, eye + np.asarray(direction), up), perspective(90.0, 1.0, near, far), near, far,
                      math.pi / 2, (2.0, 2.0))


def _scene_box(scene: SceneData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(lo, hi, its 8 corners as homogeneous rows) of the scene's bounds (a unit box when empty)."""
    lo, hi = scene.bounds()
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        lo, hi = np.full(3, -1.0), np.full(3, 1.0)
    return lo, hi, box_corners(lo, hi)


def _light_view(lo: np.ndarray, hi: np.ndarray, direction: np.ndarray) -> tuple[np.ndarray, float]:
    centre, radius = (lo + hi) / 2, max(float(np.linalg.norm(hi - lo)) / 2, 1e-6)
    up = (0.0, 1.0, 0.0) if abs(direction[1]) < 0.99 else (1.0, 0.0, 0.0)
    return look_at(centre - direction * 2 * radius, centre, up), radius


def _ortho_around(view: np.ndarray, points: np.ndarray, casters: np.ndarray, margin: float,
                  split: float = 0.0, depth_margin: float | None = None) -> CameraView:
    """An orthographic camera of ``view`` whose x/y hold both ``points`` and ``casters`` projected (their
    rectangles' intersection: what is outside the scene casts and receives nothing), ``margin`` around
    them, and whose depth holds ``casters`` (``depth_margin`` beyond them; default ``margin``)."""
    v, c = points @ view.T, casters @ view.T
    x0, x1 = max(float(v[:, 0].min()), float(c[:, 0].min())), min(float(v[:, 0].max()), float(c[:, 0].max()))
    y0, y1 = max(float(v[:, 1].min()), float(c[:, 1].min())), min(float(v[:, 1].max()), float(c[:, 1].max()))
    x0, x1, y0, y1 = x0 - margin, max(x1, x0) + margin, y0 - margin, max(y1, y0) + margin
    dm = margin if depth_margin is None else depth_margin
    near, far = max(float(-c[:, 2].max()) - dm, 0.0), float(-c[:, 2].min()) + dm
    return CameraView(view, orthographic(x0, x1, y0, y1, near, far), near, far, 0.0, (x1 - x0, y1 - y0), split)


def _fitted_orthographic(scene: SceneData, direction: np.ndarray) -> CameraView:
    """An orthographic view along ``direction`` that holds the scene's bounding box, with a margin of
    1% of its size (nothing clipped at the near or far plane)."""
    lo, hi, corners = _scene_box(scene)
    view, radius = _light_view(lo, hi, direction)
    return _ortho_around(view, corners, corners, 0.01 * radius)


def cascade_splits(scene: SceneData, cascades: int) -> list[float]:
    """View depths bounding the cascades, near to far: the practical split scheme (Zhang et al. 2006,
    lambda = 0.75 between logarithmic and uniform) from the camera's near plane to the farthest point of
    the scene's bounds (or the far plane, if nearer)."""
    _, _, corners = _scene_box(scene)
    depth = -(corners @ view_matrix(scene).T)[:, 2]
    n = scene.camera.near
    f = max(min(scene.camera.far, float(depth.max())), n * 1.001)
    return [0.75 * n * (f / n) ** (i / cascades) + 0.25 * (n + (f - n) * i / cascades) for i in range(cascades + 1)]


def _cascade(scene: SceneData, direction: np.ndarray, index: int, cascades: int, size: tuple[int, int]) -> CameraView:
    """Cascade ``index``: x/y fitted to that slice of the camera's view frustum (clipped to the scene's
    bounds), depth to the whole scene, so every caster between the slice and the light is in the map."""
    lo, hi, corners = _scene_box(scene)
    view, radius = _light_view(lo, hi, direction)
    d0, d1 = cascade_splits(scene, cascades)[index:index + 2]
    t = math.tan(math.radians(scene.camera.fov) / 2)
    aspect = size[0] / size[1]
    inv = np.linalg.inv(view_matrix(scene))
    slice_view = np.array([[sx * d * t * aspect, sy * d * t, -d, 1.0] for d in (d0, d1) for sx in (-1, 1) for sy in (-1, 1)])
    # the margin is 1 % of the slice's own size: of the scene's, one far tall object (a 1e5 spike off
    # screen) made every cascade hundreds of units wide and every shadow vanish
    extent = float(np.linalg.norm(slice_view[7, :3] - slice_view[0, :3]))
    return _ortho_around(view, slice_view @ inv.T, corners, 0.01 * extent, d1, depth_margin=0.01 * radius)
