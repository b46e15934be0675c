"""The scene file's schema: camera, lights, materials and objects as pydantic models.

What a scene author may write and nothing more (every model is strict: unknown keys are errors
with their location). Loading and building live in :mod:`rgraph.scene.load`.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import AfterValidator, BeforeValidator, Field, WithJsonSchema, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..core.contract import MAX_LIGHTS
from ..core.limits import MAX_OBJECTS, MAX_SCENE_VALUE
from ..lang.model import Strict

__all__ = ["SceneFile", "Camera", "PointLight", "DirectionalLight", "LambertMaterial", "PBRMaterial", "PBRTextures",
           "Transform", "Shape", "Grid", "SceneObject", "Shadow", "Environment", "Sky"]

def _finite_vec(n: int) -> Any:
    """A validator of exactly ``n`` finite numbers, as a tuple of floats."""

    def check(v: Any) -> Any:
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise PydanticCustomError("wrong_type", f"expected a list of {n} numbers, got {v!r}")
        out = []
        for x in v:
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise PydanticCustomError("wrong_type", f"expected a list of {n} numbers, got {v!r}")
            if isinstance(x, int) and abs(x) > MAX_SCENE_VALUE:
                raise PydanticCustomError("invalid_value", f"an integer of {len(str(abs(x)))} digits is beyond "
                                          f"±{MAX_SCENE_VALUE:g}, the range a scene's numbers may take")
            if not math.isfinite(x):
                raise PydanticCustomError("invalid_value", f"non-finite number {x!r} in {list(v)!r}")
            if abs(x) > MAX_SCENE_VALUE:
                raise PydanticCustomError("invalid_value", f"{x!r} is beyond ±{MAX_SCENE_VALUE:g}, the range a scene's "
                                          "numbers may take (their products must stay finite on the GPU)")
            out.append(float(x))
        return tuple(out)

    return check


def _vec_schema(n: int) -> dict[str, Any]:
    return {"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n}


_finite_vec3 = _finite_vec(3)
Vec3 = Annotated[tuple[float, float, float], BeforeValidator(_finite_vec3), WithJsonSchema(_vec_schema(3))]


def _non_negative(v: tuple[float, ...]) -> tuple[float, ...]:
    if any(x < 0 for x in v):
        raise PydanticCustomError("invalid_value", f"a colour or radiance cannot be negative, got {list(v)!r}")
    return v


# radiometric values (colours, albedos, radiances): a negative one has no physical meaning, and the
# passes' bounds (the HDR clamp, what SSR may take out of a pixel) assume there is none
Colour = Annotated[Vec3, AfterValidator(_non_negative)]


def _colour_or_expr(v: Any) -> Any:
    """A ``${...}`` string is kept for the loader; anything else must be a colour (checked here, before
    the union, so a bad one gets one message instead of one per branch)."""
    return v if isinstance(v, str) else _non_negative(_finite_vec3(v))


ColourOrExpr = Annotated[tuple[float, float, float] | str, BeforeValidator(_colour_or_expr),
                         WithJsonSchema({"anyOf": [_vec_schema(3), {"type": "string"}]})]
Vec2 = Annotated[tuple[float, float], BeforeValidator(_finite_vec(2)), WithJsonSchema(_vec_schema(2))]
Finite = Annotated[float, Field(allow_inf_nan=False, ge=-MAX_SCENE_VALUE, le=MAX_SCENE_VALUE)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False, le=MAX_SCENE_VALUE)]


MAX_FAR_OVER_NEAR = 1e8


class Camera(Strict):
    """A perspective camera looking from ``position`` at ``target``."""


    position: Vec3 = (0.0, 1.5, 5.0)
    target: Vec3 = (0.0, 0.5, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov: Annotated[float, Field(gt=1, lt=179)] = Field(default=45.0, description="vertical field of view, degrees")
    near: Positive = 0.1
    far: Positive = 100.0

    @model_validator(mode="after")
    def _check(self) -> Camera:
        if self.far <= self.near:
            raise PydanticCustomError("invalid_value", f"far ({self.far}) must be greater than near ({self.near})")
        if self.far > MAX_FAR_OVER_NEAR * self.near:  # float32 depth: (f+n)/(f-n) rounds to 1, depth to the far plane
            raise PydanticCustomError("invalid_value", f"far / near is {self.far / self.near:.3g}, more than float32 depth "
                                      f"resolves ({MAX_FAR_OVER_NEAR:.0e}: beyond it distant triangles land on the far "
                                      "plane and vanish); raise near or lower far")
        d = np.subtract(self.target, self.position)
        if np.linalg.norm(d) < 1e-9:
            raise PydanticCustomError("invalid_value", "camera position and target coincide")
        if np.linalg.norm(self.up) < 1e-12:
            raise PydanticCustomError("invalid_value", "camera 'up' must not be the zero vector")
        if np.linalg.norm(np.cross(d, self.up)) < 1e-9 * np.linalg.norm(d):
            raise PydanticCustomError("invalid_value", "camera 'up' is parallel to the view direction")
        return self


LightName = Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$", max_length=64)]
PropertyName = Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$", max_length=64)]


def _property_value(v: Any) -> Any:
    """An object property: a number or a list of 2, 3, 4, 9 or 16 numbers (a vector or a matrix)."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return _finite_vec(1)([v])[0]
    if isinstance(v, (list, tuple)) and len(v) in (2, 3, 4, 9, 16):
        return _finite_vec(len(v))(v)
    raise PydanticCustomError("wrong_type", f"a property is a number or a list of 2, 3, 4, 9 or 16 numbers, got {v!r}")


