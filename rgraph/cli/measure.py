"""The measuring commands: ``bench``, ``oracle``, ``tradeoff``, ``batch`` and ``tune``.

Plain click commands that :mod:`rgraph.cli` adds to its group: this module imports only :mod:`rgraph.cli.common`,
never the package that imports it (that was an import cycle)."""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Sequence
from typing import Any

import click

from ..core.errors import Loc, UsageError
from ..core.sizes import parse_size
from .common import allowed_paths, set_option, size_option


@click.command()
@click.argument("pipeline", required=False)
@click.argument("scene", required=False)
@size_option
@set_option
@click.option("--frames", default=50, show_default=True, help="timed frames")
@click.option("--warmup", default=5, show_default=True, help="untimed frames first")
@click.option("--warmup-seconds", default=0.5, show_default=True, type=float,
              help="and warm up for at least this long (an idle GPU clocks down)")
@click.option("--json", "json_path", default=None, help="also write the results as JSON")
@click.option("--suite", "suite_path", default=None,
              help="run every benchmark of a suite file, or of a built-in suite (gpu: every GPU number of the docs; ci; experiments)")
@click.option("--markdown", "md_path", default=None, help="with --suite: also write a Markdown table")
@click.option("--scaling", "scaling_dir", default=None, help="measure scaling (resolution, SSAO samples, objects) into DIR")
@click.option("--small", is_flag=True, help="with --scaling: fewer, smaller steps (CI)")
@click.option("--flush-each-pass", is_flag=True,
              help="glFlush after each pass (the GPU starts while later passes are submitted; measure it per device)")
def bench(pipeline: str | None, scene: str | None, size: str, overrides: Sequence[str], frames: int, warmup: int,
          warmup_seconds: float, json_path: str | None, suite_path: str | None, md_path: str | None, scaling_dir: str | None,
          small: bool, flush_each_pass: bool) -> None:
    """Per-pass GPU time (timer queries), fragments and overdraw, whole-frame GPU and CPU time."""
    from ..core.atomic import atomic_path
    from ..core.limits import MAX_BENCH_FRAMES
    from ..renderer import Renderer
    from ..studies.bench import bench_table, run_bench

    for flag, ok, want in (("--frames", 1 <= frames <= MAX_BENCH_FRAMES, f"in 1..{MAX_BENCH_FRAMES}"),
                           ("--warmup", 0 <= warmup <= MAX_BENCH_FRAMES, f"in 0..{MAX_BENCH_FRAMES}"),
                           ("--warmup-seconds", 0 <= warmup_seconds <= 60, "in 0..60")):
        if not ok:  # each at its own flag (a bad --warmup-seconds was reported at --frames)
            value = {"--frames": frames, "--warmup": warmup, "--warmup-seconds": warmup_seconds}[flag]
            shown = f"{value:g}" if isinstance(value, float) else str(value)
            raise UsageError.at(Loc(flag, 1, 1), f"{flag} must be {want}, got {shown}", "bad-count")
    if md_path is not None and suite_path is None:  # it was ignored without a word
        raise UsageError.at(Loc("--markdown", 1, 1), "--markdown writes a --suite's table: give --suite FILE too",
                            "bad-option")
    if scaling_dir is not None:
        from ..core.extras import require
        from ..studies.scaling import run_scaling, write_scaling

        require("matplotlib", "rgraph bench --scaling (its plot)", "plots")  # before minutes of rendering, not after
        res = run_scaling(pipeline or "full", scene or "default", frames, warmup, lambda t: click.echo(t, err=True), small,
                          warmup_seconds)
        write_scaling(res, scaling_dir)
        click.echo(f"wrote {scaling_dir}/scaling.md, scaling.json, scaling.png")
        return

    if suite_path is not None:
        from ..studies.suite import load_suite, run_suite, suite_markdown

        suite = load_suite(suite_path)
        results = run_suite(suite, lambda i, n, name: click.echo(f"[{i + 1}/{n}] {name}", err=True))
        for r in results:
            click.echo(bench_table(r))
        if json_path:
            with atomic_path(json_path) as tmp:
                tmp.write_text(json.dumps(results, indent=2))
        if md_path:
            with atomic_path(md_path) as tmp:
                tmp.write_text(suite_markdown(results) + "\n")
        return
    if pipeline is None or scene is None:
        raise UsageError.at(Loc("bench", 1, 1), "give PIPELINE and SCENE, or --suite FILE", "usage")
    with Renderer(parse_size(size), allow_paths=allowed_paths(), cache=False, errors_at="flags") as renderer:  # once-passes measured
        result = run_bench(pipeline, scene, parse_size(size), overrides, frames, warmup, warmup_seconds=warmup_seconds,
                           renderer=renderer, flush_each_pass=flush_each_pass)
    click.echo(bench_table(result))
    if json_path:
        with atomic_path(json_path) as tmp:
            tmp.write_text(json.dumps(result, indent=2))


