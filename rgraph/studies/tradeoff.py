"""``rgraph tradeoff``: what accuracy costs in time, measured on the user's own scene.

For every configuration of a sweep (the cartesian product of ``--sweep name=v1,v2,...``), the same run
gives the GPU time (timer queries, median of N frames) and the images, whose error is measured
against a reference:

- ``config``: a high-quality configuration of the same pipeline (``--reference-set k=v``);
- ``oracle-ao``: converged ray-traced AO (Embree, 512 kernel samples with random rotations per pixel,
  on a precise G-buffer) against the ``ao`` AOV;
- ``oracle-reflection``: ray-traced mirror reflections (see ``rgraph oracle reflection``) against the
  ``reflection`` AOV;
- ``oracle-shadow``: one Embree ray per pixel to the shadowed light (:mod:`rgraph.studies.shadow_oracle`)
  against the ``shadow`` AOV: visibility error, pixels wrongly lit or shadowed, the radiance it costs;
- ``oracle-ibl``: a float64 Monte-Carlo integral of the environment with the exact BRDF at random pixels
  (:mod:`rgraph.studies.ibl_oracle`) against the final image of a scene without lights;
- ``brdf``: the float64 numpy BRDF (exact Schlick power-5 Fresnel, which the spherical-Gaussian form
  approximates) on a precise G-buffer, against the final image.

Errors: mean absolute, RMS, max, and NVIDIA FLIP (``flip-evaluator``) on tonemapped images. DIR gets
``results.json``, ``table.csv``, ``table.md``, ``plot.png`` (error against time, Pareto front marked)
and ``strip.png`` (every configuration beside the reference).
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..core.atomic import unwritable_folder
from ..core.errors import Loc, PipelineError, RGraphError, UsageError
from ..core.extras import require
from ..core.limits import MAX_BENCH_FRAMES, MAX_RENDER_FRAMES, MAX_STUDY_CONFIGS
from ..lang.expr import suggest
from ..lang.loader import LoadedPipeline
from ..renderer import Renderer
from .configs import Captured, ConfigRender, RenderMany, local_many, render_config
from .references import errors as reference_errors
from .references import references
from .study_file import SPECIAL_SWEEPS, Study, load_study
from .tradeoff_report import fmt_value as _fmt
from .tradeoff_report import pareto_front, write_report

__all__ = ["Study", "load_study", "run_tradeoff", "REFERENCES", "pareto_front", "ConfigRender", "Captured", "RenderMany",
           "render_config"]

REFERENCES = ("config", "oracle-ao", "oracle-reflection", "oracle-shadow", "oracle-ibl", "brdf")
PRECISE = ["gbuffer.position_format=rgba32f", "gbuffer.normal_format=rgba32f", "hdr_format=rgba32f"]


def _configs(study: Study) -> list[dict[str, Any]]:
    names = list(study.sweeps)
    return [dict(zip(names, combo)) for combo in itertools.product(*(study.sweeps[n] for n in names))]


def run_tradeoff(study: Study, out_dir: str, progress: Callable[[str, int, int], None] | None = None,
                 size: tuple[int, int] | None = None, frames: int | None = None,
                 render_many: RenderMany | None = None) -> dict[str, Any]:
    """Render and time every configuration of ``study``, measure each against its references, write the
    table, plot and strip into ``out_dir``; returns what ``results.json`` holds. ``render_many`` runs the
    renders elsewhere (``rgraph tradeoff --ray``: on Ray workers); by default they run here, one by one."""
    from ..core.sizes import parse_size

    for ref in study.references:
        if ref not in REFERENCES:
            raise UsageError.at(Loc("--reference", 1, 1), f"unknown reference {ref!r}; known: {', '.join(REFERENCES)}",
                                "bad-reference")
    _require_extras(study)
    wh = size or parse_size(study.size)
    frames = study.frames if frames is None else frames  # 0 is a mistake, not "the study's"
    with Renderer(wh) as r:
        r.scene(study.scene)  # a bad scene fails here, before any render
        _check_study(r, study, out_dir, frames)
        return _sweep(r, study, out_dir, progress, wh, frames, render_many or local_many(r))


def _specs(study: Study, wh: tuple[int, int], frames: int) -> tuple[list[ConfigRender], list[dict[str, Any]], list[str]]:
    """The reference's render, then each configuration's: (specs, configurations, labels)."""
    scene = str(Path(study.scene).resolve()) if Path(study.scene).is_file() else study.scene  # the same file on any worker
    # the oracles want a precise G-buffer; the 'config' reference is the user's high-quality setting as given
    precise = [] if study.references == ["config"] else PRECISE
    ref_pipe = study.reference_pipeline or study.pipeline
    ss = study.supersample
    specs = [ConfigRender(ref_pipe, scene, (wh[0] * ss, wh[1] * ss), (*study.set, *precise, *study.reference_set),
                          tuple(_aovs_for(study, ref_pipe)), 1, 0, 0.0)]
    configs = _configs(study)
    labels = ["reference"]
    for cfg in configs:
        labels.append(", ".join(f"{k}={_fmt(v)}" for k, v in cfg.items()))
        pipe = str(cfg.get("pipeline", study.pipeline))
        overrides = (*study.set, *(f"{k}={_fmt(v)}" for k, v in cfg.items() if k not in SPECIAL_SWEEPS))
        specs.append(ConfigRender(pipe, scene, wh, overrides, tuple(_aovs_for(study, pipe)), frames, study.warmup,
                                  study.warmup_seconds, int(cfg.get("frames", 0))))
    return specs, configs, labels


def _sweep(r: Renderer, study: Study, out_dir: str, progress: Callable[[str, int, int], None] | None,
           wh: tuple[int, int], frames: int, render_many: RenderMany) -> dict[str, Any]:
    specs, configs, labels = _specs(study, wh, frames)
    finished = [0]

    def done(i: int) -> None:
        finished[0] += 1
        if progress:
            progress(labels[i], finished[0], len(specs))

    if progress:
        progress(labels[0], 0, len(specs))
    runs = render_many(specs, done)
    ref_spec, ref_run = specs[0], runs[0]
    ref_job = r.prepare(ref_spec.pipeline, ref_spec.scene, size=ref_spec.size, set=list(ref_spec.overrides),  # no GL
                        aovs=list(ref_spec.aovs))
    refs = references(study, ref_job, ref_run["outputs"], np.random.default_rng(2024))
    rows = [_row(study, cfg, label, spec.pipeline, run, refs)
            for cfg, label, spec, run in zip(configs, labels[1:], specs[1:], runs[1:])]
    images = [(label, _preview(study, run["outputs"])) for label, run in zip(labels[1:], runs[1:])]
    result = {"study": {**study.model_dump(), "frames": frames}, "size": list(wh), "frames": frames, "rows": rows,
              "device": ref_run["device"], "date": ref_run["date"]}
    _one_device(rows, out_dir, result)
    for kind in refs:
        front = pareto_front([row["effect_gpu_ms"] for row in rows], [row["errors"][kind]["mae"] for row in rows])
        result.setdefault("pareto", {})[kind] = [rows[i]["label"] for i in front]
    write_report(result, out_dir, images, _reference_preview(study, ref_run["outputs"], refs), refs)
    return result


def _one_device(rows: list[dict[str, Any]], out_dir: str, result: dict[str, Any]) -> None:
    """Times from different device models are not comparable: such a table is kept, with no Pareto plot."""
    models = sorted({str(row["device"]) for row in rows})
    if len(models) <= 1:
        return
    from ..core.atomic import atomic_path

    Path(out_dir).mkdir(parents=True, exist_ok=True)
    with atomic_path(Path(out_dir) / "results.json") as tmp:
        tmp.write_text(json.dumps(result, indent=2, default=str))
    counts = ", ".join(f"{m} ({sum(str(r['device']) == m for r in rows)} rows)" for m in models)
    raise RGraphError.at(Loc(out_dir), f"configurations were timed on {len(models)} device models ({counts}); no Pareto "
                         "plot mixes them: run on one device class (results.json keeps the rows)", "mixed-devices")


def _require_extras(study: Study) -> None:
    """Fail before the first render, in one line, when the tradeoff extra is not installed."""
    require("matplotlib", "rgraph tradeoff", "tradeoff")
    require("flip_evaluator", "rgraph tradeoff", "tradeoff")
    if any(r.startswith("oracle") for r in study.references):
        require("embreex", "rgraph tradeoff's ray-traced references", "tradeoff")


def _aovs_for(study: Study, pipeline: str) -> list[str]:
    """The AOVs the study's references need that ``pipeline`` has."""
    from ..lang.loader import load_pipeline

    need = {"P", "N", "material", *([study.metric_aov] if study.metric_aov else []), *_reference_aovs(study)}
    return sorted(need & set(load_pipeline(pipeline).model.outputs.aovs))


