"""Screen-space reflections: mirror geometry checked analytically, fades, culling, a ray-traced oracle."""

from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from conftest import assert_matches_golden, render_job, run_cli

from rgraph.renderer import prepare
from rgraph.scene.data import view_matrix
from rgraph.studies.oracle import REFLECTION_AOVS, reflection_oracle

PRECISE = ["gbuffer.normal_format=rgba32f", "hdr_format=rgba32f"]
BOX_MIN, BOX_MAX = np.array([-0.5, 0.0, -0.6]), np.array([0.3, 0.8, 0.2])


def render(pipeline, scene, size, overrides=(), aovs=REFLECTION_AOVS):
    return render_job(pipeline, scene, size, overrides, aovs)


def mirror_scene(tmp_path, camera="{position: [0.0, 1.2, 4.0], target: [0.0, 0.4, 0.0], fov: 45}") -> str:
    c = (BOX_MIN + BOX_MAX) / 2
    e = BOX_MAX - BOX_MIN
    f = tmp_path / "mirror.yaml"
    f.write_text(
        f"camera: {camera}\n"
        "ambient: [0.05, 0.05, 0.05]\n"
        "lights: [{type: point, position: [1.5, 2.5, 3.0], intensity: 20, radius: 20}, {type: directional, direction: [0, -0.3, -1], intensity: 1}]\n"
        "materials:\n"
        "  mirror: {model: pbr, albedo: [0.95, 0.95, 0.95], roughness: 0.0, metallic: 1.0, reflectivity: 1.0}\n"
        "  red: {model: lambert, albedo: [0.9, 0.1, 0.05]}\n"
        "objects:\n"
        "  - {shape: {type: plane, size: [40, 40]}, material: mirror}\n"
        f"  - {{shape: {{type: box, size: [{e[0]}, {e[1]}, {e[2]}]}}, material: red, transform: {{translate: [{c[0]}, {c[1]}, {c[2]}]}}}}\n"
    )
    return str(f)




def analytic_mirror(job, out):
    """Per floor pixel: the mirror ray from the camera, its hit on the box (slab test), t and normal."""
    P = out.aovs["P"][1].astype(np.float64)
    inv = np.linalg.inv(view_matrix(job.scene))
    W = P @ inv[:3, :3].T + inv[:3, 3]
    floor = (np.abs(W[..., 1]) < 1e-4) & (out.aovs["material"][1][..., 0] == 2)
    cam = np.asarray(job.scene.camera.position)
    d = W - cam
    d /= np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-12)
    r = d * np.array([1.0, -1.0, 1.0])
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (BOX_MIN - W) / r
        t2 = (BOX_MAX - W) / r
        tmin = np.max(np.nan_to_num(np.minimum(t1, t2), nan=-np.inf), axis=-1)
        tmax = np.min(np.nan_to_num(np.maximum(t1, t2), nan=np.inf), axis=-1)
    hit = floor & (tmax >= np.maximum(tmin, 0)) & (tmin > 1e-6)
    H = W + r * np.where(hit, tmin, 0)[..., None]
    # the face hit: the axis whose slab entry time is tmin
    axis = np.argmax(np.minimum(t1, t2), axis=-1)
    n = np.zeros_like(W)
    np.put_along_axis(n, axis[..., None], -np.sign(np.take_along_axis(r, axis[..., None], -1)), axis=-1)
    return floor, hit, H, n, inv


def test_mirror_floor_reflects_the_box_where_geometry_says(tmp_path) -> None:
    from scipy.ndimage import binary_dilation, binary_erosion

    job, out = render("ssr", mirror_scene(tmp_path), (320, 240), PRECISE)
    floor, hit, H, n, inv = analytic_mirror(job, out)
    refl = out.aovs["reflection"][1].astype(np.float64)
    red = (refl[..., 0] > 0.01) & (refl[..., 0] > 3 * refl[..., 1])
    assert hit.sum() > 1500
    band = binary_dilation(hit, iterations=1) & ~binary_erosion(hit, iterations=1)
    keep = floor & ~band
    iou = (red & hit & keep).sum() / max(((red | hit) & keep).sum(), 1)
    assert iou > 0.97, iou
    # the colour: Fresnel x the box's own Lambert radiance at the hit point, computed independently
    inner = hit & binary_erosion(hit, iterations=2)
    V = view_matrix(job.scene)
    Hv = H[inner] @ V[:3, :3].T + V[:3, 3]
    Nv = n[inner] @ V[:3, :3].T
    L = ref.lambert(job.scene, Hv, Nv, np.tile([0.9, 0.1, 0.05], (len(Hv), 1)))
    Pv = out.aovs["P"][1][inner].astype(np.float64)
    Nf = out.aovs["N"][1][inner].astype(np.float64)
    NoV = np.clip((Nf * -Pv / np.linalg.norm(Pv, axis=1, keepdims=True)).sum(1), 1e-4, 1)
    F = 0.95 + 0.05 * np.power(2.0, (-5.55473 * NoV - 6.98316) * NoV)
    want = L * F[:, None]
    got = refl[inner]
    rel = np.abs(got[:, 0] - want[:, 0]) / want[:, 0]
    assert np.median(rel) < 0.03 and np.quantile(rel, 0.9) < 0.1, (np.median(rel), np.quantile(rel, 0.9))


