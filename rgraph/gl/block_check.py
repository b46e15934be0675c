"""After linking: the program's system blocks held against their one description in the contract.

The executor uploads the ``Frame`` block and the per-object table packed by :mod:`rgraph.scene.gpu_blocks`
from the descriptions in :mod:`rgraph.core.contract`. A shader that declares ``Frame`` or ``Objects`` by
hand (a copy of an old ``lib/frame.glsl``, a field left out) links fine and then reads every member after
the difference from the wrong bytes: wrong lights, no error. The linked block's size is what GL reports,
so a size that is not the description's is one located error at the shader's declaration, before
anything is drawn. (Offsets inside the block are not compared: a reordering that keeps the size is
beyond this check.)

A uniform block's size moderngl reports (``UniformBlock.size``); a storage block's it does not (its
``StorageBlock`` has a name, an index and a binding), so that is asked of GL itself through the program
interface query (``glGetProgramResourceiv``, ``GL_BUFFER_DATA_SIZE``: the fixed part and one element of
a runtime-sized last array, one row of ``objects[]``).
"""

from __future__ import annotations

import ctypes
from functools import lru_cache
from typing import Any

import moderngl

from ..core import contract
from ..core.blocks import layout
from ..core.errors import ExecutionError, Loc, ShaderError
from ..core.shader_source import ShaderSource, block_declaration
from .context import raw_gl

__all__ = ["check_blocks"]

GL_SHADER_STORAGE_BLOCK = 0x92E6
GL_BUFFER_DATA_SIZE = 0x9303
GL_INVALID_INDEX = 0xFFFFFFFF


def check_blocks(prog: Any, sources: dict[str, ShaderSource], locs: dict[str, Loc]) -> None:
    """Raise one ``[block-layout]`` error for the first system block whose linked size is not the
    contract's."""
    for include, block in contract.system_blocks().items():
        member = _member(prog, block.name)
        if isinstance(member, moderngl.UniformBlock) and block.kind == "uniform":
            have: int | None = int(member.size)
        elif isinstance(member, moderngl.StorageBlock) and block.kind == "buffer":
            have = _storage_block_size(prog, block.name)
        else:
            continue  # not used here (or of the other kind: the interface checks report that)
        want = layout(block).size
        if have is None or have == want:
            continue
        kind = "uniform block" if block.kind == "uniform" else "storage block"
        where = next((d for d in (block_declaration(src, block.name) for src in sources.values()) if d), None)
        raise ShaderError.at(
            where or next(iter(locs.values())),
            f"{kind} {block.name!r} is {have} bytes as the shaders declare it, but the system's {block.name} block is "
            f"{want} bytes (a field missing, added or of another type): declare it by #include \"{include}\", "
            "generated from the contract (docs/shader-contract.md), not by hand", "block-layout")


def _member(prog: Any, name: str) -> Any:
    try:
        return prog[name]
    except KeyError:
        return None


@lru_cache(maxsize=1)
def _gl() -> Any:
    """The raw GL library with the program-interface queries typed (None where it cannot be loaded)."""
    try:
        gl = raw_gl()
    except ExecutionError:
        return None
    gl.glGetProgramResourceIndex.argtypes = [ctypes.c_uint, ctypes.c_uint, ctypes.c_char_p]
    gl.glGetProgramResourceIndex.restype = ctypes.c_uint
    gl.glGetProgramResourceiv.argtypes = [ctypes.c_uint, ctypes.c_uint, ctypes.c_uint, ctypes.c_int,
                                          ctypes.POINTER(ctypes.c_uint), ctypes.c_int, ctypes.POINTER(ctypes.c_int),
                                          ctypes.POINTER(ctypes.c_int)]
    return gl


def _storage_block_size(prog: Any, name: str) -> int | None:
    """``GL_BUFFER_DATA_SIZE`` of the linked storage block ``name``, or None where GL does not say."""
    gl = _gl()
    if gl is None:
        return None
    index = gl.glGetProgramResourceIndex(prog.glo, GL_SHADER_STORAGE_BLOCK, name.encode())
    if index == GL_INVALID_INDEX:
        return None
    prop, value = (ctypes.c_uint * 1)(GL_BUFFER_DATA_SIZE), (ctypes.c_int * 1)(-1)
    gl.glGetProgramResourceiv(prog.glo, GL_SHADER_STORAGE_BLOCK, index, 1, prop, 1, None, value)
    return int(value[0]) if value[0] >= 0 else None
