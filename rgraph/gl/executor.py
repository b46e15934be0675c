"""The GL executor: runs a compiled plan for one scene, frame after frame. The GL layer (``rgraph.gl``)
is the only place moderngl is imported.

Everything is allocated when an :class:`Executor` is built — textures (one per aliasing slot),
buffers, the scene's geometry, and per pass its program, descriptors, framebuffer, draws and timer
query (:mod:`rgraph.gl.passes`) — so :meth:`Executor.run_frame` allocates nothing: it walks the
prepared passes, issues the plan's barriers, and wraps each pass in a GL timer query.
:meth:`Executor.close` releases every object it created.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import moderngl
import numpy as np

from ..compiler.plan import Plan, PlannedPass
from ..core.errors import Diagnostic, ExecutionError, Loc, ShaderError
from ..core.formats import FORMATS
from ..core.gpu_scene import GPUScene
from .context import ObjectTracker, gl_context, idle_framebuffer, raw_gl
from .interface import interface_diagnostics
from .limits import check_plan_fits
from .once_cache import OnceCache, device_name, read_once_outputs, upload_once_outputs
from .passes import KINDS, GPUResources, PassKind
from .programs import build_program, set_uniform
from .readback import read_texture, resample
from .resources import SceneGeometry, allocate_resources
from .shaped import HistoryCopy, clear_texture
from .state import barrier_bits
from .temporal import TemporalFrames
from .timers import PassTiming, elapsed_ms

__all__ = ["Executor", "FrameOutputs"]


@dataclass
class FrameOutputs:
    """Read-back images, row 0 at the top, float32."""

    color: np.ndarray  # (h, w, 4)
    aovs: dict[str, tuple[list[str], np.ndarray]] = field(default_factory=dict)  # name -> (channels, (h, w, c))


@dataclass(frozen=True)
class _Step:
    """A prepared pass with the barrier it waits on and the query that times it."""

    pass_: PassKind
    barrier_bits: int
    query: Any
    once: bool = False  # runs on the first frame only


class Executor:
    """Runs one plan for one scene; build once, run many frames, then :meth:`close`."""

    def __init__(self, plan: Plan, scene: GPUScene, ctx: moderngl.Context | None = None,
                 cache: OnceCache | None = None) -> None:
        """``plan`` is all the executor reads of the pipeline (sources, locations, generated data), ``scene``
        all it reads of the scene (arrays and packed blocks: :class:`rgraph.scene.gpu_view.SceneGPUView`).
        With ``cache``, the once-passes' results come from it when it holds them for this plan and
        device (the passes then never run), and go into it after the first frame when it does not."""
        self.plan, self.scene = plan, scene
        self.ctx = ctx or gl_context()
        self._own = ObjectTracker()
        self.textures: dict[str, Any] = {}
        self.buffers: dict[str, Any] = {}
        self._steps: list[_Step] = []
        self.draw_calls: dict[str, int] = {}  # GL draw/dispatch calls each pass makes per frame
        self.frames_run = 0
        self._sequence_start = 0  # the frame a temporal sequence (frame index, jitter, histories) began at
        self._closed = False
        # glFlush after each pass: the driver may hold a frame's commands until the read-back, so the GPU
        # starts only when the CPU has submitted them all (frame wall = submit + GPU); flushing lets it
        # start on the first pass while the rest are submitted. Off by default until measured per device
        # (`rgraph bench --flush-each-pass`).
        self.flush_each_pass = False
        try:
            self.ctx.clear_errors()  # a stale error from earlier GL use must not fail this setup
            gl = raw_gl()
            self._flush = gl.glFlush
            check_plan_fits(self.ctx, gl, plan)
            self.textures, self.buffers = allocate_resources(self.ctx, self._own, gl, plan, scene)
            geometry = SceneGeometry(self.ctx, self._own, scene, plan.size, plan.light_views)
            gpu = GPUResources(self.ctx, self._own, gl, self.textures, self.buffers, plan.resources, geometry)
            self._gpu = gpu  # rgraph.gl.live rewrites its Frame block (the viewer's camera)
            self._camera = scene.camera
            self._frame_buffers = [geometry.frame, *(self.buffers[n] for n, r in plan.resources.items()
                                                     if r.kind != "texture" and r.generator == "frame")]
            self._interface: list[Diagnostic] = []
            self._steps = [self._prepare(p, gpu) for p in plan.passes]
            self._cache = cache if plan.once_key is not None else None
            self.once_from_cache = self._load_once()
            if self._interface:  # every pass checked, every mismatch reported at once
                raise ShaderError(sorted(self._interface, key=lambda d: (d.loc.file, d.loc.line, d.loc.col, d.loc.path)))
            self._final_bits = barrier_bits(plan.final_barriers)
            history = [HistoryCopy(gl, self.textures[r.history_of], self.textures[n], r)
                       for n, r in plan.resources.items() if r.history_of is not None and n in self.textures]
            self._temporal = TemporalFrames(self.ctx, plan, scene, self._frame_buffers, history) if plan.temporal else None
            self._view = scene
            self._check_gl("setup")
        except BaseException:
            self.close()
            raise

    def _load_once(self) -> bool:
        """Whether the once-passes' results were uploaded from the cache (so they never run here)."""
        if self._cache is None:
            return False
        arrays = self._cache.load(self.plan, device_name(self.ctx))
        return arrays is not None and upload_once_outputs(self.plan, self.textures, self.buffers, arrays, raw_gl())

    def _store_once(self) -> None:
        """After the first frame computed them: the once-passes' results into the cache, for the next process."""
        assert self._cache is not None
        self._cache.store(self.plan, device_name(self.ctx), read_once_outputs(self.plan, self.textures, self.buffers, raw_gl()))

    def _prepare(self, p: PlannedPass, gpu: GPUResources) -> _Step:
        prog = build_program(self.ctx, self._own, p)
        self._interface += interface_diagnostics(p, prog, p.sources, self.plan.resources)
        kind = KINDS[p.kind](p, prog, gpu)
        for name, value in p.uniforms.items():
            set_uniform(prog, name, value, p)
        self.draw_calls[p.name] = kind.draw_calls
        bits = barrier_bits(p.barriers) | barrier_bits(p.declared_barriers)
        return _Step(kind, bits, self._own(self.ctx.query(time=True, samples=kind.counts_samples)), p.once)

    # ------------------------------------------------------------ lifetime

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def close(self) -> None:
        if not self._closed:
            idle = idle_framebuffer(self.ctx)
            if idle is not None:
                idle.use()
            self._own.release()
            self._closed = True

    def _check_gl(self, where: str) -> None:
        err = self.ctx.error
        if err != "GL_NO_ERROR":
            raise ExecutionError.at(Loc(self.plan.path), f"OpenGL error {err} during {where}", "gl-error")

    def set_camera(self, camera: Any) -> None:
        """View the scene from ``camera`` from the next frame on: only the Frame blocks are rewritten (the
        bytes a scene with that camera would upload), nothing is rebuilt."""
        if camera == self._camera:
            return
        self.set_scene_view(self.scene.with_camera(camera))

    def set_scene_view(self, scene: GPUScene) -> None:
        """``scene`` (this executor's scene with another camera or other lights) from the next frame on:
        every Frame block — the system's, ``generator: frame`` buffers, each light camera's — rewritten in
        place; geometry, programs and targets stay."""
        if self._temporal is not None:  # written each frame: last frame's matrix the old view's, once
            self._temporal.view_changed(self._view, scene)
        else:
            data = scene.frame_block(self.plan.size, self.plan.light_views)
            for buf in self._frame_buffers:
                buf.write(data)
        self._gpu.geometry.rewrite_camera_frames(scene)
        self._camera, self._view = scene.camera, scene

    # -------------------------------------------------------------- frames

    def restart_sequence(self) -> None:
        """The next frame is frame 0 of a temporal plan again: frame index and jitter from the start, every
        history back to its declared clear; the once-passes' results stay (they do not depend on it). How a
        study measures an image after exactly N frames on an executor that has been timed."""
        if self._temporal is None:
            return
        gl = raw_gl()
        for name, r in self.plan.resources.items():
            if r.history_of is not None and name in self.textures:
                clear_texture(gl, self.textures[name], r)
        self._sequence_start = self.frames_run

    def run_frame(self) -> None:
        """Execute every pass once (``once`` passes on the first frame only). Allocates nothing; timings are
        read with :meth:`timings`."""
        ctx = self.ctx
        first = self.frames_run == 0
        if self._temporal is not None:
            self._temporal.begin(self.frames_run - self._sequence_start)
        skipped_bits = 0  # a skipped once-pass's barrier still covers what the passes after it wait for
        for step in self._steps:
            if step.once and (not first or self.once_from_cache):
                skipped_bits |= step.barrier_bits
                continue
            bits, skipped_bits = step.barrier_bits | skipped_bits, 0
            if bits:
                ctx.memory_barrier(bits)
            with step.query:
                step.pass_.run()
                if step.pass_.mip_chains:
                    step.pass_.build_chains()
            if self.flush_each_pass:
                self._flush()
        if self._final_bits | skipped_bits:
            ctx.memory_barrier(self._final_bits | skipped_bits)
        if self._temporal is not None:
            self._temporal.end()
        if first and self._cache is not None and not self.once_from_cache:
            self._store_once()
        self.frames_run += 1

    def _ran_last(self, s: _Step) -> bool:
        return not s.once or (self.frames_run <= 1 and not self.once_from_cache)

    def timings(self) -> list[PassTiming]:
        """GPU time of each pass in the last frame (waits for the GPU); NaN where the timer has none, 0 for
        a once-pass after the first frame (it did not run)."""
        return [PassTiming(s.pass_.name, s.pass_.kind, elapsed_ms(s.query) if self._ran_last(s) else 0.0,
                           s.query.samples if s.pass_.counts_samples and self._ran_last(s) else 0)
                for s in self._steps]

    def timings_into(self, row: np.ndarray, samples: np.ndarray | None = None) -> None:
        """Write the last frame's pass times (ms) into a preallocated row: no allocation per frame."""
        for i, s in enumerate(self._steps):
            row[i] = elapsed_ms(s.query) if self._ran_last(s) else 0.0
            if samples is not None and s.pass_.counts_samples:
                samples[i] = s.query.samples

    @property
    def pass_names(self) -> list[str]:
        return [s.pass_.name for s in self._steps]

    def finish(self) -> None:
        self.ctx.finish()

    def check(self) -> None:
        self._check_gl("frame")

    # ------------------------------------------------------------- readback

    def read_texture(self, name: str, mip: int = 0, layer: int = 0, *, raw: bool = False) -> np.ndarray:
        """A resource as float32 (h, w, c), row 0 at the top: level ``mip`` (of a 2D texture), or layer or
        face ``layer`` (of a cube, an array, a 3D texture); ``raw``: in the texels' own type."""
        return read_texture(self.textures[name], self.plan.resources[name], mip, layer, raw=raw)

    def read_buffer(self, name: str) -> np.ndarray:
        """A buffer's bytes as they are now (uint8): what a carried buffer hands the next frame."""
        self.ctx.memory_barrier(moderngl.ALL_BARRIER_BITS)
        return np.frombuffer(self.buffers[name].read(), np.uint8)

    def outputs(self) -> FrameOutputs:
        read: dict[str, np.ndarray] = {}  # each texture read back once, however many AOVs select from it

        def texture(name: str) -> np.ndarray:
            if name not in read:
                read[name] = self.read_texture(name)
            return read[name]

        col = texture(self.plan.color_output)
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
            data = texture(a.texture)[..., ["rgba".index(c) for c in a.select]]
            r = self.plan.resources[a.texture]
            aovs[a.name] = (a.channels, resample(data, (w, h), nearest=FORMATS[r.texture_format].is_integer))
        self._check_gl("readback")
        return FrameOutputs(col, aovs)
