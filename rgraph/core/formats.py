"""Texture formats: what each one is, how big a texel is, and how it may be used.

Pure data shared by the compiler (hazard checks, memory accounting) and the
executor (which maps them onto moderngl dtypes and GL internal formats).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

__all__ = ["FormatInfo", "FORMATS", "FORMAT_NAMES", "FormatName"]

FormatName = Literal[
    "r8", "rg8", "rgba8",
    "r16f", "rg16f", "rgba16f",
    "r32f", "rg32f", "rgba32f",
    "r8ui", "r16ui", "r32ui", "rg32ui", "rgba8ui", "rgba32ui", "r32i",
    "depth24", "depth32f",
]


@dataclass(frozen=True)
class FormatInfo:
    """How a format behaves: its class, component count, bytes per texel, GL names."""

    name: str
    kind: Literal["float", "unorm", "uint", "int", "depth"]
    components: int
    bytes_per_texel: int
    dtype: str  # moderngl dtype of one component
    gl_internal: int  # GL internal format enum
    image_qualifier: str | None  # GLSL layout qualifier for image load/store, None if not allowed

    @property
    def is_depth(self) -> bool:
        return self.kind == "depth"

    @property
    def is_integer(self) -> bool:
        return self.kind in ("uint", "int")

    @property
    def glsl_sampler_prefix(self) -> str:
        """``u`` for usampler, ``i`` for isampler, ``''`` for float samplers."""
        return {"uint": "u", "int": "i"}.get(self.kind, "")


def _f(name: str, kind: str, comps: int, bpt: int, dtype: str, gl: int, image: bool = True) -> FormatInfo:
    return FormatInfo(name, kind, comps, bpt, dtype, gl, name if image else None)  # type: ignore[arg-type]


FORMATS: dict[str, FormatInfo] = {
    f.name: f
    for f in [
        _f("r8", "unorm", 1, 1, "f1", 0x8229),
        _f("rg8", "unorm", 2, 2, "f1", 0x822B),
        _f("rgba8", "unorm", 4, 4, "f1", 0x8058),
        _f("r16f", "float", 1, 2, "f2", 0x822D),
        _f("rg16f", "float", 2, 4, "f2", 0x822F),
        _f("rgba16f", "float", 4, 8, "f2", 0x881A),
        _f("r32f", "float", 1, 4, "f4", 0x822E),
        _f("rg32f", "float", 2, 8, "f4", 0x8230),
        _f("rgba32f", "float", 4, 16, "f4", 0x8814),
        _f("r8ui", "uint", 1, 1, "u1", 0x8232),
        _f("r16ui", "uint", 1, 2, "u2", 0x8234),
        _f("r32ui", "uint", 1, 4, "u4", 0x8236),
        _f("rg32ui", "uint", 2, 8, "u4", 0x823C),
        _f("rgba8ui", "uint", 4, 4, "u1", 0x8D7C),
        _f("rgba32ui", "uint", 4, 16, "u4", 0x8D70),
        _f("r32i", "int", 1, 4, "i4", 0x8235),
        _f("depth24", "depth", 1, 4, "f4", 0x81A6, image=False),
        _f("depth32f", "depth", 1, 4, "f4", 0x8CAC, image=False),
    ]
}

FORMAT_NAMES: tuple[str, ...] = tuple(FORMATS)
