"""The system's GPU blocks described once: typed fields laid out by the std140/std430 rules.

The ``Frame`` uniform block and the ``Objects`` per-object table used to be written three times: in
GLSL (``lib/frame.glsl``, ``lib/objects.glsl``), in the numpy packers (literal offsets) and as counts of
vec4s here in core. Now each is one ordered list of :class:`Field`; the offsets, array strides and the
total size come from :func:`layout` (the rules of the GLSL 4.30 spec, section 7.6.2.2, written out
below), the GLSL declarations from :func:`glsl_block`, and the packers write by field name. Changing a
field here changes all three, and the GL layer compares the linked program's block size with it.

Imports only the standard library: it is part of the contract every layer stands on.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache

__all__ = ["Scalar", "Struct", "Field", "Block", "Member", "Layout", "layout", "glsl_struct", "glsl_block",
           "glsl_include", "FLOAT", "INT", "UINT", "VEC2", "VEC3", "VEC4", "IVEC4", "UVEC4", "MAT2", "MAT3", "MAT4"]


@dataclass(frozen=True)
class Scalar:
    """A GLSL scalar, vector or column-major matrix: ``float``, ``ivec4``, ``mat3`` (``cols`` > 1)."""

    name: str
    base: str  # "float", "int" or "uint": how a packer writes its components
    rows: int = 1  # components of a vector (or of one matrix column)
    cols: int = 1  # matrix columns; 1 for a scalar or vector


@dataclass(frozen=True)
class Struct:
    """A GLSL struct: its fields in declaration order, and a comment for the generated GLSL."""

    name: str
    fields: tuple[Field, ...]
    doc: str = ""


@dataclass(frozen=True)
class Field:
    """One member: its type, an array count (``None``: not an array, ``0``: a runtime-sized last array),
    the define that names the count in GLSL (``MAX_LIGHTS``) and a comment for the GLSL."""

    name: str
    type: Scalar | Struct
    count: int | None = None
    count_name: str = ""
    doc: str = ""


@dataclass(frozen=True)
class Block:
    """A uniform (std140) or storage (std430) block: what the shaders declare and the packers fill."""

    name: str
    kind: str  # "uniform" or "buffer"
    std: str  # "std140" or "std430"
    fields: tuple[Field, ...]
    qualifiers: str = ""  # e.g. "binding = OBJECTS_SSBO_BINDING" (after the layout's std)
    access: str = ""  # e.g. "readonly"
    doc: str = ""


def _scalar(name: str) -> Scalar:
    """``float``, ``ivec4``, ``mat3``: the base type from the prefix, the sizes from the digit."""
    m = re.fullmatch(r"(?:(float|int|uint)|([iu]?)(vec|mat)([234]))", name)
    if m is None or (m.group(3) == "mat" and m.group(2)):
        raise ValueError(f"not a GLSL scalar, vector or square float matrix: {name}")
    if m.group(1):
        return Scalar(name, m.group(1))
    n = int(m.group(4))
    return Scalar(name, {"": "float", "i": "int", "u": "uint"}[m.group(2)], n, n if m.group(3) == "mat" else 1)


FLOAT, INT, UINT = _scalar("float"), _scalar("int"), _scalar("uint")
VEC2, VEC3, VEC4, IVEC4, UVEC4 = (_scalar(n) for n in ("vec2", "vec3", "vec4", "ivec4", "uvec4"))
MAT2, MAT3, MAT4 = _scalar("mat2"), _scalar("mat3"), _scalar("mat4")


@dataclass(frozen=True, eq=False)
class Member:
    """A laid-out field: byte offset in its parent, size, array stride (0: not an array), matrix column
    stride (0: not a matrix), and the struct's own layout for a struct member."""

    field: Field
    offset: int
    size: int
    stride: int = 0
    column_stride: int = 0
    struct: Layout | None = None


@dataclass(frozen=True, eq=False)  # hashed by identity: the path cache keys on it
class Layout:
    """Offsets of a block's (or struct's) members; ``size`` is the byte size GL reports for the block
    (a runtime-sized last array counted as one element, as ``GL_BUFFER_DATA_SIZE`` does)."""

    members: dict[str, Member]
    size: int
    align: int
    std: str = "std140"
    names: tuple[str, ...] = field(default=())

    def member(self, path: str) -> tuple[int, Member]:
        """The byte offset and member of a path: ``u_viewport``, ``u_lights[3].shadow``."""
        return _resolve(self, path)

    def offset(self, path: str) -> int:
        return self.member(path)[0]


def _round(n: int, to: int) -> int:
    return (n + to - 1) // to * to


def _vector_align(rows: int) -> int:
    """Rules 1-3: a scalar aligns to 4 bytes, a vec2 to 8, a vec3 and a vec4 to 16."""
    return 4 * (4 if rows == 3 else rows)


