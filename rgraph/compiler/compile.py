"""The compiler: a validated pipeline becomes an ordered, culled :class:`Plan`.

Modelled on Filament's FrameGraph: passes declare what they read and write;
every writer of a resource runs before its readers, writers of one resource
run in declaration order, and declaration order breaks the remaining ties.
Passes whose ``when:`` is false for the scene, or that feed no requested
output, are culled with a reason; resources only they touch are never
allocated. Barriers follow OpenGL's rules (only incoherent writes — image
stores and SSBO writes — need ``glMemoryBarrier``); lifetimes run from first
to last use, and transient textures of identical description with disjoint
lifetimes share one allocation — or touching ones, when a pass's output takes
the memory of a texture that pass reads last, only at each invocation's own
pixel (``local:`` samplers: in-place reuse).

No GL here: this module is pure and fully testable on any machine.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Iterator, Literal, Sequence

from ..core.errors import Diagnostic, Loc, PipelineError, RGraphError, ShaderError, UsageError
from ..lang.expr import Deferred, Expr, expressions_in, interpolation, is_interpolated, parse_expr, suggest
from ..core.formats import FORMATS
from ..lang.loader import LoadedPipeline
from ..lang.model import BARRIER_BITS, ComputePass, FullscreenPass, RasterPass
from ..lang.params import resolve_params
from ..scene.load import FEATURE_NAMES, Features
from ..lang.shaders import active_declarations, find_shader, preprocess

__all__ = [
    "compile_plan", "Plan", "PlannedPass", "PlannedResource", "Binding", "Attachment", "CulledPass", "Slot",
    "MAX_TEXTURE_SIZE", "DEFAULT_SIZE",
]

MAX_TEXTURE_SIZE = 16384
DEFAULT_SIZE = (1280, 720)
FULLSCREEN_VERTEX = "lib/fullscreen.vert"

# access kinds and the barrier bit a reader of that kind needs after an incoherent write
READ_ACCESS = {"sample", "image_read", "uniform", "storage_read", "color_load", "depth_load"}
WRITE_ACCESS = {"image_write", "storage_write", "color_write", "depth_write"}
INCOHERENT = {"image_write", "storage_write"}
BARRIER_FOR = {
    "sample": "texture_fetch",
    "image_read": "shader_image_access",
    "image_write": "shader_image_access",
    "uniform": "uniform",
    "storage_read": "shader_storage",
    "storage_write": "shader_storage",
    "color_load": "framebuffer",
    "color_write": "framebuffer",
    "depth_load": "framebuffer",
    "depth_write": "framebuffer",
    "readback": "texture_update",
}


@dataclass
class PlannedResource:
    """A resource as the executor will allocate it."""

    name: str
    kind: Literal["texture", "buffer"]
    loc: Loc
    format: str | None = None
    size: tuple[int, int] | None = None
    filter: str | None = None
    wrap: str | None = None
    usage: str | None = None
    nbytes: int = 0
    generator: str | None = None
    generator_args: dict[str, Any] = field(default_factory=dict)
    persistent: bool = False
    first: int = -1
    last: int = -1
    slot: int | None = None
    output: bool = False

    @property
    def is_attachment(self) -> bool:
        """A texture passes render or store into (not generated data): what attachment memory counts."""
        return self.kind == "texture" and self.generator is None

    @property
    def transient(self) -> bool:
        """May share memory: an output too (it lives to the read-back, so only earlier textures precede it)."""
        return self.is_attachment and not self.persistent

    def describe(self) -> str:
        if self.kind == "texture":
            assert self.size is not None
            return f"{self.format} {self.size[0]}x{self.size[1]}"
        return f"{self.usage} buffer {self.nbytes} B"


@dataclass
class Binding:
    """A descriptor: a sampler, image or block bound to a resource."""

    name: str
    resource: str
    access: str
    loc: Loc
    optional: bool = False
    filter: str | None = None
    wrap: str | None = None
    when: str | None = None
    local: bool = False  # a sampler read only at the invocation's own pixel


@dataclass
class Attachment:
    """A render target of a pass with its load/store ops (depth fields unused for colour)."""

    resource: str
    load: str
    store: str
    clear: tuple[float, ...]
    loc: Loc
    test: bool = False
    compare: str = "less"
    write: bool = True
    promoted: bool = False
    location: int = 0  # the fragment output it receives (kept when earlier attachments are dropped)


@dataclass
class PlannedPass:
    """A live pass, in execution order."""

    name: str
    kind: str
    decl_index: int
    loc: Loc
    shaders: dict[str, Path]
    shader_locs: dict[str, Loc]
    defines: dict[str, Any]
    uniforms: dict[str, Any]
    samplers: list[Binding]
    images: list[Binding]
    buffers: list[Binding]
    color: list[Attachment]
    depth: Attachment | None
    draw_materials: list[str] | None = None
    cull: str = "none"
    blend: str = "none"
    groups: tuple[int, int, int] | None = None
    local_size: tuple[int, int] = (8, 8)
    when: str | None = None
    declared_barriers: list[str] | None = None
    barriers: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    unbound: list[str] = field(default_factory=list)
    sources: dict[str, Any] = field(default_factory=dict)  # stage -> preprocessed ShaderSource (built once here)
    index: int = -1

    def accesses(self) -> Iterator[tuple[str, str]]:
        """(resource, access kind) for every use, attachments included."""
        for b in self.samplers + self.images + self.buffers:
            yield b.resource, b.access
        for a in self.color:
            if a.load == "load":
                yield a.resource, "color_load"
            yield a.resource, "color_write"
        if self.depth is not None:
            d = self.depth
            if d.load == "load" or (d.test and d.load != "clear"):
                yield d.resource, "depth_load"
            if d.write or d.load == "clear":
                yield d.resource, "depth_write"

    def reads(self) -> set[str]:
        return {r for r, a in self.accesses() if a in READ_ACCESS}

    def writes(self) -> set[str]:
        return {r for r, a in self.accesses() if a in WRITE_ACCESS}


@dataclass
class CulledPass:
    name: str
    reason: str
    loc: Loc


@dataclass
class Slot:
    """One physical texture shared by aliased resources."""

    index: int
    format: str
    size: tuple[int, int]
    nbytes: int
    resources: list[str]


@dataclass
class AOVOutput:
    name: str
    texture: str
    select: str
    channels: list[str]
    constant: float | None = None  # set when the producer is culled and the AOV declares a default


@dataclass
class Plan:
    """Everything the executor needs, and everything ``rgraph plan`` explains."""

    name: str
    path: str
    size: tuple[int, int]
    params: dict[str, Any]
    passes: list[PlannedPass]
    culled: list[CulledPass]
    resources: dict[str, PlannedResource]
    unallocated: dict[str, str]
    slots: list[Slot]
    color_output: str
    aovs: list[AOVOutput]
    final_barriers: list[str]
    warnings: list[Diagnostic]
    features: Features | None
    notes: list[str] = field(default_factory=list)
    # every declared attachment at its size, as an executor without culling or dropping would allocate
    declared_attachment_bytes: int = 0

    @property
    def memory_naive(self) -> int:
        return sum(r.nbytes for r in self.resources.values())

    @property
    def memory_aliased(self) -> int:
        return sum(s.nbytes for s in self.slots) + sum(
            r.nbytes for r in self.resources.values() if r.slot is None
        )

    @property
    def attachment_memory(self) -> tuple[int, int]:
        """Texture memory only, naive vs aliased (what aliasing can save)."""
        tex = [r for r in self.resources.values() if r.is_attachment]
        naive = sum(r.nbytes for r in tex)
        aliased = sum(s.nbytes for s in self.slots) + sum(r.nbytes for r in tex if r.slot is None)
        return naive, aliased

    @property
    def attachment_peak(self) -> tuple[int, int]:
        """(bytes, pass index) of the most attachment memory live at once, a pass's inputs and outputs
        counted together: sharing between disjoint lifetimes, however format-agnostic, cannot allocate
        less; only in-place reuse (see ``_in_place``) can."""
        return self._most_live(in_place=False)

    @property
    def attachment_floor(self) -> tuple[int, int]:
        """(bytes, pass index): the least attachment memory any allocator could give this graph — even
        one aliasing raw bytes across formats, as Vulkan or D3D12 heaps can and OpenGL cannot — namely
        the most live at once after every in-place reuse ``_in_place`` allows. In place needs a host of
        the same size and bytes per texel whatever its format (each invocation overwrites only bytes it
        has read); sharing between disjoint lifetimes needs nothing. Aliasing can save at most
        ``1 - floor / naive``; past that only a different graph saves more."""
        return self._most_live(in_place=True)

    def _most_live(self, *, in_place: bool) -> tuple[int, int]:
        tex = [r for r in self.resources.values() if r.is_attachment and r.first >= 0]
        best = (0, 0)
        for i in range(len(self.passes) + 1):
            live = sum(r.nbytes for r in tex if r.first <= i <= r.last)
            if in_place and i < len(self.passes):
                p = self.passes[i]
                hosts = {b.name: [d.name for d in tex if d.last == i and d.size == b.size and d.nbytes == b.nbytes
                                  and _in_place(p, d.name, b.name)] for b in tex if b.first == i}
                matched = _max_matching(hosts)
                live -= sum(self.resources[b].nbytes for b in matched)
            if live > best[0]:
                best = (live, i)
        return best

    def pass_named(self, name: str) -> PlannedPass:
        for p in self.passes:
            if p.name == name:
                return p
        raise KeyError(name)


class _SceneUnknown(Mapping[str, Any]):
    """The environment when no scene is given: scene names exist but cannot be read."""

    def __init__(self, base: dict[str, Any]) -> None:
        self.base = base

    def __getitem__(self, k: str) -> Any:
        if k in self.base:
            return self.base[k]
        if k in FEATURE_NAMES:
            raise Deferred(k)
        raise KeyError(k)

    def __contains__(self, k: object) -> bool:
        return k in self.base or k in FEATURE_NAMES

    def __iter__(self) -> Iterator[str]:
        return iter([*self.base, *FEATURE_NAMES])

    def __len__(self) -> int:
        return len(self.base) + len(FEATURE_NAMES)


class _Diags:
    def __init__(self) -> None:
        self.items: list[Diagnostic] = []

    def error(self, loc: Loc, msg: str, rule: str) -> None:
        self.items.append(Diagnostic(loc, "error", msg, rule))

    def warn(self, loc: Loc, msg: str, rule: str) -> None:
        self.items.append(Diagnostic(loc, "warning", msg, rule))

    def absorb(self, exc: RGraphError) -> None:
        self.items.extend(exc.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity == "error"]

    def raise_errors(self) -> None:
        if self.errors:
            raise PipelineError(sorted(self.items, key=_diag_key))


def _diag_key(d: Diagnostic) -> tuple[Any, ...]:
    return (d.loc.file, d.loc.line, d.loc.col, d.rule)


def _bytes(fmt: str, size: tuple[int, int]) -> int:
    return FORMATS[fmt].bytes_per_texel * size[0] * size[1]


# ------------------------------------------------------------------ helpers


class _Ctx:
    """Shared state while compiling one pipeline."""

    def __init__(self, lp: LoadedPipeline, env: Mapping[str, Any], diags: _Diags, known: set[str],
                 pass_env: Mapping[str, Any] | None = None) -> None:
        self.lp = lp
        self.env = env
        self.pass_env = pass_env if pass_env is not None else env
        self.diags = diags
        self.known = known

    def loc(self, *path: Any, key: bool = False) -> Loc:
        return self.lp.loc(*path, key=key)

    def value(self, raw: Any, *path: Any, scene: bool = False) -> Any:
        """Evaluate ``${...}`` in a value (recursively in lists); errors are recorded.

        With ``scene=True`` (pass defines and uniforms) the value may read scene features.
        """
        if isinstance(raw, list):
            return [self.value(v, *path, i, scene=scene) for i, v in enumerate(raw)]
        if not is_interpolated(raw):
            return raw
        loc = self.loc(*path)
        try:
            for e in expressions_in(raw, loc):
                e.check_names(self.known)
            return interpolation(raw, loc)(self.pass_env if scene else self.env)
        except Deferred as d:
            self.diags.error(loc, f"{d.name} cannot be used here: sizes, formats and defines must not depend on the scene", "scene-dependent")
        except RGraphError as exc:
            self.diags.absorb(exc)
        return None


def _resolve_size(c: _Ctx, name: str, res: Any, out: tuple[int, int]) -> tuple[int, int] | None:
    if res.size is not None:
        w = c.value(res.size[0], "resources", name, "size", 0)
        h = c.value(res.size[1], "resources", name, "size", 1)
        where = c.loc("resources", name, "size")
    else:
        scale = c.value(res.scale if res.scale is not None else 1.0, "resources", name, "scale")
        where = c.loc("resources", name, "scale") if res.scale is not None else c.loc("resources", name, key=True)
        if scale is None:
            return None
        if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not math.isfinite(scale) or scale <= 0:
            c.diags.error(where, f"scale must be a positive number, got {scale!r}", "bad-size")
            return None
        w, h = max(1, round(out[0] * scale)), max(1, round(out[1] * scale))
    if w is None or h is None:
        return None
    for v in (w, h):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (isinstance(v, float) and not v.is_integer()):
            c.diags.error(where, f"texture size must be whole numbers, got [{w}, {h}]", "bad-size")
            return None
    w, h = int(w), int(h)
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        c.diags.error(where, f"texture size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE}", "bad-size")
        return None
    return (w, h)


def _int_value(c: _Ctx, raw: Any, name: str, key: str, lo: int, hi: int, message: str, rule: str) -> int | None:
    """A resource's integer field, evaluated and range-checked; None (and a diagnostic) when it is not."""
    n = c.value(raw, "resources", name, key)
    if n is None:
        return None
    if not isinstance(n, int) or isinstance(n, bool) or not lo <= n <= hi:
        c.diags.error(c.loc("resources", name, key), f"{message}, got {n!r}", rule)
        return None
    return n


