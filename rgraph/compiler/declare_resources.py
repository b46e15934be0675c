"""Phase 1, declare (resources): every declared texture and buffer with its format, size and bytes.

Sizes and formats are evaluated here: formats of params and the output size, texture sizes of those and
of the scene too (a shadow atlas holds ``scene.shadow_views`` maps of ``scene.shadow_resolution`` texels:
nothing is allocated for lights that cast no shadow; without a scene, one shadow-casting light of 1024
texels is assumed). A resource that fails is reported and left out, so later phases see only valid ones.
Which of them are allocated is decided later, by culling and the memory phase.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..core.contract import FRAME_BYTES
from ..core.errors import Loc, RGraphError
from ..core.formats import FORMATS
from ..core.limits import MAX_BUFFER_BYTES, MAX_TEXTURE_LAYERS
from ..core.paths import is_file
from ..core.sizes import MAX_TEXTURE_SIZE
from ..lang.expr import suggest
from ..scene.image_files import ENCODED_SUFFIXES, image_header
from .context import Evaluator
from .plan import PlannedResource
from .texture_shape import declare_mips, shaped_bytes, texture_shape

__all__ = ["declare_resources", "texture_bytes"]


def texture_bytes(fmt: str, size: tuple[int, int]) -> int:
    return FORMATS[fmt].bytes_per_texel * size[0] * size[1]


def declare_resources(ev: Evaluator, out: tuple[int, int]) -> dict[str, PlannedResource]:
    res: dict[str, PlannedResource] = {}
    for name, r in ev.lp.model.resources.items():
        loc = ev.loc("resources", name, key=True)
        gen = getattr(r, "generator", None)
        if r.type == "texture" and hasattr(r, "file"):
            pr, gen = _file_texture(ev, name, r), "file"
        elif r.type == "texture":
            pr = (_noise(ev, name, r) if gen == "noise" else _environment(ev, name, r) if gen == "environment"
                  else _material_textures(ev, name, r) if gen == "material_textures" else _texture(ev, name, r, out))
        else:
            pr = _buffer(ev, name, r, gen)
        if pr is not None:
            res[name] = PlannedResource(name=name, kind=r.type, loc=loc, **{"generator": gen, **pr})
            if getattr(r, "history", False):
                res.update(_history(ev, res[name], r))
    return res


def _history(ev: Evaluator, current: PlannedResource, r: Any) -> dict[str, PlannedResource]:
    """A texture with ``history: true`` and its ``<name>@prev``: both kept across frames (never aliased),
    the previous frame's a copy of the current one's at the end of each frame, ``clear`` on the first."""
    values = [float(v) for v in (r.clear or [0.0])]
    clear = tuple(values * 4 if len(values) == 1 else (values + [0.0, 0.0, 0.0, 1.0][len(values):])[:4])
    prev = replace(current, name=f"{current.name}@prev", persistent=True, history_of=current.name, clear=clear,
                   loc=ev.loc("resources", current.name, "history"))
    return {current.name: replace(current, persistent=True), prev.name: prev}


def _data_folder(ev: Evaluator, loc: Loc) -> Path:
    """Where a data file a pipeline names is looked for: the folder of the file that names it (a pipeline
    given as a mapping: its ``base_dir``, where its shaders are found too)."""
    named = Path(loc.file)
    if is_file(named):
        return named.parent
    return ev.lp.files[0].parent if ev.lp.files else ev.lp.path.parent


def _file_texture(ev: Evaluator, name: str, r: Any) -> dict[str, Any] | None:
    """An image file: found next to the file that names it (and inside its folder, as shader includes
    are), its size and channels from its header; its texels are read when the plan is allocated."""
    loc = ev.loc("resources", name, "file")
    base = _data_folder(ev, loc)
    path = base / r.file
    if Path(r.file).is_absolute() or not path.resolve().is_relative_to(base.resolve()):
        ev.diags.error(loc, f"texture file {r.file!r} must be inside {base.name}/, the folder of the file that names it",
                       "file-path")
        return None
    try:
        w, h, _ = image_header(path, loc)
    except RGraphError as exc:
        ev.diags.absorb(exc)
        return None
    mips = declare_mips(ev, name, r, (w, h), 1)
    if mips is None:
        return None
    srgb = (r.color or ("srgb" if path.suffix.lower() in ENCODED_SUFFIXES else "linear")) == "srgb"
    filt = r.filter or ("mipmap" if mips > 1 else "linear")
    return dict(format=r.format, size=(w, h), mips=mips, filter="mipmap" if filt == "trilinear" else filt, wrap=r.wrap,
                nbytes=shaped_bytes(r.format, (w, h), "2d", 1, mips), generator_args={"path": str(path), "srgb": srgb})


def _environment(ev: Evaluator, name: str, r: Any) -> dict[str, Any] | None:
    size = _resolve_size(ev, name, r, (1, 1))
    if size is None:
        return None
    return dict(format=r.format, size=size, filter=r.filter, wrap=r.wrap, generator_args={},
                nbytes=texture_bytes(r.format, size) * 4 // 3)  # with its mip chain


def _scene_count(ev: Evaluator, feature: str, name: str) -> int:
    """A scene feature's value for a generated resource's shape (the assumed one without a scene)."""
    try:
        v = ev.env.assumed[f"scene.{feature}"]  # (read directly: no expression to parse and check)
    except KeyError:
        return 0
    return int(v) if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) else 0


def _material_textures(ev: Evaluator, name: str, r: Any) -> dict[str, Any] | None:
    """The scene's material images as a 2D array: a layer each, square, the largest image's side (at most
    ``size``), with its full mip chain; one black layer for a scene without images (nothing reads it then)."""
    most = _int_value(ev, r.size, name, "size", 1, MAX_TEXTURE_SIZE, f"size must be an integer in 1..{MAX_TEXTURE_SIZE}",
                      "bad-size")
    if most is None:
        return None
    side = max(1, min(most, _scene_count(ev, "texture_size", name)))
    wanted = max(1, _scene_count(ev, "texture_layers", name))
    layers = min(wanted, MAX_TEXTURE_LAYERS)  # what GL guarantees an array; more is an error if it is allocated
    mips = side.bit_length()
    return dict(format=r.format, size=(side, side), dimension="2d_array", layers=layers, mips=mips, filter=r.filter,
                wrap=r.wrap, nbytes=shaped_bytes(r.format, (side, side), "2d_array", layers, mips),
                generator_args={"images": wanted})


def _noise(ev: Evaluator, name: str, r: Any) -> dict[str, Any] | None:
    sized = _sized_and_seeded(ev, name, r, "size", "noise size must be an integer in 1..1024")
    if sized is None:
        return None
    n, seed = sized
    return dict(format=r.format, size=(n, n), filter=r.filter, wrap=r.wrap, nbytes=texture_bytes(r.format, (n, n)),
                generator_args={"size": n, "seed": seed, "mode": r.mode})


def _texture(ev: Evaluator, name: str, r: Any, out: tuple[int, int]) -> dict[str, Any] | None:
    fmt = ev.value(r.format, "resources", name, "format")
    if fmt is None:
        return None
    if not isinstance(fmt, str) or fmt not in FORMATS:  # an expression may give any value: a list is no format
        ev.diags.error(ev.loc("resources", name, "format"), f"unknown format {fmt!r}{suggest(str(fmt), FORMATS)}", "bad-enum")
        return None
    size = _resolve_size(ev, name, r, out)
    if size is None:
        return None
    shape = texture_shape(ev, name, r, fmt, size)
    if shape is None:
        return None
    info = FORMATS[fmt]
    return dict(format=fmt, size=size, wrap=r.wrap, persistent=r.persistent, dimension=shape.dimension,
                layers=shape.layers, mips=shape.mips, nbytes=shaped_bytes(fmt, size, shape.dimension, shape.layers, shape.mips),
                filter=r.filter or ("linear" if info.kind in ("float", "unorm") else "nearest"))


def _buffer(ev: Evaluator, name: str, r: Any, gen: str | None) -> dict[str, Any] | None:
    if gen == "ssao_kernel":
        sized = _sized_and_seeded(ev, name, r, "count", "kernel count must be an integer in 1..1024")
        if sized is None:
            return None
        n, seed = sized
        return dict(usage=r.usage, nbytes=16 * n, generator_args={"count": n, "seed": seed, "min_scale": r.min_scale,
                                                                           "falloff": r.falloff})
    if gen == "frame":
        return dict(usage=r.usage, nbytes=FRAME_BYTES)
    if gen == "material_layers":  # two ivec4 an object (scene/material_layers.py)
        return dict(usage=r.usage, nbytes=32 * max(1, _scene_count(ev, "objects", name)))
    if getattr(r, "data", None) is not None:
        values = _buffer_data(ev, name, r)
        if values is None:
            return None
        return dict(usage=r.usage, nbytes=int(values.nbytes), generator="data", generator_args={"values": values})
    nbytes = _int_value(ev, r.size, name, "size", 4, 1 << 30, "buffer size must be 4 B .. 1 GiB", "bad-size")
    return None if nbytes is None else dict(usage=r.usage, nbytes=nbytes, carried=r.carried)


def _buffer_data(ev: Evaluator, name: str, r: Any) -> np.ndarray | None:
    """A data buffer's contents: inline numbers, or a .npy file in the folder of the file that names it."""
    loc = ev.loc("resources", name, "data")
    if isinstance(r.data, str):
        base = _data_folder(ev, loc)
        path = base / r.data
        if not path.resolve().is_relative_to(base.resolve()) or not is_file(path):
            ev.diags.error(loc, f"data file {r.data!r} must be a .npy file in {base}", "bad-data")
            return None
        try:
            if path.stat().st_size > MAX_BUFFER_BYTES + 1024:
                raise ValueError("larger than 1 GiB")
            raw = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            ev.diags.error(loc, f"cannot read {r.data!r} as .npy: {exc}", "bad-data")
            return None
    else:
        raw = np.asarray(r.data, dtype=np.float64)
    if raw.size == 0 or not np.issubdtype(raw.dtype, np.number) or not np.all(np.isfinite(raw)):
        ev.diags.error(loc, "data must be a non-empty array of finite numbers", "bad-data")
        return None
    values = np.ascontiguousarray(raw.reshape(-1).astype(r.dtype))
    if values.nbytes > MAX_BUFFER_BYTES:
        ev.diags.error(loc, f"data of {values.nbytes} bytes is more than {MAX_BUFFER_BYTES}", "bad-size")
        return None
    return values


