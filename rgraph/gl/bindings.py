"""A pass's descriptors: samplers, images and uniform/storage blocks, resolved once, bound every frame.

Units and binding points follow the shader contract (:mod:`rgraph.core.contract`): pass samplers and
images count from unit 0, uniform blocks from binding 0, storage blocks from 1 (0 is the per-object
table of scene draws).
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from typing import Any

import moderngl

from ..compiler.plan import PlannedPass, PlannedResource
from ..core.contract import (
    FIRST_PASS_SSBO_BINDING,
    FIRST_UBO_BINDING,
    FRAME_BLOCK,
    MATERIAL_ANISOTROPY,
    OBJECTS_BLOCK,
    OBJECTS_SSBO_BINDING,
    SCENE_BLOCKS,
)
from ..core.formats import FORMATS
from .context import raw_gl
from .shaped import ImageView
from .state import COMPARE_FUNCS

__all__ = ["Descriptors", "WRAP_MODES"]

GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_BORDER_COLOR = 0x2802, 0x2803, 0x1004
WRAP_MODES = {"clamp": 0x812F, "repeat": 0x2901, "mirror": 0x8370, "border": 0x812D}  # the GL values of wrap:


def _set_unit(gl: Any, prog: Any, name: str, unit: int) -> None:
    """A sampler's or image's unit, set through GL: moderngl's uniform table lacks some opaque types
    (cube-array samplers, uimage2D, ...) and writes nothing for them, which left such a uniform at unit 0,
    on another binding's texture."""
    gl.glProgramUniform1i.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int]
    gl.glProgramUniform1i(prog.glo, prog[name].location, unit)


def _wrap(gl: Any, sampler: int, wrap: str, border: tuple[float, ...] | None) -> None:
    """Set a sampler's wrap mode (moderngl has no mirrored repeat) and border colour."""
    gl.glSamplerParameteri.argtypes = [ctypes.c_uint, ctypes.c_uint, ctypes.c_int]
    for axis in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T):
        gl.glSamplerParameteri(sampler, axis, WRAP_MODES[wrap])
    if wrap == "border":
        values = list(border or (0.0,))
        rgba = values * 4 if len(values) == 1 else (values + [0.0, 0.0, 0.0, 1.0][len(values):])[:4]
        gl.glSamplerParameterfv.argtypes = [ctypes.c_uint, ctypes.c_uint, ctypes.POINTER(ctypes.c_float)]
        gl.glSamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, (ctypes.c_float * 4)(*rgba))