def _reference_aovs(study: Study) -> set[str]:
    """The AOVs the study's references compare or shade with, beyond the G-buffer's P, N and material."""
    need: set[str] = set()
    if "oracle-ao" in study.references:
        need |= {"ao"}
    if "oracle-reflection" in study.references:
        need |= {"albedo", "metallic", "roughness", "reflectivity", "reflection"}
    if "brdf" in study.references:
        need |= {"albedo", "metallic", "roughness", "emissive"}
    if "oracle-shadow" in study.references:
        need |= {"albedo", "shadow"}
    if "oracle-ibl" in study.references:
        need |= {"albedo", "roughness", "metallic"}
    return need


def _check_out_dir(out_dir: str) -> None:
    """--out can be made a folder and written, said before any render (nothing is made here): a name too
    long, a path through a file or into /proc failed only when the table was written, after every
    configuration had rendered."""
    why = unwritable_folder(out_dir)
    if why:
        raise UsageError.at(Loc("--out", 1, 1), f"cannot write the study's files into {out_dir[:200]}: {why}", "bad-output")


def _check_study(r: Renderer, study: Study, out_dir: str, frames: int) -> None:
    """What would fail (or mean nothing) only after the renders, said before them: each pipeline has what
    the references need (an oracle-reflection study of ssao was a KeyError), --passes names its passes
    (an unknown one timed as 0 ms), a sweep repeats no value, --frames is at least 1, --out is a folder."""
    from .oracle import require_aovs

    if not 1 <= frames <= MAX_BENCH_FRAMES:
        raise UsageError.at(Loc("--frames", 1, 1), f"frames must be in 1..{MAX_BENCH_FRAMES}, got {frames}", "bad-count")
    configs = 1
    for values in study.sweeps.values():
        configs *= max(1, len(values))
    if configs > MAX_STUDY_CONFIGS:
        raise UsageError.at(study.sweep_loc(next(iter(study.sweeps)), 0), f"the sweeps make {configs} configurations; "
                            f"a study renders at most {MAX_STUDY_CONFIGS}", "bad-sweep")
    if study.supersample > 1 and study.references != ["config"]:
        raise UsageError.at(Loc("--reference", 1, 1), f"a supersampled reference (supersample: {study.supersample}) is a "
                            "'config' reference alone: the oracles measure at the configurations' own size", "bad-reference")
    _check_out_dir(out_dir)
    for name, values in study.sweeps.items():
        shown = [_fmt(v) for v in values]
        if len(set(shown)) != len(shown):
            raise UsageError.at(Loc("--sweep", 1, 1), f"sweep {name} repeats a value: {', '.join(shown)}", "bad-sweep")
    need = sorted(_reference_aovs(study) - ({study.metric_aov} if study.metric_aov else set()))
    pipes = [study.pipeline, *map(str, study.sweeps.get("pipeline", []))]
    for pipe in dict.fromkeys([*pipes, *([study.reference_pipeline] if study.reference_pipeline else [])]):
        aovs = r.pipeline(pipe).model.outputs.aovs
        if study.metric_aov and study.metric_aov not in aovs:  # a KeyError after every render
            raise UsageError.at(study.key_loc("metric_aov", "--metric-aov"), f"pipeline {pipe} has no AOV "
                                f"{study.metric_aov!r}{suggest(study.metric_aov, aovs)} (its AOVs: "
                                f"{', '.join(aovs) or 'none'})", "missing-aov")
    for pipe in dict.fromkeys(pipes):
        model = (lp := r.pipeline(pipe)).model
        require_aovs(pipe, model.outputs.aovs, need, f"the references {', '.join(study.references)}")
        _check_sweep_values(lp, study)
        unknown = [n for n in study.passes if n not in model.passes and n.rsplit(".", 1)[0] not in model.passes]
        if unknown:
            raise UsageError.at(Loc("--passes", 1, 1), f"pipeline {pipe} has no pass {unknown[0]!r}"
                                f"{suggest(unknown[0], model.passes)}", "unknown-pass")
    _check_scene_has_what_references_compare(r, study)  # after the pipelines: lacking an AOV is the bigger mistake


