"""SSAO: occlusion where there is some, none where there is none, blur, variants, and a ray-traced oracle."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_golden, render_job, run_cli
from conftest import world_positions as world

from rgraph.renderer import Renderer, prepare
from rgraph.studies.oracle import AO_AOVS, ao_oracle

PRECISE = ["gbuffer.normal_format=rgba32f"]


def render(pipeline, scene, size, overrides=(), aovs=AO_AOVS):
    return render_job(pipeline, scene, size, overrides, aovs)






def test_open_plane_facing_the_camera_is_unoccluded(tmp_path) -> None:
    scene = tmp_path / "plane.yaml"
    scene.write_text(
        "camera: {position: [0, 0, 4], target: [0, 0, 0]}\n"
        "lights: [{type: directional, direction: [0, 0, -1]}]\n"
        "materials: {m: {model: lambert}}\n"
        "objects:\n  - {shape: {type: plane, size: [20, 20]}, material: m, transform: {rotate: [90, 0, 0]}}\n"
        "  - {shape: {type: sphere, radius: 0.2}, material: m, transform: {translate: [1.3, 0.9, 0.3]}}\n"
    )
    job, out = render("ssao", str(scene), (240, 180))
    names = [p.name for p in job.plan.passes]
    assert [n for n in names if n != "aov_position"][:4] == ["depth_prepass", "gbuffer_lambert", "ssao", "ssao_blur"]
    W = world(job, out)
    plane = (np.abs(W[..., 2]) < 1e-3) & (np.linalg.norm(W - [1.3, 0.9, 0.0], axis=2) > 0.9)
    assert plane.sum() > 20000
    assert out.aovs["ao"][1][..., 0][plane].min() >= 0.98
    assert out.aovs["ao_raw"][1][..., 0][plane].mean() >= 0.99


def test_corner_is_darker_than_open_floor_and_matches_ray_tracing() -> None:
    job, out = render("ssao", "corner", (320, 240), PRECISE)
    W = world(job, out)
    ao = out.aovs["ao"][1][..., 0]
    floor = np.abs(W[..., 1]) < 1e-3
    corner = floor & (np.abs(W[..., 0] + 1.0) < 0.08) & (W[..., 2] > 0.0) & (W[..., 2] < 2.5)  # along the side wall
    open_floor = floor & (W[..., 0] > 0.5) & (W[..., 2] > 0.5)
    assert corner.sum() > 100 and open_floor.sum() > 5000
    assert ao[corner].mean() < ao[open_floor].mean() - 0.2
    assert ao[open_floor].mean() > 0.97
    res = ao_oracle(job, out)
    print(res["ao_raw"].line("ao_raw vs ray-traced"), res["ao"].line("ao vs ray-traced"))
    assert res["ao_raw"].mae < 0.02 and res["ao"].mae < 0.02
    # the oracle sees the same corner: it is no artefact of the screen-space estimate
    assert res["reference"][corner].mean() < res["reference"][open_floor].mean() - 0.2


@pytest.mark.parametrize("scale", [1.0, 1000.0])
@pytest.mark.parametrize("pipeline", ["ssao", "ssao_compute"])
def test_an_open_floor_stays_unoccluded_into_the_distance(tmp_path, pipeline, scale) -> None:
    """A floor seen at a grazing angle spans many units of depth within one pixel: compared with the depth
    at the pixel's centre, samples just above it looked buried, and AO fell from 0.98 near the camera to
    0.67 at 100-200 units (MAE 0.067 against ray tracing; 0.31 with the scene 1000x larger). The
    receiver's own plane never occludes."""
    s = scale
    (tmp_path / "floor.yaml").write_text(
        f"camera: {{position: [0, {3 * s}, {5 * s}], target: [0, 0, {-20 * s}], near: {0.1 * s}, far: {1000 * s}}}\n"
        "lights: [{type: directional, direction: [-0.3, -1, -0.4], intensity: 3}]\n"
        "materials: {g: {model: lambert, albedo: [0.7, 0.7, 0.7]}}\n"
        f"objects:\n  - {{shape: {{type: plane, size: [{800 * s}, {800 * s}]}}, material: g}}\n"
        f"  - {{shape: {{type: box, size: [{s}, {s}, {s}]}}, material: g, transform: {{translate: [0, {0.5 * s}, {-2 * s}]}}}}\n")
    job, out = render(pipeline, str(tmp_path / "floor.yaml"), (160, 90), PRECISE)
    res = ao_oracle(job, out)
    assert res["ao_raw"].mae < 0.01, res["ao_raw"].line("ao_raw vs ray-traced")
    z = out.aovs["P"][1][..., 2]
    far = (out.aovs["material"][1][..., 0] > 0) & (-z > 50 * s)
    assert far.sum() > 200 and out.aovs["ao"][1][..., 0][far].mean() > 0.97


