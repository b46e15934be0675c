"""The other ``rgraph``: an unrelated project owns that name on the package index, with its own ``rgraph``
import package and ``rgraph`` command. Installed beside ``rgraph-gl`` in one environment, the two write into
the same ``site-packages/rgraph/`` folder and neither works; ``import rgraph`` says so in one line instead of
failing somewhere inside. Only the standard library, and one folder listing: it runs on every import."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["foreign_rgraph", "conflict_message"]


def foreign_rgraph(folder: Path | None = None) -> str | None:
    """``"rgraph 0.5.0"`` when the other project's metadata (``rgraph-<version>.dist-info``) lies in the folder
    this package was imported from (``site-packages``); None otherwise (a source tree, an editable install)."""
    where = folder if folder is not None else Path(__file__).absolute().parents[2]
    try:
        with os.scandir(where) as entries:
            for e in entries:
                name = e.name
                if name.startswith("rgraph-") and name.endswith(".dist-info") and name[7:8].isdigit():
                    return f"rgraph {name[len('rgraph-'):-len('.dist-info')]}"
    except OSError:
        return None
    return None


def conflict_message(other: str) -> str:
    return (f"rgraph: the unrelated package '{other}' (pip's 'rgraph') is installed in this environment and shares "
            "the import name 'rgraph' with rgraph-gl: run `pip uninstall rgraph` then `pip install --force-reinstall "
            "rgraph-gl`, or use separate environments")
