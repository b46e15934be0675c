"""The compiler: a validated pipeline becomes an ordered, culled :class:`~rgraph.compiler.plan.Plan`.

:func:`compile_plan` is a sequence of named phases (as Falcor's ``RenderGraphCompiler::compile``
reads), each in its own module, each returning new data and never changing what an earlier one made:

1. declare   — resources, passes (reflection) and outputs  (``declare_*.py``)
2. cull      — by the scene's ``when:`` and conditional bindings  (``cull.py``)
3. schedule  — stable topological order, or the cycle  (``schedule.py``)
4. cull      — by the requested outputs; repair what culling broke; drop unread attachments
               (``cull.py``, ``repair.py``)
5. compile passes — defines per binding, preprocessed shaders checked against bindings  (``programs.py``)
6. hazards   — barriers, discarded stores  (``hazards.py``)
7. memory    — what is allocated, lifetimes, aliasing slots, peak and floor  (``memory.py``)

Errors are collected within a phase and raised at its end, so one run reports all it can. No GL
here: the compiler is pure and runs on any machine.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

from ..core.contract import MAX_LIGHT_VIEWS
from ..core.errors import Diagnostic, Loc, UsageError
from ..core.sizes import DEFAULT_SIZE, MAX_TEXTURE_SIZE
from ..lang.expr import Expr
from ..lang.loader import LoadedPipeline
from ..scene.data import Features, SceneData
from .context import Diagnostics, Evaluator, diag_key, environment
from .cull import cull_by_outputs, cull_by_scene, drop_unread_attachments, unbind_conditional
from .declare_outputs import declare_outputs
from .declare_passes import declare_passes, parse_whens, zero_repeat_passes
from .declare_resources import declare_resources
from .hazards import assign_barriers, check_stores
from .lint import all_strings, lint_checks
from .memory import allocate, assign_slots, lifetimes, with_memory_bounds
from .once import check_once_inputs, persist_once_outputs
from .plan import AOVOutput, CulledPass, Plan, PlannedPass, PlannedResource
from .programs import with_defines, with_sources
from .repair import check_output_producers, clear_readback, repair_inputs
from .schedule import schedule

__all__ = ["compile_plan"]


@dataclass(frozen=True)
class _Declared:
    resources: dict[str, PlannedResource]
    whens: dict[str, Expr]
    passes: list[PlannedPass]
    aovs: list[AOVOutput]


@dataclass(frozen=True)
class _Culled:
    live: list[PlannedPass]  # after scene culling, in execution order
    kept: list[PlannedPass]  # after output culling and repair
    culled: list[CulledPass]
    aovs: list[AOVOutput]
    dropped: dict[str, list[str]]


def compile_plan(lp: LoadedPipeline, *, overrides: Sequence[str] = (), features: Features | None = None,
                 size: tuple[int, int] = DEFAULT_SIZE, aovs: Sequence[str] | Literal["all"] = (), lint: bool = False,
                 scene: SceneData | None = None) -> Plan:
    """Compile a loaded pipeline for one scene, size and set of requested AOVs.

    ``scene`` gives the scene itself (its features, and the values ``scene.light.*``, ``object.*``,
    light cameras read); ``features`` alone compiles for any scene with those features.

    With ``lint=True`` every AOV is requested, scene-dependent ``when:`` conditions are assumed true,
    and the extra checks of ``rgraph lint`` (declared barriers, depth setups, unused declarations)
    run; findings that are not errors come back in ``plan.warnings``.
    """
    _check_output_size(size)
    diags = Diagnostics()
    ev = Evaluator(lp, environment(lp, overrides, features, size, scene), diags)
    features = ev.env.features
    declared = _declare(ev, size, aovs, lint)
    declared = replace(declared, resources=persist_once_outputs(declared.passes, declared.resources))
    check_once_inputs(declared.passes, declared.resources, diags)
    culled = _cull(ev, declared)
    color_out = lp.model.outputs.color
    readback = {color_out, *(a.texture for a in culled.aovs if a.constant is None)}
    passes = [with_defines(p, i, declared.resources) for i, p in enumerate(clear_readback(culled.kept, readback))]
    check_stores(passes, {color_out, *(a.texture for a in culled.aovs)}, diags)
    diags.raise_errors()
    passes, light_views = assign_light_views(passes, ev)
    diags.raise_errors()
    passes, final_barriers = assign_barriers(passes, readback)
    resources, unallocated = allocate(passes, declared.passes, declared.resources, readback, culled.dropped)
    resources, slots = assign_slots(passes, lifetimes(passes, resources))
    if lint:
        lint_checks(lp, passes, declared.passes, declared.resources, ev.env.params, diags)
        diags.raise_errors()
    passes = [with_sources(lp, p, declared.resources, diags) for p in passes]
    diags.raise_errors()
    check_length_scale(ev, passes, diags)
    check_depth_precision(ev, diags)
    return with_memory_bounds(Plan(
        name=lp.model.name or lp.path.stem, path=lp.display, size=size, params=ev.env.params, passes=passes,
        culled=culled.culled, resources=resources, unallocated=unallocated, slots=slots, color_output=color_out,
        aovs=culled.aovs, final_barriers=final_barriers, features=features, warnings=_warnings(diags),
        declared_attachment_bytes=sum(r.nbytes for r in declared.resources.values() if r.is_attachment),
        light_views=light_views,
    ))


def assign_light_views(passes: list[PlannedPass], ev: Evaluator) -> tuple[list[PlannedPass], list[tuple[int, int]]]:
    """The light cameras of the passes that run, as the ``Frame`` block lists them: the scene's shadow
    views first, in their order (so shadow view i is ``u_light_views[i]``, the slot a shadow atlas gives
    it), then any other light view by light and face; each pass is told its view's index."""
    shadow_rank = {v: i for i, v in enumerate(ev.env.scene_data.shadow_views())} if ev.env.scene_data else {}
    used = {(p.camera.light, p.camera.face) for p in passes if p.camera is not None and p.camera.light >= 0}
    views = sorted(used, key=lambda v: (0, shadow_rank[v], 0) if v in shadow_rank else (1, *v))
    if len(views) > MAX_LIGHT_VIEWS:
        first = next(p for p in passes if p.camera is not None and (p.camera.light, p.camera.face) == views[MAX_LIGHT_VIEWS])
        scene = ev.env.scene_data
        why = ""
        if scene is not None and shadow_rank:  # the scene's shadowed lights are what asks for them
            lights = sorted({light for light, _ in shadow_rank})
            why = (f": the scene {scene.path} has {len(lights)} shadow-casting light(s) ({len(shadow_rank)} shadow views; "
                   "a point light takes 6): cast shadows from fewer lights (shadow: false), or use fewer cascades")
        light_at = scene.lights[views[MAX_LIGHT_VIEWS][0]].where if scene is not None and why else None
        at_light = f" (this light's are the first past it, for pass {first.name})" if light_at is not None else ""
        ev.diags.error(light_at or first.loc, f"the passes render from {len(views)} light views; the Frame block holds "
                                              f"{MAX_LIGHT_VIEWS}{why}{at_light}", "light-views")  # the light is the mistake
        return passes, []
    index = {v: i for i, v in enumerate(views)}
    out = [replace(p, camera=replace(p.camera, view=index[(p.camera.light, p.camera.face)]))
           if p.camera is not None and p.camera.light >= 0 else p for p in passes]
    return out, views


