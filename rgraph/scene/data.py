"""A loaded scene as flat arrays, what it contains (:class:`Features`) and its camera matrices.

GL-free and file-free: :mod:`rgraph.scene.load` builds a :class:`SceneData`, the executor uploads
it, the compiler reads its :class:`Features` (what ``when:`` conditions see as ``scene.<name>``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from ..core.contract import MATERIAL_IDS, TEXTURE_SLOTS
from ..core.errors import Loc
from .environment import EnvironmentData
from .material_layers import texture_features
from .model import Camera, Shadow

__all__ = ["SceneData", "Features", "MeshData", "MaterialData", "ObjectData", "LightData", "FEATURE_NAMES",
           "look_at", "perspective", "view_matrix", "projection_matrix", "box_corners"]


def box_corners(lo: Any, hi: Any) -> np.ndarray:
    """The 8 corners of the box ``lo``..``hi`` as homogeneous rows (8, 4), float64: what a transform
    carries to see where a box lands."""
    return np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])],
                    np.float64)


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



@dataclass
class ObjectData:
    mesh: int
    material: int
    model: np.ndarray  # (4, 4) float64 object -> world
    name: str = ""
    tags: tuple[str, ...] = ()
    properties: dict[str, float | tuple[float, ...]] = field(default_factory=dict)  # what object.<name> reads


@dataclass
class LightData:
    kind: Literal["point", "directional"]
    position: tuple[float, float, float]
    direction: tuple[float, float, float]
    color: tuple[float, float, float]
    intensity: float
    radius: float
    name: str = ""
    shadow: Shadow | None = None  # set when the light casts shadows
    where: Loc | None = field(default=None, compare=False)  # its shadow: key (else the light), for errors it causes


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
    shadowed_lights: int = 0  # lights with ``shadow:``
    shadow_views: int = 0  # their shadow maps: one per directional cascade, six (cube faces) per point light
    shadow_atlas_views: int = 0  # the directional lights' maps (cascades), the first shadow views
    shadow_cubes: int = 0  # point lights with ``shadow:``: one cube each, their faces the shadow views after those
    shadow_resolution: int = 0  # the largest of their resolutions (texels a side)
    environment: int = 0  # 1 when the scene has image-based lighting
    texture_layers: int = 0  # distinct material images the objects use (layers of a material texture array)
    texture_size: int = 0  # the largest side among them (texels)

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
    environment: EnvironmentData | None = None

    def features(self) -> Features:
        used = [self.materials[o.material] for o in self.objects]
        shadowed = self.shadow_casters()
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
            shadowed_lights=len(shadowed),
            shadow_views=len(self.shadow_views()),
            shadow_atlas_views=sum(l.shadow.cascades for l in shadowed if l.kind == "directional" and l.shadow),
            shadow_cubes=sum(1 for l in shadowed if l.kind == "point"),
            shadow_resolution=max((l.shadow.resolution for l in shadowed if l.shadow is not None), default=0),
            environment=int(self.environment is not None),
            **dict(zip(("texture_layers", "texture_size"), texture_features(self.objects, self.materials))),
        )

    def shadow_casters(self) -> list[LightData]:
        return [l for l in self.lights if l.shadow is not None]

    def shadow_views(self) -> list[tuple[int, int]]:
        """(light, face) of every shadow map, in order: the directional lights' cascades (nearest first; the
        atlas's slots), then the point lights' six faces (the cube array's layer-faces), each in scene order."""
        directional = [(i, f) for i, l in enumerate(self.lights) if l.shadow is not None and l.kind == "directional"
                       for f in range(l.shadow.cascades)]
        return directional + [(i, f) for i, l in enumerate(self.lights) if l.shadow is not None and l.kind == "point"
                              for f in range(6)]

    def shadow_cube(self, light: int) -> int:
        """The cube (of the shadow cube array) a point light's shadow is, or -1 for a light without one."""
        cubes = [i for i, l in enumerate(self.lights) if l.shadow is not None and l.kind == "point"]
        return cubes.index(light) if light in cubes else -1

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


def view_matrix(scene: SceneData) -> np.ndarray:
    c = scene.camera
    return look_at(c.position, c.target, c.up)


def projection_matrix(scene: SceneData, size: tuple[int, int]) -> np.ndarray:
    c = scene.camera
    return perspective(c.fov, size[0] / size[1], c.near, c.far)
