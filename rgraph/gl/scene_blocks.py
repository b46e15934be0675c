"""The scene's geometry as storage blocks for compute and fullscreen passes, and the device's atomics.

A compute rasteriser (``pipelines/visibility.yaml``) reads the scene's triangles itself. The system
provides them through the storage blocks of the shader contract (``SCENE_BLOCKS`` in
:mod:`rgraph.core.contract`, declared in ``shaders/lib/scene_geometry.glsl``), bound to any pass whose
shaders use them without binding them:

- ``SceneVertices``: the interleaved vertex buffer the raster passes draw from (the same GL buffer);
- ``SceneIndices``: the index buffer (uint, relative to the mesh's first vertex; the same GL buffer);
- ``SceneDraws``: a header ``uvec4(triangles, draws, 0, 0)``, then one ``uvec4`` per object (draw ``i``
  is object ``i``): first index, triangle count, base vertex, first global triangle;
- ``SceneTriangles``: per global triangle (objects in order, each its mesh's triangles), its object.

The two tables are built on first use, so a pipeline without such a pass uploads nothing more.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import moderngl
import numpy as np

from ..core.contract import ATOMIC_INT64_DEFINE
from .resources import SceneGeometry

__all__ = ["scene_block_buffers", "draw_tables", "atomic_int64", "system_defines"]

_ATOMIC_INT64_EXTENSIONS = ("GL_NV_shader_atomic_int64",)
_INT64_TYPES = ("GL_ARB_gpu_shader_int64", "GL_NV_gpu_shader5")


def draw_tables(geo: SceneGeometry) -> tuple[np.ndarray, np.ndarray]:
    """(SceneDraws as uint32 rows of four, SceneTriangles as uint32) for the scene of ``geo``."""
    sc = geo.scene
    rows = [[0, 0, 0, 0]]
    tri_object = []
    first_tri = 0
    for oi, o in enumerate(sc.objects):
        count = geo.mesh_count[o.mesh] // 3
        rows.append([geo.mesh_first[o.mesh], count, geo.mesh_base[o.mesh], first_tri])
        tri_object.append(np.full(count, oi, np.uint32))
        first_tri += count
    rows[0] = [first_tri, len(sc.objects), 0, 0]
    tris = np.concatenate(tri_object) if tri_object else np.zeros(1, np.uint32)
    return np.asarray(rows, np.uint32), tris


def scene_block_buffers(ctx: moderngl.Context, own: Callable[[Any], Any], geo: SceneGeometry) -> dict[str, Any]:
    """The buffers of the contract's scene blocks by block name (placeholders for an empty scene)."""
    draws, tris = draw_tables(geo)
    vbo = geo.vbo if geo.vbo is not None else own(ctx.buffer(reserve=32))
    ibo = geo.ibo if geo.ibo is not None else own(ctx.buffer(reserve=16))
    return {"SceneVertices": vbo, "SceneIndices": ibo, "SceneDraws": own(ctx.buffer(draws.tobytes())),
            "SceneTriangles": own(ctx.buffer(tris.tobytes()))}


def atomic_int64(ctx: moderngl.Context) -> bool:
    """Whether the driver has 64-bit integer atomics on storage buffers (and the 64-bit integer type)."""
    ext = set(ctx.extensions)
    return any(e in ext for e in _ATOMIC_INT64_EXTENSIONS) and any(e in ext for e in _INT64_TYPES)


def system_defines(ctx: moderngl.Context) -> dict[str, int]:
    """Defines the GL layer adds to every program: what this device can do (see the shader contract)."""
    return {ATOMIC_INT64_DEFINE: int(atomic_int64(ctx))}
