"""Built-in shapes (plane, box, sphere, cylinder, capsule, cone, torus) as meshes, through trimesh."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .data import MeshData
from .model import Shape

__all__ = ["shape_mesh"]


def _plane(w: float, d: float) -> Any:
    import trimesh

    v = np.array([[-w / 2, 0, -d / 2], [w / 2, 0, -d / 2], [w / 2, 0, d / 2], [-w / 2, 0, d / 2]])
    f = np.array([[0, 2, 1], [0, 3, 2]])
    m = trimesh.Trimesh(v, f, process=False)
    m.visual = trimesh.visual.TextureVisuals(uv=  # type: ignore[no-untyped-call]
       np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64))
    return m


def shape_mesh(s: Shape) -> MeshData:
    import trimesh.creation as tc
    from trimesh.graph import smooth_shade

    if s.type == "plane":
        w, d = (s.size or (1.0, 1.0))[:2]
        tm = _plane(w, d)
        normals = np.tile([0.0, 1.0, 0.0], (4, 1))
        return MeshData(tm.vertices.astype(np.float32), normals.astype(np.float32),
                        tm.visual.uv.astype(np.float32), tm.faces.astype(np.uint32), True, "plane")
    if s.type == "box":
        tm = tc.box(extents=s.size or (1.0, 1.0, 1.0))
    elif s.type == "sphere":
        tm = tc.icosphere(subdivisions=s.subdivisions, radius=s.radius)
    elif s.type == "cylinder":
        tm = tc.cylinder(radius=s.radius, height=s.height, sections=s.sections)
    elif s.type == "capsule":
        tm = tc.capsule(radius=s.radius, height=s.height, count=[s.sections, s.sections])
    elif s.type == "cone":
        tm = tc.cone(radius=s.radius, height=s.height, sections=s.sections)
    else:
        tm = tc.torus(major_radius=s.radius, minor_radius=s.tube, major_sections=s.sections, minor_sections=max(12, s.sections // 2))
    convex = s.type != "torus"
    if s.type in ("box", "cylinder", "cone"):
        tm = smooth_shade(tm, angle=math.radians(30))
    normals = np.asarray(tm.vertex_normals, dtype=np.float32)
    if s.type == "sphere":
        normals = (tm.vertices / np.linalg.norm(tm.vertices, axis=1, keepdims=True)).astype(np.float32)
    uv = _spherical_uv(tm.vertices)
    return MeshData(np.asarray(tm.vertices, np.float32), normals, uv, np.asarray(tm.faces, np.uint32), convex, s.type)


def _spherical_uv(p: np.ndarray) -> np.ndarray:
    r = np.linalg.norm(p, axis=1) + 1e-12
    u = 0.5 + np.arctan2(p[:, 0], p[:, 2]) / (2 * np.pi)
    v = 0.5 - np.arcsin(np.clip(p[:, 1] / r, -1, 1)) / np.pi
    return np.stack([u, v], 1).astype(np.float32)
