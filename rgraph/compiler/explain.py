"""Explaining a plan: text for people, JSON for tools, DOT for Graphviz."""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from .plan import READ_ACCESS, WRITE_ACCESS, Plan, Subresource

__all__ = ["plan_text", "plan_json", "plan_dot", "plan_dict", "human_bytes"]


def human_bytes(n: int) -> str:
    for unit, size in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= size:
            return f"{n / size:.2f} {unit}"
    return f"{n} B"


def plan_dict(plan: Plan) -> dict[str, Any]:
    naive, aliased = plan.attachment_memory
    return {
        "pipeline": plan.name,
        "path": plan.path,
        "size": list(plan.size),
        "params": plan.params,
        "features": None if plan.features is None else {
            k: (sorted(v) if isinstance(v, frozenset) else v) for k, v in plan.features.__dict__.items()
        },
        "passes": [
            {
                "index": p.index,
                "name": p.name,
                "kind": p.kind,
                "reads": sorted(p.reads()),
                "writes": sorted(p.writes()),
                # the writer of the version each read sees (null: what the resource held before the frame wrote it)
                "reads_from": {str(v.of): v.writer for v in plan.versions[p.name].reads} if p.name in plan.versions else {},
                "barriers": p.barriers,
                "shaders": {k: str(v) for k, v in p.shaders.items()},
                "notes": p.notes,
                "groups": list(p.groups) if p.groups else None,
            }
            for p in plan.passes
        ],
        "culled": [{"name": c.name, "reason": c.reason} for c in plan.culled],
        "resources": {
            n: {
                "kind": r.kind, "format": r.format, "size": list(r.size) if r.size else None, "usage": r.usage,
                "bytes": r.nbytes, "generator": r.generator, "first": r.first, "last": r.last, "slot": r.slot,
                "transient": r.transient, "output": r.output, "dimension": r.dimension, "layers": r.layers,
                "mips": r.mips, "history_of": r.history_of, "carried": r.carried,
            }
            for n, r in plan.resources.items()
        },
        "unallocated": plan.unallocated,
        "slots": [{"index": s.index, "format": s.format, "size": list(s.size), "bytes": s.nbytes, "resources": s.resources}
                  for s in plan.slots],
        "final_barriers": plan.final_barriers,
        "memory": {
            "naive_bytes": plan.memory_naive, "aliased_bytes": plan.memory_aliased,
            "attachments_naive_bytes": naive, "attachments_aliased_bytes": aliased,
            "attachments_declared_bytes": plan.declared_attachment_bytes,
            "attachments_peak_live_bytes": plan.attachment_peak[0],
            "attachments_floor_bytes": plan.attachment_floor[0],
        },
        "outputs": {"color": plan.color_output, "aovs": [a.name for a in plan.aovs]},
        "frames": {"temporal": plan.temporal, "jitter": [list(j) for j in plan.jitter]},
        "once": {"passes": [p.name for p in plan.passes if p.once], "key": plan.once_key, "uncached": plan.once_uncached},
        "device_choices": [{"param": c.param, "value": plan.params.get(c.param), "reason": c.reason,
                            "from_profile": c.from_profile} for c in plan.choices],
        "warnings": [d.text() for d in plan.warnings],
    }


def plan_json(plan: Plan) -> str:
    return json.dumps(plan_dict(plan), indent=2)


