"""Passes that run once (``once: true``): precomputation whose results every later frame reuses — IBL's
irradiance, prefiltered environment and BRDF LUT. What they write is kept (persistent, never aliased);
what they read must be kept too (generated, persistent, or written by another once-pass), or the
precomputation would silently go stale after the first frame."""

from __future__ import annotations

from dataclasses import replace

from .context import Diagnostics
from .plan import PlannedPass, PlannedResource

__all__ = ["persist_once_outputs", "check_once_inputs"]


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
