"""The compiler's phases as data: one numbered list that ``compile_plan`` runs, the module docstrings
name and ``docs/architecture.md`` tabulates (a test holds all three to this list).

Each phase is a function from one frozen :class:`CompileState` to the next (``dataclasses.replace``),
so any intermediate state can be kept, printed or tested, and a phase never changes what an earlier
one made. The errors a phase finds are collected and raised at its end (so one run reports all the
errors of the first phase that has any); warnings ride along to the plan.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Literal

from ..lang.expr import Expr
from .context import Evaluator
from .cull import (
    cull_by_outputs,
    cull_by_scene,
    cull_zero_repeats,
    drop_unread_attachments,
    unbind_conditional,
    warn_culled_last_copies,
)
from .declare_frame import declare_jitter
from .declare_outputs import declare_outputs
from .declare_passes import declare_passes, parse_whens
from .declare_resources import declare_resources
from .generators import with_generated_data
from .hazards import assign_barriers, check_stores
from .light_views import assign_light_views
from .lint import lint_checks
from .memory import allocate, assign_slots, check_array_layers, lifetimes, most_live
from .once import check_once_inputs, once_cache_key, persist_once_outputs
from .plan import AOVOutput, CulledPass, PassVersions, PlannedPass, PlannedResource, Slot
from .programs import with_defines, with_sources
from .repair import check_output_producers, clear_readback, repair_inputs
from .scene_checks import check_depth_precision, check_length_scale
from .schedule import resource_versions, schedule

__all__ = ["CompileState", "Phase", "PHASES", "run_phases"]


@dataclass(frozen=True)
class CompileState:
    """Everything the phases have decided so far (each field filled by the phase that owns it)."""

    ev: Evaluator
    size: tuple[int, int]
    requested: Sequence[str] | Literal["all"]
    lint: bool
    resources: dict[str, PlannedResource] = field(default_factory=dict)  # declared; after memory: kept ones
    whens: dict[str, Expr] = field(default_factory=dict)
    declared: list[PlannedPass] = field(default_factory=list)  # every valid pass, in declaration order
    aovs: list[AOVOutput] = field(default_factory=list)
    live: list[PlannedPass] = field(default_factory=list)  # after scene culling (in execution order once scheduled)
    passes: list[PlannedPass] = field(default_factory=list)  # what will run, as each phase leaves it
    versions: dict[str, PassVersions] = field(default_factory=dict)
    culled: list[CulledPass] = field(default_factory=list)
    never_written: frozenset[str] = frozenset()  # what passes repeated 0 times would have written
    dropped: dict[str, list[str]] = field(default_factory=dict)
    light_views: list[tuple[int, int]] = field(default_factory=list)
    final_barriers: list[str] = field(default_factory=list)
    unallocated: dict[str, str] = field(default_factory=dict)
    slots: list[Slot] = field(default_factory=list)
    declared_resources: dict[str, PlannedResource] = field(default_factory=dict)
    attachment_peak: tuple[int, int] = (0, 0)
    attachment_floor: tuple[int, int] = (0, 0)
    jitter: list[tuple[float, float]] = field(default_factory=list)
    once_key: str | None = None
    once_uncached: str | None = None

    @property
    def outputs(self) -> set[str]:
        """The final image's texture and every requested AOV's."""
        return {self.ev.lp.model.outputs.color, *(a.texture for a in self.aovs)}

    @property
    def readback(self) -> set[str]:
        """What is read back at the end of the frame (an AOV given a constant is not)."""
        return {self.ev.lp.model.outputs.color, *(a.texture for a in self.aovs if a.constant is None)}


@dataclass(frozen=True)
class Phase:
    number: int
    name: str
    module: str  # the module that does the phase's work (its docstring names it as ``Phase <number>``)
    summary: str
    run: Callable[[CompileState], CompileState]
    lint_only: bool = False


def _declare(s: CompileState) -> CompileState:
    resources = declare_resources(s.ev, s.size)
    whens = parse_whens(s.ev)
    passes = declare_passes(s.ev, resources)
    aovs = declare_outputs(s.ev, resources, s.requested, s.lint)
    jitter = declare_jitter(s.ev)
    s.ev.diags.raise_errors()
    resources = persist_once_outputs(passes, resources)
    check_once_inputs(passes, resources, s.ev.diags)
    return replace(s, resources=resources, declared_resources=resources, whens=whens, declared=passes, aovs=aovs,
                   jitter=jitter)


def _cull_scene(s: CompileState) -> CompileState:
    live, culled = cull_by_scene(s.declared, s.whens, s.ev.env.scene, s.ev.diags)
    return replace(s, live=unbind_conditional(live, s.ev), culled=culled)


def _schedule(s: CompileState) -> CompileState:
    order = schedule(s.live, s.resources, s.ev.diags)
    s.ev.diags.raise_errors()
    assert order is not None
    return replace(s, live=order, passes=order, versions=resource_versions(order, s.resources))


def _handed_on(s: CompileState, passes: list[PlannedPass]) -> set[str]:
    """What the frame hands on: the outputs, each history one of ``passes`` reads as @prev (next frame
    reads this one's: its writer keeps the pass, and the attachment, that nothing later in the frame reads),
    and the carried buffers (a pass that only leaves one ready for the next frame is kept for it)."""
    return s.outputs | {r.history_of for r in s.resources.values() if r.history_of is not None
                        and any(r.name in p.reads() for p in passes)} | {n for n, r in s.resources.items() if r.carried}


def _cull_outputs(s: CompileState) -> CompileState:
    outputs = {v for o in _handed_on(s, s.passes) if o in s.resources for v in s.resources[o].subresources}
    kept, by_outputs = cull_by_outputs(s.passes, s.versions, outputs)
    warn_culled_last_copies(s.passes, kept, s.versions, s.ev.diags)
    never, never_written = cull_zero_repeats(s.ev)
    return replace(s, passes=kept, culled=never + s.culled + by_outputs, never_written=frozenset(never_written))


def _repair(s: CompileState) -> CompileState:
    kept = repair_inputs(s.passes, s.declared, s.live, s.resources, s.culled, s.ev.diags, set(s.never_written))
    aovs = check_output_producers(kept, s.ev.lp.model.outputs.color, s.aovs, s.resources, s.ev)
    s.ev.diags.raise_errors()
    s = replace(s, aovs=aovs)
    kept, dropped = drop_unread_attachments(kept, _handed_on(s, kept))
    kept = clear_readback(kept, s.readback)
    return replace(s, passes=kept, dropped=dropped, versions={p.name: s.versions[p.name].restricted(p, s.resources) for p in kept})


def _defines(s: CompileState) -> CompileState:
    return replace(s, passes=[with_defines(p, i, s.resources) for i, p in enumerate(s.passes)])


def _stores(s: CompileState) -> CompileState:
    check_stores(s.passes, s.outputs, s.ev.diags)
    return s


def _light_views(s: CompileState) -> CompileState:
    passes, views = assign_light_views(s.passes, s.ev)
    return replace(s, passes=passes, light_views=views)


def _barriers(s: CompileState) -> CompileState:
    passes, final = assign_barriers(s.passes, s.readback, s.resources)
    return replace(s, passes=passes, final_barriers=final)


def _memory(s: CompileState) -> CompileState:
    resources, unallocated = allocate(s.passes, s.declared, s.resources, s.readback, s.dropped)
    check_array_layers(resources, s.ev.diags)
    resources, slots = assign_slots(s.passes, lifetimes(s.passes, resources))
    return replace(s, resources=with_generated_data(resources), unallocated=unallocated, slots=slots,
                   attachment_peak=most_live(s.passes, resources, in_place_reuse=False),
                   attachment_floor=most_live(s.passes, resources, in_place_reuse=True))


def _lint(s: CompileState) -> CompileState:
    lint_checks(s.ev.lp, s.passes, s.declared, s.declared_resources, s.ev.env.params, s.ev.diags)
    return s


def _sources(s: CompileState) -> CompileState:
    return replace(s, passes=[with_sources(s.ev.lp, p, s.declared_resources, s.ev.diags) for p in s.passes])


def _once_key(s: CompileState) -> CompileState:
    env = s.ev.env.scene_data.environment if s.ev.env.scene_data is not None else None
    key, why = once_cache_key(s.passes, s.resources, env.fingerprint() if env is not None else None)
    return replace(s, once_key=key, once_uncached=why)


def _scene_checks(s: CompileState) -> CompileState:
    check_length_scale(s.ev, s.passes, s.ev.diags)
    check_depth_precision(s.ev, s.ev.diags)
    return s


PHASES: tuple[Phase, ...] = (
    Phase(1, "declare", "rgraph.compiler.declare_passes",
          "resources, passes (reflection) and outputs, checked against each other", _declare),
    Phase(2, "cull by scene", "rgraph.compiler.cull",
          "passes whose when: is false, samplers whose when: is false", _cull_scene),
    Phase(3, "schedule", "rgraph.compiler.schedule",
          "the order (or the cycle) and the resource version every read sees", _schedule),
    Phase(4, "cull by outputs", "rgraph.compiler.cull",
          "passes that make no version an output needs; passes repeated 0 times", _cull_outputs),
    Phase(5, "repair", "rgraph.compiler.repair",
          "inputs of culled producers unbound or reported, loads promoted, unread attachments "
          "dropped, read-back targets cleared", _repair),
    Phase(6, "defines", "rgraph.compiler.programs",
          "HAS_<BINDING>, component counts and the contract's defines per pass", _defines),
    Phase(7, "stores", "rgraph.compiler.hazards",
          "a dont_care store of something read later", _stores),
    Phase(8, "light views", "rgraph.compiler.light_views",
          "the light cameras of the passes that run, as the Frame block lists them", _light_views),
    Phase(9, "barriers", "rgraph.compiler.hazards",
          "the memory barriers each pass needs, and before read-back", _barriers),
    Phase(10, "memory", "rgraph.compiler.memory",
          "what is allocated, lifetimes, aliasing slots, peak and floor, generated data", _memory),
    Phase(11, "lint", "rgraph.compiler.lint",
          "declared barriers, depth setups that do nothing, unused declarations", _lint, lint_only=True),
    Phase(12, "sources", "rgraph.compiler.programs",
          "shaders preprocessed, their samplers, images and outputs held against the bindings", _sources),
    Phase(13, "scene checks", "rgraph.compiler.scene_checks",
          "warnings: lengths out of scale with the scene, depth precision", _scene_checks),
    Phase(14, "once key", "rgraph.compiler.once",
          "what the once-passes' results depend on, hashed: the key of their cached results", _once_key),
)

def run_phases(state: CompileState) -> CompileState:
    """Every phase in order (``lint`` only when linting), each one's errors raised at its end."""
    for phase in PHASES:
        if phase.lint_only and not state.lint:
            continue
        state = phase.run(state)
        state.ev.diags.raise_errors()
    return state