def _table(rows: list[list[str]], indent: str = "  ") -> list[str]:
    if not rows:
        return []
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return [indent + "  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows]


def plan_text(plan: Plan, scene: str | None = None, cached_on: Sequence[str] = ()) -> str:
    """What ``rgraph plan`` prints: passes in order, culled passes with reasons, resources, memory;
    ``cached_on``: the devices the cache holds this plan's once-pass results for."""
    return "\n".join([*_header(plan, scene), *_once(plan, cached_on), "", *_passes(plan), "", *_culled(plan), "",
                      *_resources(plan), "", *_memory(plan), *(d.text() for d in plan.warnings)])


def _once(plan: Plan, cached_on: Sequence[str]) -> list[str]:
    once = [p.name for p in plan.passes if p.once]
    if not once:
        return []
    head = f"once-passes ({', '.join(once)}): "
    if plan.once_key is None:
        return [head + f"run on the first frame of every process, not cached ({plan.once_uncached})"]
    key = plan.once_key[:12]
    if cached_on:
        return [head + f"from the cache on {'; '.join(cached_on)} (key {key}); on another device they run on the "
                "first frame and are stored"]
    return [head + f"not in the cache: they run on the first frame and are stored (key {key}; rgraph cache info)"]


def _header(plan: Plan, scene: str | None) -> list[str]:
    w, h = plan.size
    out = [f"plan: {plan.name} ({plan.path}) at {w}x{h}" + (f", scene {scene}" if scene else ", no scene")]
    if plan.features is not None:
        f = plan.features
        out.append("scene features: " + ", ".join(f"{k}={f.describe(k)}" for k in f.__dict__))
    if plan.params:
        out.append("params: " + ", ".join(f"{k}={v}" for k, v in plan.params.items()))
    out.extend(f"device choice: {c.param} = {plan.params.get(c.param)}: {c.reason}" for c in plan.choices)
    if plan.temporal:
        jitter = f"jitter: {len(plan.jitter)} Halton(2, 3) offsets" if plan.jitter else "no jitter"
        kept = [f"{r.name} (last frame's {r.history_of}, {', '.join(f'{v:g}' for v in r.clear)} before the first)"
                for r in plan.resources.values() if r.history_of is not None]
        out.append(f"frames differ: {jitter}" + (f"; histories: {'; '.join(kept)}" if kept else ""))
    return out


def _views(plan: Plan, p: Any, write: bool) -> str:
    """What a pass reads or writes, each view named (``chain[mip 2]``, ``env[layer 3]``; a texture of one
    level and one layer by its name alone)."""
    names = set()
    for r, mip, layer, acc in p.viewed_accesses():
        if (acc in WRITE_ACCESS) == write and (acc in READ_ACCESS or acc in WRITE_ACCESS):
            res = plan.resources.get(r)
            names.add(str(Subresource(r, mip if res is not None and res.mips > 1 else None, layer)))
    return ", ".join(sorted(names)) or "-"


def _passes(plan: Plan) -> list[str]:
    out = [f"passes, in order ({len(plan.passes)}):"]
    rows = [["#", "pass", "kind", "barriers before", "reads", "writes"]]
    for p in plan.passes:
        rows.append([str(p.index), p.name, p.kind, ", ".join(p.barriers) or "-", _views(plan, p, False), _views(plan, p, True)])
    out.extend(_table(rows))
    out.extend(f"  note: {p.name}: {n}" for p in plan.passes for n in p.notes)
    if plan.final_barriers:
        out.append(f"  before readback: {', '.join(plan.final_barriers)}")
    return out


def _culled(plan: Plan) -> list[str]:
    return [f"culled ({len(plan.culled)}):" if plan.culled else "culled: none",
            *(f"  {c.name}: {c.reason}" for c in plan.culled)]


def _resources(plan: Plan) -> list[str]:
    out = ["resources (lifetime in pass indices; 'end' = read back):"]
    rows = [["name", "description", "bytes", "lifetime", "slot"]]
    n = len(plan.passes)
    for name, r in plan.resources.items():
        if r.generator is not None:
            life = f"generated ({r.generator})"
        elif r.history_of is not None:
            life = f"last frame's {r.history_of}"
        elif r.first < 0:
            life = "output only"
        else:
            life = f"{r.first}..{'end' if r.last >= n else r.last}"
            if r.carried:
                life += ", carried"  # zeroed once, then what last frame's passes left
        rows.append([name, r.describe(), human_bytes(r.nbytes), life, "-" if r.slot is None else f"#{r.slot}"])
    out.extend(_table(rows))
    if plan.unallocated:
        out.append("not allocated:")
        out.extend(f"  {name}: {why}" for name, why in plan.unallocated.items())
    shared = [s for s in plan.slots if len(s.resources) > 1]
    if shared:
        out.append("aliasing (one texture serves several resources):")
        out.extend(f"  #{s.index} {s.format} {s.size[0]}x{s.size[1]}: {', '.join(s.resources)}" for s in shared)
    return out


def _memory(plan: Plan) -> list[str]:
    naive, aliased = plan.attachment_memory
    saved = (1 - aliased / naive) * 100 if naive else 0.0
    out = [f"attachment memory: naive {human_bytes(naive)}, aliased {human_bytes(aliased)} ({saved:.1f}% saved)"]
    if naive:
        def during(i: int) -> str:
            return plan.passes[i].name if i < len(plan.passes) else "readback"

        peak, at = plan.attachment_peak
        floor, floor_at = plan.attachment_floor
        out.append(f"  peak live: {human_bytes(peak)} (during {during(at)}, its inputs and outputs together): sharing "
                   f"between disjoint lifetimes cannot save more than {(1 - peak / naive) * 100:.1f}%")
        out.append(f"  floor: {human_bytes(floor)} (during {during(floor_at)}, after in-place reuse): no allocator, "
                   f"even one aliasing bytes across formats, saves more than {(1 - floor / naive) * 100:.1f}% "
                   f"on this graph")
    declared = plan.declared_attachment_bytes
    if declared > naive:
        out.append(f"  every declared attachment: {human_bytes(declared)}; culling and dropping unread targets "
                   f"left {human_bytes(naive)} ({(1 - naive / declared) * 100:.1f}% less)")
    out.append(f"all resources: naive {human_bytes(plan.memory_naive)}, aliased {human_bytes(plan.memory_aliased)}")
    return out


def _q(s: str) -> str:
    return '"' + s.replace('"', '\\"') + '"'


def plan_dot(plan: Plan) -> str:
    """A Graphviz digraph: boxes are passes, ellipses resources; culled passes are dashed."""
    lines = ["digraph rgraph {", "  rankdir=LR;", '  node [fontname="Helvetica", fontsize=10];']
    for p in plan.passes:
        label = f"{p.index}: {p.name}\\n({p.kind})"
        if p.barriers:
            label += "\\nbarrier: " + ", ".join(p.barriers)
        lines.append(f"  {_q('pass:' + p.name)} [shape=box, style=filled, fillcolor=\"#dde8ff\", label={_q(label)}];")
    for c in plan.culled:
        lines.append(f"  {_q('pass:' + c.name)} [shape=box, style=dashed, color=gray, fontcolor=gray, "
                     f"label={_q(c.name + chr(92) + 'nculled: ' + c.reason[:60])}];")
    for name, r in plan.resources.items():
        shape = "ellipse" if r.kind == "texture" else "cylinder"
        extra = ", peripheries=2" if r.output else ""
        lines.append(f"  {_q('res:' + name)} [shape={shape}{extra}, label={_q(name + chr(92) + 'n' + r.describe())}];")
    writers: dict[str, int] = {}
    for p in plan.passes:
        for w in p.writes():
            writers[w] = writers.get(w, 0) + 1
    for p in plan.passes:
        seen = {v.of.resource: v.writer for v in plan.versions[p.name].reads} if p.name in plan.versions else {}
        for read in sorted(p.reads()):
            # a resource written more than once: say which writer's version this read sees
            label = f" [label={_q('from ' + (seen.get(read) or 'start'))}]" if writers.get(read, 0) > 1 else ""
            lines.append(f"  {_q('res:' + read)} -> {_q('pass:' + p.name)}{label};")
        for written in sorted(p.writes()):
            lines.append(f"  {_q('pass:' + p.name)} -> {_q('res:' + written)} [color=\"#3060c0\"];")
    lines.append("}")
    return "\n".join(lines)