def lit_mirror_scene(tmp_path, reflectivity: float, ambient: float, environment: bool) -> str:
    """The mirror floor and red box under a uniform ambient of radiance ``ambient``: the constant
    ambient, or a white sky of that radiance (image-based lighting), and one point light."""
    c, e = (BOX_MIN + BOX_MAX) / 2, BOX_MAX - BOX_MIN
    rgb = f"[{ambient}, {ambient}, {ambient}]"
    sky = f"environment: {{sky: {{zenith: {rgb}, horizon: {rgb}, ground: {rgb}}}}}\n"
    f = tmp_path / f"lit_mirror_{reflectivity}_{environment}.yaml"
    f.write_text(
        "camera: {position: [0.0, 1.2, 4.0], target: [0.0, 0.4, 0.0], fov: 45}\n"
        + (f"ambient: [0, 0, 0]\n{sky}" if environment else f"ambient: {rgb}\n")
        + "lights: [{type: point, position: [1.5, 2.5, 3.0], intensity: 20, radius: 20}]\n"
        "materials:\n"
        f"  mirror: {{model: pbr, albedo: [0.95, 0.95, 0.95], roughness: 0.0, metallic: 1.0, reflectivity: {reflectivity}}}\n"
        "  red: {model: lambert, albedo: [0.9, 0.1, 0.05]}\n"
        "objects:\n"
        "  - {shape: {type: plane, size: [40, 40]}, material: mirror}\n"
        f"  - {{shape: {{type: box, size: [{e[0]}, {e[1]}, {e[2]}]}}, material: red, transform: {{translate: [{c[0]}, {c[1]}, {c[2]}]}}}}\n"
    )
    return str(f)


@pytest.mark.parametrize("pipeline,environment", [("full", True), ("ssr", False), ("ssr_compute", False)])
def test_a_reflection_replaces_the_ambient_mirror_image_it_hides(tmp_path, pipeline, environment) -> None:
    """Where the mirror's ray hits the box, the box hides the ambient (constant or the sky) from the
    mirror: the image there is the mirror's direct light plus Fresnel x the box's radiance, not plus
    the ambient's mirror image as well. Checked against the same floor without SSR (reflectivity 0,
    whose image is direct + Fresnel x ambient) and the box's radiance computed independently."""
    from scipy.ndimage import binary_erosion

    a = 0.6
    sets = [*PRECISE, "ssao.enabled=false"] if pipeline == "full" else PRECISE
    job, out = render(pipeline, lit_mirror_scene(tmp_path, 1.0, a, environment), (320, 240), sets)
    _, plain = render(pipeline, lit_mirror_scene(tmp_path, 0.0, a, environment), (320, 240), sets)
    assert {"ssr", "ssr_apply"} <= {p.name for p in job.plan.passes}
    floor, hit, H, n, inv = analytic_mirror(job, out)
    inner = hit & binary_erosion(hit, iterations=3)
    assert inner.sum() > 1000
    V = view_matrix(job.scene)
    Hv, Nv = H[inner] @ V[:3, :3].T + V[:3, 3], n[inner] @ V[:3, :3].T
    box = ref.lambert(job.scene, Hv, Nv, np.tile([0.9, 0.1, 0.05], (len(Hv), 1)))
    if environment:
        box += np.array([0.9, 0.1, 0.05]) * a   # the sky's diffuse light: albedo x its radiance
    Pv = out.aovs["P"][1][inner].astype(np.float64)
    Nf = out.aovs["N"][1][inner].astype(np.float64)
    NoV = np.clip((Nf * -Pv / np.linalg.norm(Pv, axis=1, keepdims=True)).sum(1), 1e-4, 1)
    F = (0.95 + 0.05 * np.power(2.0, (-5.55473 * NoV - 6.98316) * NoV))[:, None]
    want = plain.color[inner][:, :3].astype(np.float64) + F * (box - a)
    got = out.color[inner][:, :3].astype(np.float64)
    rel = np.abs(got[:, 0] - want[:, 0]) / want[:, 0]
    assert np.median(rel) < 0.03 and np.quantile(rel, 0.9) < 0.1, (np.median(rel), np.quantile(rel, 0.9))
    # the box's green and blue are dim: there the image must drop below the plain mirror's ambient image
    assert np.median(got[:, 1]) < np.median(plain.color[inner][:, 1]) - 0.5 * a
    # where the ray misses the box, the ambient's mirror image stays as it was
    miss = floor & ~hit
    far = miss & binary_erosion(miss, iterations=4)
    assert np.abs(out.color[far] - plain.color[far]).max() < 1e-3
    assert np.isfinite(out.color).all() and out.color.min() >= 0.0


