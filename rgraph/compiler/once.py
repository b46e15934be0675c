"""Phases 1 and 14, declare and once key (once-passes): ``once: true`` passes are precomputation whose
results every later frame reuses — IBL's irradiance, prefiltered environment and BRDF LUT. What they
write is kept (persistent, never aliased); what they read must be kept too (generated, persistent, or
written by another once-pass), or the precomputation would silently go stale after the first frame. Their
key (phase 14) names their results in the cache of ``rgraph/gl/once_cache.py``."""

from __future__ import annotations

import hashlib
from dataclasses import replace
from typing import Any

import numpy as np

from ..core.formats import FORMATS
from .context import Diagnostics
from .plan import PlannedPass, PlannedResource

__all__ = ["persist_once_outputs", "check_once_inputs", "once_cache_key"]


def persist_once_outputs(passes: list[PlannedPass], resources: dict[str, PlannedResource]) -> dict[str, PlannedResource]:
    written = {r for p in passes if p.once for r in p.writes()}
    return {n: (replace(r, persistent=True) if n in written and not r.persistent else r) for n, r in resources.items()}


def check_once_inputs(passes: list[PlannedPass], resources: dict[str, PlannedResource], diags: Diagnostics) -> None:
    once_written = {r for p in passes if p.once for r in p.writes()}
    for p in passes:
        if not p.once:
            continue
        for b in [*p.samplers, *p.images, *p.buffers]:
            r = resources.get(b.resource)
            if r is None or b.resource in p.writes() or b.access.endswith("write"):
                continue
            if r.generator is None and not r.persistent and b.resource not in once_written:
                diags.error(b.loc, f"pass {p.name!r} runs once but reads {b.resource!r}, which other passes write "
                                   "every frame: its result would go stale (read only generated, persistent or "
                                   "once-written resources)", "once-reads-frame")


def once_cache_key(passes: list[PlannedPass], resources: dict[str, PlannedResource],
                   environment: Any = None) -> tuple[str | None, str | None]:
    """(key, why not cacheable) of the plan's once-passes: a SHA-256 of everything their results depend on
    — each pass's kind, preprocessed sources, defines, uniforms, dispatch and bindings, every resource
    they touch (shape, format, generator and its arguments, generated or file contents) and, where they
    read the scene's environment, its image. Equal keys (with the device's name) mean equal results, so
    they may come from the cache (the GL layer's once-cache adds the device). (None, None) without
    once-passes; (None, why) where their results cannot be kept (a texture kind the cache does not store)."""
    once = [p for p in passes if p.once]
    if not once:
        return None, None
    written = sorted({r for p in once for r in p.writes()})
    odd = [r for r in written if resources[r].kind == "texture" and (FORMATS[resources[r].texture_format].kind
                                                                     not in ("float", "unorm"))]
    if odd:
        return None, f"{odd[0]!r} is {resources[odd[0]].format}: the cache keeps colour textures of float and " \
                     "normalised formats, and buffers"
    h = hashlib.sha256(b"rgraph once-passes 1\n")
    for p in once:
        h.update(repr((p.name, p.kind, sorted(p.defines.items()), sorted(p.uniforms.items()), p.groups, p.local_size,
                       [(b.name, b.resource, b.access, b.mip, b.layer, b.filter, b.wrap) for b in p.samplers + p.images + p.buffers],
                       [(a.resource, a.load, a.mip, a.layer) for a in p.attachments])).encode())
        for stage in sorted(p.sources):
            h.update(p.sources[stage].text.encode())
    touched = sorted({r for p in once for r, _ in p.accesses()})
    for name in touched:
        r = resources[name]
        args = {k: v for k, v in r.generator_args.items() if k not in ("path", "values")}
        h.update(repr((name, r.kind, r.format, r.size, r.dimension, r.layers, r.mips, r.usage, r.nbytes, r.generator,
                       sorted(args.items()))).encode())
        if r.data is not None:  # generated, a pipeline's numbers, an image file's decoded texels (read once, phase 10)
            h.update(hashlib.sha256(np.ascontiguousarray(r.data).tobytes()).digest())
        if r.generator == "environment":
            h.update(b"no environment" if environment is None else hashlib.sha256(environment).digest())
    return h.hexdigest(), None
