"""Phase 5, repair: what culling took away from the passes that remain.

An input whose every producer was culled is unbound when it is ``optional`` (its ``HAS_`` define
vanishes) and an error otherwise, naming why each producer went. An attachment that loads what a
culled pass would have written does what that pass did first instead (clear, or leave undefined).
Outputs must have a live producer (an AOV may declare a constant ``default`` instead), and what
is read back must be defined at every pixel, so a raster pass's ``dont_care`` load of it becomes a clear.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from .context import Diagnostics, Evaluator
from .plan import READ_ACCESS, AOVOutput, Attachment, CulledPass, PlannedPass, PlannedResource

__all__ = ["repair_inputs", "check_output_producers", "clear_readback"]


def repair_inputs(final: list[PlannedPass], declared: list[PlannedPass], live: list[PlannedPass],
                  resources: dict[str, PlannedResource], culled: list[CulledPass], diags: Diagnostics,
                  never_written: set[str] | None = None) -> list[PlannedPass]:
    """Each kept pass with inputs of culled producers unbound (optional) or reported, and loads of culled
    writers' attachments promoted to what those writers did. ``never_written``: what passes repeated 0 times
    would write (their optional readers are unbound too)."""
    writers: dict[str, list[PlannedPass]] = {}
    for p in declared:
        for r in p.writes():
            writers.setdefault(r, []).append(p)
    live_names = {p.name for p in live}
    reasons = {c.name: c.reason for c in culled}
    out = []
    for p in final:
        p = _unbind_orphans(p, writers, live_names, resources, reasons, diags, never_written or set())
        out.append(_promote_loads(p, writers, live_names, resources, diags))
    return out


def _unbind_orphans(p: PlannedPass, writers: dict[str, list[PlannedPass]], live_names: set[str],
                    resources: dict[str, PlannedResource], reasons: dict[str, str], diags: Diagnostics,
                    never_written: set[str]) -> PlannedPass:
    drop: list[Any] = []
    for b in [*p.samplers, *p.buffers, *(i for i in p.images if i.access == "image_read")]:
        r = resources[b.resource]
        ws = writers.get(b.resource, [])
        # generated and persistent resources need no writer (a persistent one written by passes does)
        if b.access not in READ_ACCESS or r.generator is not None or (r.persistent and not ws):
            continue
        if any(w.name in live_names for w in ws if w.name != p.name):
            continue
        if r.carried and any(w.name == p.name for w in ws):  # carried: it reads what it left last frame
            continue
        if b.optional and b.resource in never_written and not any(w.name != p.name for w in ws):
            drop.append(b)
        elif not ws or all(w.name == p.name for w in ws):
            diags.error(b.loc, f"pass {p.name!r} reads {b.resource!r} but no pass writes it", "read-before-write")
        elif b.optional:
            drop.append(b)
        else:
            why = "; ".join(f"{w.name}: {reasons.get(w.name, 'culled')}" for w in ws)
            diags.error(b.loc, f"pass {p.name!r} needs {b.resource!r} but every writer of it is culled ({why}); "
                               f"mark the input optional or change the conditions", "missing-producer")
    if not drop:
        return p
    return replace(
        p, samplers=[b for b in p.samplers if b not in drop], buffers=[b for b in p.buffers if b not in drop],
        unbound=[*p.unbound, *(b.name for b in drop)],
        notes=[*p.notes, *(f"{b.name}: producer of {b.resource!r} culled, left unbound (HAS_{b.name.upper()} undefined)"
                           for b in drop)],
    )


def _promote_loads(p: PlannedPass, writers: dict[str, list[PlannedPass]], live_names: set[str],
                   resources: dict[str, PlannedResource], diags: Diagnostics) -> PlannedPass:
    notes = list(p.notes)
    color = [_promoted(p, a, False, writers, live_names, resources, diags, notes) for a in p.color]
    depth = None if p.depth is None else _promoted(p, p.depth, True, writers, live_names, resources, diags, notes)
    if len(notes) == len(p.notes):
        return p
    return replace(p, color=color, depth=depth, notes=notes)


def _promoted(p: PlannedPass, a: Attachment, is_depth: bool, writers: dict[str, list[PlannedPass]], live_names: set[str],
              resources: dict[str, PlannedResource], diags: Diagnostics, notes: list[str]) -> Attachment:
    reads_old = a.load == "load" or (is_depth and a.test and a.load == "dont_care")
    if not reads_old or resources[a.resource].persistent:
        return a
    # a pass that also writes the attachment sees the writers declared before it (they run first);
    # a read-only depth attachment sees every writer, like a sampled texture
    writes_it = a.resource in p.writes()
    earlier = [w for w in writers.get(a.resource, []) if w.name != p.name and (w.decl_index < p.decl_index or not writes_it)]
    if any(w.name in live_names for w in earlier):
        return a
    if not earlier:
        if is_depth and a.load == "load":
            diags.error(a.loc, f"pass {p.name!r} loads depth {a.resource!r} but no earlier pass writes it", "depth-load-unwritten")
        elif is_depth:
            diags.error(a.loc, f"pass {p.name!r} tests against depth {a.resource!r} without writing it, and no earlier "
                               "pass writes it", "depth-test-unwritten")
        else:
            diags.error(a.loc, f"pass {p.name!r} loads {a.resource!r} but no earlier pass writes it", "read-before-write")
        return a
    # do what the culled first writer did: clear, or leave undefined (dont_care)
    first = next((b for b in earlier[0].attachments if b.resource == a.resource), None)
    load = first.load if first is not None and first.load in ("clear", "dont_care") else "clear"
    notes.append(f"load of {a.resource!r} becomes {load}: its earlier writers ({', '.join(w.name for w in earlier)}) are culled")
    return replace(a, load=load, promoted=True)


def check_output_producers(final: list[PlannedPass], color_out: str, aovs: list[AOVOutput],
                           resources: dict[str, PlannedResource], ev: Evaluator) -> list[AOVOutput]:
    """The AOVs, each with its declared constant where its producer is culled; a missing producer is an error."""
    written = set().union(*(p.writes() for p in final)) if final else set()
    if color_out not in written:
        ev.diags.error(ev.loc("outputs", "color"), f"no live pass writes the output {color_out!r}", "missing-producer")
    out = []
    for a in aovs:
        if a.texture not in written and resources[a.texture].generator is None:
            default = ev.lp.model.outputs.aovs[a.name].default
            if default is not None:
                out.append(replace(a, constant=float(default)))
                continue
            ev.diags.error(ev.loc("outputs", "aovs", a.name, "texture"), f"no live pass writes {a.texture!r} for AOV {a.name!r}",
                           "missing-producer")
        out.append(a)
    return out


def clear_readback(final: list[PlannedPass], readback: set[str]) -> list[PlannedPass]:
    """A pass that does not cover its targets (a scene draw) leaves the pixels it misses as they were: what is
    read back is cleared first."""
    out = []
    for p in final:
        if not p.spec.covers_targets and any(a.load == "dont_care" and a.resource in readback for a in p.color):
            color = [replace(a, load="clear") if a.load == "dont_care" and a.resource in readback else a for a in p.color]
            p = replace(p, color=color, notes=[*p.notes, *(f"{a.resource!r} is read back: its dont_care load becomes a clear"
                                                           for a in p.color if a.load == "dont_care" and a.resource in readback)])
        out.append(p)
    return out
