"""The scene packed into the GPU blocks of the shader contract: the ``Frame`` uniform block and the
per-object table, as the exact bytes the executor uploads (layouts in :mod:`rgraph.core.contract`,
``shaders/lib/frame.glsl`` and ``shaders/lib/objects.glsl``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..core import contract
from ..core.blocks import Layout, Struct, layout
from ..core.contract import MAX_LIGHT_VIEWS, MAX_LIGHTS, TEXTURE_FLAGS
from .cameras import CameraView, light_camera, scene_camera
from .data import LightData, SceneData, view_matrix

__all__ = ["frame_block", "light_frame_block", "objects_block", "texture_flags", "BlockWriter", "jittered"]


class BlockWriter:
    """Writes a block's members by name at the offsets its description gives (rgraph.core.contract):
    the packers hold no offsets of their own, so a field changed in the description moves them too.

    A matrix is given as the math-order numpy matrix and written column by column at the layout's column
    stride (a std430 mat3 is three vec4 columns); a vector takes up to its component count (the rest stay
    zero); an ``int``/``uint`` member is written as 32-bit integers into the float32 buffer in place."""

    def __init__(self, lay: Layout, buf: np.ndarray, base: int = 0) -> None:
        self.lay, self.buf, self.base = lay, buf, base
        self.ints = buf.view(np.int32)

    def row(self, index: int) -> BlockWriter:
        """A writer for row ``index`` of a table whose rows this layout describes (the per-object table)."""
        return BlockWriter(self.lay, self.buf, self.base + index * self.lay.size)

    def put(self, path: str, value: Any) -> None:
        offset, member = self.lay.member(path)
        j = (self.base + offset) // 4
        t = member.field.type
        if isinstance(t, Struct) or member.field.count is not None:
            raise KeyError(f"{path!r} is a struct or an array: write its members")
        if t.cols > 1:
            step = member.column_stride // 4  # each column at its stride: one row of this view a column
            columns = self.buf[j : j + t.cols * step].reshape(t.cols, step)
            columns[:, : t.rows] = np.asarray(value, dtype=np.float64)[: t.rows, : t.cols].T
            return
        vals: Sequence[Any] = (value,) if np.isscalar(value) else value
        if len(vals) > t.rows:
            raise ValueError(f"{path!r} holds {t.rows} components, got {len(vals)}")
        target = self.buf if t.base == "float" else self.ints
        target[j : j + len(vals)] = vals


def texture_flags(textures: dict[str, Any]) -> int:
    """The TEX_* bits of a material's texture set, as the G-buffer shaders test them."""
    return sum(bit for name, bit in TEXTURE_FLAGS.items() if name in textures)


def light_frame_block(scene: SceneData, light: int, face: int, viewport: tuple[int, int], output: tuple[int, int],
                      views: Sequence[tuple[int, int]] = ()) -> np.ndarray:
    """The ``Frame`` block of a raster pass rendering from light view (``light``, ``face``) into a
    ``viewport``; the view (a cascade) and the listed light views are fitted to the ``output``'s camera."""
    return frame_block(scene, viewport, views=views, camera=light_camera(scene, light, face, output), output=output)