PropertyValue = Annotated[float | tuple[float, ...], BeforeValidator(_property_value)]


class Shadow(Strict):
    """How a light's shadow map is made and sampled (``shadow: true`` takes these defaults)."""

    resolution: Annotated[int, Field(ge=16, le=8192)] = Field(default=1024, description="shadow map size, texels a side")
    bias: Annotated[float, Field(ge=0, le=64)] = Field(default=1.0, description="depth bias along the light, in texels")
    normal_bias: Annotated[float, Field(ge=0, le=64)] = Field(default=1.0, description="offset along the surface normal, in texels")
    pcf: Annotated[int, Field(ge=1, le=9)] = Field(default=3, description="percentage-closer filter width, texels (odd)")
    cascades: Annotated[int, Field(ge=1, le=4)] = Field(
        default=1, description="directional lights: maps fitted to 1-4 slices of the camera's view (1: the whole scene)")

    @field_validator("pcf")
    @classmethod
    def _odd(cls, v: int) -> int:
        if v % 2 == 0:
            raise PydanticCustomError("invalid_value", f"pcf must be odd (a kernel centred on the texel), got {v}")
        return v


def _shadow(v: Any) -> Any:
    if v is True:
        return {}
    return v


ShadowOption = Annotated[Shadow | None, BeforeValidator(lambda v: None if v is False else _shadow(v),
                                                        json_schema_input_type=Shadow | bool | None)]


def _no_cascades(light: Any) -> Any:
    if light.shadow is not None and light.shadow.cascades > 1:
        raise PydanticCustomError("invalid_value", "cascades are for directional lights (a point light's map is a cube)")
    return light


class PointLight(Strict):
    type: Literal["point"]
    name: LightName | None = Field(default=None, description="how passes name it (camera: {light: NAME}); default light<i>")
    position: Vec3
    color: Colour = (1.0, 1.0, 1.0)
    intensity: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1.0
    radius: Positive = Field(default=10.0, description="influence radius; falls smoothly to 0 there")
    shadow: ShadowOption = Field(default=None, description="cast shadows (true, or the shadow map's settings)")

    @model_validator(mode="after")
    def _cube_only(self) -> PointLight:
        return _no_cascades(self)  # type: ignore[no-any-return]


