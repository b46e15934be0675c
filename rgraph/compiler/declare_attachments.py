"""A pass's render targets as the plan holds them: each colour and depth attachment resolved (its texture,
view, load/store/compare ops as written or as their expressions give them) and checked (kinds, writability,
one size, no feedback loop with what the pass samples); and the reference check every binding shares."""

from __future__ import annotations

import math
from typing import Any

from ..core.errors import Loc
from ..core.formats import FORMATS
from ..core.sizes import mip_size
from ..lang.expr import suggest
from ..lang.model import COMPARE_OPS, LOAD_OPS, STORE_OPS
from .context import Evaluator
from .plan import Attachment, Binding, PlannedResource
from .texture_shape import check_generate_mips, resolve_view

__all__ = ["attachments", "check_attachments", "check_ref", "writable"]


def check_ref(ev: Evaluator, resources: dict[str, PlannedResource], name: str, loc: Loc, want: str) -> bool:
    """Is ``name`` a valid declared resource of kind ``want``? Reports why not."""
    if name not in resources:
        base = name.removesuffix("@prev")
        if base in ev.lp.model.resources:
            if base != name and base in resources:
                ev.diags.error(loc, f"{base!r} keeps no history: declare it with history: true to read {name!r}",
                               "no-history")
            return False  # else declared but invalid: already reported
        ev.diags.error(loc, f"unknown resource {name!r}{suggest(name, ev.lp.model.resources)}", "unknown-resource")
        return False
    r = resources[name]
    if r.kind != want:
        ev.diags.error(loc, f"{name!r} is a {r.kind}, used here as a {want}", "kind-mismatch")
        return False
    return True


def attachments(ev: Evaluator, P: tuple[str, str], p: Any,
                 resources: dict[str, PlannedResource]) -> tuple[list[Attachment], Attachment | None]:
    color: list[Attachment] = []
    for i, t in enumerate(p.color):
        loc = ev.loc(*P, "color", i, "target")
        target = ev.value(t.target, *P, "color", i, "target", scene=True)
        if not isinstance(target, str) or not check_ref(ev, resources, target, loc, "texture"):
            continue
        t = t.model_copy(update={"target": target})
        r = resources[t.target]
        if FORMATS[r.texture_format].is_depth:
            ev.diags.error(loc, f"depth texture {t.target!r} ({r.format}) used as a colour attachment", "depth-as-color")
        elif r.generator is not None:
            ev.diags.error(loc, f"generated texture {t.target!r} cannot be rendered to", "kind-mismatch")
        if not writable(ev, r, loc):
            continue
        view = resolve_view(ev, (*P, "color", i), t, r, "attachment")
        if view is not None:
            gen = check_generate_mips(ev, (*P, "color", i), t.generate_mips, r, view[0] or 0)
            load, store = _op(ev, t.load, LOAD_OPS, *P, "color", i, "load"), _op(ev, t.store, STORE_OPS, *P, "color", i, "store")
            color.append(Attachment(t.target, load, store, tuple(t.clear), loc, location=i, mip=view[0] or 0,
                                    layer=view[1], generate_mips=gen))
    depth: Attachment | None = None
    if p.depth is not None:
        d = p.depth
        loc = ev.loc(*P, "depth", "target")
        if check_ref(ev, resources, d.target, loc, "texture") and writable(ev, resources[d.target], loc):
            r = resources[d.target]
            if not FORMATS[r.texture_format].is_depth:
                ev.diags.error(loc, f"colour texture {d.target!r} ({r.format}) used as the depth attachment", "color-as-depth")
            bias = [ev.value(v, *P, "depth", "bias", i, scene=True) for i, v in enumerate(d.bias)]
            if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in bias):
                ev.diags.error(ev.loc(*P, "depth", "bias"), f"depth bias must be two finite numbers, got {bias}", "bad-value")
                bias = [0.0, 0.0]
            view = resolve_view(ev, (*P, "depth"), d, r, "attachment")
            if view is not None:
                ops = [_op(ev, raw, choices, *P, "depth", key) for raw, choices, key in
                       ((d.load, LOAD_OPS, "load"), (d.store, STORE_OPS, "store"), (d.compare, COMPARE_OPS, "compare"))]
                depth = Attachment(d.target, ops[0], ops[1], (d.clear,), loc, d.test, ops[2], d.write,
                                   bias=(float(bias[0]), float(bias[1])), mip=view[0] or 0, layer=view[1])
    return color, depth


def _op(ev: Evaluator, raw: str, choices: tuple[str, ...], *path: Any) -> Any:
    """An attachment op as written or as its expression evaluates; an expression that gives no op is an
    error at it (the first choice stands in so the rest of the pass is still checked)."""
    value = ev.value(raw, *path, scene=True)
    if value in choices:
        return value
    if value is not None:
        quoted = ", ".join(repr(c) for c in choices)
        ev.diags.error(ev.loc(*path), f"{raw!r} gives {value!r}: expected one of {quoted}", "bad-enum")
    return choices[0]


def check_attachments(ev: Evaluator, P: tuple[str, str], p: Any, color: list[Attachment], depth: Attachment | None,
                       inputs: list[Binding], resources: dict[str, PlannedResource]) -> None:
    """One resource attached once, every attachment the same size, none also sampled (a feedback loop)."""
    name = P[1]
    attached = [*color, *([depth] if depth else [])]
    seen: set[tuple[str, int, int | None]] = set()
    for a in attached:
        if (a.resource, a.mip, a.layer) in seen:
            ev.diags.error(a.loc, f"{a.resource!r} is attached twice to pass {name!r}", "duplicate-attachment")
        seen.add((a.resource, a.mip, a.layer))
    sizes = [(a, mip_size(resources[a.resource].texture_size, a.mip)) for a in attached if a.resource in resources]
    for a, s in sizes[1:]:
        first, fs = sizes[0]
        if s != fs:
            ev.diags.error(a.loc, f"attachment {a.resource!r} is {s[0]}x{s[1]} but {first.resource!r} is "
                                  f"{fs[0]}x{fs[1]}; attachments of one pass must match", "size-mismatch")
    if not p.color and p.depth is None:
        ev.diags.error(ev.loc(*P, key=True), f"pass {name!r} has no colour or depth attachment", "no-attachments")
    writing = [*color, *([depth] if depth and (depth.write or depth.load == "clear") else [])]
    written = {s for a in writing if a.resource in resources for s in resources[a.resource].view(a.mip, a.layer)}
    for b in inputs:
        if b.access in ("sample", "image_read") and written & set(resources[b.resource].view(b.mip, b.layer)):
            ev.diags.error(b.loc, f"pass {name!r} samples {b.resource!r} while rendering to it (feedback loop)",
                           "feedback-loop")


def writable(ev: Evaluator, r: PlannedResource, loc: Loc) -> bool:
    """Last frame's contents (``<name>@prev``) are read-only: the frame's own writes go to ``<name>``."""
    if r.history_of is not None:
        ev.diags.error(loc, f"{r.name!r} is last frame's {r.history_of!r}: passes read it; write {r.history_of!r} "
                            "(it becomes next frame's @prev)", "history-write")
        return False
    return True
