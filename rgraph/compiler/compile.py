"""The compiler: a validated pipeline becomes an ordered, culled :class:`~rgraph.compiler.plan.Plan`.

:func:`compile_plan` runs the numbered phases of :data:`~rgraph.compiler.phases.PHASES` (as Falcor's
``RenderGraphCompiler::compile`` reads: resolve order, compile passes, validate, allocate) over one frozen
state, each phase in its own module, each returning new data and never changing what an earlier one
made, then assembles the plan from the last state. No GL here: the compiler is pure and runs on any
machine.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from ..core.device_profile import DeviceProfile
from ..core.errors import Diagnostic, Loc, UsageError
from ..core.sizes import DEFAULT_SIZE, MAX_TEXTURE_SIZE
from ..lang.loader import LoadedPipeline
from ..scene.data import Features, SceneData
from .context import Diagnostics, Evaluator, diag_key, environment
from .phases import CompileState, run_phases
from .plan import Plan
from .tuning import choice_overrides, tuned_choices

__all__ = ["compile_plan"]


def compile_plan(lp: LoadedPipeline, *, overrides: Sequence[str] = (), features: Features | None = None,
                 size: tuple[int, int] = DEFAULT_SIZE, aovs: Sequence[str] | Literal["all"] = (), lint: bool = False,
                 scene: SceneData | None = None, profile: DeviceProfile | None = None) -> Plan:
    """Compile a loaded pipeline for one scene, size and set of requested AOVs.

    ``scene`` gives the scene itself (its features, and the values ``scene.light.*``, ``object.*``,
    light cameras read); ``features`` alone compiles for any scene with those features.

    With ``lint=True`` every AOV is requested, scene-dependent ``when:`` conditions are assumed true,
    and the extra checks of ``rgraph lint`` (declared barriers, depth setups, unused declarations)
    run; findings that are not errors come back in ``plan.warnings``.

    ``profile`` (this device's, :mod:`rgraph.core.device_profile`) picks the tunable params the user did
    not set; ``plan.choices`` says what each became and why.
    """
    _check_output_size(size)
    diags = Diagnostics()
    choices = tuned_choices(lp, overrides, profile)
    overrides = [*choice_overrides(choices), *overrides]
    ev = Evaluator(lp, environment(lp, overrides, features, size, scene), diags)
    s = run_phases(CompileState(ev=ev, size=size, requested=aovs, lint=lint))
    return Plan(
        name=lp.model.name or lp.path.stem, path=lp.display, size=size, params=ev.env.params, passes=s.passes,
        culled=s.culled, resources=s.resources, unallocated=s.unallocated, slots=s.slots,
        color_output=lp.model.outputs.color, aovs=s.aovs, final_barriers=s.final_barriers, features=ev.env.features,
        warnings=_warnings(diags), light_views=s.light_views, versions=s.versions, jitter=s.jitter,
        once_key=s.once_key, once_uncached=s.once_uncached, choices=choices,
        declared_attachment_bytes=sum(r.nbytes for r in s.declared_resources.values() if r.is_attachment),
        attachment_peak=s.attachment_peak, attachment_floor=s.attachment_floor,
    )


def _check_output_size(size: tuple[int, int]) -> None:
    w, h = size
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("--size", 1, 1), f"output size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE}", "bad-size")


def _warnings(diags: Diagnostics) -> list[Diagnostic]:
    unique = {(d.loc, d.rule, d.message): d for d in diags.warnings}
    return sorted(unique.values(), key=diag_key)