class DirectionalLight(Strict):
    type: Literal["directional"]
    name: LightName | None = Field(default=None, description="how passes name it (camera: {light: NAME}); default light<i>")
    direction: Vec3 = Field(description="direction the light travels")
    color: Colour = (1.0, 1.0, 1.0)
    intensity: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1.0
    shadow: ShadowOption = Field(default=None, description="cast shadows (true, or the shadow map's settings)")

    @field_validator("direction")
    @classmethod
    def _nonzero(cls, v: tuple[float, ...]) -> tuple[float, ...]:
        if np.linalg.norm(v) < 1e-12:
            raise PydanticCustomError("invalid_value", "direction must not be zero")
        return v


Light = Annotated[PointLight | DirectionalLight, Field(discriminator="type")]

NumOrExpr = float | str


class LambertMaterial(Strict):
    model: Literal["lambert"]
    albedo: ColourOrExpr = (0.8, 0.8, 0.8)


class PBRTextures(Strict):
    base_color: str | None = None
    metallic_roughness: str | None = None
    normal: str | None = None
    occlusion: str | None = None
    emissive: str | None = None


class PBRMaterial(Strict):
    """Unreal-style metal/roughness material (see docs/effects.md for the BRDF)."""

    model: Literal["pbr"]
    albedo: ColourOrExpr = (0.8, 0.8, 0.8)
    roughness: NumOrExpr = 0.5
    metallic: NumOrExpr = 0.0
    emissive: ColourOrExpr = (0.0, 0.0, 0.0)
    reflectivity: NumOrExpr = Field(default=0.0, description="> 0 makes the surface a target for SSR")
    textures: PBRTextures = Field(default_factory=PBRTextures)


Material = Annotated[LambertMaterial | PBRMaterial, Field(discriminator="model")]


class Transform(Strict):
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate: Vec3 = Field(default=(0.0, 0.0, 0.0), description="Euler XYZ degrees")
    scale: Finite | Vec3 = 1.0

    @field_validator("scale")
    @classmethod
    def _scale(cls, v: Any) -> Any:
        vals = [v] if isinstance(v, (int, float)) else list(v)
        if any(abs(x) < 1e-12 for x in vals):
            raise PydanticCustomError("invalid_value", "scale must not be zero")
        return v

    def matrix(self) -> np.ndarray:
        rx, ry, rz = (math.radians(a) for a in self.rotate)
        cx, sx, cy, sy, cz, sz = math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry), math.cos(rz), math.sin(rz)
        Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
        s = np.array([self.scale] * 3 if isinstance(self.scale, (int, float)) else self.scale, dtype=np.float64)
        m = np.eye(4)
        m[:3, :3] = (Rz @ Ry @ Rx) * s[None, :]
        m[:3, 3] = self.translate
        return m


class Shape(Strict):
    """A trimesh primitive."""

    type: Literal["plane", "box", "sphere", "cylinder", "capsule", "torus", "cone"]
    size: Vec2 | Vec3 | None = Field(default=None, description="plane [w, d] or box [w, h, d]")
    radius: Positive = 0.5
    height: Positive = 1.0
    tube: Positive = Field(default=0.2, description="torus tube radius")
    subdivisions: Annotated[int, Field(ge=0, le=6)] = 3
    sections: Annotated[int, Field(ge=3, le=512)] = 48

    @model_validator(mode="after")
    def _size(self) -> Shape:
        want = {"plane": 2, "box": 3}.get(self.type)
        if self.size is not None and want is None:
            raise PydanticCustomError("invalid_value", f"a {self.type} has no size (it has radius, height ...)")
        if self.size is not None and len(self.size) != want:
            raise PydanticCustomError("invalid_value", f"a {self.type}'s size has {want} numbers, got {len(self.size)}")
        if self.size is not None and not all(v > 0 for v in self.size):
            raise PydanticCustomError("invalid_value", f"a {self.type}'s size must be positive, got {list(self.size)}")
        return self


