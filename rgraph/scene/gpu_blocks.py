"""The scene packed into the GPU blocks of the shader contract: the ``Frame`` uniform block and the
per-object table, as the exact bytes the executor uploads (layouts in :mod:`rgraph.core.contract`,
``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..core.contract import (
    FRAME_BYTES,
    FRAME_HEADER_VEC4S,
    FRAME_LIGHT_VEC4S,
    FRAME_VIEW_VEC4S,
    MAX_LIGHT_VIEWS,
    MAX_LIGHTS,
    OBJECT_BYTES,
    TEXTURE_FLAGS,
)
from .cameras import CameraView, light_camera, scene_camera
from .data import LightData, SceneData, view_matrix

__all__ = ["frame_block", "light_frame_block", "objects_block", "texture_flags"]


def texture_flags(textures: dict[str, Any]) -> int:
    """The TEX_* bits of a material's texture set, as the G-buffer shaders test them."""
    return sum(bit for name, bit in TEXTURE_FLAGS.items() if name in textures)


def light_frame_block(scene: SceneData, light: int, face: int, viewport: tuple[int, int], output: tuple[int, int],
                      views: Sequence[tuple[int, int]] = ()) -> np.ndarray:
    """The ``Frame`` block of a raster pass rendering from light view (``light``, ``face``) into a
    ``viewport``; the view (a cascade) and the listed light views are fitted to the ``output``'s camera."""
    return frame_block(scene, viewport, views=views, camera=light_camera(scene, light, face, output), output=output)


def frame_block(scene: SceneData, size: tuple[int, int], frame: int = 0, views: Sequence[tuple[int, int]] = (),
                camera: CameraView | None = None, output: tuple[int, int] | None = None) -> np.ndarray:
    """The std140 ``Frame`` uniform block as float32 (ints reinterpreted in place).

    Lights are given in view space, the space every screen pass works in. ``views`` are the plan's
    light views, (light, face) in order: each gets the matrix from camera view space to its clip space.
    ``camera`` replaces the scene's camera (a raster pass rendering from a light; ``size`` is then its
    viewport and ``output`` the size the light views' cascades are fitted to).
    """
    cam = camera or scene_camera(scene, size)
    view, proj = cam.view, cam.proj
    buf = np.zeros(FRAME_BYTES // 4, dtype=np.float32)
    for i, m in enumerate([view, proj, np.linalg.inv(proj), np.linalg.inv(view), proj @ view]):
        buf[i * 16 : (i + 1) * 16] = m.T.reshape(-1)  # column-major
    o = 80
    w, h = size
    buf[o : o + 4] = (w, h, 1.0 / w, 1.0 / h)
    buf[o + 4 : o + 8] = (cam.near, cam.far, cam.fov, w / h)
    buf[o + 8 : o + 11] = scene.ambient
    buf[o + 12 : o + 15] = scene.background
    ints = buf.view(np.int32)
    n = min(len(scene.lights), MAX_LIGHTS)
    ints[o + 16 : o + 20] = (n, frame, min(len(views), MAX_LIGHT_VIEWS), 0)
    _write_views(buf, np.linalg.inv(view_matrix(scene)), scene, views, output or size)
    base = (FRAME_HEADER_VEC4S + MAX_LIGHT_VIEWS * FRAME_VIEW_VEC4S) * 4
    for i, light in enumerate(scene.lights[:MAX_LIGHTS]):
        _write_light(buf, base + i * FRAME_LIGHT_VEC4S * 4, view, light, _view_range(views, i))
    return buf


def _view_range(views: Sequence[tuple[int, int]], light: int) -> tuple[int, int]:
    idx = [k for k, (li, _) in enumerate(views[:MAX_LIGHT_VIEWS]) if li == light]
    return (idx[0], len(idx)) if idx else (-1, 0)


def _write_views(buf: np.ndarray, inv_view: np.ndarray, scene: SceneData, views: Sequence[tuple[int, int]],
                 size: tuple[int, int]) -> None:
    base = FRAME_HEADER_VEC4S * 4
    for k, (light, face) in enumerate(views[:MAX_LIGHT_VIEWS]):
        cam = light_camera(scene, light, face, size)
        j = base + k * FRAME_VIEW_VEC4S * 4
        buf[j : j + 16] = (cam.view_proj @ inv_view).T.reshape(-1)
        buf[j + 16 : j + 20] = (*cam.extent, cam.near, cam.far)
        buf[j + 20] = cam.split


def _write_light(buf: np.ndarray, j: int, view: np.ndarray, light: LightData, views: tuple[int, int]) -> None:
    if light.kind == "point":
        p = view @ np.array([*light.position, 1.0])
        buf[j : j + 4] = (p[0], p[1], p[2], 0.0)
        buf[j + 8 : j + 12] = (0.0, 0.0, 0.0, light.radius)
    else:
        d = view[:3, :3] @ np.asarray(light.direction)
        d /= max(float(np.linalg.norm(d)), 1e-12)
        buf[j : j + 4] = (0.0, 0.0, 0.0, 1.0)
        buf[j + 8 : j + 12] = (d[0], d[1], d[2], 0.0)
    buf[j + 4 : j + 8] = (*light.color, light.intensity)
    buf.view(np.int32)[j + 12 : j + 16] = (*views, int(light.shadow is not None), 0)
    s = light.shadow
    if s is not None:
        buf[j + 16 : j + 20] = (s.resolution, s.bias, s.normal_bias, s.pcf)


def objects_block(scene: SceneData, order: list[int] | None = None) -> np.ndarray:
    """The std430 per-object table: model matrix, normal matrix, material parameters."""
    idx = list(range(len(scene.objects))) if order is None else order
    stride = OBJECT_BYTES // 4
    buf = np.zeros(len(idx) * stride, dtype=np.float32)
    for row, oi in enumerate(idx):
        o = scene.objects[oi]
        m = scene.materials[o.material]
        j = row * stride
        buf[j : j + 16] = o.model.T.reshape(-1)
        nm = np.linalg.inv(o.model[:3, :3]).T
        n4 = np.zeros((3, 4))
        n4[:, :3] = nm.T  # columns
        buf[j + 16 : j + 28] = n4.reshape(-1)
        flags = texture_flags(m.textures)
        buf[j + 28 : j + 32] = (*m.albedo, float(m.material_id))
        buf[j + 32 : j + 36] = (m.roughness, m.metallic, m.reflectivity, float(flags))
        buf[j + 36 : j + 40] = (*m.emissive, 0.0)
    return buf
