"""The tutorial's example effect (examples/fog, docs/writing-a-pass.md): lint, plan, physics, culling, golden."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT, assert_matches_golden, render_job, run_cli

from rgraph.compiler.compile import compile_plan
from rgraph.images.exr import read_exr
from rgraph.lang.loader import load_pipeline
from rgraph.renderer import prepare
from rgraph.scene.data import projection_matrix
from rgraph.scene.load import load_scene

FOG = "examples/fog/fog.yaml"
SIZE = (160, 90)

# Relative tolerances against float64, by the format of the lit image (the fog factor follows it:
# r32f with rgba32f, r16f with rgba16f).
# - rgba32f: the shader rebuilds P from a depth near 1 in float32, which loses ~2^-17 of the distance
#   (measured: 8e-6 in f, 3e-6 in the colour); 5e-5 leaves room for another driver.
# - rgba16f: one fp16 ulp is 2^-10 of the value at worst, and llvmpipe truncates on image stores
#   instead of rounding (measured: 9.5e-4 in f, 9.7e-4 in the colour), plus the float32 part above.
TOLERANCE = {"rgba32f": 5e-5, "rgba16f": 2.0 ** -10 + 5e-5}


def _fog_with_depth_aov():
    """examples/fog/fog.yaml plus, for the test only, the raw depth buffer as an AOV."""
    return load_pipeline({"version": 1, "extends": FOG,
                          "outputs": {"aovs": {"depth": {"texture": "depth", "select": "r"}}}}, base_dir=ROOT)


def _reference(job, depth: np.ndarray):
    """(fog factor f, geometry mask) in float64 from the depth buffer and the scene's camera.

    Row 0 of the image is the top; a pixel's centre goes through the inverse projection with the
    depth mapped to NDC (2d - 1); the distance is |P| in view space; the background (depth 1) gets f = 0.
    """
    h, w = depth.shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    d = depth.astype(np.float64)
    ndc = np.stack([(xs + 0.5) / w * 2 - 1, 1 - (ys + 0.5) / h * 2, 2 * d - 1, np.ones_like(d)], axis=-1)
    q = ndc @ np.linalg.inv(projection_matrix(job.scene, (w, h))).T
    dist = np.linalg.norm(q[..., :3] / q[..., 3:], axis=-1)
    geo = d < 1.0
    f = np.where(geo, np.exp(-job.plan.params["fog.density"] * np.where(geo, dist, 0.0)), 0.0)
    return f, geo


def test_example_lints_clean() -> None:
    res = run_cli("lint", FOG)
    assert res.exit_code == 0, res.stdout + res.stderr
    assert res.stdout.strip() == "" and res.stderr.strip() == ""
    res = run_cli("lint", FOG, "--format", "json")
    assert res.exit_code == 0 and res.stdout.strip() == "[]"


def test_plan_orders_the_pass_and_derives_its_barriers() -> None:
    plan = prepare(FOG, "default", SIZE, aovs=["fog"]).plan
    assert [p.name for p in plan.passes] == ["gbuffer_lambert", "composition", "fog"]
    assert plan.color_output == "hdr"
    # the composition renders hdr (coherent): the fog pass's image loads need no barrier; its image
    # stores need one before read-back
    assert plan.pass_named("fog").barriers == [] and plan.final_barriers == ["texture_update"]
    # with the composition as a compute pass (image stores) the fog pass needs shader_image_access first
    lp = load_pipeline({"version": 1, "extends": FOG, "include": ["pipelines/fragments/composition_compute.yaml"]},
                       base_dir=ROOT)
    plan = compile_plan(lp, features=load_scene("default").features(), size=SIZE)
    assert plan.pass_named("composition").kind == "compute"
    assert plan.pass_named("fog").barriers == ["shader_image_access"]


@pytest.mark.parametrize("hdr", ["rgba32f", "rgba16f"])
def test_fog_matches_float64_reference(hdr) -> None:
    sets = [f"hdr_format={hdr}"]
    job, out = render_job(_fog_with_depth_aov(), "default", SIZE, sets, ["depth", "fog"])
    _, base = render_job("deferred", "default", SIZE, sets)
    assert out.aovs["fog"][1].dtype == np.float32
    f, geo = _reference(job, out.aovs["depth"][1][..., 0])
    assert 0.3 < geo.mean() < 0.9  # floor and objects, and some sky
    tol = TOLERANCE[hdr]

    got_f = out.aovs["fog"][1][..., 0].astype(np.float64)
    assert 0.2 < f[geo].min() and f[geo].max() < 0.8  # the default density fogs visibly, not totally
    rel_f = np.abs(got_f[geo] - f[geo]) / f[geo]
    assert rel_f.max() < tol, rel_f.max()
    assert np.all(got_f[~geo] == 0.0)

    c = np.asarray(job.plan.params["fog.color"], np.float64)
    lit = base.color[..., :3].astype(np.float64)
    want = lit * f[..., None] + c * (1.0 - f[..., None])
    got = out.color[..., :3].astype(np.float64)
    rel = np.abs(got - want) / np.abs(want)
    print(f"{hdr}: max relative error f {rel_f.max():.2e}, colour {rel.max():.2e}")
    assert rel.max() < tol, (rel.max(), np.unravel_index(rel.argmax(), rel.shape))
    if hdr == "rgba32f":
        assert np.all(got[~geo] == np.float32(c))  # background: exactly the fog colour
    assert np.array_equal(out.color[..., 3], base.color[..., 3])  # alpha still marks geometry


def test_disabled_fog_is_culled_and_exactly_the_deferred_image(tmp_path) -> None:
    plan = prepare(FOG, "default", SIZE, ["fog.enabled=false"]).plan
    assert "fog" not in [p.name for p in plan.passes]
    assert {c.name: c.reason for c in plan.culled}["fog"] == "when `fog.enabled` is false (fog.enabled = False)"
    assert plan.unallocated["fog_factor"] == "used only by culled passes (fog)"
    res = run_cli("plan", FOG, "--scene", "default", "--size", "160x90", "--set", "fog.enabled=false")
    assert res.exit_code == 0 and "  fog: when `fog.enabled` is false (fog.enabled = False)" in res.stdout

    a, b = tmp_path / "deferred.exr", tmp_path / "fog_off.exr"
    assert run_cli("render", "deferred", "default", "-o", str(a), "--size", "160x90", "-q").exit_code == 0
    res = run_cli("render", FOG, "default", "-o", str(b), "--size", "160x90", "--set", "fog.enabled=false",
                  "--aov", "fog", "-q")
    assert res.exit_code == 0, res.stderr
    cmp = run_cli("compare", str(a), str(b), "--channels", "R,G,B,A", "--max-abs", "0")
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr
    fog = read_exr(b).group("fog")
    assert np.all(fog == 1.0)  # the AOV's declared default: no fog at all


def test_golden_fog_default(tmp_path) -> None:
    assert_matches_golden("fog_default", tmp_path, [FOG, "default", "--size", "160x90", "--aov", "fog"], "R,G,B,A,fog")


def test_more_density_more_fog_and_nothing_non_finite() -> None:
    amounts, distances = [], []
    for density in (0.02, 0.08, 0.3, 1.0):
        job, out = render_job(FOG, "default", SIZE, [f"fog.density={density}"], ["fog", "material"])
        geo = out.aovs["material"][1][..., 0] > 0
        f = out.aovs["fog"][1][..., 0]
        assert np.isfinite(out.color).all() and np.isfinite(f).all()
        assert f.min() >= 0.0 and f.max() <= 1.0
        c = np.asarray(job.plan.params["fog.color"])
        amounts.append(float((1.0 - f[geo]).mean()))
        distances.append(float(np.abs(out.color[..., :3][geo] - c).mean()))
    assert all(a < b for a, b in zip(amounts, amounts[1:])), amounts
    assert all(a > b for a, b in zip(distances, distances[1:])), distances  # closer and closer to the fog colour


@pytest.mark.parametrize("density", [0.001, 10.0])
def test_far_plane_and_background_stay_finite(tmp_path, density) -> None:
    # a wall 0.2 inside the far plane (1 - depth = 8e-6) and a floor running past it (clipped there)
    scene = tmp_path / "far.yaml"
    scene.write_text(
        "camera: {position: [0, 1, 0], target: [0, 1, -10], near: 0.1, far: 50}\n"
        "lights: [{type: directional, direction: [0, -1, -1]}]\n"
        "materials: {m: {model: lambert}}\n"
        "objects:\n"
        "  - {shape: {type: plane, size: [400, 400]}, material: m}\n"
        "  - {shape: {type: box, size: [30, 4, 0.1]}, material: m, transform: {translate: [-12, 2, -49.8]}}\n"
    )
    job, out = render_job(_fog_with_depth_aov(), str(scene), SIZE, [f"fog.density={density}"], ["depth", "fog"])
    depth = out.aovs["depth"][1][..., 0]
    f = out.aovs["fog"][1][..., 0]
    assert (depth == 1.0).any() and ((depth < 1.0) & (depth > 1 - 2e-5)).any()
    assert np.isfinite(out.color).all() and np.isfinite(f).all()
    assert f.min() >= 0.0 and f.max() <= 1.0 and np.all(f[depth == 1.0] == 0.0)


def test_tutorial_shows_the_files_as_they_are() -> None:
    import re

    text = (ROOT / "docs" / "writing-a-pass.md").read_text()
    blocks = re.findall(r"```(yaml|glsl)\n(.*?)```", text, re.S)
    assert [lang for lang, _ in blocks] == ["yaml", "glsl"]
    assert blocks[0][1] == (ROOT / FOG).read_text()
    assert blocks[1][1] == (ROOT / "examples" / "fog" / "fog.comp").read_text()


def test_every_example_is_listed_and_copies_out_to_run_from_the_copy(tmp_path, monkeypatch) -> None:
    """A user of the wheel has no examples/ folder: `rgraph examples NAME` copies one out; the copy renders
    what the shipped one does, and a second copy never overwrites the first (which the user may have edited)."""
    listed = run_cli("examples")
    assert listed.exit_code == 0
    names = [line.split()[0] for line in listed.stdout.splitlines()]
    assert names == sorted(p.stem for p in (ROOT / "examples").iterdir() if p.is_dir() or p.suffix in (".yaml", ".ipynb"))
    shipped = read_exr(_render_to(tmp_path / "shipped.exr", str(ROOT / FOG)))
    monkeypatch.chdir(tmp_path)
    res = run_cli("examples", "fog")
    assert res.exit_code == 0 and (tmp_path / "fog" / "fog.yaml").is_file() and (tmp_path / "fog" / "fog.comp").is_file()
    copied = read_exr(_render_to(tmp_path / "copied.exr", "fog/fog.yaml"))
    np.testing.assert_array_equal(copied.pixels, shipped.pixels)
    (tmp_path / "fog" / "fog.yaml").write_text("# my edits\n")
    again = run_cli("examples", "fog")
    assert again.exit_code == 2 and again.stderr.strip().endswith("[exists]")
    assert (tmp_path / "fog" / "fog.yaml").read_text() == "# my edits\n"
    assert run_cli("examples", "batch", "--to", "b/manifest.yaml").exit_code == 0 and (tmp_path / "b/manifest.yaml").is_file()
    assert run_cli("examples", "batch", "--to", "ex").exit_code == 0 and (tmp_path / "ex/batch.yaml").is_file()  # was a file 'ex'
    assert run_cli("examples", "bloom", "--to", "ex").exit_code == 0 and (tmp_path / "ex/bloom/bloom.yaml").is_file()  # into it
    assert run_cli("examples", "notebook").exit_code == 0 and (tmp_path / "notebook.ipynb").is_file()
    typo = run_cli("examples", "fgo")
    assert typo.exit_code == 2 and "(did you mean 'fog'?)" in typo.stderr and len(typo.stderr.strip().splitlines()) == 1


def _render_to(out, pipeline: str):
    res = run_cli("render", pipeline, "default", "-o", str(out), "--size", "48x27", "-q")
    assert res.exit_code == 0, res.stderr
    return out


def test_every_example_folder_is_a_package_of_the_wheel() -> None:
    """The wheel carries an example folder only where pyproject.toml lists it (with its file types): one
    added to examples/ and not there would be missing from `rgraph examples` for everyone who installed."""
    import tomllib

    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    for folder in sorted(p for p in (ROOT / "examples").iterdir() if p.is_dir()):
        package = f"rgraph.builtin.examples.{folder.name}"
        assert package in tool["packages"], package
        kinds = {f"*{f.suffix}" for f in folder.iterdir() if f.is_file()}
        assert kinds <= set(tool["package-data"][package]), (package, kinds)
