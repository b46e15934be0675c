"""The shader interface, checked: what a linked program uses against what its pass declares.

After linking, every active sampler, image, uniform block, storage block, plain uniform and (for raster
passes) vertex attribute of the program is held against the pass: each must be bound or set by the pass's
YAML, or provided by the system (the shader contract, :mod:`rgraph.core.contract`); each ``uniforms:`` key
and each binding must name something the shaders declare; sampler types must match their textures
(integer, depth, shadow). A mismatch is an error at the YAML binding, with the GLSL declaration's
``file:line`` in the message — so a missing binding is an error, never a read of whatever the previous
pass left bound.
"""

from __future__ import annotations

import difflib
import re
from typing import Any

import moderngl
import numpy as np

from ..compiler.plan import PlannedPass, PlannedResource
from ..core.contract import (
    FRAME_BLOCK,
    INSTANCE_ATTRIBUTE,
    MATERIAL_SAMPLER_PREFIX,
    OBJECTS_BLOCK,
    SCENE_BLOCKS,
    VERTEX_ATTRIBUTES,
)
from ..core.errors import Diagnostic, Loc
from ..core.formats import FORMATS
from ..core.shader_source import ShaderSource, member_is_read
from .programs import INT_TYPES

__all__ = ["interface_diagnostics", "SAMPLER_KINDS"]

# GL sampler types -> (texture kind they read, shadow comparison)
# GL sampler types rgraph binds: (component kind, shadow comparison, texture dimension)
SAMPLER_KINDS: dict[int, tuple[str, bool, str]] = {
    0x8B5E: ("float", False, "2d"), 0x8B62: ("float", True, "2d"),  # sampler2D, sampler2DShadow
    0x8DCA: ("int", False, "2d"), 0x8DD2: ("uint", False, "2d"),  # isampler2D, usampler2D
    0x8B60: ("float", False, "cube"), 0x8DC5: ("float", True, "cube"),  # samplerCube, samplerCubeShadow
    0x8DCC: ("int", False, "cube"), 0x8DD4: ("uint", False, "cube"),
    0x8DC1: ("float", False, "2d_array"), 0x8DC4: ("float", True, "2d_array"),  # sampler2DArray(Shadow)
    0x8DCF: ("int", False, "2d_array"), 0x8DD7: ("uint", False, "2d_array"),
    0x8B5F: ("float", False, "3d"), 0x8DCB: ("int", False, "3d"), 0x8DD3: ("uint", False, "3d"),  # sampler3D
    0x900C: ("float", False, "cube_array"), 0x900D: ("float", True, "cube_array"),  # samplerCubeArray(Shadow)
    0x900E: ("int", False, "cube_array"), 0x900F: ("uint", False, "cube_array"),
}
# image types: the dimension of what they bind (a single layer or face of a cube or an array binds as 2D)
IMAGE_TYPES: dict[int, str] = {
    0x904D: "2d", 0x9058: "2d", 0x9063: "2d", 0x9050: "cube", 0x905B: "cube", 0x9066: "cube",
    0x9053: "2d_array", 0x905E: "2d_array", 0x9069: "2d_array", 0x904E: "3d", 0x9059: "3d", 0x9064: "3d",
    0x9054: "cube_array", 0x905F: "cube_array", 0x906A: "cube_array",
}
_OTHER_SAMPLERS = range(0x8B5D, 0x8B65)  # the remaining sampler1D/... types
_GLSL_DIM = {"2d": "2D", "cube": "Cube", "2d_array": "2DArray", "3d": "3D", "cube_array": "CubeArray"}
_ALL_SAMPLER_TYPES = {*SAMPLER_KINDS, *_OTHER_SAMPLERS, *IMAGE_TYPES}  # opaque uniforms: bound, never "set"
_SYSTEM_STORAGE_BLOCKS = {OBJECTS_BLOCK, *SCENE_BLOCKS}  # provided by the system to any pass that uses them


