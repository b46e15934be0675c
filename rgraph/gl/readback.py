"""Reading a texture back as float32 (h, w, c), row 0 at the top (OpenGL's row 0 is the bottom)."""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from ..compiler.plan import PlannedResource
from ..core.formats import FORMATS

__all__ = ["read_texture", "resample", "GL_FORMATS_BY_COMPONENTS", "GL_FLOAT"]

_DTYPES = {"f1": np.uint8, "f2": np.float16, "f4": np.float32, "u1": np.uint8, "u2": np.uint16, "u4": np.uint32,
           "i4": np.int32}


def read_texture(tex: Any, r: PlannedResource, mip: int = 0, layer: int = 0, *, raw: bool = False) -> np.ndarray:
    """Level ``mip`` of a 2D texture, or layer (face) ``layer`` of level 0 of a cube, an array or a 3D one;
    ``raw``: in the texels' own type (a 32-bit integer exactly: float32 holds 24 bits of it; a cube array's
    layer-face is read through GL_FLOAT, float32 either way)."""
    info = FORMATS[r.texture_format]
    w, h = r.level_size(mip)
    dtype, comps = (np.float32, 1) if info.is_depth else (_DTYPES[info.dtype], info.components)
    if r.dimension == "cube_array":  # not a moderngl texture: one layer-face through OpenGL 4.5's sub-image read
        return _read_layer_face(tex, r, mip, layer)
    if r.dimension == "cube":
        data = np.frombuffer(tex.read(layer), dtype=dtype)
    elif r.dimension in ("2d_array", "3d"):
        data = np.frombuffer(tex.read(), dtype=dtype).reshape(r.layers, -1)[layer]
    else:
        data = np.frombuffer(tex.read(level=mip), dtype=dtype)
    arr = data.reshape(h, w, comps)
    if not raw:
        arr = arr.astype(np.float32) / 255.0 if info.kind == "unorm" and not info.is_depth else arr.astype(np.float32)
    return np.ascontiguousarray(arr[::-1])


# GL_RED, GL_RG, GL_RGB, GL_RGBA by components: the client format a texture is read or written as float32 in
GL_FORMATS_BY_COMPONENTS = {1: 0x1903, 2: 0x8227, 3: 0x1907, 4: 0x1908}
GL_DEPTH_COMPONENT, GL_FLOAT = 0x1902, 0x1406


def _read_layer_face(tex: Any, r: PlannedResource, mip: int, layer: int) -> np.ndarray:
    info = FORMATS[r.texture_format]
    w, h = r.level_size(mip)
    comps = 1 if info.is_depth else info.components
    out = np.empty((h, w, comps), np.float32)
    gl = tex.gl
    u, i = ctypes.c_uint, ctypes.c_int
    gl.glGetTextureSubImage.argtypes = [u, i, i, i, i, i, i, i, u, u, i, ctypes.c_void_p]
    fmt = GL_DEPTH_COMPONENT if info.is_depth else GL_FORMATS_BY_COMPONENTS[comps]
    gl.glGetTextureSubImage(tex.glo, mip, 0, 0, layer, w, h, 1, fmt, GL_FLOAT, out.nbytes, out.ctypes.data)
    return np.ascontiguousarray(out[::-1])


def resample(img: np.ndarray, size: tuple[int, int], nearest: bool) -> np.ndarray:
    """``img`` (h, w, c) at ``size`` (w, h): bilinear between texel centres, or nearest for integer data
    (an AOV of a half-resolution target, or a 64x1 debug buffer, shown at the output's size)."""
    h, w = img.shape[:2]
    W, H = size
    if (w, h) == (W, H):
        return img
    ys = (np.arange(H) + 0.5) * h / H - 0.5
    xs = (np.arange(W) + 0.5) * w / W - 0.5
    if nearest:
        yi = np.clip(np.round(ys).astype(int), 0, h - 1)
        xi = np.clip(np.round(xs).astype(int), 0, w - 1)
        return np.ascontiguousarray(img[yi][:, xi])
    y0 = np.clip(np.floor(ys).astype(int), 0, h - 1)
    x0 = np.clip(np.floor(xs).astype(int), 0, w - 1)
    y1, x1 = np.minimum(y0 + 1, h - 1), np.minimum(x0 + 1, w - 1)
    fy = np.clip(ys - y0, 0.0, 1.0)[:, None, None]
    fx = np.clip(xs - x0, 0.0, 1.0)[None, :, None]
    top = img[y0][:, x0] * (1 - fx) + img[y0][:, x1] * fx
    bottom = img[y1][:, x0] * (1 - fx) + img[y1][:, x1] * fx
    return np.ascontiguousarray((top * (1 - fy) + bottom * fy).astype(np.float32))
