"""A/B timing on a noisy machine: several pipelines (or settings) in interleaved rounds, one process.

    python benchmarks/ab_rounds.py --scene default --size 640x360 --pass ssao A.yaml B.yaml
    python benchmarks/ab_rounds.py --scene default --size 640x360 visibility visibility:gbuffer.path=raster

Each round runs every variant once (``--frames`` after one warm-up frame, one Renderer throughout), so a
slow drift of the machine's load hits them all alike; prints each variant's median over the rounds of its
per-round median, for one pass (``--pass``) and for the frame (submit to idle). A variant is a pipeline
with optional ``:NAME=VALUE`` overrides, comma-separated.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rgraph.core.sizes import parse_size  # noqa: E402
from rgraph.renderer import Renderer  # noqa: E402
from rgraph.studies.bench import run_bench  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("variants", nargs="+")
    ap.add_argument("--scene", default="default")
    ap.add_argument("--size", default="640x360")
    ap.add_argument("--pass", dest="pass_", default=None, help="a pass whose GPU time to report too")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--frames", type=int, default=8)
    a = ap.parse_args()
    size = parse_size(a.size)
    scene = a.scene if Path(a.scene).suffix else str(ROOT / "scenes" / f"{a.scene}.yaml")
    parsed = [(v, *(v.split(":", 1) + [""])[:2]) for v in a.variants]
    gpu: dict[str, list[float]] = {v: [] for v in a.variants}
    wall: dict[str, list[float]] = {v: [] for v in a.variants}
    with Renderer(size) as r:
        for _ in range(a.rounds):
            for key, pipe, sets in parsed:
                b = run_bench(pipe, scene, size, [s for s in sets.split(",") if s], frames=a.frames, warmup=1, renderer=r)
                wall[key].append(b["frame_wall_ms"]["median"])
                if a.pass_:
                    gpu[key].append(next((p["gpu_ms"]["median"] for p in b["passes"] if p["name"] == a.pass_), float("nan")))
    for key in a.variants:
        part = f"{a.pass_} {np.median(gpu[key]):.1f} ms (min {min(gpu[key]):.1f}), " if a.pass_ else ""
        print(f"{key}: {part}frame wall {np.median(wall[key]):.1f} ms (min {min(wall[key]):.1f}) over {a.rounds} rounds")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