def test_rays_leaving_the_screen_fade_out_without_streaks(tmp_path) -> None:
    # look down at the floor in front of the box: the box is above the screen, its reflection on it
    scene = mirror_scene(tmp_path, "{position: [0.0, 1.0, 2.2], target: [-0.1, 0.0, 0.6], fov: 40}")
    job, out = render("ssr", scene, (240, 180), PRECISE)
    refl = out.aovs["reflection"][1]
    assert np.isfinite(refl).all() and np.isfinite(out.color).all()
    floor, hit, H, n, inv = analytic_mirror(job, out)
    from scipy.ndimage import binary_dilation

    # no streaks: where the mirror ray hits nothing (a pixel away from the box's image), nothing is reflected
    assert refl[floor & ~binary_dilation(hit, iterations=1)].max() == 0.0
    # where it hits the box, the reflection fades towards the border of the screen the hit leaves by
    V = view_matrix(job.scene)
    from rgraph.scene.data import projection_matrix

    Pj = projection_matrix(job.scene, (240, 180)) @ V
    Hh = np.concatenate([H, np.ones((*H.shape[:2], 1))], axis=-1) @ Pj.T
    uv = Hh[..., :2] / Hh[..., 3:4] * 0.5 + 0.5
    off = hit & ((uv < 0) | (uv >= 1)).any(-1)
    near_edge = hit & ~off & (np.minimum(uv, 1 - uv).min(-1) < 0.01)
    assert off.sum() > 50, "the case must send reflections off screen"
    assert refl[off].max() == 0.0
    if near_edge.any():
        assert refl[near_edge].max() < 0.2 * refl[hit & ~off].max()


def test_oracle_error_is_small(tmp_path) -> None:
    job, out = render("ssr", mirror_scene(tmp_path), (240, 180), PRECISE)
    res = reflection_oracle(job, out)
    print(res["reflection"].line("all"), res["reflection_on_hits"].line("hits"))
    assert res["reflection"].mae < 0.005
    assert res["reflection_on_hits"].mae < 0.05
    res = run_cli("oracle", "reflection", "ssr", "mirror", "--size", "96x54")
    assert res.exit_code == 0 and res.stdout.startswith("SSR reflection vs ray-traced mirror reflection: MAE 0.0")


def test_ssr_is_culled_on_a_matte_scene(tmp_path) -> None:
    import json

    res = run_cli("plan", "ssr", "--scene", "default")
    assert "ssr: when `scene.reflective > 0` is false (scene.reflective = 0)" in res.stdout
    assert "ssr_apply: when `scene.reflective > 0` is false (scene.reflective = 0)" in res.stdout
    assert "reflection: used only by culled passes (ssr, ssr_apply)" in res.stdout
    assert "gbuf_reflect: dropped from gbuffer_lambert: nothing reads it" in res.stdout
    assert "ambient_specular: dropped from composition: nothing reads it" in res.stdout
    # the compute composition's image store is dropped the same way: unbound, its HAS_ undefined
    full = prepare("full", "default", (64, 36)).plan
    comp = full.pass_named("composition")
    assert [b.resource for b in comp.images] == ["hdr"] and "u_ambient_specular" in comp.unbound
    assert "HAS_U_AMBIENT_SPECULAR" not in comp.defines and "ambient_specular" not in full.resources
    bench = run_cli("bench", "ssr", "default", "--size", "64x36", "--frames", "1", "--warmup", "0", "--json", str(tmp_path / "b.json"))
    assert bench.exit_code == 0
    names = [p["name"] for p in json.loads((tmp_path / "b.json").read_text())["passes"]]
    assert names == ["depth_prepass", "gbuffer_lambert", "composition"]


def test_read_modify_write_order() -> None:
    plan = prepare("ssr", "mirror", (64, 36)).plan
    order = [p.name for p in plan.passes]
    assert order.index("composition") < order.index("ssr") < order.index("ssr_apply")
    apply = plan.pass_named("ssr_apply")
    assert apply.color[0].load == "load" and apply.blend == "additive"