def _type_layout(t: Scalar | Struct, std: str) -> tuple[int, int, int, Layout | None]:
    """(base alignment, size, matrix column stride, struct layout) of one element of a type."""
    if isinstance(t, Struct):
        inner = _layout(t.fields, std)  # rule 9: a struct aligns to its largest member (std140: to 16 at least)
        return inner.align, inner.size, 0, inner
    if t.cols == 1:
        return _vector_align(t.rows), 4 * t.rows, 0, None
    col = _vector_align(t.rows)  # rule 5: a matrix is an array of its column vectors
    col = _round(col, 16) if std == "std140" else col
    return col, col * t.cols, col, None


def _layout(fields: tuple[Field, ...], std: str) -> Layout:
    members: dict[str, Member] = {}
    offset, align = 0, 16 if std == "std140" else 4
    for f in fields:
        base, size, col, inner = _type_layout(f.type, std)
        if std == "std140" and (f.count is not None or inner is not None):
            base = _round(base, 16)  # rules 4 and 9: std140 arrays and structs round their alignment to a vec4
        stride = _round(size, base) if f.count is not None else 0
        offset = _round(offset, base)
        total = stride * max(f.count, 1) if f.count is not None else size
        members[f.name] = Member(f, offset, total, stride, col, inner)
        offset += total
        align = max(align, base)
    return Layout(members, _round(offset, align), align, std, tuple(members))


@lru_cache(maxsize=64)
def layout(block: Block | Struct, std: str = "") -> Layout:
    """The layout of a block (by its own std) or of a struct (by ``std``)."""
    return _layout(block.fields, block.std if isinstance(block, Block) else std or "std140")


_PATH = re.compile(r"(\w+)(?:\[(\d+)\])?")


@lru_cache(maxsize=4096)
def _resolve(lay: Layout, path: str) -> tuple[int, Member]:
    """Walk ``a[i].b``: each step adds the member's offset (and ``i`` array strides)."""
    offset, member = 0, None
    cur: Layout | None = lay
    for step in path.split("."):
        m = _PATH.fullmatch(step)
        if m is None or cur is None or m.group(1) not in cur.members:
            raise KeyError(f"no member {path!r} in the layout")
        member = cur.members[m.group(1)]
        index = int(m.group(2) or 0)
        count = member.field.count
        if m.group(2) is not None and (count is None or (count and index >= count)):
            raise KeyError(f"{path!r}: index {index} outside {member.field.name}")
        offset += member.offset + index * member.stride
        cur = member.struct
    assert member is not None
    return offset, member


# ------------------------------------------------------------ GLSL

def _comment(doc: str, width: int) -> list[str]:
    return [f"{' ' * width}// {line}" if line else "" for line in doc.splitlines()] if doc else []


def _field_lines(fields: tuple[Field, ...], indent: str) -> list[str]:
    decls = []
    for f in fields:
        size = "" if f.count is None else f"[{f.count_name or (f.count or '')}]"
        decls.append(f"{indent}{f.type.name} {f.name}{size};")
    width = max(len(d) for d in decls) + 1
    out = []
    for d, f in zip(decls, fields):
        first, *rest = f.doc.splitlines() or [""]
        out.append(f"{d:<{width}}// {first}".rstrip(" /") if first else d)
        out.extend(f"{'':<{width}}// {line}" for line in rest)
    return out


def glsl_struct(s: Struct) -> str:
    """The struct's GLSL declaration, its comment above it."""
    return "\n".join([*_comment(s.doc, 0), f"struct {s.name} {{", *_field_lines(s.fields, "    "), "};"])


def glsl_block(b: Block) -> str:
    """The block's GLSL declaration: ``layout(std140) uniform Frame { ... };``."""
    quals = ", ".join(q for q in (b.std, b.qualifiers) if q)
    head = " ".join(w for w in (f"layout({quals})", b.access, b.kind, b.name, "{") if w)
    return "\n".join([*_comment(b.doc, 0), head, *_field_lines(b.fields, "    "), "};"])


def _structs(fields: tuple[Field, ...], seen: dict[str, Struct]) -> dict[str, Struct]:
    """The structs a block uses, each before the first struct that uses it."""
    for f in fields:
        if isinstance(f.type, Struct) and f.type.name not in seen:
            _structs(f.type.fields, seen)
            seen[f.type.name] = f.type
    return seen


def glsl_include(header: str, block: Block) -> str:
    """A whole generated include: the header comment, the structs the block uses, the block."""
    parts = ["\n".join(_comment(header, 0))] if header else []
    parts += [glsl_struct(s) for s in _structs(block.fields, {}).values()]
    parts.append(glsl_block(block))
    return "\n\n".join(parts) + "\n"
