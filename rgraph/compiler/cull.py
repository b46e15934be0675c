"""Phases 2 and 4, cull by scene and by outputs: simulate only what the scene and the requested outputs call for.

Four ways something stops existing, each with the reason ``plan`` prints:
- :func:`cull_by_scene` — a pass whose ``when:`` is false for the scene;
- :func:`unbind_conditional` — a sampler whose ``when:`` is false is left unbound (``HAS_<NAME>``
  undefined) before the graph is built, so it creates no dependency;
- :func:`cull_by_outputs` — walking back from the final image and the requested AOVs, a pass that
  feeds none of them;
- :func:`drop_unread_attachments` — a colour attachment or an ``optional`` write-only image nothing
  reads is detached and never allocated.
What culling breaks (inputs whose producer is gone) is mended by :mod:`rgraph.compiler.repair`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from ..core.errors import RGraphError
from ..lang.expr import Deferred, Expr, parse_expr
from .context import Diagnostics, Evaluator, show_value
from .declare_passes import zero_repeat_passes
from .plan import Attachment, Binding, CulledPass, PassVersions, PlannedPass, Subresource, Version

__all__ = ["cull_by_scene", "unbind_conditional", "cull_by_outputs", "cull_zero_repeats", "drop_unread_attachments",
           "warn_culled_last_copies"]


def cull_by_scene(passes: list[PlannedPass], whens: dict[str, Expr], env: Mapping[str, Any],
                  diags: Diagnostics) -> tuple[list[PlannedPass], list[CulledPass]]:
    """(live, culled): passes whose ``when:`` holds (or cannot be read without a scene), and the rest."""
    live: list[PlannedPass] = []
    culled: list[CulledPass] = []
    for p in passes:
        e = whens.get(p.key)
        if e is None:
            live.append(p)
            continue
        try:
            val = e.evaluate(env)
        except Deferred:
            live.append(p.noted(f"when `{p.when}` depends on the scene (no scene given): kept"))
            continue
        except RGraphError as exc:
            diags.absorb(exc)
            continue
        if not _is_condition(val):
            diags.error(e.loc, _not_a_condition(p.when, val), "when-type")
            continue
        if val:
            live.append(p)
        else:
            vals = ", ".join(f"{n} = {shown}" for n in dict.fromkeys(n for n, _ in e.names)
                             if n in env and (shown := show_value(env, n)) is not None)
            culled.append(CulledPass(p.name, f"when `{p.when}` is false ({vals})" if vals else f"when `{p.when}` is false",
                                     p.loc))
    return live, culled


def _is_condition(val: Any) -> bool:
    """A ``when:`` is true or false, or a count (``scene.occluders``: none is false); a float, a string
    or a set is a mistake (``when: bloom.threshold`` meant ``bloom.threshold > 0``), never truthiness."""
    return isinstance(val, (bool, int))


def _not_a_condition(text: str | None, val: Any) -> str:
    return (f"when `{text}` is {type(val).__name__} {val!r}, not true or false: compare it "
            f"(e.g. `{text} > 0`)" if isinstance(val, float) else
            f"when `{text}` is {type(val).__name__} {val!r}, not true or false")


def unbind_conditional(live: list[PlannedPass], ev: Evaluator) -> list[PlannedPass]:
    """Each pass without the samplers whose own ``when:`` is false."""
    return [_unbind_conditional(p, ev) for p in live]


def _unbind_conditional(p: PlannedPass, ev: Evaluator) -> PlannedPass:
    """``p`` without the samplers and blocks whose own ``when:`` is false (noted, HAS_<NAME> undefined)."""
    unbound, notes = list(p.unbound), list(p.notes)
    kept = {kind: [b for b in getattr(p, kind) if _binds(p, kind, b, ev, unbound, notes)] for kind in ("samplers", "buffers")}
    if len(unbound) == len(p.unbound):
        return p
    return replace(p, samplers=kept["samplers"], buffers=kept["buffers"], unbound=unbound, notes=notes)


def _binds(p: PlannedPass, kind: str, b: Binding, ev: Evaluator, unbound: list[str], notes: list[str]) -> bool:
    if b.when is None:
        return True
    try:
        e = parse_expr(b.when, ev.loc("passes", p.key, kind, b.name, "when"))
        e.check_names(ev.env.known)
        bind = e.evaluate(ev.env.scene)
        if not _is_condition(bind):
            ev.diags.error(e.loc, _not_a_condition(b.when, bind), "when-type")
            bind = True
    except Deferred:
        bind = True
    except RGraphError as exc:
        ev.diags.absorb(exc)
        bind = True
    if not bind and b.name not in unbound:
        unbound.append(b.name)
        notes.append(f"{b.name}: when `{b.when}` is false, left unbound (HAS_{b.name.upper()} undefined)")
    return bool(bind)


def cull_by_outputs(order: list[PlannedPass], versions: dict[str, PassVersions],
                    outputs: set[Subresource]) -> tuple[list[PlannedPass], list[CulledPass]]:
    """(kept, culled): walking back from the final versions of ``outputs``, the passes that make a version
    still needed. A kept pass needs the versions it reads and the one before each it makes: a write keeps
    what it does not overwrite (a viewport, an image store), so an earlier writer's work can still show."""
    final: dict[Subresource, Version] = {}
    before: dict[Version, Version] = {}  # each version -> the one it was written over
    for p in order:
        for v in versions[p.name].writes:
            before[v], final[v.of] = final.get(v.of, Version(v.of)), v
    needed = {final[o] for o in outputs if o in final}
    keep: set[str] = set()
    for p in reversed(order):
        made = versions[p.name].writes
        if any(v in needed for v in made):
            keep.add(p.name)
            needed |= {*versions[p.name].reads, *(before[v] for v in made)}
    kept = [p for p in order if p.name in keep]
    culled = [CulledPass(p.name, "contributes to no requested output", p.loc) for p in order if p.name not in keep]
    return kept, culled


