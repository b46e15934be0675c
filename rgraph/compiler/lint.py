"""Phase 11, lint: the lint-only checks of ``rgraph lint`` (``compile_plan(..., lint=True)``).

They judge what is legal but probably wrong: declared barriers against the derived ones, depth setups
that do nothing, declarations nothing uses.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ..lang.loader import LoadedPipeline
from .context import Diagnostics
from .hazards import incoherent_writer
from .plan import PlannedPass, PlannedResource

__all__ = ["lint_checks", "all_strings"]


def lint_checks(lp: LoadedPipeline, final: list[PlannedPass], declared: list[PlannedPass],
                resources: dict[str, PlannedResource], params: dict[str, Any], diags: Diagnostics) -> None:
    _check_barriers(lp, final, diags)
    _check_depth(final, diags)
    _check_unused(lp, declared, resources, params, diags)


def _check_barriers(lp: LoadedPipeline, final: list[PlannedPass], diags: Diagnostics) -> None:
    for p in final:
        declared = p.declared_barriers
        if declared is None and not lp.model.strict_barriers:
            continue
        need, have = set(p.barriers), set(declared or [])
        where = lp.loc("passes", p.key, "barriers") if declared is not None else p.loc
        for b in sorted(need - have):
            diags.error(where, f"pass {p.name!r} needs a {b} barrier (after {incoherent_writer(final, p, b)})", "missing-barrier")
        for b in sorted(have - need):
            diags.warn(where, f"pass {p.name!r} declares a {b} barrier that nothing requires", "redundant-barrier")


def _check_depth(final: list[PlannedPass], diags: Diagnostics) -> None:
    for p in final:
        d = p.depth
        if d is None:
            continue
        if d.load == "clear" and not d.test and not d.write:
            if not [q for q in final[p.index + 1:] if d.resource in q.reads()]:
                diags.warn(d.loc, f"depth {d.resource!r} is cleared but never tested or written", "depth-clear-unused")
        if d.load == "clear" and d.test and not d.write:
            diags.warn(d.loc, f"pass {p.name!r} tests against a freshly cleared depth it does not write", "depth-test-cleared")


def _check_unused(lp: LoadedPipeline, declared: list[PlannedPass], resources: dict[str, PlannedResource],
                  params: dict[str, Any], diags: Diagnostics) -> None:
    model = lp.model
    used = ({r for p in declared for r, _ in p.accesses()} | {model.outputs.color}
            | {a.texture for a in model.outputs.aovs.values()}
            | {t.target for p in model.passes.values() for t in getattr(p, "color", ())})  # attached, even if dropped
    for n in resources:
        if n not in used:
            diags.warn(lp.loc("resources", n, key=True), f"resource {n!r} is declared but never used", "unused-resource")
    text = " ".join(all_strings(lp.tree))
    for n in params:
        if n not in text:
            diags.warn(lp.loc("params", n, key=True), f"param {n!r} is never used", "unused-param")


def all_strings(tree: Any) -> Iterator[str]:
    """Every string in a YAML tree but its params and descriptions: what names a param where it is used."""
    if isinstance(tree, dict):
        for k, v in tree.items():
            if k in ("params", "description"):  # a param named in prose is not a param used
                continue
            yield from all_strings(v)
    elif isinstance(tree, list):
        for v in tree:
            yield from all_strings(v)
    elif isinstance(tree, str):
        yield tree