def _period4_energy(img: np.ndarray) -> float:
    """Energy of the 4-pixel-periodic component: the spectrum at multiples of 1/4 cycle per pixel.

    Smooth content is removed first (a Gaussian of sigma 6 passes only e^-44 of a period-4 wave), so
    edges and gradients do not leak into those frequencies; what is left at period 4 is the tiled
    noise. The 4-periodic projection is the mean over each of the 16 pixel phases.
    """
    from scipy.ndimage import gaussian_filter

    r = img - gaussian_filter(img, 6.0, mode="nearest")
    h, w = (d - d % 4 for d in r.shape)
    r = r[:h, :w]
    phases = np.array([[r[y::4, x::4].mean() for x in range(4)] for y in range(4)])
    return float(((phases - phases.mean()) ** 2).sum() * h * w / 16)


def test_blur_removes_the_4x4_noise_pattern() -> None:
    job, out = render("ssao", "corner", (320, 240), PRECISE)
    raw = out.aovs["ao_raw"][1][..., 0].astype(np.float64)
    ao = out.aovs["ao"][1][..., 0].astype(np.float64)
    before, after = _period4_energy(raw), _period4_energy(ao)
    assert before > 1e-3 and after * 10 <= before, (before, after)
    # and without the blur's 4x4 box (size 1 = no blur) the pattern stays
    _, same = render("ssao", "corner", (320, 240), PRECISE + ["ssao.blur_size=1"])
    assert _period4_energy(same.aovs["ao"][1][..., 0].astype(np.float64)) > 0.5 * before


@pytest.mark.parametrize("scene", ["default", "corner", "pbr_spheres"])
@pytest.mark.parametrize("pipeline", ["ssao", "ssao_compute"])
def test_no_nan_at_edges_discontinuities_or_background(scene, pipeline) -> None:
    job, out = render(pipeline, scene, (200, 150), aovs=["ao", "ao_raw", "material"])
    geo = out.aovs["material"][1][..., 0] > 0
    for name in ("ao", "ao_raw"):
        v = out.aovs[name][1][..., 0]
        assert np.isfinite(v).all() and v.min() >= 0 and v.max() <= 1
        assert np.all(v[~geo] == 1.0)
        assert np.isfinite(v[[0, -1], :]).all() and np.isfinite(v[:, [0, -1]]).all()
    assert np.isfinite(out.color).all()


def test_disabled_ssao_is_exactly_the_deferred_image(tmp_path) -> None:
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    assert run_cli("render", "deferred", "default", "-o", str(a), "--size", "160x90", "-q").exit_code == 0
    assert run_cli("render", "ssao", "default", "-o", str(b), "--size", "160x90", "--set", "ssao.enabled=false", "-q").exit_code == 0
    assert run_cli("compare", str(a), str(b), "--max-abs", "0").exit_code == 0
    plan = prepare("ssao", "default", (160, 90), ["ssao.enabled=false"]).plan
    reasons = {c.name: c.reason for c in plan.culled}
    assert reasons["ssao"].startswith("when `ssao.enabled and scene.occluders > 0` is false (ssao.enabled = False")
    assert {"ao", "ao_raw", "ssao_kernel", "ssao_noise"} <= set(plan.unallocated)
    assert "u_ao" in plan.pass_named("composition").unbound


def test_a_scene_without_occluders_runs_no_ssao(tmp_path) -> None:
    scene = tmp_path / "one.yaml"
    scene.write_text("materials: {m: {model: lambert}}\nobjects: [{shape: {type: sphere}, material: m}]\n"
                     "lights: [{type: directional, direction: [0, -1, -1]}]\n")
    res = run_cli("plan", "ssao", "--scene", str(scene))
    assert res.exit_code == 0
    assert "ssao: when `ssao.enabled and scene.occluders > 0` is false (ssao.enabled = True, scene.occluders = 0)" in res.stdout
    assert "ao_raw: used only by culled passes (ssao, ssao_blur, ao_accumulate, aov_ao_raw)" in res.stdout


def test_fragment_and_compute_give_the_same_image() -> None:
    _, f = render("ssao", "corner", (200, 150), aovs=["ao", "ao_raw"])
    job, c = render("ssao_compute", "corner", (200, 150), aovs=["ao", "ao_raw"])
    assert [p.kind for p in job.plan.passes if p.name.startswith("ssao")] == ["compute", "compute"]
    assert job.plan.pass_named("ssao_blur").barriers == ["texture_fetch"]
    assert job.plan.pass_named("composition").barriers == ["texture_fetch"]
    for k in ("ao", "ao_raw"):
        assert np.abs(f.aovs[k][1] - c.aovs[k][1]).max() <= 1e-3
    assert np.abs(f.color - c.color).max() <= 1e-3


