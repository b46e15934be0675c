"""EXR files through OpenImageIO (float32, linear, named channels) and atomic writes.

Writes are atomic: data goes to a temporary file next to the target, which is renamed over it only
when complete, so a failed run leaves nothing half-written.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.atomic import atomic_path
from ..core.errors import ImageError, Loc
from ..core.paths import is_file

__all__ = ["write_exr", "write_channels", "read_exr", "EXRImage", "channel_names", "atomic_path", "require_suffix"]


def channel_names(aovs: dict[str, tuple[list[str], np.ndarray]]) -> list[str]:
    names = ["R", "G", "B", "A"]
    for name, (chans, _) in aovs.items():
        names += [name if ch == "" else f"{name}.{ch}" for ch in chans]
    return names


def write_exr(path: str | os.PathLike[str], color: np.ndarray, aovs: dict[str, tuple[list[str], np.ndarray]],
              metadata: dict[str, str] | None = None) -> list[str]:
    """Write RGBA plus AOV channels as one float32 EXR; returns the channel names."""
    planes = [color[..., :4]] + [data for _, data in aovs.values()]
    names = channel_names(aovs)
    write_channels(path, np.concatenate(planes, axis=2), names, metadata)
    return names


def require_suffix(path: str | os.PathLike[str], suffix: str, what: str) -> None:
    """A writer's output named for what it writes: OpenImageIO picks the format by the extension, so
    ``x.txt`` would fail with the temporary file's name, and PNG bytes in ``x.jpg`` would mislead."""
    if Path(path).suffix.lower() != suffix:
        raise ImageError.at(Loc(str(path)), f"{what} is written to a {suffix} file, got {str(path)!r}", "bad-output")


def write_channels(path: str | os.PathLike[str], pixels: np.ndarray, names: Sequence[str],
                   metadata: dict[str, str] | None = None) -> None:
    """Write (h, w, c) float32 pixels with the given channel names, atomically, as an EXR."""
    import OpenImageIO as oiio

    require_suffix(path, ".exr", "an EXR")
    h, w, c = pixels.shape
    pixels = np.ascontiguousarray(pixels.astype(np.float32))
    spec = oiio.ImageSpec(w, h, c, oiio.FLOAT)
    spec.channelnames = tuple(names)
    if "A" in names:
        spec.alpha_channel = list(names).index("A")
    spec.attribute("compression", "zip")
    for k, v in (metadata or {}).items():
        spec.attribute(f"rgraph:{k}", v if isinstance(v, str) else json.dumps(v, sort_keys=True, default=str))
    with atomic_path(path) as tmp:
        out = oiio.ImageOutput.create(str(tmp))
        if out is None or not out.open(str(tmp), spec):
            raise ImageError.at(Loc(str(path)), f"cannot write image: {oiio.geterror() or (out and out.geterror())}", "io")
        ok = out.write_image(pixels)
        out.close()
        if not ok:
            raise ImageError.at(Loc(str(path)), f"cannot write image: {out.geterror()}", "io")


@dataclass
class EXRImage:
    pixels: np.ndarray  # (h, w, c) float32
    channels: list[str]
    metadata: dict[str, str]
    origin: tuple[int, int] = (0, 0)  # the data window's corner (EXR may shift it)
    parts: int = 1  # subimages in the file (only the first is read)

    def channel(self, name: str) -> np.ndarray:
        return self.pixels[..., self.channels.index(name)]

    def group(self, prefix: str) -> np.ndarray:
        """All channels ``prefix.X`` (or the single channel ``prefix``) as (h, w, k)."""
        idx = [i for i, c in enumerate(self.channels) if c == prefix or c.startswith(prefix + ".")]
        if not idx:
            raise KeyError(prefix)
        return self.pixels[..., idx]


MAX_IMAGE_VALUES = 16384 * 16384 * 32  # what rgraph can write (a 16K image with 32 channels), read as float32


def _first_line(text: str | None, default: str) -> str:
    lines = [line for line in (text or "").splitlines() if line.strip()]
    return lines[0] if lines else default


def read_exr(path: str | os.PathLike[str]) -> EXRImage:
    """Read any image OpenImageIO understands as float32 with its channel names."""
    import OpenImageIO as oiio

    p = Path(path)
    if not str(path):
        raise ImageError.at(Loc("''"), "an empty file name", "io")
    if not is_file(p):
        raise ImageError.at(Loc(str(path)), "no such image file", "io")
    inp = oiio.ImageInput.open(str(p))
    if inp is None:
        raise ImageError.at(Loc(str(path)), f"cannot read image: {_first_line(oiio.geterror(), 'not an image')}", "io")
    try:
        spec = inp.spec()
        if spec.width * spec.height * spec.nchannels > MAX_IMAGE_VALUES:
            raise ImageError.at(Loc(str(path)), f"image of {spec.width}x{spec.height}x{spec.nchannels} values is too large",
                                "io")
        data = inp.read_image(oiio.FLOAT)
        if data is None or inp.has_error:
            why = _first_line(inp.geterror(), "truncated or corrupted")
            raise ImageError.at(Loc(str(path)), f"cannot read image: {why}", "io")
        meta = {a.name[len("rgraph:"):]: str(a.value) for a in spec.extra_attribs if a.name.startswith("rgraph:")}
        arr = np.asarray(data, dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels)
        parts = 1
        while parts < 64 and inp.seek_subimage(parts, 0):
            parts += 1
        return EXRImage(arr, list(spec.channelnames), meta, (int(spec.x), int(spec.y)), parts)
    finally:
        inp.close()


# --------------------------------------------------------------- previews
