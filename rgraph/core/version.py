"""rgraph's version, from one place: the installed distribution's metadata (``rgraph-gl``), or, in a source
tree that was never installed (on ``PYTHONPATH``), the ``version`` line of its ``pyproject.toml``."""

from __future__ import annotations

import re
from functools import lru_cache
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

__all__ = ["package_version", "DISTRIBUTION"]

# the name on the package index (``pip install rgraph-gl``): ``rgraph`` there is another project; the
# import package and the command stay ``rgraph``
DISTRIBUTION = "rgraph-gl"


@lru_cache(maxsize=1)
def package_version() -> str:
    try:
        return version(DISTRIBUTION)
    except PackageNotFoundError:
        pyproject = Path(__file__).resolve().parents[2] / "pyproject.toml"
        try:
            found = re.search(r'^version\s*=\s*"([^"]+)"', pyproject.read_text(), re.M)
        except OSError:
            found = None
        return f"{found.group(1)}+source" if found else "0+unknown"
