"""What the device can hold, checked before anything is allocated: texture and framebuffer sizes against
the driver's limits, and the plan's memory against what the device has free (where it says)."""

from __future__ import annotations

import ctypes
import os
from typing import Any

import moderngl

from ..compiler.plan import Plan
from ..core.errors import ExecutionError, Loc
from ..core.formats import FORMATS
from ..core.limits import max_device_bytes, max_render_bytes

__all__ = ["check_plan_fits", "available_memory_bytes", "readback_bytes"]

GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX = 0x9049
# llvmpipe refuses (GL_OUT_OF_MEMORY) a texture over about 1.5 GiB: 14000² rgba16f (1.46 GiB) allocates, 15000²
# (1.68 GiB) does not (Mesa 22.3.6, measured). Refused up front, a plan fails at once instead of after
# allocating its other textures (seconds, for a 16384² plan); the allocation check catches any other driver.
SOFTWARE_MAX_TEXTURE_BYTES = 3 << 29


def available_memory_bytes(ctx: moderngl.Context, gl: Any) -> int | None:
    """Free device memory: NVIDIA's GL_NVX_gpu_memory_info, or the free RAM a software renderer draws
    from; None where the driver does not say."""
    if "GL_NVX_gpu_memory_info" in ctx.extensions:
        value = ctypes.c_int(0)
        gl.glGetIntegerv.argtypes = [ctypes.c_uint, ctypes.POINTER(ctypes.c_int)]
        gl.glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, ctypes.byref(value))
        ctx.clear_errors()
        return int(value.value) * 1024 if value.value > 0 else None
    renderer = str(ctx.info.get("GL_RENDERER", "")).lower()
    if "llvmpipe" in renderer or "softpipe" in renderer:
        try:
            return int(os.sysconf("SC_AVPHYS_PAGES")) * int(os.sysconf("SC_PAGE_SIZE"))
        except (ValueError, OSError):
            return None
    return None


def check_plan_fits(ctx: moderngl.Context, gl: Any, plan: Plan) -> None:
    """One located error, before any allocation, for a plan this device cannot hold."""
    max_tex = int(ctx.info.get("GL_MAX_TEXTURE_SIZE", 16384))
    max_fb = (int(ctx.info.get("GL_MAX_FRAMEBUFFER_WIDTH", max_tex)), int(ctx.info.get("GL_MAX_FRAMEBUFFER_HEIGHT", max_tex)))
    attached = {a.resource for p in plan.passes for a in p.attachments}
    for r in plan.resources.values():
        if r.size is None:
            continue
        w, h = r.size
        if max(w, h) > max_tex:
            raise ExecutionError.at(r.loc, f"{r.name} is {w}x{h}; this device's textures are at most {max_tex} a side",
                                    "device-limit")
        if r.name in attached and (w > max_fb[0] or h > max_fb[1]):
            raise ExecutionError.at(r.loc, f"{r.name} is {w}x{h}; this device renders to at most {max_fb[0]}x{max_fb[1]}",
                                    "device-limit")
    software = any(s in str(ctx.info.get("GL_RENDERER", "")).lower() for s in ("llvmpipe", "softpipe"))
    for r in plan.resources.values():
        if software and r.is_attachment and r.nbytes > SOFTWARE_MAX_TEXTURE_BYTES:
            raise ExecutionError.at(r.loc, f"{r.name} ({r.describe()}) is {r.nbytes / 2**30:.2f} GiB; llvmpipe allocates "
                                    f"at most {SOFTWARE_MAX_TEXTURE_BYTES / 2**30:.1f} GiB per texture", "device-memory")
    free = available_memory_bytes(ctx, gl)
    declared = max_device_bytes()
    need = plan.memory_aliased
    if declared is not None and need > declared:
        raise ExecutionError.at(Loc(plan.path), f"the plan needs {need / 2**30:.2f} GiB of device memory at "
                                f"{plan.size[0]}x{plan.size[1]}; RGRAPH_MAX_DEVICE_MEMORY allows {declared / 2**30:.2f} GiB",
                                "device-memory")
    if free is not None and need > free:
        raise ExecutionError.at(Loc(plan.path), f"the plan needs {need / 2**30:.2f} GiB of device memory at "
                                f"{plan.size[0]}x{plan.size[1]}; {free / 2**30:.2f} GiB is free", "device-memory")
    _check_host_memory(plan, need if software else 0)


def readback_bytes(plan: Plan) -> int:
    """Host memory reading the plan's outputs back takes (``Executor.outputs``): each texture read once,
    its bytes with its float32 copy and the conversion's temporary, then each AOV's channels kept as
    float32 at the output's size."""
    names = {plan.color_output, *(a.texture for a in plan.aovs if a.constant is None)}
    total = 0
    for name in names & plan.resources.keys():
        r = plan.resources[name]
        if r.kind == "texture" and r.size is not None:
            info = FORMATS[r.texture_format]
            total += r.size[0] * r.size[1] * (info.bytes_per_texel + 8 * info.components)
    return total + plan.size[0] * plan.size[1] * 4 * sum(len(a.select) for a in plan.aovs)


def _check_host_memory(plan: Plan, device_in_host: int) -> None:
    """A render's host memory (its read-back, and the textures themselves for a software renderer) within
    one render's share (RGRAPH_MAX_MEMORY, default half the machine): a size never exhausts the machine."""
    read = readback_bytes(plan)
    limit = max_render_bytes()
    if read + device_in_host > limit:
        raise ExecutionError.at(Loc("--size", 1, 1), f"at {plan.size[0]}x{plan.size[1]} this render needs "
                                f"{_bytes(read + device_in_host)} of host memory ({_bytes(read)} to read its outputs "
                                f"back, {_bytes(device_in_host)} of textures in RAM), beyond the {_bytes(limit)} one "
                                "render may take (RGRAPH_MAX_MEMORY)", "memory-limit")


def _bytes(n: int) -> str:
    """A size a person reads: 1.0 GiB, 512.0 MiB, 3.0 KiB (0.0 GiB said nothing for RGRAPH_MAX_MEMORY=1K)."""
    for unit, scale in (("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= scale:
            return f"{n / scale:.1f} {unit}"
    return f"{n} bytes"
