"""GLSL source handling without GL: finding files, ``#include``, defines, ``#line`` maps.

Includes resolve only inside the shader roots, so a pipeline cannot read
arbitrary files through ``#include "../../etc/passwd"``. Each included file
gets its own source-string number in ``#line`` directives, so a compiler
message like ``0:12(5): error`` maps back to ``file:12:5``.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Mapping, Sequence
from functools import lru_cache
from pathlib import Path
from typing import Any

from ..core.contract import generated_includes
from ..core.errors import Loc, ShaderError
from ..core.glsl_cond import Conditions, define_value
from ..core.limits import MAX_INCLUDE_DEPTH, MAX_SHADER_BYTES
from ..core.paths import inside, is_file
from ..core.shader_source import MAX_SHADER_ERRORS, ShaderSource, block_declaration, live_code, map_compile_log
from .builtins import BUILTIN_SHADERS

__all__ = ["ShaderSource", "find_shader", "preprocess", "write_generated_includes",
           "map_compile_log", "active_declarations", "active_outputs", "active_output_types",
           "active_identifier_counts", "block_declaration", "stage_interface", "MAX_SHADER_ERRORS"]

# an #include line, with a trailing // or /* comment allowed; any other #include form is an error (below)
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*(?://.*|/\*.*)?$')
_ANY_INCLUDE = re.compile(r"^\s*#\s*include\b")
_VERSION = re.compile(r"^\s*#\s*version\b")


def find_shader(ref: str, roots: Sequence[Path], loc: Loc) -> Path:
    """The file ``ref`` names, searched in ``roots`` in order; it must lie inside a root."""
    if Path(ref).is_absolute():
        raise ShaderError.at(loc, f"shader paths must be relative to the shader roots, got {ref!r}", "shader-path")
    for root in roots:
        cand = root / ref
        if is_file(cand):
            if not inside(cand, roots):
                raise ShaderError.at(loc, f"shader {ref!r} resolves outside the shader roots", "shader-path")
            return cand.resolve()
    shown = [str(r) for r in roots[:6]]  # every root a pipeline has is few; the bound keeps a message one line
    where = ", ".join(shown) + (f" and {len(roots) - len(shown)} more" if len(roots) > len(shown) else "")
    raise ShaderError.at(loc, f"shader file {ref!r} not found (searched {where})", "missing-shader")


def _display(p: Path) -> str:
    try:
        return str(p.relative_to(Path.cwd()))
    except ValueError:
        return str(p)


def preprocess(path: Path, roots: Sequence[Path], defines: Mapping[str, Any], loc: Loc) -> ShaderSource:
    """Expand includes (each file once), put ``defines`` after ``#version``, add ``#line`` markers."""
    pp = _Preprocessor(roots, defines)
    pp.emit(path, loc, 0)
    opened = pp.cond.unterminated()
    if opened is not None:
        raise ShaderError.at(opened, "#if without #endif", "shader-if")
    head = pp.version or "#version 430 core"
    defs = [f"#define {k} {define_value(v)}" for k, v in defines.items()]
    pp.out.text = "\n".join([head, *defs, *pp.lines]) + "\n"
    return pp.out