class Descriptors:
    """What one pass binds, prepared at setup; :meth:`bind` issues it without allocating."""

    def __init__(self, ctx: moderngl.Context, own: Callable[[Any], Any], prog: Any, p: PlannedPass,
                 textures: dict[str, Any], buffers: dict[str, Any], resources: dict[str, PlannedResource],
                 system_frame: Any = None, system_blocks: Callable[[], dict[str, Any]] | None = None) -> None:
        members = set(prog)
        self.samplers = self._samplers(ctx, own, prog, members, p, textures, resources)
        self.images = self._images(prog, members, p, textures, resources)
        self.ubos: list[tuple[Any, int]] = []
        self.ssbos: list[tuple[Any, int]] = []
        ubo_point, ssbo_point = FIRST_UBO_BINDING, FIRST_PASS_SSBO_BINDING
        for b in {b.name: b for b in p.buffers}.values():
            if b.name not in members:
                continue
            buf = buffers[b.resource]
            if resources[b.resource].generator == "frame" and p.camera is not None and system_frame is not None:
                buf = system_frame  # a pass rendering from a light sees the Frame block of that light's camera
            if resources[b.resource].usage == "uniform":
                prog[b.name].binding = ubo_point
                self.ubos.append((buf, ubo_point))
                ubo_point += 1
            else:
                prog[b.name].binding = ssbo_point
                self.ssbos.append((buf, ssbo_point))
                ssbo_point += 1
        if FRAME_BLOCK in members and FRAME_BLOCK not in {b.name for b in p.buffers} and system_frame is not None:
            prog[FRAME_BLOCK].binding = ubo_point  # the system's Frame block (see the shader contract)
            self.ubos.append((system_frame, ubo_point))
        if system_blocks is not None:
            self._system_blocks(prog, members, p, system_blocks)

    def _system_blocks(self, prog: Any, members: set[str], p: PlannedPass, provider: Callable[[], dict[str, Any]]) -> None:
        """The scene's storage blocks (the per-object table, the geometry) at their contract binding points,
        for the ones the shaders use and the pass does not bind itself."""
        points = {OBJECTS_BLOCK: OBJECTS_SSBO_BINDING, **SCENE_BLOCKS}
        own = {b.name for b in p.buffers}
        used = [n for n in points if n in members and n not in own]
        if not used:
            return
        buffers = provider()
        for name in used:
            prog[name].binding = points[name]
            self.ssbos.append((buffers[name], points[name]))

    @staticmethod
    def _samplers(ctx: moderngl.Context, own: Callable[[Any], Any], prog: Any, members: set[str], p: PlannedPass,
                  textures: dict[str, Any], resources: dict[str, PlannedResource]) -> list[tuple[Any, int]]:
        gl = raw_gl()
        out = []
        for unit, b in enumerate(p.samplers):
            info = FORMATS[resources[b.resource].texture_format]
            filt = moderngl.LINEAR if (b.filter in ("linear", "mipmap", "anisotropic") and not info.is_integer) else moderngl.NEAREST
            minf = moderngl.LINEAR_MIPMAP_LINEAR if (b.filter in ("mipmap", "anisotropic") and not info.is_integer) else filt
            chain = b.mip is not None and resources[b.resource].mips > 1
            if chain:  # one level of a chain: lookups clamped to it (a mipmap filter, so the clamp selects it; on a
                # texture of one level a mipmap filter would make it incomplete, and every lookup black)
                minf = moderngl.LINEAR_MIPMAP_NEAREST if filt == moderngl.LINEAR else moderngl.NEAREST_MIPMAP_NEAREST
            smp = own(ctx.sampler(filter=(minf, filt), texture=textures[b.resource]))
            if chain:
                smp.min_lod = smp.max_lod = float(b.mip or 0)
            if b.filter == "anisotropic" and not info.is_integer:  # what the scene draws' material sampler uses
                smp.anisotropy = min(MATERIAL_ANISOTROPY, ctx.max_anisotropy or 1.0)
            if info.is_depth:
                # a shadow sampler compares (hardware PCF with a linear filter); else the depth values themselves
                smp.compare_func = COMPARE_FUNCS[b.compare] if b.compare else ""
            _wrap(gl, smp._glo, b.wrap or "clamp", b.border)  # moderngl has no mirrored repeat: set wraps in GL
            if b.name in members:
                _set_unit(gl, prog, b.name, unit)
            out.append((smp, unit))
        return out

    @staticmethod
    def _images(prog: Any, members: set[str], p: PlannedPass, textures: dict[str, Any],
                resources: dict[str, PlannedResource]) -> list[ImageView]:
        access: dict[str, tuple[bool, bool]] = {}
        for b in p.images:
            r, w = access.get(b.name, (False, False))
            access[b.name] = (r or b.access == "image_read", w or b.access == "image_write")
        out = []
        gl = raw_gl()
        for unit, (name, (rd, wr)) in enumerate(access.items()):
            b = next(b for b in p.images if b.name == name)
            if name in members:
                _set_unit(gl, prog, name, unit)
            out.append(ImageView(gl, textures[b.resource], unit, rd, wr, b, resources[b.resource]))
        return out

    def bind(self) -> None:
        for smp, unit in self.samplers:
            smp.use(unit)
        for image in self.images:
            image.bind()
        for buf, point in self.ubos:
            buf.bind_to_uniform_block(point)
        for buf, point in self.ssbos:
            buf.bind_to_storage_buffer(point)
