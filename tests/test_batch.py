"""rgraph batch: the example manifest (at 64x48) rendered by 2 Ray workers matches the serial run exactly, a
worker killed mid-run loses no job and doubles none, a rerun does no work, a broken pipeline fails alone and is
reported once, and manifest mistakes are one located line. One local Ray instance serves the whole module."""

from __future__ import annotations

import json
import logging
import math
import os
import signal
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from rgraph.batch.jobs import camera_views, expand
from rgraph.batch.manifest import CameraSet
from rgraph.batch.run import run_batch
from rgraph.cli import cli
from rgraph.images.compare import Tolerance, compare_images

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "batch.yaml"
STRICT = Tolerance(None, None, None, 1e-2)  # no tolerance given: any value off by more than 1e-6 fails

ray = pytest.importorskip("ray")


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False)
    yield
    ray.shutdown()


@pytest.fixture(scope="module")
def manifest(tmp_path_factory) -> Path:
    """The example manifest at 64x48 (24 jobs: 3 pipelines x 2 scenes x 4 orbit views)."""
    text = EXAMPLE.read_text()
    assert "size: 320x240" in text
    p = tmp_path_factory.mktemp("manifest") / "batch.yaml"
    p.write_text(text.replace("size: 320x240", "size: 64x48"))
    return p


