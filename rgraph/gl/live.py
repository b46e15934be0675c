"""What a live viewer changes on a running executor without rebuilding it, besides the Frame blocks
(:meth:`rgraph.gl.executor.Executor.set_scene_view`): the passes' uniform values."""

from __future__ import annotations

from ..compiler.plan import Plan
from .executor import Executor
from .programs import set_uniform

__all__ = ["set_plan_uniforms"]


def set_plan_uniforms(ex: Executor, plan: Plan) -> None:
    """Set ``plan``'s uniform values on the executor's programs; ``plan`` must differ from the executor's
    only in uniform values (same passes in the same order), which the caller checks."""
    for step, p in zip(ex._steps, plan.passes):
        for name, value in p.uniforms.items():
            set_uniform(step.pass_.prog, name, value, p)
    ex.plan = plan
