"""Frame time of a pipeline with its generated resources (SSAO kernel, noise) uploaded once per plan, as the
executor does, against regenerating and re-uploading them every frame (what a per-frame generator would
cost). One run, this machine; CPU wall time per frame including the GPU (ctx.finish).

    python benchmarks/upload_once.py --pipeline ssao --scene corner --size 640x360 --frames 40
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import rgraph
from rgraph.compiler.generators import generate
from rgraph.core.sizes import parse_size


def frame_ms(ex, frames: int, regenerate: bool) -> float:
    plan = ex.plan
    generated = [(n, r) for n, r in plan.resources.items() if r.generator in ("ssao_kernel", "noise")]
    times = []
    for _ in range(frames):
        t0 = time.perf_counter()
        if regenerate:
            for name, r in generated:
                data = generate(r.generator, r.generator_args)
                if r.kind == "buffer":
                    ex.buffers[name].write(data.tobytes())
                else:
                    ex.textures[name].write(data.astype(np.float16 if r.format == "rgba16f" else np.float32).tobytes())
        ex.run_frame()
        ex.finish()
        times.append((time.perf_counter() - t0) * 1e3)
    return float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--pipeline", default="ssao")
    ap.add_argument("--scene", default="corner")
    ap.add_argument("--size", default="640x360")
    ap.add_argument("--frames", type=int, default=40)
    a = ap.parse_args()
    with rgraph.Renderer(size=parse_size(a.size)) as r:
        ex = r.executor(r.prepare(a.pipeline, a.scene))
        frame_ms(ex, 3, False)  # warm up
        once = frame_ms(ex, a.frames, False)
        every = frame_ms(ex, a.frames, True)
        once_again = frame_ms(ex, a.frames, False)
    print(f"{a.pipeline} / {a.scene} at {a.size}, median of {a.frames} frames: uploaded once {once:.2f} ms "
          f"(again after: {once_again:.2f} ms), regenerated and uploaded every frame {every:.2f} ms "
          f"({every - min(once, once_again):+.2f} ms a frame)")


if __name__ == "__main__":
    main()