# what each oracle compares, as the scene's feature that must be there: else every row's error is over no
# pixel (an internal error, after every render), or a plan with the effect culled measured against nothing
_REFERENCE_NEEDS = {"oracle-ao": ("occluders", "an occluder (SSAO is culled without one)"),
                    "oracle-reflection": ("reflective", "a reflective material (reflectivity > 0)"),
                    "oracle-shadow": ("shadowed_lights", "a light with shadow:"),
                    "oracle-ibl": ("environment", "an environment:")}


def _check_scene_has_what_references_compare(r: Renderer, study: Study) -> None:
    features = (scene := r.scene(study.scene)).features()
    for ref in study.references:
        if ref in _REFERENCE_NEEDS and not getattr(features, _REFERENCE_NEEDS[ref][0]):
            raise UsageError.at(Loc(scene.path), f"the reference {ref} needs a scene with "
                                f"{_REFERENCE_NEEDS[ref][1]}; this one has none: nothing to compare", "nothing-to-compare")


def _check_sweep_values(lp: LoadedPipeline, study: Study) -> None:
    """Each swept value is one the pipeline's param takes, said where the value was given: else the first bad
    one fails only when its configuration renders (after the reference), reported at a --set nobody gave."""
    from ..lang.params import resolve_params

    def check(overrides: list[str], at: Loc | None) -> None:
        try:
            resolve_params(lp.model.params, overrides, lambda n: lp.loc("params", n, key=True), Loc(lp.display))
        except PipelineError as exc:
            if at is None:  # the fixed overrides: each at its line in the study file, or its own --set
                raise PipelineError([replace(d, loc=study.set_loc(d.loc.line)) if d.loc.file == "--set" else d
                                     for d in exc.diagnostics]) from None
            raise PipelineError([replace(d, loc=at, rule="bad-sweep") if d.loc.file == "--set" else d
                                 for d in exc.diagnostics]) from None

    check(list(study.set), None)  # the fixed overrides' own mistakes stay at --set
    for name, values in study.sweeps.items():
        for i, v in enumerate(values):
            if name == "frames" and (isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= MAX_RENDER_FRAMES):
                raise UsageError.at(study.sweep_loc(name, i), f"frames must be whole numbers in 1..{MAX_RENDER_FRAMES}, "
                                    f"got {v!r}", "bad-sweep")
            if name not in SPECIAL_SWEEPS:
                check([f"{name}={_fmt(v)}"], study.sweep_loc(name, i))


