"""rgraph: a data-driven render graph.

YAML pipeline -> pydantic models -> compiled :class:`Plan` (order, culling, barriers, lifetimes,
aliasing) -> GL executor -> images. The names below are the public API; each is imported on first
use, so ``import rgraph`` (and ``rgraph --help``) loads no GL, image or mesh library.
"""

from __future__ import annotations

import importlib
import sys
from typing import TYPE_CHECKING, Any

from .core.conflict import conflict_message, foreign_rgraph


def _ran_as_the_command() -> bool:
    """``rgraph ...`` (the console script) or ``python -m rgraph ...``, not a program importing rgraph."""
    argv = list(getattr(sys, "orig_argv", sys.argv))
    m = argv.index("-m") if "-m" in argv else -1
    return (bool(sys.argv) and sys.argv[0].rsplit("/", 1)[-1] == "rgraph") or (0 <= m < len(argv) - 1 and argv[m + 1] == "rgraph")


if (_other := foreign_rgraph()) is not None:  # the other project's rgraph shares this folder: nothing here is sound
    if _ran_as_the_command():  # `rgraph ...` or `python -m rgraph ...`: one line, exit 2
        print(conflict_message(_other), file=sys.stderr)
        raise SystemExit(2)
    raise ImportError(conflict_message(_other))

if TYPE_CHECKING:
    from .compiler.compile import compile_plan
    from .compiler.lint_file import lint_file
    from .compiler.plan import Plan
    from .core.errors import (
        Diagnostic,
        ExecutionError,
        ImageError,
        Loc,
        PipelineError,
        RGraphError,
        SceneError,
        ShaderError,
        UsageError,
        YAMLError,
    )
    from .images.compare import CompareResult, Tolerance, compare, compare_images
    from .images.exr import read_exr
    from .lang.catalog import Builtin, builtins
    from .lang.loader import LoadedPipeline, load_pipeline
    from .renderer import Camera, Frame, Renderer, RenderJob
    from .scene.data import Features, SceneData
    from .scene.load import load_scene

# public name -> the module that defines it
_EXPORTS: dict[str, str] = {
    "compile_plan": "compiler.compile", "lint_file": "compiler.lint_file", "Plan": "compiler.plan",
    "load_pipeline": "lang.loader", "LoadedPipeline": "lang.loader",
    "load_scene": "scene.load", "SceneData": "scene.data", "Features": "scene.data", "Camera": "renderer",
    "Renderer": "renderer", "Frame": "renderer", "RenderJob": "renderer",
    "compare": "images.compare", "compare_images": "images.compare", "builtins": "lang.catalog",
    "Builtin": "lang.catalog", "Tolerance": "images.compare", "CompareResult": "images.compare",
    "read_exr": "images.exr",
    **{name: "core.errors" for name in ("Diagnostic", "Loc", "RGraphError", "YAMLError", "PipelineError", "SceneError",
                                        "ShaderError", "ExecutionError", "ImageError", "UsageError")},
}

# a literal list: type checkers (mypy --strict on `from rgraph import Renderer`) read no computed __all__
__all__ = [
    "Builtin", "CompareResult", "Camera", "Diagnostic", "ExecutionError", "Features", "Frame", "ImageError", "LoadedPipeline",
    "Loc", "PipelineError", "Plan", "RGraphError", "RenderJob", "Renderer", "SceneData", "SceneError", "ShaderError",
    "Tolerance", "UsageError", "YAMLError", "__version__", "builtins", "compare", "compare_images", "compile_plan", "lint_file",
    "load_pipeline", "load_scene", "read_exr",
]


def __getattr__(name: str) -> Any:
    if name == "__version__":
        from .core.version import package_version

        return package_version()
    if name in _EXPORTS:
        value = getattr(importlib.import_module(f".{_EXPORTS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'rgraph' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_EXPORTS])
