"""The pipeline language: pydantic models of a pipeline file.

A pipeline declares ``params``, ``resources`` (textures and buffers, some of
them *generated* from data: SSAO kernels, noise, per-frame globals),
``passes`` (raster, fullscreen or compute, each with the resources it reads
and writes) and ``outputs`` (the final image and named AOVs). Unknown keys
are rejected everywhere so that a typo is an error, not a silent default.

Numbers that may depend on params are written ``"${expr}"``; they are kept as
strings here and evaluated by the compiler, which knows the params.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import Annotated, Any, Literal, get_args

from pydantic import (
    BeforeValidator,
    Field,
    PlainValidator,
    StringConstraints,
    WithJsonSchema,
    model_validator,
)
from pydantic_core import PydanticCustomError

from .model_base import IDENT, Filter, Ident, Strict, Wrap
from .model_resources import (
    BufferResource,
    EnvironmentTexture,
    FrameBuffer,
    KernelBuffer,
    NoiseTexture,
    Resource,
    TextureResource,
)
from .params import coerce_param
from .values import BoolOrExpr, FloatOrExpr, IntOrExpr, Scalar, UniformValue, enum_or_expr, enum_or_expr_schema

__all__ = [
    "Strict", "Param", "TextureResource", "NoiseTexture", "EnvironmentTexture", "BufferResource", "KernelBuffer", "FrameBuffer",
    "Resource", "ColorTarget", "DepthTarget", "SamplerBinding", "ImageBinding", "BufferBinding",
    "SceneDraw", "Dispatch", "RasterPass", "FullscreenPass", "ComputePass", "Pass", "PASS_MODELS", "AOV", "Outputs",
    "Pipeline", "PIPELINE_KEYS", "BarrierName", "IDENT", "PARAM_NAME",
]

PARAM_NAME = r"^[a-z_][a-z0-9_]*(\.[a-z_][a-z0-9_]*)*$"

ParamName = Annotated[str, StringConstraints(pattern=PARAM_NAME)]


LAYER_VIEW = ("the array layer it renders to (a 2d_array texture); of a cube_array, the cube (with 'face') or "
              "the layer-face 6 x cube + face (alone)")


class Param(Strict):
    """A typed, overridable knob: ``--set name=value`` on the command line."""

    type: Literal["int", "float", "bool", "str", "enum", "vec2", "vec3", "vec4"]
    default: Any
    min: float | None = None
    max: float | None = None
    choices: list[str] | None = None
    unit: Literal["length"] | None = Field(default=None, description="'length': a distance in scene units; with a "
                                           "scene, plan and lint --scene warn when it is out of scale with it")
    tune: bool = Field(default=False, description="an enum or bool whose value the device profile picks (the "
                       "fastest measured by 'rgraph tune' on this device); --set overrides it")
    description: str = ""

    @model_validator(mode="after")
    def _check(self) -> Param:
        if self.type == "enum" and not self.choices:
            raise PydanticCustomError("invalid_value", "an enum param needs 'choices'")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise PydanticCustomError("invalid_value", f"min {self.min} is greater than max {self.max}")
        if self.tune and self.type not in ("enum", "bool"):
            raise PydanticCustomError("invalid_value", "only an enum or bool param can be tuned: 'rgraph tune' "
                                      "times each of its values")
        coerce_param(self, self.default, "default")
        return self


# ------------------------------------------------------------------- passes

LOAD_OPS = ("clear", "load", "dont_care")
STORE_OPS = ("store", "dont_care")
COMPARE_OPS = ("never", "less", "equal", "less_equal", "greater", "not_equal", "greater_equal", "always")
LoadOp = Literal["clear", "load", "dont_care"]
StoreOp = Literal["store", "dont_care"]
CompareOp = Literal["never", "less", "equal", "less_equal", "greater", "not_equal", "greater_equal", "always"]
# an attachment's ops as written: one of the ops or an expression (the compiler evaluates and checks it)
LoadOpOrExpr = Annotated[str, PlainValidator(enum_or_expr(LOAD_OPS)), WithJsonSchema(enum_or_expr_schema(LOAD_OPS))]
StoreOpOrExpr = Annotated[str, PlainValidator(enum_or_expr(STORE_OPS)), WithJsonSchema(enum_or_expr_schema(STORE_OPS))]
CompareOpOrExpr = Annotated[str, PlainValidator(enum_or_expr(COMPARE_OPS)),
                            WithJsonSchema(enum_or_expr_schema(COMPARE_OPS))]

BarrierName = Literal[
    "vertex_attrib_array", "element_array", "uniform", "texture_fetch", "shader_image_access", "command",
    "pixel_buffer", "texture_update", "buffer_update", "framebuffer", "transform_feedback", "atomic_counter",
    "shader_storage",
]
"""glMemoryBarrier bits by name (their GL values live in :mod:`rgraph.gl.state`)."""


class ColorTarget(Strict):
    """A colour attachment with its load/store ops (OGRE-next style)."""

    target: str
    mip: IntOrExpr | None = Field(default=None, description="the mip level it renders to (default: 0)")
    layer: IntOrExpr | None = Field(default=None, description=LAYER_VIEW)
    face: IntOrExpr | None = Field(default=None, description="the cube face it renders to (0..5 = +x, -x, +y, -y, +z, -z)")
    generate_mips: BoolOrExpr = Field(default=False, description="after the pass, build the texture's mip chain from the "
                                "level it renders (level 0 of a texture with mips)")
    load: LoadOpOrExpr = "clear"
    store: StoreOpOrExpr = "store"
    clear: list[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0], min_length=1, max_length=4)


class DepthTarget(Strict):
    """The depth attachment: load/store, test, compare op and write mask."""

    target: str
    mip: IntOrExpr | None = Field(default=None, description="the mip level it renders to (default: 0)")
    layer: IntOrExpr | None = Field(default=None, description=LAYER_VIEW)
    face: IntOrExpr | None = Field(default=None, description="the cube face it renders to (0..5 = +x, -x, +y, -y, +z, -z)")
    load: LoadOpOrExpr = "clear"
    store: StoreOpOrExpr = "store"
    clear: float = Field(default=1.0, ge=0.0, le=1.0)
    test: bool = True
    compare: CompareOpOrExpr = "less"
    write: bool = True
    bias: tuple[FloatOrExpr, FloatOrExpr] = Field(default=(0.0, 0.0), description="depth bias [slope, constant] "
                                                  "(glPolygonOffset: factor x the depth slope + units x the smallest "
                                                  "step): a shadow map's pass against acne")


class SamplerBinding(Strict):
    """A texture sampled through a named sampler uniform."""

    texture: str
    mip: IntOrExpr | None = Field(default=None, description="read only this mip level (default: the whole chain); "
                                  "its lookups are clamped to it and <NAME>_MIP names it for texelFetch/textureSize")
    filter: Filter | None = None
    wrap: Wrap | None = None
    optional: bool = Field(default=False, description="if the producer is culled, leave unbound and undefine HAS_<NAME>")
    when: str | None = Field(default=None, description="bind only when this holds (else unbound, HAS_<NAME> undefined)")
    local: bool = Field(default=False, description="read only at the invocation's own pixel (texelFetch at its "
                        "coordinate): an output of this pass may then take the texture's memory if this pass reads it last")
    compare: CompareOp | None = Field(default=None, description="depth comparison (a sampler2DShadow): the texture "
                                      "lookup returns ref <op> depth, filtered (hardware PCF with filter: linear)")
    border: list[float] | None = Field(default=None, min_length=1, max_length=4,
                                       description="border colour for wrap: border (default 0; a shadow map wants 1)")


class ImageBinding(Strict):
    """A texture accessed with imageLoad/imageStore."""

    image: str
    access: Literal["read", "write", "read_write"]
    mip: IntOrExpr | None = Field(default=None, description="the mip level it binds (default: 0: an image binds one level)")
    layer: IntOrExpr | None = Field(default=None, description="the array layer it binds (default: every layer, "
                                    "an image2DArray)")
    face: IntOrExpr | None = Field(default=None, description="the cube face it binds (0..5 = +x, -x, +y, -y, +z, -z; "
                                   "default: all six, an imageCube)")
    generate_mips: BoolOrExpr = Field(default=False, description="after the pass, build the texture's mip chain from the "
                                "level it stores (level 0 of a texture with mips)")
    optional: bool = Field(default=False, description="write-only: when no later pass or output reads the image, "
                           "leave it unbound (HAS_<NAME> undefined: guard the store) and never allocate it")


class BufferBinding(Strict):
    """A uniform or storage block bound to a buffer resource."""

    buffer: str
    access: Literal["read", "write", "read_write"] = "read"
    optional: bool = False
    when: str | None = Field(default=None, description="bind only when this holds (else unbound, HAS_<NAME> undefined)")


def _shorthand(key: str, binding: type) -> Any:
    """A binding given as the resource's name alone (``u_src: hdr``) means ``{key: name}``; the JSON
    Schema says both forms are accepted (editors must not mark the short one)."""
    def expand(value: Any) -> Any:
        if isinstance(value, dict):
            return {k: ({key: v} if isinstance(v, str) else v) for k, v in value.items()}
        return value

    return BeforeValidator(expand, json_schema_input_type=dict[str, binding | str])  # type: ignore[valid-type]


class SceneDraw(Strict):
    """Which scene objects a raster pass draws: all, or those of some material models and/or tags."""

    materials: list[str] | None = Field(default=None, description="material models to draw (default: all)")
    tags: list[str] | None = Field(default=None, description="draw only objects with one of these tags (default: all)")
    uniforms: dict[str, UniformValue] = Field(
        default_factory=dict, description="uniforms set before each object's draw, from ${object.<property>} "
                                          "(object.model, object.albedo, ... built in): one draw call per object")
    defaults: dict[Ident, UniformValue] = Field(
        default_factory=dict, description="object.<name> for objects without that property")


def _light_ref(v: Any) -> int | str:
    if isinstance(v, bool) or not isinstance(v, (int, str)):
        raise PydanticCustomError("wrong_type", f"expected a light's name or index, got {v!r}")
    return v


LightRef = Annotated[int | str, PlainValidator(_light_ref)]


class PassCamera(Strict):
    """The camera a raster pass renders from, instead of the scene's: a light's view."""

    light: LightRef | None = Field(default=None, description="a light's name or index in the scene (or ${...})")
    shadow: IntOrExpr | None = Field(default=None, description="the scene's i-th shadow map (lights with shadow: in "
                                                              "order; a point light's six faces in order)")
    face: IntOrExpr | None = Field(default=None, description="with light: a point light's cube face, 0..5 "
                                                            "(+X -X +Y -Y +Z -Z); default 0")

    @model_validator(mode="after")
    def _one(self) -> PassCamera:
        if (self.light is None) == (self.shadow is None):
            raise PydanticCustomError("invalid_value", "give exactly one of 'light' and 'shadow'")
        return self


def _scene_draw(value: Any) -> Any:
    if value == "scene":
        return {}
    return value


_LocalSize = Annotated[int, Field(ge=1, le=1024)]  # each work-group side (their product: at most 1024, checked later)


class Dispatch(Strict):
    """Compute work size: one invocation per texel of ``over``, or explicit ``groups``."""

    over: str | None = None
    mip: IntOrExpr | None = Field(default=None, description="with over: one invocation per texel of this mip level")
    groups: tuple[IntOrExpr, IntOrExpr, IntOrExpr] | None = None
    local_size: tuple[_LocalSize, _LocalSize] = (8, 8)

    @model_validator(mode="after")
    def _one(self) -> Dispatch:
        if (self.over is None) == (self.groups is None):
            raise PydanticCustomError("invalid_value", "give exactly one of 'over' and 'groups'")
        return self


class Repeat(Strict):
    """Run a pass ``count`` times; copy ``i`` sees ``repeat.index`` = i, ``repeat.count``, and with ``pingpong``
    ``repeat.read`` = pingpong[i % 2] and ``repeat.write`` = pingpong[(i + 1) % 2] (a blur chain)."""

    count: IntOrExpr
    pingpong: list[Ident] | None = Field(default=None, min_length=2, max_length=2)
    group: Ident | None = Field(default=None, description="passes of one group repeat together: copy i of each, "
                                                         "in declaration order, before copy i + 1")


class _PassBase(Strict):
    description: str = ""
    repeat: Repeat | None = Field(default=None, description="run the pass several times (ping-pong targets)")
    when: str | None = Field(default=None, description="condition on scene features and params")
    once: bool = Field(default=False, description="run on the first frame only and keep what it writes "
                                                  "(precomputation: IBL's irradiance, prefiltered maps, LUT)")
    defines: dict[Ident, Scalar] = Field(default_factory=dict)
    uniforms: dict[str, UniformValue] = Field(default_factory=dict)
    samplers: Annotated[dict[Ident, SamplerBinding], _shorthand("texture", SamplerBinding)] = Field(default_factory=dict)
    images: dict[Ident, ImageBinding] = Field(default_factory=dict)
    buffers: Annotated[dict[Ident, BufferBinding], _shorthand("buffer", BufferBinding)] = Field(default_factory=dict)
    barriers: list[BarrierName] | None = Field(
        default=None, description="memory barriers issued before this pass (checked against derived ones)"
    )


class RasterPass(_PassBase):
    """Draws scene geometry into attachments; a depth-only pass has no fragment shader."""

    kind: Literal["raster"]
    vertex: str
    fragment: str | None = None
    draw: Annotated[SceneDraw, BeforeValidator(_scene_draw, json_schema_input_type=SceneDraw | Literal["scene"])] = Field(
        default_factory=SceneDraw)
    color: list[ColorTarget] = Field(default_factory=list)
    depth: DepthTarget | None = None
    camera: PassCamera | None = Field(default=None, description="render from a light (default: the scene camera)")
    viewport: tuple[IntOrExpr, IntOrExpr, IntOrExpr, IntOrExpr] | None = Field(
        default=None, description="[x, y, width, height] of the targets it draws into and clears (default: all)")
    cull: Literal["none", "back", "front"] = "back"
    blend: Literal["none", "additive", "alpha"] = "none"


class FullscreenPass(_PassBase):
    """Draws one fullscreen triangle (screen-space effects, composition)."""

    kind: Literal["fullscreen"]
    fragment: str
    vertex: str | None = None
    color: list[ColorTarget] = Field(min_length=1)
    depth: DepthTarget | None = None
    blend: Literal["none", "additive", "alpha"] = "none"


class ComputePass(_PassBase):
    """Dispatches a compute shader; writes go through images or storage buffers."""

    kind: Literal["compute"]
    compute: str
    dispatch: Dispatch


Pass = Annotated[RasterPass | FullscreenPass | ComputePass, Field(discriminator="kind")]

# each registered pass kind's YAML model (the registry, rgraph/core/pass_kinds.py, says what the kind is)
PASS_MODELS: Mapping[str, type[_PassBase]] = MappingProxyType({
    get_args(m.model_fields["kind"].annotation)[0]: m for m in get_args(get_args(Pass)[0])})

# ------------------------------------------------------------------ outputs


class AOV(Strict):
    """A named image in the EXR: some components of a texture, as named channels."""

    texture: str
    select: Annotated[str, StringConstraints(pattern=r"^[rgba]{1,4}$")] = "rgb"
    channels: list[str] | None = Field(default=None, description="channel suffixes; default R,G,B,A or none for one")
    default: float | None = Field(default=None, description="value of every channel when the producer is culled (else an error)")
    description: str = ""

    @model_validator(mode="after")
    def _match(self) -> AOV:
        if self.channels is not None and len(self.channels) != len(self.select):
            raise PydanticCustomError(
                "invalid_value", f"{len(self.channels)} channel names for {len(self.select)} selected components"
            )
        return self


class Outputs(Strict):
    """What the pipeline produces: the final image and named AOVs."""

    color: str
    aovs: dict[Ident, AOV] = Field(default_factory=dict)


class FrameSettings(Strict):
    """What changes in the ``Frame`` block from one frame to the next."""

    jitter: Literal["none", "halton"] = Field(
        default="none", description="halton: the projection moves by a sub-pixel Halton(2, 3) offset each frame "
        "(u_jitter says which), for temporal anti-aliasing")
    samples: IntOrExpr = Field(default=16, description="offsets before the jitter sequence repeats (1..256)")


class Pipeline(Strict):
    """A whole pipeline file (after ``extends``/``include`` are merged)."""

    version: Literal[1] = 1
    name: str | None = None
    description: str = ""
    extends: str | None = Field(default=None, description="base pipeline file this one overrides")
    include: list[str] = Field(default_factory=list, description="fragments merged before this file")
    strict_barriers: bool = Field(default=False, description="every pass must declare the barriers it needs")
    frame: FrameSettings = Field(default_factory=FrameSettings, description="per-frame changes of the Frame block")
    params: dict[ParamName, Param] = Field(default_factory=dict)
    resources: dict[Ident, Resource] = Field(default_factory=dict)
    passes: dict[Ident, Pass] = Field(default_factory=dict)
    outputs: Outputs


class Fragment(Pipeline):
    """A file meant for another pipeline's ``include:``: pipeline keys without the outputs of a whole one."""

    outputs: Outputs | None = None  # type: ignore[assignment]


# the top-level keys only a pipeline (or a fragment) has: what tells one from a scene file
PIPELINE_KEYS = frozenset(Pipeline.model_fields) - {"description"}
