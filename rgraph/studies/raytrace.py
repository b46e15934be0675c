"""Ray-traced oracles (Embree through embreex): what screen-space effects approximate.

The scene's triangles are built in world space once; queries come in view
space (the G-buffer's space) and are moved to world space here. Pure CPU;
embreex is an optional dependency (``pip install 'rgraph-gl[raytrace]'``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core.extras import require
from ..scene.data import SceneData, view_matrix

__all__ = ["RayScene", "ssao_reference", "box_blur", "noise_at_pixels"]


class RayScene:
    """All scene triangles in one Embree scene, queried with view-space rays."""

    def __init__(self, scene: SceneData) -> None:
        rtcs = require("embreex.rtcore_scene", "ray-traced references", "raytrace")
        TriangleMesh = require("embreex.mesh_construction", "ray-traced references", "raytrace").TriangleMesh
        tris = []
        owner = []
        for oi, o in enumerate(scene.objects):
            m = scene.meshes[o.mesh]
            p = m.positions.astype(np.float64) @ o.model[:3, :3].T + o.model[:3, 3]
            tris.append(p[m.indices.reshape(-1)].reshape(-1, 3, 3))
            owner.append(np.full(len(m.indices), oi, dtype=np.int64))
        self.triangle_object = np.concatenate(owner)  # primID -> object index
        self.scene = scene
        self._scene = rtcs.EmbreeScene()
        self._mesh = TriangleMesh(self._scene, np.concatenate(tris).astype(np.float32))
        self.view = view_matrix(scene)
        self.inv_view = np.linalg.inv(self.view)

    def to_world(self, p_view: np.ndarray, d_view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        pw = p_view @ self.inv_view[:3, :3].T + self.inv_view[:3, 3]
        dw = None if d_view is None else d_view @ self.inv_view[:3, :3].T
        return pw, dw

    def occluded(self, origins_view: np.ndarray, dirs_view: np.ndarray, dists: np.ndarray) -> np.ndarray:
        """Whether each view-space segment origin + t * dir, 0 < t < dist (dir unit) hits anything."""
        o, d = self.to_world(origins_view, dirs_view)
        out = np.zeros(len(o), dtype=bool)
        step = 1 << 20
        for i in range(0, len(o), step):
            res = self._scene.run(o[i:i + step].astype(np.float32), d[i:i + step].astype(np.float32),  # type: ignore[index]
                                  dists=dists[i:i + step].astype(np.float32), query="OCCLUDED")
            out[i:i + step] = np.asarray(res) != -1
        return out

    def intersect(self, origins_view: np.ndarray, dirs_view: np.ndarray, dists: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """For view-space rays: hit distance (inf if none), hit mask, object index (-1) and view-space
        unit geometric normal facing the ray."""
        o, d = self.to_world(origins_view, dirs_view)
        res: Any = self._scene.run(o.astype(np.float32), d.astype(np.float32), dists=dists.astype(np.float32), output=1)  # type: ignore[union-attr]
        hit = res["geomID"] != -1
        t = np.where(hit, res["tfar"].astype(np.float64), np.inf)
        obj = np.where(hit, self.triangle_object[np.maximum(res["primID"], 0)], -1)
        ng = res["Ng"].astype(np.float64) @ self.view[:3, :3].T
        ng /= np.maximum(np.linalg.norm(ng, axis=1, keepdims=True), 1e-30)
        ng = np.where(((ng * dirs_view).sum(1) > 0)[:, None], -ng, ng)
        return t, hit, obj, ng


def noise_at_pixels(noise: np.ndarray, xs: np.ndarray, ys_gl: np.ndarray) -> np.ndarray:
    """The rotation vector a shader's ``texelFetch(u_noise, px % n)`` reads at GL pixels (x, y_gl)."""
    n_h, n_w = noise.shape[:2]
    return noise[ys_gl % n_h, xs % n_w, :3].astype(np.float64)


def ssao_reference(rays: RayScene, P: np.ndarray, N: np.ndarray, rot: np.ndarray, kernel: np.ndarray,
                   radius: float) -> np.ndarray:
    """Ray-traced occlusion of exactly the SSAO kernel: per point, the fraction of kernel segments
    P -> P + TBN * k_i * radius that reach their end unblocked (TBN built as the shader builds it)."""
    N = N / np.maximum(np.linalg.norm(N, axis=1, keepdims=True), 1e-30)
    T = rot - N * (rot * N).sum(1, keepdims=True)
    bad = (T * T).sum(1) < 1e-8
    if bad.any():
        alt = np.where(np.abs(N[bad, 0:1]) < 0.9, np.cross(N[bad], [1.0, 0.0, 0.0]), np.cross(N[bad], [0.0, 1.0, 0.0]))
        T[bad] = alt
    T /= np.linalg.norm(T, axis=1, keepdims=True)
    B = np.cross(N, T)
    k = kernel[:, :3].astype(np.float64) * radius  # (s, 3)
    n, s = len(P), len(k)
    offs = (T[:, None, :] * k[None, :, 0:1] + B[:, None, :] * k[None, :, 1:2] + N[:, None, :] * k[None, :, 2:3])
    length = np.linalg.norm(offs, axis=2)
    dirs = offs / np.maximum(length, 1e-30)[..., None]
    eps = 1e-4 * np.maximum(1.0, np.linalg.norm(P, axis=1))
    origins = np.repeat(P + N * eps[:, None], s, axis=0)
    occ = rays.occluded(origins, dirs.reshape(-1, 3), np.maximum(length.reshape(-1) - np.repeat(eps, s), 0.0))
    return np.asarray(1.0 - occ.reshape(n, s).mean(axis=1), np.float64)


def box_blur(img: np.ndarray, size: int) -> np.ndarray:
    """The shaders' box filter: offsets -size//2 .. size-size//2-1, edges clamped (GL pixel order)."""
    h, w = img.shape
    lo = -(size // 2)
    acc = np.zeros((h, w))
    ys = np.arange(h)
    xs = np.arange(w)
    for dy in range(lo, lo + size):
        for dx in range(lo, lo + size):
            acc += img[np.clip(ys + dy, 0, h - 1)][:, np.clip(xs + dx, 0, w - 1)]
    return acc / (size * size)
