"""Oracles: ray-traced references for screen-space effects, and their error against a render.

``ao_oracle`` ray-traces the SSAO kernel itself from the G-buffer positions, so the measured error is
the screen-space approximation alone (not kernel noise): ``ao_raw`` is compared pixel by pixel with the
same rotations, ``ao`` with the reference blurred by the same box filter.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ._errors import Loc, UsageError
from ._executor import FrameOutputs
from ._generators import generate
from ._raytrace import RayScene, box_blur, noise_at_pixels
from ._render import RenderJob

__all__ = ["ErrorStats", "ao_oracle", "AO_AOVS", "error_stats"]

AO_AOVS = ["P", "N", "material", "ao_raw", "ao"]


@dataclass
class ErrorStats:
    mae: float
    rms: float
    max: float
    pixels: int

    def line(self, label: str) -> str:
        return f"{label}: MAE {self.mae:.4f}, RMS {self.rms:.4f}, max {self.max:.4f} over {self.pixels} pixels"

    def as_dict(self) -> dict[str, float]:
        return {"mae": self.mae, "rms": self.rms, "max": self.max, "pixels": self.pixels}


def error_stats(a: np.ndarray, b: np.ndarray) -> ErrorStats:
    d = np.abs(a.astype(np.float64) - b.astype(np.float64))
    return ErrorStats(float(d.mean()), float(np.sqrt((d * d).mean())), float(d.max()), int(d.size))


def _need(job: RenderJob, names: list[str]) -> None:
    missing = [n for n in names if n not in job.plan.resources and n not in job.plan.params]
    if missing:
        raise UsageError.at(Loc(job.plan.path), f"the AO oracle needs {', '.join(missing)} (an SSAO pipeline)", "not-ssao")


def ao_oracle(job: RenderJob, out: FrameOutputs) -> dict[str, Any]:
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
    from ._raytrace import ssao_reference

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
