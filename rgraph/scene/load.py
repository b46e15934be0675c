"""Scenes: a YAML file of camera, lights, materials and objects, loaded into flat arrays.

Everything here is CPU-side and GL-free: trimesh builds primitives and reads
glTF/OBJ/PLY files, and the result is a :class:`SceneData` whose meshes are
concatenated into one vertex and one index array (the executor uploads them
once). The scene's :class:`Features` are what pipeline ``when:`` conditions
read, so a scene with no PBR material, reflective surface or occluder runs no
pass for it.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import Field, field_validator, model_validator
from pydantic_core import PydanticCustomError

from ..core.errors import Loc, SceneError
from ..lang.expr import interpolation, is_interpolated
from ..lang.loader import display_path, find_builtin, validate_tree, BUILTIN_SCENES
from ..lang.model import Strict
from ..lang.yaml_tree import YMap, load_yaml, locate

__all__ = [
    "SceneFile", "SceneData", "Features", "MeshData", "MaterialData", "ObjectData", "LightData", "Camera",
    "load_scene", "MATERIAL_IDS", "FEATURE_NAMES", "look_at", "perspective",
]

MATERIAL_IDS: dict[str, int] = {"lambert": 1, "pbr": 2}
"""Material ids written to the G-buffer (0 is background); must match shaders/lib/materials.glsl."""

MAX_MESH_BYTES = 512 * 1024 * 1024


def _finite_vec(n: int) -> Any:
    def check(v: Any) -> Any:
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise PydanticCustomError("wrong_type", f"expected a list of {n} numbers, got {v!r}")
        out = []
        for x in v:
            if isinstance(x, bool) or not isinstance(x, (int, float)):
                raise PydanticCustomError("wrong_type", f"expected a list of {n} numbers, got {v!r}")
            if not math.isfinite(x):
                raise PydanticCustomError("invalid_value", f"non-finite number {x!r} in {list(v)!r}")
            out.append(float(x))
        return tuple(out)

    from pydantic import BeforeValidator, WithJsonSchema

    return Annotated[tuple[float, ...], BeforeValidator(check),
                     WithJsonSchema({"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n})]


Vec3 = _finite_vec(3)
Vec2 = _finite_vec(2)
Finite = Annotated[float, Field(allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]


class Camera(Strict):
    """A perspective camera looking from ``position`` at ``target``."""

    position: Vec3 = (0.0, 1.5, 5.0)
    target: Vec3 = (0.0, 0.5, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov: Annotated[float, Field(gt=1, lt=179)] = Field(default=45.0, description="vertical field of view, degrees")
    near: Positive = 0.1
    far: Positive = 100.0

    @model_validator(mode="after")
    def _check(self) -> "Camera":
        if self.far <= self.near:
            raise PydanticCustomError("invalid_value", f"far ({self.far}) must be greater than near ({self.near})")
        d = np.subtract(self.target, self.position)
        if np.linalg.norm(d) < 1e-9:
            raise PydanticCustomError("invalid_value", "camera position and target coincide")
        if np.linalg.norm(np.cross(d, self.up)) < 1e-9 * np.linalg.norm(d):
            raise PydanticCustomError("invalid_value", "camera 'up' is parallel to the view direction")
        return self


class PointLight(Strict):
    type: Literal["point"]
    position: Vec3
    color: Vec3 = (1.0, 1.0, 1.0)
    intensity: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1.0
    radius: Positive = Field(default=10.0, description="influence radius; falls smoothly to 0 there")


class DirectionalLight(Strict):
    type: Literal["directional"]
    direction: Vec3 = Field(description="direction the light travels")
    color: Vec3 = (1.0, 1.0, 1.0)
    intensity: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 1.0

    @field_validator("direction")
    @classmethod
    def _nonzero(cls, v: tuple[float, ...]) -> tuple[float, ...]:
        if np.linalg.norm(v) < 1e-12:
            raise PydanticCustomError("invalid_value", "direction must not be zero")
        return v


Light = Annotated[Union[PointLight, DirectionalLight], Field(discriminator="type")]

NumOrExpr = Union[float, str]


class LambertMaterial(Strict):
    model: Literal["lambert"]
    albedo: Union[Vec3, str] = (0.8, 0.8, 0.8)


class PBRTextures(Strict):
    base_color: str | None = None
    metallic_roughness: str | None = None
    normal: str | None = None
    occlusion: str | None = None
    emissive: str | None = None


class PBRMaterial(Strict):
    """Unreal-style metal/roughness material (see the README for the BRDF)."""

    model: Literal["pbr"]
    albedo: Union[Vec3, str] = (0.8, 0.8, 0.8)
    roughness: NumOrExpr = 0.5
    metallic: NumOrExpr = 0.0
    emissive: Union[Vec3, str] = (0.0, 0.0, 0.0)
    reflectivity: NumOrExpr = Field(default=0.0, description="> 0 makes the surface a target for SSR")
    textures: PBRTextures = Field(default_factory=PBRTextures)


Material = Annotated[Union[LambertMaterial, PBRMaterial], Field(discriminator="model")]


class Transform(Strict):
    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate: Vec3 = Field(default=(0.0, 0.0, 0.0), description="Euler XYZ degrees")
    scale: Union[Finite, Vec3] = 1.0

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
    size: Union[Vec2, Vec3, None] = Field(default=None, description="plane [w, d] or box [w, h, d]")
    radius: Positive = 0.5
    height: Positive = 1.0
    tube: Positive = Field(default=0.2, description="torus tube radius")
    subdivisions: Annotated[int, Field(ge=0, le=6)] = 3
    sections: Annotated[int, Field(ge=3, le=512)] = 48


class Grid(Strict):
    """Repeat an object on a regular grid; materials may use ${u}, ${v}, ${w} in [0, 1] and ${i}, ${j}, ${k}."""

    counts: tuple[Annotated[int, Field(ge=1, le=1000)], ...] = Field(min_length=1, max_length=3)
    spacing: tuple[Finite, ...] = Field(min_length=1, max_length=3)
    axes: Annotated[str, Field(pattern=r"^[xyz]{1,3}$")] = "xz"

    @model_validator(mode="after")
    def _check(self) -> "Grid":
        n = len(self.counts)
        if len(self.spacing) != n or len(self.axes) != n:
            raise PydanticCustomError("invalid_value", "counts, spacing and axes must have the same length")
        if int(np.prod(self.counts)) > 100_000:
            raise PydanticCustomError("invalid_value", "a grid may hold at most 100000 objects")
        return self


class SceneObject(Strict):
    name: str | None = None
    shape: Shape | None = None
    mesh: str | None = Field(default=None, description="glTF/GLB/OBJ/PLY file, relative to the scene file")
    material: Union[str, Material, None] = Field(default=None, description="a material name, an inline material, or none for the file's own")
    transform: Transform = Field(default_factory=Transform)
    grid: Grid | None = None

    @model_validator(mode="after")
    def _one(self) -> "SceneObject":
        if (self.shape is None) == (self.mesh is None):
            raise PydanticCustomError("invalid_value", "an object needs exactly one of 'shape' and 'mesh'")
        if self.shape is not None and self.material is None:
            raise PydanticCustomError("invalid_value", "a shape needs a 'material'")
        return self


class SceneFile(Strict):
    """A whole scene file."""

    description: str = ""
    camera: Camera = Field(default_factory=Camera)
    ambient: Vec3 = (0.03, 0.03, 0.03)
    background: Vec3 = (0.0, 0.0, 0.0)
    lights: list[Light] = Field(default_factory=list, max_length=64)
    materials: dict[str, Material] = Field(default_factory=dict)
    objects: list[SceneObject] = Field(default_factory=list)


# ----------------------------------------------------------------- loaded data


@dataclass
class MeshData:
    """One mesh: interleaved-ready arrays in object space."""

    positions: np.ndarray  # (n, 3) float32
    normals: np.ndarray  # (n, 3) float32
    uvs: np.ndarray  # (n, 2) float32
    indices: np.ndarray  # (m, 3) uint32
    convex: bool = False
    name: str = ""


@dataclass
class MaterialData:
    model: str
    albedo: tuple[float, float, float]
    roughness: float = 1.0
    metallic: float = 0.0
    emissive: tuple[float, float, float] = (0.0, 0.0, 0.0)
    reflectivity: float = 0.0
    textures: dict[str, np.ndarray] = field(default_factory=dict)  # name -> (h, w, 4) uint8, row 0 = top
    name: str = ""

    @property
    def material_id(self) -> int:
        return MATERIAL_IDS[self.model]

    def texture_key(self) -> tuple[int, ...]:
        """Identity of the texture set (objects sharing it can be drawn in one call)."""
        return tuple(id(self.textures.get(k)) for k in TEXTURE_SLOTS)


TEXTURE_SLOTS = ("base_color", "metallic_roughness", "normal", "occlusion", "emissive")


@dataclass
class ObjectData:
    mesh: int
    material: int
    model: np.ndarray  # (4, 4) float64 object -> world
    name: str = ""


@dataclass
class LightData:
    kind: Literal["point", "directional"]
    position: tuple[float, float, float]
    direction: tuple[float, float, float]
    color: tuple[float, float, float]
    intensity: float
    radius: float


@dataclass(frozen=True)
class Features:
    """What a scene contains, as ``when:`` conditions see it (``scene.<name>``)."""

    materials: frozenset[str]
    lights: int
    point_lights: int
    directional_lights: int
    objects: int
    occluders: int
    reflective: int
    textured: int
    emissive: int

    def env(self) -> dict[str, Any]:
        return {f"scene.{k}": (sorted(v) if isinstance(v, frozenset) else v) for k, v in self.__dict__.items()}

    def describe(self, name: str) -> str:
        v = getattr(self, name)
        if isinstance(v, frozenset):
            return "{" + ", ".join(sorted(v)) + "}"
        return str(v)


FEATURE_NAMES: tuple[str, ...] = tuple(f"scene.{n}" for n in Features.__dataclass_fields__)


@dataclass
class SceneData:
    """A loaded scene, ready to upload."""

    path: str
    camera: Camera
    ambient: tuple[float, float, float]
    background: tuple[float, float, float]
    lights: list[LightData]
    meshes: list[MeshData]
    materials: list[MaterialData]
    objects: list[ObjectData]

    def features(self) -> Features:
        used = [self.materials[o.material] for o in self.objects]
        convex_single = len(self.objects) == 1 and self.meshes[self.objects[0].mesh].convex
        occluders = 0 if (len(self.objects) == 0 or convex_single) else len(self.objects)
        return Features(
            materials=frozenset(m.model for m in used),
            lights=len(self.lights),
            point_lights=sum(1 for l in self.lights if l.kind == "point"),
            directional_lights=sum(1 for l in self.lights if l.kind == "directional"),
            objects=len(self.objects),
            occluders=occluders,
            reflective=sum(1 for o in self.objects if self.materials[o.material].reflectivity > 0),
            textured=sum(1 for m in {id(m): m for m in used}.values() if m.textures),
            emissive=sum(1 for m in {id(m): m for m in used}.values()
                         if max(m.emissive) > 0 or "emissive" in m.textures),
        )

    @property
    def triangle_count(self) -> int:
        return sum(len(self.meshes[o.mesh].indices) for o in self.objects)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        for o in self.objects:
            p = self.meshes[o.mesh].positions.astype(np.float64)
            w = p @ o.model[:3, :3].T + o.model[:3, 3]
            lo, hi = np.minimum(lo, w.min(0)), np.maximum(hi, w.max(0))
        return lo, hi


# -------------------------------------------------------------- camera maths


def look_at(eye: Any, target: Any, up: Any) -> np.ndarray:
    """World -> view matrix (right-handed, camera looks down -Z)."""
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    f = target - eye
    f /= np.linalg.norm(f)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """OpenGL clip-space projection (depth in [-1, 1] before the viewport transform)."""
    t = 1.0 / math.tan(math.radians(fov_y_deg) / 2)
    m = np.zeros((4, 4))
    m[0, 0] = t / aspect
    m[1, 1] = t
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


# ------------------------------------------------------------------ building


def _plane(w: float, d: float) -> Any:
    import trimesh

    v = np.array([[-w / 2, 0, -d / 2], [w / 2, 0, -d / 2], [w / 2, 0, d / 2], [-w / 2, 0, d / 2]])
    f = np.array([[0, 2, 1], [0, 3, 2]])
    m = trimesh.Trimesh(v, f, process=False)
    m.visual = trimesh.visual.TextureVisuals(uv=np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float64))
    return m


def _shape_mesh(s: Shape) -> MeshData:
    import trimesh
    import trimesh.creation as tc
    from trimesh.graph import smooth_shade

    if s.type == "plane":
        w, d = (s.size or (1.0, 1.0))[:2]
        tm = _plane(w, d)
        normals = np.tile([0.0, 1.0, 0.0], (4, 1))
        return MeshData(tm.vertices.astype(np.float32), normals.astype(np.float32),
                        tm.visual.uv.astype(np.float32), tm.faces.astype(np.uint32), True, "plane")
    if s.type == "box":
        tm = tc.box(extents=s.size or (1.0, 1.0, 1.0))
    elif s.type == "sphere":
        tm = tc.icosphere(subdivisions=s.subdivisions, radius=s.radius)
    elif s.type == "cylinder":
        tm = tc.cylinder(radius=s.radius, height=s.height, sections=s.sections)
    elif s.type == "capsule":
        tm = tc.capsule(radius=s.radius, height=s.height, count=[s.sections, s.sections])
    elif s.type == "cone":
        tm = tc.cone(radius=s.radius, height=s.height, sections=s.sections)
    else:
        tm = tc.torus(major_radius=s.radius, minor_radius=s.tube, major_sections=s.sections, minor_sections=max(12, s.sections // 2))
    convex = s.type != "torus"
    if s.type in ("box", "cylinder", "cone"):
        tm = smooth_shade(tm, angle=math.radians(30))
    normals = np.asarray(tm.vertex_normals, dtype=np.float32)
    if s.type == "sphere":
        normals = (tm.vertices / np.linalg.norm(tm.vertices, axis=1, keepdims=True)).astype(np.float32)
    uv = _spherical_uv(tm.vertices)
    return MeshData(np.asarray(tm.vertices, np.float32), normals, uv, np.asarray(tm.faces, np.uint32), convex, s.type)


def _spherical_uv(p: np.ndarray) -> np.ndarray:
    r = np.linalg.norm(p, axis=1) + 1e-12
    u = 0.5 + np.arctan2(p[:, 0], p[:, 2]) / (2 * np.pi)
    v = 0.5 - np.arcsin(np.clip(p[:, 1] / r, -1, 1)) / np.pi
    return np.stack([u, v], 1).astype(np.float32)


def _rgba8(img: Any) -> np.ndarray:
    """A PIL image as (h, w, 4) uint8, row 0 = top of the image."""
    a = np.asarray(img.convert("RGBA"), dtype=np.uint8)
    return np.ascontiguousarray(a)


def _check_mesh(m: MeshData, where: Loc, label: str) -> MeshData:
    n = len(m.positions)
    if n == 0 or len(m.indices) == 0:
        raise SceneError.at(where, f"{label}: mesh has no triangles", "bad-mesh")
    if not np.all(np.isfinite(m.positions)):
        raise SceneError.at(where, f"{label}: mesh has non-finite vertex positions", "bad-mesh")
    if m.indices.max() >= n:
        raise SceneError.at(where, f"{label}: triangle index {int(m.indices.max())} out of range ({n} vertices)", "bad-mesh")
    bad = ~np.isfinite(m.normals).all(1) | (np.linalg.norm(m.normals, axis=1) < 1e-8)
    if bad.any():
        m.normals[bad] = (0.0, 0.0, 1.0)  # degenerate normals: a valid fallback, flipped later by facing
    m.normals /= np.linalg.norm(m.normals, axis=1, keepdims=True)
    if not np.all(np.isfinite(m.uvs)):
        m.uvs = np.nan_to_num(m.uvs, nan=0.0, posinf=0.0, neginf=0.0)
    return m


def _load_mesh_file(path: Path, where: Loc, override: MaterialData | None) -> list[tuple[MeshData, MaterialData, np.ndarray]]:
    """Read a mesh file with trimesh; return (mesh, material, node transform) per geometry instance."""
    import trimesh

    if not path.is_file():
        raise SceneError.at(where, f"mesh file not found: {path}", "missing-mesh")
    total = path.stat().st_size
    if path.suffix.lower() == ".gltf":
        total += sum(p.stat().st_size for p in path.parent.glob("*.bin"))
    if total > MAX_MESH_BYTES:
        raise SceneError.at(where, f"mesh file too large ({total / 1e6:.0f} MB)", "bad-mesh")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scene = trimesh.load(str(path), force="scene")
    except Exception as exc:  # trimesh raises many kinds
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise SceneError.at(where, f"cannot load mesh {path.name}: {msg[:200]}", "bad-mesh") from None
    out: list[tuple[MeshData, MaterialData, np.ndarray]] = []
    cache: dict[int, MaterialData] = {}
    try:
        nodes = list(scene.graph.nodes_geometry)
    except Exception as exc:
        raise SceneError.at(where, f"cannot read mesh {path.name}: {exc}", "bad-mesh") from None
    for node in nodes:
        matrix, gname = scene.graph[node]
        geom = scene.geometry.get(gname)
        if geom is None or not hasattr(geom, "faces") or len(getattr(geom, "faces", [])) == 0:
            continue
        visual = getattr(geom, "visual", None)
        uv = getattr(visual, "uv", None) if visual is not None else None
        if uv is None or len(uv) != len(geom.vertices):
            uv = np.zeros((len(geom.vertices), 2))
        else:
            uv = np.asarray(uv, dtype=np.float64).copy()
            uv[:, 1] = 1.0 - uv[:, 1]  # trimesh flips glTF's v; our textures have row 0 at the top
        mesh = MeshData(
            np.asarray(geom.vertices, np.float32),
            np.asarray(geom.vertex_normals, np.float32).copy(),
            uv.astype(np.float32),
            np.asarray(geom.faces, np.uint32),
            bool(getattr(geom, "is_convex", False)),
            str(gname),
        )
        mesh = _check_mesh(mesh, where, path.name)
        if override is not None:
            mat = override
        else:
            key = id(getattr(visual, "material", None))
            if key not in cache:
                cache[key] = _material_from_trimesh(getattr(visual, "material", None), str(gname))
            mat = cache[key]
        out.append((mesh, mat, np.asarray(matrix, dtype=np.float64)))
    if not out:
        raise SceneError.at(where, f"{path.name} contains no triangle meshes", "bad-mesh")
    return out


def _material_from_trimesh(mat: Any, name: str) -> MaterialData:
    """glTF metallic-roughness onto our pbr model; anything else onto lambert with its colour."""
    if mat is None:
        return MaterialData("lambert", (0.8, 0.8, 0.8), name=name)
    kind = type(mat).__name__
    if kind == "PBRMaterial":
        f = mat.baseColorFactor
        albedo = (0.8, 0.8, 0.8) if f is None else tuple(float(x) / (255.0 if np.asarray(f).dtype == np.uint8 else 1.0) for x in f[:3])
        tex: dict[str, np.ndarray] = {}
        for slot, attr in (("base_color", "baseColorTexture"), ("metallic_roughness", "metallicRoughnessTexture"),
                           ("normal", "normalTexture"), ("occlusion", "occlusionTexture"), ("emissive", "emissiveTexture")):
            img = getattr(mat, attr, None)
            if img is not None:
                tex[slot] = _rgba8(img)
        em = mat.emissiveFactor
        emissive = (0.0, 0.0, 0.0) if em is None else tuple(float(x) for x in np.asarray(em, dtype=np.float64)[:3])
        if "base_color" in tex and mat.baseColorFactor is None:
            albedo = (1.0, 1.0, 1.0)
        return MaterialData(
            "pbr", albedo,  # type: ignore[arg-type]
            roughness=1.0 if mat.roughnessFactor is None else float(mat.roughnessFactor),
            metallic=1.0 if mat.metallicFactor is None else float(mat.metallicFactor),
            emissive=emissive,  # type: ignore[arg-type]
            textures=tex, name=getattr(mat, "name", None) or name,
        )
    color = getattr(mat, "diffuse", None)
    albedo = (0.8, 0.8, 0.8) if color is None else tuple(float(c) / 255.0 for c in np.asarray(color)[:3])
    return MaterialData("lambert", albedo, name=name)  # type: ignore[arg-type]


def _eval(value: Any, env: dict[str, Any], where: Loc) -> Any:
    if is_interpolated(value):
        from ..core.errors import PipelineError

        try:
            return interpolation(value, where)(env)
        except PipelineError as exc:
            raise SceneError(exc.diagnostics) from None
    return value


def _material_data(m: Any, name: str, env: dict[str, Any], where: Loc, base: Path) -> MaterialData:
    def num(v: Any, lo: float, hi: float, what: str) -> float:
        x = _eval(v, env, where)
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise SceneError.at(where, f"material {name!r}: {what} must be a finite number, got {x!r}", "invalid-value")
        return float(min(max(x, lo), hi))

    def vec(v: Any, what: str) -> tuple[float, float, float]:
        x = _eval(v, env, where)
        if not isinstance(x, (list, tuple)) or len(x) != 3 or not all(isinstance(c, (int, float)) and math.isfinite(c) for c in x):
            raise SceneError.at(where, f"material {name!r}: {what} must be 3 finite numbers, got {x!r}", "invalid-value")
        return tuple(float(c) for c in x)  # type: ignore[return-value]

    albedo = vec(m.albedo, "albedo")
    if any(c < 0 for c in albedo):
        raise SceneError.at(where, f"material {name!r}: albedo must not be negative", "invalid-value")
    if m.model == "lambert":
        return MaterialData("lambert", albedo, name=name)
    tex: dict[str, np.ndarray] = {}
    for slot in TEXTURE_SLOTS:
        ref = getattr(m.textures, slot)
        if ref:
            tex[slot] = _load_texture(base / ref, where, name)
    emissive = vec(m.emissive, "emissive")
    return MaterialData(
        "pbr", albedo, roughness=num(m.roughness, 0.0, 1.0, "roughness"), metallic=num(m.metallic, 0.0, 1.0, "metallic"),
        emissive=emissive, reflectivity=num(m.reflectivity, 0.0, 1.0, "reflectivity"), textures=tex, name=name,
    )


def _load_texture(path: Path, where: Loc, name: str) -> np.ndarray:
    from PIL import Image

    if not path.is_file():
        raise SceneError.at(where, f"material {name!r}: texture not found: {path}", "missing-texture")
    try:
        with Image.open(path) as img:
            if img.width * img.height > 16384 * 16384:
                raise SceneError.at(where, f"texture {path.name} is too large", "bad-texture")
            return _rgba8(img)
    except SceneError:
        raise
    except Exception as exc:
        raise SceneError.at(where, f"cannot read texture {path.name}: {exc}", "bad-texture") from None


def _grid_offsets(g: Grid | None) -> list[tuple[np.ndarray, dict[str, Any]]]:
    if g is None:
        return [(np.zeros(3), {})]
    out = []
    counts = list(g.counts)
    for idx in np.ndindex(*counts):
        off = np.zeros(3)
        env: dict[str, Any] = {}
        for d, (i, n, sp, ax) in enumerate(zip(idx, counts, g.spacing, g.axes)):
            off["xyz".index(ax)] += (i - (n - 1) / 2) * sp
            env["ijk"[d]] = int(i)
            env["uvw"[d]] = i / (n - 1) if n > 1 else 0.0
        out.append((off, env))
    return out


def load_scene(path: str | Path) -> SceneData:
    """Read, validate and build a scene (``path`` or a built-in scene name)."""
    p = find_builtin(str(path), BUILTIN_SCENES)
    if p is None:
        raise SceneError.at(Loc(str(path)), "no such scene file (nor a built-in scene of that name)", "io")
    disp = display_path(p)
    tree = load_yaml(p, disp)
    if not isinstance(tree, YMap):
        raise SceneError.at(getattr(tree, "loc", Loc(disp, 1, 1)), "a scene file must be a mapping", "wrong-type")
    sf: SceneFile = validate_tree(SceneFile, tree, disp, SceneError)
    base = p.parent

    def where(*keys: Any) -> Loc:
        return locate(tree, keys) or tree.loc

    named: dict[str, MaterialData] = {}
    for name, m in sf.materials.items():
        if not any(is_interpolated(v) for v in m.model_dump().values() if isinstance(v, str)):
            named[name] = _material_data(m, name, {}, where("materials", name), base)
    meshes: list[MeshData] = []
    materials: list[MaterialData] = []
    mat_index: dict[int, int] = {}
    objects: list[ObjectData] = []
    shape_cache: dict[str, int] = {}
    file_parts: dict[str, list[tuple[int, int, np.ndarray]]] = {}

    def add_material(md: MaterialData) -> int:
        if id(md) not in mat_index:
            mat_index[id(md)] = len(materials)
            materials.append(md)
        return mat_index[id(md)]

    for oi, obj in enumerate(sf.objects):
        loc_obj = where("objects", oi)
        label = obj.name or f"object {oi}"
        base_matrix = obj.transform.matrix()
        for off, env in _grid_offsets(obj.grid):
            md: MaterialData | None = None
            if isinstance(obj.material, str):
                if obj.material not in sf.materials:
                    from ..lang.expr import suggest

                    raise SceneError.at(where("objects", oi, "material"),
                                        f"unknown material {obj.material!r}{suggest(obj.material, sf.materials)}", "unknown-material")
                md = named.get(obj.material) or _material_data(
                    sf.materials[obj.material], obj.material, env, where("materials", obj.material), base)
            elif obj.material is not None:
                key = f"inline:{oi}"
                md = named.get(key) if not env else None
                if md is None:
                    md = _material_data(obj.material, obj.name or key, env, where("objects", oi, "material"), base)
                    if not env:
                        named[key] = md
            m = base_matrix.copy()
            m[:3, 3] += off
            if obj.shape is not None:
                skey = obj.shape.model_dump_json()
                if skey not in shape_cache:
                    shape_cache[skey] = len(meshes)
                    meshes.append(_check_mesh(_shape_mesh(obj.shape), loc_obj, label))
                assert md is not None
                objects.append(ObjectData(shape_cache[skey], add_material(md), m, label))
            else:
                assert obj.mesh is not None
                fkey = f"file:{obj.mesh}:{id(md)}"
                if fkey not in shape_cache:
                    loaded = _load_mesh_file(base / obj.mesh, where("objects", oi, "mesh"), md)
                    first = len(meshes)
                    shape_cache[fkey] = first
                    parts = []
                    for mesh, mat, node_m in loaded:
                        meshes.append(mesh)
                        parts.append((len(meshes) - 1, add_material(mat), node_m))
                    file_parts[fkey] = parts
                for mesh_i, mat_i, node_m in file_parts[fkey]:
                    objects.append(ObjectData(mesh_i, mat_i, m @ node_m, label))
    for o in objects:
        if not np.all(np.isfinite(o.model)) or abs(np.linalg.det(o.model[:3, :3])) < 1e-18:
            raise SceneError.at(Loc(disp, 1, 1), f"{o.name}: degenerate or non-finite transform", "invalid-value")
    lights = [
        LightData("point", l.position, (0.0, -1.0, 0.0), l.color, l.intensity, l.radius) if l.type == "point"
        else LightData("directional", (0.0, 0.0, 0.0), tuple(np.asarray(l.direction) / np.linalg.norm(l.direction)),  # type: ignore[arg-type]
                       l.color, l.intensity, 0.0)
        for l in sf.lights
    ]
    return SceneData(disp, sf.camera, sf.ambient, sf.background, lights, meshes, materials, objects)

