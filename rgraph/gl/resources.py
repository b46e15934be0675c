"""GPU memory: the plan's textures (one per aliasing slot) and buffers, and the scene's geometry.

The scene is uploaded once: one interleaved vertex buffer, one index buffer, a per-instance object
index and the per-object table (an SSBO); material images become shared mipmapped textures. A
positions-only copy of the vertices is made (once) only for a plan with a depth-only raster pass: its
vertex fetch is then 12 bytes a vertex instead of the interleaved 32. Draws read 16-bit indices where
every mesh has fewer than 65,535 vertices (indices are mesh-local; each draw adds its base vertex).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import moderngl
import numpy as np

from ..compiler.plan import CameraRef, Plan
from ..core.contract import MATERIAL_ANISOTROPY, OBJECT_BYTES, TEXTURE_SLOTS
from ..core.errors import ExecutionError, Loc
from ..core.formats import FORMATS
from ..core.gpu_scene import GPUScene
from .shaped import clear_texture, make_shaped_texture

__all__ = ["make_texture", "allocate_resources", "SceneGeometry"]

GL_TEXTURE_2D = 0x0DE1
GL_DEPTH_COMPONENT = 0x1902
GL_FLOAT = 0x1406
GL_SRGB8_ALPHA8 = 0x8C43
GL_RGBA8 = 0x8058
GL_TEXTURE_CUBE_MAP_SEAMLESS = 0x884F

Own = Callable[[Any], Any]


def make_texture(ctx: moderngl.Context, own: Own, gl: Any, fmt: str, size: tuple[int, int], data: bytes | None = None,
                 what: str = "a texture", loc: Loc | None = None) -> Any:
    """A texture of ``fmt`` and ``size``; an allocation the driver refuses is a located one-line error."""
    info = FORMATS[fmt]
    if info.is_depth:
        tex = own(ctx.depth_texture(size))
        if fmt == "depth32f":  # moderngl allocates depth24; give it 32-bit float storage
            gl.glBindTexture(GL_TEXTURE_2D, tex.glo)
            gl.glTexImage2D(GL_TEXTURE_2D, 0, info.gl_internal, size[0], size[1], 0, GL_DEPTH_COMPONENT, GL_FLOAT, None)
            gl.glBindTexture(GL_TEXTURE_2D, 0)
    else:
        tex = own(ctx.texture(size, info.components, data=data, dtype=info.dtype))
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
    err = ctx.error
    if err != "GL_NO_ERROR":
        mib = info.bytes_per_texel * size[0] * size[1] / 2**20
        raise ExecutionError.at(loc or Loc("gl"), f"cannot allocate {what} ({fmt} {size[0]}x{size[1]}, {mib:.0f} MiB): "
                                f"the driver reports {err}", "device-memory")
    return tex


def allocate_resources(ctx: moderngl.Context, own: Own, gl: Any, plan: Plan,
                       scene: GPUScene) -> tuple[dict[str, Any], dict[str, Any]]:
    """(textures, buffers) by resource name; aliased resources share their slot's texture."""
    slot_tex = {s.index: make_texture(ctx, own, gl, s.format, s.size, what=" and ".join(s.resources),
                                      loc=plan.resources[s.resources[0]].loc) for s in plan.slots}
    textures: dict[str, Any] = {}
    buffers: dict[str, Any] = {}
    if any(r.dimension == "cube" for r in plan.resources.values()):
        gl.glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS)  # filtering across a face's edge reads the next face (not its own edge)
    for name, r in plan.resources.items():
        if r.kind == "texture" and r.slot is not None:
            textures[name] = slot_tex[r.slot]
        elif r.kind == "texture" and r.data is not None:  # the compiler's contents (noise, an image file)
            data = np.ascontiguousarray(r.data.astype(np.float16) if r.format == "rgba16f" else r.data).tobytes()
            if r.mips > 1:  # the file's level 0, the chain built from it
                textures[name] = make_shaped_texture(ctx, own, r)
                textures[name].write(data, level=0)
                textures[name].build_mipmaps(0, r.mips - 1)
            else:
                textures[name] = make_texture(ctx, own, gl, r.texture_format, r.texture_size, data, what=name, loc=r.loc)
        elif r.kind == "texture" and r.generator == "environment":
            textures[name] = _environment_texture(ctx, own, gl, r, scene)
        elif r.kind == "texture" and r.generator == "material_textures":
            textures[name] = _material_textures(ctx, own, r, scene)
        elif r.kind == "texture" and not r.plain:
            textures[name] = make_shaped_texture(ctx, own, r)
        elif r.kind == "texture":
            textures[name] = make_texture(ctx, own, gl, r.texture_format, r.texture_size, what=name, loc=r.loc)
        if r.kind == "buffer":
            buffers[name] = _buffer(ctx, own, r, plan, scene)
        elif r.history_of is not None:  # last frame's contents: the declared clear until a frame has run
            clear_texture(gl, textures[name], r)
    return textures, buffers


