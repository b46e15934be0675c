"""The pass kinds: compute, fullscreen and raster, each prepared once and run every frame.

Each kind builds everything its :meth:`run` needs at setup — the program, its descriptors
(:mod:`rgraph.gl.bindings`), its render target and fixed-function state (:mod:`rgraph.gl.state`)
and, for raster passes, its scene draws — so a frame allocates nothing. A raster pass draws all its
objects with ``glMultiDrawElementsIndirect``, one call per material texture set, so the CPU cost of
a frame does not grow with the object count.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import moderngl
import numpy as np

from ..compiler.plan import PlannedPass, PlannedResource
from ..core.contract import (
    INSTANCE_ATTRIBUTE,
    MATERIAL_SAMPLER_PREFIX,
    MATERIAL_TEXTURE_UNIT,
    OBJECTS_BLOCK,
    OBJECTS_SSBO_BINDING,
    POSITION_LAYOUT,
    TEXTURE_FLAGS_UNIFORM,
    TEXTURE_SLOTS,
    VERTEX_ATTRIBUTES,
    VERTEX_LAYOUT,
)
from ..core.errors import ExecutionError
from ..core.gpu_scene import drawn_by
from .bindings import Descriptors
from .programs import INT_TYPES
from .resources import SceneGeometry
from .scene_blocks import scene_block_buffers
from .shaped import view_framebuffer
from .state import RenderTarget

__all__ = ["PassKind", "ComputeKind", "FullscreenKind", "RasterKind", "GPUResources", "KINDS"]


class GPUResources:
    """What pass kinds bind: the context, the object tracker, textures, buffers, the scene geometry."""

    def __init__(self, ctx: moderngl.Context, own: Callable[[Any], Any], gl: Any, textures: dict[str, Any],
                 buffers: dict[str, Any], resources: dict[str, PlannedResource], geometry: SceneGeometry) -> None:
        self.ctx, self.own, self.gl = ctx, own, gl
        self.textures, self.buffers, self.resources, self.geometry = textures, buffers, resources, geometry
        self._scene_blocks: dict[str, Any] | None = None

    def scene_blocks(self) -> dict[str, Any]:
        """The system's storage blocks for compute and fullscreen passes (built on first use)."""
        if self._scene_blocks is None:
            self._scene_blocks = {OBJECTS_BLOCK: self.geometry.objects,
                                  **scene_block_buffers(self.ctx, self.own, self.geometry)}
        return self._scene_blocks


class PassKind:
    """One prepared pass: :meth:`run` issues it (descriptors bound, state set, work submitted)."""

    kind = ""  # the registered pass kind it executes (rgraph/core/pass_kinds.py)
    draw_calls = 1  # GL draw/dispatch calls per frame
    counts_samples = False  # whether its timer query also counts samples (fragments)

    def __init__(self, p: PlannedPass, prog: Any, gpu: GPUResources) -> None:
        self.name, self.prog = p.name, prog
        frame = gpu.geometry.frame
        if p.camera is not None and p.camera.light >= 0:  # a light's camera: its own view of the Frame block
            frame = gpu.geometry.camera_frame(p.camera, _viewport_size(p, gpu))
        blocks = None if p.spec.draws_scene else gpu.scene_blocks  # scene draws bind Objects per draw
        self.descriptors = Descriptors(gpu.ctx, gpu.own, prog, p, gpu.textures, gpu.buffers, gpu.resources, frame, blocks)
        # textures whose mip chain this pass builds after it runs: (texture, levels), and whether an image store
        # wrote the level it starts from (which glGenerateMipmap then needs a barrier to see)
        self.ctx = gpu.ctx
        self.mip_chains = [(gpu.textures[a.resource], gpu.resources[a.resource].mips) for a in p.color if a.generate_mips]
        stored = [b for b in p.images if b.generate_mips and b.access == "image_write"]
        self.mip_chains += [(gpu.textures[b.resource], gpu.resources[b.resource].mips) for b in stored]
        self.chain_barrier = GL_CHAIN_BARRIER if stored else 0

    def run(self) -> None:
        raise NotImplementedError

    def build_chains(self) -> None:
        """The mip chains this pass's outputs ask for, each built from its level 0."""
        if self.chain_barrier:
            self.ctx.memory_barrier(self.chain_barrier)
        for tex, mips in self.mip_chains:
            tex.build_mipmaps(0, mips - 1)


