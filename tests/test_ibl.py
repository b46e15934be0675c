"""Image-based lighting (pipelines/ibl.yaml, fragments/ibl.yaml) against a float64 Monte-Carlo integral of
the environment with the exact BRDF (rgraph.studies.ibl_oracle), and the promise that a scene without
an environment keeps exactly its image."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import yaml
from conftest import ROOT, run_cli

from rgraph.renderer import Renderer
from rgraph.scene.data import view_matrix
from rgraph.studies.ibl_oracle import ibl_reference, split_sum

AOVS = ["P", "N", "albedo", "roughness", "metallic", "material"]


def _sky_scene(**sky) -> dict:
    """sky_spheres without its lights (the IBL term alone), its sky changed by ``sky``."""
    s = yaml.safe_load((ROOT / "scenes" / "sky_spheres.yaml").read_text())
    s["lights"] = []
    s["environment"]["sky"].update(sky)
    return s


def _pixels(scene: dict, count: int, seed: int = 1, **settings):
    """(scene data, world N, world V, albedo, roughness, metallic, GPU radiance) at ``count`` random
    geometry pixels of a 320x180 render (fp32 targets, so storage adds no error)."""
    with Renderer(size=(320, 180)) as r:
        sd = r.scene(scene, base_dir=ROOT / "scenes")
        f = r.render("ibl", sd, aovs=AOVS, set={"hdr_format": "rgba32f", "gbuffer.normal_format": "rgba32f", **settings})
    flat = {k: f[k].reshape(len(f[k].reshape(-1)) // f[k].shape[-1], -1).astype(np.float64) for k in AOVS}
    geo = np.flatnonzero(flat["material"][:, 0] > 0)
    pick = np.random.default_rng(seed).choice(geo, min(count, len(geo)), replace=False)
    inv = np.linalg.inv(view_matrix(sd))[:3, :3]
    N = flat["N"][pick] @ inv.T
    V = -(flat["P"][pick] @ inv.T)
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    color = f["color"][..., :3].reshape(-1, 3).astype(np.float64)[pick]
    return sd, N, V, flat["albedo"][pick], flat["roughness"][pick, 0], flat["metallic"][pick, 0], color


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).mean() / np.abs(b).mean())


def test_ibl_matches_the_monte_carlo_integral_per_roughness() -> None:
    """Measured on the sky without a sun, 400 pixels, 2048 samples (Monte-Carlo noise 0.2%), mean relative
    error per roughness band [0, .3) / [.3, .7) / [.7, 1]: the split sum itself (exact float64) 1.3 / 2.9 /
    1.1% — the approximation's own error, largest at mid roughness where N = V = R bends the lobe most —
    and the whole GPU term 1.8 / 4.1 / 1.6% (its SH9 irradiance, fp16 environment, 6 levels, 64^2 LUT add
    1.5 / 2.1 / 1.4%). Bounds: those with a margin."""
    sd, N, V, albedo, rough, metal, gpu = _pixels(_sky_scene(), 400)
    ref = ibl_reference(sd.environment, N, V, albedo, rough, metal, 2048)
    ss = split_sum(sd.environment, N, V, albedo, rough, metal, 2048)
    assert _rel(ibl_reference(sd.environment, N, V, albedo, rough, metal, 2048, seed=3), ref) < 0.005  # converged
    for (lo, hi), (whole, approx, added) in zip([(0.0, 0.3), (0.3, 0.7), (0.7, 1.01)],
                                                 [(0.03, 0.02, 0.025), (0.06, 0.04, 0.03), (0.025, 0.02, 0.025)]):
        m = (rough >= lo) & (rough < hi)
        assert m.sum() >= 10, (lo, hi)
        assert _rel(gpu[m], ref[m]) < whole, (lo, hi, _rel(gpu[m], ref[m]))
        assert _rel(ss[m], ref[m]) < approx, (lo, hi, _rel(ss[m], ref[m]))
        assert _rel(gpu[m], ss[m]) < added, (lo, hi, _rel(gpu[m], ss[m]))


@pytest.mark.parametrize("rotation", [0.0, 90.0])
def test_the_environment_is_looked_up_the_right_way_round(rotation: float) -> None:
    """A wide dim sun breaks the sky's symmetry: the GPU agrees with the integral (measured 1.6-1.8%) at
    a third of the error it would have if the map were mirrored (4.7-5.5%), rotated or not."""
    from rgraph.scene.environment import EnvironmentData

    scene = _sky_scene(sun_direction=[-0.6, -0.35, -0.7], sun_color=[4.0, 3.0, 2.0], sun_size=12.0)
    scene["environment"]["rotation"] = rotation
    sd, N, V, albedo, rough, metal, gpu = _pixels(scene, 300)
    ref = ibl_reference(sd.environment, N, V, albedo, rough, metal, 1024)
    mirrored = EnvironmentData(sd.environment.image[:, ::-1].copy(), 1.0, rotation, "mirrored")
    assert _rel(gpu, ref) < 0.025
    assert _rel(gpu, ibl_reference(mirrored, N, V, albedo, rough, metal, 1024)) > 2 * _rel(gpu, ref)


def test_a_small_bright_sun_stays_finite_and_bounded() -> None:
    """A 2-degree sun 300x brighter than the sky: filtered importance sampling keeps the prefiltered map
    free of fireflies (no texel of the rough levels above the sky's mean by more than the sun's share)
    and the image finite."""
    scene = _sky_scene(sun_direction=[-0.4, -0.55, -0.7], sun_color=[300.0, 290.0, 260.0], sun_size=2.0)
    with Renderer(size=(160, 90)) as r:
        job = r.prepare("ibl", r.scene(scene, base_dir=ROOT / "scenes"), set={"hdr_format": "rgba32f"})
        ex = r.executor(job)
        ex.run_frame()
        pre = ex.read_texture("prefiltered")[..., :3]
        color = ex.outputs().color
    assert np.all(np.isfinite(color)) and np.all(np.isfinite(pre))
    levels = int(job.plan.params["ibl.levels"])
    h = pre.shape[0] // levels
    roughest = pre[:h]  # read-back rows are top first: the last level (roughness 1) is the top band
    assert roughest.max() < 20 * np.median(roughest), (roughest.max(), np.median(roughest))


def test_analytic_fit_is_close_to_the_lut() -> None:
    sd, N, V, albedo, rough, metal, lut = _pixels(_sky_scene(), 300)
    settings: dict[str, Any] = {"ibl.brdf": "analytic"}
    *_, fit = _pixels(_sky_scene(), 300, **settings)
    assert _rel(fit, lut) < 0.05


def test_without_an_environment_nothing_runs_and_the_image_is_pbr(tmp_path) -> None:
    with Renderer(size=(160, 90)) as r:
        a = r.render("pbr", "mirror")
        b = r.render("ibl", "mirror")
    assert np.array_equal(a["color"], b["color"])
    assert {"ibl_irradiance", "ibl_prefilter", "ibl_brdf_lut"} <= {c.name for c in b.plan.culled}
    assert {"environment", "prefiltered", "brdf_lut", "irradiance_sh"} <= set(b.plan.unallocated)
    a.save_exr(tmp_path / "a.exr")
    b.save_exr(tmp_path / "b.exr")
    assert run_cli("compare", str(tmp_path / "a.exr"), str(tmp_path / "b.exr")).exit_code == 0


def test_once_passes_run_on_the_first_frame_only() -> None:
    """The executor's timings contract for once-passes (precomputation): every frame's rows list every pass;
    on the first frame a once-pass's row holds its measured time (NaN where the timer has none, never the
    0.0 of a pass that did not run), on later frames 0.0 and no samples (it did not run), while the per-frame
    passes keep being timed. (No cache: with one, an earlier test's results would be uploaded and the
    once-passes would not run at all — tests/test_cache.py.)"""
    with Renderer(size=(64, 36), cache=False) as r:
        job = r.prepare("ibl", "sky_spheres")
        ex = r.executor(job)
        ex.run_frame()
        first = {t.name: t.gpu_ms for t in ex.timings()}
        ex.run_frame()
        second = {t.name: (t.gpu_ms, t.samples) for t in ex.timings()}
        f1 = r.run(job, frames=1)
    once = {p.name for p in job.plan.passes if p.once}
    assert once == {"ibl_irradiance", "ibl_prefilter", "ibl_brdf_lut"}
    assert list(first) == list(second) == [p.name for p in job.plan.passes]
    assert all(first[n] > 0 or np.isnan(first[n]) for n in once), first  # ran, and was timed
    assert all(second[n] == (0.0, 0) for n in once), second  # did not run
    assert all(second[n][0] > 0 for n in second if n not in once), second  # the frame itself still timed
    assert all(job.plan.resources[n].persistent for n in ("prefiltered", "brdf_lut"))
    assert np.all(np.isfinite(f1["color"]))


def test_bench_shows_once_passes_as_once_not_as_free_per_frame_rows() -> None:
    """bench listed the precomputation passes as 0.000 ms rows of the frame, beside its line saying they
    ran once: a reader took them for free per-frame passes."""
    res = run_cli("bench", "ibl", "sky_spheres", "--size", "32x18", "--frames", "2", "--warmup", "1")
    assert res.exit_code == 0, res.stderr
    rows = {line.split("│")[1].strip(): line.split("│")[3].strip() for line in res.stdout.splitlines()
            if line.startswith("│") and len(line.split("│")) > 3}
    assert all(rows[n] == "once" for n in ("ibl_irradiance", "ibl_prefilter", "ibl_brdf_lut")), rows
    assert rows["composition"] != "once" and float(rows["composition"]) >= 0
    assert "once, on the first frame only (not in the frame time): ibl_irradiance" in res.stdout


def test_a_once_pass_reading_a_per_frame_target_is_an_error() -> None:
    res = run_cli("lint", "tests/lint_corpus/once_reads_frame.yaml")
    assert res.exit_code == 1 and "[once-reads-frame]" in res.stderr


@pytest.mark.parametrize("bad, message", [
    ({"file": "nowhere.exr"}, "environment image not found"),
    ({"sky": {}, "file": "x.exr"}, "exactly one of 'file' and 'sky'"),
])
def test_bad_environments_are_one_line_errors(tmp_path, bad, message) -> None:
    (tmp_path / "s.yaml").write_text(yaml.safe_dump({"environment": bad, "objects": []}))
    res = run_cli("render", "ibl", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "16x16")
    assert res.exit_code == 2 and message in res.stderr and "Traceback" not in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def _sun_environment(path, peak: float) -> None:
    """512x256, black but for a sun of radius 2 texels (40 degrees from the zenith) of radiance ``peak``."""
    from rgraph.images.exr import write_channels

    img = np.zeros((256, 512, 3), np.float32)
    v, u = np.mgrid[0:256, 0:512]
    img[(v - 57) ** 2 + (u - 300) ** 2 <= 4] = peak
    write_channels(path, img, ["R", "G", "B"])


def test_the_environment_keeps_its_light_at_any_size_and_beyond_fp16(tmp_path) -> None:
    """Resampled by bilinear point samples, a small sun's irradiance depended on ibl.environment_size
    (1.18, 2.03, 1.57 for one sun at 512, 1000, 2048); uploaded as fp16 a 1e6 sun was clipped to 65000
    and lost 94 % of its light. Area-averaged by solid angle into a float32 texture, the irradiance is
    the same at every size and linear in the sun's radiance."""
    scene = {"camera": {"position": [0, 3, 3], "target": [0, 0, 0]}, "lights": [],
             "materials": {"m": {"model": "pbr", "albedo": [0.8, 0.8, 0.8], "roughness": 1.0}},
             "objects": [{"shape": {"type": "plane", "size": [4, 4]}, "material": "m"}]}
    irradiance = {}
    for peak in (1e4, 1e6):
        _sun_environment(tmp_path / f"sun{peak:g}.exr", peak)
        scene["environment"] = {"file": f"sun{peak:g}.exr"}
        with Renderer(size=(64, 36)) as r:
            sd = r.scene(scene, base_dir=tmp_path)
            for size in (96, 200, 512):
                f = r.render("ibl", sd, aovs=["irradiance", "material"], set={"ibl.environment_size": size})
                floor = f["material"][..., 0] > 0
                irradiance[peak, size] = float(f["irradiance"][floor].mean())
    for size in (96, 200):
        assert irradiance[1e4, size] == pytest.approx(irradiance[1e4, 512], rel=0.02), irradiance
    assert irradiance[1e6, 512] == pytest.approx(100 * irradiance[1e4, 512], rel=0.01), irradiance