@click.command()
@click.argument("effect", type=click.Choice(["ao", "reflection"]))
@click.argument("pipeline")
@click.argument("scene")
@size_option
@set_option
@click.option("--exr", "exr_path", default=None, help="write the effect, its reference and the error as an EXR")
@click.option("--json", "json_path", default=None, help="write the error figures as JSON")
def oracle(effect: str, pipeline: str, scene: str, size: str, overrides: Sequence[str], exr_path: str | None,
           json_path: str | None) -> None:
    """Compare an effect with its ray-traced reference (Embree) on the same G-buffer; print the error."""
    import numpy as np

    from ..core.atomic import atomic_path
    from ..images.exr import write_channels
    from ..renderer import Renderer
    from ..studies.oracle import AO_AOVS, REFLECTION_AOVS, ao_oracle, reflection_oracle, require_aovs

    wh = parse_size(size)
    with Renderer(wh, allow_paths=allowed_paths(), errors_at="flags") as r:
        needed = AO_AOVS if effect == "ao" else REFLECTION_AOVS
        require_aovs(pipeline, r.pipeline(pipeline).model.outputs.aovs, needed, f"oracle {effect}")
        job = r.prepare(pipeline, scene, set=list(overrides), aovs=needed)
        out = r.run(job)
    if effect == "ao":
        res = ao_oracle(job, out)
        if "ao_raw" in res:
            click.echo(res["ao_raw"].line("ao_raw vs ray-traced (same kernel and rotations)"))
        click.echo(res["ao"].line("ao (blurred) vs ray-traced, blurred alike"))
        click.echo(f"mean AO {res['mean_ao']:.4f}, mean reference {res['mean_reference']:.4f}")
        planes = {"ao_raw": out.aovs["ao_raw"][1][..., 0], "ao": out.aovs["ao"][1][..., 0],
                  "ref": res["reference"], "ref_blurred": res["reference_blurred"]}
    else:
        res = reflection_oracle(job, out)
        click.echo(res["reflection"].line("SSR reflection vs ray-traced mirror reflection"))
        click.echo(res["reflection_on_hits"].line("  where the reference ray hits geometry"))
        click.echo(f"mean SSR {res['mean_ssr']:.4f}, mean reference {res['mean_reference']:.4f}, "
                   f"reference rays hitting geometry {res['hit_fraction']:.1%}")
        ssr, ref = out.aovs["reflection"][1], res["reference"]
        planes = {f"ssr.{c}": ssr[..., i] for i, c in enumerate("RGB")}
        planes.update({f"ref.{c}": ref[..., i] for i, c in enumerate("RGB")})
    if json_path:
        data = {k: v.as_dict() for k, v in res.items() if hasattr(v, "as_dict")}
        data.update(pipeline=job.plan.path, scene=job.scene.path, size=list(wh), params=job.plan.params)
        with atomic_path(json_path) as tmp:
            tmp.write_text(json.dumps(data, indent=2))
    if exr_path:
        write_channels(exr_path, np.stack(list(planes.values()), axis=2), list(planes), {"scene": job.scene.path})


@click.command()
@click.argument("pipeline", required=False)
@click.argument("scene", required=False)
@click.option("--study", default=None, help="a study file, or a built-in study name (benchmarks/studies/)")
@click.option("--sweep", "sweeps", multiple=True, metavar="NAME=V1,V2,...", help="a param (or 'pipeline') and its values")
@click.option("--reference", "references", multiple=True, type=click.Choice(["config", "oracle-ao", "oracle-reflection", "brdf"]))
@click.option("--reference-set", "reference_set", multiple=True, metavar="NAME=VALUE", help="the 'config' reference's overrides")
@click.option("--passes", default=None, help="comma-separated passes whose time is the effect's cost (default: the frame)")
@click.option("--size", default=None, help="output size WxH (default: the study's, or 1280x720)")
@click.option("--frames", default=None, type=int, help="timed frames per configuration")
@set_option
@click.option("--out", "out_dir", default="out/tradeoff", show_default=True, help="folder for table, plot and image strip")
@click.option("--ray", "ray_address", default=None, metavar="ADDRESS",
              help="time the configurations on the workers of a Ray cluster (one device class; see docs/distributed.md)")
