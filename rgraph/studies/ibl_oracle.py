"""Ground truth for image-based lighting: the environment's light reflected by the exact BRDF, a
Monte-Carlo integral in float64 that shares no code with the GPU's split sum.

The BRDF is rgraph's microfacet model as IBL uses it: GGX specular (alpha = roughness^2), Smith-Schlick G
with k = alpha / 2, Schlick's (1 - v.h)^5 Fresnel with F0 = lerp(0.04, albedo, metallic), and what the
single-scattering specular leaves: with ``multiscatter`` (the default, as ``pbr.multiscatter``) the
multiple-scattering lobe and the diffuse of Fdez-Aguera 2019 (lib/ambient_energy.glsl: Ems = 1 - E,
Favg = F0 + (1 - F0) / 21, both from this integral's own E), else Lambert albedo (1 - metallic) / pi.
The diffuse half is importance sampled by the cosine, the specular by
GGX half vectors; both use stratified (Hammersley-like) random samples, and with enough of them (4096
here) the estimate's own noise is below the errors measured. :func:`split_sum` is the same integral as
the split-sum approximation computes it (prefiltered radiance with N = V = R times the BRDF integral),
also in float64, to separate the approximation's error from the GPU's discretisation.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..scene.environment import EnvironmentData

__all__ = ["ibl_reference", "split_sum", "rest_weight", "frame_basis", "ibl_study_reference", "ibl_study_errors"]

IBL_PIXELS = 1500  # pixels a study measures at (random, fixed seed): the integral costs ~10 ms a pixel


def frame_basis(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    up = np.where(np.abs(n[:, 1:2]) < 0.999, np.array([[0.0, 1.0, 0.0]]), np.array([[1.0, 0.0, 0.0]]))
    t = np.cross(up, n)
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    return t, np.cross(n, t)


def _samples(count: int, rng: np.random.Generator, n: int) -> np.ndarray:
    """(n, count, 2) stratified uniforms: a jittered grid per point."""
    side = int(np.ceil(np.sqrt(count)))
    g = (np.stack(np.meshgrid(np.arange(side), np.arange(side)), -1).reshape(-1, 2)[:count] + 0.0)
    return (g[None] + rng.random((n, count, 2))) / side


def _ggx_half(xi: np.ndarray, a: np.ndarray) -> np.ndarray:
    """GGX half vectors in the local frame (z = N), pdf D(h) (N.H)."""
    a2 = (a * a)[:, None]
    cos_h = np.sqrt((1 - xi[..., 1]) / (1 + (a2 - 1) * xi[..., 1]))
    sin_h = np.sqrt(np.maximum(1 - cos_h ** 2, 0))
    ph = 2 * np.pi * xi[..., 0]
    out: np.ndarray = np.stack([sin_h * np.cos(ph), sin_h * np.sin(ph), cos_h], -1)
    return out


def _to_world(local: np.ndarray, t: np.ndarray, b: np.ndarray, n: np.ndarray) -> np.ndarray:
    out: np.ndarray = local[..., 0:1] * t[:, None] + local[..., 1:2] * b[:, None] + local[..., 2:3] * n[:, None]
    return out


def ibl_reference(env: EnvironmentData, N: np.ndarray, V: np.ndarray, albedo: np.ndarray, roughness: np.ndarray,
                  metallic: np.ndarray, count: int = 4096, seed: int = 7, multiscatter: bool = True) -> np.ndarray:
    """Radiance (n, 3) the environment sends towards V off surfaces (world-space unit N, V), float64."""
    rng = np.random.default_rng(seed)
    t, b = frame_basis(N)
    n = len(N)
    Ld = _diffuse(env, N, t, b, np.ones_like(albedo), np.zeros(n), _samples(count, rng, n))  # cosine-weighted mean
    spec = _specular(env, N, V, t, b, albedo, roughness, metallic, _samples(count, rng, n))
    A, B = _env_brdf(N, V, t, b, roughness, count, rng)
    out: np.ndarray = spec + rest_weight(albedo, metallic, A, B, multiscatter) * Ld
    return out


def _env_brdf(N: np.ndarray, V: np.ndarray, t: np.ndarray, b: np.ndarray, roughness: np.ndarray, count: int,
              rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """The split sum's (A, B) at each surface, by this integral under a white environment: F0 A + B."""
    white = EnvironmentData(np.ones((2, 4, 3), np.float32), 1.0, 0.0, "white")
    n = len(N)
    ones = np.ones((n, 3))
    A_plus_B = _specular(white, N, V, t, b, ones, roughness, np.ones(n), _samples(count, rng, n))[:, 0]
    B = _specular(white, N, V, t, b, np.zeros((n, 3)), roughness, np.ones(n), _samples(count, rng, n))[:, 0]
    return A_plus_B - B, B