class _Preprocessor:
    """One shader's expansion: the files it took in (for ``#line`` numbers) and the lines so far."""

    def __init__(self, roots: Sequence[Path], defines: Mapping[str, Any]) -> None:
        self.roots = roots
        self.out = ShaderSource("")
        self.lines: list[str] = []
        self.seen: set[Path] = set()
        self.version: str | None = None
        self.cond = Conditions(defines)

    @staticmethod
    def read(p: Path, where: Loc) -> list[str]:
        try:
            if p.stat().st_size > MAX_SHADER_BYTES:
                raise ShaderError.at(where, f"shader {p.name} is larger than 1 MiB", "shader-too-large")
            return p.read_text(encoding="utf-8").splitlines()
        except UnicodeDecodeError:
            raise ShaderError.at(where, f"shader {p.name} is not UTF-8 text", "shader-encoding") from None
        except OSError as exc:
            raise ShaderError.at(where, f"cannot read shader {p.name}: {exc.strerror}", "missing-shader") from None

    def emit(self, p: Path, where: Loc, depth: int) -> None:
        if depth > MAX_INCLUDE_DEPTH:
            raise ShaderError.at(where, f"includes nested deeper than {MAX_INCLUDE_DEPTH} levels", "include-depth")
        rp = p.resolve()
        if rp in self.seen:
            return
        self.seen.add(rp)
        num = len(self.out.files)
        self.out.files.append(rp)
        self.out.display.append(_display(rp))
        disp = self.out.display[-1]
        self.lines.append(f"#line 1 {num}")
        source = _generated(rp)
        source = self.read(rp, where) if source is None else source
        if depth == 0 and not any(line.strip() for line in source):
            raise ShaderError.at(where, f"shader {rp.name} is empty", "empty-shader")
        for i, line in enumerate(source, start=1):
            if _VERSION.match(line):
                if depth == 0 and self.version is None:
                    self.version = line.strip()
                    self.lines.append(f"#line {i + 1} {num}")
                    continue
                raise ShaderError.at(Loc(disp, i, 1), "#version only in the top-level shader", "shader-version")
            if self.cond.feed(line, Loc(disp, i, line.index("#") + 1) if "#" in line else None):
                self.lines.append(line)
                continue
            m = _INCLUDE.match(line)
            if not self.cond.active:
                # keep line numbers; hide includes from moderngl's own #include handling
                self.lines.append(f"// inactive include: {m.group(1)}" if m else line)
            elif m:
                self.include(rp, m.group(1), Loc(disp, i, line.index('"') + 2), depth)
                self.lines.append(f"#line {i + 1} {num}")
            elif _ANY_INCLUDE.match(line):
                raise ShaderError.at(Loc(disp, i, line.index("#") + 1), 'expected #include "file" (quotes, one name, '
                                     "nothing after it but a comment)", "bad-include")
            else:
                self.lines.append(line)

    def include(self, including: Path, ref: str, here: Loc, depth: int) -> None:
        cands = [including.parent / ref] + [r / ref for r in self.roots]
        target = next((c for c in cands if is_file(c)), None)
        if target is None:
            raise ShaderError.at(here, f"cannot find include {ref!r}", "missing-include")
        if not inside(target, self.roots):
            raise ShaderError.at(here, f"include {ref!r} resolves outside the shader roots", "include-escape")
        self.emit(target, here, depth + 1)


@lru_cache(maxsize=1)
def _generated_paths() -> dict[Path, str]:
    return {(BUILTIN_SHADERS / name).resolve(): name for name in generated_includes()}


def _generated(p: Path) -> list[str] | None:
    """The lines of a built-in include generated from the block descriptions (``lib/frame.glsl``,
    ``lib/objects.glsl``; rgraph.core.contract), served in place of the file on disk: a changed
    description takes effect with no regeneration step. (The file on disk is the same text, for readers
    and editors; tests/test_contract.py keeps the two equal.) A user's own ``lib/frame.glsl`` in a
    shader root before the built-ins is theirs, and is read from disk."""
    name = _generated_paths().get(p)
    return None if name is None else generated_includes()[name].splitlines()


def write_generated_includes(root: Path = BUILTIN_SHADERS) -> list[Path]:
    """Rewrite the generated includes on disk under ``root`` (after a change to the descriptions)."""
    written = []
    for name, text in generated_includes().items():
        (root / name).write_text(text, encoding="utf-8")
        written.append(root / name)
    return written


# ------------------------------------------------------------ declarations

_DECL = re.compile(
    r"\buniform\s+(?:(?:highp|mediump|lowp|readonly|writeonly|restrict|coherent|volatile)\s+)*"
    r"(?P<type>\w+)\s+(?P<name>\w+)"
)
_OPAQUE = re.compile(r"[iu]?(?:sampler|image)\w+")
_DEFINE = re.compile(r"\s*#\s*define\s+(?P<name>\w+)[ \t]+(?P<value>\w+)\s*$")
# a global output declaration, one statement: `layout(location = N) out vec4 name[K]` (qualifiers allowed)
_QUAL = r"(?:(?:highp|mediump|lowp|flat|smooth|noperspective|invariant|centroid|sample|precise)\s+)*"
_OUT = re.compile(r"(?:layout\s*\((?P<args>[^)]*)\)\s*)?" + _QUAL + r"out\s+" + _QUAL + r"(?P<type>\w+)\s+(?P<decl>.+)", re.S)
_OUT_NAME = re.compile(r"\w+\s*(?:\[\s*(?P<count>[^\]]*?)\s*\])?")
_LOCATION = re.compile(r"\blocation\s*=\s*(\w+)")


def active_outputs(text: str) -> set[int] | None:
    """The output locations a fragment shader declares after the preprocessor, or None when they cannot
    be told without the GLSL compiler (an output without ``layout(location = N)`` beside others, several
    names in one declaration, an array sized by a macro, a location that is not a number)."""
    types = active_output_types(text)
    return None if types is None else set(types)


