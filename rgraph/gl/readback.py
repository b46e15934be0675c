"""Reading a texture back as float32 (h, w, c), row 0 at the top (OpenGL's row 0 is the bottom)."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..compiler.plan import PlannedResource
from ..core.formats import FORMATS

__all__ = ["read_texture"]

_DTYPES = {"f1": np.uint8, "f2": np.float16, "f4": np.float32, "u1": np.uint8, "u2": np.uint16, "u4": np.uint32,
           "i4": np.int32}


def read_texture(tex: Any, r: PlannedResource) -> np.ndarray:
    info = FORMATS[r.texture_format]
    w, h = r.texture_size
    if info.is_depth:
        arr = np.frombuffer(tex.read(), dtype=np.float32).reshape(h, w, 1)
    else:
        arr = np.frombuffer(tex.read(), dtype=_DTYPES[info.dtype]).reshape(h, w, info.components)
        arr = arr.astype(np.float32) / 255.0 if info.kind == "unorm" else arr.astype(np.float32)
    return np.ascontiguousarray(arr[::-1])
