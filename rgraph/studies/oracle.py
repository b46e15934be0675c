"""Oracles: ray-traced references for screen-space effects, and their error against a render.

``ao_oracle`` ray-traces the SSAO kernel itself from the G-buffer positions, so the measured error is
the screen-space approximation alone (not kernel noise): ``ao_raw`` is compared pixel by pixel with the
same rotations, ``ao`` with the reference blurred by the same box filter.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..compiler.generators import generate
from ..core.errors import Loc, UsageError
from ..gl.executor import FrameOutputs
from ..renderer import Frame, RenderJob
from .raytrace import RayScene, box_blur, noise_at_pixels, ssao_reference

__all__ = ["ErrorStats", "ao_oracle", "reflection_oracle", "AO_AOVS", "REFLECTION_AOVS", "error_stats", "builtins_with_aovs",
           "require_aovs"]

AO_AOVS = ["P", "N", "material", "ao_raw", "ao"]
REFLECTION_AOVS = ["P", "N", "material", "albedo", "metallic", "roughness", "reflectivity", "reflection"]


@dataclass
class ErrorStats:
    mae: float
    rms: float
    max: float
    pixels: int

    def line(self, label: str) -> str:
        return f"{label}: MAE {self.mae:.4f}, RMS {self.rms:.4f}, max {self.max:.4f} over {self.pixels} pixels"

    def as_dict(self) -> dict[str, float | None]:
        return {"mae": self.mae, "rms": self.rms, "max": self.max, "pixels": self.pixels}


def error_stats(a: np.ndarray, b: np.ndarray, channels: int = 1) -> ErrorStats:
    """Errors over every value; ``pixels`` counts pixels (``channels`` values each), not values."""
    d = np.abs(a.astype(np.float64) - b.astype(np.float64))
    return ErrorStats(float(d.mean()), float(np.sqrt((d * d).mean())), float(d.max()), int(d.size) // max(channels, 1))


def _culled_producers(job: RenderJob, resources: Sequence[str]) -> str:
    """Why the plan has none of ``resources``: the culled passes that would have used them, with their
    reasons, for a message ("; the plan culled ssr (when `scene.reflective > 0` is false (...))")."""
    used_by = {w for r in resources for w in re.findall(r"[\w.]+", job.plan.unallocated.get(r, ""))}
    culled = [f"{c.name} ({c.reason})" for c in job.plan.culled if c.name in used_by]
    return f"; the plan culled {'; '.join(culled[:2])}{' …' if len(culled) > 2 else ''}" if culled else ""


def _aov_textures(job: RenderJob, aov: str) -> list[str]:
    return [a.texture for a in job.plan.aovs if a.name == aov] or [aov]


def _need(job: RenderJob, names: list[str]) -> None:
    missing = [n for n in names if n not in job.plan.resources and n not in job.plan.params]
    if missing:
        culled = _culled_producers(job, missing)
        raise UsageError.at(Loc(job.plan.path), f"the AO oracle needs {', '.join(missing)}"
                            f"{culled or ' (an SSAO pipeline)'}", "no-ssao" if culled else "not-ssao")


def ao_oracle(job: RenderJob, out: FrameOutputs | Frame) -> dict[str, Any]:
    """Ray-traced AO of the pipeline's own kernel and noise, and the render's error against it."""
    _need(job, ["ssao_kernel", "ssao_noise", "ssao.radius", "ssao.blur_size"])
    plan = job.plan
    P = out.aovs["P"][1].astype(np.float64)
    N = out.aovs["N"][1].astype(np.float64)
    geo = out.aovs["material"][1][..., 0] > 0
    h, w = geo.shape
    kernel = generate("ssao_kernel", plan.resources["ssao_kernel"].generator_args)
    noise = generate("noise", plan.resources["ssao_noise"].generator_args)
    ys, xs = np.nonzero(geo)
    rot = noise_at_pixels(noise, xs, h - 1 - ys)
    rays = RayScene(job.scene)
    ref = np.ones((h, w))
    ref[geo] = ssao_reference(rays, P[geo], N[geo], rot, kernel, float(plan.params["ssao.radius"]))
    blurred = box_blur(ref[::-1], int(plan.params["ssao.blur_size"]))[::-1]  # blur in GL pixel order
    ao_raw = out.aovs["ao_raw"][1][..., 0]
    ao = out.aovs["ao"][1][..., 0]
    res: dict[str, Any] = {"reference": ref, "reference_blurred": blurred}
    full = float(plan.params.get("ssao.scale", 1.0)) == 1.0
    if full:
        res["ao_raw"] = error_stats(ao_raw[geo], ref[geo])
    res["ao"] = error_stats(ao[geo], blurred[geo])
    res["mean_ao"] = float(ao[geo].mean())
    res["mean_reference"] = float(ref[geo].mean())
    return res


def reflection_oracle(job: RenderJob, out: FrameOutputs | Frame) -> dict[str, Any]:
    """Ray-traced mirror reflections of every reflective pixel, shaded in float64, against SSR's.

    The reference is what SSR approximates: one bounce along R = reflect(V, N) from the G-buffer
    position, the hit shaded with the scene's lights (its material's factors; textures are not
    sampled), times the same Fresnel and reflectivity SSR uses, with no screen-edge or distance fades
    (so the error includes what the fades and the screen's missing geometry cost).
    """
    from .shading import lambert_radiance, pbr_radiance

    a = {k: v[1].astype(np.float64) for k, v in out.aovs.items()}
    refl = a["reflectivity"][..., 0]
    mask = (refl > 0) & (a["material"][..., 0] > 0)
    if not mask.any():  # else numpy's empty-slice warnings, then an internal error
        raise UsageError.at(Loc(job.scene.path), "no pixel in view is reflective (a material with reflectivity > 0): "
                            f"the reflection oracle has nothing to compare"
                            f"{_culled_producers(job, _aov_textures(job, 'reflection'))}", "nothing-to-compare")
    h, w = mask.shape
    P, N = a["P"][mask], a["N"][mask]
    N = N / np.linalg.norm(N, axis=1, keepdims=True)
    V = P / np.linalg.norm(P, axis=1, keepdims=True)
    R = V - 2 * (V * N).sum(1, keepdims=True) * N
    rays = RayScene(job.scene)
    eps = 1e-4 * np.maximum(1.0, np.linalg.norm(P, axis=1))
    t, hit, obj, ng = rays.intersect(P + N * eps[:, None], R, np.full(len(P), 1e30))
    radiance = np.tile(np.asarray(job.scene.background, np.float64), (len(P), 1))
    H = P + R * np.where(hit, t, 0.0)[:, None]
    sc = job.scene
    for oi in np.unique(obj[hit]):
        sel = hit & (obj == oi)
        m = sc.materials[sc.objects[int(oi)].material]
        alb = np.tile(np.asarray(m.albedo, np.float64), (int(sel.sum()), 1))
        if m.model == "lambert":
            rad = lambert_radiance(sc, H[sel], ng[sel], alb)
        else:
            n = int(sel.sum())
            rad = pbr_radiance(sc, H[sel], ng[sel], alb, np.full(n, m.roughness), np.full(n, m.metallic), eye=P[sel])
        radiance[sel] = rad + np.asarray(m.emissive)[None, :]
    F0 = 0.04 * (1 - a["metallic"][mask]) + a["albedo"][mask] * a["metallic"][mask]
    NoV = np.clip((N * -V).sum(1), 1e-4, 1.0)
    F = F0 + (1 - F0) * np.power(2.0, (-5.55473 * NoV - 6.98316) * NoV)[:, None]
    ref = np.zeros((h, w, 3))
    ref[mask] = radiance * F * refl[mask][:, None]
    ssr = a["reflection"]
    hits = np.zeros((h, w), dtype=bool)
    hits[mask] = hit
    return {"reference": ref, "mask": mask, "reflection": error_stats(ssr[mask], ref[mask], 3),
            "reflection_on_hits": error_stats(ssr[hits], ref[hits], 3) if hits.any() else error_stats(np.zeros(3), np.zeros(3), 3),
            "hit_fraction": float(hit.mean()),
            "mean_reference": float(ref[mask].mean()),
            "mean_ssr": float(ssr[mask].mean())}


def require_aovs(pipeline: str, has: Collection[str], needed: Sequence[str], why: str) -> None:
    """Say before any render that ``pipeline`` lacks AOVs a reference needs (the oracle command and the
    tradeoff studies both ask): else the failure is a KeyError after the frames, or an --aov error about an
    --aov nobody gave. ``why`` names who needs them ("oracle ao", "the references ssao")."""
    lacking = [a for a in needed if a not in has]
    if lacking:
        fits = ", ".join(builtins_with_aovs(needed)) or "none"
        raise UsageError.at(Loc(pipeline), f"{why} needs the AOVs {', '.join(needed)}; pipeline {pipeline} lacks "
                            f"{', '.join(lacking)} (built-in ones that have them: {fits})", "unknown-aov")


def builtins_with_aovs(aovs: Sequence[str]) -> list[str]:
    """The built-in pipelines that output every one of ``aovs`` (for a message: only on an error path)."""
    from ..lang.builtins import BUILTIN_PIPELINES, builtin_names
    from ..lang.loader import load_pipeline

    return [n for n in builtin_names(BUILTIN_PIPELINES) if all(a in load_pipeline(n).model.outputs.aovs for a in aovs)]
