"""Markdown tables from what benchmarks/gpu_all.sh brings back (its $OUT/results/ folder).

    python benchmarks/gpu_tables.py RESULTS_DIR > tables.md

One table of every `rgraph bench` run (frame GPU median and each pass's median, once-per-plan costs
apart), one of the raster steps' A/B (pre-pass, G-buffers, frame per source tree), one of the viewer
reports. It reads the JSON the tools wrote; it measures nothing itself.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any


def _median(stats: dict[str, Any] | None) -> str:
    return "-" if not stats else f"{stats['median']:.3f}"


def _label(d: dict[str, Any]) -> str:
    return f"`{Path(d['pipeline']).stem}` on `{Path(d['scene']).stem}`"


def bench_table(files: list[Path]) -> list[str]:
    """Each bench: triangles, frame GPU ms (median), the passes' medians, once-per-plan costs."""
    rows = ["| run | triangles | frame GPU ms | passes (GPU ms, median) | once per plan (ms) |",
            "| --- | ---: | ---: | --- | --- |"]
    for f in files:
        d = json.loads(f.read_text())
        passes = ", ".join(f"{p['name']} {_median(p['gpu_ms'])}" for p in d["passes"])
        once = ", ".join(f"{k} {v:.3f}" for k, v in d.get("once_gpu_ms", {}).items()) or "-"
        rows.append(f"| {_label(d)} | {d['triangles']:,} | {_median(d['frame_gpu_ms'])} | {passes} | {once} |")
    return rows


def ab_table(files: list[Path]) -> list[str]:
    """The raster steps' A/B: per scene, the depth pre-pass, G-buffer passes and frame from each tree."""
    rows = ["| scene | tree | depth_prepass | G-buffer passes | frame GPU ms |", "| --- | --- | ---: | ---: | ---: |"]
    for f in files:
        d = json.loads(f.read_text())
        by = {p["name"]: p["gpu_ms"]["median"] for p in d["passes"]}
        gbuf = sum(v for k, v in by.items() if k.startswith("gbuffer_"))
        tree = f.stem.split("_")[1]  # ab_<tree>_<scene>: base, positions, or this tree's folder name
        pre = by.get("depth_prepass")
        pre_ms = "-" if pre is None else f"{pre:.3f}"
        rows.append(f"| {Path(d['scene']).stem} | {tree} | {pre_ms} | {gbuf:.3f} | {_median(d['frame_gpu_ms'])} |")
    return rows


def view_table(files: list[Path]) -> list[str]:
    """The viewer off screen: frame time, fps, its own CPU overhead, UI build, latency."""
    rows = ["| report | size | frames | frame ms (median / p95) | fps | overhead CPU ms (median / p95) | UI ms | input→display ms |",
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for f in files:
        d = json.loads(f.read_text())
        lat = d.get("latency") or {}
        latency = f"{lat['median_ms']:.2f}" if "median_ms" in lat else "-"
        rows.append(f"| {f.stem} | {d['size'][0]}×{d['size'][1]} | {d['frames']} | {d['frame']['median_ms']:.2f} / "
                    f"{d['frame']['p95_ms']:.2f} | {d['fps']:.1f} | {d['overhead_cpu']['median_ms']:.3f} / "
                    f"{d['overhead_cpu']['p95_ms']:.3f} | {d['ui_build']['median_ms']:.3f} | {latency} |")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", type=Path)
    a = ap.parse_args()
    r: Path = a.results
    for title, table in (("bench", bench_table(sorted(r.glob("bench_*.json")))),
                         ("raster steps A/B", ab_table(sorted(r.glob("ab_*.json")))),
                         ("viewer off screen", view_table(sorted(r.glob("view_*.json"))))):
        print(f"### {title}\n")
        print("\n".join(table) + "\n")


if __name__ == "__main__":
    main()
