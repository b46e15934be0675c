"""Float64 numpy references for the shading models, evaluated from decoded G-buffer AOVs.

These mirror the formulas in the README, not the GLSL: a test compares the
GPU against them, so they are written from the maths, independently.
"""

from __future__ import annotations

import numpy as np

from rgraph._generators import view_matrix
from rgraph._scene import SceneData

PI = np.pi


def lights_view(scene: SceneData):
    """(kind, position or direction in view space, rgb * intensity, radius) per light, in float64."""
    V = view_matrix(scene)
    out = []
    for l in scene.lights:
        c = np.asarray(l.color, np.float64) * l.intensity
        if l.kind == "point":
            out.append(("point", (V @ np.array([*l.position, 1.0]))[:3], c, l.radius))
        else:
            d = V[:3, :3] @ np.asarray(l.direction, np.float64)
            out.append(("dir", d / np.linalg.norm(d), c, 0.0))
    return out


def incident(light, P: np.ndarray):
    """Irradiance (n, 3) and unit direction to the light (n, 3) at view-space points P (n, 3)."""
    kind, v, c, radius = light
    if kind == "dir":
        return np.broadcast_to(c, P.shape).copy(), np.broadcast_to(-v, P.shape).copy()
    d = v[None, :] - P
    dist2 = np.maximum((d * d).sum(1), 1e-4)
    dist = np.sqrt(dist2)
    L = d / dist[:, None]
    x = dist / radius
    window = np.clip(1 - x ** 4, 0, 1) ** 2
    return c[None, :] * (window / dist2)[:, None], L


def lambert(scene: SceneData, P, N, albedo, ao=None):
    N = N / np.linalg.norm(N, axis=1, keepdims=True)
    total = np.zeros_like(P)
    for light in lights_view(scene):
        E, L = incident(light, P)
        total += E * np.clip((N * L).sum(1), 0, 1)[:, None]
    direct = albedo / PI * total
    ambient = albedo * np.asarray(scene.ambient)[None, :]
    out = direct + ambient
    if ao is not None:
        out = out * ao[:, None]
    return out