def rest_weight(albedo: np.ndarray, metallic: np.ndarray, A: np.ndarray, B: np.ndarray, multiscatter: bool) -> np.ndarray:
    """What multiplies the cosine-weighted radiance: the diffuse, and with ``multiscatter`` the
    multiple-scattering lobe (lib/ambient_energy.glsl, in float64)."""
    F0 = 0.04 * (1 - metallic)[:, None] + albedo * metallic[:, None]
    if not multiscatter:
        return np.asarray(albedo * (1 - metallic)[:, None], np.float64)
    fss = np.maximum(F0 * A[:, None] + B[:, None], 0.0)
    ems = 1 - np.clip(A + B, 0, 1)[:, None]
    favg = F0 + (1 - F0) / 21
    ms = fss * favg / np.maximum(1 - ems * favg, 1e-4) * ems
    return np.asarray(ms + albedo * (1 - metallic)[:, None] * np.maximum(1 - fss - ms, 0), np.float64)


def _diffuse(env: EnvironmentData, N: np.ndarray, t: np.ndarray, b: np.ndarray, albedo: np.ndarray,
             metallic: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """Cosine-weighted directions: the estimator of the Lambert term is albedo (1 - m) L."""
    n, count = xi.shape[:2]
    r, ph = np.sqrt(xi[..., 0]), 2 * np.pi * xi[..., 1]
    local = np.stack([r * np.cos(ph), r * np.sin(ph), np.sqrt(np.maximum(1 - xi[..., 0], 0))], -1)
    Ld = env.radiance(_to_world(local, t, b, N).reshape(-1, 3)).reshape(n, count, 3).mean(1)
    return np.asarray(albedo * (1 - metallic)[:, None] * Ld, np.float64)


def _specular(env: EnvironmentData, N: np.ndarray, V: np.ndarray, t: np.ndarray, b: np.ndarray, albedo: np.ndarray,
              roughness: np.ndarray, metallic: np.ndarray, xi: np.ndarray) -> np.ndarray:
    n, count = xi.shape[:2]
    a = np.maximum(roughness, 1e-3) ** 2
    H = _to_world(_ggx_half(xi, a), t, b, N)
    VoH = (V[:, None] * H).sum(-1)
    L = 2 * VoH[..., None] * H - V[:, None]
    NoL, NoH = (N[:, None] * L).sum(-1), (N[:, None] * H).sum(-1)
    NoV = np.maximum((N * V).sum(-1), 1e-4)[:, None]
    k = (a / 2)[:, None]
    G = (NoV / (NoV * (1 - k) + k)) * (np.maximum(NoL, 0) / (np.maximum(NoL, 0) * (1 - k) + k))
    F0 = 0.04 * (1 - metallic)[:, None] + albedo * metallic[:, None]
    Fc = (1 - np.clip(VoH, 0, 1)) ** 5
    F = F0[:, None] * (1 - Fc[..., None]) + Fc[..., None]
    w = np.where(NoL > 0, G * np.clip(VoH, 0, 1) / np.maximum(NoH * NoV, 1e-8), 0.0)
    Li = env.radiance(L.reshape(-1, 3)).reshape(n, count, 3)
    return np.asarray((Li * F * w[..., None]).mean(1), np.float64)


def split_sum(env: EnvironmentData, N: np.ndarray, V: np.ndarray, albedo: np.ndarray, roughness: np.ndarray,
              metallic: np.ndarray, count: int = 4096, seed: int = 7, multiscatter: bool = True) -> np.ndarray:
    """The split-sum approximation of :func:`ibl_reference`'s specular part, evaluated exactly in float64:
    prefiltered radiance (GGX lobe around R with N = V = R, N.L-weighted) times the BRDF integral
    F0 A + B; the diffuse part as in the reference (it needs no approximation)."""
    rng = np.random.default_rng(seed)
    n = len(N)
    NoV = np.maximum((N * V).sum(-1), 1e-4)
    R = 2 * NoV[:, None] * N - V
    tr, br = frame_basis(R)
    a = np.maximum(roughness, 1e-3) ** 2
    xi = _samples(count, rng, n)
    H = _to_world(_ggx_half(xi, a), tr, br, R)
    L = 2 * (R[:, None] * H).sum(-1, keepdims=True) * H - R[:, None]
    NoL = np.maximum((R[:, None] * L).sum(-1), 0)
    pre = (env.radiance(L.reshape(-1, 3)).reshape(n, count, 3) * NoL[..., None]).sum(1) / np.maximum(NoL.sum(1), 1e-12)[:, None]
    # the BRDF integral for (N.V, roughness) with a white environment: F0 A + B
    t, b = frame_basis(N)
    A, B = _env_brdf(N, V, t, b, roughness, count, rng)
    F0 = 0.04 * (1 - metallic)[:, None] + albedo * metallic[:, None]
    Ld = _diffuse(env, N, t, b, np.ones_like(albedo), np.zeros(n), _samples(count, np.random.default_rng(seed), n))
    return np.asarray(rest_weight(albedo, metallic, A, B, multiscatter) * Ld + pre * (F0 * A[:, None] + B[:, None]),
                      np.float64)


def ibl_study_reference(job: Any, out: Any, rng: np.random.Generator) -> dict[str, Any]:
    """``rgraph tradeoff``'s ``oracle-ibl``: the integral at random geometry pixels of the precise reference
    render (the study's scene should have no lights, so the final image is the IBL term alone)."""
    from ..scene.data import view_matrix

    env = job.scene.environment
    if env is None:
        raise ValueError("oracle-ibl needs a scene with an environment")
    a = {k: v[1].astype(np.float64) for k, v in out.aovs.items()}
    flat = np.flatnonzero(a["material"][..., 0].reshape(-1) > 0)
    pick = np.sort(rng.choice(flat, min(IBL_PIXELS, len(flat)), replace=False))
    inv = np.linalg.inv(view_matrix(job.scene))[:3, :3]
    N = a["N"].reshape(-1, 3)[pick] @ inv.T
    V = -(a["P"].reshape(-1, 3)[pick] @ inv.T)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    args = (env, N, V, a["albedo"].reshape(-1, 3)[pick], a["roughness"].reshape(-1)[pick], a["metallic"].reshape(-1)[pick])
    return {"pick": pick, "truth": ibl_reference(*args, count=2048), "split_sum": split_sum(*args, count=2048)}


def ibl_study_errors(ref: dict[str, Any], out: Any) -> dict[str, float | None]:
    got = out.color[..., :3].reshape(-1, 3).astype(np.float64)[ref["pick"]]
    d = np.abs(got - ref["truth"])
    scale = float(np.abs(ref["truth"]).mean())
    return {"mae": float(d.mean()), "rms": float(np.sqrt((d ** 2).mean())), "max": float(d.max(initial=0.0)),
            "relative": float(d.mean() / max(scale, 1e-12)),
            "split_sum_relative": float(np.abs(ref["split_sum"] - ref["truth"]).mean() / max(scale, 1e-12)),
            "flip": None}
