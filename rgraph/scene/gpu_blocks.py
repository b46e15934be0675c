"""Generated resources: data that pipelines declare instead of code.

Each generator is a pure function of its declared arguments (and, for
``frame`` and the per-object table, of the scene and output size) returning
the exact bytes the executor uploads. Layouts here must match
``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl``.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .load import SceneData, look_at, perspective

__all__ = [
    "ssao_kernel", "noise_texture", "frame_block", "objects_block", "FRAME_BYTES", "OBJECT_BYTES", "MAX_LIGHTS",
    "view_matrix", "projection_matrix", "TEXTURE_FLAGS", "texture_flags",
]

MAX_LIGHTS = 32
_LIGHT_VEC4S = 3
_HEADER_VEC4S = 5 * 4 + 5  # five mat4, then viewport, clip, ambient, background, counts
FRAME_BYTES = (_HEADER_VEC4S + MAX_LIGHTS * _LIGHT_VEC4S) * 16
OBJECT_BYTES = 16 * 4 + 12 * 4 + 3 * 16  # mat4 model, mat3 (3 x vec4) normal, 3 vec4
TEXTURE_FLAGS = {"base_color": 1, "metallic_roughness": 2, "normal": 4, "occlusion": 8, "emissive": 16}


def texture_flags(textures: dict[str, Any]) -> int:
    """The TEX_* bits of a material's texture set, as the G-buffer shaders test them."""
    return sum(bit for name, bit in TEXTURE_FLAGS.items() if name in textures)


def ssao_kernel(count: int, seed: int, min_scale: float = 0.1) -> np.ndarray:
    """``count`` hemisphere samples (z >= 0) as vec4, lengths growing quadratically from ``min_scale`` to 1."""
    if not 1 <= count <= 1024:
        raise ValueError(f"kernel count must be in 1..1024, got {count}")
    rng = np.random.default_rng(seed)
    out = np.zeros((count, 4), dtype=np.float32)
    i = 0
    while i < count:
        v = rng.uniform(-1.0, 1.0, 3)
        v[2] = abs(v[2])
        n = float(np.linalg.norm(v))
        if n < 1e-3 or n > 1.0 or v[2] < 0.02 * n:
            continue  # reject: outside the unit ball, degenerate, or grazing the tangent plane
        v /= n
        t = i / count
        scale = min_scale + (1.0 - min_scale) * t * t
        out[i, :3] = v * scale  # length fixed by the index: more samples close to the origin
        i += 1
    return out


def noise_texture(size: int, seed: int, mode: str = "rotation") -> np.ndarray:
    """A ``size`` x ``size`` RGBA float32 texture of random vectors (row 0 first)."""
    if not 1 <= size <= 1024:
        raise ValueError(f"noise size must be in 1..1024, got {size}")
    rng = np.random.default_rng(seed)
    out = np.zeros((size, size, 4), dtype=np.float32)
    if mode == "rotation":
        a = rng.uniform(0.0, 2.0 * math.pi, (size, size))
        out[..., 0], out[..., 1] = np.cos(a), np.sin(a)
    elif mode == "uniform":
        out[:] = rng.uniform(0.0, 1.0, (size, size, 4))
    else:
        out[:] = rng.uniform(-1.0, 1.0, (size, size, 4))
    return out


def view_matrix(scene: SceneData) -> np.ndarray:
    c = scene.camera
    return look_at(c.position, c.target, c.up)


def projection_matrix(scene: SceneData, size: tuple[int, int]) -> np.ndarray:
    c = scene.camera
    return perspective(c.fov, size[0] / size[1], c.near, c.far)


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
    base = _HEADER_VEC4S * 4
    for i, light in enumerate(scene.lights[:MAX_LIGHTS]):
        j = base + i * _LIGHT_VEC4S * 4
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


def generate(kind: str, args: dict[str, Any]) -> np.ndarray:
    """Dispatch a scene-independent generator by name (used by the executor and ``plan``)."""
    if kind == "ssao_kernel":
        return ssao_kernel(int(args["count"]), int(args["seed"]), float(args.get("min_scale", 0.1)))
    if kind == "noise":
        return noise_texture(int(args["size"]), int(args["seed"]), str(args.get("mode", "rotation")))
    raise KeyError(kind)
