"""The references ``rgraph tradeoff`` measures a configuration against, and the errors it reports: one
function builds every requested reference's truth from the precise reference render, one measures a
configuration against one reference (see :mod:`rgraph.studies.tradeoff` for what each kind is)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..core.extras import require

__all__ = ["references", "errors", "converged_ao", "AO_PIXELS"]

AO_PIXELS = 20000


def converged_ao(job: Any, out: Any, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Converged ray-traced AO at a random subset of geometry pixels: (pixel indices, AO)."""
    from ..compiler.generators import generate
    from .raytrace import RayScene, ssao_reference

    geo = out.aovs["material"][1][..., 0] > 0
    flat = np.flatnonzero(geo)
    pick = np.sort(rng.choice(flat, min(AO_PIXELS, len(flat)), replace=False))
    P = out.aovs["P"][1].reshape(-1, 3)[pick].astype(np.float64)
    N = out.aovs["N"][1].reshape(-1, 3)[pick].astype(np.float64)
    args = dict(job.plan.resources["ssao_kernel"].generator_args)
    args.update(count=512, seed=12345)
    kernel = generate("ssao_kernel", args)
    rays = RayScene(job.scene)
    radius = float(job.plan.params["ssao.radius"])
    ao = np.empty(len(pick))
    for i in range(0, len(pick), 2048):
        rot = rng.normal(size=(min(2048, len(pick) - i), 3))
        ao[i:i + 2048] = ssao_reference(rays, P[i:i + 2048], N[i:i + 2048], rot, kernel, radius)
    return pick, ao


def _brdf_truth(job: Any, out: Any) -> tuple[np.ndarray, np.ndarray]:
    """The float64 BRDF (exact Schlick power 5) on the precise G-buffer: (mask, rgb)."""
    from .shading import lambert_radiance, pbr_radiance

    a = {k: v[1].astype(np.float64) for k, v in out.aovs.items()}
    mat = a["material"][..., 0].astype(int)
    ref = np.zeros(a["P"].shape)
    ref[mat == 0] = job.scene.background  # what the composition writes there
    for mid in (1, 2):
        m = mat == mid
        if not m.any():
            continue
        if mid == 1:
            rad = lambert_radiance(job.scene, a["P"][m], a["N"][m], a["albedo"][m])
        else:
            rad = pbr_radiance(job.scene, a["P"][m], a["N"][m], a["albedo"][m], a["roughness"][m][:, 0],
                               a["metallic"][m][:, 0], fresnel="schlick_pow5")
            rad = rad + a["emissive"][m]
        ref[m] = rad
    return mat > 0, ref


def _flip(ref_rgb: np.ndarray, test_rgb: np.ndarray) -> float | None:
    from ..images.display import tonemap

    flip = require("flip_evaluator", "rgraph tradeoff (FLIP)")

    a = tonemap(ref_rgb).astype(np.float32) / 255.0
    b = tonemap(test_rgb).astype(np.float32) / 255.0
    return float(flip.evaluate(a, b, "LDR", applyMagma=False)[1])


def _box_down(img: np.ndarray, k: int) -> np.ndarray:
    """A render at ``k`` times the size a side, each k x k block averaged: a supersampled reference."""
    if k == 1:
        return img
    h, w = img.shape[0] // k, img.shape[1] // k
    out: np.ndarray = img[: h * k, : w * k].reshape(h, k, w, k, *img.shape[2:]).mean(axis=(1, 3))
    return out


def references(study: Any, ref_job: Any, ref_out: Any, rng: np.random.Generator) -> dict[str, Any]:
    """The truth each reference kind measures against, from one precise render of the base configuration."""
    from .ibl_oracle import ibl_study_reference
    from .oracle import reflection_oracle
    from .shadow_oracle import shadow_reference

    refs: dict[str, Any] = {}
    if "oracle-ao" in study.references:
        refs["oracle-ao"] = converged_ao(ref_job, ref_out, rng)
    if "oracle-reflection" in study.references:
        refs["oracle-reflection"] = reflection_oracle(ref_job, ref_out)
    if "brdf" in study.references:
        refs["brdf"] = _brdf_truth(ref_job, ref_out)
    if "oracle-shadow" in study.references:
        refs["oracle-shadow"] = {**shadow_reference(ref_job, ref_out), "scene": ref_job.scene}
    if "oracle-ibl" in study.references:
        refs["oracle-ibl"] = ibl_study_reference(ref_job, ref_out, rng)
    if "config" in study.references:
        img = (ref_out.aovs[study.metric_aov][1] if study.metric_aov else ref_out.color[..., :3]).astype(np.float64)
        refs["config"] = _box_down(img, study.supersample)
    return refs


def errors(study: Any, kind: str, ref: Any, out: Any) -> dict[str, float | None]:
    """MAE, RMS, max (and FLIP where the image is colour) of one configuration against one reference."""
    from .ibl_oracle import ibl_study_errors
    from .oracle import error_stats
    from .shadow_oracle import shadow_study_errors

    if kind == "oracle-shadow":
        return shadow_study_errors(ref, out, ref["scene"])
    if kind == "oracle-ibl":
        return ibl_study_errors(ref, out)
    if kind == "oracle-ao":
        pick, truth = ref
        e = error_stats(out.aovs["ao"][1][..., 0].reshape(-1)[pick], truth).as_dict()
        e["flip"] = None
    elif kind == "oracle-reflection":
        mask = ref["mask"]
        got = out.aovs["reflection"][1]
        e = error_stats(got[mask], ref["reference"][mask], 3).as_dict()
        e["flip"] = _flip(ref["reference"], got.astype(np.float64))
    elif kind == "brdf":
        mask, truth = ref
        got = out.color[..., :3].astype(np.float64)
        e = error_stats(got[mask], truth[mask], 3).as_dict()
        e["flip"] = _flip(truth, got)
    else:
        got = (out.aovs[study.metric_aov][1] if study.metric_aov else out.color[..., :3]).astype(np.float64)
        e = error_stats(got, ref, got.shape[-1] if got.ndim == 3 else 1).as_dict()
        e["flip"] = _flip(ref, got) if got.shape[-1] == 3 else None
    return e