@pytest.mark.parametrize("pipeline", ["ssao", "ssao_compute"])
def test_half_resolution_ao_with_depth_aware_upsample(pipeline) -> None:
    _, full = render(pipeline, "corner", (320, 240), aovs=["ao", "material"])
    job, half = render(pipeline, "corner", (320, 240), ["ssao.scale=0.5"], aovs=["ao", "material"])
    assert job.plan.resources["ao_raw"].size == (160, 120)
    a, b = full.aovs["ao"][1][..., 0], half.aovs["ao"][1][..., 0]
    assert np.isfinite(b).all()
    assert np.abs(a - b).mean() < 0.01


@pytest.mark.parametrize("samples", [8, 128])
def test_sample_counts_across_the_range(samples) -> None:
    _, out = render("ssao_compute", "corner", (96, 72), [f"ssao.samples={samples}"], aovs=["ao"])
    assert np.isfinite(out.aovs["ao"][1]).all()


def test_oracle_command_prints_the_error() -> None:
    res = run_cli("oracle", "ao", "ssao", "corner", "--size", "96x72")
    assert res.exit_code == 0, res.stderr
    assert res.stdout.startswith("ao_raw vs ray-traced (same kernel and rotations): MAE 0.0")


def test_golden_ssao_corner(tmp_path) -> None:
    assert_matches_golden("ssao_corner", tmp_path, ["ssao", "corner", "--size", "320x240", "--aov", "ao"], "R,G,B,A,ao")


def test_lengths_out_of_scale_with_the_scene_are_warned_about(tmp_path) -> None:
    """ssao.radius (0.5 scene units) around a scene 0.009 across covers it 58 times over: render says so
    (and it can be set that small); on the built-in scenes it says nothing."""
    (tmp_path / "tiny.yaml").write_text(
        "camera: {position: [0, 0.0015, 0.005], target: [0, 0.0005, 0], near: 0.0001, far: 0.05}\n"
        "lights: [{type: directional, direction: [-0.3, -1, -0.4], intensity: 3}]\n"
        "materials: {g: {model: lambert}}\n"
        "objects:\n  - {shape: {type: plane, size: [0.006, 0.006]}, material: g}\n"
        "  - {shape: {type: sphere, radius: 0.0005}, material: g, transform: {translate: [0, 0.0005, 0]}}\n")
    res = run_cli("render", "ssao", str(tmp_path / "tiny.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "32x18")
    warned = [line for line in res.stderr.splitlines() if line.endswith("[length-scale]")]
    assert res.exit_code == 0 and len(warned) == 2, res.stderr
    assert "warning: ssao.radius = 0.5 (a length, in scene units) is" in warned[0]
    res = run_cli("render", "ssao", str(tmp_path / "tiny.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "32x18",
                  "--set", "ssao.radius=0.0004", "--set", "ssao.bias=0.00002")
    assert res.exit_code == 0 and "length-scale" not in res.stderr, res.stderr
    for scene in ("corner", "default", "cornell", "mirror"):
        res = run_cli("render", "full", scene, "-o", str(tmp_path / "o.exr"), "--size", "16x9")
        assert "length-scale" not in res.stderr, (scene, res.stderr)


def test_deinterleaved_ssao_is_the_same_occlusion_against_ray_tracing() -> None:
    """ssao.deinterleave: the depth split into noise_size^2 layers, each pixel's samples read from its own
    layer (one kernel rotation a layer: cache-coherent fetches, for GPUs; rgraph tune decides). Each sample
    snaps to the layer's sub-grid (at most half a tile away), so the AO moves little: against the
    ray-traced reference on corner (320x180) blurred MAE 0.0050, the interleaved pass's 0.0046."""
    with Renderer(size=(320, 180)) as r:
        job = r.prepare("ssao_compute", "corner", set={"ssao.deinterleave": True}, aovs=AO_AOVS)
        names = [p.name for p in job.plan.passes]
        assert "ssao_deinterleave" in names and "ssao_deinterleaved" in names and "ssao" not in names
        out = r.run(job)
        plain_job = r.prepare("ssao_compute", "corner", aovs=AO_AOVS)
        plain = r.run(plain_job)
        deint_res, plain_res = ao_oracle(job, out), ao_oracle(plain_job, plain)
    assert np.abs(plain["ao_raw"] - out["ao_raw"]).mean() < 0.005  # measured 0.0028
    assert deint_res["ao"].mae < 0.006 and deint_res["ao"].mae < plain_res["ao"].mae * 1.2, (deint_res["ao"], plain_res["ao"])
    assert deint_res["ao_raw"].mae < plain_res["ao_raw"].mae * 1.25, (deint_res["ao_raw"], plain_res["ao_raw"])