def frame_block(scene: SceneData, size: tuple[int, int], frame: int = 0, views: Sequence[tuple[int, int]] = (),
                camera: CameraView | None = None, output: tuple[int, int] | None = None,
                jitter: tuple[float, float] = (0.0, 0.0), prev_view_proj: np.ndarray | None = None) -> np.ndarray:
    """The std140 ``Frame`` uniform block as float32 (ints reinterpreted in place).

    Lights are given in view space, the space every screen pass works in. ``views`` are the plan's
    light views, (light, face) in order: each gets the matrix from camera view space to its clip space.
    ``camera`` replaces the scene's camera (a raster pass rendering from a light; ``size`` is then its
    viewport and ``output`` the size the light views' cascades are fitted to). ``jitter`` (pixels) moves
    the projection by a sub-pixel offset (a temporal anti-aliasing sample); ``prev_view_proj`` is last
    frame's unjittered view_proj (default: this frame's).
    """
    cam = camera or scene_camera(scene, size)
    view, proj = cam.view, jittered(cam.proj, jitter, size)
    lay = layout(contract.FRAME)
    buf = np.zeros(lay.size // 4, dtype=np.float32)
    out = BlockWriter(lay, buf)
    for name, m in (("u_view", view), ("u_proj", proj), ("u_inv_proj", np.linalg.inv(proj)),
                    ("u_inv_view", np.linalg.inv(view)), ("u_view_proj", proj @ view)):
        out.put(name, m)
    w, h = size
    out.put("u_viewport", (w, h, 1.0 / w, 1.0 / h))
    out.put("u_clip", (cam.near, cam.far, cam.fov, w / h))
    out.put("u_ambient", scene.ambient)
    out.put("u_background", scene.background)
    out.put("u_counts", (min(len(scene.lights), MAX_LIGHTS), frame, min(len(views), MAX_LIGHT_VIEWS), 0))
    out.put("u_prev_view_proj", prev_view_proj if prev_view_proj is not None else cam.proj @ view)
    ndc = (2.0 * jitter[0] / size[0], 2.0 * jitter[1] / size[1])
    out.put("u_jitter", (jitter[0], jitter[1], *ndc))
    _write_views(out, np.linalg.inv(view_matrix(scene)), scene, views, output or size)
    for i, light in enumerate(scene.lights[:MAX_LIGHTS]):
        _write_light(out, f"u_lights[{i}]", view, light, _view_range(views, i), scene.shadow_cube(i))
    return buf


def jittered(proj: np.ndarray, jitter: tuple[float, float], size: tuple[int, int]) -> np.ndarray:
    """``proj`` moving every point by ``jitter`` pixels on screen: NDC x' = x + 2 jx / width (so clip x' =
    x + that times w: the w row added to the x and y rows), perspective or orthographic alike."""
    if jitter == (0.0, 0.0):
        return proj
    out = proj.copy()
    out[0] += (2.0 * jitter[0] / size[0]) * proj[3]
    out[1] += (2.0 * jitter[1] / size[1]) * proj[3]
    return out


def _view_range(views: Sequence[tuple[int, int]], light: int) -> tuple[int, int]:
    idx = [k for k, (li, _) in enumerate(views[:MAX_LIGHT_VIEWS]) if li == light]
    return (idx[0], len(idx)) if idx else (-1, 0)


def _write_views(out: BlockWriter, inv_view: np.ndarray, scene: SceneData, views: Sequence[tuple[int, int]],
                 size: tuple[int, int]) -> None:
    for k, (light, face) in enumerate(views[:MAX_LIGHT_VIEWS]):
        cam = light_camera(scene, light, face, size)
        out.put(f"u_light_views[{k}].view_proj", cam.view_proj @ inv_view)
        out.put(f"u_light_views[{k}].params", (*cam.extent, cam.near, cam.far))
        out.put(f"u_light_views[{k}].cascade", cam.split)


def _write_light(out: BlockWriter, at: str, view: np.ndarray, light: LightData, views: tuple[int, int],
                 cube: int) -> None:
    if light.kind == "point":
        p = view @ np.array([*light.position, 1.0])
        out.put(f"{at}.position_type", (p[0], p[1], p[2], 0.0))
        out.put(f"{at}.direction_radius", (0.0, 0.0, 0.0, light.radius))
    else:
        d = view[:3, :3] @ np.asarray(light.direction)
        d /= max(float(np.linalg.norm(d)), 1e-12)
        out.put(f"{at}.position_type", (0.0, 0.0, 0.0, 1.0))
        out.put(f"{at}.direction_radius", (d[0], d[1], d[2], 0.0))
    out.put(f"{at}.color_intensity", (*light.color, light.intensity))
    out.put(f"{at}.views", (*views, int(light.shadow is not None), cube))
    s = light.shadow
    if s is not None:
        out.put(f"{at}.shadow", (s.resolution, s.bias, s.normal_bias, s.pcf))


def objects_block(scene: SceneData, order: list[int] | None = None) -> np.ndarray:
    """The std430 per-object table: model matrix, normal matrix, material parameters, one row an object
    at the stride of ``ObjectData`` (the ``objects[]`` array of the description)."""
    idx = list(range(len(scene.objects))) if order is None else order
    row = layout(contract.OBJECT_DATA, contract.OBJECTS.std)
    buf = np.zeros(len(idx) * row.size // 4, dtype=np.float32)
    table = BlockWriter(row, buf)
    for r, oi in enumerate(idx):
        o = scene.objects[oi]
        m = scene.materials[o.material]
        out = table.row(r)
        out.put("model", o.model)
        out.put("normal_matrix", np.linalg.inv(o.model[:3, :3]).T)
        out.put("albedo_id", (*m.albedo, float(m.material_id)))
        out.put("params", (m.roughness, m.metallic, m.reflectivity, float(texture_flags(m.textures))))
        out.put("emissive", (*m.emissive, 0.0))
    return buf