# image stores seen by glGenerateMipmap (a texture update) and by the fetches of later passes
GL_CHAIN_BARRIER = 0x100 | 0x8


class ComputeKind(PassKind):
    kind = "compute"

    def __init__(self, p: PlannedPass, prog: Any, gpu: GPUResources) -> None:
        super().__init__(p, prog, gpu)
        assert p.groups is not None
        self.groups = p.groups

    def run(self) -> None:
        self.descriptors.bind()
        self.prog.run(*self.groups)


def _viewport_size(p: PlannedPass, gpu: GPUResources) -> tuple[int, int]:
    if p.viewport is not None:
        return p.viewport[2], p.viewport[3]
    first = p.attachments[0]
    return gpu.resources[first.resource].level_size(first.mip)


def _render_target(p: PlannedPass, gpu: GPUResources) -> RenderTarget:
    if any(a.mip or a.layer is not None or not gpu.resources[a.resource].plain for a in p.attachments):
        views = [(a, gpu.textures[a.resource], gpu.resources[a.resource]) for a in p.attachments]
        return RenderTarget(gpu.ctx, gpu.gl, view_framebuffer(gpu.gl, gpu.own, views, p.loc), p, gpu.resources)
    color = [gpu.textures[a.resource] for a in p.color]
    depth = gpu.textures[p.depth.resource] if p.depth else None
    try:
        fbo = gpu.own(gpu.ctx.framebuffer(color, depth))
    except moderngl.Error as exc:
        raise ExecutionError.at(p.loc, f"the framebuffer of pass {p.name!r} cannot be made: {exc}", "gl-error") from None
    return RenderTarget(gpu.ctx, gpu.gl, fbo, p, gpu.resources)


class FullscreenKind(PassKind):
    """One triangle over the target (``lib/fullscreen.vert`` makes it from ``gl_VertexID``)."""

    kind = "fullscreen"

    def __init__(self, p: PlannedPass, prog: Any, gpu: GPUResources) -> None:
        super().__init__(p, prog, gpu)
        self.target = _render_target(p, gpu)
        self.vao = gpu.own(gpu.ctx.vertex_array(prog, []))

    def run(self) -> None:
        self.target.begin()
        self.descriptors.bind()
        self.vao.render(moderngl.TRIANGLES, vertices=3)


class _Draw:
    """One indirect multi-draw: the objects of one material texture set (or, with per-draw uniforms,
    one object and the uniform bytes written before it)."""

    def __init__(self, count: int, first: int, textures: list[tuple[Any, int]], flags: int,
                 uniforms: list[tuple[Any, bytes]] | None = None) -> None:
        self.count, self.first, self.textures, self.flags = count, first, textures, flags
        self.uniforms = uniforms or []