def warn_culled_last_copies(order: list[PlannedPass], kept: list[PlannedPass], versions: dict[str, PassVersions],
                            diags: Any) -> None:
    """A repeated pass whose last copies are culled while earlier ones run did work nothing reads: a
    ping-pong with an even count leaves its result in the other texture (render said only "1 culled")."""
    alive = {p.name for p in kept}
    groups: dict[str, list[PlannedPass]] = {}
    for p in order:
        if p.repeat_group:
            groups.setdefault(p.yaml_name or p.repeat_group, []).append(p)
    for name, copies in groups.items():
        tail: list[PlannedPass] = []
        for c in reversed(copies):  # the culled copies at the end, up to the last that runs
            if c.name in alive:
                break
            tail.append(c)
        if not tail or len(tail) == len(copies):
            continue
        writes = sorted({v.of.resource for c in tail for v in versions[c.name].writes})
        diags.warn(copies[0].loc, f"the last {len(tail)} of the {len(copies)} copies of {name!r} "
                   f"({', '.join(c.name for c in reversed(tail))}) contribute to no requested output: nothing reads what "
                   f"they write ({', '.join(writes)}); with a ping-pong, the count decides which texture holds the result",
                   "repeat-culled")


def drop_unread_attachments(final: list[PlannedPass], outputs: set[str]) -> tuple[list[PlannedPass], dict[str, list[str]]]:
    """A pass's colour attachments and ``optional`` write-only images that no later pass reads and no
    output needs are dropped.

    The shader's writes to those locations go nowhere (the executor points their draw buffers at
    GL_NONE, and the others keep their locations), and the texture is never allocated: that is how an
    optional G-buffer channel (SSR's reflectivity, the emissive target) costs nothing in a pipeline or
    scene that never reads it. A dropped image's uniform is left unbound, so a compute shader stores to
    it only under ``#ifdef HAS_<NAME>`` (the composition's ambient specular, read only by SSR): hence
    only images marked ``optional``, whose shaders promise that guard. Returns the passes and, per
    dropped texture, the passes it was dropped from.
    """
    read_later: set[str] = set(outputs)
    dropped: dict[str, list[str]] = {}
    out: list[PlannedPass] = []
    for p in reversed(final):
        inputs = {b.resource for b in p.samplers + p.images if b.access != "image_write"}
        gone = [a for a in p.color if not (a.resource in read_later or a.resource in inputs)]
        gone_images = [b for b in p.images if b.access == "image_write" and b.optional
                       and b.resource not in read_later | inputs]
        for r in [a.resource for a in gone] + [b.resource for b in gone_images]:
            dropped.setdefault(r, []).insert(0, p.name)
        if gone or gone_images:
            p = _without_unread(p, gone, gone_images)
        out.append(p)
        read_later |= p.reads()
    return out[::-1], dropped


def _without_unread(p: PlannedPass, gone: list[Attachment], gone_images: list[Binding]) -> PlannedPass:
    """``p`` without the attachments and write-only images nothing reads (an image's uniform is left
    unbound: ``HAS_<NAME>`` undefined, so the shader skips the store)."""
    notes = [f"attachment {a.resource!r} dropped: nothing reads it" for a in gone]
    notes += [f"{b.name}: image {b.resource!r} dropped, nothing reads it, left unbound (HAS_{b.name.upper()} undefined)"
              for b in gone_images]
    return replace(p, color=[a for a in p.color if a not in gone], images=[b for b in p.images if b not in gone_images],
                   unbound=[*p.unbound, *(b.name for b in gone_images)], notes=[*p.notes, *notes])


def cull_zero_repeats(ev: Evaluator) -> tuple[list[CulledPass], set[str]]:
    """Passes repeated 0 times for this scene (no light casts shadows, say), culled with the reason, and
    what they would have written (an optional input of it is then left unbound, as for a culled producer)."""
    zero = zero_repeat_passes(ev)
    culled = [CulledPass(n, f"repeat count {ev.lp.model.passes[n].repeat.count!r} is 0 for this scene",  # type: ignore[union-attr]
                         ev.loc("passes", n, key=True)) for n in zero]
    return culled, set().union(*zero.values())
