"""The viewer's camera controller: orbit / pan / zoom around a target, and a fly mode (WASD + mouse),
starting at the scene's camera; as a scene ``camera:`` again for ``rgraph render``."""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..core.errors import Loc, UsageError
from ..lang.builtins import BUILTIN_SCENES, find_builtin
from ..scene.data import LightData
from ..scene.model import Camera
from .script_files import WriteBudget, read_bounded

__all__ = ["CameraController", "camera_mapping", "light_mapping", "write_scene_with_camera"]

_MAX_PITCH = math.radians(89.0)


def _unit(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-12 else v


class CameraController:
    """Spherical coordinates (yaw, pitch, distance) of the eye around ``target``, in the frame of ``up``."""

    def __init__(self, camera: Camera) -> None:
        self.initial = camera
        self.reset()

    def reset(self) -> None:
        c = self.initial
        self.up = _unit(np.asarray(c.up, np.float64))
        helper = np.array([0.0, 0.0, 1.0]) if abs(self.up[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        self.e1 = _unit(np.cross(self.up, helper))  # x for y-up
        self.e2 = np.cross(self.e1, self.up)  # z for y-up
        self.target = np.asarray(c.target, np.float64)
        d = np.asarray(c.position, np.float64) - self.target
        self.distance = float(np.linalg.norm(d))
        self.pitch = math.asin(max(-1.0, min(1.0, float(d @ self.up) / self.distance)))
        self.yaw = math.atan2(float(d @ self.e1), float(d @ self.e2))
        self.version = getattr(self, "version", 0) + 1  # bumped on every change: the frame block is rewritten

    def _offset(self) -> np.ndarray:
        """From the target to the eye."""
        cp = math.cos(self.pitch)
        offset: np.ndarray = self.distance * (cp * (math.sin(self.yaw) * self.e1 + math.cos(self.yaw) * self.e2)
                                              + math.sin(self.pitch) * self.up)
        return offset

    @property
    def position(self) -> np.ndarray:
        eye: np.ndarray = self.target + self._offset()
        return eye

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(forward, right, camera up) in world space."""
        fwd = _unit(-self._offset())
        right = _unit(np.cross(fwd, self.up))
        return fwd, right, np.cross(right, fwd)

    def orbit(self, dyaw_deg: float, dpitch_deg: float) -> None:
        """Turn the eye around the target (degrees; positive pitch raises the eye)."""
        self.yaw -= math.radians(dyaw_deg)
        self.pitch = max(-_MAX_PITCH, min(_MAX_PITCH, self.pitch + math.radians(dpitch_deg)))
        self.version += 1

    def pan(self, dx: float, dy: float) -> None:
        """Slide eye and target in the view plane by fractions of the view's height at the target."""
        _, right, cam_up = self.basis()
        h = 2.0 * self.distance * math.tan(math.radians(self.initial.fov) / 2)
        self.target = self.target + (right * dx + cam_up * dy) * h
        self.version += 1

    def zoom(self, factor: float) -> None:
        """Scale the distance to the target (< 1 moves closer)."""
        self.distance = max(self.initial.near * 2, self.distance * max(factor, 1e-3))
        self.version += 1

    def fly(self, forward: float = 0.0, right: float = 0.0, up: float = 0.0, dyaw_deg: float = 0.0, dpitch_deg: float = 0.0) -> None:
        """Move the eye (world units along the view axes) and turn the view around the eye (degrees)."""
        fwd, r, _ = self.basis()
        eye = self.position + fwd * forward + r * right + self.up * up
        self.yaw += math.radians(dyaw_deg)
        self.pitch = max(-_MAX_PITCH, min(_MAX_PITCH, self.pitch - math.radians(dpitch_deg)))
        self.target = eye - self._offset()
        self.version += 1

    def camera(self) -> Camera:
        """The current view as a scene camera (same fov, near, far and up as the scene's)."""
        pos = tuple(float(v) for v in self.position)
        tgt = tuple(float(v) for v in self.target)
        return self.initial.model_copy(update={"position": pos, "target": tgt})


def camera_mapping(cam: Camera) -> dict[str, Any]:
    """The ``camera:`` of a scene file, rounded to what reproduces the view."""
    def r(v: Any) -> list[float]:
        return [round(float(x), 6) for x in v]

    return {"position": r(cam.position), "target": r(cam.target), "up": r(cam.up), "fov": cam.fov,
            "near": cam.near, "far": cam.far}


_LIGHT_FIELDS = {"point": ("position", "color", "intensity", "radius"), "directional": ("direction", "color", "intensity")}


def light_mapping(light: LightData) -> dict[str, Any]:
    """The fields of a scene's ``lights:`` entry the viewer edits, as the file writes them."""
    def r(v: Any) -> Any:
        return [round(float(x), 6) for x in v] if isinstance(v, (tuple, list)) else round(float(v), 6)

    return {k: r(getattr(light, k)) for k in _LIGHT_FIELDS[light.kind]}


def write_scene_with_camera(scene_source: str, cam: Camera, out: str | Path,
                            edited_lights: Mapping[int, LightData] | None = None, budget: WriteBudget | None = None,
                            loc: Loc | None = None) -> Path:
    """Copy the scene file (a path or a built-in name) to ``out`` with its camera replaced, and the lights
    the session edited (``{index: light}``) written as they are now, so the file renders what was on screen;
    mesh and texture paths are relative to the original, so ``out`` belongs in the same folder when the
    scene has any. Written atomically, from ``budget`` (a script's); a scene file an edit broke (no longer
    YAML, not a mapping, fewer lights) is a located ``bad-script`` error."""
    where = loc or Loc(str(out))
    path = find_builtin(scene_source, BUILTIN_SCENES)
    if path is None:
        raise UsageError.at(where, f"write_camera: the scene {scene_source} is gone", "bad-script")
    text = read_bounded(path, where, "write_camera: the scene")
    try:
        data = yaml.safe_load(text) or {}
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" (line {mark.line + 1})" if mark is not None else ""
        raise UsageError.at(where, f"write_camera: the scene {path.name} is no longer valid YAML{at}", "bad-script") from None
    lights = data.get("lights") if isinstance(data, dict) else None
    if not isinstance(data, dict) or (edited_lights and not (isinstance(lights, list) and
                                                              len(lights) > max(edited_lights) and
                                                              all(isinstance(lights[i], dict) for i in edited_lights))):
        raise UsageError.at(where, f"write_camera: the scene {path.name} is no longer a scene mapping with the lights "
                            "the viewer shows", "bad-script")
    data["camera"] = camera_mapping(cam)
    for i, light in (edited_lights or {}).items():
        data["lights"][i].update(light_mapping(light))  # the session's lights are the file's, in its order
    out = Path(out)
    (budget or WriteBudget()).write(out, f"# written by rgraph view from {path.name}\n" + yaml.safe_dump(data, sort_keys=False),
                                    where, "write_camera")
    return out
