"""Phase 12's stage-interface checks (part of :mod:`rgraph.compiler.programs`): what one stage hands the
next, checked by rgraph itself from the preprocessed sources, because the drivers disagree.

A fragment input no vertex output feeds links on NVIDIA (and reads 0: a silent wrong image) and is a link
error on Mesa; a raster pass's vertex input the scene has no stream for reads 0; a fullscreen pass's
vertex shader reading vertex attributes (a tutorial's quad shader: ``in
vec3 aPos``) compiles everywhere and draws nothing, since a fullscreen pass draws one triangle from
``gl_VertexID`` and feeds no attributes. Both are one located error here, the same on every driver and
with ``--no-gl``. Only inputs the live code reads count (the GL rule: an unread input is not part of the
interface); a declaration this reader cannot follow (an interface block) is left to the driver.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

from ..core.contract import INSTANCE_ATTRIBUTE, VERTEX_ATTRIBUTES, VERTEX_LAYOUT
from ..core.shader_source import ShaderSource, live_code, live_declarations, varying_declaration
from ..lang.expr import suggest
from ..lang.shaders import active_identifier_counts, stage_interface
from .context import Diagnostics
from .plan import PlannedPass

__all__ = ["check_stage_interface"]


def check_stage_interface(p: PlannedPass, sources: Mapping[str, ShaderSource], diags: Diagnostics) -> None:
    for src in sources.values():
        _structs_declared_once(src, diags)
    vert, frag = sources.get("vertex"), sources.get("fragment")
    if vert is not None and not p.spec.draws_scene and "vertex" in p.spec.default_shaders:
        _no_attributes(p, vert, diags)
    elif vert is not None and p.spec.draws_scene:
        _scene_attributes(p, vert, diags)
    if vert is not None and frag is not None:
        _inputs_fed(p, vert, frag, diags)


_STRUCT = re.compile(r"\bstruct\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{")


def _structs_declared_once(src: ShaderSource, diags: Diagnostics) -> None:
    """A struct declared twice in one stage (a user's ``struct Light`` beside lib/frame.glsl's) is a
    compile error whose driver message names only one of the two: this one names both."""
    for name in dict.fromkeys(_STRUCT.findall(live_code(src.text))):  # each name once, in order
        places = live_declarations(src, re.compile(rf"\bstruct\s+({re.escape(name)})\b"))
        if len(places) > 1:
            diags.error(places[1], f"struct {name!r} is declared again here; the first is at {places[0]}"
                        + (" (the system's, generated from rgraph.core.contract: rename yours)"
                           if places[0].file.endswith(("lib/frame.glsl", "lib/objects.glsl")) else ""), "duplicate-struct")


def _read(src: ShaderSource, direction: str) -> dict[str, str] | None:
    """The stage's global inputs or outputs the live code reads or writes (declared and used again)."""
    declared = stage_interface(src.text, direction)
    if declared is None:
        return None
    uses = active_identifier_counts(src.text)
    return {n: t for n, t in declared.items() if uses[n] > 1}


def _no_attributes(p: PlannedPass, vert: ShaderSource, diags: Diagnostics) -> None:
    for name, typ in (_read(vert, "in") or {}).items():
        where = varying_declaration(vert, "in", name) or p.loc
        diags.error(where, f"vertex input {name!r} ({typ}): a {p.kind} pass draws one triangle from gl_VertexID and "
                    "feeds no vertex attributes, so it reads 0 and the pass draws nothing; compute the corner from "
                    "gl_VertexID (as lib/fullscreen.vert does), or leave 'vertex:' out for rgraph's own (v_uv 0..1)",
                    "fullscreen-attribute")


# what a scene-drawing pass feeds its vertex shader, by GLSL type: rgraph.core.contract's vertex layout
# ("3f 3f 2f") and the per-instance object index
SCENE_ATTRIBUTE_TYPES = {**{name: f"vec{fmt[0]}" for name, fmt in zip(VERTEX_ATTRIBUTES, VERTEX_LAYOUT.split())},
                         INSTANCE_ATTRIBUTE: "uint"}


def _scene_attributes(p: PlannedPass, vert: ShaderSource, diags: Diagnostics) -> None:
    """A raster pass's vertex inputs against the mesh streams the scene provides, by name and type."""
    for name, typ in (_read(vert, "in") or {}).items():
        where = varying_declaration(vert, "in", name) or p.loc
        want = SCENE_ATTRIBUTE_TYPES.get(name)
        if want is None:
            diags.error(where, f"vertex input {name!r} ({typ}) is not a stream the scene provides "
                        f"({', '.join(f'{t} {n}' for n, t in SCENE_ATTRIBUTE_TYPES.items())}){suggest(name, SCENE_ATTRIBUTE_TYPES)}",
                        "unknown-attribute")
        elif typ != want:
            diags.error(where, f"vertex input {name!r} is {typ}; the scene provides it as {want}", "unknown-attribute")


def _inputs_fed(p: PlannedPass, vert: ShaderSource, frag: ShaderSource, diags: Diagnostics) -> None:
    outs, ins = stage_interface(vert.text, "out"), _read(frag, "in")
    if outs is None or ins is None:
        return
    vname = vert.display[0] if vert.display else "the vertex shader"
    for name, typ in ins.items():
        where = varying_declaration(frag, "in", name) or p.loc
        if name not in outs:
            written = ", ".join(f"{t} {n}" for n, t in outs.items()) or "nothing"
            diags.error(where, f"fragment input {name!r} ({typ}) is fed by no output of {vname} (it writes "
                        f"{written}){suggest(name, outs)}: NVIDIA links this and reads 0, Mesa refuses it",
                        "varying-mismatch")
        elif outs[name] != typ:
            diags.error(where, f"fragment input {name!r} is {typ} but {vname} writes it as {outs[name]}",
                        "varying-mismatch")
