"""Are the cheaper options faster on this device? Half-scale SSAO (ssao_compute, ``ssao.scale=0.5``) against
full scale, timed: on llvmpipe by the frame's wall clock (it runs compute synchronously at dispatch, so its
timer reads ~0 and the wall clock holds the cost), on a GPU by the timer queries of the ssao and ssao_blur
passes (its wall clock at these sizes is mostly noise).

This was a test (tests/test_performance.py), but a comparison of times is a measurement, not a check: on a
busy machine (CI's cores are shared) it fails without a fault. The test now counts the work (a quarter of
the invocations, a fifth of the fragments with a depth prepass); this script measures what that buys. Exit 0 when half scale is faster,
1 when it is not.

    PYTHONPATH=. python benchmarks/cheaper_options.py                  # llvmpipe: 320x240, 3 frames
    PYTHONPATH=. python benchmarks/cheaper_options.py --size 1920x1080 --frames 20 --warmup 5   # a GPU
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from rgraph.core.sizes import parse_size
from rgraph.studies.bench import run_bench

EFFECT_PASSES = ("ssao", "ssao_blur")


def on_llvmpipe(result: dict[str, Any]) -> bool:
    return "llvmpipe" in (result["device"]["renderer"] or "")


def cost_ms(result: dict[str, Any]) -> float:
    """What the SSAO costs in one run: the median frame wall time on llvmpipe, its passes' median GPU time
    elsewhere (see the module docstring for why the two differ)."""
    if on_llvmpipe(result):
        return float(result["frame_wall_ms"]["median"])
    return float(sum(p["gpu_ms"]["median"] for p in result["passes"] if p["name"] in EFFECT_PASSES))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="corner")
    ap.add_argument("--size", default="320x240", help="WxH (a GPU needs 1920x1080 for more than microseconds)")
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--warmup", type=int, default=1)
    args = ap.parse_args(argv)
    size = parse_size(args.size)
    runs = {label: run_bench("ssao_compute", args.scene, size, overrides, frames=args.frames, warmup=args.warmup)
            for label, overrides in (("full scale", []), ("half scale", ["ssao.scale=0.5"]))}
    how = "frame wall clock" if on_llvmpipe(runs["full scale"]) else "GPU timer of " + " + ".join(EFFECT_PASSES)
    print(f"ssao_compute on {args.scene} at {size[0]}x{size[1]}, {args.frames} frames, "
          f"{runs['full scale']['device']['renderer']} ({how}, median):")
    for label, result in runs.items():
        print(f"  {label:<10} {cost_ms(result):9.3f} ms")
    faster = cost_ms(runs["half scale"]) < cost_ms(runs["full scale"])
    print("half scale is faster" if faster else "half scale is NOT faster")
    return 0 if faster else 1


if __name__ == "__main__":
    sys.exit(main())
