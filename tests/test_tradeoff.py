"""rgraph tradeoff: the studies run small on llvmpipe; tables have their shape; error falls as quality rises."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import run_cli

from rgraph import Renderer
from rgraph.studies.tradeoff import load_study, pareto_front, run_tradeoff


def _rows(res, **cfg):
    return next(r for r in res["rows"] if all(r["config"][k] == v for k, v in cfg.items()))


def test_pareto_front() -> None:
    assert pareto_front([1, 2, 3, 4], [4, 1, 2, 0.5]) == [0, 1, 3]


@pytest.mark.slow
def test_ssao_samples_and_blur_study(tmp_path) -> None:
    res = run_tradeoff(load_study("ssao_samples_blur"), str(tmp_path), size=(96, 72), frames=1)
    assert len(res["rows"]) == 15
    for f in ("table.md", "table.csv", "results.json", "plot.png", "strip.png"):
        assert (tmp_path / f).stat().st_size > 0
    with open(tmp_path / "table.csv") as fh:
        table = list(csv.reader(fh))
    assert table[0][:4] == ["ssao.samples", "ssao.blur_size", "effect_gpu_ms", "frame_gpu_ms"] and len(table) == 16
    cfg = lambda s, b: _rows(res, **{"ssao.samples": s, "ssao.blur_size": b})["errors"]["config"]["mae"]
    # against SSAO's own converged setting, more samples and more blur cut the error
    assert cfg(128, 4) < 1e-3 < cfg(64, 4) < cfg(8, 4) < cfg(8, 1)
    # and against the ray-traced truth, the best setting beats the cheapest
    ora = lambda s, b: _rows(res, **{"ssao.samples": s, "ssao.blur_size": b})["errors"]["oracle-ao"]["mae"]
    assert ora(128, 1) < ora(8, 1)
    assert all(r["effect_gpu_ms"] > 0 for r in res["rows"])
    assert json.loads((tmp_path / "results.json").read_text())["pareto"]["config"]


@pytest.mark.slow
def test_ssr_steps_study(tmp_path) -> None:
    res = run_tradeoff(load_study("ssr_steps"), str(tmp_path), size=(96, 54), frames=1)
    assert len(res["rows"]) == 15
    e = lambda s, r: _rows(res, **{"ssr.steps": s, "ssr.refine": r})["errors"]["oracle-reflection"]["mae"]
    assert e(128, 6) < e(8, 0)
    assert e(64, 6) <= e(64, 0) * 1.05


def test_fresnel_study(tmp_path) -> None:
    res = run_tradeoff(load_study("fresnel"), str(tmp_path), size=(96, 72), frames=1)
    sg = _rows(res, **{"pbr.fresnel": "spherical_gaussian"})["errors"]["brdf"]
    pw = _rows(res, **{"pbr.fresnel": "schlick_pow5"})["errors"]["brdf"]
    # the exact power is the reference (what is left is fp32 rounding); the fit is close, not equal
    assert pw["mae"] < sg["mae"] / 2 and 1e-6 < sg["mae"] < 1e-2
    assert sg["flip"] is not None and sg["flip"] < 0.05


def test_cli_with_explicit_sweep(tmp_path) -> None:
    res = run_cli("tradeoff", "ssao_compute", "corner", "--sweep", "ssao.samples=8,32", "--reference", "config",
                  "--reference-set", "ssao.samples=128", "--size", "64x48", "--frames", "1", "--out", str(tmp_path))
    assert res.exit_code == 0, res.stderr
    assert "ssao.samples=8" in res.stdout and "config: MAE" in res.stdout
    assert (tmp_path / "plot.png").exists()


def test_cli_usage_errors() -> None:
    res = run_cli("tradeoff", "ssao", "corner")
    assert res.exit_code == 2 and "give PIPELINE SCENE --sweep" in res.stderr


@pytest.mark.parametrize("args, words", [
    (["--reference", "oracle-reflection"], "pipeline ssao lacks reflection (built-in ones that have them: full, ssr"),  # KeyError
    (["--reference", "oracle-ao", "--passes", "nosuch"], "pipeline ssao has no pass 'nosuch'"),  # timed as 0 ms
    (["--reference", "oracle-ao", "--frames", "0"], "frames must be in 1..100000, got 0"),
    (["--reference", "oracle-ao", "--out", "README.md"], "README.md is a file, not a folder"),  # FileExistsError
    (["--reference", "oracle-ao", "--sweep", "ssao.samples=16"], "ssao.samples is swept twice"),
    (["--reference", "oracle-ao", "--sweep", "ssao.blur_size=2,2"], "sweep ssao.blur_size repeats a value: 2, 2"),
])
def test_a_study_that_would_fail_or_mean_nothing_is_refused_before_rendering(args, words) -> None:
    res = run_cli("tradeoff", "ssao", "corner", "--sweep", "ssao.samples=8", "--size", "32x18", *args)
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and words in lines[0] and "internal error" not in lines[0], lines


@pytest.mark.parametrize("sweep, words", [
    ("ssao.samples=8,abc", "ssao.samples must be an integer, got 'abc' (declared at pipelines/fragments/ao_common.yaml:3:3)"),
    ("ssao.nope=8,16", "has no param 'ssao.nope' (did you mean 'ssao.seed'?)"),
])
def test_a_bad_swept_value_is_refused_up_front_at_the_sweep(sweep, words) -> None:
    """Not at a --set nobody gave, and not only once its configuration renders (after the reference)."""
    res = run_cli("tradeoff", "ssao", "corner", "--sweep", sweep, "--reference", "oracle-ao", "--size", "32x18")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0].startswith("--sweep:1:1: error: ") and words in lines[0] and lines[0].endswith("[bad-sweep]"), lines


def test_a_bad_swept_value_in_a_study_file_is_reported_at_its_line(tmp_path: Path) -> None:
    study = tmp_path / "s.yaml"
    study.write_text("pipeline: ssao\nscene: corner\nsize: 32x18\nsweeps:\n  ssao.samples: [8,\n    1000]\n"
                     "references: [oracle-ao]\n")
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(f"{study}:6:5: error: ssao.samples 1000 is above the maximum 128"), lines
    assert not (tmp_path / "out").exists()  # nothing rendered, nothing half-written


@pytest.mark.parametrize("pipeline, scene, sweep, ref, needs", [
    ("full", "default", "ssr.steps=8,16", "oracle-reflection", "a reflective material"),  # after every render: internal error
    ("ssao", "one_sphere", "ssao.samples=8,16", "oracle-ao", "an occluder"),  # one convex object: SSAO culled
])
def test_a_reference_with_nothing_to_compare_in_the_scene_is_refused_before_rendering(tmp_path: Path, pipeline, scene,
                                                                                      sweep, ref, needs) -> None:
    if scene == "one_sphere":
        scene = str(tmp_path / "one_sphere.yaml")
        Path(scene).write_text("lights: [{type: point, position: [0, 2, 2]}]\nmaterials: {m: {model: lambert}}\n"
                               "objects: [{shape: {type: sphere}, material: m}]\n")
    res = run_cli("tradeoff", pipeline, scene, "--sweep", sweep, "--reference", ref, "--size", "32x18",
                  "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith("[nothing-to-compare]"), lines
    assert f"the reference {ref} needs a scene with {needs}" in lines[0] and not (tmp_path / "out").exists()


def test_a_supersampled_config_reference_is_box_filtered_and_alone() -> None:
    """``supersample: k`` renders the reference k times the size a side and averages each k x k block
    (what an anti-aliasing study measures against); the oracles measure at the configurations' size, so
    a supersampled reference beside them is refused before any render."""
    from rgraph.studies.references import _box_down
    from rgraph.studies.tradeoff import Study, run_tradeoff

    img = np.arange(4 * 6 * 3, dtype=np.float64).reshape(4, 6, 3)
    down = _box_down(img, 2)
    assert down.shape == (2, 3, 3) and down[0, 0, 0] == img[:2, :2, 0].mean()
    study = Study(pipeline="taa", scene="default", sweeps={"taa.clamp": [True]}, references=["config", "oracle-ao"],
                  supersample=4)
    from rgraph import UsageError

    with pytest.raises(UsageError) as exc:
        run_tradeoff(study, "unused")
    assert exc.value.diagnostics[0].rule == "bad-reference"


def test_a_frames_sweep_measures_the_image_after_exactly_that_many_frames(tmp_path: Path) -> None:
    """TAA's error against frames (the built-in study ``taa``): each row's image is the one after its
    frames of a fresh sequence, whatever the timed frames before it; more frames, less error."""
    study = load_study("taa").model_copy(update={"sweeps": {"frames": [1, 8], "taa.clamp": [False]}})
    res = run_tradeoff(study, str(tmp_path), size=(64, 36), frames=3)
    mae = {row["config"]["frames"]: row["errors"]["config"]["mae"] for row in res["rows"]}
    assert mae[8] < 0.6 * mae[1], mae
    with Renderer(size=(64, 36)) as r:  # a fresh renderer's 8 frames: the same image as the row's
        fresh = r.render("taa", "default", frames=8, set={"taa.clamp": False})["color"]
        job = r.prepare("taa", "default", set={"taa.clamp": False})
        r.run(job, frames=5)
        r.executor(job).restart_sequence()
        again = r.run(job, frames=8)["color"]
    assert np.array_equal(fresh, again)


def test_a_frames_sweep_value_that_is_no_frame_count_is_refused_at_its_line(tmp_path: Path) -> None:
    study = tmp_path / "s.yaml"
    study.write_text("pipeline: taa\nscene: default\nsize: 32x18\nsweeps:\n  frames: [1, 0]\nreferences: [config]\n")
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(f"{study}:5:15: error: frames must be whole numbers in 1..") and "got 0" in lines[0], lines


def test_a_metric_aov_the_pipeline_lacks_is_refused_before_rendering(tmp_path: Path) -> None:
    """metric_aov: nope was an internal error (KeyError) after every render."""
    study = tmp_path / "s.yaml"
    study.write_text("pipeline: ssao\nscene: corner\nsize: 16x9\nsweeps:\n  ssao.samples: [8, 16]\n"
                     "references: [config]\nmetric_aov: nope\n")
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].startswith(f"{study}:7:13: error: pipeline ssao has no AOV 'nope'"), lines
    assert lines[0].endswith("[missing-aov]") and not (tmp_path / "out").exists()


def test_a_studys_title_is_its_name_and_description_cut_short_never_the_out_folder() -> None:
    from rgraph.studies.tradeoff_report import _title

    assert _title({"description": "SSAO samples x blur", "pipeline": "ssao", "scene": "corner"}) == "SSAO samples x blur"
    assert _title({"name": "ssao_samples", "description": "SSAO samples x blur", "pipeline": "ssao",
                   "scene": "corner"}) == "ssao_samples: SSAO samples x blur"
    assert _title({"description": "", "pipeline": "ssao", "scene": "corner"}) == "ssao on corner"
    huge = _title({"description": "x" * 3_000_000, "pipeline": "p", "scene": "s"})
    assert len(huge) == 160 and huge.endswith("…")
    assert load_study("ssao_scale").name == "ssao_scale"


def test_plot_titles_wrap_and_strip_labels_stay_under_their_tiles() -> None:
    """The plot's title ran off the figure and the strip's labels overlapped their neighbours at small
    sizes: titles wrap to the figure's width (at most N lines), labels to their tile's pixels."""
    from PIL import Image, ImageDraw, ImageFont

    from rgraph.studies.tradeoff_report import _strip, label_lines, wrap_title

    lines = wrap_title("word " * 80, 40, 3)
    assert len(lines) == 3 and all(len(x) <= 40 for x in lines) and lines[-1].endswith("…")
    assert wrap_title("short", 40, 3) == ["short"]
    draw = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    font = ImageFont.load_default()
    label = "ssao.samples=64, ssao.blur_size=4, ssao.radius=0.5, ssao.scale=0.5"
    for width in (40, 100, 154):
        out = label_lines(draw, font, label, width)
        assert 1 <= len(out) <= 3 and all(draw.textlength(x, font=font) <= width for x in out), (width, out)
    tiny = np.zeros((18, 32, 3), np.uint8)
    sheet = _strip([(label, tiny), (label, tiny)], tiny)
    assert sheet.shape[1] == 3 * 160  # tiles of a 32x18 render enlarged to a legible width


def test_strip_and_labels_stay_bounded_for_odd_renders_and_values() -> None:
    """A 1x4096 render was enlarged 160x both ways (a 960x655378 strip, 6 GB); a 20,000-character swept
    value cost one text measurement per character (331 s): the tile is bounded by height too, and a label
    is cut by bisection after what could ever fit."""
    from PIL import Image, ImageDraw, ImageFont

    from rgraph.studies.tradeoff_report import _strip, label_lines

    tall = np.zeros((4096, 1, 3), np.uint8)
    assert _strip([("a", tall)] * 5, tall).shape[0] < 400

    class Counting:
        def __init__(self) -> None:
            self.draw, self.calls = ImageDraw.Draw(Image.new("RGB", (1, 1))), 0

        def textlength(self, text: str, font: Any) -> float:
            self.calls += 1
            return float(self.draw.textlength(text, font=font))

    d = Counting()
    out = label_lines(d, ImageFont.load_default(), "y" * 20000, 100)
    assert len(out) == 1 and out[0].endswith("…") and d.calls < 40


def test_a_studys_fixed_overrides_are_located_where_they_were_given(tmp_path) -> None:
    """The study's own set: entries and the command line's --set were one list, reported by place in it: a
    mistake in the file came out as --set:2:1, the user's first --set as --set:3:1."""
    study = tmp_path / "s.yaml"
    study.write_text("pipeline: ssao\nscene: corner\nsize: 32x18\nsweeps: {ssao.samples: [8, 16]}\n"
                     "set: [ssao.radius=0.5, ssao.sampels=3]\nreferences: [config]\n")
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "o"))
    assert res.exit_code == 2 and res.stderr.startswith(f"{study}:5:24: error: the pipeline pipelines/ssao.yaml has no "
                                                        "param 'ssao.sampels'")
    study.write_text(study.read_text().replace("ssao.sampels=3", "ssao.blur_size=2"))
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "o"), "--set", "ssao.sampels=3")
    assert res.exit_code == 2 and res.stderr.startswith("--set:1:1: error: the pipeline pipelines/ssao.yaml has no param")