def interface_diagnostics(p: PlannedPass, prog: Any, sources: dict[str, ShaderSource],
                          resources: dict[str, PlannedResource]) -> list[Diagnostic]:
    """Every way ``prog`` and pass ``p`` disagree (empty when they agree)."""
    members = {name: prog[name] for name in prog}
    where = _Where(p, sources)
    out: list[Diagnostic] = []
    out += _samplers_and_images(p, members, resources, where)
    out += _image_formats(p, resources, where)
    out += _image_dimensions(p, members, resources, where)
    out += _blocks(p, members, where)
    out += _uniforms(p, members, where)
    out += _uniform_values(p, members, where)
    if p.spec.draws_scene:
        out += _attributes(members, where)
    return out


class _Where:
    """Locations: of a pass's YAML keys (carried in the plan), and of a name's declaration in its GLSL."""

    def __init__(self, p: PlannedPass, sources: dict[str, ShaderSource]) -> None:
        self.p, self.sources = p, sources
        self._bindings = {(kind, b.name): b.loc for kind, bs in (("samplers", p.samplers), ("images", p.images),
                                                                  ("buffers", p.buffers)) for b in bs}

    def yaml(self, kind: str, name: str) -> Loc:
        """Where ``passes.<pass>.<kind>.<name>`` is (a binding, a uniform or a per-draw uniform)."""
        if kind == "uniforms":
            return self.p.uniform_locs.get(name, self.p.loc)
        if kind == "draw.uniforms":
            return self.p.draw_uniform_locs.get(name, self.p.loc)
        return self._bindings.get((kind, name), self.p.loc)

    def glsl(self, name: str) -> str:
        for src in self.sources.values():
            loc = declaration(src, name)
            if loc is not None:
                return f" (declared at {loc})"
        return ""

    def error(self, loc: Loc, msg: str, rule: str, name: str) -> Diagnostic:
        return Diagnostic(loc, "error", msg + self.glsl(name), rule)


def _samplers_and_images(p: PlannedPass, members: dict[str, Any], resources: dict[str, PlannedResource],
                         where: _Where) -> list[Diagnostic]:
    out = []
    bound = {b.name: b for b in p.samplers}
    images = {b.name for b in p.images}
    for name, m in members.items():
        gl_type = getattr(m, "gl_type", None)
        if not isinstance(m, moderngl.Uniform) or gl_type is None:
            continue
        if gl_type in SAMPLER_KINDS or gl_type in _OTHER_SAMPLERS:
            if name in bound:
                out += _sampler_type(p, name, gl_type, resources[bound[name].resource], where)
            elif not (p.spec.draws_scene and name.startswith(MATERIAL_SAMPLER_PREFIX)):
                why = (f"its binding was left unbound ({_why_unbound(p, name)}): use it only under #ifdef HAS_{name.upper()}"
                       if name in p.unbound else "bind it under samplers:")
                out.append(where.error(p.loc, f"pass {p.name!r}: sampler {name!r} is used by the shaders but {why}",
                                       "unbound-sampler", name))
        elif gl_type in IMAGE_TYPES and name not in images:
            why = (f"its binding was left unbound ({_why_unbound(p, name)}): use it only under #ifdef HAS_{name.upper()}"
                   if name in p.unbound else "not bound under images:")
            out.append(where.error(p.loc, f"pass {p.name!r}: image {name!r} is used by the shaders but {why}",
                                   "unbound-sampler", name))
    return out


_IMAGE_DECL = re.compile(r"layout\s*\(([^)]*)\)\s*(?:(?:readonly|writeonly|coherent|volatile|restrict)\s+)*"
                         r"uniform\s+(?:(?:readonly|writeonly|coherent|volatile|restrict)\s+)*[iu]?image2D\s+(\w+)")


