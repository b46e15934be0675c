"""``rgraph tradeoff --ray ADDRESS`` (or ``--workers N``): a study's configurations fan out over the batch
workers (:class:`~rgraph.batch.pool.RayPool`), each timed in one worker on one device.

Times from different device models do not belong in one Pareto plot: the workers are pinned to one device
class (the most common among them; workers on others are let go), every row records the device that timed it,
and the study refuses a table that mixes models all the same.
"""

from __future__ import annotations

import collections
import contextlib
from collections.abc import Callable, Sequence
from typing import Any

from ..core.errors import Diagnostic, ExecutionError, Loc, RGraphError, UsageError
from ..studies.configs import ConfigRender
from .pool import MAX_WORKERS, RayPool

__all__ = ["RayConfigs", "fan_out"]


class RayConfigs:
    """A :data:`~rgraph.studies.configs.RenderMany` on Ray actors; use as a context manager."""

    def __init__(self, workers: int | None, address: str | None, allow_paths: Sequence[str] = (),
                 echo: Callable[[str], None] | None = None) -> None:
        if workers is not None and not 1 <= workers <= MAX_WORKERS:
            raise UsageError.at(Loc("--workers", 1, 1), f"--workers must be 1..{MAX_WORKERS}, got {workers}", "bad-count")
        self.pool = RayPool(workers, address, allow_paths, "rgraph tradeoff on Ray workers (--workers, --ray)")
        try:
            infos = self.pool.infos()
            counts = collections.Counter(i.device for i in infos)
            self.device = counts.most_common(1)[0][0]
            for slot, info in zip(self.pool.slots, infos):
                if info.device != self.device:
                    self.pool.ray.kill(slot.actor, no_restart=True)
                    slot.dead = True
            if echo is not None and len(counts) > 1:
                echo(f"tradeoff: timing on {counts[self.device]} workers of {self.device}; left out: "
                     + ", ".join(f"{n} of {d}" for d, n in counts.items() if d != self.device))
        except BaseException:
            self.pool.close()
            raise

    def __call__(self, specs: list[ConfigRender], done: Callable[[int], None]) -> list[dict[str, Any]]:
        index = {id(s): i for i, s in enumerate(specs)}
        out: list[dict[str, Any] | None] = [None] * len(specs)

        def on_done(spec: ConfigRender, result: Any, attempts: int) -> None:
            i = index[id(spec)]
            out[i] = result
            done(i)

        def lost(spec: ConfigRender, why: str) -> dict[str, Any]:
            return {"error": [Diagnostic(Loc(spec.pipeline), "error", f"configuration {', '.join(spec.overrides)}: {why}",
                                         "worker-lost")]}

        self.pool.map(specs, "render_config", lambda s: str(index[id(s)]), lambda s: repr((s.pipeline, s.overrides)),
                      on_done, lost)
        errors = [d for r in out if r is not None and "error" in r for d in r["error"]]
        if errors:
            raise RGraphError(list(dict.fromkeys(errors)))
        if any(r is None for r in out):
            raise ExecutionError.at(Loc("--ray", 1, 1), "some configurations came back from no worker", "worker-lost")
        return [r for r in out if r is not None]

    def close(self) -> None:
        self.pool.close()

    def __enter__(self) -> RayConfigs:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def fan_out(workers: int | None, address: str | None, allow_paths: Sequence[str] = (),
            echo: Callable[[str], None] | None = None) -> contextlib.AbstractContextManager[RayConfigs | None]:
    """``tradeoff --workers N / --ray ADDRESS``: Ray workers for the configurations; neither: None (they render here)."""
    if address is None and workers is None:
        return contextlib.nullcontext(None)
    return RayConfigs(workers, address, allow_paths, echo)
