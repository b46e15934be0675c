"""The examples the docs walk through (``examples/`` in a checkout, package data in a wheel), listed and
copied out so that a user who installed the wheel can follow the tutorials and edit their own copy.

An example is a folder (a pipeline YAML beside its shaders: ``fog``, ``bloom``, ...) or a single YAML
file (``batch``). Copying never overwrites: a destination that exists is an error, so a user's edited
copy is never lost to a second ``rgraph examples fog``.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass
from pathlib import Path

from ..core.errors import Loc, UsageError
from ..core.paths import is_dir, is_file
from .builtins import BUILTIN_EXAMPLES, summary
from .expr import suggest

__all__ = ["Example", "list_examples", "copy_example"]

_SOURCES = (".yaml", ".frag", ".vert", ".comp", ".glsl")


@dataclass(frozen=True)
class Example:
    name: str
    path: Path  # the folder, or the file of a one-file example
    description: str
    files: tuple[str, ...]  # relative to ``path`` (a folder) or its own name


def list_examples() -> list[Example]:
    """Every shipped example, by name."""
    if not is_dir(BUILTIN_EXAMPLES):
        return []
    out = []
    for p in sorted(BUILTIN_EXAMPLES.iterdir()):
        if is_dir(p):
            files = tuple(sorted(f.name for f in p.iterdir() if is_file(f) and f.suffix in _SOURCES))
            main = p / f"{p.name}.yaml"
            if files:
                out.append(Example(p.name, p, summary(main if is_file(main) else p / files[0]), files))
        elif p.suffix == ".yaml" and is_file(p):
            out.append(Example(p.stem, p, summary(p), (p.name,)))
        elif p.suffix == ".ipynb" and is_file(p):
            out.append(Example(p.stem, p, _notebook_summary(p), (p.name,)))
    return out


def copy_example(name: str, dest: str | Path | None = None) -> Path:
    """Copy example ``name`` to ``dest`` (default: ``./NAME`` for a folder, ``./NAME.yaml`` for a file);
    the path written. A destination that already exists is a usage error: nothing is overwritten."""
    known = {e.name: e for e in list_examples()}
    ex = known.get(name)
    if ex is None:
        raise UsageError.at(Loc("examples", 1, 1), f"no example {name!r}{suggest(name, known)}; there are: "
                            f"{', '.join(known) or 'none'}", "unknown-example")
    target = _destination(ex.path, dest)
    if target.exists():
        raise UsageError.at(Loc(str(target)), "exists already: rgraph never overwrites a copy you may have edited; "
                            "give another destination with --to", "exists")
    try:
        if is_dir(ex.path):
            target.mkdir(parents=True)
            for f in ex.files:
                shutil.copyfile(ex.path / f, target / f)
        else:
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(ex.path, target)
    except OSError as exc:
        raise UsageError.at(Loc(str(target)), f"cannot write: {exc.strerror}", "io") from None
    return target


def _destination(example: Path, dest: str | Path | None) -> Path:
    """Where a copy goes: ``./NAME`` by default; into ``dest`` when it is a folder that exists (as ``cp``
    does), and for a one-file example also when ``dest`` is not named like a YAML file (``--to ex`` wrote a
    file called ``ex``); else ``dest`` itself."""
    if dest is None:
        return Path(example.name)
    d = Path(dest)
    if is_dir(d) or (not is_dir(example) and d.suffix.lower() not in (".yaml", ".yml", ".ipynb")):
        return d / example.name
    return d


def _notebook_summary(path: Path) -> str:
    """A notebook's first markdown line after its title (its first cell says what it does)."""
    try:
        cells = json.loads(path.read_text(encoding="utf-8")).get("cells", [])
    except (OSError, UnicodeError, ValueError, AttributeError):
        return ""
    for cell in cells:
        if isinstance(cell, dict) and cell.get("cell_type") == "markdown":
            text = "".join(cell.get("source", "")) if isinstance(cell.get("source"), list) else str(cell.get("source", ""))
            lines = [x.strip() for x in text.splitlines() if x.strip() and not x.startswith("#")]
            return lines[0].split(". ")[0].rstrip(".") if lines else ""
    return ""