def _image_formats(p: PlannedPass, resources: dict[str, PlannedResource], where: _Where) -> list[Diagnostic]:
    """An image's layout format qualifier must be its texture's (another is undefined behaviour in GL)."""
    out = []
    declared: dict[str, str] = {}
    for src in where.sources.values():
        for m in _IMAGE_DECL.finditer(src.text):
            quals = [q.strip() for q in m.group(1).split(",")]
            fmt = next((str(p.defines.get(q, q)) for q in quals if "=" not in q), None)
            if fmt is not None:
                declared[m.group(2)] = fmt
    for b in {b.name: b for b in p.images}.values():
        want = FORMATS[resources[b.resource].texture_format].image_qualifier
        got = declared.get(b.name)
        if got is not None and want is not None and got != want:
            out.append(where.error(where.yaml("images", b.name), f"image {b.name!r} is declared layout({got}) but "
                                   f"{b.resource!r} is {resources[b.resource].format} (layout({want}))", "image-format",
                                   b.name))
    return out


def _image_dimensions(p: PlannedPass, members: dict[str, Any], resources: dict[str, PlannedResource],
                      where: _Where) -> list[Diagnostic]:
    """An image binding of every layer wants an imageCube, image2DArray or image3D; one layer or face of
    such a texture, or a 2D texture, an image2D."""
    out = []
    for b in {b.name: b for b in p.images}.values():
        got = IMAGE_TYPES.get(getattr(members.get(b.name), "gl_type", None) or 0)
        r = resources[b.resource]
        want = r.dimension if b.layer is None else "2d"
        if got is not None and got != want:
            view = "every layer of " if want != "2d" else f"one layer of {r.dimension} " if r.dimension != "2d" else ""
            out.append(where.error(where.yaml("images", b.name), f"image {b.name!r} binds {view}{r.name!r}: declare it "
                                   f"image{_GLSL_DIM[want]} (it is image{_GLSL_DIM[got]})", "image-type", b.name))
    return out


def _why_unbound(p: PlannedPass, name: str) -> str:
    note = next((n for n in p.notes if n.startswith(f"{name}:")), "")
    return note.split(": ", 1)[1].split(", left unbound")[0] if note else "culled"


def _sampler_type(p: PlannedPass, name: str, gl_type: int, r: PlannedResource, where: _Where) -> list[Diagnostic]:
    info = FORMATS[r.texture_format]
    kind, shadow, dim = SAMPLER_KINDS.get(gl_type, ("other", False, "other"))
    want = "uint" if info.kind == "uint" else "int" if info.kind == "int" else "float"
    loc = where.yaml("samplers", name)
    prefix = {"uint": "u", "int": "i"}.get(want, "")
    glsl = f"{prefix}sampler{_GLSL_DIM[r.dimension]}"
    if kind == "other":
        return [where.error(loc, f"sampler {name!r} is of a kind rgraph does not bind; {r.name!r} wants a {glsl}",
                            "sampler-type", name)]
    if dim != r.dimension:
        return [where.error(loc, f"{r.name!r} is a {r.dimension} texture but {name!r} is a {dim} sampler; use {glsl}",
                            "sampler-type", name)]
    if kind != want:
        return [where.error(loc, f"{r.name!r} is {r.format} but {name!r} is a {kind} sampler; use {glsl}",
                            "sampler-type", name)]
    if shadow and not info.is_depth:
        return [where.error(loc, f"{name!r} is a sampler2DShadow but {r.name!r} ({r.format}) is not a depth texture",
                            "sampler-type", name)]
    binding = next(b for b in p.samplers if b.name == name)
    if shadow and binding.compare is None:
        return [where.error(loc, f"{name!r} is a sampler2DShadow: give the binding a depth comparison "
                                 "(compare: less_equal)", "sampler-compare", name)]
    if not shadow and binding.compare is not None:
        return [where.error(loc, f"{name!r} compares depth (compare: {binding.compare}) but is declared sampler2D; "
                                 "declare it sampler2DShadow", "sampler-compare", name)]
    return []


