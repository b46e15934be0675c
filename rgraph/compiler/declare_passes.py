"""Phase 1, declare (passes, pass reflection): what each pass reads and writes, and how.

Each pass's shaders are found, its defines and uniforms evaluated, and every descriptor and
attachment checked against the declared resources (kind, format, size) and turned into
:class:`Binding` and :class:`Attachment` records. The result, one :class:`PlannedPass` per valid
pass in declaration order, is what scheduling, culling and the hazard checks read: they never look
at the YAML again.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

from ..core.errors import Loc, RGraphError, ShaderError
from ..core.formats import FORMATS
from ..core.limits import MAX_DISPATCH_GROUPS, MAX_DISPATCH_INVOCATIONS
from ..core.pass_kinds import pass_kind
from ..core.sizes import mip_size
from ..lang.expr import Expr, parse_expr
from ..lang.model import ComputePass, RasterPass
from ..lang.shaders import find_shader
from .context import Diagnostics, Evaluator
from .declare_attachments import attachments, check_attachments, check_ref, writable
from .declare_raster import draw_uniforms, pass_camera, pass_viewport
from .plan import Attachment, Binding, PlannedPass, PlannedResource
from .texture_shape import check_generate_mips, resolve_view

__all__ = ["declare_passes", "parse_whens", "zero_repeat_passes"]

def parse_whens(ev: Evaluator) -> dict[str, Expr]:
    """Every pass's ``when:`` parsed and its names checked (evaluated later, by culling)."""
    whens: dict[str, Expr] = {}
    for name, p in ev.lp.model.passes.items():
        if p.when is None:
            continue
        try:
            e = parse_expr(p.when, ev.loc("passes", name, "when"))
            e.check_names(ev.env.known)
            whens[name] = e
        except RGraphError as exc:
            ev.diags.absorb(exc)
    return whens


def declare_passes(ev: Evaluator, resources: dict[str, PlannedResource]) -> list[PlannedPass]:
    """The valid passes in declaration order (a repeated pass as its copies, a repeat group's copies
    interleaved); each invalid one is reported and left out."""
    out = []
    index = 0
    for group in _units(ev):
        for copy_name, yaml_name, p, copy_ev, tag in group:
            info = _pass_info(copy_ev, index, copy_name, p, resources, yaml_name)
            index += 1
            if info is not None:
                out.append(replace(info, repeat_group=tag))
    return out


MAX_REPEAT = 64
_Copy = tuple[str, str, Any, Evaluator, str]  # copy name, YAML key, pass, evaluator, repeat tag


def _units(ev: Evaluator) -> list[list[_Copy]]:
    """The passes as units that run in order: a plain pass, a repeated pass's copies, or a repeat
    group's copies (copy i of each member, in declaration order, before copy i + 1)."""
    units: list[list[_Copy]] = []
    done: set[str] = set()
    passes = ev.lp.model.passes
    for name, p in passes.items():
        if name in done:
            continue
        group = p.repeat.group if p.repeat is not None else None
        members = [(n, q) for n, q in passes.items() if group and q.repeat is not None and q.repeat.group == group]
        if not group:
            members = [(name, p)]
        done |= {n for n, _ in members}
        made = [(n, q, _copies(ev, n, q)) for n, q in members]
        if any(m is None for _, _, m in made):
            continue  # a member's count is invalid: reported once, at that count, not again as a mismatch
        copies = [[(c, n, q, e, (group or n) if q.repeat is not None else "") for c, e in m or []] for n, q, m in made]
        counts = {len(c) for c in copies}
        if len(counts) > 1:
            ev.diags.error(ev.loc("passes", members[0][0], "repeat", "count"), f"the passes of repeat group {group!r} "
                           f"repeat different numbers of times ({sorted(counts)})", "repeat-group")
            continue
        units.append([c[i] for i in range(counts.pop() if counts else 0) for c in copies])
    return units


