"""``rgraph tune``: each tunable param of a pipeline (``tune: true``) timed at each of its values on this
device, the others at their defaults, and the result filed in the device profile the compiler reads
(:mod:`rgraph.core.device_profile`). Run once per device; ``plan`` then says which value it picked and why.
"""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from ..core.device_profile import Measurement, store_measurement
from ..core.errors import Loc, UsageError
from ..renderer import Renderer
from .bench import run_bench

__all__ = ["run_tune"]


def _values(p: Any) -> list[str]:
    return [str(v) for v in p.choices] if p.type == "enum" else ["true", "false"]


def run_tune(pipeline: str, scene: str = "default", size: tuple[int, int] = (1920, 1080), frames: int = 20,
             warmup: int = 5) -> tuple[str, Path | None, list[tuple[str, Measurement]]]:
    """(device, profile file, (param, measurement) each): every tunable param's values timed (frame wall ms,
    median of ``frames`` after ``warmup``) with ``--set`` and stored for this device."""
    from ..gl.context import gl_context
    from ..gl.once_cache import device_name

    out: list[tuple[str, Measurement]] = []
    path: Path | None = None
    with Renderer(size=size, cache=False) as r:
        lp = r.pipeline(pipeline)
        tunable = {n: p for n, p in lp.model.params.items() if p.tune}
        if not tunable:
            raise UsageError.at(Loc(lp.display), "the pipeline has no tunable param (`tune: true`); nothing to "
                                "measure", "nothing-to-tune")
        device = device_name(gl_context())
        name = lp.model.name or lp.path.stem
        date = datetime.now(UTC).isoformat(timespec="seconds")
        for param, p in tunable.items():
            timings = {}
            for value in _values(p):
                job = r.prepare(lp, scene, set=[f"{param}={value}"])
                res = run_bench(name, "", size, [f"{param}={value}"], frames, warmup, job=job, renderer=r)
                # the wall time is what a frame costs everywhere (llvmpipe's compute timers read ~0)
                timings[value] = float(res["frame_wall_ms"]["median"])
            m = Measurement(timings, date, size, job.scene.path)
            path = store_measurement(device, name, param, m)
            out.append((param, m))
    return device, path, out
