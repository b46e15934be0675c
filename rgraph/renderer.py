"""The Python API of rendering: a :class:`Renderer` that reuses one GL context (and its compiled plans,
loaded scenes and executors) across many renders, and the :class:`Frame` each render returns.

The command line's ``render``, ``bench``, ``oracle`` and ``tradeoff`` go through here too: one path.

    import rgraph
    with rgraph.Renderer(size=(640, 360)) as r:
        frame = r.render("ssao", "corner", set={"ssao.samples": 32}, aovs=["ao", "N"])
        frame["ao"].mean(), frame.gpu_ms, frame.plan.culled
        frame.save_exr("corner.exr")
"""

from __future__ import annotations

import dataclasses
import io
import json
from collections import OrderedDict
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from pydantic import BaseModel, ValidationError

from .compiler.compile import compile_plan
from .compiler.plan import Plan
from .core.device_profile import DeviceProfile, load_profile, profile_path
from .core.errors import Diagnostic, Loc, RGraphError, SceneError, UsageError
from .core.limits import MAX_RENDER_FRAMES
from .core.sizes import MAX_TEXTURE_SIZE
from .lang.loader import LoadedPipeline, load_pipeline
from .scene.data import SceneData
from .scene.gpu_view import SceneGPUView
from .scene.load import load_scene
from .scene.model import Camera as SceneCamera

if TYPE_CHECKING:
    from .gl.executor import Executor, FrameOutputs
    from .gl.timers import PassTiming

__all__ = ["Renderer", "Frame", "RenderJob", "prepare", "overrides_of", "device_profile_for"]


class Camera(SceneCamera):
    """A perspective camera looking from ``position`` at ``target`` (a scene's ``camera:``), made in Python: a
    bad value is one located line (``Camera:fov``), not pydantic's multi-line ValidationError."""

    def __init__(self, **data: Any) -> None:
        try:
            super().__init__(**data)
        except ValidationError as exc:
            first = exc.errors()[0]
            where = ".".join(str(p) for p in first["loc"]) or "Camera"
            raise SceneError.at(Loc("Camera", 0, 0, where), first["msg"], "bad-value") from None


_ARGUMENT_OF_FLAG = {"--set": "set", "--size": "size", "--aov": "aovs", "--frames": "frames"}


@contextmanager
def _api_locations(overrides: Sequence[str] = (), enabled: bool = True) -> Iterator[None]:
    """Errors the compiler locates at a command-line flag (``--set:2:1``: the second --set), located at the
    argument a Python caller gave instead (``set['ssao.samples']``): a notebook has no --set."""
    try:
        yield
    except RGraphError as exc:
        if not enabled or not any(d.loc.file in _ARGUMENT_OF_FLAG for d in exc.diagnostics):
            raise
        diags = [_at_argument(d, overrides) if d.loc.file in _ARGUMENT_OF_FLAG else d for d in exc.diagnostics]
        raise type(exc)(diags) from None


def _at_argument(d: Diagnostic, overrides: Sequence[str]) -> Diagnostic:
    arg = _ARGUMENT_OF_FLAG[d.loc.file]
    if arg == "set" and 1 <= d.loc.line <= len(overrides):  # the line of a --set location is the override's index
        arg = f"set[{overrides[d.loc.line - 1].split('=', 1)[0]!r}]"
    return dataclasses.replace(d, loc=Loc(arg), message=d.message.replace(f"{d.loc.file} ", f"{arg}: ", 1))


def device_profile_for(lp: LoadedPipeline) -> DeviceProfile | None:
    """This device's profile where ``lp`` has tunable params and a profile file exists (only then is a GL
    context opened, to read the device's name); else None, and nothing is loaded."""
    if not any(p.tune for p in lp.model.params.values()) or not profile_path().is_file():
        return None
    from .gl.context import gl_context
    from .gl.once_cache import device_name

    return load_profile(device_name(gl_context()))