def _seed(c: _Ctx, raw: Any, name: str) -> int | None:
    return _int_value(c, raw, name, "seed", 0, 2**63 - 1, "seed must be a non-negative integer", "invalid-value")


def _resources(c: _Ctx, out: tuple[int, int]) -> dict[str, PlannedResource]:
    from ..scene.gpu_blocks import FRAME_BYTES

    res: dict[str, PlannedResource] = {}
    for name, r in c.lp.model.resources.items():
        loc = c.loc("resources", name, key=True)
        gen = getattr(r, "generator", None)
        pr = PlannedResource(name, r.type, loc, generator=gen)
        if r.type == "texture":
            if gen == "noise":
                n = _int_value(c, r.size, name, "size", 1, 1024, "noise size must be an integer in 1..1024", "bad-size")
                if n is None:
                    continue
                pr.format, pr.size, pr.filter, pr.wrap = r.format, (n, n), r.filter, r.wrap
                seed = _seed(c, r.seed, name)
                if seed is None:
                    continue
                pr.generator_args = {"size": n, "seed": seed, "mode": r.mode}
            else:
                fmt = c.value(r.format, "resources", name, "format")
                if fmt is None:
                    continue
                if fmt not in FORMATS:
                    c.diags.error(c.loc("resources", name, "format"),
                                  f"unknown format {fmt!r}{suggest(str(fmt), FORMATS)}", "bad-enum")
                    continue
                size = _resolve_size(c, name, r, out)
                if size is None:
                    continue
                info = FORMATS[fmt]
                pr.format, pr.size, pr.wrap = fmt, size, r.wrap
                pr.filter = r.filter or ("linear" if info.kind in ("float", "unorm") else "nearest")
                pr.persistent = r.persistent
            pr.nbytes = _bytes(pr.format, pr.size)  # type: ignore[arg-type]
        else:
            pr.usage = r.usage
            if gen == "ssao_kernel":
                n = _int_value(c, r.count, name, "count", 1, 1024, "kernel count must be an integer in 1..1024", "bad-size")
                if n is None:
                    continue
                seed = _seed(c, r.seed, name)
                if seed is None:
                    continue
                pr.generator_args = {"count": n, "seed": seed, "min_scale": r.min_scale}
                pr.nbytes = 16 * n
            elif gen == "frame":
                pr.nbytes = FRAME_BYTES
            else:
                n = _int_value(c, r.size, name, "size", 4, 1 << 30, "buffer size must be 4 B .. 1 GiB", "bad-size")
                if n is None:
                    continue
                pr.nbytes = n
        res[name] = pr
    return res


