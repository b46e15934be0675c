"""The process-wide headless OpenGL context, raw GL entry points moderngl lacks, and object accounting.

One EGL context (OpenGL 4.3+; Mesa's llvmpipe on machines without a GPU) serves every executor in
the process. Every GL object an executor creates goes through an :class:`ObjectTracker`, so closing
the executor releases all of them and :func:`live_object_count` can prove it (tests do, over many renders).
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
from typing import Any

import moderngl

from ..core.errors import ExecutionError, Loc, UsageError

__all__ = ["gl_context", "release_context", "raw_gl", "live_object_count", "ObjectTracker", "idle_framebuffer"]

_context: moderngl.Context | None = None
_idle_fbo: Any = None  # bound when an executor closes, so moderngl never restores a deleted framebuffer
_gl: Any = None
_live: set[int] = set()  # ids of GL wrappers created and not yet released (leak accounting)


def gl_context() -> moderngl.Context:
    """The process-wide headless OpenGL 4.3+ context (EGL; llvmpipe on CPU machines)."""
    global _context, _gl, _idle_fbo
    if _context is None:
        device = _device()
        try:
            _context = moderngl.create_standalone_context(backend="egl", require=430, **device)  # type: ignore[arg-type]
        except Exception as exc:
            raise ExecutionError.at(Loc("gl"), f"cannot create an OpenGL 4.3 context through EGL: {exc}", "gl-context") from None
        _context.gc_mode = None  # type: ignore[assignment]  # release explicitly, never by the GC
        _idle_fbo = _context.simple_framebuffer((1, 1))
        _absorb_first_timer_result(_context, _idle_fbo)
    return _context


def _absorb_first_timer_result(ctx: moderngl.Context, fbo: Any) -> None:
    """The first time-elapsed query that encloses work in a context reads all ones on llvmpipe (Mesa
    22-25): time one clear of the 1x1 idle framebuffer here, so that a render's first pass (and so a single
    ``rgraph render``'s GPU time) is measured instead of reading NaN."""
    warm = ctx.query(time=True)
    with warm:
        fbo.clear()
    _ = warm.elapsed


def _device() -> dict[str, int]:
    """``RGRAPH_EGL_DEVICE=N`` picks the N-th EGL device (a batch worker pinned to one GPU sets it)."""
    dev = os.environ.get("RGRAPH_EGL_DEVICE", "").strip()
    if not dev:
        return {}
    if not (dev.isascii() and dev.isdigit()) or len(dev) > 4:
        raise UsageError.at(Loc("RGRAPH_EGL_DEVICE", 1, 1), f"'{dev[:40]}' is not an EGL device index: give a "
                            "whole number (0 for the first device)", "environment")
    return {"device_index": int(dev)}


def release_context() -> None:
    global _context, _idle_fbo
    if _context is not None:
        _idle_fbo.release()
        _idle_fbo = None
        _context.release()
        _context = None


def raw_gl() -> Any:
    """The ctypes GL library (glClearBuffer*, glDrawBuffers, glTexImage2D...). Its calls go to the context
    current on this thread: the headless one, or a window's context an executor was given (``rgraph view``).
    Loading it creates no context, so an executor on a window's context never makes the EGL one current."""
    global _gl
    if _gl is None:
        _gl = _load_gl()
    return _gl


def idle_framebuffer(ctx: moderngl.Context | None = None) -> Any:
    """What to bind when an executor on ``ctx`` closes: the headless context's 1x1 framebuffer, or a window
    context's own default framebuffer (the headless one belongs to another context)."""
    if ctx is None or ctx is _context:
        return _idle_fbo
    return ctx.screen


def live_object_count() -> int:
    """GL objects created by executors and not yet released (0 after every close)."""
    return len(_live)


def _load_gl() -> Any:
    """Raw entry points moderngl lacks: per-attachment clears, draw-buffer holes and depth32f storage."""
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


class ObjectTracker:
    """Owns every GL object an executor creates, so :meth:`release` can free them all."""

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
