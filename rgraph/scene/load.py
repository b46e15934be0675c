"""Scenes: a YAML file of camera, lights, materials and objects, loaded into a :class:`SceneData`.

Everything here is CPU-side and GL-free: shapes and mesh files become meshes (concatenated by the
executor into one vertex and one index buffer), grids of objects are expanded with their
per-cell expressions, and materials are evaluated. The scene's :class:`Features` are what
pipeline ``when:`` conditions read, so a scene with no PBR material, reflective surface or
occluder runs no pass for it.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..core.contract import TEXTURE_SLOTS
from ..core.errors import Loc, PipelineError, SceneError
from ..lang.expr import interpolation, is_interpolated, suggest
from ..lang.loader import BUILTIN_SCENES, display_path, find_builtin, validate_tree
from ..lang.yaml_tree import YMap, load_yaml, locate
from .data import LightData, MaterialData, MeshData, ObjectData, SceneData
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
            tex[slot] = load_texture(base / ref, where, name)
    emissive = vec(m.emissive, "emissive")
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
                    meshes.append(check_mesh(shape_mesh(obj.shape), loc_obj, label))
                assert md is not None
                objects.append(ObjectData(shape_cache[skey], add_material(md), m, label))
            else:
                assert obj.mesh is not None
                fkey = f"file:{obj.mesh}:{id(md)}"
                if fkey not in shape_cache:
                    loaded = load_mesh_file(base / obj.mesh, where("objects", oi, "mesh"), md)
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
