"""Generated resources: data a pipeline declares instead of code (the SSAO kernel, noise textures).

Each generator is a pure function of its declared arguments, so the compiler can compute it once
per plan and the executor upload it once.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..scene.image_files import read_image_file
from .plan import PlannedResource

__all__ = ["ssao_kernel", "noise_texture", "generate", "GENERATED", "with_generated_data"]


def ssao_kernel(count: int, seed: int, min_scale: float = 0.1, falloff: str = "quadratic") -> np.ndarray:
    """``count`` hemisphere samples (z >= 0) as vec4, lengths growing quadratically from ``min_scale`` to 1."""
    if not 1 <= count <= 1024:
        raise ValueError(f"kernel count must be in 1..1024, got {count}")
    rng = np.random.default_rng(seed)
    out = np.zeros((count, 4), dtype=np.float32)
    i = 0
    while i < count:
        v = rng.uniform(-1.0, 1.0, 3)
        v[2] = abs(v[2])
        n = float(np.linalg.norm(v))
        if n < 1e-3 or n > 1.0 or v[2] < 0.02 * n:
            continue  # reject: outside the unit ball, degenerate, or grazing the tangent plane
        v /= n
        t = i / count
        w = t * t if falloff == "quadratic" else t if falloff == "linear" else 1.0
        scale = min_scale + (1.0 - min_scale) * w
        out[i, :3] = v * scale  # length fixed by the index: more samples close to the origin
        i += 1
    return out


def noise_texture(size: int, seed: int, mode: str = "rotation") -> np.ndarray:
    """A ``size`` x ``size`` RGBA float32 texture of random vectors (row 0 first)."""
    if not 1 <= size <= 1024:
        raise ValueError(f"noise size must be in 1..1024, got {size}")
    rng = np.random.default_rng(seed)
    out = np.zeros((size, size, 4), dtype=np.float32)
    if mode == "rotation":
        a = rng.uniform(0.0, 2.0 * math.pi, (size, size))
        out[..., 0], out[..., 1] = np.cos(a), np.sin(a)
    elif mode == "tangent":
        out[..., :2] = rng.uniform(-1.0, 1.0, (size, size, 2))
    elif mode == "uniform":
        out[:] = rng.uniform(0.0, 1.0, (size, size, 4))
    else:
        out[:] = rng.uniform(-1.0, 1.0, (size, size, 4))
    return out


def generate(kind: str, args: dict[str, Any]) -> np.ndarray:
    """Dispatch a scene-independent generator by name (used by the executor and ``plan``)."""
    if kind == "ssao_kernel":
        return ssao_kernel(int(args["count"]), int(args["seed"]), float(args.get("min_scale", 0.1)),
                           str(args.get("falloff", "quadratic")))
    if kind == "noise":
        return noise_texture(int(args["size"]), int(args["seed"]), str(args.get("mode", "rotation")))
    raise KeyError(kind)


# the generators whose data the compiler computes for the executor (the others are the scene's: the Frame
# block, the environment map); a pipeline's own constants (``data``) are carried as they are
GENERATED = frozenset({"ssao_kernel", "noise"})


def with_generated_data(resources: dict[str, PlannedResource]) -> dict[str, PlannedResource]:
    """Each allocated generated resource with its contents, computed once per plan: the executor uploads
    them as they are and needs no generator of its own."""
    out = dict(resources)
    for name, r in resources.items():
        if r.generator == "file":  # an image file: read once per plan, for the allocated textures alone
            out[name] = replace(r, data=read_image_file(Path(r.generator_args["path"]), r.loc, r.generator_args["srgb"]))
        elif r.generator in GENERATED or r.generator == "data":
            data = r.generator_args["values"] if r.generator == "data" else generate(r.generator, r.generator_args)
            out[name] = replace(r, data=data)
    return out