def _check_ref(c: _Ctx, resources: dict[str, PlannedResource], name: str, loc: Loc, want: str) -> bool:
    if name not in resources:
        if name in c.lp.model.resources:
            return False  # declared but invalid: already reported
        c.diags.error(loc, f"unknown resource {name!r}{suggest(name, c.lp.model.resources)}", "unknown-resource")
        return False
    r = resources[name]
    if r.kind != want:
        c.diags.error(loc, f"{name!r} is a {r.kind}, used here as a {want}", "kind-mismatch")
        return False
    return True


def _pass_info(c: _Ctx, index: int, name: str, p: Any, resources: dict[str, PlannedResource]) -> PlannedPass | None:
    P = ("passes", name)
    ploc = c.loc(*P, key=True)
    before = len(c.diags.errors)
    shaders: dict[str, Path] = {}
    shader_locs: dict[str, Loc] = {}
    stages = {"raster": ("vertex", "fragment"), "fullscreen": ("vertex", "fragment"), "compute": ("compute",)}[p.kind]
    for stage in stages:
        ref = getattr(p, stage)
        if ref is None and p.kind == "fullscreen" and stage == "vertex":
            ref = FULLSCREEN_VERTEX
            sloc = c.loc(*P, "fragment")
        elif ref is None:
            continue
        else:
            sloc = c.loc(*P, stage)
        try:
            shaders[stage] = find_shader(ref, c.lp.shader_roots(sloc.file), sloc)
            shader_locs[stage] = sloc
        except ShaderError as exc:
            c.diags.absorb(exc)

    defines = {k: c.value(v, *P, "defines", k, scene=True) for k, v in p.defines.items()}
    uniforms = {k: c.value(v, *P, "uniforms", k, scene=True) for k, v in p.uniforms.items()}

    samplers: list[Binding] = []
    for sname, b in p.samplers.items():
        loc = c.loc(*P, "samplers", sname)
        # the texture may be chosen by a parameter: u_position: "${'depth' if ... else 'gbuf_position'}"
        texture = c.value(b.texture, *P, "samplers", sname)
        if texture is not None and _check_ref(c, resources, texture, loc, "texture"):
            r = resources[texture]
            info = FORMATS[r.format]  # type: ignore[index]
            filt = b.filter or r.filter
            if info.is_integer and filt == "linear":
                c.diags.error(loc, f"integer texture {texture!r} ({r.format}) cannot be sampled with a linear filter", "integer-filter")
            samplers.append(Binding(sname, texture, "sample", loc, b.optional, filt, b.wrap or r.wrap, b.when, b.local))
    images: list[Binding] = []
    for iname, b in p.images.items():
        loc = c.loc(*P, "images", iname)
        if _check_ref(c, resources, b.image, loc, "texture"):
            r = resources[b.image]
            if FORMATS[r.format].image_qualifier is None:  # type: ignore[index]
                c.diags.error(loc, f"{b.image!r} ({r.format}) cannot be used as an image (load/store)", "image-format")
            if b.access in ("read", "read_write"):
                images.append(Binding(iname, b.image, "image_read", loc))
            if b.access in ("write", "read_write"):
                images.append(Binding(iname, b.image, "image_write", loc))
    buffers: list[Binding] = []
    for bname, b in p.buffers.items():
        loc = c.loc(*P, "buffers", bname)
        if _check_ref(c, resources, b.buffer, loc, "buffer"):
            r = resources[b.buffer]
            if r.usage == "uniform":
                if b.access != "read":
                    c.diags.error(loc, f"uniform buffer {b.buffer!r} cannot be written; declare it with usage: storage", "buffer-usage")
                buffers.append(Binding(bname, b.buffer, "uniform", loc, b.optional))
            else:
                if b.access in ("read", "read_write"):
                    buffers.append(Binding(bname, b.buffer, "storage_read", loc, b.optional))
                if b.access in ("write", "read_write"):
                    buffers.append(Binding(bname, b.buffer, "storage_write", loc, b.optional))
                if r.generator is not None and b.access != "read":
                    c.diags.error(loc, f"generated buffer {b.buffer!r} is read-only", "buffer-usage")

    color: list[Attachment] = []
    depth: Attachment | None = None
    if p.kind in ("raster", "fullscreen"):
        for i, t in enumerate(p.color):
            loc = c.loc(*P, "color", i, "target")
            if _check_ref(c, resources, t.target, loc, "texture"):
                r = resources[t.target]
                if FORMATS[r.format].is_depth:  # type: ignore[index]
                    c.diags.error(loc, f"depth texture {t.target!r} ({r.format}) used as a colour attachment", "depth-as-color")
                elif r.generator is not None:
                    c.diags.error(loc, f"generated texture {t.target!r} cannot be rendered to", "kind-mismatch")
                color.append(Attachment(t.target, t.load, t.store, tuple(t.clear), loc, location=i))
        if p.depth is not None:
            d = p.depth
            loc = c.loc(*P, "depth", "target")
            if _check_ref(c, resources, d.target, loc, "texture"):
                r = resources[d.target]
                if not FORMATS[r.format].is_depth:  # type: ignore[index]
                    c.diags.error(loc, f"colour texture {d.target!r} ({r.format}) used as the depth attachment", "color-as-depth")
                depth = Attachment(d.target, d.load, d.store, (d.clear,), loc, d.test, d.compare, d.write)
        seen: dict[str, Loc] = {}
        for a in [*color, *([depth] if depth else [])]:
            if a.resource in seen:
                c.diags.error(a.loc, f"{a.resource!r} is attached twice to pass {name!r}", "duplicate-attachment")
            seen[a.resource] = a.loc
        sizes = [(a, resources[a.resource].size) for a in [*color, *([depth] if depth else [])] if a.resource in resources]
        for a, s in sizes[1:]:
            if s != sizes[0][1]:
                first = sizes[0]
                c.diags.error(a.loc, f"attachment {a.resource!r} is {s[0]}x{s[1]} but {first[0].resource!r} is "  # type: ignore[index]
                              f"{first[1][0]}x{first[1][1]}; attachments of one pass must match", "size-mismatch")  # type: ignore[index]
        if not p.color and p.depth is None:
            c.diags.error(ploc, f"pass {name!r} has no colour or depth attachment", "no-attachments")
        written = {a.resource for a in color} | ({depth.resource} if depth and (depth.write or depth.load == "clear") else set())
        for b in samplers + [i for i in images if i.access == "image_read"]:
            if b.resource in written:
                c.diags.error(b.loc, f"pass {name!r} samples {b.resource!r} while rendering to it (feedback loop)", "feedback-loop")

    groups = None
    local = (8, 8)
    if p.kind == "compute":
        local = tuple(p.dispatch.local_size)  # type: ignore[assignment]
        if p.dispatch.over is not None:
            loc = c.loc(*P, "dispatch", "over")
            if _check_ref(c, resources, p.dispatch.over, loc, "texture"):
                w, h = resources[p.dispatch.over].size  # type: ignore[misc]
                groups = (math.ceil(w / local[0]), math.ceil(h / local[1]), 1)
        else:
            g = [c.value(v, *P, "dispatch", "groups", i) for i, v in enumerate(p.dispatch.groups)]
            if all(isinstance(v, int) and 1 <= v <= 65535 for v in g):
                groups = tuple(g)  # type: ignore[assignment]
            elif None not in g:
                c.diags.error(c.loc(*P, "dispatch", "groups"), f"dispatch groups must be integers in 1..65535, got {g}", "bad-size")
        if not images and not [b for b in buffers if b.access == "storage_write"]:
            c.diags.error(ploc, f"compute pass {name!r} writes nothing (no image or storage buffer with write access)", "no-attachments")
        defines.setdefault("LOCAL_SIZE_X", local[0])
        defines.setdefault("LOCAL_SIZE_Y", local[1])

    if len(c.diags.errors) > before:
        return None
    return PlannedPass(
        name=name, kind=p.kind, decl_index=index, loc=ploc, shaders=shaders, shader_locs=shader_locs,
        defines=defines, uniforms=uniforms, samplers=samplers, images=images, buffers=buffers,
        color=color, depth=depth,
        draw_materials=(p.draw.materials if isinstance(p, RasterPass) else None),
        cull=(p.cull if isinstance(p, RasterPass) else "none"),
        blend=(p.blend if not isinstance(p, ComputePass) else "none"),
        groups=groups, local_size=local, when=p.when,
        declared_barriers=list(p.barriers) if p.barriers is not None else None,
    )