def zero_repeat_passes(ev: Evaluator) -> dict[str, set[str]]:
    """The passes repeated 0 times for this scene (no light casts shadows, say), each with the resources it
    would write: culled, with the reason, and an optional input they would have produced is left unbound,
    as when its producer is culled."""
    out: dict[str, set[str]] = {}
    muted = Evaluator(ev.lp, ev.env.with_names({"repeat.index": 0, "repeat.count": 0, "repeat.first": True,
                                                "repeat.last": True}), Diagnostics())
    for name, p in ev.lp.model.passes.items():
        if p.repeat is None or muted.value(p.repeat.count, "passes", name, "repeat", "count", scene=True) != 0:
            continue
        depth = getattr(p, "depth", None)
        targets = [t.target for t in getattr(p, "color", [])] + ([depth.target] if depth is not None else [])
        targets += [b.image for b in p.images.values() if b.access != "read"]
        out[name] = {r for r in (muted.value(t, "passes", name, scene=True) for t in targets) if isinstance(r, str)}
    return out


def _copies(ev: Evaluator, name: str, p: Any) -> list[tuple[str, Evaluator]] | None:
    """``[(name, ev)]``, or for ``repeat:`` one ``(name.i, ev with repeat.* names)`` per copy; None (and
    reported) when the count is invalid."""
    if p.repeat is None:
        return [(name, ev)]
    n = ev.value(p.repeat.count, "passes", name, "repeat", "count", scene=True)
    if n is None:
        return None
    if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n <= MAX_REPEAT:
        ev.diags.error(ev.loc("passes", name, "repeat", "count"), f"repeat count must be an integer in 0..{MAX_REPEAT}, "
                                                                  f"got {n!r}", "bad-size")
        return None
    out = []
    for i in range(n):
        names: dict[str, Any] = {"repeat.index": i, "repeat.count": n, "repeat.first": i == 0, "repeat.last": i == n - 1}
        if p.repeat.pingpong:
            names["repeat.read"], names["repeat.write"] = p.repeat.pingpong[i % 2], p.repeat.pingpong[(i + 1) % 2]
        out.append((f"{name}.{i}", Evaluator(ev.lp, ev.env.with_names(names), ev.diags)))
    return out


def _pass_info(ev: Evaluator, index: int, name: str, p: Any, resources: dict[str, PlannedResource],
               yaml_name: str) -> PlannedPass | None:
    P = ("passes", yaml_name)
    before = len(ev.diags.errors)
    shaders, shader_locs = _shaders(ev, P, p)
    defines = {k: ev.value(v, *P, "defines", k, scene=True) for k, v in p.defines.items()}
    uniforms = {k: ev.value(v, *P, "uniforms", k, scene=True) for k, v in p.uniforms.items()}
    samplers = _samplers(ev, P, p, resources)
    images = _images(ev, P, p, resources)
    buffers = _buffers(ev, P, p, resources)
    color: list[Attachment] = []
    depth: Attachment | None = None
    _check_sampled_stores(ev, name, samplers, images, resources)
    spec = pass_kind(p.kind)
    if spec.attachments:
        color, depth = attachments(ev, P, p, resources)
        check_attachments(ev, P, p, color, depth, samplers + images, resources)
    groups, local = None, (8, 8)
    if spec.dispatch:
        groups, local = _dispatch(ev, P, p, resources)
        declares_writes = any(b.access != "read" for b in [*p.images.values(), *p.buffers.values()])
        if not declares_writes:  # (a write binding that failed was reported already: no second line for it)
            ev.diags.error(ev.loc(*P, key=True), f"compute pass {name!r} writes nothing (no image or storage buffer "
                                                 "with write access)", "no-attachments")
        defines.setdefault("LOCAL_SIZE_X", local[0])
        defines.setdefault("LOCAL_SIZE_Y", local[1])
    raster: dict[str, Any] = {}
    if isinstance(p, RasterPass):
        raster = dict(camera=pass_camera(ev, P, p), viewport=pass_viewport(ev, P, p, [*color, *([depth] if depth else [])],
                                                                            resources),
                      draw_uniforms=draw_uniforms(ev, P, p),
                      draw_uniform_locs={n: ev.loc(*P, "draw", "uniforms", n) for n in p.draw.uniforms})
    if len(ev.diags.errors) > before:
        return None
    return PlannedPass(
        name=name, kind=p.kind, decl_index=index, loc=ev.loc(*P, key=True), shaders=shaders, shader_locs=shader_locs,
        defines=defines, uniforms=uniforms, uniform_locs={k: ev.loc(*P, "uniforms", k) for k in p.uniforms},
        samplers=samplers, images=images, buffers=buffers, color=color, depth=depth,
        draw_materials=(p.draw.materials if isinstance(p, RasterPass) else None),
        draw_tags=(p.draw.tags if isinstance(p, RasterPass) else None),
        cull=(p.cull if isinstance(p, RasterPass) else "none"),
        blend=(p.blend if not isinstance(p, ComputePass) else "none"),
        groups=groups, local_size=local, when=p.when, once=p.once,
        declared_barriers=list(p.barriers) if p.barriers is not None else None, yaml_name=yaml_name, **raster,
    )


