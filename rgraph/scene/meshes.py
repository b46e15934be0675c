"""Mesh files (glTF, OBJ, PLY, ... through trimesh) and texture images, checked and made finite."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import Loc, SceneError
from ..core.limits import MAX_MESH_BYTES, MAX_SCENE_VALUE, MAX_TEXTURE_PIXELS
from ..core.paths import is_file
from .data import MaterialData, MeshData

__all__ = ["load_mesh_file", "check_mesh", "load_texture", "MAX_MESH_BYTES"]



def _rgba8(img: Any) -> np.ndarray:
    """A PIL image as (h, w, 4) uint8, row 0 = top of the image."""
    a = np.asarray(img.convert("RGBA"), dtype=np.uint8)
    return np.ascontiguousarray(a)


def check_mesh(m: MeshData, where: Loc, label: str) -> MeshData:
    n = len(m.positions)
    if n == 0 or len(m.indices) == 0:
        raise SceneError.at(where, f"{label}: mesh has no triangles", "bad-mesh")
    if not np.all(np.isfinite(m.positions)):
        raise SceneError.at(where, f"{label}: mesh has non-finite vertex positions", "bad-mesh")
    largest = float(np.abs(m.positions).max())
    if largest > MAX_SCENE_VALUE:
        raise SceneError.at(where, f"{label}: vertex coordinates reach {largest:.3g}, beyond "
                                   f"±{MAX_SCENE_VALUE:g}, the range a scene's numbers may take", "bad-mesh")
    if m.indices.max() >= n:
        raise SceneError.at(where, f"{label}: triangle index {int(m.indices.max())} out of range ({n} vertices)", "bad-mesh")
    # a missing (zero or non-finite) vertex normal stays zero: the G-buffer shaders then use the
    # triangle's geometric normal (lib/gbuffer_out.glsl), which no object-space guess can match
    length = np.linalg.norm(np.nan_to_num(m.normals, nan=0.0, posinf=0.0, neginf=0.0), axis=1)
    good = np.isfinite(m.normals).all(1) & (length >= 1e-8)
    m.normals[~good] = 0.0
    m.normals[good] /= length[good, None]
    if not np.all(np.isfinite(m.uvs)):
        m.uvs = np.nan_to_num(m.uvs, nan=0.0, posinf=0.0, neginf=0.0)
    return m


def load_mesh_file(path: Path, where: Loc, override: MaterialData | None) -> list[tuple[MeshData, MaterialData, np.ndarray]]:
    """Read a mesh file with trimesh; return (mesh, material, node transform) per geometry instance."""
    import trimesh

    if not is_file(path):
        raise SceneError.at(where, f"mesh file not found: {path}", "missing-mesh")
    total = path.stat().st_size
    if path.suffix.lower() == ".gltf":
        total += sum(p.stat().st_size for p in path.parent.glob("*.bin"))
    if total > MAX_MESH_BYTES:
        raise SceneError.at(where, f"mesh file too large ({total / 1e6:.0f} MB)", "bad-mesh")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scene: Any = trimesh.load(str(path), force="scene")
    except Exception as exc:  # trimesh raises many kinds
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        if isinstance(exc, IndexError):  # numpy's words, 0-based, for a file that counts from 1
            msg = "a face refers to a vertex the file does not have"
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
        mesh = check_mesh(mesh, where, path.name)
        if override is not None:
            mat = override
        else:
            key = id(getattr(visual, "material", None))
            if key not in cache:
                cache[key] = _material_from_trimesh(getattr(visual, "material", None), str(gname))
            mat = cache[key]
        out.append((mesh, mat, np.asarray(matrix, dtype=np.float64)))
    if not out:
        raise SceneError.at(where, f"{path.name} contains no triangle with finite vertex positions", "bad-mesh")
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
        emissive = (0.0, 0.0, 0.0) if em is None else tuple(max(float(x), 0.0) for x in np.asarray(em, dtype=np.float64)[:3])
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


def load_texture(path: Path, where: Loc, owner: str) -> np.ndarray:
    from PIL import Image

    if not is_file(path):
        raise SceneError.at(where, f"{owner}: texture not found: {path}", "missing-texture")
    try:
        with Image.open(path) as img:
            if img.width * img.height > MAX_TEXTURE_PIXELS:
                raise SceneError.at(where, f"texture {path.name} is too large", "bad-texture")
            return _rgba8(img)
    except SceneError:
        raise
    except Exception as exc:
        raise SceneError.at(where, f"cannot read texture {path.name}: {exc}", "bad-texture") from None