class Grid(Strict):
    """Repeat an object on a regular grid; materials may use ${u}, ${v}, ${w} in [0, 1] and ${i}, ${j}, ${k}."""

    counts: tuple[Annotated[int, Field(ge=1, le=1000)], ...] = Field(min_length=1, max_length=3)
    spacing: tuple[Finite, ...] = Field(min_length=1, max_length=3)
    axes: Annotated[str, Field(pattern=r"^[xyz]{1,3}$")] = "xz"

    @model_validator(mode="after")
    def _check(self) -> Grid:
        n = len(self.counts)
        if len(self.spacing) != n or len(self.axes) != n:
            raise PydanticCustomError("invalid_value", "counts, spacing and axes must have the same length")
        if math.prod(self.counts) > MAX_OBJECTS:
            raise PydanticCustomError("invalid_value", f"a grid may hold at most {MAX_OBJECTS} objects")
        return self


class SceneObject(Strict):
    name: str | None = None
    shape: Shape | None = None
    mesh: str | None = Field(default=None, description="glTF/GLB/OBJ/PLY file, relative to the scene file")
    material: str | Material | None = Field(default=None, description="a material name, an inline material, or none for the file's own")
    transform: Transform = Field(default_factory=Transform)
    grid: Grid | None = None
    tags: list[Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_.-]*$")]] = Field(
        default_factory=list, description="names a raster pass can draw by (draw: {tags: [...]})")
    properties: dict[PropertyName, PropertyValue] = Field(
        default_factory=dict, max_length=64, description="values per-draw uniforms read as object.<name>")

    @model_validator(mode="after")
    def _one(self) -> SceneObject:
        if (self.shape is None) == (self.mesh is None):
            raise PydanticCustomError("invalid_value", "an object needs exactly one of 'shape' and 'mesh'")
        if self.shape is not None and self.material is None:
            raise PydanticCustomError("invalid_value", "a shape needs a 'material'")
        return self


class Sky(Strict):
    """A procedural sky (no asset needed): a zenith-to-horizon gradient, a ground colour, an optional sun disk."""

    zenith: Colour = (0.25, 0.45, 0.9)
    horizon: Colour = (0.8, 0.85, 0.95)
    ground: Colour = (0.25, 0.22, 0.2)
    sun_direction: Vec3 | None = Field(default=None, description="direction the sunlight travels (a disk in the sky)")
    sun_color: Colour = (40.0, 38.0, 34.0)
    sun_size: Annotated[float, Field(gt=0, le=45)] = Field(default=1.5, description="angular radius, degrees")
    resolution: Annotated[int, Field(ge=16, le=4096)] = Field(default=256, description="equirectangular width")


class Environment(Strict):
    """Image-based lighting: an equirectangular HDR image, or a procedural sky."""

    file: str | None = Field(default=None, description="equirectangular .exr/.hdr, relative to the scene file")
    sky: Sky | None = None
    intensity: Annotated[float, Field(ge=0, le=MAX_SCENE_VALUE, allow_inf_nan=False)] = 1.0
    rotation: Finite = Field(default=0.0, description="degrees about +Y")

    @model_validator(mode="after")
    def _one(self) -> Environment:
        if (self.file is None) == (self.sky is None):
            raise PydanticCustomError("invalid_value", "an environment needs exactly one of 'file' and 'sky'")
        return self


class SceneFile(Strict):
    """A whole scene file."""

    description: str = ""
    camera: Camera = Field(default_factory=Camera)
    ambient: Colour = (0.03, 0.03, 0.03)
    background: Colour = (0.0, 0.0, 0.0)
    environment: Environment | None = Field(default=None, description="image-based lighting (pipelines/ibl.yaml)")
    lights: list[Light] = Field(default_factory=list, max_length=MAX_LIGHTS)  # what the Frame block holds
    materials: dict[str, Material] = Field(default_factory=dict)
    objects: list[SceneObject] = Field(default_factory=list)
