"""The scene packed into the GPU blocks of the shader contract: the ``Frame`` uniform block and the
per-object table, as the exact bytes the executor uploads (layouts in :mod:`rgraph.core.contract`,
``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl``)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..core.contract import FRAME_BYTES, FRAME_HEADER_VEC4S, FRAME_LIGHT_VEC4S, MAX_LIGHTS, OBJECT_BYTES, TEXTURE_FLAGS
from .data import SceneData, projection_matrix, view_matrix

__all__ = ["frame_block", "objects_block", "texture_flags"]


def texture_flags(textures: dict[str, Any]) -> int:
    """The TEX_* bits of a material's texture set, as the G-buffer shaders test them."""
    return sum(bit for name, bit in TEXTURE_FLAGS.items() if name in textures)


def frame_block(scene: SceneData, size: tuple[int, int], frame: int = 0) -> np.ndarray:
    """The std140 ``Frame`` uniform block as float32 (ints reinterpreted in place).

    Lights are given in view space, the space every screen pass works in.
    """
    view = view_matrix(scene)
    proj = projection_matrix(scene, size)
    buf = np.zeros(FRAME_BYTES // 4, dtype=np.float32)
    mats = [view, proj, np.linalg.inv(proj), np.linalg.inv(view), proj @ view]
    for i, m in enumerate(mats):
        buf[i * 16 : (i + 1) * 16] = m.T.reshape(-1)  # column-major
    o = 80
    w, h = size
    c = scene.camera
    buf[o : o + 4] = (w, h, 1.0 / w, 1.0 / h)
    buf[o + 4 : o + 8] = (c.near, c.far, math.radians(c.fov), w / h)
    buf[o + 8 : o + 11] = scene.ambient
    buf[o + 12 : o + 15] = scene.background
    ints = buf.view(np.int32)
    n = min(len(scene.lights), MAX_LIGHTS)
    ints[o + 16 : o + 20] = (n, frame, 0, 0)
    base = FRAME_HEADER_VEC4S * 4
    for i, light in enumerate(scene.lights[:MAX_LIGHTS]):
        j = base + i * FRAME_LIGHT_VEC4S * 4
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
    return buf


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