def _order(passes: list[PlannedPass], diags: _Diags) -> list[PlannedPass] | None:
    """Stable topological order over resource versions.

    Writers of one resource run in declaration order, each making a new version; a resource with
    one writer is read after it wherever its readers are declared. When a resource has several
    writers, a reader sees the newest version it can without a cycle: the last writer that does not
    itself depend on the reader (so a pass may read the lit image that a later pass adds to), and the
    next writer waits for the reader (write after read). Declaration order breaks the remaining ties.
    """
    writers: dict[str, list[PlannedPass]] = {}
    for p in passes:
        for r in sorted(p.writes()):
            writers.setdefault(r, []).append(p)
    edges: dict[str, set[str]] = {p.name: set() for p in passes}
    reason: dict[tuple[str, str], str] = {}

    def edge(a: PlannedPass, b: PlannedPass, why: str) -> None:
        if a is not b and b.name not in edges[a.name]:
            edges[a.name].add(b.name)
            reason[(a.name, b.name)] = why

    def reachable(start: str) -> set[str]:
        seen: set[str] = set()
        todo = [start]
        while todo:
            for m in edges[todo.pop()]:
                if m not in seen:
                    seen.add(m)
                    todo.append(m)
        return seen

    for r, ws in writers.items():
        for a, b in zip(ws, ws[1:]):
            edge(a, b, f"{b.name} writes {r!r} after {a.name}")
    ambiguous: list[tuple[PlannedPass, str]] = []
    for p in passes:
        for r in sorted(p.reads() - p.writes()):
            ws = [w for w in writers.get(r, []) if w is not p]
            if len(ws) == 1:
                edge(ws[0], p, f"{p.name} reads {r!r} written by {ws[0].name}")
            elif ws:
                ambiguous.append((p, r))
    for p, r in ambiguous:
        ws = writers[r]
        after = reachable(p.name)
        k = 0
        while k < len(ws) and ws[k].name not in after:
            k += 1
        if k == 0:
            diags.error(p.loc, f"pass {p.name!r} reads {r!r} but every writer of it depends on {p.name!r}", "read-before-write")
            continue
        edge(ws[k - 1], p, f"{p.name} reads {r!r} written by {ws[k - 1].name}")
        if k < len(ws):
            edge(p, ws[k], f"{ws[k].name} overwrites {r!r} after {p.name} reads it")
    if diags.errors:
        return None
    indeg = {p.name: 0 for p in passes}
    for a, bs in edges.items():
        for b in bs:
            indeg[b] += 1
    by_name = {p.name: p for p in passes}
    heap = [(p.decl_index, p.name) for p in passes if indeg[p.name] == 0]
    heapq.heapify(heap)
    out: list[PlannedPass] = []
    while heap:
        _, n = heapq.heappop(heap)
        out.append(by_name[n])
        for b in edges[n]:
            indeg[b] -= 1
            if indeg[b] == 0:
                heapq.heappush(heap, (by_name[b].decl_index, b))
    if len(out) == len(passes):
        return out
    left = {n for n, d in indeg.items() if d > 0}
    cycle = _find_cycle(left, edges, by_name)
    desc = " -> ".join(cycle)
    why = "; ".join(reason[(a, b)] for a, b in zip(cycle, cycle[1:]))
    diags.error(by_name[cycle[0]].loc, f"cycle: {desc} ({why})", "cycle")
    return None


