"""rgraph: a data-driven render graph.

YAML pipeline -> pydantic models -> compiled :class:`Plan` (order, culling,
barriers, lifetimes, aliasing) -> GL executor -> EXR. Only the executor
imports moderngl; everything before it runs anywhere.
"""

from __future__ import annotations

from .compiler.compile import compile_plan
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
from .lang.loader import LoadedPipeline, load_pipeline
from .scene.data import Features, SceneData
from .scene.load import load_scene

__all__ = [
    "Plan", "compile_plan", "load_pipeline", "LoadedPipeline", "load_scene", "SceneData", "Features",
    "Diagnostic", "Loc", "RGraphError", "YAMLError", "PipelineError", "SceneError", "ShaderError",
    "ExecutionError", "ImageError", "UsageError",
]

__version__ = "0.1.0"
