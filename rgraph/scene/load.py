"""Scenes: a YAML file of camera, lights, materials and objects, loaded into a :class:`SceneData`.

Everything here is CPU-side and GL-free: shapes and mesh files become meshes (concatenated by the
executor into one vertex and one index buffer), grids of objects are expanded with their
per-cell expressions, and materials are evaluated. The scene's :class:`Features` are what
pipeline ``when:`` conditions read, so a scene with no PBR material, reflective surface or
occluder runs no pass for it.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel

from ..core.contract import TEXTURE_SLOTS
from ..core.errors import Loc, PipelineError, SceneError
from ..core.limits import MAX_OBJECTS, MAX_SCENE_TEXTURE_BYTES, MAX_SCENE_VALUE, MAX_TRIANGLES
from ..core.paths import why_not_a_file
from ..lang.builtins import BUILTIN_PIPELINES, BUILTIN_SCENES, display_path, find_builtin, not_found_hint
from ..lang.expr import interpolation, is_interpolated, suggest
from ..lang.model import PIPELINE_KEYS
from ..lang.validate import validate_tree
from ..lang.yaml_tree import YMap, data_tree, load_yaml, locate
from .data import LightData, MaterialData, MeshData, ObjectData, SceneData, box_corners
from .environment import EnvironmentData, read_environment, sky_image
from .meshes import check_mesh, load_mesh_file, load_texture
from .model import Grid, SceneFile
from .shapes import shape_mesh

__all__ = ["load_scene"]


def _eval(value: Any, env: dict[str, Any], where: Loc) -> Any:
    if is_interpolated(value):
        try:
            return interpolation(value, where)(env)
        except PipelineError as exc:
            raise SceneError(exc.diagnostics) from None
    return value


def _material_data(m: Any, name: str, env: dict[str, Any], at: Callable[..., Loc], base: Path,
                   title: str | None = None) -> MaterialData:
    """The material's values evaluated (per grid cell when they are expressions) and checked; each error
    located at its field (``at(field)``) and named by ``title`` (an inline material has no name of its own:
    "the material of object 3")."""
    title = title or f"material {name!r}"
    def num(v: Any, lo: float, hi: float, what: str) -> float:
        where = at(what)
        x = _eval(v, env, where)
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            hint = (" (a space around ${...} makes the value a string: drop it)"
                    if isinstance(v, str) and isinstance(x, str) and "${" in v and v.strip() != v else "")
            raise SceneError.at(where, f"{title}: {what} must be a finite number, got {x!r}{hint}", "invalid-value")
        if not lo <= x <= hi:  # a mistake, not a wish to be clamped: roughness 5 is not a rougher surface
            raise SceneError.at(where, f"{title}: {what} must be in [{lo:g}, {hi:g}], got {x!r}", "invalid-value")
        return float(x)

    def colour(v: Any, what: str) -> tuple[float, float, float]:
        where = at(what)
        x = _eval(v, env, where)
        if not isinstance(x, (list, tuple)) or len(x) != 3 or not all(isinstance(c, (int, float)) and math.isfinite(c) for c in x):
            raise SceneError.at(where, f"{title}: {what} must be 3 finite numbers, got {x!r}", "invalid-value")
        if any(c < 0 for c in x):
            raise SceneError.at(where, f"{title}: {what} must not be negative", "invalid-value")
        return tuple(float(c) for c in x)  # type: ignore[return-value]

    albedo = colour(m.albedo, "albedo")
    if m.model == "lambert":
        return MaterialData("lambert", albedo, name=name)
    tex: dict[str, np.ndarray] = {}
    for slot in TEXTURE_SLOTS:
        ref = getattr(m.textures, slot)
        if ref:
            tex[slot] = load_texture(base / ref, at("textures", slot), title)
    emissive = colour(m.emissive, "emissive")
    return MaterialData(
        "pbr", albedo, roughness=num(m.roughness, 0.0, 1.0, "roughness"), metallic=num(m.metallic, 0.0, 1.0, "metallic"),
        emissive=emissive, reflectivity=num(m.reflectivity, 0.0, 1.0, "reflectivity"), textures=tex, name=name,
    )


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


def load_scene(source: str | Path | Mapping[str, Any] | BaseModel, *, base_dir: str | Path | None = None,
               name: str = "<scene>") -> SceneData:
    """Read, validate and build a scene: a file, a built-in scene's name, or the scene itself as a mapping
    or a :class:`~rgraph.scene.model.SceneFile` (mesh and texture paths then resolve against ``base_dir``,
    the working directory by default, and messages locate values by key path, named ``name``:
    ``<scene>:objects[2].material.roughness``)."""
    if isinstance(source, (Mapping, BaseModel)):
        data = source.model_dump(mode="json", exclude_unset=True) if isinstance(source, BaseModel) else dict(source)
        return _build(data_tree(data, name), name, Path(base_dir or Path.cwd()))
    p = find_builtin(str(source), BUILTIN_SCENES)
    if p is None:
        why = why_not_a_file(str(source), "scene file")
        hint = not_found_hint(str(source), "scene", BUILTIN_SCENES, "pipeline", BUILTIN_PIPELINES) \
            if why.startswith("no such") else ""
        raise SceneError.at(Loc(str(source) or "''"), why + hint, "io")
    disp = display_path(p)
    return _build(load_yaml(p, disp), disp, p.parent)


def _build(tree: Any, disp: str, base: Path) -> SceneData:
    if not isinstance(tree, YMap):
        raise SceneError.at(getattr(tree, "loc", Loc(disp, 1, 1)), "a scene file must be a mapping", "wrong-type")
    if not tree and not disp.startswith("<"):  # an empty file is a mistake (a save that failed), not a scene
        raise SceneError.at(Loc(disp, 1, 1), "the scene file is empty: give it objects: (and lights:, a camera:)",
                            "empty-scene")
    pipeline_keys = {str(k) for k in tree} & PIPELINE_KEYS
    if pipeline_keys and not set(map(str, tree)) & set(SceneFile.model_fields) - {"description"}:
        raise SceneError.at(tree.loc, f"this is a pipeline file ({', '.join(sorted(pipeline_keys))}), not a scene: give it "
                            "as the PIPELINE argument (rgraph render PIPELINE SCENE)", "wrong-file-kind")
    sf: SceneFile = validate_tree(SceneFile, tree, disp, SceneError)
    b = _Builder(sf, tree, base)
    _check_object_count(sf, b)
    for oi, obj in enumerate(sf.objects):
        b.add_object(oi, obj)
    _check_scene_size(b, disp)
    return SceneData(disp, sf.camera, sf.ambient, sf.background, _lights(sf, b), b.meshes, b.materials, b.objects,
                     _environment(sf, b, base))


def _environment(sf: SceneFile, b: _Builder, base: Path) -> EnvironmentData | None:
    env = sf.environment
    if env is None:
        return None
    if env.sky is not None:
        s = env.sky
        img = sky_image(s.zenith, s.horizon, s.ground, s.sun_direction, s.sun_color, s.sun_size, s.resolution)
        return EnvironmentData(img, env.intensity, env.rotation, "sky")
    assert env.file is not None
    img = read_environment(base / env.file, b.where("environment", "file"))
    return EnvironmentData(img, env.intensity, env.rotation, env.file)


def _check_object_count(sf: SceneFile, b: _Builder) -> None:
    """Grids counted before any is expanded: the object that would pass the limit is named, at once."""
    total = 0
    for oi, obj in enumerate(sf.objects):
        total += math.prod(obj.grid.counts) if obj.grid is not None else 1
        if total > MAX_OBJECTS:
            raise SceneError.at(b.where("objects", oi, *(["grid"] if obj.grid is not None else [])),
                                f"{obj.name or f'object {oi}'}: the scene would hold more than {MAX_OBJECTS} objects",
                                "scene-limit")


def _check_scene_size(b: _Builder, disp: str) -> None:
    """Objects (mesh files add theirs), drawn triangles and texture bytes within :mod:`rgraph.core.limits`."""
    if len(b.objects) > MAX_OBJECTS:
        raise SceneError.at(b.where("objects"), f"the scene holds {len(b.objects)} objects, more than {MAX_OBJECTS}",
                            "scene-limit")
    triangles = sum(len(b.meshes[o.mesh].indices) for o in b.objects)
    if triangles > MAX_TRIANGLES:
        raise SceneError.at(b.where("objects"), f"the scene draws {triangles} triangles, more than {MAX_TRIANGLES}",
                            "scene-limit")
    texture_bytes = sum(img.nbytes for m in b.materials for img in {id(t): t for t in m.textures.values()}.values())
    if texture_bytes > MAX_SCENE_TEXTURE_BYTES:
        raise SceneError.at(b.where("materials"), f"the scene's textures take {texture_bytes >> 20} MiB, more than "
                            f"{MAX_SCENE_TEXTURE_BYTES >> 20} MiB", "scene-limit")


def _lights(sf: SceneFile, b: _Builder) -> list[LightData]:
    """The lights with their names (``light<i>`` unless named), each name once."""
    out: list[LightData] = []
    for i, light in enumerate(sf.lights):
        name = light.name or f"light{i}"
        if any(l.name == name for l in out):
            raise SceneError.at(b.where("lights", i, *(["name"] if light.name else [])),
                                f"two lights are named {name!r}", "duplicate-name")
        out.append(dataclasses.replace(_light(light, name), where=b.where("lights", i, *(["shadow"] if light.shadow else []))))
    return out


def _light(light: Any, name: str) -> LightData:
    shadow = light.shadow
    if light.type == "point":
        return LightData("point", light.position, (0.0, -1.0, 0.0), light.color, light.intensity, light.radius, name,
                         shadow)
    d = np.asarray(light.direction, np.float64) / np.linalg.norm(light.direction)
    return LightData("directional", (0.0, 0.0, 0.0), (float(d[0]), float(d[1]), float(d[2])), light.color,
                     light.intensity, 0.0, name, shadow)


class _Builder:
    """Accumulates meshes, materials and objects; shapes, mesh files and constant materials are shared."""

    def __init__(self, sf: SceneFile, tree: YMap, base: Path) -> None:
        self.sf, self.tree, self.base = sf, tree, base
        self.meshes: list[MeshData] = []
        self.materials: list[MaterialData] = []
        self.objects: list[ObjectData] = []
        self._material_index: dict[int, int] = {}
        self._shapes: dict[str, int] = {}
        self._box: dict[int, np.ndarray] = {}  # mesh -> its bounding box's corners (_corners)
        self._mirror: dict[int, int] = {}  # mesh -> its copy wound the other way (for mirroring transforms)
        self._files: dict[str, list[tuple[int, int, np.ndarray]]] = {}
        self._named: dict[str, MaterialData] = {}  # materials without per-cell expressions, built once
        for name, m in sf.materials.items():
            if not any(is_interpolated(v) for v in m.model_dump().values() if isinstance(v, str)):
                self._named[name] = _material_data(m, name, {}, functools.partial(self.where, "materials", name), base)

    def where(self, *keys: Any) -> Loc:
        return locate(self.tree, keys) or self.tree.loc

    def add_object(self, oi: int, obj: Any) -> None:
        label = obj.name or f"object {oi}"
        copies = math.prod(obj.grid.counts) if obj.grid is not None else 1
        if len(self.objects) + copies > MAX_OBJECTS:
            raise SceneError.at(self.where("objects", oi, *(["grid"] if obj.grid is not None else [])),
                                f"{label}: the scene would hold more than {MAX_OBJECTS} objects", "scene-limit")
        base_matrix = obj.transform.matrix()
        for off, env in _grid_offsets(obj.grid):
            md = self._material(oi, obj, env)
            m = base_matrix.copy()
            m[:3, 3] += off
            if obj.shape is not None:
                assert md is not None
                self._place(self._shape(obj, oi, label), self._add_material(md), m, label, obj, oi)
            else:
                for mesh_i, mat_i, node_m in self._mesh_file(obj, oi, md):
                    self._place(mesh_i, mat_i, m @ node_m, label, obj, oi)

    def _place(self, mesh_i: int, mat_i: int, m: np.ndarray, label: str, obj: Any, oi: int) -> None:
        """One object. A mirroring transform (negative determinant: ``scale: [-1, 1, 1]``) turns its
        triangles' winding around, so back-face culling would keep the inside: it draws a copy of the mesh
        wound the other way."""
        self._check_placement(m, self._corners(mesh_i), label, obj, oi)
        if np.linalg.det(m[:3, :3]) < 0:
            mesh_i = self._mirrored(mesh_i)
        self.objects.append(ObjectData(mesh_i, mat_i, m, label, tuple(obj.tags), dict(obj.properties)))

    def _corners(self, mesh_i: int) -> np.ndarray:
        """The mesh's bounding-box corners, homogeneous (8, 4): once per mesh, not per grid copy."""
        if mesh_i not in self._box:
            pos = self.meshes[mesh_i].positions
            self._box[mesh_i] = box_corners(pos.min(0), pos.max(0))
        return self._box[mesh_i]

    def _check_placement(self, m: np.ndarray, corners: np.ndarray, label: str, obj: Any, oi: int) -> None:
        """The transform is invertible and finite, and what it places stays inside the range of a scene's
        numbers (vertices of 3e38, or 1e30 times a scale of 1e12, overflowed the GPU blocks' float32 into
        Inf cameras and lights, exit 0): reported at the object's transform (else its mesh or shape)."""
        where = self.where("objects", oi, *(["transform"] if "transform" in obj.model_fields_set else
                                            ["mesh" if obj.mesh is not None else "shape"]))
        with np.errstate(all="ignore"):  # a bad transform is reported, not warned about
            det = np.linalg.det(m[:3, :3]) if np.all(np.isfinite(m)) else np.nan
            if not np.isfinite(det) or abs(det) < 1e-18 or not np.all(np.abs(m) < 3e38):
                raise SceneError.at(where, f"{label}: degenerate or non-finite transform (its scale's determinant is "
                                           f"{det:.3g}; at least 1e-18)", "invalid-value")
            reach = float(np.abs(corners @ m.T)[:, :3].max())
        if not reach <= MAX_SCENE_VALUE:
            raise SceneError.at(where, f"{label}: reaches {reach:.3g} in the world, beyond ±{MAX_SCENE_VALUE:g}, the range a "
                                       "scene's numbers may take", "invalid-value")

    def _mirrored(self, mesh_i: int) -> int:
        if mesh_i not in self._mirror:
            src = self.meshes[mesh_i]
            self._mirror[mesh_i] = len(self.meshes)
            self.meshes.append(dataclasses.replace(src, indices=np.ascontiguousarray(src.indices[:, ::-1])))
        return self._mirror[mesh_i]

    def _material(self, oi: int, obj: Any, env: dict[str, Any]) -> MaterialData | None:
        if isinstance(obj.material, str):
            if obj.material not in self.sf.materials:
                raise SceneError.at(self.where("objects", oi, "material"), f"unknown material {obj.material!r}"
                                    f"{suggest(obj.material, self.sf.materials)}", "unknown-material")
            return self._named.get(obj.material) or _material_data(
                self.sf.materials[obj.material], obj.material, env, functools.partial(self.where, "materials", obj.material),
                self.base)
        if obj.material is None:
            return None
        key = f"inline:{oi}"
        md = self._named.get(key) if not env else None
        if md is None:
            owner = repr(obj.name) if obj.name else f"object {oi}"
            md = _material_data(obj.material, obj.name or f"object {oi}", env,
                                functools.partial(self.where, "objects", oi, "material"), self.base, f"the material of {owner}")
            if not env:
                self._named[key] = md
        return md

    def _add_material(self, md: MaterialData) -> int:
        if id(md) not in self._material_index:
            self._material_index[id(md)] = len(self.materials)
            self.materials.append(md)
        return self._material_index[id(md)]

    def _shape(self, obj: Any, oi: int, label: str) -> int:
        key = obj.shape.model_dump_json()
        if key not in self._shapes:
            self._shapes[key] = len(self.meshes)
            self.meshes.append(check_mesh(shape_mesh(obj.shape), self.where("objects", oi), label))
        return self._shapes[key]

    def _mesh_file(self, obj: Any, oi: int, md: MaterialData | None) -> list[tuple[int, int, np.ndarray]]:
        assert obj.mesh is not None
        key = f"file:{obj.mesh}:{id(md)}"
        if key not in self._files:
            parts = []
            for mesh, mat, node_m in load_mesh_file(self.base / obj.mesh, self.where("objects", oi, "mesh"), md):
                self.meshes.append(mesh)
                parts.append((len(self.meshes) - 1, self._add_material(mat), node_m))
            self._files[key] = parts
        return self._files[key]
