"""What the compiler hands on: the data between its phases and the finished :class:`Plan`.

Every type here is a frozen dataclass: a phase never changes what an earlier phase made, it
builds new objects (``dataclasses.replace``) with fresh lists, and the lists inside are not
changed after construction. So any intermediate result can be kept, printed or tested.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from ..core.device_profile import TunedChoice
from ..core.errors import Diagnostic, Loc
from ..core.pass_kinds import PassKindSpec, pass_kind
from ..core.sizes import level_layers, mip_size
from ..scene.data import Features

__all__ = [
    "Plan", "PlannedPass", "PlannedResource", "Binding", "Attachment", "CulledPass", "Slot", "AOVOutput",
    "Subresource", "Version", "PassVersions",
    "READ_ACCESS", "WRITE_ACCESS", "INCOHERENT", "BARRIER_FOR",
]

# access kinds and the barrier bit a reader of that kind needs after an incoherent write
READ_ACCESS = frozenset({"sample", "image_read", "uniform", "storage_read", "color_load", "depth_load"})
WRITE_ACCESS = frozenset({"image_write", "storage_write", "color_write", "depth_write"})
INCOHERENT = frozenset({"image_write", "storage_write"})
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


@dataclass(frozen=True)
class PlannedResource:
    """A resource as the executor will allocate it; lifetime and slot are filled by the memory phase."""

    name: str
    kind: Literal["texture", "buffer"]
    loc: Loc
    format: str | None = None
    size: tuple[int, int] | None = None  # a texture's level 0
    dimension: str = "2d"  # 2d, cube, 2d_array, 3d, cube_array (layers: 6 x cubes, layer-face = 6 x cube + face)
    layers: int = 1  # array layers (six for a cube; a 3D texture's depth)
    mips: int = 1
    filter: str | None = None
    wrap: str | None = None
    usage: str | None = None
    nbytes: int = 0
    generator: str | None = None
    generator_args: dict[str, Any] = field(default_factory=dict)
    persistent: bool = False  # never aliased (a texture); written once and kept (a once-pass's output)
    carried: bool = False  # a buffer whose contents go on to the next frame (zero before the first)
    first: int = -1
    last: int = -1
    slot: int | None = None
    output: bool = False
    data: Any = field(default=None, compare=False, repr=False)  # generated contents (numpy), uploaded as they are
    history_of: str | None = None  # '<name>@prev': last frame's contents of ``name`` (read-only, kept across frames)
    clear: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)  # of a history: what it holds on the first frame

    @property
    def is_attachment(self) -> bool:
        """A texture passes render or store into (not generated data): what attachment memory counts."""
        return self.kind == "texture" and self.generator is None

    @property
    def plain(self) -> bool:
        """One 2D level: what OpenGL textures can share (a cube, an array, a 3D texture or a mip chain is
        allocated alone)."""
        return self.kind == "texture" and self.dimension == "2d" and self.layers == 1 and self.mips == 1

    @property
    def transient(self) -> bool:
        """May share memory: an output too (it lives to the read-back, so only earlier textures precede it)."""
        return self.is_attachment and not self.persistent and self.plain

    @property
    def texture_format(self) -> str:
        """The format of a texture (every texture has one once declared)."""
        assert self.format is not None, f"{self.name} is not a texture"
        return self.format

    @property
    def texture_size(self) -> tuple[int, int]:
        assert self.size is not None, f"{self.name} is not a texture"
        return self.size

    @property
    def subresources(self) -> list[Subresource]:
        """Its (mip, layer) pairs, each ordered and versioned on its own (a dimension of one is None: a plain
        2D texture is one whole sub-resource; a 3D texture's slices are one layer)."""
        if self.kind != "texture" or (self.mips == 1 and self.layers == 1) or self.generator is not None:
            return [Subresource(self.name)]
        layers = [None] if self.layers == 1 or self.dimension == "3d" else list(range(self.layers))
        mips = [None] if self.mips == 1 else list(range(self.mips))
        return [Subresource(self.name, m, l) for m in mips for l in layers]

    def level_size(self, mip: int) -> tuple[int, int]:
        """The size of a texture's mip level ``mip``."""
        return mip_size(self.texture_size, mip)

    def level_layers(self, mip: int) -> int:
        """The layers (faces, slices) of a texture's mip level ``mip``."""
        return level_layers(self.dimension, self.layers, mip)

    def view(self, mip: int | None, layer: int | None) -> list[Subresource]:
        """The sub-resources a view takes (None: every mip, every layer)."""
        return [s for s in self.subresources if (mip is None or s.mip in (None, mip)) and
                (layer is None or s.layer in (None, layer))]

    def describe(self) -> str:
        if self.kind == "texture":
            w, h = self.texture_size
            shape = {"cube": f"cube {w}x{h}", "2d_array": f"{w}x{h}x{self.layers} array", "3d": f"{w}x{h}x{self.layers} 3d",
                     "cube_array": f"cube {w}x{h}x{self.layers // 6} array"}.get(self.dimension, f"{w}x{h}")
            return f"{self.format} {shape}" + (f", {self.mips} mips" if self.mips > 1 else "")
        return f"{self.usage} buffer {self.nbytes} B"


@dataclass(frozen=True)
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
    compare: str | None = None  # depth comparison: a shadow sampler
    border: tuple[float, ...] | None = None
    mip: int | None = None  # the one mip level it reads or binds (None: a sampler's whole chain)
    layer: int | None = None  # the one layer or cube face an image binds (None: every layer)
    generate_mips: bool = False  # an image: the mip chain is built from the level stored, after the pass


@dataclass(frozen=True)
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
    bias: tuple[float, float] = (0.0, 0.0)  # depth bias (slope factor, constant units)
    mip: int = 0  # the mip level it renders to
    layer: int | None = None  # the layer or cube face it renders to (a cube or an array texture)
    generate_mips: bool = False  # the mip chain is built from level 0, after the pass


@dataclass(frozen=True)
class CameraRef:
    """A raster pass's light camera: ``scene.lights[light]`` (-1 when compiled without a scene), cube
    face ``face``, and its index in the plan's light views (the ``Frame`` block's ``u_light_views``)."""

    light: int
    face: int
    label: str
    view: int = -1


@dataclass(frozen=True)
class PlannedPass:
    """A pass as declared (after the declare phase) and, in a plan, as it will run."""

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
    draw_tags: list[str] | None = None  # draw only objects with one of these tags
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
    yaml_name: str = ""  # the pass's key in the YAML (a repeated pass's copies are name.0, name.1, ...)
    repeat_group: str = ""  # copies of one repeat (or repeat group) run in order, one after the other
    once: bool = False  # run on the first frame only (what it writes is kept: never aliased)
    camera: CameraRef | None = None  # render from a light instead of the scene camera
    viewport: tuple[int, int, int, int] | None = None  # x, y, w, h inside the targets (None: all of them)
    draw_uniforms: dict[str, tuple[Any, ...]] = field(default_factory=dict)  # uniform -> value per scene object
    # where each uniform is given in the YAML: what the executor's and the interface check's messages point at
    uniform_locs: dict[str, Loc] = field(default_factory=dict)
    draw_uniform_locs: dict[str, Loc] = field(default_factory=dict)

    @property
    def spec(self) -> PassKindSpec:
        """What this pass's kind is (the registry's traits: stages, attachments, scene draws, dispatch)."""
        return pass_kind(self.kind)

    @property
    def key(self) -> str:
        """The YAML key of this pass, for locations (``passes.<key>...``)."""
        return self.yaml_name or self.name

    @property
    def attachments(self) -> list[Attachment]:
        """Colour attachments, then the depth attachment if any."""
        return [*self.color, *([self.depth] if self.depth is not None else [])]

    def viewed_accesses(self) -> Iterator[tuple[str, int | None, int | None, str]]:
        """(resource, mip, layer, access kind) for every use, attachments included (mip/layer None: all)."""
        for b in self.samplers + self.images + self.buffers:
            yield b.resource, b.mip, b.layer, b.access
            if b.generate_mips and b.access == "image_write":  # the whole chain of every layer, built after the pass
                yield b.resource, None, None, b.access
        for a in self.color:
            if a.load == "load":
                yield a.resource, a.mip, a.layer, "color_load"
            yield a.resource, a.mip, a.layer, "color_write"
            if a.generate_mips:  # glGenerateMipmap builds every layer's (face's) chain
                yield a.resource, None, None, "color_write"
        if self.depth is not None:
            d = self.depth
            if d.load == "load" or (d.test and d.load != "clear"):
                yield d.resource, d.mip, d.layer, "depth_load"
            if d.write or d.load == "clear":
                yield d.resource, d.mip, d.layer, "depth_write"

    def accesses(self) -> Iterator[tuple[str, str]]:
        """(resource, access kind) for every use, attachments included."""
        for r, _, _, acc in self.viewed_accesses():
            yield r, acc

    def reads(self) -> set[str]:
        return {r for r, a in self.accesses() if a in READ_ACCESS}

    def writes(self) -> set[str]:
        return {r for r, a in self.accesses() if a in WRITE_ACCESS}

    def sub_accesses(self, resources: Mapping[str, PlannedResource]) -> Iterator[tuple[Subresource, str]]:
        """(sub-resource, access kind) for every use: what a view takes of its texture, each (mip, layer)."""
        for r, mip, layer, acc in self.viewed_accesses():
            res = resources.get(r)
            for s in (res.view(mip, layer) if res is not None else [Subresource(r)]):
                yield s, acc

    def sub_reads(self, resources: Mapping[str, PlannedResource]) -> set[Subresource]:
        return {s for s, a in self.sub_accesses(resources) if a in READ_ACCESS}

    def sub_writes(self, resources: Mapping[str, PlannedResource]) -> set[Subresource]:
        return {s for s, a in self.sub_accesses(resources) if a in WRITE_ACCESS}

    def noted(self, *notes: str) -> PlannedPass:
        """This pass with more notes (what ``plan`` prints about it)."""
        return replace(self, notes=[*self.notes, *notes])


@dataclass(frozen=True, order=True)
class Subresource:
    """What a version is a version of: a whole resource today (``mip``/``layer`` None); one mip level, array
    layer or cube face of a texture once views exist, each then ordered, versioned and checked on its own."""

    resource: str
    mip: int | None = None
    layer: int | None = None

    def __str__(self) -> str:
        view = "".join(f"[{k} {v}]" for k, v in (("mip", self.mip), ("layer", self.layer)) if v is not None)
        return self.resource + view


@dataclass(frozen=True, order=True)
class Version:
    """One state of a (sub)resource in the frame: what ``writer`` made, or (writer None) what it held before
    the frame's first write to it (cleared, generated, kept from an earlier frame, or undefined)."""

    of: Subresource
    writer: str | None = None

    def __str__(self) -> str:
        return f"{self.of}@{self.writer or 'start'}"


@dataclass(frozen=True)
class PassVersions:
    """The versions a pass reads and the ones it makes, decided once by the schedule and read by culling,
    hazards and ``plan``: a reader between two writers sees the one the order gives it, nobody recomputes it."""

    reads: tuple[Version, ...] = ()
    writes: tuple[Version, ...] = ()

    def restricted(self, p: PlannedPass, resources: Mapping[str, PlannedResource]) -> PassVersions:
        """Only what ``p`` still reads and writes (repair unbinds inputs, promotes loads, drops attachments)."""
        reads, writes = p.sub_reads(resources), p.sub_writes(resources)
        return PassVersions(tuple(v for v in self.reads if v.of in reads), tuple(v for v in self.writes if v.of in writes))


@dataclass(frozen=True)
class CulledPass:
    name: str
    reason: str
    loc: Loc


@dataclass(frozen=True)
class Slot:
    """One physical texture shared by aliased resources."""

    index: int
    format: str
    size: tuple[int, int]
    nbytes: int
    resources: list[str]


@dataclass(frozen=True)
class AOVOutput:
    name: str
    texture: str
    select: str
    channels: list[str]
    constant: float | None = None  # set when the producer is culled and the AOV declares a default


@dataclass(frozen=True)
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
    light_views: list[tuple[int, int]] = field(default_factory=list)  # (light, face) of each light camera, in order
    versions: dict[str, PassVersions] = field(default_factory=dict)  # by pass name: what it reads and makes
    jitter: list[tuple[float, float]] = field(default_factory=list)  # the sub-pixel offsets frames cycle through
    once_key: str | None = None  # what the once-passes' results depend on, hashed (None: no once-pass)
    once_uncached: str | None = None  # why their results are not kept across processes (None: they may be)
    choices: list[TunedChoice] = field(default_factory=list)  # each tunable param's value and why (device profile)

    @property
    def temporal(self) -> bool:
        """Frames differ (a jittered projection, or last frame's contents read): the executor rewrites the
        Frame block's per-frame fields each frame and copies histories; otherwise every frame is the same."""
        return bool(self.jitter) or any(r.history_of is not None for r in self.resources.values())
    # every declared attachment at its size, as an executor without culling or dropping would allocate
    declared_attachment_bytes: int = 0
    # (bytes, pass index) of the most attachment memory live at once, a pass's inputs and outputs counted
    # together: sharing between disjoint lifetimes, however format-agnostic, cannot allocate less
    attachment_peak: tuple[int, int] = (0, 0)
    # (bytes, pass index): the least attachment memory any allocator could give this graph, even one
    # aliasing raw bytes across formats (Vulkan/D3D12 heaps; OpenGL cannot): the most live at once after
    # every in-place reuse. Aliasing can save at most ``1 - floor / naive``.
    attachment_floor: tuple[int, int] = (0, 0)

    @property
    def memory_naive(self) -> int:
        return sum(r.nbytes for r in self.resources.values())

    @property
    def memory_aliased(self) -> int:
        return sum(s.nbytes for s in self.slots) + sum(r.nbytes for r in self.resources.values() if r.slot is None)

    @property
    def attachment_memory(self) -> tuple[int, int]:
        """Texture memory only, naive vs aliased (what aliasing can save)."""
        tex = [r for r in self.resources.values() if r.is_attachment]
        naive = sum(r.nbytes for r in tex)
        aliased = sum(s.nbytes for s in self.slots) + sum(r.nbytes for r in tex if r.slot is None)
        return naive, aliased

    def pass_named(self, name: str) -> PlannedPass:
        for p in self.passes:
            if p.name == name:
                return p
        raise KeyError(name)
