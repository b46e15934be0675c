"""Live reload: the files a pipeline, its shaders and its scene came from, polled by modification time.

A poll stats every watched file (tens of files: microseconds), at most once per ``interval`` seconds, so
the cost per frame stays bounded whatever the frame rate.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from ..compiler.plan import Plan
from ..lang.loader import LoadedPipeline

__all__ = ["Watcher", "pipeline_files", "shader_files"]

Stamp = tuple[int, int] | None


def _stamp(p: Path) -> Stamp:
    try:
        st = os.stat(p)
    except OSError:
        return None
    return st.st_mtime_ns, st.st_size


def pipeline_files(lp: LoadedPipeline) -> list[Path]:
    """The pipeline file, what it extends and the fragments it includes."""
    return sorted({Path(f).resolve() for f in [lp.path, *lp.files] if Path(f).suffix in (".yaml", ".yml")})


def shader_files(plan: Plan) -> list[Path]:
    """Every shader file the plan's passes read, ``#include``d ones too."""
    out: set[Path] = set()
    for p in plan.passes:
        for src in p.sources.values():
            out.update(Path(f) for f in getattr(src, "files", []))
        out.update(Path(f).resolve() for f in p.shaders.values())
    return sorted(out)


class Watcher:
    """Files in named groups (``pipeline``, ``shaders``, ``scene``); :meth:`poll` names the groups that changed."""

    def __init__(self, interval: float = 0.05) -> None:
        self.interval = interval
        self._files: dict[Path, tuple[str, Stamp]] = {}
        self._last = -1e9
        self.polls = 0

    def watch(self, group: str, files: Iterable[Path]) -> None:
        """Add files to a group (already watched ones keep their stamps: a change not yet seen stays pending)."""
        for f in files:
            p = Path(f)
            if p not in self._files:
                self._files[p] = (group, _stamp(p))

    @property
    def files(self) -> list[Path]:
        return list(self._files)

    def poll(self, now: float, force: bool = False) -> set[str]:
        if not force and now - self._last < self.interval:
            return set()
        self._last = now
        self.polls += 1
        changed: set[str] = set()
        for p, (group, old) in self._files.items():
            new = _stamp(p)
            if new != old:
                self._files[p] = (group, new)
                changed.add(group)
        return changed