PipelineSource = str | Path | Mapping[str, Any] | BaseModel | LoadedPipeline
SceneSource = str | Path | Mapping[str, Any] | BaseModel | SceneData
Settings = Mapping[str, Any] | Sequence[str] | None
AOVs = Sequence[str] | Literal["all"]


@dataclass(frozen=True)
class RenderJob:
    """A pipeline compiled for one scene and size: ready for an executor."""

    pipeline: LoadedPipeline
    scene: SceneData
    plan: Plan

    def executor(self, cache: bool = True) -> Executor:
        """A GL executor for this job (GL is imported only here, so planning never loads it); ``cache``: its
        once-passes' results from and into the user cache folder (``rgraph cache info``)."""
        from .gl.executor import Executor
        from .gl.once_cache import OnceCache

        return Executor(self.plan, SceneGPUView(self.scene), cache=OnceCache() if cache else None)


def prepare(pipeline: str | LoadedPipeline, scene: str | SceneData, size: tuple[int, int],
            overrides: Sequence[str] = (), aovs: AOVs = ()) -> RenderJob:
    """Load and compile without a :class:`Renderer` (nothing cached)."""
    lp = pipeline if isinstance(pipeline, LoadedPipeline) else load_pipeline(pipeline)
    sd = scene if isinstance(scene, SceneData) else load_scene(scene)
    return RenderJob(lp, sd, compile_plan(lp, overrides=overrides, scene=sd, size=size, aovs=aovs,
                                          profile=device_profile_for(lp)))


def overrides_of(settings: Settings) -> list[str]:
    """``{"ssao.samples": 32, "ssao.enabled": True}`` (or ``["ssao.samples=32"]``) as ``--set`` strings."""
    if settings is None:
        return []
    if isinstance(settings, Mapping):
        if not all(isinstance(k, str) for k in settings):
            raise _bad_argument("set", "a mapping from param names", settings)
        return [f"{k}={_set_value(v)}" for k, v in settings.items()]
    if isinstance(settings, str):
        return [settings]
    if not isinstance(settings, (list, tuple)) or not all(isinstance(s, str) for s in settings):
        raise _bad_argument("set", 'a mapping {"name": value} or a list of "name=value"', settings)
    return list(settings)


def _set_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_set_value(x) for x in v) + "]"
    return str(v)


class Frame(Mapping[str, np.ndarray]):
    """One rendered frame: a mapping from image names (``"color"`` and each AOV) to float32 arrays of shape
    (height, width, channels), row 0 at the top; with the plan that made it and its per-pass GPU times."""

    def __init__(self, outputs: FrameOutputs, job: RenderJob, timings: list[PassTiming]) -> None:
        self.color = outputs.color
        self.aovs = outputs.aovs  # name -> (channel names, array): what the EXR writer takes
        self.plan = job.plan
        self.scene = job.scene
        self.timings = timings
        self._images = {"color": outputs.color, **{k: v[1] for k, v in outputs.aovs.items()}}

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self._images:  # a bare KeyError listed nothing
            raise KeyError(f"this frame has no image {name!r}; it has {', '.join(self._images)} (request an AOV with "
                           f"aovs=[{name!r}] when rendering)")
        return self._images[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._images)

    def __len__(self) -> int:
        return len(self._images)

    def channels(self, name: str) -> list[str]:
        """The EXR channel names of an image (``R,G,B,A`` for ``color``, ``N.X`` ... for an AOV)."""
        if name == "color":
            return ["R", "G", "B", "A"]
        chans, _ = self.aovs[name]
        return [f"{name}.{c}" if c else name for c in chans]

    @property
    def gpu_ms(self) -> float:
        """GPU time of the frame (the sum of its passes' timer queries; NaN where a timer had no result)."""
        return float(sum(t.gpu_ms for t in self.timings))

    @property
    def metadata(self) -> dict[str, Any]:
        """What the frame is of: pipeline, scene, size and the params as values (the EXR holds them as JSON)."""
        w, h = self.plan.size
        return {"pipeline": self.plan.path, "scene": self.scene.path, "size": f"{w}x{h}", "params": dict(self.plan.params)}

    def save_exr(self, path: str | Path) -> list[str]:
        """Write the EXR ``rgraph render`` writes (float32; R,G,B,A then the AOVs); returns its channel names."""
        from .images.exr import write_exr

        return write_exr(path, self.color, self.aovs, self.metadata)

    def preview(self, *, exposure: float = 0.0, sheet: bool = False) -> np.ndarray:
        """The tonemapped sRGB image (uint8), or with ``sheet`` a labelled contact sheet of every image."""
        from .images.display import contact_sheet, tonemap

        if sheet:
            return contact_sheet(self.color, self.aovs, f"{self.plan.name} / {Path(self.scene.path).stem}")
        return tonemap(self.color[..., :3], exposure)

    def png(self, path: str | Path | None = None, *, exposure: float = 0.0, sheet: bool = False) -> bytes:
        """The preview as PNG bytes; also written to ``path`` when given."""
        from PIL import Image

        img = self.preview(exposure=exposure, sheet=sheet)
        if path is not None:
            from .images.display import write_png

            write_png(path, img)
        buf = io.BytesIO()
        Image.fromarray(img).save(buf, format="PNG")
        return buf.getvalue()

    def _repr_png_(self) -> bytes:  # Jupyter shows a Frame as its preview
        return self.png()

    def __repr__(self) -> str:
        h, w = self.color.shape[:2]
        return f"<rgraph.Frame {self.plan.name} {w}x{h}: {', '.join(self)}>"


