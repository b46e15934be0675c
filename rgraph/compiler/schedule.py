"""Phase 3, schedule: a stable topological order over resource versions, or the cycle that prevents one.

Writers of one resource run in declaration order, each making a new version; a resource with one
writer is read after it wherever its readers are declared. When a resource has several writers, a
reader sees the newest version it can without a cycle: the last writer that does not itself depend
on the reader (so a pass may read the lit image that a later pass adds to), and the next writer
waits for the reader (write after read). Such reads are resolved in declaration order, after every
reader of several versions has been put behind the first of them (which it follows whatever it
reads): a choice made early then already sees what later readers are sure to depend on. The
copies of a ``repeat:`` pass run in order, each after the one before, so each reads what its
predecessor wrote. Declaration order breaks the remaining ties.
"""

from __future__ import annotations

import heapq
from collections.abc import Mapping

from .context import Diagnostics
from .plan import PassVersions, PlannedPass, PlannedResource, Subresource, Version

__all__ = ["schedule", "resource_versions"]


class _Graph:
    """Dependency edges between passes, each with the sentence that explains it (for cycle messages)."""

    def __init__(self, passes: list[PlannedPass]) -> None:
        self.edges: dict[str, set[str]] = {p.name: set() for p in passes}
        self.reason: dict[tuple[str, str], str] = {}

    def add(self, a: PlannedPass, b: PlannedPass, why: str) -> None:
        if a.name != b.name and b.name not in self.edges[a.name]:
            self.edges[a.name].add(b.name)
            self.reason[(a.name, b.name)] = why

    def reachable(self, start: str) -> set[str]:
        seen: set[str] = set()
        todo = [start]
        while todo:
            for m in self.edges[todo.pop()]:
                if m not in seen:
                    seen.add(m)
                    todo.append(m)
        return seen


def schedule(passes: list[PlannedPass], resources: Mapping[str, PlannedResource],
             diags: Diagnostics) -> list[PlannedPass] | None:
    """The passes in execution order; None (and a diagnostic) for a cycle or an unreadable input. Each
    (mip, layer) of a texture is ordered on its own: a pass reading mip m-1 and writing mip m follows the
    writer of m-1 only."""
    graph = _dependencies(passes, resources, diags)
    if graph is None:
        return None
    by_name = {p.name: p for p in passes}
    indeg = {p.name: 0 for p in passes}
    for bs in graph.edges.values():
        for b in bs:
            indeg[b] += 1
    heap = [(p.decl_index, p.name) for p in passes if indeg[p.name] == 0]
    heapq.heapify(heap)
    out: list[PlannedPass] = []
    while heap:
        _, n = heapq.heappop(heap)
        out.append(by_name[n])
        for b in graph.edges[n]:
            indeg[b] -= 1
            if indeg[b] == 0:
                heapq.heappush(heap, (by_name[b].decl_index, b))
    if len(out) == len(passes):
        return out
    cycle = _find_cycle({n for n, d in indeg.items() if d > 0}, graph.edges, by_name)
    why = "; ".join(graph.reason[(a, b)] for a, b in zip(cycle, cycle[1:]))
    diags.error(by_name[cycle[0]].loc, f"cycle: {' -> '.join(cycle)} ({why})", "cycle")
    return None


def _dependencies(passes: list[PlannedPass], resources: Mapping[str, PlannedResource], diags: Diagnostics) -> _Graph | None:
    writers: dict[Subresource, list[PlannedPass]] = {}
    for p in passes:
        for r in sorted(p.sub_writes(resources)):
            writers.setdefault(r, []).append(p)
    graph = _Graph(passes)
    for a, b in zip(passes, passes[1:]):  # the copies of a repeat (or repeat group) run one after the other
        if a.repeat_group and a.repeat_group == b.repeat_group:
            graph.add(a, b, f"{b.name} repeats after {a.name}")
    for r, ws in writers.items():
        for a, b in zip(ws, ws[1:]):
            graph.add(a, b, f"{b.name} writes {str(r)!r} after {a.name}")
    ambiguous: list[tuple[PlannedPass, Subresource]] = []
    for p in passes:
        for r in sorted(p.sub_reads(resources) - p.sub_writes(resources)):
            ws = [w for w in writers.get(r, []) if w.name != p.name]
            if len(ws) == 1:
                graph.add(ws[0], p, f"{p.name} reads {str(r)!r} written by {ws[0].name}")
            elif ws:
                ambiguous.append((p, r))
                # whichever version it reads, it reads after the first writer: known before any choice,
                # so an earlier choice never picks a version that depends on this reader through it
                graph.add(ws[0], p, f"{p.name} reads {str(r)!r}, first written by {ws[0].name}")
    for p, r in ambiguous:
        ws = writers[r]
        after = graph.reachable(p.name)
        k = 0
        while k < len(ws) and ws[k].name not in after:
            k += 1
        if k == 0:
            diags.error(p.loc, f"pass {p.name!r} reads {str(r)!r} but every writer of it depends on {p.name!r}",
                        "read-before-write")
            continue
        graph.add(ws[k - 1], p, f"{p.name} reads {str(r)!r} written by {ws[k - 1].name}")
        if k < len(ws):
            graph.add(p, ws[k], f"{ws[k].name} overwrites {str(r)!r} after {p.name} reads it")
    return None if diags.errors else graph


def _find_cycle(left: set[str], edges: dict[str, set[str]], by_name: dict[str, PlannedPass]) -> list[str]:
    """A cycle among the passes Kahn's algorithm could not order, starting at its first-declared pass.

    Every pass left has a predecessor that is left too, so walking back from any of them must come round
    to a pass already seen: the walk from there is a cycle (passes merely downstream of one are left too,
    which is why the walk goes backwards).
    """
    def decl(n: str) -> int:
        return by_name[n].decl_index

    preds: dict[str, list[str]] = {n: sorted((m for m in left if n in edges[m]), key=decl) for n in left}
    walk: list[str] = []
    seen: dict[str, int] = {}
    n = min(left, key=decl)
    while n not in seen:
        seen[n] = len(walk)
        walk.append(n)
        n = preds[n][0]
    cycle = walk[seen[n]:][::-1]  # walked against the edges: reverse to follow them
    k = min(range(len(cycle)), key=lambda i: decl(cycle[i]))
    cycle = cycle[k:] + cycle[:k]
    return [*cycle, cycle[0]]


def resource_versions(order: list[PlannedPass], resources: Mapping[str, PlannedResource]) -> dict[str, PassVersions]:
    """Which version of each resource every pass of ``order`` reads and which it makes. The order was built
    so that each reader comes after the writer it must see and before the one that overwrites it, so the
    version a read sees is the newest one written before it in the order (the frame's starting contents
    when none is). A pass that reads and writes one resource reads the version before its own."""
    newest: dict[Subresource, Version] = {}
    out: dict[str, PassVersions] = {}
    for p in order:
        reads = tuple(newest.get(s, Version(s)) for s in sorted(p.sub_reads(resources)))
        writes = tuple(Version(s, p.name) for s in sorted(p.sub_writes(resources)))
        newest.update({v.of: v for v in writes})
        out[p.name] = PassVersions(reads, writes)
    return out
