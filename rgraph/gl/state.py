"""Fixed-function state of a pass that renders: its framebuffer, clears, depth test, culling and blending.

Built once per pass (:class:`RenderTarget`), applied every frame by :meth:`RenderTarget.begin` without
allocating: the clear values are ctypes arrays made here, the draw-buffer list too. Also the GL values
of the language's enums (barrier bits, compare functions), each checked against what moderngl accepts.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Any

import moderngl

from ..compiler.plan import Attachment, PlannedPass, PlannedResource
from ..core.formats import FORMATS

__all__ = ["BARRIER_BITS", "COMPARE_FUNCS", "barrier_bits", "RenderTarget"]

BARRIER_BITS: dict[str, int] = {
    "vertex_attrib_array": 0x1,
    "element_array": 0x2,
    "uniform": 0x4,
    "texture_fetch": 0x8,
    "shader_image_access": 0x20,
    "command": 0x40,
    "pixel_buffer": 0x80,
    "texture_update": 0x100,
    "buffer_update": 0x200,
    "framebuffer": 0x400,
    "transform_feedback": 0x800,
    "atomic_counter": 0x1000,
    "shader_storage": 0x2000,
}
# the depth compare ops of the language as moderngl's depth_func strings
COMPARE_FUNCS = {"never": "0", "less": "<", "equal": "==", "less_equal": "<=", "greater": ">", "not_equal": "!=",
                 "greater_equal": ">=", "always": "1"}

GL_COLOR = 0x1800
GL_DEPTH = 0x1801
GL_NONE = 0
GL_SCISSOR_TEST = 0x0C11
GL_COLOR_ATTACHMENT0 = 0x8CE0


def barrier_bits(names: list[str] | None) -> int:
    return sum(BARRIER_BITS[b] for b in names or [])


@dataclass(frozen=True)
class _Clear:
    kind: str  # "f", "u", "i", "depth"
    index: int
    values: Any


def _clears(p: PlannedPass, resources: dict[str, PlannedResource]) -> list[_Clear]:
    out: list[_Clear] = []
    for a in p.color:
        if a.load == "clear":
            out.append(_color_clear(a, FORMATS[resources[a.resource].texture_format].kind))
    if p.depth is not None and p.depth.load == "clear":
        out.append(_Clear("depth", 0, (ctypes.c_float * 1)(p.depth.clear[0])))
    return out


def _color_clear(a: Attachment, kind: str) -> _Clear:
    i = a.location  # glClearBuffer's index is the draw buffer, i.e. the fragment output location
    vals = list(a.clear) + [0.0] * (4 - len(a.clear))
    if kind == "uint":
        return _Clear("u", i, (ctypes.c_uint * 4)(*[max(0, int(v)) for v in vals]))
    if kind == "int":
        return _Clear("i", i, (ctypes.c_int * 4)(*[int(v) for v in vals]))
    return _Clear("f", i, (ctypes.c_float * 4)(*vals))


def _draw_buffers(p: PlannedPass) -> tuple[int, Any] | None:
    """Dropped attachments leave holes: output location -> attachment point, GL_NONE where dropped."""
    locations = [a.location for a in p.color]
    if locations == list(range(len(locations))):
        return None
    bufs = [GL_NONE] * (max(locations) + 1)
    for k, loc in enumerate(locations):
        bufs[loc] = GL_COLOR_ATTACHMENT0 + k
    return len(bufs), (ctypes.c_uint * len(bufs))(*bufs)


class RenderTarget:
    """A rendering pass's framebuffer and fixed-function state, applied by :meth:`begin` each frame."""

    def __init__(self, ctx: moderngl.Context, gl: Any, fbo: Any, p: PlannedPass, resources: dict[str, PlannedResource]) -> None:
        self.ctx, self.gl, self.fbo = ctx, gl, fbo
        self.viewport = p.viewport  # draws and clears confined to it (a scissor), or the whole target
        if p.viewport is not None:
            fbo.viewport = p.viewport
        self.draw_buffers = _draw_buffers(p)
        self.clears = _clears(p, resources)
        self.clear_fns = {"f": gl.glClearBufferfv, "u": gl.glClearBufferuiv, "i": gl.glClearBufferiv}
        depth = p.depth
        self.flags = 0
        self.depth_func = "<"
        if depth is not None and (depth.test or depth.write):
            self.flags |= moderngl.DEPTH_TEST
            self.depth_func = COMPARE_FUNCS[depth.compare] if depth.test else "1"
        self.depth_mask = bool(depth is not None and depth.write)
        self.bias = depth.bias if depth is not None else (0.0, 0.0)
        self.cull = p.cull
        if p.cull != "none":
            self.flags |= moderngl.CULL_FACE
        self.blend: Any = None  # a (src, dst) pair as moderngl takes it
        if p.blend != "none":
            self.flags |= moderngl.BLEND
            self.blend = (moderngl.ONE, moderngl.ONE) if p.blend == "additive" else moderngl.DEFAULT_BLENDING

    def begin(self) -> None:
        ctx, gl = self.ctx, self.gl
        self.fbo.use()
        if self.viewport is not None:
            gl.glEnable(GL_SCISSOR_TEST)
            gl.glScissor(*self.viewport)
        else:
            gl.glDisable(GL_SCISSOR_TEST)  # no pass inherits another's scissor
        if self.draw_buffers is not None:
            gl.glDrawBuffers(*self.draw_buffers)
        self.fbo.depth_mask = True
        for c in self.clears:
            if c.kind == "depth":
                gl.glClearBufferfv(GL_DEPTH, 0, c.values)
            else:
                self.clear_fns[c.kind](GL_COLOR, c.index, c.values)
        self.fbo.depth_mask = self.depth_mask
        ctx.enable_only(self.flags)
        ctx.depth_func = self.depth_func
        ctx.polygon_offset = self.bias  # (0, 0) turns it off: no pass inherits another's bias
        if self.cull != "none":
            ctx.cull_face = self.cull
        if self.blend is not None:
            ctx.blend_func = self.blend
