"""Image files a pipeline declares as textures (``{type: texture, file: lut.exr}``): read once, checked.

EXR and HDR files are linear; PNG and JPEG are sRGB-encoded unless the pipeline says ``color: linear``
(a normal map, a LUT stored in 8 bits). Every file becomes float32 RGBA, decoded to linear light, row 0
at the bottom as OpenGL's textures have it. Bounded: at most MAX_FILE_TEXTURE_PIXELS pixels and 4
channels are read, and a file whose header says more is refused before its pixels are.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import Loc, PipelineError, RGraphError
from ..core.native_stderr import native_stderr_quiet
from ..core.paths import is_file

__all__ = ["open_image", "image_header", "read_image_file", "MAX_FILE_TEXTURE_PIXELS", "ENCODED_SUFFIXES"]

MAX_FILE_TEXTURE_PIXELS = 8192 * 8192
ENCODED_SUFFIXES = frozenset({".png", ".jpg", ".jpeg"})  # sRGB-encoded 8-bit images by default


def open_image(path: Path, where: Loc, what: str, error: type[RGraphError], rules: tuple[str, str],
               config: Any = None) -> Any:
    """An OpenImageIO reader of ``path`` (a ``what`` the message names), or one located error: ``rules``
    are (missing, unreadable)."""
    oiio = __import__("OpenImageIO")
    if not is_file(path):
        raise error.at(where, f"{what} not found: {path.name}", rules[0])
    with native_stderr_quiet():  # libpng's own "libpng error" line: the located one below says it
        inp = oiio.ImageInput.open(str(path), config) if config is not None else oiio.ImageInput.open(str(path))
    if inp is None:
        raise error.at(where, f"cannot read {what} {path.name}: {oiio.geterror()}", rules[1])
    return inp


def image_header(path: Path, where: Loc) -> tuple[int, int, int]:
    """(width, height, channels) of an image file, refusing one past the limits before reading pixels."""
    inp = open_image(path, where, "texture file", PipelineError, ("missing-file", "bad-file"))
    try:
        spec = inp.spec()
        w, h, c = spec.width, spec.height, spec.nchannels
    finally:
        inp.close()
    if not (1 <= w and 1 <= h and w * h <= MAX_FILE_TEXTURE_PIXELS and 1 <= c):
        raise PipelineError.at(where, f"texture file {path.name} is {w}x{h}: at most {MAX_FILE_TEXTURE_PIXELS} pixels",
                               "bad-file")
    return w, h, c


def read_image_file(path: Path, where: Loc, srgb: bool) -> np.ndarray:
    """The image as (h, w, 4) float32 linear RGBA, row 0 at the bottom (one channel fills R, G and B;
    a missing alpha is 1); sRGB-decoded when ``srgb``; finite."""
    oiio = __import__("OpenImageIO")
    w, h, c = image_header(path, where)
    config = oiio.ImageSpec()
    config.attribute("oiio:UnassociatedAlpha", 1)  # a PNG's colour as stored, not multiplied by its alpha
    inp = open_image(path, where, "texture file", PipelineError, ("missing-file", "bad-file"), config)
    try:
        with native_stderr_quiet():
            pixels = inp.read_image(0, 0, 0, min(c, 4), format="float")
    finally:
        inp.close()
    if pixels is None:
        raise PipelineError.at(where, f"cannot read texture file {path.name}", "bad-file")
    img = np.asarray(pixels, np.float32).reshape(h, w, min(c, 4))
    rgba = np.ones((h, w, 4), np.float32)
    rgba[..., :3] = img[..., :1] if img.shape[2] == 1 else img[..., :3] if img.shape[2] >= 3 else img[..., :1]
    if img.shape[2] == 2:
        rgba[..., 1] = img[..., 1]
        rgba[..., 2] = 0.0
    if img.shape[2] == 4:
        rgba[..., 3] = img[..., 3]
    if srgb:
        c3 = rgba[..., :3]
        rgba[..., :3] = np.where(c3 <= 0.04045, c3 / 12.92, ((c3 + 0.055) / 1.055) ** 2.4)
    if not np.all(np.isfinite(rgba)):
        raise PipelineError.at(where, f"texture file {path.name} has non-finite pixels", "bad-file")
    return np.ascontiguousarray(rgba[::-1])