@pytest.mark.parametrize("scene", ["mirror", "default"])
def test_fragment_and_compute_agree_and_full_pipeline_runs(scene) -> None:
    _, f = render("ssr", scene, (160, 90))
    job, c = render("ssr_compute", scene, (160, 90))
    assert np.abs(f.color - c.color).max() <= 1e-3
    job, full = render("full", scene, (160, 90), aovs=["ao", "reflection", "material"])
    assert np.isfinite(full.color).all()
    if scene == "mirror":
        assert {"ssao", "ssr", "ssr_apply"} <= {p.name for p in job.plan.passes}
        assert [p.kind for p in job.plan.passes if p.name in ("ssao", "ssr")] == ["compute", "compute"]


def test_golden_ssr_mirror(tmp_path) -> None:
    assert_matches_golden("ssr_mirror", tmp_path, ["ssr", "mirror", "--size", "320x180", "--aov", "reflection"],
                          "R,G,B,A,reflection.R,reflection.G,reflection.B")


def test_full_pipeline_compute_composition_matches_the_fragment_pipelines(tmp_path) -> None:
    pairs = [("full", "mirror", ["ssao.enabled=false"], "ssr"), ("full", "default", [], "ssao_compute")]
    for full, scene, sets, other in pairs:
        a, b = tmp_path / "a.exr", tmp_path / "b.exr"
        extra = [x for s in sets for x in ("--set", s)]
        assert run_cli("render", full, scene, "-o", str(a), "--size", "160x90", "-q", *extra).exit_code == 0
        assert run_cli("render", other, scene, "-o", str(b), "--size", "160x90", "-q").exit_code == 0
        # the same arithmetic in a compute instead of a fragment stage: equal on llvmpipe, within
        # rounding on drivers that contract differently
        assert run_cli("compare", str(b), str(a), "--max-mean", "1e-5", "--fail-threshold", "1e-3",
                       "--max-fail-ratio", "0.001").exit_code == 0
    plan = prepare("full", "mirror", (64, 36)).plan
    assert plan.pass_named("composition").kind == "compute" and plan.pass_named("ssr_apply").kind == "compute"
    assert plan.pass_named("ssr_apply").barriers == ["shader_image_access", "texture_fetch"]


EXTREME_MIRRORS = {
    # a black box in a bright ambient, the only light behind it: the mirror's pixels hold little beyond
    # the ambient specular a hit takes out (rounding must not take out more)
    "dark_hit": ("ambient: [0.6, 0.6, 0.6]\n"
                 "lights: [{type: point, position: [-0.1, 0.3, -1.2], intensity: 30, radius: 20}]\n",
                 "{model: lambert, albedo: [0, 0, 0]}"),
    # the fp16 range: an ambient of 30000 and a box emitting 40000, so the sum passes HDR_MAX
    "saturated": ("ambient: [30000.0, 30000.0, 30000.0]\nlights: []\n",
                  "{model: pbr, albedo: [0.9, 0.9, 0.9], roughness: 1.0, metallic: 0.0, emissive: [40000, 40000, 40000]}"),
}


@pytest.mark.parametrize("pipeline", ["ssr", "full"])
@pytest.mark.parametrize("case", sorted(EXTREME_MIRRORS))
def test_replacing_the_ambient_specular_stays_in_range(tmp_path, pipeline, case) -> None:
    """What a hit takes out is bounded where the lit value is known (the SSR pass), so the fragment
    apply (a blend, which cannot clamp) and the compute one agree: never negative, never past HDR_MAX,
    and at rgba16f the image is the rgba32f one clipped to HDR_MAX (within the fp16 clamp of the
    reflected radiance itself)."""
    lights, box = EXTREME_MIRRORS[case]
    f = tmp_path / f"{case}.yaml"
    f.write_text("camera: {position: [0.0, 1.2, 4.0], target: [0.0, 0.4, 0.0], fov: 45}\n" + lights +
                 "materials:\n  mirror: {model: pbr, albedo: [0.95, 0.95, 0.95], roughness: 0.15, metallic: 1.0, "
                 f"reflectivity: 1.0}}\n  box: {box}\nobjects:\n  - {{shape: {{type: plane, size: [40, 40]}}, material: mirror}}\n"
                 "  - {shape: {type: box, size: [0.8, 0.8, 0.8]}, material: box, transform: {translate: [-0.1, 0.4, -0.2]}}\n")
    _, half = render(pipeline, str(f), (160, 90), ["hdr_format=rgba16f"], ["reflection"])
    _, full = render(pipeline, str(f), (160, 90), ["hdr_format=rgba32f"], ["reflection"])
    for out in (half, full):
        assert np.isfinite(out.color).all() and out.color.min() >= 0.0
    assert half.color[..., :3].max() <= 64992.0
    want = np.minimum(full.color[..., :3].astype(np.float64), 64992.0)
    err = np.abs(half.color[..., :3] - want)
    assert np.median(err / np.maximum(want, 1e-3)) < 1e-3 and (err <= 0.05 * want + 2e-3).all(), err.max()
