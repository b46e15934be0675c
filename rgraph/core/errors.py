"""One exception tree and the diagnostic record every stage reports with.

Every user-facing error carries at least one :class:`Diagnostic` with a
``file:line:col`` location so the CLI can print actionlint-style lines
(``FILE:LINE:COL: error: message [rule-id]``) and never a traceback.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from typing import Literal

__all__ = [
    "Loc",
    "Diagnostic",
    "Severity",
    "RGraphError",
    "YAMLError",
    "PipelineError",
    "SceneError",
    "ShaderError",
    "ExecutionError",
    "ImageError",
    "UsageError",
    "format_diagnostics",
    "unique",
]

Severity = Literal["error", "warning", "note"]
MAX_MESSAGE_CHARS = 400


@dataclass(frozen=True, order=True)
class Loc:
    """A 1-based position in a source file (``line=0`` means the whole file)."""

    file: str
    line: int = 0
    col: int = 0
    path: str = ""  # where there is no text to point into (a pipeline given as a mapping): "passes.blur.repeat"

    def __str__(self) -> str:
        if self.path:
            return f"{self.file}:{self.path}"
        if self.line <= 0:
            return self.file
        return f"{self.file}:{self.line}:{self.col}"

    def shifted(self, cols: int) -> Loc:
        """The same line, ``cols`` characters further right (for sub-expressions)."""
        return Loc(self.file, self.line, self.col + cols, self.path)


@dataclass(frozen=True)
class Diagnostic:
    """One finding: where, how bad, what, and the rule that fired."""

    loc: Loc
    severity: Severity
    message: str
    rule: str
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        # one line, of a readable length, whatever value a message quotes (a 400-digit number, a long name)
        msg = " ".join(self.message.split())
        if len(msg) > MAX_MESSAGE_CHARS:
            msg = msg[: MAX_MESSAGE_CHARS - 25] + " ... " + msg[-20:]
        object.__setattr__(self, "message", msg)

    def text(self) -> str:
        return f"{self.loc}: {self.severity}: {self.message} [{self.rule}]"

    def github(self) -> str:
        kind = {"error": "error", "warning": "warning", "note": "notice"}[self.severity]
        msg = self.message.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
        return (
            f"::{kind} file={self.loc.file},line={max(self.loc.line, 1)},"
            f"col={max(self.loc.col, 1)},title={self.rule}::{msg}"
        )

    def as_dict(self) -> dict[str, object]:
        d = asdict(self)
        loc: dict[str, object] = {"file": self.loc.file, "line": self.loc.line, "col": self.loc.col}
        if self.loc.path:
            loc["path"] = self.loc.path
        d["loc"] = loc
        d["notes"] = list(self.notes)
        return d


def unique(diags: Iterable[Diagnostic]) -> list[Diagnostic]:
    """Each finding once, in first-seen order: the copies of a ``repeat:`` pass, two passes sharing one
    shader, or a check run by both the compiler and the GL layer report the same line once."""
    return list(dict.fromkeys(diags))


def format_diagnostics(diags: Iterable[Diagnostic], fmt: str = "text") -> str:
    """Render diagnostics as ``text`` (one line each), ``json`` or ``github`` annotations."""
    diags = unique(diags)
    if fmt == "json":
        return json.dumps([d.as_dict() for d in diags], indent=2)
    if fmt == "github":
        return "\n".join(d.github() for d in diags)
    return "\n".join(d.text() for d in diags)


class RGraphError(Exception):
    """Base of every error rgraph raises on purpose; carries its diagnostics."""

    exit_code: int = 2

    def __init__(self, diagnostics: Diagnostic | Iterable[Diagnostic] | str, rule: str = "error") -> None:
        if isinstance(diagnostics, str):
            diagnostics = [Diagnostic(Loc("rgraph"), "error", diagnostics, rule)]
        elif isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics: list[Diagnostic] = unique(diagnostics)
        super().__init__(format_diagnostics(self.diagnostics))

    @classmethod
    def at(cls, loc: Loc, message: str, rule: str) -> RGraphError:
        """Build the error for a single located problem."""
        return cls(Diagnostic(loc, "error", message, rule))


class YAMLError(RGraphError):
    """The file is not readable, well-formed, safe YAML."""


class PipelineError(RGraphError):
    """A pipeline file is invalid: schema, graph or hazard errors."""


class SceneError(RGraphError):
    """A scene file, mesh or texture is invalid."""


class ShaderError(RGraphError):
    """A shader is missing, escapes the shader roots, or fails to compile."""


class ExecutionError(RGraphError):
    """The GL executor could not run a plan (context, allocation, GL error)."""


class ImageError(RGraphError):
    """An image could not be read, written or compared."""


class UsageError(RGraphError):
    """A command-line argument is invalid (``--size``, ``--set``, ``--aov`` …)."""