def _find_cycle(left: set[str], edges: dict[str, set[str]], by_name: dict[str, PlannedPass]) -> list[str]:
    start = min(left, key=lambda n: by_name[n].decl_index)
    path: list[str] = []
    on: set[str] = set()

    def dfs(n: str) -> list[str] | None:
        path.append(n)
        on.add(n)
        for m in sorted((m for m in edges[n] if m in left), key=lambda m: by_name[m].decl_index):
            if m in on:
                return path[path.index(m):] + [m]
            found = dfs(m)
            if found:
                return found
        path.pop()
        on.discard(n)
        return None

    return dfs(start) or [start, start]


def _barriers(order: list[PlannedPass], outputs: Iterable[str]) -> list[str]:
    """Assign each pass the glMemoryBarrier bits it needs; return the bits needed before readback."""
    dirty: dict[str, set[str]] = {}  # resource -> bits issued since its last incoherent write
    for p in order:
        need: set[str] = set()
        for r, acc in p.accesses():
            if r in dirty and BARRIER_FOR[acc] not in dirty[r]:
                need.add(BARRIER_FOR[acc])
        for r in dirty:
            dirty[r] |= need
        p.barriers = sorted(need)
        for r, acc in p.accesses():
            if acc in INCOHERENT:
                dirty[r] = set()
    final = {BARRIER_FOR["readback"] for r in outputs if r in dirty and "texture_update" not in dirty[r]}
    return sorted(final)


def _aliasing(order: list[PlannedPass], resources: dict[str, PlannedResource]) -> list[Slot]:
    n = len(order)
    for i, p in enumerate(order):
        for r, _ in p.accesses():
            pr = resources[r]
            pr.first = i if pr.first < 0 else min(pr.first, i)
            pr.last = max(pr.last, i)
    for pr in resources.values():
        if pr.generator is not None or pr.persistent:
            pr.first, pr.last = 0, max(pr.last, n - 1)
        if pr.output:
            pr.last = n  # read back after the last pass
    slots: list[Slot] = []
    slot_last: list[int] = []
    for pr in sorted((r for r in resources.values() if r.transient and r.first >= 0), key=lambda r: (r.first, r.name)):
        fits = [s for s in slots if s.format == pr.format and s.size == pr.size]
        free = [s for s in fits if slot_last[s.index] < pr.first]
        # else a texture whose last reader is the pass that first writes this one, when that is safe
        free = free or [s for s in fits if slot_last[s.index] == pr.first
                        and _in_place(order[pr.first], s.resources[-1], pr.name)]
        if free:
            s = free[0]
            s.resources.append(pr.name)
            slot_last[s.index] = pr.last
            pr.slot = s.index
        else:
            pr.slot = len(slots)
            slots.append(Slot(len(slots), pr.format, pr.size, pr.nbytes, [pr.name]))  # type: ignore[arg-type]
            slot_last.append(pr.last)
    return slots


def _max_matching(candidates: dict[str, list[str]]) -> dict[str, str]:
    """A largest pairing of keys with distinct candidates (augmenting paths): the most outputs of one
    pass that can each take a different dying input's memory."""
    owner: dict[str, str] = {}

    def place(key: str, seen: set[str]) -> bool:
        for c in candidates[key]:
            if c not in seen:
                seen.add(c)
                if c not in owner or place(owner[c], seen):
                    owner[c] = key
                    return True
        return False

    for key in candidates:
        place(key, set())
    return {key: c for c, key in owner.items()}


def _in_place(p: PlannedPass, dying: str, born: str) -> bool:
    """May ``born``, first written by ``p``, take the memory of ``dying``, last used by ``p``?

    Only when ``p`` reads ``dying`` through ``local:`` samplers alone (each invocation at its own pixel,
    before it writes its own pixel of ``born``) and writes ``born`` without loading, clearing or reading
    it: then no texel is read after it was overwritten — the one case OpenGL defines for a texture both
    sampled and rendered to in a pass (a fetch by the fragment that writes the same texel).
    """
    dying_uses = [b for b in p.samplers + p.images if b.resource == dying]
    if not dying_uses or not all(b.access == "sample" and b.local for b in dying_uses):
        return False
    if any(a.resource == dying for a in p.color) or (p.depth is not None and p.depth.resource in (dying, born)):
        return False
    if any(b.resource == born for b in p.samplers) or any(b.resource == born and b.access != "image_write" for b in p.images):
        return False
    return all(a.load == "dont_care" for a in p.color if a.resource == born)


