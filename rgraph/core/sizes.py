"""Image sizes: the limits every layer checks against and the ``WIDTHxHEIGHT`` syntax of the command line."""

from __future__ import annotations

import re

from .errors import Loc, UsageError
from .limits import MAX_TEXTURE_SIZE

__all__ = ["MAX_TEXTURE_SIZE", "DEFAULT_SIZE", "parse_size", "mip_size", "level_layers"]

DEFAULT_SIZE = (1280, 720)

_SIZE = re.compile(r"^\s*(\d{1,9})\s*[xX]\s*(\d{1,9})\s*$")


def parse_size(text: str) -> tuple[int, int]:
    """``1920x1080`` -> (1920, 1080); anything else is a usage error."""
    m = _SIZE.match(text)
    if not m:
        raise UsageError.at(Loc("--size", 1, 1), f"expected WIDTHxHEIGHT (e.g. 1280x720), got {text!r}", "bad-size")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("--size", 1, 1), f"size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE} per side", "bad-size")
    return w, h


def mip_size(size: tuple[int, int], mip: int) -> tuple[int, int]:
    """The size of mip level ``mip`` of a texture of ``size``: each level halves, rounding down, never below 1."""
    return max(1, size[0] >> mip), max(1, size[1] >> mip)


def level_layers(dimension: str, layers: int, mip: int) -> int:
    """The layers of mip level ``mip``: a 3D texture's depth halves with its levels, a cube's six faces and an
    array's layers do not."""
    return max(1, layers >> mip) if dimension == "3d" else layers
