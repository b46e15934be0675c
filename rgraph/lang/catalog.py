"""What ships with rgraph, by kind and name: the built-in pipelines, scenes, studies and examples that
``rgraph list`` prints, ``rgraph.builtins()`` returns and every not-found error points to.

A built-in is named as the command line takes it (``full``, ``default``) and described by its file's
``description:`` or, failing that, the first sentence of its leading comment block.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..core.errors import Loc, UsageError
from ..core.paths import is_dir
from .builtins import BUILTIN_PIPELINES, BUILTIN_SCENES, BUILTIN_STUDIES, display_path, summary
from .expr import suggest

__all__ = ["Builtin", "KINDS", "builtins"]

KINDS = ("pipelines", "scenes", "studies", "examples")


@dataclass(frozen=True)
class Builtin:
    """One shipped file: its kind, the name commands take, a one-line summary, where it lives
    (``builtin:pipelines/full.yaml``: never a machine's site-packages path)."""

    kind: str
    name: str
    summary: str
    location: str


def builtins(kind: str | None = None) -> list[Builtin]:
    """Every built-in of ``kind`` (one of :data:`KINDS`), or of all kinds, sorted by kind then name."""
    if kind is not None and not isinstance(kind, str):
        raise UsageError.at(Loc("kind", 1, 1), f"kind must be one of {', '.join(KINDS)} (a str), got "
                            f"{type(kind).__name__} {kind!r:.40}", "bad-argument")
    if kind is not None and kind not in KINDS:
        raise UsageError.at(Loc("kind", 1, 1), f"no kind of built-in {kind!r}{suggest(kind, KINDS)}; "
                            f"there are: {', '.join(KINDS)}", "unknown-kind")
    out: list[Builtin] = []
    for k in KINDS if kind is None else (kind,):
        out += _examples() if k == "examples" else _files(k, _FOLDERS[k])
    return out


_FOLDERS = {"pipelines": BUILTIN_PIPELINES, "scenes": BUILTIN_SCENES, "studies": BUILTIN_STUDIES}


def _files(kind: str, folder: Path) -> list[Builtin]:
    if not is_dir(folder):
        return []
    return [Builtin(kind, p.stem, summary(p), _location(p)) for p in sorted(folder.glob("*.yaml")) if not p.name.startswith(".")]


def _examples() -> list[Builtin]:
    from .examples import list_examples

    return [Builtin("examples", e.name, e.description, _location(e.path)) for e in list_examples()]


def _location(p: Path) -> str:
    shown = display_path(p)
    return shown if shown.startswith("builtin:") else f"builtin:{shown}"

