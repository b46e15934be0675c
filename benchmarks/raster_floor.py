"""The floor under rgraph's two raster passes (issue 22): what the hardware path costs with no geometry.

    python benchmarks/raster_floor.py --size 1920x1080 --frames 100 [--json floor.json]

Times, with GL timer queries (median of ``--frames`` after 10), the fixed-function work a depth pre-pass
and a G-buffer pass cannot avoid at a size, whatever the scene: clearing a depth32f target; one
full-screen triangle written into it (every pixel's depth test and write, the pre-pass's fill floor); and
one full-screen triangle through a G-buffer-shaped framebuffer (rgba16f normal, rgba8 albedo, r8ui
material, constant outputs) with the G-buffer's depth state (LEQUAL, no depth write) over that depth: the
G-buffer pass's fill floor. `rgraph bench`'s pre-pass and G-buffer rows above these floors are what
geometry (vertices, triangles, overdraw) and shading add.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import moderngl

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rgraph.core.sizes import parse_size  # noqa: E402
from rgraph.gl.context import gl_context  # noqa: E402
from rgraph.gl.timers import elapsed_ms  # noqa: E402

_VERT = """#version 430 core
void main() {  // one triangle covering the viewport, at depth 0.5
    vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID >> 1) * 4 - 1);
    gl_Position = vec4(p, 0.0, 1.0);
}
"""
_FRAG = """#version 430 core
layout(location = 0) out vec4 o_normal;
layout(location = 1) out vec4 o_albedo;
layout(location = 2) out uint o_material;
void main() { o_normal = vec4(0.0, 0.0, 1.0, 0.5); o_albedo = vec4(0.8); o_material = 1u; }
"""


def _time(ctx: moderngl.Context, work: Callable[[], None], frames: int, warmup: int = 10) -> float:
    query = ctx.query(time=True)
    times = []
    for i in range(frames + warmup):
        with query:
            work()
        ctx.finish()
        if i >= warmup:
            times.append(elapsed_ms(query))
    return statistics.median(t for t in times if t == t)


def measure(size: tuple[int, int], frames: int) -> dict[str, Any]:
    ctx = gl_context()
    own: list[Any] = []

    def keep(obj: Any) -> Any:
        own.append(obj)
        return obj

    depth = keep(ctx.depth_texture(size))
    color = [keep(ctx.texture(size, 4, dtype="f2")), keep(ctx.texture(size, 4)), keep(ctx.texture(size, 1, dtype="u1"))]
    depth_fbo = keep(ctx.framebuffer(depth_attachment=depth))
    gbuf_fbo = keep(ctx.framebuffer(color_attachments=color, depth_attachment=depth))
    depth_only = keep(ctx.program(vertex_shader=_VERT))
    gbuf = keep(ctx.program(vertex_shader=_VERT, fragment_shader=_FRAG))
    depth_vao, gbuf_vao = keep(ctx.vertex_array(depth_only, [])), keep(ctx.vertex_array(gbuf, []))

    def clear() -> None:
        depth_fbo.use()
        depth_fbo.clear(depth=1.0)

    def prepass_fill() -> None:
        clear()
        ctx.enable_only(moderngl.DEPTH_TEST)
        ctx.depth_func = "<"
        ctx.depth_mask = True
        depth_vao.render(moderngl.TRIANGLES, vertices=3)

    def gbuffer_fill() -> None:
        gbuf_fbo.use()
        ctx.enable_only(moderngl.DEPTH_TEST)
        ctx.depth_func = "<="
        ctx.depth_mask = False
        gbuf_vao.render(moderngl.TRIANGLES, vertices=3)
        ctx.depth_mask = True

    out = {"size": list(size), "frames": frames, "renderer": ctx.info["GL_RENDERER"],
           "depth_clear_ms": _time(ctx, clear, frames)}
    out["prepass_fill_ms"] = _time(ctx, prepass_fill, frames) - out["depth_clear_ms"]
    prepass_fill()
    out["gbuffer_fill_ms"] = _time(ctx, gbuffer_fill, frames)
    for obj in reversed(own):
        obj.release()
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    res = measure(parse_size(args.size), args.frames)
    print(f"{res['renderer']} at {args.size}: depth clear {res['depth_clear_ms']:.4f} ms, pre-pass fill floor "
          f"(one full-screen triangle, depth test + write) {res['prepass_fill_ms']:.4f} ms, G-buffer fill floor "
          f"(3 targets, LEQUAL, no depth write) {res['gbuffer_fill_ms']:.4f} ms")
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
