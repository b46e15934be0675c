"""Benchmark suites: many ``rgraph bench`` runs from one YAML file, one JSON and one Markdown table.

A user with a GPU reproduces every number in docs/performance.md with one command::

    rgraph bench --suite gpu --json results.json --markdown results.md
"""

from __future__ import annotations

from typing import Any

from pydantic import Field

from ..core.limits import MAX_BENCH_FRAMES
from ..lang.builtins import display_path
from ..lang.model import Strict
from ..lang.validate import validate_tree
from ..lang.yaml_tree import load_yaml
from .bench import run_bench

__all__ = ["Suite", "SuiteRun", "load_suite", "run_suite", "suite_markdown"]


class SuiteRun(Strict):
    name: str
    pipeline: str
    scene: str
    size: str = "1920x1080"
    set: list[str] = Field(default_factory=list)
    frames: int | None = Field(default=None, ge=1, le=MAX_BENCH_FRAMES)
    warmup: int | None = Field(default=None, ge=0, le=MAX_BENCH_FRAMES)


class Suite(Strict):
    description: str = ""
    frames: int = Field(default=100, ge=1, le=MAX_BENCH_FRAMES)
    warmup: int = Field(default=10, ge=0, le=MAX_BENCH_FRAMES)
    warmup_seconds: float = Field(default=0.5, ge=0, le=60, description="warm up at least this long per run")
    runs: list[SuiteRun] = Field(min_length=1)


def load_suite(path: str) -> Suite:
    """A suite file, or a built-in suite by name (``gpu``: every GPU number of the docs)."""
    from ..lang.builtins import BUILTIN_SUITES, builtin_or_file

    p = builtin_or_file(path, BUILTIN_SUITES, "suite")
    return validate_tree(Suite, load_yaml(p, display_path(p)), display_path(p))


def run_suite(suite: Suite, progress: Any = None) -> list[dict[str, Any]]:
    from ..core.sizes import parse_size

    results = []
    for i, run in enumerate(suite.runs):
        if progress is not None:
            progress(i, len(suite.runs), run.name)
        r = run_bench(run.pipeline, run.scene, parse_size(run.size), run.set, run.frames or suite.frames,
                      suite.warmup if run.warmup is None else run.warmup, warmup_seconds=suite.warmup_seconds)
        r["name"] = run.name
        r["set"] = list(run.set)
        results.append(r)
    return results


def suite_markdown(results: list[dict[str, Any]]) -> str:
    """One row per pass of every run: the median and spread of its GPU time."""
    lines = ["| run | size | pass | kind | GPU ms median | min | max | overdraw |",
             "| --- | --- | --- | --- | ---: | ---: | ---: | ---: |"]
    for r in results:
        w, h = r["size"]
        for p in r["passes"]:
            g = p["gpu_ms"]
            od = f"{p['overdraw']:.3f}" if p.get("overdraw") else ""
            lines.append(f"| {r['name']} | {w}x{h} | {p['name']} | {p['kind']} | {g['median']:.3f} | {g['min']:.3f} "
                         f"| {g['max']:.3f} | {od} |")
        f, c = r["frame_gpu_ms"], r["frame_cpu_ms"]
        lines.append(f"| {r['name']} | {w}x{h} | **frame (GPU sum)** | | **{f['median']:.3f}** | {f['min']:.3f} | {f['max']:.3f} | |")
        lines.append(f"| {r['name']} | {w}x{h} | frame CPU (submit) | | {c['median']:.3f} | {c['min']:.3f} | {c['max']:.3f} | |")
    dev = results[0]["device"] if results else {}
    lines.append("")
    lines.append(f"Device: {dev.get('renderer')} ({dev.get('version')}); {results[0]['date'] if results else ''}.")
    return "\n".join(lines)
