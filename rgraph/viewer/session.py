"""A pipeline running live: compiled, executed every frame, changed while it runs.

:class:`LiveSession` owns the loaded pipeline and scene, the plan and its executor (on the window's GL
context, or the headless one when none is given). Camera and light changes rewrite the Frame block; a
param change that leaves the graph as it is sets uniforms; anything else (another ``when:`` outcome, a
define, a format, an edited file) recompiles and builds a new executor. A failure at any step keeps the
last good executor running and leaves its diagnostics in :attr:`errors` for the overlay.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from ..compiler.compile import compile_plan
from ..compiler.plan import Plan
from ..core.errors import Diagnostic, Loc, RGraphError, UsageError
from ..gl.executor import Executor
from ..gl.live import set_plan_uniforms
from ..lang.builtins import BUILTIN_SCENES, find_builtin
from ..lang.loader import LoadedPipeline, load_pipeline
from ..renderer import Frame, RenderJob, overrides_of
from ..scene.data import LightData, SceneData
from ..scene.gpu_view import SceneGPUView
from ..scene.load import load_scene
from .camera import CameraController
from .plans import only_uniforms_differ
from .script_files import WriteBudget, bounded_replace, read_bounded
from .watch import Watcher, pipeline_files, shader_files

__all__ = ["LiveSession", "format_value"]


def format_value(v: Any) -> str:
    """A param value as ``--set`` text."""
    return overrides_of({"x": v})[0][2:]


def _diagnostics(exc: BaseException) -> list[Diagnostic]:
    if isinstance(exc, RGraphError):
        return list(exc.diagnostics)
    return [Diagnostic(Loc("viewer"), "error", f"{type(exc).__name__}: {exc}", "internal")]


class LiveSession:
    """The running pipeline; see the module's docstring."""

    def __init__(self, pipeline: str, scene: str, size: tuple[int, int], overrides: Sequence[str] = (),
                 aovs: Sequence[str] | str = (), ctx: Any = None, allow_paths: Sequence[str] = (),
                 poll_interval: float = 0.05) -> None:
        self.pipeline_src, self.scene_src, self.size, self.aovs = pipeline, scene, size, aovs
        self.ctx, self.allow_paths = ctx, list(allow_paths)
        self.overrides: dict[str, str] = dict(o.split("=", 1) for o in overrides)
        self.errors: list[Diagnostic] = []
        self.counts = {"rebuilds": 0, "uniform_updates": 0, "reloads": 0, "failures": 0, "frames": 0}
        self.last_change = ""  # what the last change did: "uniforms", "rebuild" or "failed"
        self.watcher = Watcher(poll_interval)
        self.writes = WriteBudget()  # what a script's edits and write_camera may still write
        self.lp: LoadedPipeline = load_pipeline(pipeline, allow_paths=self.allow_paths)
        self.scene: SceneData = load_scene(scene)
        self.camera = CameraController(self.scene.camera)
        self.lights: list[LightData] = [dataclasses.replace(light) for light in self.scene.lights]
        self.plan: Plan = self._compile(self.lp, self.scene, self.overrides)
        self.ex: Executor = self._executor(self.plan, self.scene, self.lp)
        self._frame_key: tuple[int, int] = (-1, -1)
        self._lights_version = 0
        self._watch_all()
        self.on_rebuild: Callable[[], None] = lambda: None  # the inspector resets what it holds of the old executor

    # ------------------------------------------------------------- building

    def _compile(self, lp: LoadedPipeline, sd: SceneData, overrides: Mapping[str, str]) -> Plan:
        """The plan for this scene itself, as ``render`` compiles it: its features alone left the light
        views unassigned (a scene's shadow views are its values), and the shadow passes rendered from the
        main camera: the viewer showed no shadows."""
        return compile_plan(lp, overrides=[f"{k}={v}" for k, v in overrides.items()], scene=sd, size=self.size,
                            aovs=self.aovs)

    def _executor(self, plan: Plan, sd: SceneData, lp: LoadedPipeline) -> Executor:
        return Executor(plan, SceneGPUView(sd), ctx=self.ctx)

    def scene_path(self) -> Path | None:
        p = find_builtin(self.scene_src, BUILTIN_SCENES)
        return p.resolve() if p is not None else None

    def _watch_all(self) -> None:
        self.watcher.watch("pipeline", pipeline_files(self.lp))
        self.watcher.watch("shaders", shader_files(self.plan))
        sp = self.scene_path()
        if sp is not None:
            self.watcher.watch("scene", [sp])

    def _swap(self, lp: LoadedPipeline, sd: SceneData, plan: Plan) -> None:
        """Build the new executor first: if that fails the old one is untouched."""
        ex = self._executor(plan, sd, lp)
        old = self.ex
        self.lp, self.scene, self.plan, self.ex = lp, sd, plan, ex
        old.close()
        self._frame_key = (-1, -1)  # the new executor has the scene's camera: write ours
        self.counts["rebuilds"] += 1
        self.last_change = "rebuild"
        self.on_rebuild()

    def attempt(self, what: Callable[[], None]) -> bool:
        """Run a change; an error is kept for the overlay and counted, and the last good graph keeps running."""
        try:
            what()
        except Exception as exc:  # the viewer never dies on a bad edit: the last good graph keeps running
            self.errors = _diagnostics(exc)
            self.counts["failures"] += 1
            self.last_change = "failed"
            return False
        self.errors = []
        return True

    # -------------------------------------------------------------- changes

    def set_params(self, values: Mapping[str, Any]) -> bool:
        """Apply param values (as the widgets give them); uniforms only when the graph stays the same."""
        wanted = {**self.overrides, **{k: format_value(v) for k, v in values.items()}}

        def apply() -> None:
            plan = self._compile(self.lp, self.scene, wanted)
            if only_uniforms_differ(self.plan, plan):
                set_plan_uniforms(self.ex, plan)
                self.plan = plan
                self.counts["uniform_updates"] += 1
                self.last_change = "uniforms"
            else:
                self._swap(self.lp, self.scene, plan)
            self.overrides = wanted

        return self.attempt(apply)

    def param_value(self, name: str) -> Any:
        return self.plan.params.get(name, self.lp.model.params[name].default)

    def reload(self, groups: set[str]) -> bool:
        """Reload what changed on disk (``pipeline``, ``scene``, ``shaders``), recompile and rebuild."""
        self.counts["reloads"] += 1

        def apply() -> None:
            lp = load_pipeline(self.pipeline_src, allow_paths=self.allow_paths) if "pipeline" in groups else self.lp
            sd = self.scene
            if "scene" in groups:
                sd = load_scene(self.scene_src)
                if sd.camera != self.scene.camera:
                    self.camera = CameraController(sd.camera)
                self.lights = [dataclasses.replace(light) for light in sd.lights]
                self._lights_version += 1
            plan = self._compile(lp, sd, self.overrides)
            self._swap(lp, sd, plan)
            self._watch_all()

        return self.attempt(apply)

    def poll_files(self, now: float | None = None) -> set[str]:
        """Check the watched files (bounded: at most once per poll interval); reload when one changed.
        The groups reloaded (empty when nothing changed); ``last_change`` says how it went."""
        changed = self.watcher.poll(time.perf_counter() if now is None else now)
        if changed:
            self.reload(changed)
        return changed

    def edit_light(self, index: int, fields: Mapping[str, Any], loc: Loc) -> bool:
        """A script's light edit (values checked when it was loaded); an index the scene has no light for
        is a failed change, located at the event, not an error that ends the run."""
        def apply() -> None:
            if index >= len(self.lights):
                raise UsageError.at(loc, f"light {index}: the scene has {len(self.lights)} light(s)", "bad-script")
            self.set_light(index, **fields)
            self.last_change = "lights"

        return self.attempt(apply)

    def edit_file(self, spec: Mapping[str, Any], loc: Loc) -> bool:
        """A script's file edit (``text``, ``replace: [old, new]`` or ``append``): the watcher reloads it on a
        later poll. A file that cannot be read or written is a failed change located at the event."""
        def apply() -> None:
            p = Path(spec["file"])
            if "text" in spec:
                text = str(spec["text"])
            elif "replace" in spec:
                text = bounded_replace(read_bounded(p, loc, "edit"), str(spec["replace"][0]), str(spec["replace"][1]), p, loc)
            else:
                text = read_bounded(p, loc, "edit") + str(spec["append"])
            self.writes.write(p, text, loc, "edit")
            self.last_change = "written"

        return self.attempt(apply)

    def set_light(self, index: int, **fields: Any) -> None:
        """Edit a light (position, color, intensity, radius, direction): the Frame block is rewritten."""
        light = self.lights[index]
        for k, v in fields.items():
            setattr(light, k, tuple(float(x) for x in v) if isinstance(v, (list, tuple)) else float(v))
        self._lights_version += 1

    def edited_lights(self) -> dict[int, LightData]:
        """The lights changed since the scene file was (re)loaded, by index: what ``write_camera`` writes."""
        return {i: light for i, (light, loaded) in enumerate(zip(self.lights, self.scene.lights)) if light != loaded}

    def touch_lights(self) -> None:
        self._lights_version += 1

    # --------------------------------------------------------------- frames

    def view_scene(self) -> SceneData:
        """The scene as the viewer shows it: the controller's camera, the edited lights."""
        return dataclasses.replace(self.scene, camera=self.camera.camera(), lights=self.lights)

    def update_frame_block(self) -> bool:
        key = (self.camera.version, self._lights_version)
        if key == self._frame_key:
            return False
        # every Frame block: the camera's (light views included) and each light camera's
        self.ex.set_scene_view(SceneGPUView(self.view_scene()))
        self._frame_key = key
        return True

    def run_frame(self) -> None:
        self.update_frame_block()
        self.ex.run_frame()
        self.counts["frames"] += 1

    def capture(self, stem: str | Path) -> list[Path]:
        """``stem.exr`` (colour and the requested AOVs, ``rgraph render``'s writer) and ``stem.png`` (its preview)."""
        job = RenderJob(self.lp, self.view_scene(), self.plan)
        frame = Frame(self.ex.outputs(), job, self.ex.timings())
        stem = Path(stem)
        stem = stem.with_suffix("") if stem.suffix in (".exr", ".png") else stem
        exr, png = stem.with_name(stem.name + ".exr"), stem.with_name(stem.name + ".png")
        frame.save_exr(exr)
        frame.png(png)
        return [exr, png]

    def close(self) -> None:
        self.ex.close()
