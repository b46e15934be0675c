"""GL programs from the compiler's preprocessed sources; driver errors mapped back to ``file:line``."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import moderngl
import numpy as np

from ..compiler.plan import PlannedPass
from ..core.errors import Diagnostic, ExecutionError, Loc, ShaderError
from ..core.shader_source import ShaderSource, map_compile_log
from .block_check import check_blocks
from .scene_blocks import system_defines

__all__ = ["build_program", "set_uniform", "INT_TYPES"]


def build_program(ctx: moderngl.Context, own: Callable[[Any], Any], p: PlannedPass) -> Any:
    """The pass's linked program (a compute shader for a dispatching kind) from the sources the compiler
    preprocessed into the plan, its system blocks checked against the contract (:mod:`rgraph.gl.block_check`)."""
    sources: dict[str, ShaderSource] = dict(p.sources)
    text = {stage: with_system_defines(ctx, src.text) for stage, src in sources.items()}
    try:
        if p.spec.dispatch:
            prog = own(ctx.compute_shader(text["compute"]))
        else:
            prog = own(ctx.program(
                vertex_shader=text["vertex"],
                fragment_shader=text["fragment"] if "fragment" in text else None,
            ))
    except moderngl.Error as exc:
        raise _shader_error(exc, sources, p.shader_locs) from None
    check_blocks(prog, sources, p.shader_locs)  # the system blocks as linked against the contract's description
    return prog


def with_system_defines(ctx: moderngl.Context, text: str) -> str:
    """The source with the device's system defines (``RGRAPH_ATOMIC_INT64``) after ``#version``, for a
    shader that reads them; every other source is passed through unchanged."""
    wanted = {k: v for k, v in system_defines(ctx).items() if k in text}
    if not wanted:
        return text
    head, _, rest = text.partition("\n")
    return "\n".join([head, *(f"#define {k} {v}" for k, v in wanted.items()), rest])


def set_uniform(prog: Any, name: str, value: Any, p: PlannedPass) -> None:
    try:
        member = prog[name]
    except KeyError:
        return  # optimised away by the driver: nothing to set
    try:
        if isinstance(value, bool):
            value = int(value)
        if isinstance(value, list):
            _write_array(member, value)
        else:
            member.value = value
    except Exception as exc:
        raise ExecutionError.at(p.uniform_locs.get(name, p.loc),
                                f"cannot set uniform {name!r} to {value!r}: {exc}", "bad-uniform") from None


# GL types whose components are 32-bit integers (int, uint, bool vectors); the rest are floats
INT_TYPES = {0x1404, 0x8B53, 0x8B54, 0x8B55, 0x1405, 0x8DC6, 0x8DC7, 0x8DC8, 0x8B56, 0x8B57, 0x8B58, 0x8B59}


def _write_array(member: Any, value: list[Any]) -> None:
    """A vector, matrix or array of them from a flat list or a list of lists (std layout: tightly packed
    for glUniform, which is what ``write`` calls)."""
    flat = np.asarray(value, dtype=np.float64).reshape(-1)
    # the driver reports an array only up to the last element the shaders use: those are what is written
    want = member.dimension * member.array_length
    if flat.size % member.dimension or flat.size < want:
        raise ValueError(f"it holds {member.dimension} numbers an element (at least {member.array_length} used), "
                         f"got {flat.size}")
    dtype = np.int32 if member.gl_type in INT_TYPES else np.float32
    member.write(flat[:want].astype(dtype).tobytes())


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
