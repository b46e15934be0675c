"""What a live viewer changes on a running executor without rebuilding it: the system ``Frame`` block
(camera and lights: the same buffers rewritten, nothing allocated) and the passes' uniform values."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..compiler.plan import Plan
from .executor import Executor
from .programs import set_uniform

__all__ = ["write_frame_block", "set_plan_uniforms"]


def _frame_buffers(ex: Executor) -> list[Any]:
    """The system Frame block every pass binds, and any ``generator: frame`` buffers the pipeline declares."""
    bufs = [ex._gpu.geometry.frame]
    bufs += [ex.buffers[n] for n, r in ex.plan.resources.items() if r.generator == "frame" and n in ex.buffers]
    return bufs


def write_frame_block(ex: Executor, block: np.ndarray) -> None:
    """Overwrite the Frame block (``rgraph.scene.gpu_blocks.frame_block``'s bytes) in place."""
    data = np.ascontiguousarray(block, np.float32).tobytes()
    for b in _frame_buffers(ex):
        b.write(data)


def set_plan_uniforms(ex: Executor, plan: Plan) -> None:
    """Set ``plan``'s uniform values on the executor's programs; ``plan`` must differ from the executor's
    only in uniform values (same passes in the same order), which the caller checks."""
    for step, p in zip(ex._steps, plan.passes):
        for name, value in p.uniforms.items():
            set_uniform(step.pass_.prog, name, value, ex.lp, p)
    ex.plan = plan