def _resolve_size(ev: Evaluator, name: str, res: Any, out: tuple[int, int]) -> tuple[int, int] | None:
    if res.size is not None:
        w = ev.value(res.size[0], "resources", name, "size", 0, scene=True)
        h = ev.value(res.size[1], "resources", name, "size", 1, scene=True)
        where = ev.loc("resources", name, "size")
    else:
        scale = ev.value(res.scale if res.scale is not None else 1.0, "resources", name, "scale", scene=True)
        where = ev.loc("resources", name, "scale") if res.scale is not None else ev.loc("resources", name, key=True)
        if scale is None:
            return None
        if (isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) or scale <= 0
                or scale > MAX_TEXTURE_SIZE):
            ev.diags.error(where, f"scale must be a positive number up to {MAX_TEXTURE_SIZE}, got {scale!r}", "bad-size")
            return None
        w, h = max(1, round(out[0] * scale)), max(1, round(out[1] * scale))
    if w is None or h is None:
        return None
    for v in (w, h):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (isinstance(v, float) and not v.is_integer()):
            ev.diags.error(where, f"texture size must be whole numbers, got [{w}, {h}]", "bad-size")
            return None
    w, h = int(w), int(h)
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        made_of = ev.inputs(res.size or [], "resources", name, "size", scene=True)  # a scene-made size: from what
        ev.diags.error(where, f"texture size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE}" + (f" ({made_of})" if made_of else ""),
                       "bad-size")
        return None
    return (w, h)


def _int_value(ev: Evaluator, raw: Any, name: str, key: str, lo: int, hi: int, message: str, rule: str) -> int | None:
    """A resource's integer field, evaluated and range-checked; None (and a diagnostic) when it is not."""
    n = ev.value(raw, "resources", name, key)
    if n is None:
        return None
    if not isinstance(n, int) or isinstance(n, bool) or not lo <= n <= hi:
        ev.diags.error(ev.loc("resources", name, key), f"{message}, got {n!r}", rule)
        return None
    return n


def _sized_and_seeded(ev: Evaluator, name: str, r: Any, key: str, message: str) -> tuple[int, int] | None:
    """A generator's element count (``size`` or ``count``, 1..1024) and its seed, or None once reported."""
    n = _int_value(ev, getattr(r, key), name, key, 1, 1024, message, "bad-size")
    if n is None:
        return None
    seed = _int_value(ev, r.seed, name, "seed", 0, 2**63 - 1, "seed must be a non-negative integer", "invalid-value")
    return None if seed is None else (n, seed)
