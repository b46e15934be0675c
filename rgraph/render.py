"""One render, end to end: load, compile, execute, read back. Shared by render, bench and tradeoff."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

from .compiler.compile import compile_plan
from .compiler.plan import Plan
from .lang.loader import LoadedPipeline, load_pipeline
from .scene.data import SceneData
from .scene.load import load_scene

if TYPE_CHECKING:
    from .gl.executor import Executor

__all__ = ["RenderJob", "prepare"]


@dataclass
class RenderJob:
    """A pipeline compiled for one scene and size: ready for an executor."""

    pipeline: LoadedPipeline
    scene: SceneData
    plan: Plan

    def executor(self) -> Executor:
        """A GL executor for this job (GL is imported only here, so planning never loads it)."""
        from .gl.executor import Executor

        return Executor(self.plan, self.scene, self.pipeline)


def prepare(pipeline: str | LoadedPipeline, scene: str | SceneData, size: tuple[int, int],
            overrides: Sequence[str] = (), aovs: Sequence[str] | Literal["all"] = ()) -> RenderJob:
    lp = pipeline if isinstance(pipeline, LoadedPipeline) else load_pipeline(pipeline)
    sd = scene if isinstance(scene, SceneData) else load_scene(scene)
    plan = compile_plan(lp, overrides=overrides, features=sd.features(), size=size, aovs=aovs)
    return RenderJob(lp, sd, plan)