# ------------------------------------------------------------------- compile


def compile_plan(
    lp: LoadedPipeline,
    *,
    overrides: Sequence[str] = (),
    features: Features | None = None,
    size: tuple[int, int] = DEFAULT_SIZE,
    aovs: Sequence[str] | Literal["all"] = (),
    lint: bool = False,
) -> Plan:
    """Compile a loaded pipeline for one scene, size and set of requested AOVs.

    With ``lint=True`` every AOV is requested, scene-dependent ``when:``
    conditions are assumed true, and the extra checks of ``rgraph lint``
    (declared barriers, depth setups, unused declarations) run; findings that
    are not errors come back in ``plan.warnings``.
    """
    w, h = size
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("--size", 1, 1), f"output size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE}", "bad-size")
    model = lp.model
    diags = _Diags()
    params = resolve_params(model.params, list(overrides), lambda n: lp.loc("params", n, key=True), lp.loc("params", key=True) if "params" in lp.tree else lp.tree.loc)
    base_env: dict[str, Any] = dict(params)
    base_env["output.width"], base_env["output.height"] = w, h
    env: Mapping[str, Any] = {**base_env, **features.env()} if features is not None else _SceneUnknown(base_env)
    known = set(base_env) | set(FEATURE_NAMES)
    # pass defines and uniforms may depend on the scene; without one, assume every feature is present
    from ..scene.load import MATERIAL_IDS

    assumed = features or Features(frozenset(MATERIAL_IDS), 1, 1, 1, 1, 1, 1, 1, 1)
    c = _Ctx(lp, base_env, diags, known, {**base_env, **assumed.env()})

    resources = _resources(c, size)
    infos: list[PlannedPass] = []
    whens: dict[str, Expr] = {}
    for i, (name, p) in enumerate(model.passes.items()):
        if p.when is not None:
            try:
                e = parse_expr(p.when, lp.loc("passes", name, "when"))
                e.check_names(known)
                whens[name] = e
            except RGraphError as exc:
                diags.absorb(exc)
        info = _pass_info(c, i, name, p, resources)
        if info is not None:
            infos.append(info)

    # outputs
    out_loc = lp.loc("outputs", "color")
    color_out = model.outputs.color
    _check_ref(c, resources, color_out, out_loc, "texture")
    aov_list: list[AOVOutput] = []
    requested: list[str]
    if lint or aovs == "all":
        requested = list(model.outputs.aovs)
    else:
        requested = list(dict.fromkeys(aovs))
        for a in requested:
            if a not in model.outputs.aovs:
                raise UsageError.at(Loc("--aov", 1, 1), f"pipeline {lp.display} has no AOV {a!r}{suggest(a, model.outputs.aovs)}; "
                                    f"it has: {', '.join(model.outputs.aovs) or 'none'}", "unknown-aov")
    for a in requested:
        spec = model.outputs.aovs[a]
        loc = lp.loc("outputs", "aovs", a, "texture")
        if _check_ref(c, resources, spec.texture, loc, "texture"):
            comps = FORMATS[resources[spec.texture].format].components  # type: ignore[index]
            bad = [ch for ch in spec.select if "rgba".index(ch) >= comps]
            if bad:
                diags.error(lp.loc("outputs", "aovs", a, "select"),
                            f"AOV {a!r} selects {spec.select!r} but {spec.texture!r} has {comps} component(s)", "aov-components")
            chans = spec.channels or (["R", "G", "B", "A"][: len(spec.select)] if len(spec.select) > 1 else [""])
            aov_list.append(AOVOutput(a, spec.texture, spec.select, chans))
    diags.raise_errors()

    # when-culling
    culled: list[CulledPass] = []
    live: list[PlannedPass] = []
    for p in infos:
        e = whens.get(p.name)
        if e is None:
            live.append(p)
            continue
        try:
            val = e.evaluate(env)
        except Deferred:
            p.notes.append(f"when `{p.when}` depends on the scene (no scene given): kept")
            live.append(p)
            continue
        except RGraphError as exc:
            diags.absorb(exc)
            continue
        if val:
            live.append(p)
        else:
            vals = ", ".join(f"{n} = {_show(env, n)}" for n, _ in dict.fromkeys(e.names) if n in env)
            culled.append(CulledPass(p.name, f"when `{p.when}` is false ({vals})" if vals else f"when `{p.when}` is false", p.loc))
    # conditional descriptors: a sampler whose when: is false is left unbound before the graph is built
    for p in live:
        for b in list(p.samplers):
            if b.when is None:
                continue
            try:
                e = parse_expr(b.when, lp.loc("passes", p.name, "samplers", b.name, "when"))
                e.check_names(known)
                keep_it = e.evaluate(env)
            except Deferred:
                continue
            except RGraphError as exc:
                diags.absorb(exc)
                continue
            if not keep_it:
                p.samplers.remove(b)
                p.unbound.append(b.name)
                p.notes.append(f"{b.name}: when `{b.when}` is false, left unbound (HAS_{b.name.upper()} undefined)")
    diags.raise_errors()
    culled_reason = {cp.name: cp.reason for cp in culled}

    order = _order(live, diags)
    diags.raise_errors()
    assert order is not None

    # output-driven culling, walking back from what was asked for
    needed = {color_out, *(a.texture for a in aov_list)}
    keep: set[str] = set()
    for p in reversed(order):
        if p.writes() & needed:
            keep.add(p.name)
            needed |= p.reads()
    final: list[PlannedPass] = []
    for p in order:
        if p.name in keep:
            final.append(p)
        else:
            culled.append(CulledPass(p.name, "contributes to no requested output", p.loc))
    # inputs whose producers are gone: unbind optional ones, promote loads to clears, or fail
    all_writers: dict[str, list[PlannedPass]] = {}
    for p in infos:
        for r in p.writes():
            all_writers.setdefault(r, []).append(p)
    live_names = {p.name for p in live}
    for p in final:
        for b in list(p.samplers) + list(p.buffers) + [i for i in p.images if i.access == "image_read"]:
            if b.access not in READ_ACCESS or resources[b.resource].generator is not None or resources[b.resource].persistent:
                continue
            ws = all_writers.get(b.resource, [])
            if any(w.name in live_names for w in ws if w is not p):
                continue
            if not ws or all(w is p for w in ws):
                diags.error(b.loc, f"pass {p.name!r} reads {b.resource!r} but no pass writes it", "read-before-write")
            elif b.optional:
                (p.samplers if b in p.samplers else p.buffers).remove(b)
                p.unbound.append(b.name)
                p.notes.append(f"{b.name}: producer of {b.resource!r} culled, left unbound (HAS_{b.name.upper()} undefined)")
            else:
                why = "; ".join(f"{w.name}: {culled_reason.get(w.name, 'culled')}" for w in ws)
                diags.error(b.loc, f"pass {p.name!r} needs {b.resource!r} but every writer of it is culled ({why}); "
                                   f"mark the input optional or change the conditions", "missing-producer")
        for a in [*p.color, *([p.depth] if p.depth else [])]:
            reads_old = a.load == "load" or (a is p.depth and a.test and a.load == "dont_care")
            if not reads_old or resources[a.resource].persistent:
                continue
            # a pass that also writes the attachment sees the writers declared before it (they run first);
            # a read-only depth attachment sees every writer, like a sampled texture
            writes_it = a.resource in p.writes()
            earlier = [w for w in all_writers.get(a.resource, [])
                       if w is not p and (w.decl_index < p.decl_index or not writes_it)]
            if any(w.name in live_names for w in earlier):
                continue
            is_depth = a is p.depth
            if not earlier:
                if is_depth and a.load == "load":
                    diags.error(a.loc, f"pass {p.name!r} loads depth {a.resource!r} but no earlier pass writes it", "depth-load-unwritten")
                elif is_depth:
                    diags.error(a.loc, f"pass {p.name!r} tests against depth {a.resource!r} without writing it, and no earlier pass writes it",
                                "depth-test-unwritten")
                else:
                    diags.error(a.loc, f"pass {p.name!r} loads {a.resource!r} but no earlier pass writes it", "read-before-write")
            else:
                # do what the culled first writer did: clear, or leave undefined (dont_care)
                first = next((b for b in earlier[0].color + ([earlier[0].depth] if earlier[0].depth else [])
                              if b.resource == a.resource), None)
                a.load = first.load if first is not None and first.load in ("clear", "dont_care") else "clear"
                a.promoted = True
                p.notes.append(f"load of {a.resource!r} becomes {a.load}: its earlier writers ({', '.join(w.name for w in earlier)}) are culled")

    if not any(color_out in p.writes() for p in final):
        diags.error(out_loc, f"no live pass writes the output {color_out!r}", "missing-producer")
    for a in aov_list:
        if not any(a.texture in p.writes() for p in final) and resources[a.texture].generator is None:
            default = model.outputs.aovs[a.name].default
            if default is not None:
                a.constant = float(default)
                continue
            diags.error(lp.loc("outputs", "aovs", a.name, "texture"), f"no live pass writes {a.texture!r} for AOV {a.name!r}", "missing-producer")
    diags.raise_errors()

    dropped = _drop_unread_attachments(final, {color_out, *(a.texture for a in aov_list)})
    # what is read back must be defined everywhere: a raster pass leaves pixels it does not cover as they were
    readback = {color_out, *(a.texture for a in aov_list if a.constant is None)}
    for p in final:
        if p.kind != "raster":
            continue
        for a in p.color:
            if a.load == "dont_care" and a.resource in readback:
                a.load = "clear"
                p.notes.append(f"{a.resource!r} is read back: its dont_care load becomes a clear")
    for i, p in enumerate(final):
        p.index = i
        _add_has_defines(p, resources)

    # store: dont_care followed by a read is a lost result
    for i, p in enumerate(final):
        for a in [*p.color, *([p.depth] if p.depth else [])]:
            if a.store != "dont_care":
                continue
            later = [q for q in final[i + 1:] if a.resource in q.reads()]
            if later or a.resource in needed and a.resource in {color_out, *(x.texture for x in aov_list)}:
                who = later[0].name if later else "the output"
                diags.error(a.loc, f"{a.resource!r} is stored with dont_care but {who} reads it", "store-discarded")
    diags.raise_errors()

    outputs = {color_out, *(a.texture for a in aov_list if a.constant is None)}
    used = {r for p in final for r, _ in p.accesses()} | outputs
    live_res = {n: r for n, r in resources.items() if n in used}
    for n in outputs:
        live_res[n].output = True
    unallocated = {}
    for n in resources:
        if n in dropped and n not in used:
            unallocated[n] = f"dropped from {', '.join(dropped[n])}: nothing reads it"
        elif n not in used:
            users = [p.name for p in infos if n in {r for r, _ in p.accesses()}]
            unallocated[n] = f"used only by culled passes ({', '.join(users)})" if users else "not used by any pass"
    final_barriers = _barriers(final, outputs)
    slots = _aliasing(final, live_res)

    warnings: list[Diagnostic] = []
    if lint:
        _lint_checks(lp, model, final, infos, resources, params, diags)
        warnings = [d for d in diags.items if d.severity != "error"]
        diags.raise_errors()
    for p in final:
        _check_shader_bindings(lp, p, resources, diags)
    diags.raise_errors()
    warnings = sorted({(d.loc, d.rule, d.message): d for d in warnings + [d for d in diags.items if d.severity != "error"]}.values(), key=_diag_key)

    return Plan(
        name=model.name or lp.path.stem, path=lp.display, size=size, params=params, passes=final, culled=culled,
        resources=live_res, unallocated=unallocated, slots=slots, color_output=color_out, aovs=aov_list,
        final_barriers=final_barriers, warnings=warnings, features=features,
        declared_attachment_bytes=sum(r.nbytes for r in resources.values() if r.is_attachment),
    )


