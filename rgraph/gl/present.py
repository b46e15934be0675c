"""Showing a texture in the viewer's window: the final image tonemapped as ``rgraph render``'s preview, or
any resource with channel selection, a value range, false colour (depth, AO) or hashed colours (ids).

One small program per sampler kind (float, unsigned, signed integer textures) draws a full-window
triangle; everything is allocated once and tracked, so :meth:`Presenter.close` releases it all.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from typing import Any

import moderngl
import numpy as np

from ..core.formats import FORMATS
from .context import ObjectTracker, raw_gl

__all__ = ["Presenter", "Display", "MODES"]

MODES = ("tonemap", "range", "false", "ids")
_GL_READ_FRAMEBUFFER, _GL_BACK, _GL_PACK_ALIGNMENT, _GL_RGB, _GL_UNSIGNED_BYTE = 0x8CA8, 0x0405, 0x0D05, 0x1907, 0x1401

_VERT = """#version 430 core
out vec2 v_uv;
void main() {
    v_uv = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(v_uv * 2.0 - 1.0, 0.0, 1.0);
}
"""

_FRAG = """#version 430 core
uniform SAMPLER u_tex;
uniform int u_mode;       // 0 tonemap, 1 range, 2 false colour, 3 ids
uniform int u_channel;    // -1: all, else one channel
uniform int u_components;
uniform float u_exposure;
uniform float u_lo;
uniform float u_hi;
in vec2 v_uv;
out vec4 o_color;

vec3 filmic(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
vec3 encode_srgb(vec3 c) { return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c)); }

vec3 ramp(float t) {  // dark violet -> blue -> green -> yellow -> white-hot red
    const vec3 stops[5] = vec3[5](vec3(0.06, 0.02, 0.25), vec3(0.10, 0.35, 0.85), vec3(0.15, 0.75, 0.45),
                                  vec3(0.95, 0.85, 0.20), vec3(0.90, 0.20, 0.10));
    float x = clamp(t, 0.0, 1.0) * 4.0;
    int i = min(int(x), 3);
    return mix(stops[i], stops[i + 1], x - float(i));
}

vec3 hashed(uint v) {
    uint h = v * 2654435761u;
    h ^= h >> 15; h *= 0x2c1b3c6du; h ^= h >> 12;
    return v == 0u ? vec3(0.0) : vec3(float(h & 255u), float((h >> 8) & 255u), float((h >> 16) & 255u)) / 255.0;
}

void main() {
    ivec2 size = textureSize(u_tex, 0);
    ivec2 p = clamp(ivec2(v_uv * vec2(size)), ivec2(0), size - 1);
    RAW raw = texelFetch(u_tex, p, 0);
    vec4 v = vec4(raw);
    int ch = u_channel < 0 ? 0 : u_channel;
    float s = v[ch];
    vec3 rgb = u_components == 1 || u_channel >= 0 ? vec3(s) : v.rgb;
    if (u_mode == 0) {
        vec3 c = encode_srgb(filmic(max(rgb, 0.0) * exp2(u_exposure)));
        bool bad = any(isnan(rgb)) || any(isinf(rgb));
        o_color = vec4(bad ? vec3(1.0, 0.0, 1.0) : c, 1.0);
    } else if (u_mode == 1) {
        o_color = vec4(clamp((rgb - u_lo) / max(u_hi - u_lo, 1e-20), 0.0, 1.0), 1.0);
    } else if (u_mode == 2) {
        o_color = vec4(ramp((s - u_lo) / max(u_hi - u_lo, 1e-20)), 1.0);
    } else {
        o_color = vec4(hashed(uint(raw[ch])), 1.0);
    }
}
"""

_KINDS = {"f": ("sampler2D", "vec4"), "u": ("usampler2D", "uvec4"), "i": ("isampler2D", "ivec4")}


@dataclass
class Display:
    """How a resource is shown."""

    mode: str = "tonemap"
    channel: int = -1
    exposure: float = 0.0
    lo: float = 0.0
    hi: float = 1.0


def sampler_kind(fmt: str) -> str:
    return FORMATS[fmt].glsl_sampler_prefix or "f"


class Presenter:
    """Draws a texture over the whole window: ``target``, the default framebuffer or an off-screen one."""

    def __init__(self, ctx: moderngl.Context, target: Any) -> None:
        self.ctx, self.target = ctx, target
        self.default = target.glo == 0  # the display's framebuffer: read from GL_BACK
        self._own = ObjectTracker()
        self.programs: dict[str, Any] = {}
        self.vaos: dict[str, Any] = {}
        for kind, (sampler, raw) in _KINDS.items():
            frag = _FRAG.replace("SAMPLER", sampler).replace("RAW", raw)
            prog = self._own(ctx.program(vertex_shader=_VERT, fragment_shader=frag))
            self.programs[kind] = prog
            self.vaos[kind] = self._own(ctx.vertex_array(prog, []))
        self.sampler = self._own(ctx.sampler(filter=(moderngl.NEAREST, moderngl.NEAREST)))
        self.sampler.compare_func = ""  # depth textures show their values

    def draw(self, texture: Any, fmt: str, display: Display, viewport: tuple[int, int, int, int]) -> None:
        kind = sampler_kind(fmt)
        prog = self.programs[kind]
        info = FORMATS[fmt]
        mode = MODES.index(display.mode)
        for name, value in (("u_mode", mode), ("u_channel", display.channel), ("u_components", info.components),
                            ("u_exposure", display.exposure), ("u_lo", display.lo), ("u_hi", display.hi), ("u_tex", 0)):
            if name in prog:
                prog[name].value = value
        self.target.use()
        self.ctx.viewport = viewport
        self.ctx.enable_only(moderngl.NOTHING)
        self.sampler.use(0)
        texture.use(0)
        self.vaos[kind].render(moderngl.TRIANGLES, vertices=3)
        self.sampler.clear(0)

    def read_screen(self, size: tuple[int, int]) -> np.ndarray:
        """What the window shows (the back buffer before the swap), (h, w, 3) uint8, row 0 at the top.

        Read with glReadPixels from GL_BACK: moderngl's ``screen.read`` selects a colour attachment as the
        read buffer, which the default framebuffer has not (GL_INVALID_OPERATION). An off-screen target has
        one, and is read as any framebuffer."""
        w, h = size
        if not self.default:
            data = self.target.read(viewport=(0, 0, w, h), components=3, alignment=1)
            return np.frombuffer(data, np.uint8).reshape(h, w, 3)[::-1].copy()
        gl = raw_gl()
        gl.glReadBuffer.argtypes = [ctypes.c_uint]
        gl.glBindFramebuffer.argtypes = [ctypes.c_uint, ctypes.c_uint]
        gl.glPixelStorei.argtypes = [ctypes.c_uint, ctypes.c_int]
        gl.glReadPixels.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                                    ctypes.c_void_p]
        out = np.empty((h, w, 3), np.uint8)
        self.target.use()
        gl.glBindFramebuffer(_GL_READ_FRAMEBUFFER, 0)
        gl.glReadBuffer(_GL_BACK)
        gl.glPixelStorei(_GL_PACK_ALIGNMENT, 1)
        gl.glReadPixels(0, 0, w, h, _GL_RGB, _GL_UNSIGNED_BYTE, out.ctypes.data)
        return out[::-1].copy()

    def close(self) -> None:
        self._own.release()
