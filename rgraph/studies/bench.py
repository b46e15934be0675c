"""``rgraph bench``: per-pass GPU time from timer queries, fragments and overdraw, frame CPU time."""

from __future__ import annotations

import datetime
import platform
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from ..core.pass_kinds import pass_kind
from ..renderer import Frame, Renderer, RenderJob

__all__ = ["run_bench", "bench_table", "stats"]


def stats(values: np.ndarray) -> dict[str, float]:
    return {"median": float(np.median(values)), "min": float(values.min()), "max": float(values.max()),
            "mean": float(values.mean())}


def run_bench(pipeline: str, scene: str, size: tuple[int, int], overrides: Sequence[str] = (), frames: int = 50,
              warmup: int = 5, job: RenderJob | None = None, capture: bool = False, warmup_seconds: float = 0.0,
              renderer: Renderer | None = None, flush_each_pass: bool = False) -> dict[str, Any]:
    """Run ``warmup`` + ``frames`` frames; every array is allocated before the first timed frame.

    Warm-up lasts ``warmup`` frames and at least ``warmup_seconds``: a GPU that sat idle (while a
    reference was ray traced on the CPU, say) clocks down, and a few millisecond-frames are not enough
    to bring it back — the first tradeoff runs measured doubled frame times in some rows for that.
    With ``capture`` the last frame comes back too (under ``"outputs"``, a :class:`~rgraph.Frame`), from
    the same run. A ``renderer`` keeps its executor for the next run; without one everything is released.
    ``flush_each_pass``: a glFlush after each pass (:attr:`rgraph.gl.executor.Executor.flush_each_pass`).
    """
    from ..gl.context import gl_context

    r = renderer or Renderer(size, cache=False)  # once-passes run, so they are measured
    try:
        job = job or r.prepare(pipeline, scene, size=size, set=list(overrides))
        ex = r.executor(job)
        ex.flush_each_pass = flush_each_pass
        names = ex.pass_names
        fresh = ex.frames_run == 0  # a reused executor ran its once-passes already
        first = np.zeros(len(names))
        gpu, samples, cpu, wall, done = _time_frames(ex, len(names), frames, warmup, warmup_seconds, first)
        covered = _covered_pixels(ex)
        outputs = Frame(ex.outputs(), job, ex.timings()) if capture else None
    finally:
        if renderer is None:
            r.close()
    ctx = gl_context()
    plan = job.plan
    passes = _pass_entries(plan, names, gpu, samples, covered)
    frame_gpu = gpu.sum(axis=1)
    return {
        "pipeline": plan.path, "scene": job.scene.path, "size": list(size), "frames": frames, "warmup": warmup,
        "flush_each_pass": flush_each_pass, "params": plan.params, "culled": [c.name for c in plan.culled],
        "device": {"renderer": ctx.info.get("GL_RENDERER"), "vendor": ctx.info.get("GL_VENDOR"),
                   "version": ctx.info.get("GL_VERSION"), "host": platform.node()},
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "objects": len(job.scene.objects), "triangles": job.scene.triangle_count,
        "passes": passes,
        "frame_gpu_ms": stats(frame_gpu),
        "frame_cpu_ms": stats(cpu),
        "frame_wall_ms": stats(wall),
        "warmup_frames": done,
        # what the once-passes (precomputation) cost, on the first frame: not part of the frame time
        "once_gpu_ms": ({n: float(first[i]) for i, (n, p) in enumerate(zip(names, plan.passes)) if p.once}
                        if fresh else None),
        **({"outputs": outputs} if capture else {}),
    }


