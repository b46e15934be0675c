"""The shading models in float64 numpy, for oracles (ray-traced references shade their hit points).

Independent of the GLSL by construction: written from the formulas in docs/effects.md. The tests carry
their own, separate implementation and check this one against it.
"""

from __future__ import annotations

import numpy as np

from ..scene.data import SceneData, view_matrix
from .ibl_oracle import rest_weight

__all__ = ["lights_view", "lambert_radiance", "pbr_radiance", "MIN_ROUGHNESS"]

MIN_ROUGHNESS = 0.045


def lights_view(scene: SceneData) -> list[tuple[str, np.ndarray, np.ndarray, float]]:
    V = view_matrix(scene)
    out = []
    for light in scene.lights:
        c = np.asarray(light.color, np.float64) * light.intensity
        if light.kind == "point":
            out.append(("point", (V @ np.array([*light.position, 1.0]))[:3], c, light.radius))
        else:
            d = V[:3, :3] @ np.asarray(light.direction, np.float64)
            out.append(("directional", d / np.linalg.norm(d), c, 0.0))
    return out


def _incident(light: tuple[str, np.ndarray, np.ndarray, float], P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    kind, v, c, radius = light
    if kind == "directional":
        return np.broadcast_to(c, P.shape).copy(), np.broadcast_to(-v, P.shape).copy()
    d = v[None, :] - P
    dist2 = np.maximum((d * d).sum(1), 1e-4)
    dist = np.sqrt(dist2)
    window = np.clip(1 - (dist / radius) ** 4, 0, 1) ** 2
    return c[None, :] * (window / dist2)[:, None], d / dist[:, None]


def lambert_radiance(scene: SceneData, P: np.ndarray, N: np.ndarray, albedo: np.ndarray) -> np.ndarray:
    """Outgoing radiance of Lambert points (view space), ambient included."""
    N = N / np.linalg.norm(N, axis=1, keepdims=True)
    total = np.zeros_like(P)
    for light in lights_view(scene):
        E, L = _incident(light, P)
        total += E * np.clip((N * L).sum(1), 0, 1)[:, None]
    return np.asarray(albedo / np.pi * total + albedo * np.asarray(scene.ambient)[None, :], np.float64)


def pbr_radiance(scene: SceneData, P: np.ndarray, N: np.ndarray, albedo: np.ndarray, roughness: np.ndarray,
                 metallic: np.ndarray, eye: np.ndarray | None = None, fresnel: str = "spherical_gaussian",
                 multiscatter: bool = True) -> np.ndarray:
    """Outgoing radiance of PBR points towards ``eye`` (view space; the camera by default), ambient included
    (divided between specular, multiple scattering and diffuse as ``pbr.multiscatter`` says)."""
    N = N / np.linalg.norm(N, axis=1, keepdims=True)
    V = (np.zeros(3) if eye is None else eye) - P
    V = V / np.maximum(np.linalg.norm(V, axis=1, keepdims=True), 1e-300)
    r = np.clip(roughness, MIN_ROUGHNESS, 1.0)
    a2 = r ** 4
    k = (r + 1) ** 2 / 8
    NoV = np.maximum((N * V).sum(1), 1e-4)
    F0 = 0.04 * (1 - metallic)[:, None] + albedo * metallic[:, None]
    diffuse = albedo * (1 - metallic)[:, None] / np.pi
    total = np.zeros_like(P)
    for light in lights_view(scene):
        E, L = _incident(light, P)
        NoL = np.clip((N * L).sum(1), 0, 1)
        H = V + L
        H /= np.maximum(np.linalg.norm(H, axis=1, keepdims=True), 1e-300)
        NoH = np.clip((N * H).sum(1), 0, 1)
        VoH = np.clip((V * H).sum(1), 0, 1)
        D = a2 / (np.pi * (NoH ** 2 * (a2 - 1) + 1) ** 2)
        vis = 0.25 / ((NoL * (1 - k) + k) * (NoV * (1 - k) + k))
        if fresnel == "schlick_pow5":
            F = F0 + (1 - F0) * ((1 - VoH) ** 5)[:, None]
        else:
            F = F0 + (1 - F0) * np.power(2.0, (-5.55473 * VoH - 6.98316) * VoH)[:, None]
        total += ((diffuse + (D * vis)[:, None] * F) * E) * NoL[:, None]
    c0 = np.array([-1, -0.0275, -0.572, 0.022])
    c1 = np.array([1, 0.0425, 1.04, -0.04])
    rr = r[:, None] * c0 + c1
    a004 = np.minimum(rr[:, 0] ** 2, np.power(2.0, -9.28 * NoV)) * rr[:, 0] + rr[:, 1]
    A, B = -1.04 * a004 + rr[:, 2], 1.04 * a004 + rr[:, 3]
    env = np.maximum(F0 * A[:, None] + B[:, None], 0.0)
    rest = rest_weight(albedo, metallic, A, B, multiscatter)
    return np.asarray(total + (rest + env) * np.asarray(scene.ambient)[None, :], np.float64)