def _check_output_size(size: tuple[int, int]) -> None:
    w, h = size
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("--size", 1, 1), f"output size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE}", "bad-size")


def _declare(ev: Evaluator, size: tuple[int, int], aovs: Sequence[str] | Literal["all"], lint: bool) -> _Declared:
    """Phase 1: resources, ``when:`` conditions, passes and outputs, all checked before anything is built."""
    resources = declare_resources(ev, size)
    whens = parse_whens(ev)
    passes = declare_passes(ev, resources)
    requested = declare_outputs(ev, resources, aovs, lint)
    ev.diags.raise_errors()
    return _Declared(resources, whens, passes, requested)


def _cull(ev: Evaluator, d: _Declared) -> _Culled:
    """Phases 2-4: scene culling, scheduling, output culling, repair and dropped attachments."""
    diags = ev.diags
    live, by_scene = cull_by_scene(d.passes, d.whens, ev.env.scene, diags)
    live = unbind_conditional(live, ev)
    diags.raise_errors()
    order = schedule(live, diags)
    diags.raise_errors()
    assert order is not None
    color_out = ev.lp.model.outputs.color
    kept, by_outputs = cull_by_outputs(order, {color_out, *(a.texture for a in d.aovs)})
    zero = zero_repeat_passes(ev)
    never = [CulledPass(n, f"repeat count {ev.lp.model.passes[n].repeat.count!r} is 0 for this scene",  # type: ignore[union-attr]
                        ev.loc("passes", n, key=True)) for n in zero]
    kept = repair_inputs(kept, d.passes, live, d.resources, by_scene + never, diags, set().union(*zero.values()))
    aovs = check_output_producers(kept, color_out, d.aovs, d.resources, ev)
    diags.raise_errors()
    kept, dropped = drop_unread_attachments(kept, {color_out, *(a.texture for a in aovs)})
    return _Culled(order, kept, never + by_scene + by_outputs, aovs, dropped)


