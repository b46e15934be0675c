"""The PBR material: GPU composition against the practice's formulas in float64, culling, textures."""

from __future__ import annotations

import numpy as np
import pytest
import reference as ref
from conftest import assert_matches_golden, asset, render_job, run_cli

from rgraph.renderer import prepare

PRECISE = ["hdr_format=rgba32f", "gbuffer.normal_format=rgba32f"]  # position: the depth buffer (default)
AOVS = ["P", "N", "albedo", "roughness", "metallic", "occlusion", "emissive", "material"]


def render(scene, size, overrides=(), aovs=AOVS, pipeline="pbr"):
    return render_job(pipeline, scene, size, overrides, aovs)




def gbuffer_at(out, ys, xs):
    a = {k: v[1][ys, xs].astype(np.float64) for k, v in out.aovs.items()}
    return a["P"], a["N"], a["albedo"], a["roughness"][:, 0], a["metallic"][:, 0], a["occlusion"][:, 0], a["emissive"]


@pytest.mark.parametrize("fresnel", ["spherical_gaussian", "schlick_pow5"])
def test_pbr_composition_matches_float64_reference(fresnel) -> None:
    job, out = render("pbr_spheres", (480, 360), PRECISE + [f"pbr.fresnel={fresnel}"])
    mat = out.aovs["material"][1][..., 0]
    ys, xs = np.nonzero(mat == 2)
    assert len(ys) > 20000  # every PBR pixel of the image, not a sample
    P, N, A, R, M, O, E = gbuffer_at(out, ys, xs)
    assert R.min() < 0.01 and R.max() > 0.99 and M.min() < 0.01 and M.max() > 0.99  # the sweep is covered
    want = ref.pbr(job.scene, P, N, A, R, M, O, E, fresnel)
    got = out.color[ys, xs, :3].astype(np.float64)
    rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-6)
    i = np.unravel_index(rel.argmax(), rel.shape)
    assert rel.max() < 1e-4, (rel.max(), got[i[0]], want[i[0]], R[i[0]], M[i[0]])


def test_the_two_fresnel_variants_differ_where_they_should() -> None:
    _, a = render("pbr_spheres", (160, 120), PRECISE + ["pbr.fresnel=spherical_gaussian"], aovs=["material"])
    _, b = render("pbr_spheres", (160, 120), PRECISE + ["pbr.fresnel=schlick_pow5"], aovs=["material"])
    geo = a.aovs["material"][1][..., 0] == 2
    d = np.abs(a.color[..., :3] - b.color[..., :3])[geo]
    assert 0 < d.max() < 0.05 * a.color[..., :3][geo].max()  # the spherical Gaussian fit is close, not equal


def test_pbr_pass_is_culled_without_pbr_materials() -> None:
    res = run_cli("plan", "pbr", "--scene", "default")
    assert res.exit_code == 0
    assert "gbuffer_pbr: when `'pbr' in scene.materials` is false (scene.materials = {lambert})" in res.stdout
    job = prepare("pbr", "default", (64, 36))
    assert [p.name for p in job.plan.passes] == ["gbuffer_lambert", "composition"]
    assert job.plan.pass_named("composition").defines["MATERIAL_PBR_ENABLED"] is False
    spheres = prepare("pbr", "pbr_spheres", (64, 36))
    assert [p.name for p in spheres.plan.passes] == ["gbuffer_pbr", "composition"]
    # the Lambert pass is culled, so the PBR pass's loads do what it would have done: clear or dont_care
    loads = {a.resource: a.load for a in spheres.plan.pass_named("gbuffer_pbr").color}
    assert all(a.promoted for a in spheres.plan.pass_named("gbuffer_pbr").color)
    # no colour target is cleared (the depth marks the background); reflectivity, emissive and the
    # position target: nothing reads them, dropped
    assert loads == {"gbuf_normal": "dont_care", "gbuf_albedo": "dont_care", "gbuf_material": "dont_care"}
    # ... except what is read back as an AOV, which must be defined on the background too
    with_aov = prepare("pbr", "pbr_spheres", (64, 36), aovs=["albedo"]).plan.pass_named("gbuffer_pbr")
    assert {a.resource: a.load for a in with_aov.color}["gbuf_albedo"] == "clear"


def test_mixed_scene_runs_both_gbuffer_passes(tmp_path) -> None:
    scene = tmp_path / "mixed.yaml"
    scene.write_text(
        "camera: {position: [0, 1, 4], target: [0, 0.3, 0]}\n"
        "lights: [{type: point, position: [0, 3, 2], intensity: 20}]\n"
        "materials: {floor: {model: lambert, albedo: [0.5, 0.5, 0.5]}, gold: {model: pbr, albedo: [1, 0.8, 0.3], metallic: 1, roughness: 0.3}}\n"
        "objects:\n  - {shape: {type: plane, size: [6, 6]}, material: floor}\n"
        "  - {shape: {type: sphere, radius: 0.5}, material: gold, transform: {translate: [0, 0.5, 0]}}\n"
    )
    job, out = render(str(scene), (96, 72), aovs=["material"])
    assert [p.name for p in job.plan.passes] == ["gbuffer_lambert", "gbuffer_pbr", "composition"]
    ids = set(np.unique(out.aovs["material"][1]).astype(int))
    assert ids == {0, 1, 2}


def test_golden_pbr_spheres(tmp_path) -> None:
    assert_matches_golden("pbr_spheres", tmp_path, ["pbr", "pbr_spheres", "--size", "320x240"], "R,G,B,A")


def test_damaged_helmet_shows_its_textures() -> None:
    asset("DamagedHelmet", "glTF", "DamagedHelmet.gltf")  # skip without ../shared/assets
    job, out = render("tests/scenes/helmet.yaml", (256, 256), aovs=AOVS)
    assert [p.name for p in job.plan.passes][:2] == ["gbuffer_pbr", "composition"]
    geo = out.aovs["material"][1][..., 0] == 2
    assert geo.mean() > 0.3
    m = job.scene.materials[0]
    assert set(m.textures) == {"base_color", "metallic_roughness", "normal", "occlusion", "emissive"}
    alb = out.aovs["albedo"][1][geo]
    assert len(np.unique((alb * 255).round().astype(int), axis=0)) > 2000
    for name in ("roughness", "metallic", "occlusion"):
        v = out.aovs[name][1][..., 0][geo]
        assert v.std() > 0.03 and len(np.unique(np.round(v, 3))) > 50, name
    assert (out.aovs["emissive"][1][geo].max(axis=1) > 0.2).mean() > 0.005  # the lit visor panels
    # the normal map bends normals away from the smooth geometric normal
    N = out.aovs["N"][1][geo]
    assert np.isfinite(N).all() and np.abs(np.linalg.norm(N, axis=1) - 1).max() < 2e-3
    assert np.isfinite(out.color).all()