def test_the_brightest_environment_stays_finite_and_a_brighter_one_is_an_error(tmp_path) -> None:
    """Texels of 1e30 (finite, accepted) times intensity 1e12 overflowed float32 on upload: NaN in the
    prefiltered map and the final colour, exit 0. Texels are scene numbers (at most 1e12); at the limit,
    times the largest intensity, everything stays finite."""
    from rgraph.images.exr import read_exr

    scene = ("camera: {position: [0, 1.5, 4], target: [0, 0.3, 0]}\nenvironment: {file: env.exr, intensity: 1e12}\n"
             "materials: {m: {model: pbr, roughness: 0.0, metallic: 1.0}, d: {model: pbr, roughness: 1.0}}\n"
             "objects:\n  - {shape: {type: plane, size: [10, 10]}, material: d}\n"
             "  - {shape: {type: sphere, radius: 0.5}, material: m, transform: {translate: [0, 0.5, 0]}}\n")
    (tmp_path / "s.yaml").write_text(scene)
    _sun_environment(tmp_path / "env.exr", 1e12)
    out = tmp_path / "o.exr"
    res = run_cli("render", "full", str(tmp_path / "s.yaml"), "-o", str(out), "--size", "48x27", "--aov", "prefiltered",
                  "--set", "hdr_format=rgba32f", "-q")
    assert res.exit_code == 0 and res.stderr == "", res.stderr  # no overflow warning either
    assert np.all(np.isfinite(read_exr(out).pixels))
    _sun_environment(tmp_path / "env.exr", 1e30)
    res = run_cli("render", "full", str(tmp_path / "s.yaml"), "-o", str(out), "--size", "48x27", "-q")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith("[bad-environment]"), lines
    assert lines[0].startswith(f"{tmp_path / 's.yaml'}:2:21: error: environment image env.exr has pixels up to 1e+30"), lines


