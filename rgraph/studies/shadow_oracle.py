"""Ground truth for shadow maps: one Embree ray from every G-buffer position to a light (lights have no
area, so one ray is exact), and the shadow maps' error against it — the fraction of pixels whose lit or
shadowed state differs, the mean visibility error, and the radiance that error costs (the light's own
unshadowed contribution in float64, times the visibility error)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from ..scene.data import SceneData
from .raytrace import RayScene

__all__ = ["ray_traced_visibility", "shadow_errors", "first_shadow_light", "pixels"]


def first_shadow_light(scene: SceneData) -> int:
    return next((i for i, l in enumerate(scene.lights) if l.shadow is not None), -1)


def ray_traced_visibility(scene: SceneData, light: int, P: np.ndarray, N: np.ndarray,
                          rays: RayScene | None = None) -> np.ndarray:
    """1 where the view-space points ``P`` (n, 3) see light ``light``, else 0; a surface facing away from
    the light is in its own shadow. Rays start a hair off the surface, on the side the normal faces."""
    rays = rays or RayScene(scene)
    li = scene.lights[light]
    view = rays.view
    if li.kind == "directional":
        L = -(view[:3, :3] @ np.asarray(li.direction, np.float64))
        L = np.broadcast_to(L / np.linalg.norm(L), P.shape).copy()
        dist = np.full(len(P), 1e6)
    else:
        lp = (view @ np.array([*li.position, 1.0]))[:3]
        d = lp - P
        dist = np.linalg.norm(d, axis=1)
        L = d / np.maximum(dist, 1e-12)[:, None]
    eps = 1e-3 * np.maximum(np.linalg.norm(P, axis=1), 1.0)
    facing = (N * L).sum(1) > 0
    origin = P + N * eps[:, None]
    hit = rays.occluded(origin, L, np.maximum(dist - eps, 1e-6))
    out: np.ndarray = (facing & ~hit).astype(np.float64)
    return out


def shadow_errors(scene: SceneData, light: int, P: np.ndarray, N: np.ndarray, albedo: np.ndarray,
                  visibility: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """The shadow maps' ``visibility`` (n,) against ``truth`` (n,) at the same pixels."""
    from .shading import lambert_radiance

    alone = replace(scene, lights=[scene.lights[light]], ambient=(0.0, 0.0, 0.0))
    radiance = lambert_radiance(alone, P, N, albedo)  # the light's unshadowed direct term
    dv = np.abs(visibility - truth)
    return {"mismatch": float(np.mean((visibility > 0.5) != (truth > 0.5))), "visibility_mae": float(dv.mean()),
            "radiance_mae": float((dv[:, None] * radiance).mean()), "radiance_mean": float(radiance.mean()),
            "shadowed": float(np.mean(truth < 0.5))}


def pixels(out: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(mask, P, N, albedo, shadow) of the geometry pixels of a frame's AOVs (``P``, ``N``, ``albedo``, ``shadow``)."""
    P = out["P"].astype(np.float64)
    geo = np.linalg.norm(P, axis=-1) > 0
    return geo, P[geo], out["N"].astype(np.float64)[geo], out["albedo"].astype(np.float64)[geo], \
        out["shadow"][..., 0].astype(np.float64)[geo]


def shadow_reference(job: Any, out: Any) -> dict[str, Any]:
    """``rgraph tradeoff``'s ``oracle-shadow``: ray-traced visibility of ``shadow.aov_light`` (or the first
    shadow-casting light) at every geometry pixel of the precise reference render."""
    mask, P, N, albedo, _ = pixels({k: v[1] for k, v in out.aovs.items()})
    light = int(job.plan.params.get("shadow.aov_light", -1))
    light = light if light >= 0 else first_shadow_light(job.scene)
    truth = ray_traced_visibility(job.scene, light, P, N)
    return {"mask": mask, "truth": truth, "light": light, "P": P, "N": N, "albedo": albedo}


def shadow_study_errors(ref: dict[str, Any], out: Any, scene: SceneData) -> dict[str, float | None]:
    """A configuration's shadow AOV against the reference's ray-traced visibility (``mae`` is the mean
    visibility error, what the Pareto front ranks)."""
    vis = out.aovs["shadow"][1][..., 0].astype(np.float64)[ref["mask"]]
    e = shadow_errors(scene, ref["light"], ref["P"], ref["N"], ref["albedo"], vis, ref["truth"])
    dv = np.abs(vis - ref["truth"])
    return {"mae": e["visibility_mae"], "rms": float(np.sqrt(np.mean(dv ** 2))), "max": float(dv.max(initial=0.0)),
            "mismatch": e["mismatch"], "radiance_mae": e["radiance_mae"], "flip": None}