def _blocks(p: PlannedPass, members: dict[str, Any], where: _Where) -> list[Diagnostic]:
    out = []
    declared = {b.name for b in p.buffers}
    for name, m in members.items():
        if not isinstance(m, (moderngl.UniformBlock, moderngl.StorageBlock)) or name in declared:
            continue
        if name in _SYSTEM_STORAGE_BLOCKS and isinstance(m, moderngl.StorageBlock):
            continue  # the per-object table and the scene's geometry (see the shader contract)
        if name == FRAME_BLOCK and isinstance(m, moderngl.UniformBlock):
            continue  # the system's camera block, bound when the pass does not bind one
        kind = "uniform block" if isinstance(m, moderngl.UniformBlock) else "storage block"
        out.append(where.error(p.loc, f"pass {p.name!r}: {kind} {name!r} is used by the shaders but not bound under "
                                      "buffers:", "unbound-block", name))
    for b in p.buffers:
        if isinstance(members.get(b.name), moderngl.Uniform):
            out.append(Diagnostic(where.yaml("buffers", b.name), "error", f"{b.name!r} is a plain uniform in the shaders "
                                  f"of pass {p.name!r}, not a block: bind buffers to uniform or storage blocks, or give "
                                  "its values under uniforms:", "buffer-to-uniform"))
        elif b.name not in members and not _declared_anywhere(where, b.name):
            out.append(Diagnostic(where.yaml("buffers", b.name), "error", f"the shaders of pass {p.name!r} declare no "
                                  f"block {b.name!r}", "unknown-binding"))
    return out


def _uniforms(p: PlannedPass, members: dict[str, Any], where: _Where) -> list[Diagnostic]:
    """Uniforms the shaders use and the pass never sets, and uniforms the pass sets that no shader
    declares. A misspelt key is both (``u_thresold`` set, ``u_threshold`` unset): one finding, at the key,
    with the name it meant."""
    set_by_pass = set(p.uniforms) | set(p.draw_uniforms)
    system = p.spec.system_uniforms
    unset = [name for name, m in members.items() if isinstance(m, moderngl.Uniform) and name not in set_by_pass
             and name not in system and getattr(m, "gl_type", None) not in _ALL_SAMPLER_TYPES
             and not _has_initializer(where, name)  # `uniform float k = 1.0;`: the shader's own default
             and member_is_read(list(where.sources.values()), name)]  # Mesa lists every member of a used struct
    out = []
    for path, names in (("uniforms", p.uniforms), ("draw.uniforms", p.draw_uniforms)):
        for name in names:
            if name in members or _declared_anywhere(where, name):
                continue
            meant = difflib.get_close_matches(name, unset, n=1, cutoff=0.6)
            hint = f" (did you mean {meant[0]!r}? the shaders use it and nothing sets it)" if meant else ""
            unset = [u for u in unset if u not in meant]
            out.append(Diagnostic(where.yaml(path, name), "error", f"the shaders of pass {p.name!r} declare no "
                                  f"uniform {name!r}{hint}", "unknown-binding"))
    return [where.error(p.loc, f"pass {p.name!r}: uniform {name!r} is used by the shaders but never set (give it under "
                        "uniforms:)", "unset-uniform", name) for name in unset] + out


# names of the plain uniform types, for messages
_UNIFORM_TYPE_NAMES = {
    0x1406: "float", 0x8B50: "vec2", 0x8B51: "vec3", 0x8B52: "vec4", 0x1404: "int", 0x8B53: "ivec2", 0x8B54: "ivec3",
    0x8B55: "ivec4", 0x1405: "uint", 0x8DC6: "uvec2", 0x8DC7: "uvec3", 0x8DC8: "uvec4", 0x8B56: "bool", 0x8B57: "bvec2",
    0x8B58: "bvec3", 0x8B59: "bvec4", 0x8B5A: "mat2", 0x8B5B: "mat3", 0x8B5C: "mat4",
}


