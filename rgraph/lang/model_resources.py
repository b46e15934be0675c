"""The pipeline language: the models of ``resources:`` — textures and buffers, some generated from data
(SSAO kernels, noise, the scene's environment, per-frame globals) — told apart by ``type`` and ``generator``."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag, model_validator
from pydantic_core import PydanticCustomError

from .model_base import Filter, Strict, Wrap
from .values import FloatOrExpr, FormatOrExpr, IntOrExpr

__all__ = ["TextureResource", "NoiseTexture", "EnvironmentTexture", "FileTexture", "MaterialTextures", "MaterialLayersBuffer",
           "BufferResource", "KernelBuffer", "FrameBuffer",
           "Resource", "RESOURCE_TAGS"]



class TextureResource(Strict):
    """A texture: 2D (the default), a cube map, a 2D array or a 3D texture, with one mip level or a chain;
    transient unless ``persistent``, so it may share memory with others."""

    type: Literal["texture"]
    format: FormatOrExpr = Field(description="texel format, or '${param}'")
    dimension: Literal["2d", "cube", "2d_array", "3d", "cube_array"] = Field(
        default="2d", description="2d; cube (six square faces, layers 0..5 = +x, -x, +y, -y, +z, -z); "
        "2d_array (layers:); 3d (depth:); cube_array (layers: cubes, layer-face 6*cube+face)")
    layers: IntOrExpr | None = Field(default=None, description="array layers of a 2d_array texture, cubes of a "
                                     "cube_array")
    depth: IntOrExpr | None = Field(default=None, description="depth (slices) of a 3d texture")
    mips: IntOrExpr | Literal["full"] = Field(
        default=1, description="mip levels: a number, or full (down to 1x1); each level halves the size")
    scale: FloatOrExpr | None = Field(default=None, description="size relative to the output")
    size: tuple[IntOrExpr, IntOrExpr] | None = Field(default=None, description="absolute size [w, h]")
    filter: Filter | None = Field(default=None, description="default: linear for float formats, nearest otherwise")
    wrap: Wrap = "clamp"
    persistent: bool = Field(default=False, description="never aliased with another texture")
    history: bool = Field(default=False, description="keep last frame's contents: passes read them (read-only) as "
                          "'<name>@prev'; the first frame sees 'clear'")
    clear: list[float] | None = Field(default=None, min_length=1, max_length=4,
                                      description="what '<name>@prev' holds on the first frame (default 0)")
    description: str = ""

    @model_validator(mode="after")
    def _one_size(self) -> TextureResource:
        if self.scale is not None and self.size is not None:
            raise PydanticCustomError("invalid_value", "give either 'scale' or 'size', not both")
        return self  # layers/depth against the dimension: checked where they are, by the compiler


class NoiseTexture(Strict):
    """A small tiling texture of random vectors, generated from a seed (SSAO's rotation noise)."""

    type: Literal["texture"]
    generator: Literal["noise"]
    size: IntOrExpr = 4
    seed: IntOrExpr = 0
    mode: Literal["rotation", "tangent", "uniform", "signed"] = Field(
        default="rotation", description="rotation: unit xy, z=0 (a rotation about the normal); tangent: xy in "
        "[-1,1), z=0, not unit (the classic tutorial's noise; Gram-Schmidt makes it a rotation too); "
        "uniform: [0,1); signed: [-1,1)")
    format: Literal["rgba16f", "rgba32f"] = "rgba32f"
    filter: Filter = "nearest"
    wrap: Wrap = "repeat"
    description: str = ""


class EnvironmentTexture(Strict):
    """The scene's environment (its ``environment:``) resampled to an equirectangular texture of ``size``,
    uploaded once with its mip chain; black where the scene has none."""

    type: Literal["texture"]
    generator: Literal["environment"]
    size: tuple[IntOrExpr, IntOrExpr] = (512, 256)
    format: Literal["rgba16f", "rgba32f"] = "rgba16f"
    filter: Filter = "mipmap"
    wrap: Wrap = "repeat"
    description: str = ""


class MaterialTextures(Strict):
    """The scene's material images as one 2D array texture (a layer each, linear, with mip chains), for a
    pass that shades every material at once; its ``MaterialLayers`` buffer names each object's layers.
    Sized by the scene: its largest image's side, at most ``size``; a layer per distinct image."""

    type: Literal["texture"]
    generator: Literal["material_textures"]
    size: IntOrExpr = Field(default=2048, description="the most texels a side (larger images are box-filtered down)")
    format: Literal["rgba16f", "rgba32f"] = "rgba16f"
    filter: Filter = "mipmap"
    wrap: Wrap = "repeat"
    description: str = ""


class MaterialLayersBuffer(Strict):
    """Per scene object, the layer of each material slot's image in the ``material_textures`` array (-1 for
    none): ``layout(std430) readonly buffer MaterialLayers { ivec4 material_layers[]; }``, two entries an
    object (base colour, metallic-roughness, normal, occlusion; emissive)."""

    type: Literal["buffer"]
    generator: Literal["material_layers"]
    usage: Literal["storage"] = "storage"
    description: str = ""


class FileTexture(Strict):
    """An image file as a texture, uploaded once per plan: its size from the file, its texels decoded to
    linear light (``color: srgb``, the default for PNG and JPEG; EXR and HDR are linear)."""

    type: Literal["texture"]
    file: str = Field(description="an .exr, .hdr, .png or .jpg file, relative to the file that names it (and inside its folder)")
    color: Literal["linear", "srgb"] | None = Field(default=None, description="how the file encodes its values "
                                                    "(default: srgb for .png/.jpg, linear otherwise)")
    format: Literal["rgba16f", "rgba32f"] = "rgba16f"
    mips: IntOrExpr | Literal["full"] = Field(default=1, description="levels built from the file's (full: down to 1x1)")
    filter: Filter | None = None
    wrap: Wrap = "clamp"
    description: str = ""


class BufferResource(Strict):
    """A plain uniform or storage buffer: ``size`` bytes written by passes, or constant ``data``."""

    type: Literal["buffer"]
    usage: Literal["uniform", "storage"] = "storage"
    size: IntOrExpr | None = None
    data: list[float] | list[list[float]] | str | None = Field(
        default=None, description="constant contents, uploaded once: numbers (a flat list, or rows padded to vec4 "
        "as std140 wants), or a .npy file next to the pipeline file")
    dtype: Literal["float32", "int32", "uint32"] = Field(default="float32", description="what the numbers become")
    carried: bool = Field(
        default=False, description="its contents carry to the next frame: zero when allocated, then whatever the "
        "frame's passes leave (a pass may leave it as the next frame's first writer expects, sparing a clear "
        "pass; a read_write pass declared before the frame's other writers reads last frame's)")
    description: str = ""

    @model_validator(mode="after")
    def _size_or_data(self) -> BufferResource:
        if (self.size is None) == (self.data is None):
            raise PydanticCustomError("invalid_value", "give exactly one of 'size' and 'data'")
        if self.carried and self.data is not None:
            raise PydanticCustomError("invalid_value", "a constant 'data' buffer cannot be 'carried' (nothing writes it)")
        return self


class KernelBuffer(Strict):
    """Hemisphere sample kernel (z >= 0, denser near the origin), as vec4[count]."""

    type: Literal["buffer"]
    generator: Literal["ssao_kernel"]
    count: IntOrExpr = 64
    seed: IntOrExpr = 0
    min_scale: float = Field(default=0.1, gt=0.0, le=1.0)
    falloff: Literal["quadratic", "linear", "none"] = Field(
        default="quadratic", description="sample lengths from min_scale to 1 along the kernel: quadratic crowds "
        "them near the origin (the usual choice), linear spreads them, none puts every sample at length 1")
    usage: Literal["uniform", "storage"] = "uniform"
    description: str = ""


class FrameBuffer(Strict):
    """Per-frame globals from the scene and camera: matrices, viewport, lights, ambient."""

    type: Literal["buffer"]
    generator: Literal["frame"]
    usage: Literal["uniform"] = "uniform"
    description: str = ""


def _resource_tag(value: Any) -> str:
    if isinstance(value, dict):
        if "file" in value and value.get("type") == "texture":
            return "texture:file"
        gen = value.get("generator")
        return f"{value.get('type')}:{gen}" if gen is not None else str(value.get("type"))
    if isinstance(value, FileTexture):
        return "texture:file"
    gen = getattr(value, "generator", None)  # a model instance (when a Pipeline is serialised)
    return f"{getattr(value, 'type', '')}:{gen}" if gen is not None else str(getattr(value, "type", ""))


RESOURCE_TAGS = {
    "texture": TextureResource,
    "texture:noise": NoiseTexture,
    "texture:environment": EnvironmentTexture,
    "texture:file": FileTexture,
    "texture:material_textures": MaterialTextures,
    "buffer:material_layers": MaterialLayersBuffer,
    "buffer": BufferResource,
    "buffer:ssao_kernel": KernelBuffer,
    "buffer:frame": FrameBuffer,
}

Resource = Annotated[
    Annotated[TextureResource, Tag("texture")] | Annotated[NoiseTexture, Tag("texture:noise")]
    | Annotated[EnvironmentTexture, Tag("texture:environment")] | Annotated[FileTexture, Tag("texture:file")]
    | Annotated[BufferResource, Tag("buffer")] | Annotated[KernelBuffer, Tag("buffer:ssao_kernel")]
    | Annotated[FrameBuffer, Tag("buffer:frame")] | Annotated[MaterialTextures, Tag("texture:material_textures")]
    | Annotated[MaterialLayersBuffer, Tag("buffer:material_layers")],
    Discriminator(_resource_tag),
]