class Renderer:
    """Renders many frames in one process: plans, scenes and executors are cached and reused, and every GL
    object is released by :meth:`close` (or leaving the ``with`` block)."""

    def __init__(self, size: tuple[int, int] = (1280, 720), *, max_executors: int = 4,
                 allow_paths: Sequence[str | Path] = (), cache: bool = True,
                 errors_at: Literal["arguments", "flags"] = "arguments") -> None:
        """``cache``: once-passes' results (IBL's precomputation) are kept across processes in the user
        cache folder and reused where the plan and the device are the same; False computes them every time.
        ``errors_at``: a bad ``set``/``size``/``aovs`` value is located at the argument (``set['ssao.samples']``),
        or with ``"flags"`` at the command line's flag (``--set:2:1``: the second --set), as rgraph's CLI shows it."""
        self.size = _check_size(size)
        if errors_at not in ("arguments", "flags"):
            raise _bad_argument("errors_at", "'arguments' or 'flags'", errors_at)
        self.errors_at = errors_at
        self.cache = bool(cache)
        # folders extends/include may read besides the pipeline's own; one folder given as a string is one
        # folder (iterated, "DIR" was its characters: "/" among them allowed every file)
        self.allow_paths = [allow_paths] if isinstance(allow_paths, (str, Path)) else list(allow_paths)
        for p in self.allow_paths:
            if not isinstance(p, (str, Path)):
                raise _bad_argument("allow_paths", "folders (str or Path)", p)
        self.max_executors = max(1, max_executors)
        self._pipelines: dict[str, LoadedPipeline] = {}
        self._scenes: dict[str, SceneData] = {}
        self._executors: OrderedDict[tuple[Any, ...], tuple[RenderJob, Executor]] = OrderedDict()
        self._closed = False

    # -------------------------------------------------------------- loading

    def pipeline(self, source: PipelineSource, *, base_dir: str | Path | None = None) -> LoadedPipeline:
        """A pipeline from a file, a built-in name, a mapping or a model (files and names are cached)."""
        _check_source(source, "pipeline", LoadedPipeline)
        _check_base_dir(base_dir)
        if isinstance(source, LoadedPipeline):
            return source
        if isinstance(source, (Mapping, BaseModel)):
            return load_pipeline(source, base_dir=base_dir, allow_paths=self.allow_paths)  # type: ignore[arg-type]
        key = str(source)
        if key not in self._pipelines:
            self._pipelines[key] = load_pipeline(source, allow_paths=self.allow_paths)
        return self._pipelines[key]

    def scene(self, source: SceneSource, *, base_dir: str | Path | None = None) -> SceneData:
        """A scene from a file, a built-in name, a mapping or a model (files and names are cached)."""
        _check_source(source, "scene", SceneData)
        _check_base_dir(base_dir)
        if isinstance(source, SceneData):
            return source
        if isinstance(source, (Mapping, BaseModel)):
            return load_scene(source, base_dir=base_dir)
        key = str(source)
        if key not in self._scenes:
            self._scenes[key] = load_scene(source)
        return self._scenes[key]

    def prepare(self, pipeline: PipelineSource, scene: SceneSource, *, size: tuple[int, int] | None = None,
                set: Settings = None, aovs: AOVs = (), base_dir: str | Path | None = None) -> RenderJob:
        """Load and compile: the job a render runs (its ``plan`` says what will run and why). ``base_dir``
        is where a pipeline or scene given as a mapping finds its shaders, meshes and textures."""
        lp, sd = self.pipeline(pipeline, base_dir=base_dir), self.scene(scene, base_dir=base_dir)
        overrides = overrides_of(set)
        with _api_locations(overrides, self.errors_at == "arguments"):
            plan = compile_plan(lp, overrides=overrides, scene=sd, size=_check_size(size or self.size),
                                aovs=_check_aovs(aovs), profile=device_profile_for(lp))
        return RenderJob(lp, sd, plan)

    def plan(self, pipeline: PipelineSource, scene: SceneSource | None = None, *, size: tuple[int, int] | None = None,
             set: Settings = None, aovs: AOVs = (), base_dir: str | Path | None = None) -> Plan:
        """The compiled plan, for a scene or (``scene=None``) for any scene."""
        if scene is not None:
            return self.prepare(pipeline, scene, size=size, set=set, aovs=aovs, base_dir=base_dir).plan
        lp = self.pipeline(pipeline, base_dir=base_dir)
        overrides = overrides_of(set)
        with _api_locations(overrides, self.errors_at == "arguments"):
            return compile_plan(lp, overrides=overrides, size=_check_size(size or self.size), aovs=_check_aovs(aovs),
                                profile=device_profile_for(lp))

    # -------------------------------------------------------------- running

    def executor(self, job: RenderJob) -> Executor:
        """The executor of ``job``, reused while it stays among the ``max_executors`` most recently used."""
        if self._closed:  # it silently made new GL objects, which nothing would release
            raise UsageError.at(Loc("Renderer", 0, 0), "this Renderer was closed: make a new one (or render inside "
                                "its `with` block)", "closed")
        key = _job_key(job)
        if key in self._executors:
            self._executors.move_to_end(key)
            return self._executors[key][1]
        ex = job.executor(cache=self.cache)
        self._executors[key] = (job, ex)
        while len(self._executors) > self.max_executors:
            _, (_, old) = self._executors.popitem(last=False)
            old.close()
        return ex

    def run(self, job: RenderJob, *, frames: int = 1, camera: SceneCamera | Mapping[str, Any] | None = None) -> Frame:
        """Run ``frames`` frames of a prepared job and read the last one back; ``camera`` (default: the
        scene's) views it from elsewhere without rebuilding anything (a batch of views costs frames)."""
        if not _is_int(frames):
            raise _bad_argument("frames", "a whole number", frames)
        if not 1 <= frames <= MAX_RENDER_FRAMES:
            raise UsageError.at(Loc("frames", 1, 1), f"frames must be in 1..{MAX_RENDER_FRAMES}, got {frames}", "bad-count")
        if not isinstance(job, RenderJob):
            raise _bad_argument("job", "a RenderJob (from Renderer.prepare)", job)
        view = _check_camera(camera)
        ex = self.executor(job)
        ex.set_camera(view or job.scene.camera)
        for _ in range(frames):
            ex.run_frame()
        timings = ex.timings()
        ex.check()
        return Frame(ex.outputs(), job, timings)

    def render(self, pipeline: PipelineSource, scene: SceneSource, *, size: tuple[int, int] | None = None,
               set: Settings = None, aovs: AOVs = (), frames: int = 1, camera: SceneCamera | Mapping[str, Any] | None = None,
               base_dir: str | Path | None = None) -> Frame:
        """Render ``scene`` with ``pipeline``: the final image as ``frame["color"]`` plus each requested AOV
        (seen from ``camera`` when given, else from the scene's own; ``base_dir`` as for :meth:`prepare`)."""
        job = self.prepare(pipeline, scene, size=size, set=set, aovs=aovs, base_dir=base_dir)
        return self.run(job, frames=frames, camera=camera)

    def close(self) -> None:
        """Release every executor (and so every GL object) this renderer made; it renders no more."""
        self._closed = True
        while self._executors:
            _, (_, ex) = self._executors.popitem()
            ex.close()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _check_size(size: tuple[int, int]) -> tuple[int, int]:
    ok = isinstance(size, (tuple, list)) and len(size) == 2 and all(_is_int(v) for v in size)
    if not ok:  # 64.5 is no width (it was cut to 64; the command line refuses 64.5x32 too)
        raise UsageError.at(Loc("size", 1, 1), f"size must be (width, height) in whole pixels, got {size!r}", "bad-size")
    w, h = int(size[0]), int(size[1])
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("size", 1, 1), f"size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE} per side", "bad-size")
    return w, h