def _show(env: Mapping[str, Any], n: str) -> str:
    v = env[n]
    if isinstance(v, list):
        return "{" + ", ".join(map(str, v)) + "}"
    return repr(v) if isinstance(v, str) else str(v)


def _drop_unread_attachments(final: list[PlannedPass], outputs: set[str]) -> dict[str, list[str]]:
    """A pass's colour attachments that no later pass reads and no output needs are dropped.

    The shader's writes to those locations go nowhere (the executor points their draw buffers at
    GL_NONE, and the others keep their locations), and the texture is never allocated: that is how an
    optional G-buffer channel (SSR's reflectivity, the emissive target) costs nothing in a pipeline or
    scene that never reads it.
    """
    read_later: set[str] = set(outputs)
    dropped: dict[str, list[str]] = {}
    for p in reversed(final):
        keep = []
        for a in p.color:
            if a.resource in read_later or any(b.resource == a.resource for b in p.samplers + p.images):
                keep.append(a)
                continue
            p.notes.append(f"attachment {a.resource!r} dropped: nothing reads it")
            dropped.setdefault(a.resource, []).insert(0, p.name)
        p.color = keep
        read_later |= p.reads()
    return dropped


def global_defines() -> dict[str, Any]:
    """Defines every shader gets, so GLSL and Python share one source of truth."""
    from ..scene.gpu_blocks import MAX_LIGHTS, TEXTURE_FLAGS
    from ..scene.load import MATERIAL_IDS

    out: dict[str, Any] = {"RGRAPH": 1, "MAX_LIGHTS": MAX_LIGHTS}
    out.update({f"MATERIAL_{k.upper()}": v for k, v in MATERIAL_IDS.items()})
    out.update({f"TEX_{k.upper()}": v for k, v in TEXTURE_FLAGS.items()})
    return out


