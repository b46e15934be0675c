"""Phases 7 and 9, stores and barriers: the memory barriers the order needs, and results the order would lose.

OpenGL keeps rendering, sampling and framebuffer reads coherent by itself; only incoherent writes
(image stores and storage-buffer writes) need ``glMemoryBarrier`` before a later access, with the
bit for that kind of access (:data:`~rgraph.compiler.plan.BARRIER_FOR`). A bit issued once covers
every resource written before it. An attachment stored with ``dont_care`` that a later pass or an
output reads is an error: its contents would be lost.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from .context import Diagnostics
from .plan import BARRIER_FOR, INCOHERENT, PlannedPass, PlannedResource, Subresource

__all__ = ["assign_barriers", "check_stores", "incoherent_writer"]


def assign_barriers(order: list[PlannedPass], outputs: set[str],
                    resources: Mapping[str, PlannedResource]) -> tuple[list[PlannedPass], list[str]]:
    """Each pass with the barrier bits it needs, and the bits needed before the outputs are read back. Per
    sub-resource: a pass storing mip m+1 after the one that stored mip m waits for no image barrier.

    A carried buffer (its contents go on to the next frame) is still dirty when the next frame starts:
    the frame is walked twice, the second walk starting from what the first left of those, so its first
    user waits for last frame's writes (on frame 0 that barrier finds nothing to wait for)."""
    _, left = _walk(order, resources, {})
    carried = {s: bits for s, bits in left.items() if resources[s.resource].carried}
    out, dirty = _walk(order, resources, carried)
    final = {BARRIER_FOR["readback"] for s, bits in dirty.items() if s.resource in outputs and "texture_update" not in bits}
    return out, sorted(final)


def _walk(order: list[PlannedPass], resources: Mapping[str, PlannedResource],
          dirty: dict[Subresource, set[str]]) -> tuple[list[PlannedPass], dict[Subresource, set[str]]]:
    """The passes with their barriers, and what is dirty after them (sub-resource -> bits issued since its
    last incoherent write), starting from ``dirty``."""
    dirty = {s: set(bits) for s, bits in dirty.items()}
    out = []
    for p in order:
        uses = list(p.sub_accesses(resources))
        need: set[str] = set()
        for s, acc in uses:
            if s in dirty and BARRIER_FOR[acc] not in dirty[s]:
                need.add(BARRIER_FOR[acc])
        for s in dirty:
            dirty[s] |= need
        out.append(replace(p, barriers=sorted(need)))
        for s, acc in uses:
            if acc in INCOHERENT:
                dirty[s] = set()
    return out, dirty


def check_stores(final: list[PlannedPass], outputs: set[str], diags: Diagnostics) -> None:
    """``store: dont_care`` followed by a read is a lost result."""
    for i, p in enumerate(final):
        for a in p.attachments:
            if a.store != "dont_care":
                continue
            later = [q for q in final[i + 1:] if a.resource in q.reads()]
            if later or a.resource in outputs:
                who = later[0].name if later else "the output"
                diags.error(a.loc, f"{a.resource!r} is stored with dont_care but {who} reads it", "store-discarded")


def incoherent_writer(final: list[PlannedPass], p: PlannedPass, bit: str) -> str:
    """Which earlier pass's incoherent write makes ``p`` need barrier ``bit`` (for messages)."""
    for q in reversed(final[: p.index]):
        for r, acc in q.accesses():
            if acc in INCOHERENT and any(r == r2 and BARRIER_FOR[a2] == bit for r2, a2 in p.accesses()):
                return f"{q.name} writes {r!r} incoherently"
    return "an incoherent write"