def _furnace_scene(environment: bool) -> dict:
    """White spheres (roughness 0..1, dielectric and metal) under a white sky, or a white ambient."""
    roughness = [0.0, 0.25, 0.5, 0.75, 1.0]
    mats = {f"m{i}{j}": {"model": "pbr", "albedo": [1, 1, 1], "roughness": r, "metallic": float(j)}
            for i, r in enumerate(roughness) for j in range(2)}
    objs = [{"shape": {"type": "sphere", "radius": 0.4, "subdivisions": 4}, "material": f"m{i}{j}",
             "transform": {"translate": [-2 + i, 0.5 - j, 0]}} for i in range(5) for j in range(2)]
    s: dict = {"camera": {"position": [0, 0, 6], "target": [0, 0, 0], "fov": 40}, "materials": mats, "objects": objs,
               "lights": [], "ambient": [0, 0, 0] if environment else [1, 1, 1]}
    if environment:
        s["environment"] = {"sky": {"zenith": [1, 1, 1], "horizon": [1, 1, 1], "ground": [1, 1, 1], "sun_color": [0, 0, 0]}}
    return s


@pytest.mark.parametrize("pipeline", ["pbr", "ibl"])
def test_a_white_furnace_returns_its_light_at_every_roughness(pipeline: str) -> None:
    """A white dielectric and a white metal under a white environment (IBL) or a white ambient reflect
    exactly what falls on them, at every roughness: the multiple-scattering specular and the diffuse of
    what the specular leaves (pbr.multiscatter, Fdez-Aguera 2019). Unreal's split sum as the practice
    gives it (pbr.multiscatter=false) measured 1.02-1.09 mean (1.8 at grazing) for the dielectric and
    0.38-1.00 for the metal: its assertions are the failure this fixes."""
    def render(multiscatter: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        with Renderer(size=(320, 180)) as r:
            f = r.render(pipeline, _furnace_scene(pipeline == "ibl"), aovs=["roughness", "metallic", "material"],
                         set={"pbr.multiscatter": multiscatter, "hdr_format": "rgba32f"})
        geo = f["material"][..., 0] > 0
        return f["color"][..., :3][geo], f["roughness"][..., 0][geo], f["metallic"][..., 0][geo], geo
    color, rough, metal, _ = render(True)
    for m in (0.0, 1.0):
        for r in (0.0, 0.25, 0.5, 0.75, 1.0):
            sel = (np.abs(rough - r) < 0.02) & (np.abs(metal - m) < 0.1)
            assert sel.sum() > 500
            assert np.all(np.abs(color[sel] - 1.0) < 0.02), (m, r, float(color[sel].min()), float(color[sel].max()))
    old, rough, metal, _ = render(False)
    diel, rough_metal = old[metal < 0.1], old[(metal > 0.9) & (rough > 0.9)]
    assert diel.mean() > 1.02 and rough_metal.mean() < 0.7  # what the compensation fixes


def test_the_monte_carlo_reference_is_a_white_furnace_too() -> None:
    """The float64 reference the IBL tests compare with, of the same model: a white environment comes back
    at 1 (within its noise) for any roughness, metal or not; without the compensation it does not."""
    from rgraph.scene.environment import EnvironmentData

    white = EnvironmentData(np.ones((2, 4, 3), np.float32), 1.0, 0.0, "white")
    rng = np.random.default_rng(5)
    n = 64
    N = np.tile([0.0, 0.0, 1.0], (n, 1))
    V = rng.normal(size=(n, 3))
    V[:, 2] = np.abs(V[:, 2]) + 0.05
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    rough, metal = rng.uniform(0, 1, n), (rng.uniform(0, 1, n) > 0.5).astype(float)
    ref = ibl_reference(white, N, V, np.ones((n, 3)), rough, metal, 2048)
    assert np.abs(ref - 1.0).max() < 0.02, np.abs(ref - 1.0).max()
    single = ibl_reference(white, N, V, np.ones((n, 3)), rough, metal, 2048, multiscatter=False)
    assert np.abs(single - 1.0).max() > 0.1


def _one_texel_sun(path, peak: float) -> None:
    """512x256, a dim sky but for one texel of radiance ``peak``, 40 degrees from the zenith."""
    from rgraph.images.exr import write_channels

    img = np.full((256, 512, 3), 0.05, np.float32)
    img[57, 300] = peak
    write_channels(path, img, ["R", "G", "B"])


def test_a_mirror_reflects_a_one_texel_sun_at_the_environments_own_resolution(tmp_path) -> None:
    """The mirror level was the stack's band 0, a quarter of the environment's width in fp16: a one-texel
    sun of 1e5 kept 4.4 % of its light in a mirror (or was clipped to 65504), and moving it by one texel
    moved the reflected peak from 1861 to 6596. Read from the environment itself (float32), a roughness-0
    metal mirror shows the sun at its radiance (times F0 A + B, about 1), and a texel further it still does."""
    scene = {"camera": {"position": [0, 0.3, 2.2], "target": [0, 0.3, 0]}, "lights": [],
             "materials": {"mirror": {"model": "pbr", "albedo": [1, 1, 1], "roughness": 0.0, "metallic": 1.0}},
             "objects": [{"shape": {"type": "sphere", "radius": 0.6, "subdivisions": 6}, "material": "mirror",
                          "transform": {"translate": [0, 0.3, 0]}}]}
    peaks = []
    for shift in (0, 1):
        from rgraph.images.exr import write_channels

        img = np.full((256, 512, 3), 0.05, np.float32)
        img[57, 300 + shift] = 1e5
        write_channels(tmp_path / f"sun{shift}.exr", img, ["R", "G", "B"])
        scene["environment"] = {"file": f"sun{shift}.exr"}
        with Renderer(size=(640, 480)) as r:
            f = r.render("ibl", r.scene(scene, base_dir=tmp_path), set={"hdr_format": "rgba32f"})
        peaks.append(float(f["color"][..., 0].max()))
    # the sun's own radiance at the pixel whose mirror ray comes nearest its texel (the pixels sample the
    # reflection about a degree apart, so that is 22-52 % of it here, and moving the sun a texel changes
    # which pixel): not a quarter-size average's 2-7 %
    assert all(2.0e4 < p <= 1.05e5 for p in peaks), peaks


def test_each_prefiltered_level_keeps_the_environments_energy() -> None:
    """GGX prefiltering averages each direction's lobe: every level's radiance integrated over the sphere
    (by solid angle) equals the environment's, within 1 %, on the built-in sky with its sun (measured:
    0.9907 worst, red at roughness 1; the filtered importance sampling's lod bias of +1 lost 3 %)."""
    with Renderer(size=(64, 36)) as r:
        job = r.prepare("ibl", "sky_spheres")
        r.run(job)
        ex = r.executor(job)
        env, stack = ex.read_texture("environment")[..., :3], ex.read_texture("prefiltered")[..., :3]
        levels = job.plan.params["ibl.levels"]

    def integral(img: np.ndarray) -> np.ndarray:
        h = img.shape[0]
        theta = (np.arange(h) + 0.5) / h * np.pi  # row 0 at the top: the zenith
        return (img * np.sin(theta)[:, None, None]).sum((0, 1)) / (np.sin(theta).sum() * img.shape[1])

    whole = integral(env.astype(np.float64))
    band = stack.shape[0] // levels
    for level in range(levels):  # read_texture puts row 0 at the top: the last level first
        rows = stack[stack.shape[0] - (level + 1) * band: stack.shape[0] - level * band].astype(np.float64)
        assert np.all(np.abs(integral(rows) / whole - 1) < 0.01), (level, integral(rows) / whole)


def test_the_documented_layout_and_rotation_hold() -> None:
    """docs/scenes.md's environment layout: row 0 the zenith, the centre column -Z, u = 3/4 +X, and rotation 90
    shows the image's centre at -X (docs/images/equirect_layout.png draws the same)."""
    from rgraph.scene.environment import EnvironmentData

    img = np.zeros((64, 128, 3), np.float32)
    img[:2, :, 0] = 1.0           # the top rows: red
    img[30:34, 62:66, 1] = 1.0    # the centre: green
    img[30:34, 94:98, 2] = 1.0    # three quarters along: blue
    dirs = np.array([[0, 1, 0], [0, 0, -1], [1, 0, 0], [-1, 0, 0]], np.float64)
    plain = EnvironmentData(img, 1.0, 0.0, "layout").radiance(dirs)
    assert plain[0, 0] > 0.9 and plain[1, 1] > 0.9 and plain[2, 2] > 0.9 and plain[3].max() < 1e-6
    turned = EnvironmentData(img, 1.0, 90.0, "layout").radiance(dirs)
    assert turned[3, 1] > 0.9 and turned[1, 1] < 1e-6  # the centre is seen at -X now


def _studio_exr(path) -> None:
    """An HDR file: a gradient sky, a bright window (radiance 40) and a warm patch."""
    from rgraph.images.exr import write_channels

    v = np.mgrid[0:256, 0:512][0] / 256.0
    img = np.stack([0.3 + 0.5 * (1 - v), 0.35 + 0.4 * (1 - v), 0.5 + 0.6 * (1 - v)], -1).astype(np.float32)
    img[60:90, 100:160] = [40, 38, 30]
    img[150:200, 350:420] = [3, 1.5, 0.5]
    write_channels(path, img, ["R", "G", "B"])


@pytest.mark.parametrize("kind, bounds", [
    ("smooth sky", (0.025, 0.04, 0.022)),   # measured 1.8 / 3.1 / 1.6 %
    ("small sun", (0.065, 0.08, 0.022)),    # measured 5.0 / 6.5 / 1.6 % (the split sum's own: 7.6 / 7.6 / 1.5)
    ("HDR file", (0.10, 0.14, 0.09)),       # measured 7.9 / 11.1 / 7.1 % (the split sum's own: 4.2 / 9.2 / 2.4)
])
def test_the_ibl_error_per_environment_kind(tmp_path, kind: str, bounds: tuple[float, float, float]) -> None:
    """The whole GPU IBL term against the Monte-Carlo integral (2048 samples: its noise 0.1 / 1.3 / 1.7 %),
    mean relative error per roughness band [0, .3) / [.3, .7) / [.7, 1], on three kinds of environment:
    docs/effects.md states these. A small bright source is where the split sum's N = V = R assumption costs most."""
    if kind == "HDR file":
        _studio_exr(tmp_path / "studio.exr")
        scene = {**_sky_scene(), "environment": {"file": str(tmp_path / "studio.exr")}}
    elif kind == "small sun":
        scene = _sky_scene(sun_direction=[-0.4, 0.55, -0.7], sun_size=1.0, sun_color=[200, 190, 170])
    else:
        scene = _sky_scene()
    sd, N, V, albedo, rough, metal, gpu = _pixels(scene, 400)
    ref = ibl_reference(sd.environment, N, V, albedo, rough, metal, 2048)
    for (lo, hi), bound in zip([(0.0, 0.3), (0.3, 0.7), (0.7, 1.01)], bounds):
        m = (rough >= lo) & (rough < hi)
        assert _rel(gpu[m], ref[m]) < bound, (kind, lo, hi, _rel(gpu[m], ref[m]))


def test_an_environment_file_is_read_within_the_memory_share_and_only_its_rgb(tmp_path, monkeypatch) -> None:
    """A many-channel or very large environment file grew to 3.3 GB: only R, G, B are read, and the memory
    reading and resampling takes is checked first against RGRAPH_MAX_MEMORY (one located line)."""
    from rgraph.images.exr import write_channels

    img = np.full((64, 128, 8), 0.5, np.float32)
    img[..., 0] = 2.0
    write_channels(tmp_path / "wide.exr", img, ["R", "G", "B", "A", "Z", "u", "v", "w"])
    scene = {"camera": {"position": [0, 1, 3], "target": [0, 0, 0]}, "lights": [], "environment": {"file": "wide.exr"},
             "materials": {"m": {"model": "pbr", "roughness": 1.0}}, "objects": [{"shape": {"type": "plane", "size": [4, 4]}, "material": "m"}]}
    with Renderer(size=(32, 18)) as r:
        sd = r.scene(scene, base_dir=tmp_path)
    assert sd.environment is not None and sd.environment.image.shape == (64, 128, 3)
    assert float(sd.environment.image[..., 0].min()) == 2.0
    (tmp_path / "s.yaml").write_text("camera: {position: [0, 1, 3], target: [0, 0, 0]}\nenvironment: {file: wide.exr}\n"
                                     "objects: [{shape: {type: plane, size: [4, 4]}, material: {model: pbr}}]\n")
    monkeypatch.setenv("RGRAPH_MAX_MEMORY", "64K")
    res = run_cli("render", "ibl", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith("[memory-limit]"), lines
    assert f"{tmp_path / 's.yaml'}:2:" in lines[0] and "environment image wide.exr (128x64) needs" in lines[0], lines
