"""Phase 10, memory: what is allocated, how long it lives, and which textures share one allocation.

- :func:`allocate` keeps the resources a live pass or an output uses, and says of every other one
  why it is not allocated (culled users, a dropped attachment, unused).
- :func:`lifetimes` gives each kept resource its first and last pass (generated and persistent ones
  live for the whole frame, outputs to the read-back after the last pass).
- :func:`assign_slots` lets transient textures of one format and size share a slot when their
  lifetimes are disjoint, or touch at a pass that reads the dying one only at each invocation's own
  pixel (``local:`` samplers) before writing the new one there (:func:`in_place`).
- :func:`most_live` is the peak (and, with in-place reuse, the floor no allocator can beat).
"""

from __future__ import annotations

from dataclasses import replace

from ..core.limits import MAX_TEXTURE_LAYERS
from .context import Diagnostics
from .plan import PlannedPass, PlannedResource, Slot

__all__ = ["allocate", "check_array_layers", "lifetimes", "assign_slots", "in_place", "most_live", "max_matching"]


def allocate(final: list[PlannedPass], declared: list[PlannedPass], resources: dict[str, PlannedResource],
             outputs: set[str], dropped: dict[str, list[str]]) -> tuple[dict[str, PlannedResource], dict[str, str]]:
    """(kept resources with outputs marked, reason per resource not allocated)."""
    used = {r for p in final for r, _ in p.accesses()} | outputs
    kept = {n: replace(r, output=n in outputs) for n, r in resources.items() if n in used}
    unallocated = {}
    for n in resources:
        if n in used:
            continue
        if n in dropped:
            unallocated[n] = f"dropped from {', '.join(dropped[n])}: nothing reads it"
            continue
        users = [p.name for p in declared if n in {r for r, _ in p.accesses()}]
        live = {p.name for p in final}
        culled, unbinding = [u for u in users if u not in live], [u for u in users if u in live]
        if not users:
            unallocated[n] = "not used by any pass"
        elif unbinding:  # read only through bindings that were left unbound (optional, or when: false)
            unallocated[n] = (f"left unbound in {', '.join(unbinding)}"
                              + (f"; its other users are culled ({', '.join(culled)})" if culled else ""))
        else:
            unallocated[n] = f"used only by culled passes ({', '.join(users)})"
    return kept, unallocated


def check_array_layers(kept: dict[str, PlannedResource], diags: Diagnostics) -> None:
    """A material texture array a live pass reads, for a scene of more distinct images than an array holds
    (the driver refused it at allocation, after seconds): said here, with what to do. Declared but unread
    (a raster G-buffer), it is no error."""
    for r in kept.values():
        wanted = int((r.generator_args or {}).get("images", 0)) if r.generator == "material_textures" else 0
        if wanted > MAX_TEXTURE_LAYERS:
            diags.error(r.loc, f"the scene has {wanted} distinct material images, more than the {MAX_TEXTURE_LAYERS} "
                        f"layers a texture array holds ({r.name}); render its G-buffer with raster passes (e.g. --set "
                        "gbuffer.path=raster)", "scene-limit")


def lifetimes(order: list[PlannedPass], resources: dict[str, PlannedResource]) -> dict[str, PlannedResource]:
    first: dict[str, int] = {}
    last: dict[str, int] = {}
    for i, p in enumerate(order):
        for r, _ in p.accesses():
            first.setdefault(r, i)
            last[r] = i
    n = len(order)
    out = {}
    for name, pr in resources.items():
        f, l = first.get(name, -1), last.get(name, -1)
        if pr.generator is not None or pr.persistent or pr.carried:
            f, l = 0, max(l, n - 1)
        if pr.output:
            l = n  # read back after the last pass
        out[name] = replace(pr, first=f, last=l)
    return out