def _time_frames(ex: Any, n: int, frames: int, warmup: int, warmup_seconds: float,
                 first: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """(GPU ms per frame and pass, samples per frame and pass, CPU ms, wall ms per frame, warm-up frames);
    ``first`` receives the first warm-up frame's pass times (the only frame ``once`` passes run in)."""
    gpu = np.zeros((frames, n))
    samples = np.zeros((frames, n))
    cpu = np.zeros(frames)
    wall = np.zeros(frames)
    started, done = time.perf_counter(), 0
    # at least one: a context's first frame compiles, and its first timer query may read nothing
    while done < max(warmup, 1) or time.perf_counter() - started < warmup_seconds:
        ex.run_frame()
        ex.timings_into(gpu[0])
        if done == 0 and first is not None:
            first[:] = gpu[0]
        done += 1
    for f in range(frames):
        t0 = time.perf_counter()
        ex.run_frame()
        t1 = time.perf_counter()
        ex.timings_into(gpu[f], samples[f])  # waits for the GPU
        t2 = time.perf_counter()
        cpu[f] = (t1 - t0) * 1e3
        wall[f] = (t2 - t0) * 1e3
    ex.check()
    return gpu, samples, cpu, wall, done


def _pass_entries(plan: Any, names: list[str], gpu: np.ndarray, samples: np.ndarray,
                  covered: dict[str, int]) -> list[dict[str, Any]]:
    """Per pass: GPU ms statistics; for scene draws fragments, covered pixels and overdraw too."""
    passes = []
    for i, name in enumerate(names):
        p = plan.passes[i]
        entry: dict[str, Any] = {"name": name, "kind": p.kind, "gpu_ms": stats(gpu[:, i]), "once": p.once}
        if p.spec.draws_scene:
            frag = float(np.median(samples[:, i]))
            cov = covered.get(name)
            entry.update(fragments=frag, covered_pixels=cov, overdraw=(frag / cov) if cov else None)
        passes.append(entry)
    return passes


def _covered_pixels(ex: Any) -> dict[str, int]:
    """Pixels where a scene draw's depth target holds geometry (depth below its clear value)."""
    out: dict[str, int] = {}
    cache: dict[str, int] = {}
    for p in ex.plan.passes:
        if not p.spec.draws_scene or p.depth is None:
            continue
        r = p.depth.resource
        if r not in cache:
            d = ex.read_texture(r)[..., 0]
            cache[r] = int((d < 1.0).sum())
        out[p.name] = cache[r]
    return out


def bench_table(result: dict[str, Any]) -> str:
    from rich.console import Console
    from rich.table import Table

    w, h = result["size"]
    t = Table(title=f"{result['pipeline']} on {result['scene']} at {w}x{h}, {result['frames']} frames "
                    f"({result['device']['renderer']})")
    for col in ("pass", "kind", "GPU ms median", "min", "max", "fragments", "overdraw"):
        t.add_column(col, justify="left" if col in ("pass", "kind") else "right")
    for p in result["passes"]:
        if p.get("once"):  # it ran on the first frame only: its time is on the line below, not a 0.000 row
            t.add_row(p["name"], p["kind"], "once", "", "", "", "")
            continue
        g = p["gpu_ms"]
        frag = f"{p['fragments']:.0f}" if "fragments" in p else ""
        od = f"{p['overdraw']:.3f}" if p.get("overdraw") else ""
        t.add_row(p["name"], p["kind"], f"{g['median']:.3f}", f"{g['min']:.3f}", f"{g['max']:.3f}", frag, od)
    fg, fc, fw = result["frame_gpu_ms"], result["frame_cpu_ms"], result["frame_wall_ms"]
    t.add_row("frame (GPU sum)", "", f"{fg['median']:.3f}", f"{fg['min']:.3f}", f"{fg['max']:.3f}", "", "", end_section=True)
    t.add_row("frame CPU (submit)", "", f"{fc['median']:.3f}", f"{fc['min']:.3f}", f"{fc['max']:.3f}", "", "")
    t.add_row("frame wall (to GPU idle)", "", f"{fw['median']:.3f}", f"{fw['min']:.3f}", f"{fw['max']:.3f}", "", "")
    console = Console(width=140, record=True, file=open("/dev/null", "w"))
    console.print(t)
    text = console.export_text()
    if result.get("once_gpu_ms"):
        once = ", ".join(f"{n} {ms:.3f} ms" for n, ms in result["once_gpu_ms"].items())
        text += f"once, on the first frame only (not in the frame time): {once}\n"
    if result["culled"]:
        text += f"culled: {', '.join(result['culled'])}\n"
    if "llvmpipe" in str(result["device"]["renderer"]) and any(pass_kind(p["kind"]).dispatch for p in result["passes"]):
        text += ("llvmpipe: its timer queries read ~0 for most compute passes; "
                 "compare frame wall times there, GPU times on a GPU\n")
    return text.rstrip()
