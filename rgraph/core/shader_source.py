"""Preprocessed GLSL as the compiler hands it to the GL layer, and what maps a driver's words back to it:
the files its source-string numbers refer to, a compile log turned into located diagnostics, where a block
is declared. The compiler makes these (``rgraph/lang/shaders.py`` preprocesses); the GL layer reads them,
so they live below both.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from .errors import Diagnostic, Loc
from .glsl_cond import Conditions

__all__ = ["ShaderSource", "map_compile_log", "block_declaration", "MAX_SHADER_ERRORS"]


@dataclass
class ShaderSource:
    """Preprocessed GLSL: the text, and the files its source-string numbers refer to."""

    text: str
    files: list[Path] = field(default_factory=list)
    display: list[str] = field(default_factory=list)


_LOG_PATTERNS = [
    re.compile(r"^(?P<src>\d+):(?P<line>\d+)\((?P<col>\d+)\):\s*(?P<msg>.*)$"),  # Mesa
    re.compile(r"^(?P<src>\d+)\((?P<line>\d+)\)\s*:\s*(?P<msg>.*)$"),  # NVIDIA
    re.compile(r"^ERROR:\s*(?P<src>\d+):(?P<line>\d+):\s*(?P<msg>.*)$"),  # AMD / others
]


MAX_SHADER_ERRORS = 10  # lines reported for one shader's log: the first mistakes, not the cascade


def map_compile_log(log: str, src: ShaderSource, fallback: Loc) -> list[Diagnostic]:
    """Turn a driver's compile log into located diagnostics (errors only), one a source line.

    A compiler's log cascades: after ``u_threshold' undeclared`` Mesa reports the operator, then
    ``no matching function for call to max(error, float); candidates are:`` and 28 candidate lines, all
    on the same source line. Only the first error of each source line is kept (the count of the rest is
    appended), the candidate list with it, and at most MAX_SHADER_ERRORS lines in all."""
    located = [d for d in (_log_line(raw, src, fallback) for raw in log.splitlines()) if d is not None]
    errors = [d for d in located if d.severity == "error"]
    if not errors:  # no source location: a link error ("Program\n===\nerror: fragment shader input ...")
        lines = [l.strip() for l in log.splitlines() if l.strip()]
        said = [re.sub(r"(?i)^error\s*(C\d+)?\s*:\s*", "", l) for l in lines if re.match(r"(?i)error\b", l)]
        link = bool(lines) and "linker failed" in lines[0].lower()
        text = (said[0] if said else lines[0] if lines else "shader failed to compile")[:300]
        return [Diagnostic(fallback, "error", f"linking the program: {text}" if link and said else text, "shader-compile")]
    by_line: dict[tuple[str, int], list[Diagnostic]] = {}
    for d in errors:
        by_line.setdefault((d.loc.file, d.loc.line), []).append(d)
    out: list[Diagnostic] = []
    for same in by_line.values():
        first, more = same[0], _real_errors(same) - 1
        msg = re.sub(r";?\s*candidates are:$", "", first.message)  # the list of overloads is not repeated
        msg = msg + (f" (and {more} more error{'s' if more > 1 else ''} on this line)" if more > 0 else "")
        out.append(Diagnostic(first.loc, "error", msg, first.rule))
    if len(out) > MAX_SHADER_ERRORS:
        last = out[MAX_SHADER_ERRORS - 1]
        out[MAX_SHADER_ERRORS - 1] = Diagnostic(last.loc, "error", last.message + f" (and {len(out) - MAX_SHADER_ERRORS} "
                                                "more lines with errors)", last.rule)
        out = out[:MAX_SHADER_ERRORS]
    return out


def _real_errors(same_line: list[Diagnostic]) -> int:
    """How many of one line's log entries are errors of their own: the overload candidates a driver lists
    under ``... candidates are:`` (``vec3 max(vec3, float)``, one a line) are part of the error above them."""
    n, listing = 0, False
    for d in same_line:
        text = d.message.strip()
        if listing and re.fullmatch(r"[\w\s]+\([\w\s,\[\]]*\)", text):
            continue
        listing = text.endswith("candidates are:")
        n += 1
    return n


def _log_line(raw: str, src: ShaderSource, fallback: Loc) -> Diagnostic | None:
    raw = raw.strip()
    for pat in _LOG_PATTERNS:
        m = pat.match(raw)
        if not m:
            continue
        n = int(m.group("src"))
        file = src.display[n] if n < len(src.display) else fallback.file
        col = int(m.groupdict().get("col") or 1)
        msg = m.group("msg")
        sev: Literal["error", "warning"] = "warning" if re.match(r"(?i)warning", msg) else "error"
        msg = re.sub(r"(?i)^(error|warning)\s*(C\d+)?\s*:?\s*", "", msg)
        return Diagnostic(Loc(file, int(m.group("line")), max(col, 1)), sev, msg, "shader-compile")
    return None


_LINE_MARK = re.compile(r"^\s*#\s*line\s+(\d+)\s+(\d+)")


def block_declaration(src: ShaderSource, name: str) -> Loc | None:
    """Where the live code declares the interface block ``name`` (``uniform Frame {``, ``buffer Objects``):
    the block name's ``file:line:col`` in the file it came from, through the ``#line`` markers."""
    return live_declaration(src, re.compile(rf"\b(?:uniform|buffer)\s+({re.escape(name)})\b"))


def varying_declaration(src: ShaderSource, direction: str, name: str) -> Loc | None:
    """Where the live code declares the stage input or output ``name`` (``in vec2 v_uv;``)."""
    return live_declaration(src, re.compile(rf"\b{direction}\b[^;{{]*?\b({re.escape(name)})\b"))


def live_declaration(src: ShaderSource, decl: re.Pattern[str]) -> Loc | None:
    """The first live line ``decl`` matches, at its group 1, in the file it came from."""
    found = live_declarations(src, decl, first_only=True)
    return found[0] if found else None


def live_declarations(src: ShaderSource, decl: re.Pattern[str], first_only: bool = False) -> list[Loc]:
    """Every live line ``decl`` matches, at its group 1, in the file it came from."""
    cond = Conditions()
    out: list[Loc] = []
    number, file = 0, -1  # the header (#version, the defines) comes before the first marker
    for text in src.text.splitlines():
        mark = _LINE_MARK.match(text)
        number, file = (int(mark.group(1)) - 1, int(mark.group(2))) if mark else (number, file)
        number += not mark
        if mark or cond.feed(text) or not cond.active or not 0 <= file < len(src.display):
            continue
        found = decl.search(text.split("//", 1)[0])
        if found:
            out.append(Loc(src.display[file], number, found.start(1) + 1))
            if first_only:
                break
    return out


def live_code(text: str) -> str:
    """The code the preprocessor keeps (``#define`` bodies included), comments removed."""
    cond = Conditions()
    live: list[str] = []
    for line in text.splitlines():
        directive = cond.feed(line)
        if not cond.active or (not directive and line.lstrip().startswith("#")):
            continue
        live.append(line)
    code = re.sub(r"/\*.*?\*/", " ", "\n".join(live), flags=re.S)
    return re.sub(r"//[^\n]*", " ", code)


def member_is_read(sources: list[ShaderSource], uniform: str) -> bool:
    """Whether the live code reads the struct member ``uniform`` names (``light.position``,
    ``lights[2].color``): the member by name, or the whole struct (passed or copied as one). Drivers
    disagree on which members of a used struct are active (Mesa: all of them, NVIDIA: those read), so a
    check of what must be set asks the code, not the driver's list."""
    parts = re.split(r"(?:\[\d+\])?\.", uniform)
    if len(parts) < 2:
        return True
    struct, member = re.sub(r"\[\d+\]$", "", parts[0]), parts[-1]
    whole = re.compile(rf"\b{re.escape(struct)}\b(?!\s*(?:\[[^\]]*\]\s*)?\.)")
    read = re.compile(rf"\b{re.escape(struct)}\s*(?:\[[^\]]*\]\s*)?\.\s*{re.escape(member)}\b")
    for src in sources:
        code = live_code(src.text)
        if read.search(code):
            return True
        uses = [m for m in whole.finditer(code) if not re.match(r"\s*;", code[m.end():])]  # not its declaration
        if any(not _is_declaration(code, m.start()) for m in uses):
            return True
    return False


def _is_declaration(code: str, at: int) -> bool:
    """Whether the name at ``at`` is being declared (``uniform Light light``), not used."""
    line = code[code.rfind("\n", 0, at) + 1:at]
    return bool(re.search(r"\buniform\b", line))
