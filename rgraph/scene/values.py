"""The scene's values as expressions read them: ``scene.light.<name>.position``, ``scene.bounds.center``,
``scene.camera.projection``..., and per drawn object ``object.<property>``.

Vectors are lists, matrices column-major lists of 16 (or 9) numbers, as GLSL reads a ``mat4`` uniform;
positions and directions are in world space (a tutorial-style shader multiplies by ``scene.camera.view``
itself). Without a scene (``rgraph lint``) these names exist but hold placeholders of the right shape
(:func:`placeholder`), so a pipeline using them still lints and its uniforms are type-checked.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .cameras import scene_camera
from .data import SceneData

__all__ = ["SCENE_VALUE_PREFIXES", "OBJECT_PREFIX", "scene_values", "object_values", "placeholder", "is_scene_value"]

SCENE_VALUE_PREFIXES = ("scene.light.", "scene.bounds.", "scene.camera.", "scene.ambient", "scene.background",
                        "scene.environment.")
OBJECT_PREFIX = "object."

_VEC3 = {"position", "direction", "color", "min", "max", "center", "size", "target", "up", "ambient", "background",
         "albedo", "emissive"}
_MAT4 = {"view", "projection", "view_projection", "model"}
_INT = {"index", "material_id", "cascades"}
_BOOL = {"directional", "shadow"}


def is_scene_value(name: str) -> bool:
    return name.startswith(SCENE_VALUE_PREFIXES)


def _column_major(m: np.ndarray) -> list[float]:
    return [float(x) for x in m.T.reshape(-1)]


def _vec(v: Any) -> list[float]:
    return [float(x) for x in v]


def scene_values(scene: SceneData, size: tuple[int, int]) -> dict[str, Any]:
    """Every ``scene.*`` value of ``scene`` rendered at ``size`` (the projection depends on the aspect)."""
    out: dict[str, Any] = {"scene.ambient": _vec(scene.ambient), "scene.background": _vec(scene.background)}
    for i, li in enumerate(scene.lights):
        p = f"scene.light.{li.name or f'light{i}'}."
        out.update({p + "index": i, p + "position": _vec(li.position), p + "direction": _vec(li.direction),
                    p + "color": _vec(li.color), p + "intensity": float(li.intensity), p + "radius": float(li.radius),
                    p + "directional": li.kind == "directional", p + "shadow": li.shadow is not None,
                    p + "cascades": li.shadow.cascades if li.shadow is not None else 1})
    lo, hi = scene.bounds()
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        lo = hi = np.zeros(3)
    out.update({"scene.bounds.min": _vec(lo), "scene.bounds.max": _vec(hi), "scene.bounds.center": _vec((lo + hi) / 2),
                "scene.bounds.size": _vec(hi - lo), "scene.bounds.radius": float(np.linalg.norm(hi - lo) / 2)})
    env = scene.environment
    out.update({"scene.environment.intensity": float(env.intensity) if env else 0.0,
                "scene.environment.rotation": float(env.rotation) if env else 0.0})
    c, cam = scene.camera, scene_camera(scene, size)
    out.update({"scene.camera.position": _vec(c.position), "scene.camera.target": _vec(c.target),
                "scene.camera.up": _vec(c.up), "scene.camera.fov": float(c.fov), "scene.camera.near": float(c.near),
                "scene.camera.far": float(c.far), "scene.camera.view": _column_major(cam.view),
                "scene.camera.projection": _column_major(cam.proj),
                "scene.camera.view_projection": _column_major(cam.view_proj)})
    return out


def object_values(scene: SceneData, index: int) -> dict[str, Any]:
    """What a per-draw uniform reads of object ``index``: its properties, then its material and transform."""
    o = scene.objects[index]
    m = scene.materials[o.material]
    out: dict[str, Any] = {f"{OBJECT_PREFIX}{k}": (list(v) if isinstance(v, tuple) else v) for k, v in o.properties.items()}
    normal = np.linalg.inv(o.model[:3, :3]).T
    builtin = {"index": index, "model": _column_major(o.model), "normal_matrix": _column_major(normal),
               "albedo": _vec(m.albedo), "roughness": float(m.roughness), "metallic": float(m.metallic),
               "emissive": _vec(m.emissive), "material_id": m.material_id}
    for k, v in builtin.items():
        out.setdefault(f"{OBJECT_PREFIX}{k}", v)
    return out


def placeholder(name: str) -> Any:
    """A value of the right shape for a scene or object name when no scene is given (lint)."""
    last = name.rsplit(".", 1)[-1]
    if last in _MAT4:
        return _column_major(np.eye(4))
    if last == "normal_matrix":
        return _column_major(np.eye(3))
    if last in _VEC3:
        return [0.0, 0.0, -1.0] if last == "direction" else [0.0, 0.0, 0.0]
    if last in _INT:
        return 0
    if last in _BOOL:
        return False
    return 1.0
