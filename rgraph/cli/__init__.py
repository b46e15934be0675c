"""The ``rgraph`` command line: thin wrappers over the library, one-line errors, no tracebacks.

This module holds the group and the everyday commands (lint, plan, schema, view, render, compare);
:mod:`rgraph.cli.measure` the measuring ones (bench, oracle, tradeoff, batch), added to the group here;
:mod:`rgraph.cli.common` what both use (the --allow-path folders, the --set and --size options)."""

from __future__ import annotations

import functools
import json
import math
import sys
from collections.abc import Sequence
from typing import Any

import click

from ..core.errors import Diagnostic, Loc, UsageError, format_diagnostics
from ..core.limits import MAX_BENCH_FRAMES, MAX_RENDER_FRAMES
from ..core.sizes import parse_size
from ..core.version import package_version
from ..guard import GuardedGroup
from . import measure
from .common import allowed_paths, set_option, size_option

__all__ = ["main", "cli"]

@click.group(cls=GuardedGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(version=package_version(), prog_name="rgraph")
@click.option("--allow-path", "allow_paths", multiple=True, metavar="DIR",
              help="let extends/include read pipelines under DIR too (default: the pipeline's folder and the built-ins)")
@click.pass_context
def cli(ctx: click.Context, allow_paths: Sequence[str]) -> None:
    """rgraph: data-driven render graphs — lint, plan, render, compare and benchmark YAML pipelines."""
    ctx.obj = {"allow_paths": list(allow_paths)}


# the measuring commands: defined in measure.py, which must not import this module back (see its docstring)
for _command in (measure.bench, measure.oracle, measure.tradeoff, measure.batch, measure.tune):
    cli.add_command(_command)


@cli.command()
@click.argument("files", nargs=-1, required=True)
@click.option("--format", "fmt", type=click.Choice(["text", "json", "github"]), default="text", show_default=True)
@set_option
@click.option("--kind", type=click.Choice(["auto", "pipeline", "scene", "fragment"]), default="auto", show_default=True,
              help="what the files are (auto: told from their top-level keys)")
@click.option("--no-gl", is_flag=True, help="skip the shader-interface checks that need an OpenGL context")
@click.option("--scene", default=None, help="lint pipelines against this scene (lights, objects, values) instead of any")
def lint(files: Sequence[str], fmt: str, overrides: Sequence[str], kind: str, no_gl: bool, scene: str | None) -> None:
    """Check pipelines: schema, graph, hazards, barriers and depth setups.

    Exit 0 when clean, 1 on findings, 2 on unreadable or malformed files.
    """
    from ..compiler.lint_file import lint_file

    diags: list[Diagnostic] = []
    code = 0
    for f in files:
        found, fatal = lint_file(f, overrides, allowed_paths(), None if kind == "auto" else kind,  # type: ignore[arg-type]
                                 None if no_gl else functools.partial(_gl_findings, f), scene)
        diags.extend(found)
        if fatal:
            code = 2
        elif found and code == 0:
            code = 1
    if diags:
        text = format_diagnostics(diags, fmt)
        click.echo(text, err=(fmt == "text"))
    elif fmt == "json":
        click.echo("[]")
    sys.exit(code)


def _gl_findings(path: str, lp: Any, plan: Any) -> list[Diagnostic]:
    """The shader-interface checks of a linted pipeline (programs compiled and reflected), or a note saying
    why they could not run."""
    from ..core.errors import ExecutionError

    try:
        from ..gl.interface import lint_interfaces

        return lint_interfaces(plan)
    except ExecutionError as exc:
        click.echo(f"{path}: note: shader interfaces not checked: {exc.diagnostics[0].message}", err=True)
        return []


@cli.command()
@click.argument("pipeline")
@click.option("--scene", default=None, help="scene file or built-in scene name (evaluates when: conditions)")
@size_option
@set_option
@click.option("--aov", "aovs", multiple=True, help="request an AOV (repeat), or 'all'")
@click.option("--format", "fmt", type=click.Choice(["text", "json", "dot"]), default="text", show_default=True)
def plan(pipeline: str, scene: str | None, size: str, overrides: Sequence[str], aovs: Sequence[str], fmt: str) -> None:
    """Show the compiled plan: order, culled passes and why, barriers, lifetimes, memory."""
    from ..compiler.compile import compile_plan
    from ..compiler.explain import plan_dot, plan_json, plan_text
    from ..lang.loader import load_pipeline
    from ..renderer import device_profile_for

    wh = parse_size(size)
    lp = load_pipeline(pipeline, allow_paths=allowed_paths())
    sd = None
    if scene is not None:
        from ..scene.load import load_scene

        sd = load_scene(scene)
    pl = compile_plan(lp, overrides=overrides, scene=sd, size=wh, aovs=_aov_arg(aovs), profile=device_profile_for(lp))
    scene_name = sd.path if sd is not None else None
    cached = _cached_on(pl.once_key) if fmt == "text" and pl.once_key else []
    click.echo({"text": lambda: plan_text(pl, scene_name, cached), "json": lambda: plan_json(pl),
                "dot": lambda: plan_dot(pl)}[fmt]())


def _cached_on(key: str) -> list[str]:
    """The devices the once-pass cache holds results of ``key`` for (reading it loads no GL)."""
    from ..gl.once_cache import OnceCache

    return OnceCache().devices_for(key)


def _aov_arg(aovs: Sequence[str]) -> Sequence[str] | str:
    return "all" if "all" in aovs else list(aovs)


@cli.command()
@click.argument("kind", type=click.Choice(["pipeline", "scene"]), default="pipeline")
def schema(kind: str) -> None:
    """Print the JSON Schema of pipeline or scene files (for yaml-language-server)."""
    from ..lang.model import Pipeline
    from ..lang.schema import json_schema
    from ..scene.model import SceneFile

    click.echo(json.dumps(json_schema(Pipeline if kind == "pipeline" else SceneFile, f"rgraph {kind} file"), indent=2))


@cli.command("list")
@click.argument("kind", type=click.Choice(["pipelines", "scenes", "studies", "examples"]), required=False)
@click.option("--format", "fmt", type=click.Choice(["text", "json"]), default="text")
def list_builtins(kind: str | None, fmt: str) -> None:
    """List what ships with rgraph: the built-in pipelines, scenes, studies and examples (by the names
    commands take, each with one line of what it is)."""
    from ..lang.catalog import builtins

    found = builtins(kind)
    if fmt == "json":
        click.echo(json.dumps([vars(b) for b in found], indent=2))
        return
    last = None
    for b in found:
        if kind is None and b.kind != last:
            click.echo(("" if last is None else "\n") + f"{b.kind}:")
            last = b.kind
        click.echo(f"  {b.name:20} {b.summary}")


@cli.command()
@click.argument("name", required=False)
@click.option("--to", "dest", default=None, help="where to copy it (default: ./NAME; into DIR when it exists)")
def examples(name: str | None, dest: str | None) -> None:
    """List the examples the docs walk through, or copy example NAME here to run and edit it
    (`rgraph examples fog`, then `rgraph render fog/fog.yaml default -o fog.exr`)."""
    from ..lang.examples import copy_example, list_examples

    if name is None:
        for ex in list_examples():
            click.echo(f"{ex.name:14} {ex.description}")
        return
    target = copy_example(name, dest)
    click.echo(f"wrote {target}" + (f"/ ({', '.join(p.name for p in sorted(target.iterdir()))})" if target.is_dir() else ""))


class _Progress:
    """A status line on stderr while a long step runs (only on a terminal)."""

    def __init__(self, quiet: bool = False) -> None:
        self.console = None
        if not quiet and sys.stderr.isatty():
            from rich.console import Console

            self.console = Console(stderr=True)
        self._status: Any = None

    def step(self, text: str) -> None:
        if self.console is None:
            return
        if self._status is None:
            self._status = self.console.status(text)
            self._status.start()
        else:
            self._status.update(text)

    def done(self) -> None:
        if self._status is not None:
            self._status.stop()
            self._status = None


@cli.command()
@click.argument("pipeline")
@click.argument("scene")
@click.option("--size", default="640x360", show_default=True, help="window and output size WxH")
@set_option
@click.option("--aov", "aovs", multiple=True, help="AOVs a capture writes (repeat), or 'all'; they can be inspected too")
@click.option("--frames", type=click.IntRange(min=1, max=MAX_BENCH_FRAMES), default=None, help="close after N frames")
@click.option("--script", default=None, metavar="FILE", help="replay timed input events (YAML or JSONL; docs/viewer.md)")
@click.option("--screenshot", default=None, metavar="PNG", help="write what the window shows on the last frame")
@click.option("--report", default=None, metavar="JSON", help="write frame times, overhead, latency and events")
@click.option("--vsync", is_flag=True, help="wait for the display's refresh (off: as fast as it renders)")
@click.option("--offscreen", is_flag=True,
              help="no display: the same loop on an EGL context and a framebuffer of --size (needs --frames)")
def view(pipeline: str, scene: str, size: str, overrides: Sequence[str], aovs: Sequence[str], frames: int | None,
         script: str | None, screenshot: str | None, report: str | None, vsync: bool, offscreen: bool) -> None:
    """Run PIPELINE on SCENE live in a window: camera, params, live reload, inspector, capture.

    Needs the 'view' extra (moderngl-window, imgui-bundle) and a display (xvfb-run gives a virtual one), or
    --offscreen (scripted runs and measurements on a machine without one: a GPU server, CI).
    """
    from ..core.extras import require

    require("moderngl_window", "rgraph view", "view")
    require("imgui_bundle", "rgraph view", "view")
    from ..lang.params import parse_set
    from ..viewer.app import view_command

    for i, text in enumerate(overrides, start=1):  # as render reads them: one located line, before the window opens
        try:
            parse_set(text)
        except ValueError as exc:
            raise UsageError.at(Loc("--set", i, 1), str(exc), "bad-set") from None
    if screenshot is not None and not screenshot.lower().endswith(".png"):
        raise UsageError.at(Loc("--screenshot", 1, 1), f"a screenshot is a PNG file, got {screenshot!r}", "bad-output")

    click.echo(view_command(pipeline, scene, parse_size(size), overrides, _aov_arg(aovs), allowed_paths(), frames, script,
                            screenshot, report, vsync, offscreen), err=True)


@cli.command()
@click.argument("pipeline")
@click.argument("scene")
@click.option("-o", "--output", required=True, help="EXR file to write (float32, linear)")
@size_option
@set_option
@click.option("--aov", "aovs", multiple=True, help="add an AOV as named channels (repeat), or 'all'")
@click.option("--png", "png", default=None, help="also write a tonemapped sRGB preview (a contact sheet with --aov all)")
@click.option("--exposure", default=0.0, show_default=True, help="preview exposure in stops (-64..64)")
@click.option("--frames", default=1, show_default=True, type=click.IntRange(1, MAX_RENDER_FRAMES),
              help="frames of the same camera (temporal effects converge over them); the last is written")
@click.option("--no-cache", is_flag=True, help="compute once-passes (IBL's precomputation) even if the cache holds them")
@click.option("-q", "--quiet", is_flag=True, help="print nothing on success")
def render(pipeline: str, scene: str, output: str, size: str, overrides: Sequence[str], aovs: Sequence[str],
           png: str | None, exposure: float, frames: int, no_cache: bool, quiet: bool) -> None:
    """Render SCENE with PIPELINE into an EXR (final image as R,G,B,A plus requested AOVs)."""
    import time

    from ..core.atomic import atomic_paths, check_writable
    from ..images.display import check_exposure
    from ..renderer import Renderer

    if not output.lower().endswith(".exr"):
        raise UsageError.at(Loc("-o", 1, 1), f"output must be an .exr file, got {output!r}", "bad-output")
    if png is not None and not png.lower().endswith(".png"):
        raise UsageError.at(Loc("--png", 1, 1), f"preview must be a .png file, got {png!r}", "bad-output")
    wh = parse_size(size)
    check_exposure(exposure, Loc("--exposure", 1, 1))
    t0 = time.perf_counter()
    progress = _Progress(quiet)
    targets = [check_writable(output, "-o"), *([check_writable(png, "--png")] if png is not None else [])]
    try:
        with Renderer(wh, allow_paths=allowed_paths(), cache=not no_cache, errors_at="flags") as r:
            progress.step("loading pipeline and scene")
            job = r.prepare(pipeline, scene, set=list(overrides), aovs=_aov_arg(aovs))
            progress.step(f"compiling shaders, allocating and rendering {wh[0]}x{wh[1]}"
                          + (f", {frames} frames" if frames > 1 else ""))
            frame = r.run(job, frames=frames)
        progress.step("writing images")
        with atomic_paths(targets) as temps:  # both files, or neither
            names = frame.save_exr(temps[0])
            if png is not None:
                frame.png(temps[1], exposure=exposure, sheet="all" in aovs)
    finally:
        progress.done()
    if not quiet:
        for w in job.plan.warnings:  # what must be heard: lengths out of scale with the scene, work nothing reads
            if w.rule in ("length-scale", "depth-precision", "repeat-culled"):
                click.echo(w.text(), err=True)
        gpu = frame.gpu_ms
        gpu_text = "GPU time n/a" if math.isnan(gpu) else f"GPU {gpu:.2f} ms (one cold frame: use `rgraph bench` to measure)"
        click.echo(f"wrote {output} ({wh[0]}x{wh[1]}, {len(names)} channels: {','.join(names)})"
                   + (f" and {png}" if png else "")
                   + f"; {len(job.plan.passes)} passes, {len(job.plan.culled)} culled; "
                   f"{gpu_text}; wall {time.perf_counter() - t0:.2f} s")


@cli.command()
@click.argument("a")
@click.argument("b")
@click.option("--channels", default=None, help="comma-separated channel names (default: all of A's)")
@click.option("--max-mean", type=float, default=None, help="largest allowed mean absolute error")
@click.option("--max-abs", type=float, default=None, help="largest allowed absolute error of any value")
@click.option("--max-fail-ratio", type=float, default=None, help="largest allowed fraction of pixels over --fail-threshold")
# with none of the three, the comparison is strict: any value off by more than 1e-6 fails
@click.option("--fail-threshold", type=float, default=1e-2, show_default=True, help="per-value error that counts a pixel as failed")
@click.option("--diff", "diff", default=None, help="write |A-B| as .exr (same channels) or a .png heat map")
def compare(a: str, b: str, channels: str | None, max_mean: float | None, max_abs: float | None,
            max_fail_ratio: float | None, fail_threshold: float, diff: str | None) -> None:
    """Compare two EXRs. With no tolerance any value differing by more than 1e-6 fails (as idiff);
    --max-mean, --max-abs and --max-fail-ratio loosen it. Exit 0 within, 1 outside, 2 on bad input."""
    from ..images.compare import compare as compare_with

    tol = _tolerance(max_mean, max_abs, max_fail_ratio, fail_threshold)
    chans = [c.strip() for c in channels.split(",") if c.strip()] if channels else None
    res = compare_with(a, b, tol, chans, diff)
    click.echo(res.summary())
    problems = res.problems(tol, cli=True)
    if problems:
        click.echo(f"{b}: error: outside tolerance: {'; '.join(problems)} [compare]", err=True)
        sys.exit(1)


def _tolerance(max_mean: float | None, max_abs: float | None, max_fail_ratio: float | None, fail_threshold: float) -> Any:
    """The flags as a Tolerance; its errors located at the flag (``--max-mean``), not the API field."""
    from ..core.errors import ImageError
    from ..images.compare import Tolerance

    try:
        return Tolerance(max_mean, max_abs, max_fail_ratio, fail_threshold)
    except ImageError as exc:
        d = exc.diagnostics[0]
        field = d.loc.file.removeprefix("tolerance.")
        flag = "--" + field.replace("_", "-")
        raise ImageError.at(Loc(flag, 1, 1), d.message.replace(field, flag, 1), d.rule) from None


@cli.command()
@click.argument("action", type=click.Choice(["info", "clear"]), default="info")
def cache(action: str) -> None:
    """The once-pass cache: what it holds (info) or empty it (clear). Once-passes' results (IBL's
    precomputation) are kept there per plan and device and reused by later renders."""
    from ..compiler.explain import human_bytes
    from ..gl.once_cache import OnceCache

    c = OnceCache()
    if action == "clear":
        click.echo(f"{c.directory}: removed {c.clear()} entries")
        return
    entries = c.entries()
    click.echo(f"{c.directory}: {len(entries)} entries, {human_bytes(sum(n for _, n in entries))}"
               " (RGRAPH_CACHE_DIR sets the folder; rgraph render --no-cache ignores it)")
    for path, n in entries:
        click.echo(f"  {path.name}  {human_bytes(n)}")


def main(argv: Sequence[str] | None = None) -> None:
    """Console entry point."""
    try:
        cli.main(args=list(argv) if argv is not None else None, prog_name="rgraph", standalone_mode=True)
    except SystemExit:
        raise

