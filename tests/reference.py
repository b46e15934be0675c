"""Float64 numpy references for the shading models, evaluated from decoded G-buffer AOVs.

These mirror the formulas in docs/effects.md, not the GLSL: a test compares the
GPU against them, so they are written from the maths, independently.
"""

from __future__ import annotations

import numpy as np

from rgraph.scene.data import SceneData, view_matrix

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


MIN_ROUGHNESS = 0.045  # the perceptual-roughness floor documented in docs/effects.md
MIN_NOV = 1e-4


def _normalize(v):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.where(n > 0, n, 1)


def fresnel(F0, VoH, variant="spherical_gaussian"):
    if variant == "schlick_pow5":
        return F0 + (1 - F0) * (1 - VoH)[:, None] ** 5
    return F0 + (1 - F0) * np.power(2.0, (-5.55473 * VoH - 6.98316) * VoH)[:, None]


def pbr(scene: SceneData, P, N, albedo, roughness, metallic, occlusion=None, emissive=None, fresnel_variant="spherical_gaussian",
        multiscatter=True):
    """Unreal's model exactly as the practice writes it, in float64 (plus the documented floors)."""
    N = _normalize(N)
    V = _normalize(-P)
    r = np.clip(roughness, MIN_ROUGHNESS, 1.0)
    alpha = r ** 2
    k = (r + 1) ** 2 / 8
    NoV = np.maximum((N * V).sum(1), MIN_NOV)
    F0 = 0.04 * (1 - metallic)[:, None] + albedo * metallic[:, None]
    diffuse = albedo * (1 - metallic)[:, None] / PI
    total = np.zeros_like(P)
    for light in lights_view(scene):
        E, L = incident(light, P)
        NoL = np.clip((N * L).sum(1), 0, 1)
        H = _normalize(V + L)
        NoH = np.clip((N * H).sum(1), 0, 1)
        VoH = np.clip((V * H).sum(1), 0, 1)
        D = alpha ** 2 / (PI * (NoH ** 2 * (alpha ** 2 - 1) + 1) ** 2)
        G1 = lambda x: x / (x * (1 - k) + k)
        G = G1(np.maximum(NoL, 1e-300)) * G1(NoV)
        F = fresnel(F0, VoH, fresnel_variant)
        spec = (D * G / (4 * np.maximum(NoL, 1e-300) * NoV))[:, None] * F
        total += np.where((NoL > 0)[:, None], (diffuse + spec) * E * NoL[:, None], 0.0)
    # ambient: diffuse colour + Karis' analytic environment BRDF
    c0 = np.array([-1, -0.0275, -0.572, 0.022])
    c1 = np.array([1, 0.0425, 1.04, -0.04])
    rr = r[:, None] * c0 + c1
    a004 = np.minimum(rr[:, 0] ** 2, np.power(2.0, -9.28 * NoV)) * rr[:, 0] + rr[:, 1]
    A = -1.04 * a004 + rr[:, 2]
    B = 1.04 * a004 + rr[:, 3]
    env = np.maximum(F0 * A[:, None] + B[:, None], 0.0)  # Karis' fit goes negative when rough; clamped
    diffuse_weight = albedo * (1 - metallic)[:, None]
    if multiscatter:  # Fdez-Aguera 2019: the energy one bounce loses comes back with the average Fresnel
        lost = 1 - np.clip(A + B, 0, 1)[:, None]
        f_avg = F0 + (1 - F0) / 21
        multiple = env * f_avg / np.maximum(1 - lost * f_avg, 1e-4) * lost
        diffuse_weight = multiple + diffuse_weight * np.maximum(1 - env - multiple, 0)
    amb = (diffuse_weight + env) * np.asarray(scene.ambient)[None, :]
    if occlusion is not None:
        amb = amb * occlusion[:, None]
    out = total + amb
    if emissive is not None:
        out = out + emissive
    return out
