"""A tradeoff study's renders as plain records (:class:`ConfigRender`) and what rendering one returns, so the
renders can run here, one by one (:func:`local_many`), or on workers elsewhere (``rgraph tradeoff --ray``).

The timing of one configuration always happens in one worker on one device; the study's table records which
device timed each row.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..renderer import Renderer

__all__ = ["ConfigRender", "Captured", "RenderMany", "render_config", "local_many"]


@dataclass(frozen=True)
class ConfigRender:
    """One configuration to render and time: plain values, so a worker elsewhere (a Ray actor) can run it."""

    pipeline: str
    scene: str
    size: tuple[int, int]
    overrides: tuple[str, ...]
    aovs: tuple[str, ...]
    frames: int
    warmup: int
    warmup_seconds: float
    image_frames: int = 0  # >0: the image is the one after exactly this many frames of a fresh sequence


@dataclass
class Captured:
    """A configuration's last frame, as the errors are measured on it (no plan, no scene: cheap to send)."""

    color: np.ndarray
    aovs: dict[str, tuple[list[str], np.ndarray]]


# renders every configuration (calling done(i) as the i-th finishes) and returns render_config's results in order
RenderMany = Callable[[list[ConfigRender], Callable[[int], None]], list[dict[str, Any]]]


def render_config(r: Renderer, spec: ConfigRender) -> dict[str, Any]:
    """Time one configuration and capture its last frame: ``run_bench``'s result, ``outputs`` a :class:`Captured`
    (a worker's own :class:`Renderer` keeps the compiled pipeline for the next configuration)."""
    res = _render(r, spec.pipeline, spec.scene, spec.size, spec.overrides, spec.aovs, spec.frames, spec.warmup,
                  spec.warmup_seconds)
    if spec.image_frames:  # a temporal pipeline's image after N frames: the timed frames' history forgotten
        r.executor(res["job"]).restart_sequence()
        res["outputs"] = r.run(res["job"], frames=spec.image_frames)
    del res["job"]
    res["outputs"] = Captured(res["outputs"].color, res["outputs"].aovs)
    return res


def local_many(r: Renderer) -> RenderMany:
    def many(specs: list[ConfigRender], done: Callable[[int], None]) -> list[dict[str, Any]]:
        out = []
        for i, spec in enumerate(specs):
            out.append(render_config(r, spec))
            done(i)
        return out

    return many


def _render(r: Renderer, pipeline: str, scene: Any, size: tuple[int, int], overrides: Sequence[str], aovs: Sequence[str],
            frames: int, warmup: int, warmup_seconds: float) -> dict[str, Any]:
    from .bench import run_bench

    job = r.prepare(pipeline, scene, size=size, set=list(overrides), aovs=list(aovs))
    res = run_bench(pipeline, "", job.plan.size, overrides, frames, warmup, job=job, capture=True,
                    warmup_seconds=warmup_seconds, renderer=r)
    res["job"] = job
    return res