def active_output_types(text: str) -> dict[int, str] | None:
    """Each declared output location's GLSL type (``vec4``, ``uvec4``, ...), or None as for
    :func:`active_outputs`."""
    located: dict[int, str] = {}
    unlocated: list[str] = []
    for statement in _global_statements(text):
        m = _OUT.fullmatch(statement)
        if m is None:
            continue
        name = _OUT_NAME.fullmatch(m.group("decl").strip())
        if name is None:
            return None  # `out vec4 a, b` and the like
        count_text = name.group("count")
        if count_text is not None and not count_text.isdigit():
            return None
        count = int(count_text) if count_text is not None else 1
        if m.group("args") is None:
            unlocated += [m.group("type")] * count
            continue
        loc = _LOCATION.search(m.group("args"))
        if loc is None or not loc.group(1).isdigit():
            return None
        first = int(loc.group(1))
        located.update({i: m.group("type") for i in range(first, first + min(count, 64))})
    if not unlocated:
        return located
    return {0: unlocated[0]} if len(unlocated) == 1 and not located else None


def _global_statements(text: str) -> list[str]:
    """The live code (inactive #if branches, comments and directives removed) cut at ``;``, ``{`` and
    ``}``, each piece stripped: a declaration is one piece, and a function's parameters never start one."""
    cond = Conditions()
    live: list[str] = []
    for line in text.splitlines():
        directive = cond.feed(line) or line.lstrip().startswith("#")
        live.append(";" if directive or not cond.active else line)
    code = re.sub(r"/\*.*?\*/", " ", "\n".join(live), flags=re.S)
    code = re.sub(r"//[^\n]*", " ", code)
    return [piece.strip() for piece in re.split(r"[;{}]", code)]


_VARYING = re.compile(r"(?:layout\s*\([^)]*\)\s*)?" + _QUAL + r"(?P<dir>in|out)\s+" + _QUAL
                      + r"(?P<type>\w+)\s+(?P<name>\w+)\s*(?P<array>\[[^\]]*\])?", re.S)
_BLOCK_START = re.compile(r"(?:layout\s*\([^)]*\)\s*)?" + _QUAL + r"(?:in|out)\s+\w+")


def stage_interface(text: str, direction: str) -> dict[str, str] | None:
    """The live code's global ``in`` or ``out`` variables: name -> type (with its array size). None when
    they cannot be told without the GLSL compiler (an interface block, several names in one declaration):
    a check built on this then says nothing rather than something wrong."""
    out: dict[str, str] = {}
    for statement in _global_statements(text):
        if not re.match(rf"(?:layout\s*\([^)]*\)\s*)?{_QUAL}{direction}\b", statement):
            continue
        m = _VARYING.fullmatch(statement)
        if m is None:
            return None if _BLOCK_START.fullmatch(statement) or "," in statement else out
        out[m.group("name")] = m.group("type") + (re.sub(r"\s+", "", m.group("array")) if m.group("array") else "")
    return out


def active_declarations(text: str) -> dict[str, str]:
    """Sampler and image uniforms that survive the preprocessor: name -> GLSL type."""
    cond = Conditions()
    out: dict[str, str] = {}
    macros: dict[str, str] = {}  # a type given by a define (the pass's `defines: {TEX_T: sampler2DArray}`)
    for line in text.splitlines():
        if cond.active and (m := _DEFINE.match(line.split("//", 1)[0])):
            macros[m.group("name")] = m.group("value")
        if cond.feed(line) or not cond.active:
            continue
        code = line.split("//", 1)[0]
        for d in _DECL.finditer(code):
            glsl_type = _expand(d.group("type"), macros)
            if _OPAQUE.fullmatch(glsl_type):
                out[d.group("name")] = glsl_type
    return out


def _expand(token: str, macros: dict[str, str]) -> str:
    """A one-token macro replaced by its value, as the GLSL preprocessor would (a few levels: no cycle hangs)."""
    for _ in range(8):
        if token not in macros or macros[token] == token:
            break
        token = macros[token]
    return token


_live_code = live_code


def active_identifier_counts(text: str) -> Counter[str]:
    """How often each identifier occurs in the live code, ``#define`` bodies included (a name used only
    through a macro still counts) and comments excluded. An image uniform counted once is declared and
    never used: its pass cannot store to it, whatever the driver's compiler keeps."""
    return Counter(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", _live_code(text)))


_IMAGE_CALL = re.compile(r"\b(imageLoad|imageStore|imageAtomic[A-Za-z]*)\s*\(\s*([A-Za-z_][A-Za-z0-9_]*)\b")


def active_image_calls(text: str) -> dict[str, set[str]]:
    """Image uniforms the live code reads or writes by name: name -> {"load", "store"} (an atomic does
    both). Through a function parameter is beyond it: only what the shader says outright."""
    out: dict[str, set[str]] = {}
    for m in _IMAGE_CALL.finditer(_live_code(text)):
        fn = m.group(1)
        kinds = {"load"} if fn == "imageLoad" else {"store"} if fn == "imageStore" else {"load", "store"}
        out.setdefault(m.group(2), set()).update(kinds)
    return out