def _uniform_values(p: PlannedPass, members: dict[str, Any], where: _Where) -> list[Diagnostic]:
    """Each ``uniforms:`` value against its GLSL type: a float given ``[1, 2, 3]`` took the first number
    silently, and a vec3 given ``0.5`` failed only when set, with moderngl's words."""
    out = []
    for name, value in p.uniforms.items():
        m = members.get(name)
        if not isinstance(m, moderngl.Uniform) or getattr(m, "gl_type", None) in _ALL_SAMPLER_TYPES or value is None:
            continue
        why = _uniform_mismatch(m, value)
        if why:
            out.append(where.error(where.yaml("uniforms", name), f"uniform {name!r} of pass {p.name!r} is "
                                   f"{_type_name(m)}: {why}", "uniform-type", name))
    return out


def _type_name(m: Any) -> str:
    base = _UNIFORM_TYPE_NAMES.get(m.gl_type, f"{m.dimension} numbers")
    # the driver reports an array only up to the last element used, not its declared length
    return f"a {base} array whose first {m.array_length} elements the shaders use" if m.array_length > 1 else base


def _uniform_mismatch(m: Any, value: Any) -> str:
    """Why ``value`` cannot be uniform ``m`` ('' when it can)."""
    try:
        flat = np.asarray(value, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        return f"got {value!r}, which is not a number or a list of numbers of one shape"
    dim, count = m.dimension, m.array_length
    if count == 1 and flat.size != dim:  # arrays: the driver reports only up to the last element used
        return f"it takes {dim} number{'s' if dim > 1 else ''}, got {flat.size} ({value!r})"
    if count > 1 and (flat.size % dim or flat.size < dim * count):
        return f"it takes {dim} number{'s' if dim > 1 else ''} an element, at least {dim * count} in all, got {flat.size}"
    if m.gl_type in INT_TYPES and not np.all(np.isfinite(flat) & (flat == np.round(flat))):
        return f"it takes whole numbers, got {value!r}"
    return ""


def _attributes(members: dict[str, Any], where: _Where) -> list[Diagnostic]:
    provided = {*VERTEX_ATTRIBUTES, INSTANCE_ATTRIBUTE}
    return [where.error(where.p.loc, f"pass {where.p.name!r}: vertex attribute {name!r} is not one the scene provides "
                                     f"({', '.join(sorted(provided))})", "unknown-attribute", name)
            for name, m in members.items() if isinstance(m, moderngl.Attribute) and name not in provided
            and not name.startswith("gl_")]


def _has_initializer(where: _Where, name: str) -> bool:
    pattern = re.compile(rf"\buniform\b[^;]*\b{re.escape(name)}\s*(\[[^\]]*\])?\s*=")
    return any(pattern.search(src.text) for src in where.sources.values())


def _declared_anywhere(where: _Where, name: str) -> bool:
    return any(declaration(src, name) is not None for src in where.sources.values())


_LINE = re.compile(r"^\s*#\s*line\s+(\d+)\s+(\d+)")


def declaration(src: ShaderSource, name: str) -> Loc | None:
    """Where ``name`` is declared (a uniform, block, buffer or input) in the files ``src`` came from."""
    decl = re.compile(rf"\b(uniform|buffer|in)\b[^;{{]*\b{re.escape(name)}\b")
    line, file = 0, 0
    for text in src.text.splitlines():
        m = _LINE.match(text)
        if m:
            line, file = int(m.group(1)) - 1, int(m.group(2))
            continue
        line += 1
        code = text.split("//", 1)[0]
        if decl.search(code) and file < len(src.display):
            return Loc(src.display[file], line, code.index(name) + 1 if name in code else 1)
    return None


def lint_interfaces(plan: Any) -> list[Diagnostic]:
    """``rgraph lint``'s GL checks: every pass's program compiled, linked and held against its pass.
    Nothing is allocated but the programs, each released before the next is made."""
    from ..core.errors import ShaderError
    from .context import ObjectTracker, gl_context
    from .programs import build_program

    ctx = gl_context()
    out: list[Diagnostic] = []
    for p in plan.passes:
        own = ObjectTracker()
        try:
            prog = build_program(ctx, own, p)
            out += interface_diagnostics(p, prog, p.sources, plan.resources)
        except ShaderError as exc:
            out += exc.diagnostics
        finally:
            own.release()
    return out
