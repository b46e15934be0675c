"""Phase 1, declare (outputs): the final image and the AOVs asked for, checked against their textures.

What is requested here is what output culling walks back from: a pass that feeds none of it is culled.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal

from ..core.errors import Loc, UsageError
from ..core.formats import FORMATS
from ..lang.expr import suggest
from ..lang.model import AOV
from .context import Evaluator
from .declare_attachments import check_ref
from .plan import AOVOutput, PlannedResource

__all__ = ["declare_outputs"]


def declare_outputs(ev: Evaluator, resources: dict[str, PlannedResource], aovs: Sequence[str] | Literal["all"],
                    lint: bool) -> list[AOVOutput]:
    """The requested AOVs (every one for ``lint`` and ``"all"``); an unknown name is a usage error."""
    model = ev.lp.model
    check_ref(ev, resources, model.outputs.color, ev.loc("outputs", "color"), "texture")
    if lint or aovs == "all":
        requested = list(model.outputs.aovs)
    else:
        requested = list(dict.fromkeys(aovs))
        for a in requested:
            if a not in model.outputs.aovs:
                raise UsageError.at(Loc("--aov", 1, 1), f"pipeline {ev.lp.display} has no AOV {a!r}"
                                    f"{suggest(a, model.outputs.aovs)}; it has: {', '.join(model.outputs.aovs) or 'none'}",
                                    "unknown-aov")
    _check_channel_names(ev)
    out: list[AOVOutput] = []
    for a, spec in model.outputs.aovs.items():  # every AOV checked, requested or not: render agrees with lint
        if not check_ref(ev, resources, spec.texture, ev.loc("outputs", "aovs", a, "texture"), "texture"):
            continue
        comps = FORMATS[resources[spec.texture].texture_format].components
        if any("rgba".index(ch) >= comps for ch in spec.select):
            ev.diags.error(ev.loc("outputs", "aovs", a, "select"),
                           f"AOV {a!r} selects {spec.select!r} but {spec.texture!r} has {comps} component(s)", "aov-components")
        elif a in requested:
            out.append(AOVOutput(a, spec.texture, spec.select, _suffixes(spec)))
    return sorted(out, key=lambda o: requested.index(o.name))


def _suffixes(spec: AOV) -> list[str]:
    return spec.channels or (["R", "G", "B", "A"][: len(spec.select)] if len(spec.select) > 1 else [""])


def _check_channel_names(ev: Evaluator) -> None:
    """Every EXR channel name once: the final image's R, G, B, A and each AOV's ``name.suffix`` (or
    ``name`` for one component). An AOV named ``R``, or ``channels: [R, G, G]``, wrote two channels of one
    name, which readers rename or drop."""
    owner = {c: "the final image" for c in ("R", "G", "B", "A")}
    for a, spec in ev.lp.model.outputs.aovs.items():
        where = ev.loc("outputs", "aovs", a, "channels") if spec.channels else ev.loc("outputs", "aovs", a)
        suffixes = _suffixes(spec)
        if any(not s.strip() for s in spec.channels or []):
            ev.diags.error(where, f"AOV {a!r}: a channel name cannot be empty", "aov-channels")
            continue
        twice = sorted({s for s in suffixes if suffixes.count(s) > 1})
        if twice:
            ev.diags.error(where, f"AOV {a!r} names channel {twice[0]!r} twice: an EXR holds each channel name once",
                           "aov-channels")
            continue
        for name in (a if s == "" else f"{a}.{s}" for s in suffixes):
            if name in owner:
                ev.diags.error(where, f"AOV {a!r} writes channel {name!r}, which {owner[name]} writes too: an EXR "
                               "holds each channel name once", "aov-channels")
                break
            owner[name] = f"AOV {a!r}"
