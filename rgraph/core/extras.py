"""Optional dependencies, one policy: a command that needs an extra it lacks says so in one line, naming
the extra to install (``pip install 'rgraph-gl[tradeoff]'``), and exits 2 — never an internal error."""

from __future__ import annotations

import importlib
from types import ModuleType

from .errors import Loc, RGraphError
from .version import DISTRIBUTION

__all__ = ["MissingExtraError", "require", "EXTRAS"]

# import name -> (distribution, the extra that brings it)
EXTRAS: dict[str, tuple[str, str]] = {
    "embreex": ("embreex", "raytrace"),
    "matplotlib": ("matplotlib", "plots"),
    "flip_evaluator": ("flip-evaluator", "tradeoff"),
    "moderngl_window": ("moderngl-window", "view"),
    "imgui_bundle": ("imgui-bundle", "view"),
    "ray": ("ray", "batch"),
}


class MissingExtraError(RGraphError):
    """A feature needs an optional dependency that is not installed."""


def require(module: str, feature: str, extra: str | None = None) -> ModuleType:
    """``module``, imported; or a :class:`MissingExtraError` saying which extra ``feature`` needs."""
    try:
        return importlib.import_module(module)
    except ImportError:
        dist, default_extra = EXTRAS.get(module.split(".")[0], (module.split(".")[0], ""))
        extra = extra or default_extra
        how = f"pip install '{DISTRIBUTION}[{extra}]'" if extra else f"pip install {dist}"
        raise MissingExtraError.at(Loc("rgraph"), f"{feature} needs {dist}, which is not installed ({how})",
                                   "missing-extra") from None