def _row(study: Study, cfg: dict[str, Any], label: str, pipe: str, run: dict[str, Any], refs: dict[str, Any]) -> dict[str, Any]:
    times = {p["name"]: p["gpu_ms"]["median"] for p in run["passes"]}
    frame = run["frame_gpu_ms"]["median"]
    effect = sum(times.get(n, 0.0) for n in study.passes) if study.passes else frame
    errs = {kind: reference_errors(study, kind, ref, run["outputs"]) for kind, ref in refs.items()}
    return {"config": cfg, "label": label, "pipeline": pipe, "frame_gpu_ms": frame, "effect_gpu_ms": effect,
            "passes_ms": times, "errors": errs, "device": run["device"].get("renderer"), "host": run["device"].get("host")}


def _reference_preview(study: Study, out: Any, refs: dict[str, Any]) -> np.ndarray:
    """The reference's preview at the configurations' size (a supersampled one, box-filtered down)."""
    if study.supersample > 1 and study.metric_aov is None:
        from ..images.display import tonemap

        return tonemap(refs["config"])
    return _preview(study, out, reference=True)


def _preview(study: Study, out: Any, reference: bool = False) -> np.ndarray:
    from ..images.display import tonemap

    for ref, aov in (("oracle-ao", "ao"), ("oracle-shadow", "shadow")):  # one-channel truths: shown grey
        if ref in study.references and aov in out.aovs:
            v = np.clip(out.aovs[aov][1][..., 0], 0, 1)
            grey: np.ndarray = (np.repeat(v[..., None], 3, axis=2) * 255 + 0.5).astype(np.uint8)
            return grey
    if "oracle-reflection" in study.references and "reflection" in out.aovs and not reference:
        return tonemap(out.aovs["reflection"][1].astype(np.float64) * 4.0)
    return tonemap(out.color[..., :3])