# a length param beyond these fractions of the scene's size is out of scale with it
LENGTH_SCALE = (1e-4, 1.0)


def check_length_scale(ev: Evaluator, passes: list[PlannedPass], diags: Diagnostics) -> None:
    """Lengths in scene units (``unit: length``: SSAO's radius, SSR's thickness) set for a unit-sized
    scene do nothing on a scene 1000x larger and swamp one 1000x smaller (a 0.5 radius around a 0.26
    bottle): with one scene, a warning for each that a pass that runs reads and that is out of scale with
    the scene's bounding box."""
    scene, values = ev.env.scene_data, ev.env.values
    lengths = [n for n, spec in ev.lp.model.params.items() if spec.unit == "length"]
    if scene is None or values is None or not lengths:
        return
    read = " ".join(s for p in passes for s in all_strings(ev.lp.tree.get("passes", {}).get(p.key, {})))
    size = 2.0 * float(values["scene.bounds.radius"])  # the bounding box's diagonal, as expressions read it (0: empty)
    for name in lengths:
        v = ev.env.params.get(name)
        if name not in read or isinstance(v, bool) or not isinstance(v, (int, float)) or v <= 0 or size <= 0:
            continue
        if not LENGTH_SCALE[0] * size <= v <= LENGTH_SCALE[1] * size:
            diags.warn(Loc(scene.path), f"{name} = {v:g} (a length, in scene units) is {v / size:.3g}x the size of this "
                       f"scene ({size:.3g} across): scale it with the scene (--set {name}=...; declared at "
                       f"{ev.lp.loc('params', name, key=True)})", "length-scale")


# float32 depth in [0, 1] resolves 2**-24 near 1, so a distance z resolves to about 2**-24 * z**2 / near:
# beyond this fraction of z at the scene's far side, positions, lighting and shadows rebuilt from depth wander
DEPTH_PRECISION = 1e-3


def check_depth_precision(ev: Evaluator, diags: Diagnostics) -> None:
    """A camera whose near plane is tiny for the distances its scene spans: far/near is within the limit
    (1e8), but depth is hyperbolic, so near 1e-6 with geometry at 4 units resolves steps of a unit there
    (Z off by up to 3, a false highlight, a flipped shadow). With one scene, a warning saying which near
    would do."""
    scene, values = ev.env.scene_data, ev.env.values
    if scene is None or values is None or not scene.objects:
        return
    cam = scene.camera
    reach = math.dist(values["scene.bounds.center"], cam.position) + float(values["scene.bounds.radius"])
    z = min(reach, cam.far)
    step = 2.0 ** -24 * z * z / cam.near
    if step > DEPTH_PRECISION * z:
        diags.warn(Loc(scene.path), f"camera near = {cam.near:g} with geometry out to {z:.3g}: depth steps there are "
                   f"{step:.3g} ({step / z:.2%} of the distance), so positions, lighting and shadows read from depth "
                   f"wander; near = {2.0 ** -24 * z / DEPTH_PRECISION:.3g} or more keeps them within "
                   f"{DEPTH_PRECISION:.1%}", "depth-precision")


def _warnings(diags: Diagnostics) -> list[Diagnostic]:
    unique = {(d.loc, d.rule, d.message): d for d in diags.warnings}
    return sorted(unique.values(), key=diag_key)
