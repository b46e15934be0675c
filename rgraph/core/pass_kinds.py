"""The pass-kind registry: every kind of pass (raster, fullscreen, compute, ...) declared once.

A pass kind is a set of traits every layer asks about instead of comparing kind names: the shader
stages it links, the built-in shader it falls back on, whether it draws the scene's objects (vertex
attributes, per-draw uniforms, material textures, the per-object table bound per draw), renders into
attachments, or dispatches work groups, whether it writes every pixel of its targets, and the uniforms
the system sets in it. The YAML model of each kind (``rgraph/lang/model.py``, :data:`PASS_MODELS`) and
its GL executor (``rgraph/gl/passes.py``, ``KINDS``) are registered against these names; a test holds
every table to this one (``tests/test_architecture.py``), so a new kind is one entry here, its model,
its executor and its docs (``docs/architecture.md``, "Adding a pass kind").

Imports nothing from rgraph above core: every layer may read it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

from .contract import FULLSCREEN_VERTEX, TEXTURE_FLAGS_UNIFORM

__all__ = ["PassKindSpec", "PASS_KINDS", "pass_kind", "SCENE_DRAW_UNIFORMS"]

# uniforms the executor sets per scene draw (the draw's material texture bits)
SCENE_DRAW_UNIFORMS = frozenset({TEXTURE_FLAGS_UNIFORM})


@dataclass(frozen=True)
class PassKindSpec:
    """What a kind of pass is, as the compiler, the interface checks and the executor need to know."""

    name: str
    summary: str
    stages: tuple[str, ...]  # the shader stages it links, in pipeline order
    required_stages: frozenset[str]  # those the YAML must name (the others may be omitted)
    default_shaders: Mapping[str, str] = field(default_factory=dict)  # stage -> shader used when none is named
    draws_scene: bool = False  # draws the scene's objects: attributes, per-draw uniforms, material samplers
    attachments: bool = False  # renders into colour/depth attachments through a framebuffer
    dispatch: bool = False  # runs work groups (a compute shader), writing only images and buffers
    covers_targets: bool = False  # writes every pixel of its targets (else uncovered pixels keep their old value)
    system_uniforms: frozenset[str] = frozenset()  # uniforms the executor sets, never the YAML

    def __str__(self) -> str:
        return self.name


_KINDS = (
    PassKindSpec(
        name="raster", summary="draws the scene's objects into attachments (a depth-only pass has no fragment shader)",
        stages=("vertex", "fragment"), required_stages=frozenset({"vertex"}), draws_scene=True, attachments=True,
        system_uniforms=SCENE_DRAW_UNIFORMS,
    ),
    PassKindSpec(
        name="fullscreen", summary="one triangle over its targets (screen-space effects, composition)",
        stages=("vertex", "fragment"), required_stages=frozenset({"fragment"}),
        default_shaders=MappingProxyType({"vertex": FULLSCREEN_VERTEX}), attachments=True, covers_targets=True,
    ),
    PassKindSpec(
        name="compute", summary="dispatches a compute shader; writes through images and storage buffers",
        stages=("compute",), required_stages=frozenset({"compute"}), dispatch=True,
    ),
)

PASS_KINDS: Mapping[str, PassKindSpec] = MappingProxyType({k.name: k for k in _KINDS})


def pass_kind(name: str) -> PassKindSpec:
    """The registered kind of that name (the YAML models only admit registered names)."""
    return PASS_KINDS[name]