def _is_int(v: Any) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _bad_argument(name: str, want: str, got: Any) -> UsageError:
    shown = repr(got) if len(repr(got)) <= 60 else repr(got)[:57] + "..."
    return UsageError.at(Loc(name, 1, 1), f"{name} must be {want}, got {type(got).__name__} {shown}",  # type: ignore[return-value]
                         "bad-argument")


def _check_source(value: Any, name: str, loaded: type) -> None:
    """A pipeline or scene: a file, a built-in name, a mapping, a model, or one already loaded."""
    if not isinstance(value, (str, Path, Mapping, BaseModel, loaded)) or isinstance(value, bool):
        raise _bad_argument(name, "a file, a built-in name, a mapping or a model", value)


def _check_aovs(aovs: Any) -> AOVs:
    """The AOVs to write: names, or "all"; one name alone is that AOV (not its letters)."""
    if isinstance(aovs, str):
        return aovs if aovs == "all" else [aovs]
    if not isinstance(aovs, (list, tuple)) or not all(isinstance(a, str) for a in aovs):
        raise _bad_argument("aovs", 'a list of AOV names or "all"', aovs)
    return aovs


def _check_camera(camera: Any) -> SceneCamera | None:
    """A :class:`~rgraph.scene.model.Camera`, or the same as a mapping (as a scene file spells it)."""
    if camera is None or isinstance(camera, SceneCamera):
        return camera
    if not isinstance(camera, Mapping):
        raise _bad_argument("camera", "a Camera or a mapping (as a scene's camera: is written)", camera)
    from .lang.validate import validate_tree
    from .lang.yaml_tree import data_tree

    return validate_tree(SceneCamera, data_tree(dict(camera), "camera"), "camera", UsageError)


def _check_base_dir(base_dir: Any) -> None:
    if base_dir is not None and not isinstance(base_dir, (str, Path)):
        raise _bad_argument("base_dir", "a folder (str or Path)", base_dir)


def _job_key(job: RenderJob) -> tuple[Any, ...]:
    """Jobs with the same pipeline, scene and compiled plan can share an executor."""
    p = job.plan
    return (id(job.pipeline), id(job.scene), p.size, json.dumps(p.params, sort_keys=True, default=str),
            tuple(a.name for a in p.aovs))