def _shaders(ev: Evaluator, P: tuple[str, str], p: Any) -> tuple[dict[str, Path], dict[str, Loc]]:
    shaders: dict[str, Path] = {}
    locs: dict[str, Loc] = {}
    spec = pass_kind(p.kind)
    for stage in spec.stages:
        ref = getattr(p, stage)
        if ref is None and stage in spec.default_shaders:  # the built-in one, located at the stage the pass names
            ref, sloc = spec.default_shaders[stage], ev.loc(*P, *sorted(spec.required_stages)[:1])
        elif ref is None:
            continue
        else:
            sloc = ev.loc(*P, stage)
        try:
            shaders[stage] = find_shader(ref, ev.lp.shader_roots(sloc.file), sloc)
            locs[stage] = sloc
        except ShaderError as exc:
            ev.diags.absorb(exc)
    return shaders, locs


def _samplers(ev: Evaluator, P: tuple[str, str], p: Any, resources: dict[str, PlannedResource]) -> list[Binding]:
    out: list[Binding] = []
    for sname, b in p.samplers.items():
        loc = ev.loc(*P, "samplers", sname)
        # the texture may be chosen by a parameter: u_position: "${'depth' if ... else 'gbuf_position'}"
        texture = ev.value(b.texture, *P, "samplers", sname)
        if texture is not None and not isinstance(texture, str):
            ev.diags.error(loc, f"sampler {sname!r} must name a texture, got {texture!r}", "wrong-type")
            continue
        if texture is None or not check_ref(ev, resources, texture, loc, "texture"):
            continue
        r = resources[texture]
        view = resolve_view(ev, (*P, "samplers", sname), b, r, "sampler")
        if view is None:
            continue
        filt = "mipmap" if (b.filter or r.filter) == "trilinear" else (b.filter or r.filter)
        if FORMATS[r.texture_format].is_integer and filt != "nearest":
            ev.diags.error(loc, f"integer texture {texture!r} ({r.format}) cannot be sampled with a linear filter",
                           "integer-filter")
        if b.compare is not None and not FORMATS[r.texture_format].is_depth:
            ev.diags.error(loc, f"sampler {sname!r} compares depth, but {texture!r} ({r.format}) is not a depth texture",
                           "sampler-compare")
        border = tuple(b.border) if b.border is not None else None
        out.append(Binding(sname, texture, "sample", loc, b.optional, filt, b.wrap or r.wrap, b.when, b.local,
                           b.compare, border, mip=view[0]))
    return out


def _images(ev: Evaluator, P: tuple[str, str], p: Any, resources: dict[str, PlannedResource]) -> list[Binding]:
    out: list[Binding] = []
    for iname, b in p.images.items():
        loc = ev.loc(*P, "images", iname)
        image = ev.value(b.image, *P, "images", iname, "image", scene=True)
        if not isinstance(image, str) or not check_ref(ev, resources, image, loc, "texture"):
            continue
        b = b.model_copy(update={"image": image})
        r = resources[b.image]
        if FORMATS[r.texture_format].image_qualifier is None:
            ev.diags.error(loc, f"{b.image!r} ({r.format}) cannot be used as an image (load/store)", "image-format")
        if b.optional and b.access != "write":
            ev.diags.error(ev.loc(*P, "images", iname, "optional"), f"image {iname!r} is read by its pass: only a "
                           "write-only image can be optional (dropped when nothing reads it)", "optional-image")
        view = resolve_view(ev, (*P, "images", iname), b, r, "image")
        if view is None or (b.access != "read" and not writable(ev, r, loc)):
            continue
        mip, layer = view
        if b.access in ("read", "read_write"):
            out.append(Binding(iname, b.image, "image_read", loc, mip=mip, layer=layer))
        gen = check_generate_mips(ev, (*P, "images", iname), b.generate_mips, r, mip or 0)
        if b.access in ("write", "read_write"):
            out.append(Binding(iname, b.image, "image_write", loc, b.optional and b.access == "write", mip=mip, layer=layer,
                               generate_mips=gen))
    return out