@click.option("--workers", type=int, default=None, help="time them on N local Ray workers (on llvmpipe they share the cores)")
def tradeoff(pipeline: str | None, scene: str | None, study: str | None, sweeps: Sequence[str], references: Sequence[str],
             reference_set: Sequence[str], passes: str | None, size: str | None, frames: int | None,
             overrides: Sequence[str], out_dir: str, ray_address: str | None, workers: int | None) -> None:
    """Error against time for every configuration of a sweep, on your scene (table, plot, image strip)."""

    from ..studies.tradeoff import Study, load_study, run_tradeoff

    if study is not None:
        st = load_study(study)
        if overrides:
            st.set = [*st.set, *overrides]
    else:
        if not pipeline or not scene or not sweeps or not references:
            raise UsageError.at(Loc("tradeoff", 1, 1), "give PIPELINE SCENE --sweep ... --reference ..., or --study", "usage")
        parsed: dict[str, list[Any]] = {}
        for text in sweeps:
            name, _, values = text.partition("=")
            if not name or not values:
                raise UsageError.at(Loc("--sweep", 1, 1), f"expected NAME=V1,V2,..., got {text!r}", "bad-sweep")
            if name.strip() in parsed:  # the second replaced the first without a word
                raise UsageError.at(Loc("--sweep", 1, 1), f"{name.strip()} is swept twice: give its values once, "
                                    f"--sweep {name.strip()}=V1,V2,...", "bad-sweep")
            parsed[name.strip()] = [_sweep_value(name.strip(), v) for v in values.split(",")]
        st = Study(pipeline=pipeline, scene=scene, size=size or "1280x720", sweeps=parsed, references=list(references),
                   reference_set=list(reference_set), set=list(overrides),
                   passes=[p for p in (passes or "").split(",") if p])
    from rich.progress import Progress

    with Progress(transient=True, disable=not sys.stderr.isatty()) as bar:
        task = bar.add_task("tradeoff", total=math.prod(len(v) for v in st.sweeps.values()) + 1)

        def step(label: str, i: int, n: int) -> None:
            bar.update(task, completed=i, description=label[:40])

        from ..batch.fanout import fan_out

        with fan_out(workers, ray_address, allowed_paths(), lambda t: click.echo(t, err=True)) as many:  # None: renders here
            res = run_tradeoff(st, out_dir, step, parse_size(size) if size else None, frames, many)
    kinds = list(res["pareto"])
    for r in res["rows"]:
        errs = "  ".join(f"{k}: MAE {r['errors'][k]['mae']:.5f}" for k in kinds)
        click.echo(f"{r['label']:<48} {r['effect_gpu_ms']:8.3f} ms  {errs}")
    click.echo(f"wrote {out_dir}/table.md, table.csv, results.json, plot.png, strip.png")


@click.command()
@click.argument("manifest")
@click.option("--out", "out_dir", required=True, help="folder for the EXRs and results.jsonl (a rerun skips what is done)")
@click.option("--workers", type=int, default=None,
              help="worker processes: 1 renders in this process; default one per GPU, or per CPU core on llvmpipe (local Ray)")
@click.option("--ray", "ray_address", default=None, metavar="ADDRESS", help="run on a Ray cluster (e.g. auto, or HOST:6379)")
@click.option("-q", "--quiet", is_flag=True, help="no progress and no summary")
def batch(manifest: str, out_dir: str, workers: int | None, ray_address: str | None, quiet: bool) -> None:
    """Render every job of a MANIFEST (pipelines x scenes x sizes x set sweeps x cameras x AOVs): one EXR and one
    results.jsonl row each. Exit 0 when every job is done, 1 when some failed (each distinct error shown once),
    2 on a bad manifest."""
    from ..batch.run import run_batch

    summary = run_batch(manifest, out_dir, workers=workers, ray_address=ray_address, allow_paths=allowed_paths(),
                        progress=not quiet and sys.stderr.isatty(), echo=lambda t: click.echo(t, err=True))
    if not quiet:
        click.echo(summary.text())
    if summary.failed:
        click.echo(summary.failure_text(), err=True)
        sys.exit(1)




@click.command()
@click.argument("pipeline")
@click.argument("scene", default="default")
@click.option("--size", default="1920x1080", show_default=True, help="output size the values are timed at")
@click.option("--frames", default=20, show_default=True, type=click.IntRange(1, 10000), help="timed frames a value")
@click.option("--warmup", default=5, show_default=True, type=click.IntRange(0, 10000), help="untimed frames first")
def tune(pipeline: str, scene: str, size: str, frames: int, warmup: int) -> None:
    """Time each value of the pipeline's tunable params (a compute or a fragment pass, a visibility or a
    raster G-buffer) on this device and keep the fastest in its profile: plan and render use it from then on."""
    from ..studies.tune import run_tune

    device, path, measured = run_tune(pipeline, scene, parse_size(size), frames, warmup)
    click.echo(f"device: {device}")
    for param, m in measured:
        times = ", ".join(f"{v} {t:.3f} ms" for v, t in m.timings.items())
        click.echo(f"  {param}: {m.fastest()} ({times}; frame time, median of {frames}, {m.size[0]}x{m.size[1]}, {m.scene})")
    click.echo(f"profile: {path}")


def _sweep_value(name: str, raw: str) -> Any:
    """One ``--sweep`` value, read as ``--set`` reads one (bounded YAML scalar, one line): a YAML error in it
    was an internal error, a line break was taken into the value."""
    from ..lang.params import parse_set

    try:
        return parse_set(f"{name}={raw}")[1]
    except ValueError as exc:
        raise UsageError.at(Loc("--sweep", 1, 1), str(exc).replace("--set", "--sweep", 1), "bad-sweep") from None

