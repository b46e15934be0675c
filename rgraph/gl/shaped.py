"""Textures with a shape (cube maps, arrays, 3D textures, mip chains) and the views passes take of them.

moderngl makes each kind of texture and builds a mip chain; what it lacks is binding one level or layer
as an image and attaching one level, face or layer to a framebuffer, so those go through raw GL here:
``glBindImageTexture`` with its level, layered flag and layer, and a framebuffer of our own
(``glFramebufferTexture2D`` / ``glFramebufferTextureLayer``) driven as a render target drives moderngl's
(:class:`ViewFramebuffer`). Everything made here is released with its executor.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import Any

import moderngl

from ..compiler.plan import Attachment, Binding, PlannedResource
from ..core.errors import ExecutionError
from ..core.formats import FORMATS
from .context import raw_gl
from .cube_array import CubeArrayTexture

__all__ = ["make_shaped_texture", "ImageView", "ViewFramebuffer", "view_framebuffer", "clear_texture",
           "HistoryCopy"]

GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT = 0x8D40, 0x8CE0, 0x8D00
GL_FRAMEBUFFER_COMPLETE = 0x8CD5
GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X = 0x0DE1, 0x8515
GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE = 0x88B8, 0x88B9, 0x88BA


def _raw(gl: Any) -> Any:
    """The entry points used here, typed once."""
    u, i = ctypes.c_uint, ctypes.c_int
    gl.glBindImageTexture.argtypes = [u, u, i, ctypes.c_ubyte, i, u, u]
    gl.glGenFramebuffers.argtypes = [i, ctypes.POINTER(u)]
    gl.glDeleteFramebuffers.argtypes = [i, ctypes.POINTER(u)]
    gl.glBindFramebuffer.argtypes = [u, u]
    gl.glFramebufferTexture2D.argtypes = [u, u, u, u, i]
    gl.glFramebufferTextureLayer.argtypes = [u, u, u, i, i]
    gl.glCheckFramebufferStatus.argtypes = [u]
    gl.glCheckFramebufferStatus.restype = u
    gl.glViewport.argtypes = [i, i, i, i]
    gl.glDepthMask.argtypes = [ctypes.c_ubyte]
    return gl


def make_shaped_texture(ctx: moderngl.Context, own: Callable[[Any], Any], r: PlannedResource) -> Any:
    """A cube map, 2D array, 3D texture or mipmapped 2D texture of ``r``'s format with every level allocated
    (``build_mipmaps`` up to ``r.mips - 1``); nearest filtering unless a sampler says otherwise."""
    info = FORMATS[r.texture_format]
    w, h = r.texture_size
    if r.dimension == "cube":
        tex = own(ctx.depth_texture_cube((w, h)) if info.is_depth else ctx.texture_cube((w, h), info.components, dtype=info.dtype))
    elif r.dimension == "2d_array":
        tex = own(ctx.texture_array((w, h, r.layers), info.components, dtype=info.dtype))
    elif r.dimension == "3d":
        tex = own(ctx.texture3d((w, h, r.layers), info.components, dtype=info.dtype))
    elif r.dimension == "cube_array":  # moderngl has none: raw GL storage (gl/cube_array.py)
        tex = own(CubeArrayTexture(raw_gl(), (w, h), r.layers // 6, r.mips, info.gl_internal))
    elif info.is_depth:
        tex = own(ctx.depth_texture((w, h)))
    else:
        tex = own(ctx.texture((w, h), info.components, dtype=info.dtype))
    if r.mips > 1 and r.dimension != "cube_array":  # a cube array's storage holds every level already
        tex.build_mipmaps(0, r.mips - 1)
    tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    err = ctx.error
    if err != "GL_NO_ERROR":
        raise ExecutionError.at(r.loc, f"cannot allocate {r.name} ({r.describe()}, {r.nbytes / 2**20:.0f} MiB): the driver "
                                f"reports {err}", "device-memory")
    return tex


class ImageView:
    """One image binding: a level (and one layer, or all of them) of a texture, bound with its access."""

    def __init__(self, gl: Any, tex: Any, unit: int, read: bool, write: bool, b: Binding, r: PlannedResource) -> None:
        self.gl = _raw(gl)
        self.glo, self.unit = tex.glo, unit
        self.level = b.mip or 0
        self.layered = int(r.dimension != "2d" and b.layer is None)  # every layer (image2DArray, imageCube, image3D)
        self.layer = b.layer or 0
        self.access = GL_READ_WRITE if read and write else GL_READ_ONLY if read else GL_WRITE_ONLY
        self.format = FORMATS[r.texture_format].gl_internal

    def bind(self) -> None:
        self.gl.glBindImageTexture(self.unit, self.glo, self.level, self.layered, self.layer, self.access, self.format)


class ViewFramebuffer:
    """A framebuffer made with raw GL over views, driven as moderngl drives its own (``use``, ``viewport``,
    ``depth_mask``: what a render target sets) and deleted on release with the executor's other objects.
    moderngl's ``detect_framebuffer`` cannot stand in: it sizes a framebuffer by its first attachment as a
    renderbuffer, which a cube face is not (0x0 and a GL error)."""

    def __init__(self, gl: Any, size: tuple[int, int]) -> None:
        self.gl, self.name = gl, ctypes.c_uint(0)
        gl.glGenFramebuffers(1, ctypes.byref(self.name))
        self.viewport: tuple[int, int, int, int] = (0, 0, *size)
        self.depth_mask = True
        self.draw_buffers: Any = None  # (count, array) of the colour attachments

    def use(self) -> None:
        gl = self.gl
        gl.glBindFramebuffer(GL_FRAMEBUFFER, self.name.value)
        gl.glViewport(*self.viewport)
        gl.glDepthMask(int(self.depth_mask))
        if self.draw_buffers is not None:
            gl.glDrawBuffers(*self.draw_buffers)

    def release(self) -> None:
        if self.name.value:
            self.gl.glDeleteFramebuffers(1, ctypes.byref(self.name))
            self.name = ctypes.c_uint(0)


def view_framebuffer(gl: Any, own: Callable[[Any], Any], attachments: list[tuple[Attachment, Any, PlannedResource]],
                     where: Any) -> ViewFramebuffer:
    """A framebuffer over one level (and face or layer) of each attachment (moderngl attaches level 0 of 2D
    textures only), released with the executor."""
    gl = _raw(gl)
    first, _, r0 = attachments[0]
    fbo: ViewFramebuffer = own(ViewFramebuffer(gl, r0.level_size(first.mip)))
    gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo.name.value)
    color = 0
    for a, tex, r in attachments:
        point = GL_DEPTH_ATTACHMENT if FORMATS[r.texture_format].is_depth else GL_COLOR_ATTACHMENT0 + color
        color += point != GL_DEPTH_ATTACHMENT
        if a.layer is None:
            gl.glFramebufferTexture2D(GL_FRAMEBUFFER, point, GL_TEXTURE_2D, tex.glo, a.mip)
        elif r.dimension == "cube":  # a face as its own 2D target (not every driver takes a cube's face as a layer)
            gl.glFramebufferTexture2D(GL_FRAMEBUFFER, point, GL_TEXTURE_CUBE_MAP_POSITIVE_X + a.layer, tex.glo, a.mip)
        else:
            gl.glFramebufferTextureLayer(GL_FRAMEBUFFER, point, tex.glo, a.mip, a.layer)
    if color:  # every colour attachment drawn (the pass's own draw-buffer holes are set after, when it begins)
        fbo.draw_buffers = (color, (ctypes.c_uint * color)(*range(GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT0 + color)))
    else:
        fbo.draw_buffers = (1, (ctypes.c_uint * 1)(0))  # depth only: GL_NONE
    status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER)
    gl.glBindFramebuffer(GL_FRAMEBUFFER, 0)
    if status != GL_FRAMEBUFFER_COMPLETE:
        raise ExecutionError.at(where, f"the framebuffer of views {[f'{r.name} mip {a.mip}' for a, _, r in attachments]} "
                                f"is incomplete (status 0x{status:04X})", "gl-error")
    return fbo


GL_TARGETS = {"2d": 0x0DE1, "cube": 0x8513, "2d_array": 0x8C1A, "3d": 0x806F, "cube_array": 0x9009}
GL_RGBA, GL_RGBA_INTEGER, GL_DEPTH_COMPONENT, GL_FLOAT, GL_INT, GL_UNSIGNED_INT = 0x1908, 0x8D99, 0x1902, 0x1406, 0x1404, 0x1405


def clear_texture(gl: Any, tex: Any, r: PlannedResource) -> None:
    """Every level of ``tex`` set to ``r.clear`` (what a history holds before its first frame)."""
    info = FORMATS[r.texture_format]
    gl.glClearTexImage.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p]
    data: Any
    if info.is_depth:
        fmt, kind, data = GL_DEPTH_COMPONENT, GL_FLOAT, (ctypes.c_float * 1)(r.clear[0])
    elif info.is_integer:
        fmt = GL_RGBA_INTEGER
        kind = GL_UNSIGNED_INT if info.kind == "uint" else GL_INT
        data = ((ctypes.c_uint if info.kind == "uint" else ctypes.c_int) * 4)(*(int(v) for v in r.clear))
    else:
        fmt, kind, data = GL_RGBA, GL_FLOAT, (ctypes.c_float * 4)(*r.clear)
    for level in range(r.mips):
        gl.glClearTexImage(tex.glo, level, fmt, kind, ctypes.cast(data, ctypes.c_void_p))


class HistoryCopy:
    """At the end of a frame, ``current``'s contents become ``previous``'s (every level and layer), for the
    next frame's ``<name>@prev`` readers: one GPU copy, nothing allocated."""

    def __init__(self, gl: Any, current: Any, previous: Any, r: PlannedResource) -> None:
        self.gl = gl
        u, i = ctypes.c_uint, ctypes.c_int
        gl.glCopyImageSubData.argtypes = [u, u, i, i, i, i, u, u, i, i, i, i, i, i, i]
        target = GL_TARGETS[r.dimension]
        self.copies = []
        for level in range(r.mips):
            w, h = r.level_size(level)
            depth = r.level_layers(level)
            self.copies.append((current.glo, target, level, previous.glo, target, level, w, h, depth))

    def copy(self) -> None:
        for src, target, level, dst, dtarget, dlevel, w, h, depth in self.copies:
            self.gl.glCopyImageSubData(src, target, level, 0, 0, 0, dst, dtarget, dlevel, 0, 0, 0, w, h, depth)
