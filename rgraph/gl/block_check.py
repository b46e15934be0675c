"""After linking: the program's system blocks held against their one description in the contract.

The executor uploads the ``Frame`` block packed by :mod:`rgraph.scene.gpu_blocks` from the description
in :mod:`rgraph.core.contract`. A shader that declares ``Frame`` by hand (a copy of an old
``lib/frame.glsl``, a field left out) links fine and then reads every member after the difference from
the wrong bytes: wrong lights, no error. The linked block's size is what GL reports, so a size that is
not the description's is one located error at the shader's declaration, before anything is drawn.

The ``Objects`` storage block is not compared: moderngl reports no size for storage blocks (its
``StorageBlock`` has a name, an index and a binding only) and the program-interface query
(``GL_BUFFER_DATA_SIZE``) is not reachable through it.
"""

from __future__ import annotations

from typing import Any

import moderngl

from ..core import contract
from ..core.blocks import layout
from ..core.errors import Loc, ShaderError
from ..lang.shaders import ShaderSource, block_declaration

__all__ = ["check_blocks"]


def check_blocks(prog: Any, sources: dict[str, ShaderSource], locs: dict[str, Loc]) -> None:
    """Raise one ``[block-layout]`` error where the linked ``Frame`` block's size is not the contract's."""
    block = _member(prog, contract.FRAME_BLOCK)
    if not isinstance(block, moderngl.UniformBlock):
        return  # not used (or not a uniform block: the interface checks report that)
    want = layout(contract.FRAME).size
    have = int(block.size)
    if have == want:
        return
    where = next((d for d in (block_declaration(src, contract.FRAME_BLOCK) for src in sources.values()) if d), None)
    raise ShaderError.at(
        where or next(iter(locs.values())),
        f"uniform block {contract.FRAME_BLOCK!r} is {have} bytes as the shaders declare it, but the system's Frame "
        f"block is {want} bytes (a field missing, added or of another type): declare it by #include "
        '"lib/frame.glsl", generated from the contract (docs/shader-contract.md), not by hand',
        "block-layout")


def _member(prog: Any, name: str) -> Any:
    try:
        return prog[name]
    except KeyError:
        return None