def _add_has_defines(p: PlannedPass, resources: dict[str, PlannedResource]) -> None:
    """Defines that let shaders adapt to their bindings: ``HAS_<BINDING>`` for every bound input,
    ``<SAMPLER>_COMPONENTS`` from each sampled texture's format (and ``<SAMPLER>_IS_DEPTH`` for a depth
    texture), ``OUT<i>_COMPONENTS`` for each colour attachment (so one G-buffer shader can write, and
    its readers read, a packed target or the depth buffer itself)."""
    for b in p.samplers + p.buffers:
        p.defines.setdefault(f"HAS_{b.name.upper()}", 1)
    for b in p.samplers:
        fmt = resources[b.resource].format
        if fmt is not None:
            p.defines.setdefault(f"{b.name.upper()}_COMPONENTS", FORMATS[fmt].components)
            if FORMATS[fmt].is_depth:
                p.defines.setdefault(f"{b.name.upper()}_IS_DEPTH", 1)
    for a in p.color:
        fmt = resources[a.resource].format
        if fmt is not None:
            p.defines.setdefault(f"OUT{a.location}_COMPONENTS", FORMATS[fmt].components)
    for k, v in global_defines().items():
        p.defines.setdefault(k, v)


def _check_shader_bindings(lp: LoadedPipeline, p: PlannedPass, resources: dict[str, PlannedResource], diags: _Diags) -> None:
    """Compare declared samplers/images with the shader source: types, unbound and unused names."""
    decls: dict[str, str] = {}
    for stage, path in p.shaders.items():
        try:
            src = preprocess(path, lp.shader_roots(p.shader_locs[stage].file), p.defines, p.shader_locs[stage])
        except ShaderError as exc:
            diags.absorb(exc)
            return
        p.sources[stage] = src
        decls.update(active_declarations(src.text))
    for b in p.samplers:
        t = decls.get(b.name)
        if t is None:
            diags.warn(b.loc, f"sampler {b.name!r} is not declared in the shaders of pass {p.name!r}", "unused-binding")
            continue
        info = FORMATS[resources[b.resource].format]  # type: ignore[index]
        prefix = t[0] if t[0] in "iu" else ""
        if prefix != info.glsl_sampler_prefix:
            want = f"{info.glsl_sampler_prefix}sampler2D"
            diags.error(b.loc, f"{b.resource!r} is {info.name} ({info.kind}) but {b.name!r} is declared {t}; use {want}", "sampler-type")
    bound = {b.name for b in p.samplers + p.images} | set(p.unbound)
    for name, t in decls.items():
        if name in bound or (p.kind == "raster" and name.startswith("u_tex_")):
            continue  # u_tex_* are the material textures the executor binds for scene draws
        kind = "image" if "image" in t else "sampler"
        diags.error(p.loc, f"{kind} {name!r} ({t}) in the shaders of pass {p.name!r} is not bound to any resource", "unbound-sampler")


def _lint_checks(lp: LoadedPipeline, model: Any, final: list[PlannedPass], infos: list[PlannedPass],
                 resources: dict[str, PlannedResource], params: dict[str, Any], diags: _Diags) -> None:
    for p in final:
        declared = p.declared_barriers
        if declared is None and not model.strict_barriers:
            continue
        need = set(p.barriers)
        have = set(declared or [])
        where = lp.loc("passes", p.name, "barriers") if declared is not None else p.loc
        for b in sorted(need - have):
            diags.error(where, f"pass {p.name!r} needs a {b} barrier (after {_writer_of(final, p, b)})", "missing-barrier")
        for b in sorted(have - need):
            diags.warn(where, f"pass {p.name!r} declares a {b} barrier that nothing requires", "redundant-barrier")
    for p in final:
        d = p.depth
        if d is None:
            continue
        if d.load == "clear" and not d.test and not d.write:
            later = [q for q in final[p.index + 1:] if d.resource in q.reads()]
            if not later:
                diags.warn(d.loc, f"depth {d.resource!r} is cleared but never tested or written", "depth-clear-unused")
        if d.load == "clear" and d.test and not d.write:
            diags.warn(d.loc, f"pass {p.name!r} tests against a freshly cleared depth it does not write", "depth-test-cleared")
    used = ({r for p in infos for r, _ in p.accesses()} | {model.outputs.color} | {a.texture for a in model.outputs.aovs.values()}
            | {t.target for p in model.passes.values() for t in getattr(p, "color", ())})  # attached, even if dropped
    for n in resources:
        if n not in used:
            diags.warn(lp.loc("resources", n, key=True), f"resource {n!r} is declared but never used", "unused-resource")
    text = " ".join(_all_strings(lp.tree))
    for n in params:
        if n not in text:
            diags.warn(lp.loc("params", n, key=True), f"param {n!r} is never used", "unused-param")


def _writer_of(final: list[PlannedPass], p: PlannedPass, bit: str) -> str:
    for q in reversed(final[: p.index]):
        for r, acc in q.accesses():
            if acc in INCOHERENT and any(r == r2 and BARRIER_FOR[a2] == bit for r2, a2 in p.accesses()):
                return f"{q.name} writes {r!r} incoherently"
    return "an incoherent write"


def _all_strings(tree: Any) -> Iterator[str]:
    if isinstance(tree, dict):
        for k, v in tree.items():
            if k == "params":
                continue
            yield from _all_strings(v)
    elif isinstance(tree, list):
        for v in tree:
            yield from _all_strings(v)
    elif isinstance(tree, str):
        yield tree