def _buffer(ctx: moderngl.Context, own: Own, r: Any, plan: Plan, scene: GPUScene) -> Any:
    if r.generator == "frame":
        return own(ctx.buffer(scene.frame_block(plan.size, plan.light_views)))
    if r.generator == "material_layers":
        table = scene.material_layer_table()
        return own(ctx.buffer(table + bytes(max(0, r.nbytes - len(table)))))
    if r.data is not None:  # the compiler's contents (the SSAO kernel, a pipeline's constants): uploaded once
        return own(ctx.buffer(np.ascontiguousarray(r.data).tobytes()))
    buf = own(ctx.buffer(reserve=r.nbytes))
    buf.clear()  # zeroed: what a carried buffer holds before its first frame, and the same bytes on every driver
    return buf


def _environment_texture(ctx: moderngl.Context, own: Own, gl: Any, r: Any, scene: GPUScene) -> Any:
    """The scene's environment resampled to the resource's size (area-averaged when smaller, so it holds
    the source's light), rotation and intensity applied, with its mip chain; black without one."""
    w, h = r.texture_size
    img = np.zeros((h, w, 4), np.float32)
    img[..., 3] = 1.0
    env = scene.environment_image(w, h)
    if env is not None:
        img[..., :3] = env
    data = img[::-1]  # OpenGL's row 0 is the bottom: v = 1 (down) first
    if r.format == "rgba16f":
        data = np.minimum(data, 65000.0).astype(np.float16)
    tex = make_texture(ctx, own, gl, r.texture_format, (w, h), np.ascontiguousarray(data).tobytes(), what=r.name, loc=r.loc)
    tex.build_mipmaps()
    return tex


def _material_textures(ctx: moderngl.Context, own: Own, r: Any, scene: GPUScene) -> Any:
    """The scene's material images as the array's layers (linear), with their mip chains: uploaded once per
    executor, as the raster path's material textures are, and like them with the image's row 0 first (glTF's
    uv: v = 0 is the image's top row)."""
    w, h = r.texture_size
    tex = make_shaped_texture(ctx, own, r)
    for layer in range(r.layers):  # one layer in memory at a time (a 2048^2 float layer is 64 MiB)
        img = scene.material_layer(layer, w)
        if img is None:
            break
        data = np.asarray(img, np.float16 if r.format == "rgba16f" else np.float32)
        tex.write(np.ascontiguousarray(data).tobytes(), viewport=(0, 0, layer, w, h, 1))  # level 0
    tex.build_mipmaps(0, r.mips - 1)
    return tex


