"""Visibility buffer against the hardware raster path (issue 22): their G-buffer ("raster part") GPU
time per scene and resolution, the whole frame of each, in one process and one run.

    python benchmarks/vis_study.py --scenes default,many_objects,benchmarks/scenes/dense_1m.yaml \
        --sizes 960x540,1920x1080,3840x2160 --frames 100 --warmup 10 --json vis.json --markdown vis.md --plot vis.png

The raster part of the hardware path is its depth pre-pass and G-buffer passes; of the visibility path,
every ``vis_*`` pass (clear, rasterisers, resolve). Both run ``pipelines/visibility.yaml`` (``gbuffer.path``
picks one), whose raster path is ``full`` exactly; ``full.yaml`` itself is timed once per scene beside them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rgraph.core.sizes import parse_size  # noqa: E402
from rgraph.renderer import Renderer  # noqa: E402
from rgraph.studies.bench import run_bench  # noqa: E402

RASTER = ("depth_prepass", "gbuffer_lambert", "gbuffer_pbr")


def _scene(name: str) -> str:
    p = Path(name)
    return str(p if p.suffix else ROOT / "scenes" / f"{name}.yaml")


def raster_part(r: dict[str, Any]) -> float:
    return sum(p["gpu_ms"]["median"] for p in r["passes"] if p["name"] in RASTER or p["name"].startswith("vis_"))


def measure(scenes: list[str], sizes: list[tuple[int, int]], frames: int, warmup: int,
            extra: list[str]) -> list[dict[str, Any]]:
    rows = []
    for scene in scenes:
        for size in sizes:
            with Renderer(size) as renderer:
                for path, pipe, sets in (("raster", "visibility", ["gbuffer.path=raster"]),
                                         ("visibility", "visibility", ["gbuffer.path=visibility"]),
                                         ("full.yaml", "full", [])):
                    r = run_bench(pipe, _scene(scene), size, [*sets, *extra], frames=frames, warmup=warmup,
                                  warmup_seconds=0.5, renderer=renderer)
                    row = {"scene": Path(scene).stem, "size": list(size), "path": path, "triangles": r["triangles"],
                           "raster_part_ms": raster_part(r), "frame_gpu_ms": r["frame_gpu_ms"]["median"],
                           "frame_wall_ms": r["frame_wall_ms"]["median"], "renderer": r["device"]["renderer"],
                           "passes": {p["name"]: p["gpu_ms"]["median"] for p in r["passes"]}}
                    rows.append(row)
                    print(f"{row['scene']:>14} {size[0]}x{size[1]} {path:>10}: raster part {row['raster_part_ms']:.3f} ms, "
                          f"frame {row['frame_gpu_ms']:.3f} ms", file=sys.stderr, flush=True)
    return rows


def markdown(rows: list[dict[str, Any]]) -> str:
    out = ["| scene | triangles | size | raster part: hardware ms | visibility ms | ratio | frame GPU: full ms | visibility ms "
           "| frame wall: full ms | visibility ms |",
           "| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    keyed = {(r["scene"], tuple(r["size"]), r["path"]): r for r in rows}
    for (scene, size, path), r in keyed.items():
        if path != "raster":
            continue
        v, f = keyed[(scene, size, "visibility")], keyed[(scene, size, "full.yaml")]
        ratio = r["raster_part_ms"] / v["raster_part_ms"] if v["raster_part_ms"] > 0 else float("nan")
        out.append(f"| {scene} | {r['triangles']:,} | {size[0]}x{size[1]} | {r['raster_part_ms']:.3f} | "
                   f"{v['raster_part_ms']:.3f} | {ratio:.2f}x | {f['frame_gpu_ms']:.3f} | {v['frame_gpu_ms']:.3f} | "
                   f"{f['frame_wall_ms']:.3f} | {v['frame_wall_ms']:.3f} |")
    renderers = sorted({r["renderer"] for r in rows})
    out += ["", f"GPU time (timer queries), median; {', '.join(renderers)}. Ratio > 1: the visibility path is faster. "
            "On llvmpipe the timer queries do not see compute passes (they read ~0): compare the frame wall times there."]
    return "\n".join(out)


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for scene in dict.fromkeys(r["scene"] for r in rows):
        for kind, style in (("raster", "-o"), ("visibility", "--s")):
            pts = sorted((r["size"][0] * r["size"][1] / 1e6, r["raster_part_ms"]) for r in rows
                         if r["scene"] == scene and r["path"] == kind)
            tri = next(r["triangles"] for r in rows if r["scene"] == scene)
            ax.plot(*zip(*pts), style, label=f"{scene} ({tri:,} tris) {kind}")
    ax.set_xlabel("megapixels")
    ax.set_ylabel("G-buffer (raster part) GPU ms")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(rows[0]["renderer"] if rows else "")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="default,many_objects,benchmarks/scenes/dense_1m.yaml")
    ap.add_argument("--sizes", default="1920x1080")
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--warmup", type=int, default=10)
    ap.add_argument("--set", action="append", default=[], help="extra overrides for every run")
    ap.add_argument("--json", type=Path)
    ap.add_argument("--markdown", type=Path)
    ap.add_argument("--plot", type=Path)
    a = ap.parse_args()
    rows = measure(a.scenes.split(","), [parse_size(s) for s in a.sizes.split(",")], a.frames, a.warmup, a.set)
    text = markdown(rows)
    print(text)
    if a.json:
        a.json.write_text(json.dumps(rows, indent=2))
    if a.markdown:
        a.markdown.write_text(text + "\n")
    if a.plot:
        plot(rows, a.plot)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