@pytest.fixture(scope="module")
def serial(manifest, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("serial")
    s = run_batch(manifest, out, workers=1)
    assert (s.total, s.rendered, s.failed) == (24, 24, 0)
    return out


def _rows(out: Path) -> dict[str, dict]:
    rows = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert len({r["id"] for r in rows}) == len(rows)  # one row per job
    return {r["id"]: r for r in rows}


def _same_images(a: Path, b: Path) -> None:
    ra, rb = _rows(a), _rows(b)
    assert ra.keys() == rb.keys()
    for jid, row in ra.items():
        assert row["status"] == rb[jid]["status"] == "ok"
        res = compare_images(str(a / row["output"]), str(b / rb[jid]["output"]))
        assert res.problems(STRICT) == [] and res.max == 0.0, row["output"]


def test_the_example_expands_to_24_distinct_jobs(manifest) -> None:
    jobs = expand(manifest)
    assert len(jobs) == 24 and len({j.id for j in jobs}) == 24 and len({j.output for j in jobs}) == 24
    assert {j.pipeline for j in jobs} == {"deferred", "ssao", "dssao"} and {j.view for j in jobs} == {f"orbit{i:02d}" for i in range(4)}
    assert {tuple(j.aovs) for j in jobs if j.pipeline == "ssao"} == {("P", "Z", "N", "albedo", "material", "ao")}


@pytest.mark.slow
def test_two_workers_render_what_the_serial_run_renders(local_ray, manifest, serial, tmp_path) -> None:
    s = run_batch(manifest, tmp_path, workers=2)
    assert (s.total, s.rendered, s.failed, s.workers) == (24, 24, 0, 2)
    rows = _rows(tmp_path)
    assert len({r["pid"] for r in rows.values()}) == 2 and os.getpid() not in {r["pid"] for r in rows.values()}
    threads = os.environ.get("LP_NUM_THREADS") or str(max(1, (os.cpu_count() or 1) // 2))  # llvmpipe: cores shared out
    assert all(r["device"] and r["lp_num_threads"] == threads for r in rows.values())
    _same_images(serial, tmp_path)


@pytest.mark.slow
def test_a_killed_worker_loses_no_job_and_doubles_none(local_ray, manifest, serial, tmp_path) -> None:
    seen: list[str] = []
    killed: list[int] = []

    def kill_once(row: dict) -> None:
        seen.append(row["id"])
        if not killed and row["status"] == "ok":  # its worker has its next job in flight: kill it mid-run
            killed.append(row["pid"])
            os.kill(row["pid"], signal.SIGKILL)

    s = run_batch(manifest, tmp_path, workers=2, on_result=kill_once)
    assert killed and (s.rendered, s.failed) == (24, 0)
    assert sorted(seen) == sorted(set(seen)) and len(seen) == 24  # every job recorded exactly once
    rows = _rows(tmp_path)
    assert max(r["attempts"] for r in rows.values()) >= 2  # the job the dead worker held ran again, elsewhere
    assert len(list(tmp_path.rglob("*.exr"))) == 24 and not list(tmp_path.rglob(".*rgraph-*"))
    _same_images(serial, tmp_path)


def test_a_rerun_does_no_work_and_redoes_a_damaged_output(manifest, serial, tmp_path) -> None:
    out = tmp_path / "out"
    run_batch(manifest, out, workers=1)
    table = (out / "results.jsonl").read_bytes()
    s = run_batch(manifest, out, workers=1)
    assert (s.skipped, s.rendered, s.failed) == (24, 0, 0)
    assert (out / "results.jsonl").read_bytes() == table
    victim = next(iter(_rows(out).values()))["output"]
    (out / victim).write_bytes((out / victim).read_bytes()[:100])  # torn or tampered: its checksum fails
    s = run_batch(manifest, out, workers=1)
    assert (s.skipped, s.rendered) == (23, 1)
    _same_images(serial, out)


def test_a_broken_pipeline_is_reported_once_and_the_rest_finish(tmp_path) -> None:
    (tmp_path / "broken.yaml").write_text("extends: deferred\npasses:\n  composition:\n    fragment: broken.frag\n")
    (tmp_path / "broken.frag").write_text("#version 430\nout vec4 o;\nvoid main() { o = vec4(1.0) +; }\n")
    (tmp_path / "m.yaml").write_text("size: 64x48\npipelines: [deferred, broken.yaml]\nscenes: [default]\n"
                                     "cameras: [{orbit: {views: 3, radius: 5, height: 2}}]\n")
    res = CliRunner().invoke(cli, ["batch", str(tmp_path / "m.yaml"), "--out", str(tmp_path / "out"), "--workers", "1"])
    assert res.exit_code == 1
    errors = [line for line in res.stderr.splitlines() if ": error: " in line]
    assert len(errors) == 1 and "broken.frag:3:" in errors[0] and errors[0].endswith("[shader-compile]")
    assert "3 jobs failed with 1 distinct error" in res.stderr
    rows = _rows(tmp_path / "out")
    assert sorted(r["status"] for r in rows.values()) == ["failed"] * 3 + ["ok"] * 3
    assert all((tmp_path / "out" / r["output"]).is_file() == (r["status"] == "ok") for r in rows.values())


@pytest.mark.parametrize("text, where, rule", [
    ("pipelines: [deferred]\nscenes: [default]\ncolour: 3\n", "3:1", "unknown-key"),
    ("pipelines: [deferred, nope]\nscenes: [default]\n", "1:23", "io"),
    ("pipelines: [deferred]\nscenes: [default]\ncameras:\n  - {orbit: {views: 4, radius: 5}, random: {views: 2, min: [0, 0, 0], max: [1, 1, 1]}}\n", "4:5", "invalid-value"),
    ("pipelines: [deferred]\nscenes: [default]\nsize: 64by48\n", "3:7", "invalid-value"),
    ("pipelines: [deferred]\nscenes: [default]\nsweep: {a: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10], b: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\ncameras: [{orbit: {views: 2000, radius: 5}}]\n", "1:1", "batch-limit"),
    ("groups:\n  - {scenes: [default]}\n", "2:5", "missing-key"),
    ("pipelines: [deferred\nscenes: x\n", "2:7", "yaml-syntax"),
    ("pipelines: [deferred]\nscenes: [default]\ncameras: [{explicit: [{position: [0, 1, 2], fov: 500}]}]\n", "3:50", "invalid-value"),
    ("pipelines: [deferred]\nscenes: [default]\ngroups:\n  - {scenes: [default, gone.yaml]}\n", "4:24", "io"),
    # values the manifest gives a param, checked before anything runs (one became a failed job among rendered ones)
    ("pipelines: [ssao]\nscenes: [corner]\nsweep: {ssao.samples: [8, abc]}\n", "3:27", "bad-set"),
    ("pipelines: [ssao, deferred]\nscenes: [corner]\nsweep: {ssao.samples: [8, 16]}\n", "3:24", "bad-set"),
    ("pipelines: [ssao]\nscenes: [corner]\nset: {ssao.samples: 8}\nsweep: {ssao.samples: [16, 32]}\n", "4:9", "bad-set"),
])
def test_manifest_errors_are_one_located_line(tmp_path, text, where, rule) -> None:
    (tmp_path / "m.yaml").write_text(text)
    res = CliRunner().invoke(cli, ["batch", str(tmp_path / "m.yaml"), "--out", str(tmp_path / "out"), "--workers", "1"])
    assert res.exit_code == 2
    assert res.stderr.count("\n") == 1 and "Traceback" not in res.stderr
    assert res.stderr.startswith(f"{tmp_path / 'm.yaml'}:{where}: error: ") and res.stderr.strip().endswith(f"[{rule}]")
    assert not (tmp_path / "out").exists()


def test_camera_sets() -> None:
    orbit = camera_views(CameraSet.model_validate({"orbit": {"views": 8, "target": [1, 0.5, -2], "radius": 3, "height": 1}, "fov": 30}))
    pos = np.array([v["position"] for v in orbit])
    assert len(orbit) == 8 and all(v["target"] == [1, 0.5, -2] and v["fov"] == 30 for v in orbit)
    assert np.allclose(np.hypot(pos[:, 0] - 1, pos[:, 2] + 2), 3) and np.allclose(pos[:, 1], 1.5)
    assert len({tuple(p) for p in pos.round(6)}) == 8  # 360 degrees: the last view is not the first again
    spec = {"random": {"views": 5, "seed": 7, "min": [-1, 1, 3], "max": [1, 2, 4]}}
    a, b = (camera_views(CameraSet.model_validate(spec)) for _ in range(2))
    assert a == b and all(-1 <= v["position"][0] <= 1 and 1 <= v["position"][1] <= 2 for v in a)
    assert camera_views(CameraSet.model_validate({"scene": True})) == [{}]


@pytest.mark.gl
def test_a_camera_override_renders_what_a_scene_with_that_camera_renders() -> None:
    import dataclasses

    import rgraph
    from rgraph.scene.model import Camera

    cam = Camera(position=(3.0, 2.0, 4.0), target=(0.0, 0.5, 0.0))
    with rgraph.Renderer(size=(64, 48)) as r:
        moved = r.render("ssao", "default", aovs=["ao", "N"], camera=cam)
        back = r.render("ssao", "default", aovs=["ao", "N"])  # the same executor, its own camera again
        own = r.render("ssao", "default", aovs=["ao", "N"], frames=1)
        fresh = r.render("ssao", dataclasses.replace(r.scene("default"), camera=cam), aovs=["ao", "N"])
    assert all(np.array_equal(moved[k], fresh[k]) and np.array_equal(back[k], own[k]) for k in moved)
    assert not np.array_equal(moved["color"], back["color"]) and math.isfinite(float(moved["ao"].mean()))


@pytest.mark.slow
def test_tradeoff_fans_out_to_the_same_workers_and_numbers(local_ray, tmp_path) -> None:
    pytest.importorskip("flip_evaluator")
    pytest.importorskip("matplotlib")
    from rgraph.batch.fanout import RayConfigs
    from rgraph.studies.tradeoff import Study, run_tradeoff

    study = Study(pipeline="ssao_compute", scene="corner", size="64x48", sweeps={"ssao.samples": [8, 16, 32]},
                  references=["config"], reference_set=["ssao.samples=64"], frames=2, warmup=1, warmup_seconds=0.0)
    here = run_tradeoff(study, str(tmp_path / "here"))
    with RayConfigs(2, None) as many:
        fanned = run_tradeoff(study, str(tmp_path / "ray"), render_many=many)
    assert [r["label"] for r in fanned["rows"]] == [r["label"] for r in here["rows"]]
    assert [r["errors"]["config"]["mae"] for r in fanned["rows"]] == [r["errors"]["config"]["mae"] for r in here["rows"]]
    assert len({r["device"] for r in fanned["rows"]}) == 1 and all(r["device"] for r in fanned["rows"])
    assert (tmp_path / "ray" / "plot.png").is_file()


def test_a_table_timed_on_two_device_models_gets_no_pareto_plot(tmp_path) -> None:
    from rgraph.core.errors import RGraphError
    from rgraph.studies.tradeoff import _one_device

    rows = [{"label": "a", "device": "NVIDIA H100"}, {"label": "b", "device": "llvmpipe"}]
    _one_device(rows[:1], str(tmp_path), {"rows": rows[:1]})  # one model: fine
    with pytest.raises(RGraphError) as e:
        _one_device(rows, str(tmp_path), {"rows": rows})
    assert e.value.diagnostics[0].rule == "mixed-devices" and "2 device models" in e.value.diagnostics[0].message
    assert json.loads((tmp_path / "results.json").read_text())["rows"] == rows and not (tmp_path / "plot.png").exists()


def test_one_worker_runs_in_process_without_importing_ray(tmp_path) -> None:
    import subprocess
    import sys

    (tmp_path / "m.yaml").write_text("size: 32x24\npipelines: [deferred]\nscenes: [corner]\ncameras: [{orbit: {views: 2, radius: 5}}]\n")
    code = ("import sys\nfrom rgraph.batch.run import run_batch\n"
            f"s = run_batch({str(tmp_path / 'm.yaml')!r}, {str(tmp_path / 'out')!r}, workers=1)\n"
            "print(s.rendered, 'ray' in sys.modules)")
    (tmp_path / "tmp").mkdir()
    env = {**os.environ, "TMPDIR": str(tmp_path / "tmp")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env).stdout
    assert out.split() == ["2", "False"]
    assert not list((tmp_path / "tmp").iterdir())  # every run left an empty rgraph-batch-* folder there


def test_an_address_nothing_listens_on_is_one_line(tmp_path) -> None:
    (tmp_path / "m.yaml").write_text("pipelines: [deferred]\nscenes: [corner]\n")
    res = CliRunner().invoke(cli, ["batch", str(tmp_path / "m.yaml"), "--out", str(tmp_path / "out"), "--ray", "127.0.0.1:1"])
    assert res.exit_code == 2 and res.stderr.startswith("--ray:1:1: error: cannot connect to Ray at 127.0.0.1:1") and res.stderr.count("\n") == 1


def test_two_runs_into_one_folder_keep_every_row(tmp_path) -> None:
    """Two `rgraph batch` runs into one --out lost rows (300 rows for 302 EXRs): the first run's rewrite
    replaced the file the second was appending to, and wrote only what the first had in memory."""
    from rgraph.batch.results import ResultsTable

    a, b = ResultsTable(tmp_path), ResultsTable(tmp_path)
    for i in range(5):
        a.append({"id": f"a{i}", "status": "ok"})
        b.append({"id": f"b{i}", "status": "ok"})
    a.compact([f"a{i}" for i in range(5)])  # run A ends while B goes on
    for i in range(5, 8):
        b.append({"id": f"b{i}", "status": "ok"})
    b.compact([f"b{i}" for i in range(8)])
    ids = [json.loads(line)["id"] for line in (tmp_path / "results.jsonl").read_text().splitlines()]
    assert sorted(ids) == sorted([f"a{i}" for i in range(5)] + [f"b{i}" for i in range(8)]) and len(ids) == len(set(ids))


def test_a_row_pointing_outside_out_is_not_done(tmp_path) -> None:
    """Resume trusted a row's output outside --out: the job was skipped and its EXR never written there."""
    from rgraph.batch.results import ResultsTable, sha256_file

    (tmp_path / "elsewhere.exr").write_bytes(b"x")
    out = tmp_path / "out"
    t = ResultsTable(out)
    t.append({"id": "j", "status": "ok", "output": "../elsewhere.exr", "sha256": sha256_file(tmp_path / "elsewhere.exr")})
    assert not ResultsTable(out).done("j")


def test_an_out_folder_that_cannot_be_made_is_one_line(tmp_path) -> None:
    """--out /proc/x passed the permission check and ended as an internal error (FileNotFoundError)."""
    (tmp_path / "m.yaml").write_text("size: 16x9\npipelines: [deferred]\nscenes: [default]\n")
    res = CliRunner().invoke(cli, ["batch", str(tmp_path / "m.yaml"), "--out", "/proc/rgraph-no-such/x"])
    # said before any folder is made: /proc takes no new files (root passes os.access there)
    assert res.exit_code == 2 and res.stderr.startswith("--out:1:1: error: cannot write /proc/rgraph-no-such/x/results.jsonl: "
                                                        "no permission to write in /proc") and res.stderr.count("\n") == 1


def test_a_long_temp_folder_does_not_stop_ray(tmp_path, monkeypatch) -> None:
    """Ray put its sockets under TMPDIR and crashed at start once that path passed ~40 characters (the
    kernel's 107-byte socket path): a long one gets a short folder of this user's under /tmp instead."""
    import os
    import tempfile

    from rgraph.batch.pool import ray_temp_dir

    monkeypatch.setattr(tempfile, "tempdir", "/tmp")
    assert ray_temp_dir() == "/tmp/ray"
    long_dir = tmp_path / ("x" * 60)
    long_dir.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(long_dir))
    short = ray_temp_dir()
    assert short == f"/tmp/rgraph-ray-{os.getuid()}" and os.path.isdir(short)
    assert len(short) + len("/ray/session_2026-12-23_23-06-34_123456_12345/sockets/plasma_store") <= 107


def test_checking_a_manifest_loads_each_pipeline_once(tmp_path, monkeypatch) -> None:
    """Checking grew faster than the manifest: every entry loaded its pipeline again (1,000 entries naming
    one pipeline: 16.6 s before the one job; 99 groups of them: nothing after a minute). Each distinct
    pipeline is loaded once now, whatever the number of entries and groups; the jobs are the same."""
    import rgraph.batch.jobs as jobs_module
    from rgraph.lang.loader import load_pipeline as real

    loads: list[str] = []
    def counted(src: str, *a: object, **k: object) -> object:
        loads.append(src)
        return real(src, *a, **k)  # type: ignore[arg-type]

    monkeypatch.setattr(jobs_module, "load_pipeline", counted)
    groups = "".join("  - pipelines: [" + ", ".join(["deferred"] * 300 + ["ssao"]) + "]\n    set: {hdr_format: rgba16f}\n"
                     for _ in range(5))
    (tmp_path / "m.yaml").write_text("size: 32x18\nscenes: [default, corner]\ngroups:\n" + groups)
    jobs = expand(tmp_path / "m.yaml")
    assert sorted(loads) == ["deferred", "ssao"]
    assert sorted((j.pipeline, j.scene) for j in jobs) == [("deferred", "corner"), ("deferred", "default"),
                                                          ("ssao", "corner"), ("ssao", "default")]
