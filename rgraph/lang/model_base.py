"""The pipeline language's building blocks shared by its models: the strict base model, names, and the
texture sampling enums."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, StringConstraints

__all__ = ["Strict", "IDENT", "Ident", "Filter", "Wrap"]

IDENT = r"^[A-Za-z_][A-Za-z0-9_]*$"
Ident = Annotated[str, StringConstraints(pattern=IDENT)]
# mipmap = trilinear: over the texture's mip chain; anisotropic: trilinear with up to 8x anisotropy, as the
# raster passes sample the scene's material textures
Filter = Literal["linear", "nearest", "mipmap", "trilinear", "anisotropic"]
Wrap = Literal["clamp", "repeat", "mirror", "border"]


class Strict(BaseModel):
    """Base model: unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", populate_by_name=True)