class SceneGeometry:
    """The scene's buffers and material textures, uploaded once and shared by every raster pass."""

    def __init__(self, ctx: moderngl.Context, own: Own, scene: GPUScene, size: tuple[int, int],
                 views: Sequence[tuple[int, int]] = ()) -> None:
        self.ctx, self.own, self.scene, self.views, self.size = ctx, own, scene, list(views), size
        self.frame = own(ctx.buffer(scene.frame_block(size, self.views)))  # the system's Frame block
        self._camera_frames: dict[tuple[int, int, tuple[int, int]], Any] = {}
        first, base, verts, idx = [], [], [], []
        nv = ni = 0
        for m in scene.meshes:
            verts.append(np.hstack([m.positions, m.normals, m.uvs]).astype(np.float32))
            idx.append(m.indices.reshape(-1).astype(np.uint32))
            first.append(ni)
            base.append(nv)
            nv += len(m.positions)
            ni += m.indices.size
        self.mesh_first, self.mesh_base = first, base
        self.mesh_count = [m.indices.size for m in scene.meshes]
        self.vbo = self.ibo = self.instance = self._positions = None
        self._draw_indices: tuple[Any, int] | None = None
        if scene.objects:
            self.vbo = own(ctx.buffer(np.concatenate(verts).tobytes()))
            self.ibo = own(ctx.buffer(np.concatenate(idx).tobytes()))  # 32-bit: the SceneIndices block reads it too
            self.instance = own(ctx.buffer(np.arange(len(scene.objects), dtype=np.uint32).tobytes()))
            self.objects = own(ctx.buffer(scene.objects_block()))
        else:
            self.objects = own(ctx.buffer(reserve=OBJECT_BYTES))
        self._uploaded: dict[int, Any] = {}  # one GL texture per material image, shared
        white = np.full((1, 1, 4), 255, np.uint8)
        flat_normal = np.array([[[128, 128, 255, 255]]], np.uint8)
        self.default_textures = {slot: self._upload(flat_normal if slot == "normal" else white, slot in ("base_color", "emissive"))
                                 for slot in TEXTURE_SLOTS}
        self.material_sampler = own(ctx.sampler(filter=(moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR),
                                                anisotropy=min(MATERIAL_ANISOTROPY, ctx.max_anisotropy or 1.0)))

    def position_vbo(self) -> Any:
        """The vertices' positions alone (``3f``, same order as :attr:`vbo`), uploaded on first use."""
        if self._positions is None:
            data = np.concatenate([m.positions for m in self.scene.meshes]).astype(np.float32)
            self._positions = self.own(self.ctx.buffer(data.tobytes()))
        return self._positions

    def draw_indices(self) -> tuple[Any, int]:
        """The index buffer draws read and its element size: 16-bit where every mesh's vertices allow it (below
        0xFFFF, moderngl's fixed primitive-restart index), else the 32-bit :attr:`ibo`; made once."""
        if self._draw_indices is None:
            if max((len(m.positions) for m in self.scene.meshes), default=0) < 0xFFFF:
                data = np.concatenate([m.indices.reshape(-1) for m in self.scene.meshes]).astype(np.uint16)
                self._draw_indices = (self.own(self.ctx.buffer(data.tobytes())), 2)
            else:
                self._draw_indices = (self.ibo, 4)
        return self._draw_indices

    def camera_frame(self, camera: CameraRef, size: tuple[int, int]) -> Any:
        """The ``Frame`` block as seen from a light's camera (one buffer per light view and size, made once)."""
        key = (camera.light, camera.face, size)
        if key not in self._camera_frames:
            block = self.scene.light_frame_block(camera.light, camera.face, size, self.size, self.views)
            self._camera_frames[key] = self.own(self.ctx.buffer(block))
        return self._camera_frames[key]

    def rewrite_camera_frames(self, scene: GPUScene) -> None:
        """The light cameras' Frame blocks for ``scene`` (moved camera or edited lights), in place."""
        for (light, face, size), buf in self._camera_frames.items():
            buf.write(scene.light_frame_block(light, face, size, self.size, self.views))

    def _upload(self, img: np.ndarray, srgb: bool) -> Any:
        h, w = img.shape[:2]
        tex = self.own(self.ctx.texture((w, h), 4, data=np.ascontiguousarray(img).tobytes(),
                                        internal_format=GL_SRGB8_ALPHA8 if srgb else GL_RGBA8))
        tex.build_mipmaps()
        return tex

    def material_texture(self, mat_index: int, slot: str) -> Any:
        img = self.scene.materials[mat_index].textures.get(slot)
        if img is None:
            return self.default_textures[slot]
        if id(img) not in self._uploaded:
            self._uploaded[id(img)] = self._upload(img, slot in ("base_color", "emissive"))
        return self._uploaded[id(img)]
