"""Filesystem questions that never raise: a name over 255 bytes, a FIFO or a folder where a file is
expected are answers (False), not ``OSError`` tracebacks."""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from .limits import MAX_NAME_BYTES

__all__ = ["is_file", "is_dir", "too_long", "why_not_a_file", "cache_root", "inside", "MAX_NAME_BYTES"]



def inside(path: str | os.PathLike[str], roots: Iterable[str | os.PathLike[str]]) -> bool:
    """Whether ``path``, links resolved, is one of ``roots`` or lies under one: the confinement every path a
    file names obeys (extends/include, shader includes, what a viewer script writes, a batch row's output)."""
    real = Path(path).resolve()
    return any(real == r or r in real.parents for r in (Path(root).resolve() for root in roots))


def too_long(p: str | os.PathLike[str]) -> bool:
    """Does any component of ``p`` exceed what a file system allows?"""
    return any(len(os.fsencode(part)) > MAX_NAME_BYTES for part in Path(p).parts)


def is_file(p: str | os.PathLike[str]) -> bool:
    """A regular file (not a folder, FIFO or device) that exists; False for any name the OS refuses."""
    try:
        return not too_long(p) and stat.S_ISREG(os.stat(p).st_mode)
    except (OSError, ValueError):
        return False


def is_dir(p: str | os.PathLike[str]) -> bool:
    try:
        return not too_long(p) and Path(p).is_dir()
    except (OSError, ValueError):
        return False


def why_not_a_file(p: str | os.PathLike[str], what: str) -> str:
    """Why ``p`` cannot be read as ``what`` ("a pipeline file"), in the words of a one-line error."""
    if not str(p):
        return "an empty file name"
    if too_long(p):
        return f"a file or folder name is longer than {MAX_NAME_BYTES} bytes"
    try:
        mode = os.stat(p).st_mode
    except FileNotFoundError:
        return f"no such {what}"
    except OSError as exc:
        return f"cannot read it: {exc.strerror}"
    if stat.S_ISDIR(mode):
        return f"a folder, not {_a(what)}"
    if not stat.S_ISREG(mode):
        return f"not a regular file (a pipe or a device), not {_a(what)}"
    return f"cannot read it as {_a(what)}"


def _a(what: str) -> str:
    """``pipeline file`` -> ``a pipeline file`` (callers name kinds bare: "no such pipeline file")."""
    return what if what.split(" ")[0] in ("a", "an", "the") else f"{'an' if what[:1] in 'aeiou' else 'a'} {what}"


def cache_root() -> Path:
    """The user cache folder: ``$RGRAPH_CACHE_DIR``, else platformdirs' (XDG's without it)."""
    env = os.environ.get("RGRAPH_CACHE_DIR")
    if env:
        return Path(env)
    try:
        import platformdirs
    except ImportError:  # a dependency, but an environment without it still caches where XDG says
        return Path(os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")) / "rgraph"
    return Path(platformdirs.user_cache_dir("rgraph"))
