"""The GL executor: the only module that imports moderngl.

Everything is allocated when an :class:`Executor` is built — textures (one
per aliasing slot), buffers, programs, framebuffers, samplers, vertex arrays,
indirect draw commands and timer queries — so :meth:`Executor.run_frame`
allocates nothing: it walks a list of prepared steps, issues the plan's
barriers, and wraps each pass in a GL timer query. :meth:`Executor.close`
releases every object it created.

Scene geometry is uploaded once as one vertex buffer, one index buffer and a
per-object table (an SSBO); each raster pass draws all its objects with
``glMultiDrawElementsIndirect``, one call per material texture set, so the
CPU cost of a frame does not grow with the object count.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable

import moderngl
import numpy as np

from ..compiler.compile import Attachment, Plan, PlannedPass, PlannedResource
from ..core.errors import Diagnostic, ExecutionError, Loc, ShaderError
from ..core.formats import FORMATS
from ..scene.gpu_blocks import OBJECT_BYTES, frame_block, generate, objects_block, texture_flags
from ..lang.loader import LoadedPipeline
from ..lang.model import BARRIER_BITS
from ..scene.load import TEXTURE_SLOTS, SceneData
from ..lang.shaders import ShaderSource, map_compile_log, preprocess

__all__ = ["Executor", "gl_context", "release_context", "PassTiming", "FrameOutputs", "live_object_count"]

GL_TEXTURE_2D = 0x0DE1
GL_COLOR = 0x1800
GL_DEPTH = 0x1801
GL_NONE = 0
GL_COLOR_ATTACHMENT0 = 0x8CE0
GL_DEPTH_COMPONENT = 0x1902
GL_FLOAT = 0x1406
GL_SRGB8_ALPHA8 = 0x8C43
GL_RGBA8 = 0x8058
MATERIAL_TEXTURE_UNIT = 16  # material textures use units 16..20; pass samplers start at 0
COMPARE = {"never": "0", "less": "<", "equal": "=", "less_equal": "<=", "greater": ">", "not_equal": "!=",
           "greater_equal": ">=", "always": "1"}

_context: moderngl.Context | None = None
_idle_fbo: Any = None  # bound when an executor closes, so moderngl never restores a deleted framebuffer
_gl: Any = None
_live: set[int] = set()  # ids of GL wrappers created and not yet released (leak accounting)


def gl_context() -> moderngl.Context:
    """The process-wide headless OpenGL 4.3+ context (EGL; llvmpipe on CPU machines)."""
    global _context, _gl, _idle_fbo
    if _context is None:
        try:
            _context = moderngl.create_standalone_context(backend="egl", require=430)
        except Exception as exc:
            raise ExecutionError.at(Loc("gl"), f"cannot create an OpenGL 4.3 context through EGL: {exc}", "gl-context") from None
        _context.gc_mode = None
        _gl = _load_gl()
        _idle_fbo = _context.simple_framebuffer((1, 1))
    return _context


def release_context() -> None:
    global _context, _idle_fbo
    if _context is not None:
        _idle_fbo.release()
        _idle_fbo = None
        _context.release()
        _context = None


def live_object_count() -> int:
    """GL objects created by executors and not yet released (0 after every close)."""
    return len(_live)


_NO_TIME = 0xFFFFFFFF  # what llvmpipe's first time-elapsed query of a context reads


def _elapsed_ms(query: Any) -> float:
    """A timer query's result in ms, NaN for the all-ones value a context's first query can return."""
    ns = query.elapsed
    return float("nan") if ns == _NO_TIME else ns * 1e-6


def _load_gl() -> Any:
    """Raw entry points moderngl lacks: per-attachment clears and depth32f storage."""
    for name in ("libOpenGL.so.0", "libGL.so.1", ctypes.util.find_library("GL") or ""):
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            lib.glClearBufferfv.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_float)]
            lib.glClearBufferuiv.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_uint)]
            lib.glClearBufferiv.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_int)]
            lib.glBindTexture.argtypes = [ctypes.c_uint, ctypes.c_uint]
            lib.glTexImage2D.argtypes = [ctypes.c_uint, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                                         ctypes.c_int, ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p]
            lib.glDrawBuffers.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_uint)]
            lib.glIsTexture.argtypes = [ctypes.c_uint]
            lib.glIsTexture.restype = ctypes.c_ubyte
            return lib
        except (OSError, AttributeError):
            continue
    raise ExecutionError.at(Loc("gl"), "cannot load libOpenGL/libGL for glClearBuffer", "gl-context")


@dataclass
class PassTiming:
    name: str
    kind: str
    gpu_ms: float
    samples: int = 0


@dataclass
class FrameOutputs:
    """Read-back images, row 0 at the top, float32."""

    color: np.ndarray  # (h, w, 4)
    aovs: dict[str, tuple[list[str], np.ndarray]] = field(default_factory=dict)  # name -> (channels, (h, w, c))


class _Tracker:
    """Owns every GL object an executor creates, so close() can release them all."""

    def __init__(self) -> None:
        self.objects: list[Any] = []

    def __call__(self, obj: Any) -> Any:
        self.objects.append(obj)
        _live.add(id(obj))
        return obj

    def release(self) -> None:
        for obj in reversed(self.objects):
            try:
                obj.release()
            except Exception:
                pass
            _live.discard(id(obj))
        self.objects.clear()


@dataclass
class _Clear:
    kind: str  # "f", "u", "i", "depth"
    index: int
    values: Any


@dataclass
class _Step:
    name: str
    kind: str
    run: Callable[[], None]
    barrier_bits: int
    query: Any
    samples: bool


def _shader_error(exc: Exception, sources: dict[str, ShaderSource], locs: dict[str, Loc]) -> ShaderError:
    text = str(exc)
    diags: list[Diagnostic] = []
    sections = re.split(r"\n?(vertex_shader|fragment_shader|geometry_shader|compute_shader)\n=+\n", text)
    if len(sections) > 1:
        for stage_key, log in zip(sections[1::2], sections[2::2]):
            stage = stage_key.split("_")[0]
            if stage in sources:
                diags.extend(map_compile_log(log, sources[stage], locs[stage]))
    if not diags:
        stage = next(iter(sources))
        diags = map_compile_log(text, sources[stage], locs[stage])
    return ShaderError(diags)


class Executor:
    """Runs one plan for one scene; build once, run many frames, then :meth:`close`."""

    def __init__(self, plan: Plan, scene: SceneData, pipeline: LoadedPipeline, ctx: moderngl.Context | None = None) -> None:
        self.plan = plan
        self.scene = scene
        self.lp = pipeline
        self.ctx = ctx or gl_context()
        self._gl = _gl
        self._own = _Tracker()
        self.textures: dict[str, Any] = {}
        self.buffers: dict[str, Any] = {}
        self._steps: list[_Step] = []
        self.draw_calls: dict[str, int] = {}  # GL draw/dispatch calls each pass makes per frame
        self._closed = False
        try:
            self.ctx.clear_errors()  # a stale error from earlier GL use must not fail this setup
            self._allocate()
            self._upload_scene()
            for p in plan.passes:
                self._steps.append(self._prepare(p))
            self._final_bits = sum(BARRIER_BITS[b] for b in plan.final_barriers)
            self._check_gl("setup")
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------ lifetime

    def __enter__(self) -> "Executor":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        if not self._closed:
            if _idle_fbo is not None:
                _idle_fbo.use()
            self._own.release()
            self._closed = True

    def _check_gl(self, where: str) -> None:
        err = self.ctx.error
        if err != "GL_NO_ERROR":
            raise ExecutionError.at(Loc(self.plan.path), f"OpenGL error {err} during {where}", "gl-error")

    # ------------------------------------------------------------ allocation

    def _texture(self, fmt: str, size: tuple[int, int], data: bytes | None = None) -> Any:
        info = FORMATS[fmt]
        if info.is_depth:
            tex = self._own(self.ctx.depth_texture(size))
            if fmt == "depth32f":
                gl = self._gl
                gl.glBindTexture(GL_TEXTURE_2D, tex.glo)
                gl.glTexImage2D(GL_TEXTURE_2D, 0, info.gl_internal, size[0], size[1], 0, GL_DEPTH_COMPONENT, GL_FLOAT, None)
                gl.glBindTexture(GL_TEXTURE_2D, 0)
            return tex
        tex = self._own(self.ctx.texture(size, info.components, data=data, dtype=info.dtype))
        tex.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return tex

    def _allocate(self) -> None:
        plan = self.plan
        slot_tex: dict[int, Any] = {}
        for s in plan.slots:
            slot_tex[s.index] = self._texture(s.format, s.size)
        for name, r in plan.resources.items():
            if r.kind == "texture":
                if r.slot is not None:
                    self.textures[name] = slot_tex[r.slot]
                elif r.generator == "noise":
                    data = generate("noise", r.generator_args)
                    if r.format == "rgba16f":
                        data = data.astype(np.float16)
                    self.textures[name] = self._texture(r.format, r.size, np.ascontiguousarray(data).tobytes())  # type: ignore[arg-type]
                else:
                    self.textures[name] = self._texture(r.format, r.size)  # type: ignore[arg-type]
            else:
                if r.generator == "frame":
                    data = frame_block(self.scene, plan.size).tobytes()
                    self.buffers[name] = self._own(self.ctx.buffer(data))
                elif r.generator == "ssao_kernel":
                    self.buffers[name] = self._own(self.ctx.buffer(generate("ssao_kernel", r.generator_args).tobytes()))
                else:
                    self.buffers[name] = self._own(self.ctx.buffer(reserve=r.nbytes))

    def _upload_scene(self) -> None:
        sc = self.scene
        verts, idx, first, base = [], [], [], []
        nv = ni = 0
        for m in sc.meshes:
            verts.append(np.hstack([m.positions, m.normals, m.uvs]).astype(np.float32))
            idx.append(m.indices.reshape(-1).astype(np.uint32))
            first.append(ni)
            base.append(nv)
            nv += len(m.positions)
            ni += m.indices.size
        self._mesh_first = first
        self._mesh_base = base
        self._mesh_count = [m.indices.size for m in sc.meshes]
        if sc.objects:
            self.vbo = self._own(self.ctx.buffer(np.concatenate(verts).tobytes()))
            self.ibo = self._own(self.ctx.buffer(np.concatenate(idx).tobytes()))
            self.instance = self._own(self.ctx.buffer(np.arange(len(sc.objects), dtype=np.uint32).tobytes()))
            self.objects = self._own(self.ctx.buffer(objects_block(sc).tobytes()))
        else:
            self.vbo = self.ibo = self.instance = None
            self.objects = self._own(self.ctx.buffer(reserve=OBJECT_BYTES))
        # material texture sets: one GL texture per image, shared
        self._material_textures: dict[int, Any] = {}
        white = np.full((1, 1, 4), 255, np.uint8)
        flat_normal = np.array([[[128, 128, 255, 255]]], np.uint8)
        self._default_tex = {
            slot: self._upload_image(flat_normal if slot == "normal" else white, slot == "base_color" or slot == "emissive")
            for slot in TEXTURE_SLOTS
        }
        self._tex_sampler = self._own(self.ctx.sampler(filter=(moderngl.LINEAR_MIPMAP_LINEAR, moderngl.LINEAR),
                                                       anisotropy=min(8.0, self.ctx.max_anisotropy or 1.0)))
        self._fullscreen_vaos: list[Any] = []

    def _upload_image(self, img: np.ndarray, srgb: bool) -> Any:
        h, w = img.shape[:2]
        tex = self._own(self.ctx.texture((w, h), 4, data=np.ascontiguousarray(img).tobytes(),
                                         internal_format=GL_SRGB8_ALPHA8 if srgb else GL_RGBA8))
        tex.build_mipmaps()
        return tex

    def _material_texture(self, mat_index: int, slot: str) -> Any:
        m = self.scene.materials[mat_index]
        img = m.textures.get(slot)
        if img is None:
            return self._default_tex[slot]
        key = id(img)
        if key not in self._material_textures:
            self._material_textures[key] = self._upload_image(img, slot in ("base_color", "emissive"))
        return self._material_textures[key]

    # -------------------------------------------------------------- passes

    def _program(self, p: PlannedPass) -> tuple[Any, bool]:
        sources: dict[str, ShaderSource] = dict(p.sources)  # preprocessed by the compiler
        for stage, path in p.shaders.items():
            if stage not in sources:
                loc = p.shader_locs[stage]
                sources[stage] = preprocess(path, self.lp.shader_roots(loc.file), p.defines, loc)
        try:
            if p.kind == "compute":
                return self._own(self.ctx.compute_shader(sources["compute"].text)), True
            return self._own(self.ctx.program(
                vertex_shader=sources["vertex"].text,
                fragment_shader=sources["fragment"].text if "fragment" in sources else None,
            )), False
        except moderngl.Error as exc:
            raise _shader_error(exc, sources, p.shader_locs) from None

    def _set_uniform(self, prog: Any, name: str, value: Any, p: PlannedPass) -> None:
        try:
            member = prog[name]
        except KeyError:
            return  # optimised away by the driver: nothing to set
        try:
            if isinstance(value, bool):
                value = int(value)
            member.value = tuple(value) if isinstance(value, list) else value
        except Exception as exc:
            raise ExecutionError.at(self.lp.loc("passes", p.name, "uniforms", name),
                                    f"cannot set uniform {name!r} to {value!r}: {exc}", "bad-uniform") from None

    def _prepare(self, p: PlannedPass) -> _Step:
        ctx = self.ctx
        prog, is_compute = self._program(p)
        members = set(prog)
        # descriptors
        sampler_binds: list[tuple[Any, int]] = []
        for unit, b in enumerate(p.samplers):
            tex = self.textures[b.resource]
            info = FORMATS[self.plan.resources[b.resource].format]  # type: ignore[index]
            filt = moderngl.LINEAR if (b.filter == "linear" and not info.is_integer) else moderngl.NEAREST
            rep = b.wrap == "repeat"
            smp = self._own(ctx.sampler(filter=(filt, filt), repeat_x=rep, repeat_y=rep, texture=tex))
            if info.is_depth:
                smp.compare_func = ""  # the depth values themselves (a sampler2D), not a shadow comparison
            if b.wrap == "mirror":
                smp.repeat_x = smp.repeat_y = True  # moderngl exposes no mirrored repeat; repeat is the closest
            if b.name in members:
                prog[b.name].value = unit
            sampler_binds.append((smp, unit))
        image_binds: list[tuple[Any, int, bool, bool, int]] = []
        seen_images: dict[str, tuple[bool, bool]] = {}
        for b in p.images:
            r, w = seen_images.get(b.name, (False, False))
            seen_images[b.name] = (r or b.access == "image_read", w or b.access == "image_write")
        for unit, (name, (rd, wr)) in enumerate(seen_images.items()):
            res = next(b.resource for b in p.images if b.name == name)
            fmt = FORMATS[self.plan.resources[res].format]  # type: ignore[index]
            if name in members:
                prog[name].value = unit
            image_binds.append((self.textures[res], unit, rd, wr, fmt.gl_internal))
        ubo_binds: list[tuple[Any, int]] = []
        ssbo_binds: list[tuple[Any, int]] = []
        ubo_point, ssbo_point = 0, 1  # SSBO binding 0 is the per-object table of scene draws
        for b in {b.name: b for b in p.buffers}.values():
            buf = self.buffers[b.resource]
            if b.name not in members:
                continue
            if self.plan.resources[b.resource].usage == "uniform":
                prog[b.name].binding = ubo_point
                ubo_binds.append((buf, ubo_point))
                ubo_point += 1
            else:
                prog[b.name].binding = ssbo_point
                ssbo_binds.append((buf, ssbo_point))
                ssbo_point += 1
        for name, value in p.uniforms.items():
            self._set_uniform(prog, name, value, p)
        barrier_bits = sum(BARRIER_BITS[b] for b in p.barriers)
        if p.declared_barriers:
            barrier_bits |= sum(BARRIER_BITS[b] for b in p.declared_barriers)
        query = self._own(ctx.query(time=True, samples=(p.kind == "raster")))

        def bind_descriptors() -> None:
            for smp, unit in sampler_binds:
                smp.use(unit)
            for tex, unit, rd, wr, fmt in image_binds:
                tex.bind_to_image(unit, read=rd, write=wr, format=fmt)
            for buf, point in ubo_binds:
                buf.bind_to_uniform_block(point)
            for buf, point in ssbo_binds:
                buf.bind_to_storage_buffer(point)

        if is_compute:
            gx, gy, gz = p.groups  # type: ignore[misc]

            def run() -> None:
                bind_descriptors()
                prog.run(gx, gy, gz)

            self.draw_calls[p.name] = 1
            return _Step(p.name, p.kind, run, barrier_bits, query, False)

        color_tex = [self.textures[a.resource] for a in p.color]
        depth_tex = self.textures[p.depth.resource] if p.depth else None
        fbo = self._own(ctx.framebuffer(color_tex, depth_tex))
        # dropped attachments leave holes: output location -> attachment point, GL_NONE where dropped
        locations = [a.location for a in p.color]
        draw_buffers = None
        if locations != list(range(len(locations))):
            bufs = [GL_NONE] * (max(locations) + 1)
            for k, loc in enumerate(locations):
                bufs[loc] = GL_COLOR_ATTACHMENT0 + k
            draw_buffers = (len(bufs), (ctypes.c_uint * len(bufs))(*bufs))
        clears = self._clears(p)
        flags = 0
        depth = p.depth
        depth_func = "<"
        if depth is not None and (depth.test or depth.write):
            flags |= moderngl.DEPTH_TEST
            depth_func = COMPARE[depth.compare] if depth.test else "1"
        depth_mask = bool(depth is not None and depth.write)
        if p.cull != "none":
            flags |= moderngl.CULL_FACE
        blend = None
        if p.blend != "none":
            flags |= moderngl.BLEND
            blend = (moderngl.ONE, moderngl.ONE) if p.blend == "additive" else moderngl.DEFAULT_BLENDING
        cull = p.cull
        gl = self._gl
        clear_fns = {"f": gl.glClearBufferfv, "u": gl.glClearBufferuiv, "i": gl.glClearBufferiv}

        def begin() -> None:
            fbo.use()
            if draw_buffers is not None:
                gl.glDrawBuffers(*draw_buffers)
            fbo.depth_mask = True
            for c in clears:
                if c.kind == "depth":
                    gl.glClearBufferfv(GL_DEPTH, 0, c.values)
                else:
                    clear_fns[c.kind](GL_COLOR, c.index, c.values)
            fbo.depth_mask = depth_mask
            ctx.enable_only(flags)
            ctx.depth_func = depth_func
            if cull != "none":
                ctx.cull_face = cull
            if blend is not None:
                ctx.blend_func = blend
            bind_descriptors()

        if p.kind == "fullscreen":
            vao = self._own(ctx.vertex_array(prog, []))

            def run() -> None:
                begin()
                vao.render(moderngl.TRIANGLES, vertices=3)

            self.draw_calls[p.name] = 1
            return _Step(p.name, p.kind, run, barrier_bits, query, False)

        draws = self._scene_draws(p, prog, members)
        self.draw_calls[p.name] = len(draws)

        # Which textures the draw's material set has, as a uniform: the shader's texture branches are then
        # uniform across a draw (llvmpipe would otherwise run every texture sample under a lane mask).
        flags_uniform = prog["u_texture_flags"] if "u_texture_flags" in members else None
        if flags_uniform is not None and len(draws) == 1:
            flags_uniform.value = draws[0][5]
            flags_uniform = None  # set once: nothing to do per frame

        def run() -> None:
            begin()
            self.objects.bind_to_storage_buffer(0)
            for vao, cmds, count, first, tex_binds, flags in draws:
                for tex, unit in tex_binds:
                    self._tex_sampler.use(unit)
                    tex.use(unit)
                if flags_uniform is not None:
                    flags_uniform.value = flags
                vao.render_indirect(cmds, moderngl.TRIANGLES, count=count, first=first)

        return _Step(p.name, p.kind, run, barrier_bits, query, True)

    def _clears(self, p: PlannedPass) -> list[_Clear]:
        out: list[_Clear] = []
        for a in p.color:
            if a.load != "clear":
                continue
            i = a.location  # glClearBuffer's index is the draw buffer, i.e. the fragment output location
            info = FORMATS[self.plan.resources[a.resource].format]  # type: ignore[index]
            vals = list(a.clear) + [0.0] * (4 - len(a.clear))
            if info.kind == "uint":
                out.append(_Clear("u", i, (ctypes.c_uint * 4)(*[max(0, int(v)) for v in vals])))
            elif info.kind == "int":
                out.append(_Clear("i", i, (ctypes.c_int * 4)(*[int(v) for v in vals])))
            else:
                out.append(_Clear("f", i, (ctypes.c_float * 4)(*vals)))
        if p.depth is not None and p.depth.load == "clear":
            out.append(_Clear("depth", 0, (ctypes.c_float * 1)(p.depth.clear[0])))
        return out

    def _scene_draws(self, p: PlannedPass, prog: Any, members: set[str]) -> list[tuple[Any, Any, int, int, list[tuple[Any, int]], int]]:
        sc = self.scene
        if self.vbo is None:
            return []
        wanted = set(p.draw_materials) if p.draw_materials is not None else None
        groups: dict[tuple[int, ...], list[int]] = {}
        for oi, o in enumerate(sc.objects):
            mat = sc.materials[o.material]
            if wanted is not None and mat.model not in wanted:
                continue
            groups.setdefault(mat.texture_key(), []).append(oi)
        if not groups:
            return []
        content = [(self.vbo, "3f 3f 2f", "in_position", "in_normal", "in_uv"), (self.instance, "1u/i", "in_object")]
        # skip_errors: a depth-only vertex shader uses only in_position and in_object
        vao = self._own(self.ctx.vertex_array(prog, content, index_buffer=self.ibo, index_element_size=4, skip_errors=True))
        cmds_all: list[list[int]] = []
        ranges: list[tuple[int, int, list[tuple[Any, int]], int]] = []
        for objs in groups.values():
            first = len(cmds_all)
            for oi in objs:
                o = sc.objects[oi]
                cmds_all.append([self._mesh_count[o.mesh], 1, self._mesh_first[o.mesh], self._mesh_base[o.mesh], oi])
            mat_index = sc.objects[objs[0]].material
            tex_binds = []
            for k, slot in enumerate(TEXTURE_SLOTS):
                uname = f"u_tex_{slot}"
                if uname in members:
                    prog[uname].value = MATERIAL_TEXTURE_UNIT + k
                    tex_binds.append((self._material_texture(mat_index, slot), MATERIAL_TEXTURE_UNIT + k))
            ranges.append((len(objs), first, tex_binds, texture_flags(sc.materials[mat_index].textures)))
        cmds = self._own(self.ctx.buffer(np.asarray(cmds_all, dtype=np.uint32).tobytes()))
        return [(vao, cmds, n, first, tb, flags) for n, first, tb, flags in ranges]

    # -------------------------------------------------------------- frames

    def run_frame(self) -> None:
        """Execute every pass once. Allocates nothing; timings are read with :meth:`timings`."""
        ctx = self.ctx
        for step in self._steps:
            if step.barrier_bits:
                ctx.memory_barrier(step.barrier_bits)
            with step.query:
                step.run()
        if self._final_bits:
            ctx.memory_barrier(self._final_bits)

    def timings(self) -> list[PassTiming]:
        """GPU time of each pass in the last frame (waits for the GPU); NaN where the timer has none."""
        return [PassTiming(s.name, s.kind, _elapsed_ms(s.query), s.query.samples if s.samples else 0) for s in self._steps]

    def timings_into(self, row: np.ndarray, samples: np.ndarray | None = None) -> None:
        """Write the last frame's pass times (ms) into a preallocated row: no allocation per frame."""
        for i, s in enumerate(self._steps):
            row[i] = _elapsed_ms(s.query)
            if samples is not None and s.samples:
                samples[i] = s.query.samples

    @property
    def pass_names(self) -> list[str]:
        return [s.name for s in self._steps]

    def finish(self) -> None:
        self.ctx.finish()

    def check(self) -> None:
        self._check_gl("frame")

    # ------------------------------------------------------------- readback

    def read_texture(self, name: str) -> np.ndarray:
        """A resource as float32 (h, w, c), row 0 at the top."""
        r: PlannedResource = self.plan.resources[name]
        info = FORMATS[r.format]  # type: ignore[index]
        tex = self.textures[name]
        w, h = r.size  # type: ignore[misc]
        if info.is_depth:
            arr = np.frombuffer(tex.read(), dtype=np.float32).reshape(h, w, 1)
        else:
            dt = {"f1": np.uint8, "f2": np.float16, "f4": np.float32, "u1": np.uint8, "u2": np.uint16, "u4": np.uint32, "i4": np.int32}[info.dtype]
            arr = np.frombuffer(tex.read(), dtype=dt).reshape(h, w, info.components)
            arr = arr.astype(np.float32) / 255.0 if info.kind == "unorm" else arr.astype(np.float32)
        return np.ascontiguousarray(arr[::-1])

    def outputs(self) -> FrameOutputs:
        col = self.read_texture(self.plan.color_output)
        if col.shape[2] < 4:
            pad = np.zeros((*col.shape[:2], 4), np.float32)
            pad[..., : col.shape[2]] = col
            pad[..., 3] = 1.0
            col = pad
        aovs = {}
        h, w = col.shape[:2]
        for a in self.plan.aovs:
            if a.constant is not None:  # the producer was culled: the AOV's declared default
                aovs[a.name] = (a.channels, np.full((h, w, len(a.select)), a.constant, np.float32))
                continue
            data = self.read_texture(a.texture)
            idx = ["rgba".index(c) for c in a.select]
            aovs[a.name] = (a.channels, data[..., idx])
        self._check_gl("readback")
        return FrameOutputs(col, aovs)
