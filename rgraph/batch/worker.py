"""The job function: one :class:`Worker` per process owns one :class:`~rgraph.Renderer` (one GL context) and
runs jobs with it, so a job costs a frame, not a start-up: loaded pipelines and scenes, compiled plans and
executors are kept per (pipeline, scene, size, overrides, AOVs), and a job's camera only rewrites the
executor's Frame blocks. The same class runs in-process (``--workers 1``) and inside each Ray actor.

A job never raises: what it returns says ``ok`` with the EXR's bytes (the driver writes them, so workers
need no shared file system), or the diagnostics of why not (a pipeline that fails to compile fails once
per worker; later jobs of it reuse that failure).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import socket
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pydantic

from ..core.errors import Diagnostic, Loc, RGraphError
from ..renderer import Renderer, RenderJob
from ..scene.model import Camera
from .jobs import Job

__all__ = ["Worker", "JobResult", "WorkerInfo"]

MAX_CACHED_JOBS = 64  # compiled (pipeline, scene, size, overrides, AOVs) kept per worker


@dataclass
class WorkerInfo:
    device: str
    host: str
    pid: int
    threads: str  # LP_NUM_THREADS as the worker saw it ('' = Mesa's default)


@dataclass
class JobResult:
    id: str
    ok: bool
    exr: bytes = b""
    sha256: str = ""
    gpu_ms: float | None = None
    render_ms: float = 0.0
    info: WorkerInfo | None = None
    diagnostics: list[str] = field(default_factory=list)


class Worker:
    """Runs jobs in this process; build one per process (it owns the process's GL context)."""

    def __init__(self, allow_paths: list[str] | None = None, lp_threads: int | None = None) -> None:
        if lp_threads is not None:  # before the GL context exists: llvmpipe reads it when the context is made
            os.environ.setdefault("LP_NUM_THREADS", str(lp_threads))
        self.renderer = Renderer(size=(64, 64), max_executors=8, allow_paths=allow_paths or [])
        self._prepared: dict[str, RenderJob | list[str]] = {}
        self._info: WorkerInfo | None = None

    def info(self) -> WorkerInfo:
        """The device this worker renders on (``GL_RENDERER``), its host and process id."""
        if self._info is None:
            from ..gl.context import gl_context

            try:
                device = str(gl_context().info.get("GL_RENDERER", "unknown"))
            except RGraphError as exc:
                device = f"none ({exc.diagnostics[0].message})"
            self._info = WorkerInfo(device, socket.gethostname(), os.getpid(), os.environ.get("LP_NUM_THREADS", ""))
        return self._info

    def _prepare(self, job: Job) -> RenderJob | list[str]:
        key = json.dumps([job.pipeline, job.scene, job.size, job.overrides, job.aovs])
        if key not in self._prepared:
            if len(self._prepared) >= MAX_CACHED_JOBS:
                self._prepared.pop(next(iter(self._prepared)))
            try:
                prepared = self.renderer.prepare(job.pipeline, job.scene, size=job.size, set=list(job.overrides),
                                                 aovs=list(job.aovs))
                self.renderer.executor(prepared)  # shaders compiled now: a pipeline that fails, fails once here
                self._prepared[key] = prepared
            except RGraphError as exc:
                self._prepared[key] = _texts(exc.diagnostics, job)
        return self._prepared[key]

    def run(self, job: Job) -> JobResult:
        """Render one job; never raises (a failure is a result with its diagnostics)."""
        info = self.info()
        try:
            prepared = self._prepare(job)
            if isinstance(prepared, list):
                return JobResult(job.id, False, info=info, diagnostics=prepared)
            camera = _camera(prepared, job)
            if isinstance(camera, list):
                return JobResult(job.id, False, info=info, diagnostics=camera)
            t0 = time.perf_counter()
            frame = self.renderer.run(prepared, frames=job.frames, camera=camera)
            render_ms = (time.perf_counter() - t0) * 1e3
            data = self._exr_bytes(frame, job)
        except RGraphError as exc:
            return JobResult(job.id, False, info=info, diagnostics=_texts(exc.diagnostics, job))
        except Exception as exc:  # a bug: this job fails, the batch goes on
            return JobResult(job.id, False, info=info, diagnostics=[f"{job.pipeline}: error: internal error: "
                                                                     f"{type(exc).__name__}: {exc} [internal]"])
        gpu = frame.gpu_ms
        return JobResult(job.id, True, data, hashlib.sha256(data).hexdigest(), None if gpu != gpu else gpu, render_ms, info)

    def _exr_bytes(self, frame: Any, job: Job) -> bytes:
        from ..images.exr import write_exr

        # a file of its own, removed after (a folder made per worker outlived every run: workers on Ray are
        # not closed, they end)
        with tempfile.NamedTemporaryFile(prefix="rgraph-batch-", suffix=".exr", delete=False) as handle:
            tmp = Path(handle.name)
        meta = {**frame.metadata, "scene": job.scene, "pipeline": job.pipeline, "camera": json.dumps(dict(job.camera)),
                "view": job.view, "job": job.id}
        try:
            write_exr(tmp, frame.color, frame.aovs, meta)
            return tmp.read_bytes()
        finally:
            tmp.unlink(missing_ok=True)

    def close(self) -> None:
        self.renderer.close()


def _texts(diags: Sequence[Diagnostic], job: Job) -> list[str]:
    """Diagnostics as lines; one located at a command-line flag (``--aov:1:1``) points into the manifest."""
    origins = dict(job.origins)
    out = []
    for d in diags:
        if d.loc.file in origins:
            named = Path(job.pipeline).stem in d.message
            d = dataclasses.replace(d, loc=Loc(*origins[d.loc.file]), message=d.message if named else f"{job.pipeline}: {d.message}")
        out.append(d.text())
    return out


def _camera(prepared: RenderJob, job: Job) -> Camera | None | list[str]:
    """The job's camera over the scene's own; a camera the scene's defaults make invalid is a located failure."""
    if not job.camera:
        return None
    try:
        return Camera.model_validate({**prepared.scene.camera.model_dump(), **dict(job.camera)})
    except pydantic.ValidationError as exc:
        why = "; ".join(e["msg"].removeprefix("Value error, ") for e in exc.errors())
        return [f"{job.where}: error: camera {job.view} for {job.scene}: {why} [invalid-value]"]