class RasterKind(PassKind):
    """Scene geometry into the pass's attachments; a depth-only pass has no fragment shader."""

    kind = "raster"
    counts_samples = True

    def __init__(self, p: PlannedPass, prog: Any, gpu: GPUResources) -> None:
        super().__init__(p, prog, gpu)
        self.target = _render_target(p, gpu)
        self.geometry = gpu.geometry
        self.draws, self.vao, self.commands = self._scene_draws(p, prog, gpu)
        self.draw_calls = len(self.draws)
        # Which textures the draw's material set has, as a uniform: the shader's texture branches are then
        # uniform across a draw (llvmpipe would otherwise run every texture sample under a lane mask).
        self.flags_uniform = prog[TEXTURE_FLAGS_UNIFORM] if TEXTURE_FLAGS_UNIFORM in set(prog) else None
        if self.flags_uniform is not None and len(self.draws) == 1:
            self.flags_uniform.value = self.draws[0].flags
            self.flags_uniform = None  # set once: nothing to do per frame

    @staticmethod
    def _scene_draws(p: PlannedPass, prog: Any, gpu: GPUResources) -> tuple[list[_Draw], Any, Any]:
        geo, sc = gpu.geometry, gpu.geometry.scene
        if geo.vbo is None:
            return [], None, None
        groups: dict[Any, list[int]] = {}
        for oi in drawn_by(sc, p.draw_materials, p.draw_tags):
            # per-draw uniforms: one draw per object (its uniforms set before it), else one per texture set
            groups.setdefault(oi if p.draw_uniforms else sc.materials[sc.objects[oi].material].texture_key(), []).append(oi)
        if not groups:
            return [], None, None
        members = set(prog)
        content = [(geo.vbo, VERTEX_LAYOUT, *VERTEX_ATTRIBUTES), (geo.instance, "1u/i", INSTANCE_ATTRIBUTE)]
        if members.isdisjoint(VERTEX_ATTRIBUTES[1:]):  # positions only (a depth pass): 12 bytes a vertex, not 32
            content[0] = (geo.position_vbo(), POSITION_LAYOUT, VERTEX_ATTRIBUTES[0])
        # skip_errors: a shader may leave in_position or in_object unused
        indices, element_size = geo.draw_indices()
        vao = gpu.own(gpu.ctx.vertex_array(prog, content, index_buffer=indices, index_element_size=element_size,
                                           skip_errors=True))
        commands: list[list[int]] = []
        draws: list[_Draw] = []
        for objs in groups.values():
            first = len(commands)
            for oi in objs:
                m = sc.objects[oi].mesh
                commands.append([geo.mesh_count[m], 1, geo.mesh_first[m], geo.mesh_base[m], oi])
            mat_index = sc.objects[objs[0]].material
            textures = []
            for k, slot in enumerate(TEXTURE_SLOTS):
                uname = f"{MATERIAL_SAMPLER_PREFIX}{slot}"
                if uname in members:
                    prog[uname].value = MATERIAL_TEXTURE_UNIT + k
                    textures.append((geo.material_texture(mat_index, slot), MATERIAL_TEXTURE_UNIT + k))
            draws.append(_Draw(len(objs), first, textures, sc.texture_flags(mat_index),
                               _draw_uniform_bytes(prog, p, objs[0])))
        cmds = gpu.own(gpu.ctx.buffer(np.asarray(commands, dtype=np.uint32).tobytes()))
        return draws, vao, cmds

    def run(self) -> None:
        self.target.begin()
        self.descriptors.bind()
        self.geometry.objects.bind_to_storage_buffer(OBJECTS_SSBO_BINDING)
        sampler = self.geometry.material_sampler
        for d in self.draws:
            for tex, unit in d.textures:
                sampler.use(unit)
                tex.use(unit)
            if self.flags_uniform is not None:
                self.flags_uniform.value = d.flags
            for member, data in d.uniforms:
                member.write(data)
            self.vao.render_indirect(self.commands, moderngl.TRIANGLES, count=d.count, first=d.first)


def _draw_uniform_bytes(prog: Any, p: PlannedPass, obj: int) -> list[tuple[Any, bytes]]:
    """The per-draw uniforms of object ``obj`` as the bytes ``Uniform.write`` takes (built once)."""
    out = []
    for name, values in p.draw_uniforms.items():
        if name not in prog or not values:
            continue
        member = prog[name]
        flat = np.asarray(values[obj], dtype=np.float64).reshape(-1)
        want = member.dimension * member.array_length
        if flat.size < want or (member.array_length == 1 and flat.size != want) or flat.size % member.dimension:
            raise ExecutionError.at(p.loc, f"per-draw uniform {name!r} of pass {p.name!r} takes {want} number(s), "
                                           f"object {obj} gives {flat.size}", "bad-uniform")
        dtype = np.int32 if member.gl_type in INT_TYPES else np.float32
        out.append((member, flat[:want].astype(dtype).tobytes()))
    return out


# the GL executor of each registered pass kind
KINDS: dict[str, type[PassKind]] = {k.kind: k for k in (ComputeKind, FullscreenKind, RasterKind)}