def _buffers(ev: Evaluator, P: tuple[str, str], p: Any, resources: dict[str, PlannedResource]) -> list[Binding]:
    out: list[Binding] = []
    for bname, b in p.buffers.items():
        loc = ev.loc(*P, "buffers", bname)
        if not check_ref(ev, resources, b.buffer, loc, "buffer"):
            continue
        r = resources[b.buffer]
        if r.usage == "uniform":
            if b.access != "read":
                ev.diags.error(loc, f"uniform buffer {b.buffer!r} cannot be written; declare it with usage: storage",
                               "buffer-usage")
            out.append(Binding(bname, b.buffer, "uniform", loc, b.optional, when=b.when))
            continue
        if b.access in ("read", "read_write"):
            out.append(Binding(bname, b.buffer, "storage_read", loc, b.optional, when=b.when))
        if b.access in ("write", "read_write"):
            out.append(Binding(bname, b.buffer, "storage_write", loc, b.optional, when=b.when))
        if r.generator is not None and b.access != "read":
            ev.diags.error(loc, f"generated buffer {b.buffer!r} is read-only", "buffer-usage")
    return out


def _check_sampled_stores(ev: Evaluator, name: str, samplers: list[Binding], images: list[Binding],
                          resources: dict[str, PlannedResource]) -> None:
    """A pass may sample one mip (or layer) of a texture while it stores to another (a downsample chain),
    never the sub-resource it stores to: the store races the reads of its neighbours."""
    for b in samplers:
        for i in images:
            if i.access == "image_write" and i.resource == b.resource:
                r = resources[b.resource]
                both = set(r.view(b.mip, b.layer)) & set(r.view(i.mip, i.layer))
                if both:
                    where = ", ".join(str(s) for s in sorted(both)[:3])
                    ev.diags.error(b.loc, f"pass {name!r} samples {where} of {b.resource!r} while image {i.name!r} "
                                   "stores to it: read one mip or layer and write another", "subresource-hazard")


def _dispatch(ev: Evaluator, P: tuple[str, str], p: Any,
              resources: dict[str, PlannedResource]) -> tuple[tuple[int, int, int] | None, tuple[int, int]]:
    local = (int(p.dispatch.local_size[0]), int(p.dispatch.local_size[1]))
    if local[0] * local[1] > 1024:
        ev.diags.error(ev.loc(*P, "dispatch", "local_size"), f"a work group of {local[0]}x{local[1]} invocations is "
                                                             "more than OpenGL's 1024", "bad-size")
        return None, local
    if p.dispatch.over is not None:
        loc = ev.loc(*P, "dispatch", "over")
        if not check_ref(ev, resources, p.dispatch.over, loc, "texture"):
            return None, local
        view = resolve_view(ev, (*P, "dispatch"), p.dispatch, resources[p.dispatch.over], "dispatch")
        if view is None:
            return None, local
        w, h = mip_size(resources[p.dispatch.over].texture_size, view[0] or 0)
        return (math.ceil(w / local[0]), math.ceil(h / local[1]), 1), local
    g = [ev.value(v, *P, "dispatch", "groups", i) for i, v in enumerate(p.dispatch.groups)]
    where = ev.loc(*P, "dispatch", "groups")
    if not all(isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= MAX_DISPATCH_GROUPS for v in g):
        if None not in g:
            ev.diags.error(where, f"dispatch groups must be integers in 1..{MAX_DISPATCH_GROUPS}, got {g}", "bad-size")
        return None, local
    if math.prod(g) * local[0] * local[1] > MAX_DISPATCH_INVOCATIONS:
        ev.diags.error(where, f"{g[0]}x{g[1]}x{g[2]} groups of {local[0]}x{local[1]} are more than "
                              f"{MAX_DISPATCH_INVOCATIONS} invocations (one per texel of the largest texture)",
                       "dispatch-limit")
        return None, local
    return (g[0], g[1], g[2]), local
