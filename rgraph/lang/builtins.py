"""Where the built-in pipelines, shaders, scenes, studies and examples live, and how paths are shown in messages.

In a source checkout they are the repository's top-level ``pipelines/``, ``shaders/``, ``scenes/`` and
``benchmarks/studies/`` (and ``examples/``); an installed wheel carries the same files as package data under
``rgraph/builtin/`` (see ``pyproject.toml``). Either way the names resolve the same.
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path

import yaml

from ..core.errors import Loc, YAMLError
from ..core.paths import is_dir, is_file, why_not_a_file

__all__ = ["BUILTIN_ROOT", "BUILTIN_PIPELINES", "BUILTIN_SHADERS", "BUILTIN_SCENES", "BUILTIN_STUDIES", "BUILTIN_SUITES",
           "BUILTIN_EXAMPLES",
           "builtin_names", "not_found_hint", "builtin_or_file", "summary",
           "find_builtin", "display_path"]

_PACKAGE = Path(__file__).resolve().parents[1]


def _builtin_dirs() -> tuple[Path, Path, Path, Path, Path, Path]:
    packaged = _PACKAGE / "builtin"
    if is_dir(packaged / "pipelines"):  # an installed wheel
        return (packaged / "pipelines", packaged / "shaders", packaged / "scenes", packaged / "studies",
                packaged / "suites", packaged / "examples")
    root = _PACKAGE.parent  # a source checkout (or an editable install of one)
    return (root / "pipelines", root / "shaders", root / "scenes", root / "benchmarks" / "studies",
            root / "benchmarks" / "suites", root / "examples")


BUILTIN_PIPELINES, BUILTIN_SHADERS, BUILTIN_SCENES, BUILTIN_STUDIES, BUILTIN_SUITES, BUILTIN_EXAMPLES = _builtin_dirs()
BUILTIN_ROOT = BUILTIN_PIPELINES.parent
_BUILTIN_PREFIX = "builtin:" if BUILTIN_ROOT == _PACKAGE / "builtin" else ""
_BUILTIN_DIRS = (BUILTIN_PIPELINES, BUILTIN_SHADERS, BUILTIN_SCENES, BUILTIN_STUDIES, BUILTIN_SUITES, BUILTIN_EXAMPLES)


def find_builtin(name: str, folder: Path) -> Path | None:
    """``name`` as given, or ``folder/name[.yaml]`` for built-in pipelines, scenes and studies."""
    p = Path(name)
    if is_file(p):
        return p
    for cand in (folder / name, folder / f"{name}.yaml"):
        if is_file(cand):
            return cand
    return None


def display_path(p: Path) -> str:
    """A short path for messages, plans and metadata: a built-in file by its place among the built-ins
    (``builtin:pipelines/deferred.yaml`` installed, ``pipelines/deferred.yaml`` in a checkout; wherever the
    package is installed: no site-packages path in a dataset), another relative to the working directory
    when inside it."""
    real = p.resolve()
    if any(real.is_relative_to(d.resolve()) for d in _BUILTIN_DIRS):
        # installed, a built-in is no file of the user's: "builtin:pipelines/deferred.yaml"; in a checkout
        # the same words are its path from the repository's root, where one edits it
        return _BUILTIN_PREFIX + str(real.relative_to(BUILTIN_ROOT.resolve()))
    try:
        return str(real.relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)


def builtin_names(folder: Path) -> list[str]:
    """The built-ins of a folder, by the names the command line takes (``ssao``, ``default``)."""
    return sorted(p.stem for p in folder.glob("*.yaml") if not p.name.startswith(".")) if is_dir(folder) else []


def not_found_hint(name: str, kind: str, folder: Path, other_kind: str, other_folder: Path) -> str:
    """What to add to "no such pipeline file": that ``name`` is a built-in of the other kind (the two
    arguments swapped: ``rgraph render default deferred``), or the built-in it misspells."""
    if "/" not in name and name in builtin_names(other_folder):
        return (f" ({name!r} is a built-in {other_kind}, not a {kind}: give it as the {other_kind.upper()} argument, "
                f"rgraph render PIPELINE SCENE)")
    # a bare name that is none: the built-ins listed (a newcomer learns them here); a path: just the path
    return _nor_a_builtin(name, kind, folder, list_them="/" not in name and not name.endswith((".yaml", ".yml")))


def _nor_a_builtin(name: str, kind: str, folder: Path, list_them: bool = False) -> str:
    """" (nor a built-in KIND of that name; did you mean 'x'?)", else with ``list_them`` the built-ins."""
    names = builtin_names(folder)
    close = difflib.get_close_matches(name, names, n=1, cutoff=0.6)
    if close:
        return f" (nor a built-in {kind} of that name; did you mean {close[0]!r}?)"
    if not list_them:
        return f" (nor a built-in {kind} of that name)"
    listed = _LIST_KIND.get(kind)
    more = f"; `rgraph list {listed}` describes them" if listed else ""
    return f" (nor a built-in {kind} of that name; built-in: {', '.join(names)}{more})"


_LIST_KIND = {"pipeline": "pipelines", "scene": "scenes", "study": "studies"}  # the kinds `rgraph list` takes


def builtin_or_file(name: str, folder: Path, kind: str) -> Path:
    """The file ``name``, or the built-in ``kind`` ("study", "suite") of that name; else one line naming
    the built-in ones (a wheel has no benchmarks/ folder: the name is what works everywhere)."""
    found = find_builtin(name, folder)
    if found is not None:
        return found
    why = why_not_a_file(name, f"{kind} file")
    if why.startswith("no such"):
        why += _nor_a_builtin(name, kind, folder, list_them=True)
    raise YAMLError.at(Loc(name or "''"), why, "io")


_SUMMARY_CHARS = 110
_MAX_READ = 64 * 1024  # a description is at the top: no built-in is read further


def summary(path: Path) -> str:
    """The file's ``description:``, else the first sentence of its leading comment block, on one line."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read(_MAX_READ)
    except (OSError, UnicodeError):
        return ""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        data = None
    if isinstance(data, dict) and isinstance(data.get("description"), str):
        return _clip(" ".join(data["description"].split()))
    comment = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        comment.append(line.lstrip("# ").strip())
    block = " ".join(w for w in comment if w)
    first = re.split(r"(?<=[.;])\s", block, maxsplit=1)[0]
    return _clip(first.rstrip(".;:"))


def _clip(text: str) -> str:
    return text if len(text) <= _SUMMARY_CHARS else text[: _SUMMARY_CHARS - 1].rstrip() + "…"
