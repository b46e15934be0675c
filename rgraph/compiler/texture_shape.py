"""Phase 1, declare (texture shapes): a texture's dimension, array layers, depth and mip chain, and the
views passes take of it — each checked where it is written.

A texture is ``2d``, ``cube`` (six square faces: layers 0..5 = +x, -x, +y, -y, +z, -z), ``2d_array``
(``layers:``) or ``3d`` (``depth:``), with ``mips:`` levels (``full``: down to 1x1). Its sub-resources
are its (mip, layer) pairs (a 3D texture's slices are one layer): each is ordered, versioned and checked
on its own, while memory is counted for the whole texture.
"""

from __future__ import annotations

import math
from typing import Any

from ..core.formats import FORMATS
from ..core.limits import MAX_TEXTURE_LAYERS
from ..core.sizes import level_layers, mip_size
from .context import Evaluator

__all__ = ["TextureShape", "texture_shape", "full_mips", "shaped_bytes", "resolve_view", "check_generate_mips",
           "declare_mips"]

CUBE_FACES = 6


def full_mips(size: tuple[int, int], depth: int = 1) -> int:
    """Levels down to 1x1 (x1): 1 + floor(log2(the largest side))."""
    return 1 + int(math.floor(math.log2(max(size[0], size[1], depth))))


def shaped_bytes(fmt: str, size: tuple[int, int], dimension: str = "2d", layers: int = 1, mips: int = 1) -> int:
    """The bytes of every level of every layer (a 3D texture's depth halves with its levels, as its sides do)."""
    bpt = FORMATS[fmt].bytes_per_texel
    total = 0
    for m in range(mips):
        w, h = mip_size(size, m)
        total += w * h * level_layers(dimension, layers, m)
    return bpt * total


class TextureShape:
    """What :func:`texture_shape` decided: the dimension, layers (six for a cube, the depth of a 3D texture)
    and mip levels."""

    def __init__(self, dimension: str, layers: int, mips: int) -> None:
        self.dimension, self.layers, self.mips = dimension, layers, mips


def texture_shape(ev: Evaluator, name: str, r: Any, fmt: str, size: tuple[int, int]) -> TextureShape | None:
    """The texture's dimension, layers and mips, each error at its key; None when any is wrong."""
    dim = r.dimension
    before = len(ev.diags.errors)
    for key, owners in (("layers", ("2d_array", "cube_array")), ("depth", ("3d",))):
        given = getattr(r, key) is not None
        if given != (dim in owners):
            where = ev.loc("resources", name, key) if given else ev.loc("resources", name, "dimension")
            ev.diags.error(where, f"'{key}' is for a {' or '.join(owners)} texture; {name!r} is {dim}" if given
                           else f"a {dim} texture needs '{key}'", "texture-shape")
    if dim in ("cube", "cube_array") and size[0] != size[1]:
        ev.diags.error(ev.loc("resources", name, "size" if r.size is not None else "dimension"),
                       f"a cube map's faces are square; {name!r} is {size[0]}x{size[1]}", "texture-shape")
    if len(ev.diags.errors) > before:
        return None
    layers = CUBE_FACES if dim == "cube" else 1
    if dim in ("2d_array", "3d", "cube_array"):
        key = "depth" if dim == "3d" else "layers"
        n = ev.value(getattr(r, key), "resources", name, key, scene=True)
        if n is None:
            return None
        most = MAX_TEXTURE_LAYERS // CUBE_FACES if dim == "cube_array" else MAX_TEXTURE_LAYERS
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= most:
            what = "cubes" if dim == "cube_array" else key
            ev.diags.error(ev.loc("resources", name, key), f"{what} must be an integer in 1..{most}, "
                                                           f"got {n!r}", "bad-size")
            return None
        layers = n * CUBE_FACES if dim == "cube_array" else n
    mips = declare_mips(ev, name, r, size, layers if dim == "3d" else 1)
    if mips is not None and mips > 1 and FORMATS[fmt].is_depth:
        ev.diags.error(ev.loc("resources", name, "mips"), f"{name!r} is a depth texture ({fmt}): it has one level; "
                       "build a depth pyramid (Hi-Z) in an r32f texture", "texture-shape")
        return None
    return None if mips is None else TextureShape(dim, layers, mips)


def declare_mips(ev: Evaluator, name: str, r: Any, size: tuple[int, int], depth: int) -> int | None:
    """A texture's ``mips:`` (a number, an expression or ``full``) checked against the levels its size has."""
    most = full_mips(size, depth)
    if r.mips == "full":
        return most
    n = ev.value(r.mips, "resources", name, "mips", scene=True)
    if n is None:
        return None
    if n == "full":
        return most
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= most:
        ev.diags.error(ev.loc("resources", name, "mips"), f"mips must be an integer in 1..{most} (a "
                       f"{size[0]}x{size[1]} texture has {most} levels down to 1x1) or full, got {n!r}", "bad-size")
        return None
    return n