def assign_slots(order: list[PlannedPass], resources: dict[str, PlannedResource]) -> tuple[dict[str, PlannedResource], list[Slot]]:
    """Resources with their slot (None: allocated alone), and the slots (greedy, by first use)."""
    members: list[list[str]] = []
    shape: list[tuple[str, tuple[int, int], int]] = []  # format, size, bytes of each slot
    slot_last: list[int] = []
    slot_of: dict[str, int] = {}
    for pr in sorted((r for r in resources.values() if r.transient and r.first >= 0), key=lambda r: (r.first, r.name)):
        fits = [s for s in range(len(members)) if shape[s][:2] == (pr.format, pr.size)]
        free = [s for s in fits if slot_last[s] < pr.first]
        # else a texture whose last reader is the pass that first writes this one, when that is safe
        free = free or [s for s in fits if slot_last[s] == pr.first and in_place(order[pr.first], members[s][-1], pr.name)]
        if free:
            s = free[0]
            members[s].append(pr.name)
            slot_last[s] = pr.last
        else:
            s = len(members)
            members.append([pr.name])
            shape.append((pr.texture_format, pr.texture_size, pr.nbytes))
            slot_last.append(pr.last)
        slot_of[pr.name] = s
    slots = [Slot(i, f, size, nb, m) for i, (m, (f, size, nb)) in enumerate(zip(members, shape))]
    return {n: replace(r, slot=slot_of.get(n)) for n, r in resources.items()}, slots


def in_place(p: PlannedPass, dying: str, born: str) -> bool:
    """May ``born``, first written by ``p``, take the memory of ``dying``, last used by ``p``?

    Only when ``p`` reads ``dying`` through ``local:`` samplers alone (each invocation at its own pixel,
    before it writes its own pixel of ``born``) and writes ``born`` without loading, clearing or reading
    it: then no texel is read after it was overwritten — the one case OpenGL defines for a texture both
    sampled and rendered to in a pass (a fetch by the fragment that writes the same texel).
    """
    dying_uses = [b for b in p.samplers + p.images if b.resource == dying]
    if not dying_uses or not all(b.access == "sample" and b.local for b in dying_uses):
        return False
    if any(a.resource == dying for a in p.color) or (p.depth is not None and p.depth.resource in (dying, born)):
        return False
    if any(b.resource == born for b in p.samplers) or any(b.resource == born and b.access != "image_write" for b in p.images):
        return False
    return all(a.load == "dont_care" for a in p.color if a.resource == born)


def most_live(passes: list[PlannedPass], resources: dict[str, PlannedResource], *, in_place_reuse: bool) -> tuple[int, int]:
    """(bytes, pass index) of the most attachment memory live at once; with ``in_place_reuse``, less each
    output that takes the memory of a same-size, same-bytes input its pass reads last and locally (a
    largest matching): the floor. In place needs a host of the same size and bytes per texel whatever
    its format (each invocation overwrites only bytes it has read); disjoint lifetimes need nothing."""
    tex = [r for r in resources.values() if r.is_attachment and r.first >= 0]
    best = (0, 0)
    for i in range(len(passes) + 1):
        live = sum(r.nbytes for r in tex if r.first <= i <= r.last)
        if in_place_reuse and i < len(passes):
            p = passes[i]
            hosts = {b.name: [d.name for d in tex if d.last == i and d.size == b.size and d.nbytes == b.nbytes
                              and in_place(p, d.name, b.name)] for b in tex if b.first == i}
            live -= sum(resources[b].nbytes for b in max_matching(hosts))
        if live > best[0]:
            best = (live, i)
    return best


def max_matching(candidates: dict[str, list[str]]) -> dict[str, str]:
    """A largest pairing of keys with distinct candidates (augmenting paths): the most outputs of one
    pass that can each take a different dying input's memory."""
    owner: dict[str, str] = {}

    def place(key: str, seen: set[str]) -> bool:
        for c in candidates[key]:
            if c not in seen:
                seen.add(c)
                if c not in owner or place(owner[c], seen):
                    owner[c] = key
                    return True
        return False

    for key in candidates:
        place(key, set())
    return {key: c for c, key in owner.items()}