def resolve_view(ev: Evaluator, path: tuple[Any, ...], given: Any, r: Any, what: str) -> tuple[int | None, int | None] | None:
    """(mip, layer) of the view ``given`` (a binding, attachment or dispatch with ``mip``/``layer``/``face``)
    takes of texture ``r``; None (and a diagnostic at the key) when it names what ``r`` does not have.

    ``what`` says how the view is used: a ``sampler`` reads the whole chain by default and every layer
    always (the shader picks one); an ``image`` binds one level (0 by default) and one layer or all of
    them; an ``attachment`` renders to one level and, of a cube or an array, one face or layer; a
    ``dispatch`` runs over one level."""
    before = len(ev.diags.errors)
    mip = _view_index(ev, path, given, "mip", r.mips, "mip level", r.name)
    if mip is None and what != "sampler":
        mip = 0
    layer = None
    face, lay = getattr(given, "face", None), getattr(given, "layer", None)
    if r.dimension == "cube_array" and (face is not None or lay is not None) and what not in ("sampler", "dispatch"):
        layer = _cube_array_layer(ev, path, given, r)
    elif face is not None and lay is not None:
        ev.diags.error(ev.loc(*path, "face"), "give 'face' or 'layer', not both", "bad-view")
    elif face is not None or lay is not None:
        key = "face" if face is not None else "layer"
        wants = "cube" if key == "face" else "2d_array"
        if what in ("sampler", "dispatch"):
            ev.diags.error(ev.loc(*path, key), f"a {what} takes every {key} of {r.name!r}; the shader picks one "
                           "(texture(u, vec3(uv, layer)), or a direction for a cube)", "bad-view")
        elif r.dimension != wants and not (key == "layer" and r.dimension == "cube"):
            ev.diags.error(ev.loc(*path, key), f"a {key} of {r.name!r}, which is a {r.dimension} texture "
                           f"(a {key} is for a {wants} one)", "bad-view")
        else:
            layer = _view_index(ev, path, given, key, r.layers, key, r.name)
    elif what == "attachment" and r.dimension in ("cube", "2d_array", "cube_array"):
        ev.diags.error(ev.loc(*path, "target"), f"{r.name!r} is a {r.dimension} texture: name the "
                       f"{'face' if r.dimension == 'cube' else 'layer'} this pass renders to", "bad-view")
    elif what == "attachment" and r.dimension == "3d":
        ev.diags.error(ev.loc(*path, "target"), f"{r.name!r} is a 3d texture: a pass writes it through an image "
                       "(imageStore), not as an attachment", "bad-view")
    return None if len(ev.diags.errors) > before else (mip, layer)


def _cube_array_layer(ev: Evaluator, path: tuple[Any, ...], given: Any, r: Any) -> int | None:
    """The layer-face a view of a cube array takes: ``layer: c, face: f`` (cube c's face f), or ``layer: i``
    alone, GL's layer-face index (6 * cube + face), so one ``repeat`` walks every face of every cube."""
    if getattr(given, "face", None) is None:
        return _view_index(ev, path, given, "layer", r.layers, "layer-face", r.name)
    if getattr(given, "layer", None) is None:
        ev.diags.error(ev.loc(*path, "face"), f"{r.name!r} is a cube array: name the cube ('layer') with the face",
                       "bad-view")
        return None
    cube = _view_index(ev, path, given, "layer", r.layers // CUBE_FACES, "cube", r.name)
    face = _view_index(ev, path, given, "face", CUBE_FACES, "face", r.name)
    return None if cube is None or face is None else cube * CUBE_FACES + face


def _view_index(ev: Evaluator, path: tuple[Any, ...], given: Any, key: str, count: int, noun: str, name: str) -> int | None:
    raw = getattr(given, key, None)
    if raw is None:
        return None
    n = ev.value(raw, *path, key, scene=True)
    if n is None:
        return None
    if isinstance(n, bool) or not isinstance(n, int) or not 0 <= n < count:
        ev.diags.error(ev.loc(*path, key), f"{noun} {n!r} of {name!r}, which has {count} ({noun} 0..{count - 1})",
                       "bad-view")
        return None
    return n


def check_generate_mips(ev: Evaluator, path: tuple[Any, ...], given: Any, r: Any, mip: int) -> bool:
    """Whether the chain is built after the pass: ``generate_mips`` (a boolean or an expression, such as
    ``${repeat.last}``) evaluated; it builds the chain from level 0, so the texture needs a chain and the
    view level 0."""
    on = ev.value(given, *path, "generate_mips", scene=True)
    if on is None or on is False:
        return False
    if not isinstance(on, bool):
        ev.diags.error(ev.loc(*path, "generate_mips"), f"generate_mips must be a boolean, got {on!r}", "wrong-type")
        return False
    if r.mips < 2 or mip != 0 or FORMATS[r.texture_format].is_depth:
        why = (f"{r.name!r} has one mip level (give it mips:)" if r.mips < 2 else
               f"the chain is built from level 0; this view is level {mip}" if mip != 0 else
               f"{r.name!r} is a depth texture (build a depth pyramid in an r32f texture)")
        ev.diags.error(ev.loc(*path, "generate_mips"), f"generate_mips: {why}", "bad-view")
        return False
    return True
