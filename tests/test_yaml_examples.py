"""The examples written as data only (examples/shadow_map, examples/bloom, examples/tutorial_ssao): each
lints clean, renders, matches its golden, and is checked against an independent reference — ray-traced
visibility for the shadow map, a float64 blur for the bloom chain, the system transform for the
tutorial-style uniforms."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT, assert_matches_golden, run_cli

from rgraph.core.errors import PipelineError
from rgraph.lang.loader import load_pipeline
from rgraph.renderer import Renderer
from rgraph.scene.data import projection_matrix

SHADOW = "examples/shadow_map/shadow_map.yaml"
BLOOM = "examples/bloom/bloom.yaml"
TUTORIAL = "examples/tutorial_ssao/tutorial_ssao.yaml"


@pytest.mark.parametrize("path", [SHADOW, BLOOM, TUTORIAL])
def test_example_lints_clean(path: str) -> None:
    res = run_cli("lint", path)
    assert res.exit_code == 0 and res.stdout.strip() == "" and res.stderr.strip() == "", res.stdout + res.stderr


def _view_positions(depth: np.ndarray, proj: np.ndarray) -> np.ndarray:
    """View-space positions (float64) of a depth buffer's pixel centres, row 0 at the top."""
    h, w = depth.shape
    ys, xs = np.mgrid[0:h, 0:w].astype(np.float64)
    ndc = np.stack([(xs + 0.5) / w * 2 - 1, 1 - (ys + 0.5) / h * 2, 2 * depth.astype(np.float64) - 1,
                    np.ones((h, w))], axis=-1)
    q = ndc @ np.linalg.inv(proj).T
    return q[..., :3] / q[..., 3:]


def test_shadow_map_agrees_with_ray_traced_visibility() -> None:
    """Every lit pixel's shadow-map verdict against one Embree ray to the sun: the pixels that differ
    (shadow edges under PCF, texel-sized contact gaps) stay under 1% of the geometry (measured: 0.25%)."""
    from rgraph.studies.raytrace import RayScene

    lp = load_pipeline({"version": 1, "extends": SHADOW, "outputs": {"aovs": {"depth": {"texture": "depth", "select": "r"}}}},
                       base_dir=ROOT)
    size = (320, 180)
    with Renderer(size=size) as r:
        frame = r.render(lp, "sunlit", aovs=["visibility", "depth"])
        scene = r.scene("sunlit")
    depth, vis = frame["depth"][..., 0], frame["visibility"][..., 0]
    geo = depth < 1.0
    P = _view_positions(depth, projection_matrix(scene, size))[geo]
    sun = next(li for li in scene.lights if li.name == "sun")
    rays = RayScene(scene)
    L = -(rays.view[:3, :3] @ np.asarray(sun.direction))
    L /= np.linalg.norm(L)
    dirs = np.broadcast_to(L, P.shape).copy()
    eps = 2e-3 * np.maximum(np.linalg.norm(P, axis=1), 1.0)
    lit_rt = ~rays.occluded(P + dirs * eps[:, None], dirs, np.full(len(P), 1e4))
    lit_sm = vis[geo] > 0.5
    differ = float(np.mean(lit_rt != lit_sm))
    assert 0.03 < float(np.mean(~lit_rt)) < 0.6  # the scene really has shadows to get right
    assert differ < 0.01, differ
    assert np.all(np.isfinite(frame["color"])) and 0.0 <= vis.min() and vis.max() <= 1.0


def test_shadow_map_is_culled_without_the_sun_but_says_why() -> None:
    res = run_cli("plan", SHADOW, "--scene", "corner")
    assert res.exit_code != 0
    assert "camera-light" in res.stderr and "no light named 'sun'" in res.stderr and "light0" in res.stderr


def _blur_reference(img: np.ndarray, weights: list[float], passes: int) -> np.ndarray:
    """The example's separable 9-tap blur in float64, edges clamped, ``passes`` times (h then v)."""
    out = img.astype(np.float64)
    for _ in range(passes):
        for axis in (1, 0):
            n = out.shape[axis]
            acc = out * weights[0]
            for k in range(1, 5):
                for s in (k, -k):
                    idx = np.clip(np.arange(n) + s, 0, n - 1)
                    acc = acc + np.take(out, idx, axis=axis) * weights[k]
            out = acc
    return out


def test_bloom_chain_is_the_float64_blur_of_its_bright_pass() -> None:
    """The repeat group runs blur_h.0, blur_v.0, blur_h.1, ...: its result is the reference blur of
    the bright pass applied `bloom.passes` times. Each of the 2 x passes stores is fp16 and may lose up to
    one ulp (2^-10 relative: llvmpipe truncates); measured 3.0e-3 against the 5.9e-3 bound."""
    passes = 3
    # bright is kept out of aliasing here (it shares memory with bloom_a once blur_h.0 has read it)
    lp = load_pipeline({"version": 1, "extends": BLOOM, "resources": {"bright": {"persistent": True}}}, base_dir=ROOT)
    with Renderer(size=(256, 144)) as r:
        job = r.prepare(lp, "pbr_spheres", set={"bloom.passes": passes, "bloom.threshold": 0.3})
        names = [p.name for p in job.plan.passes]
        assert names[names.index("bloom_bright") + 1:names.index("bloom_composite")] == \
            [f"blur_{d}.{i}" for i in range(passes) for d in "hv"]
        ex = r.executor(job)
        ex.run_frame()
        bright, blurred = ex.read_texture("bright")[..., :3], ex.read_texture("bloom_a")[..., :3]
    weights = job.plan.passes[names.index("blur_h.0")].uniforms["u_weights"]
    ref = _blur_reference(bright, weights, passes)
    assert bright.max() > 0.1  # something blooms
    err = np.abs(blurred - ref) / np.maximum(np.abs(ref), 1e-3)
    assert float(err.max()) < 2 * passes * 2.0 ** -10, float(err.max())


def test_tutorial_uniforms_transform_like_the_system() -> None:
    """`uniform mat4 model, view, projection` set from object.model and scene.camera.* (one draw per
    object) put every surface where the built-in transform does: its position buffer equals the
    positions reconstructed from the built-in deferred pipeline's depth."""
    size = (200, 150)
    with Renderer(size=size) as r:
        tut = r.render(TUTORIAL, "corner", aovs=["position", "ao"])
        ref = r.render("deferred", "corner", aovs=["P"])
        assert r.executor(r.prepare(TUTORIAL, "corner")).draw_calls["geometry"] == 4  # one per object (closed with r)
    p, q = tut["position"], ref["P"]
    geo = np.linalg.norm(q, axis=-1) > 0
    assert geo.mean() > 0.9
    rel = np.linalg.norm(p[geo] - q[geo], axis=-1) / np.linalg.norm(q[geo], axis=-1)
    assert np.quantile(rel, 0.99) < 1e-4, np.quantile(rel, 0.99)
    ao = tut["ao"][..., 0]
    assert 0.0 <= ao.min() and ao.max() <= 1.0 and 0.5 < ao.mean() < 1.0


def test_goldens(tmp_path) -> None:
    assert_matches_golden("shadow_map_sunlit", tmp_path, [SHADOW, "sunlit", "--size", "240x135", "--aov", "visibility"],
                          "R,G,B,A,visibility")
    assert_matches_golden("bloom_pbr_spheres", tmp_path, [BLOOM, "pbr_spheres", "--size", "240x135", "--aov", "bloom"],
                          "R,G,B,A,bloom.R,bloom.G,bloom.B")
    assert_matches_golden("tutorial_ssao_corner", tmp_path, [TUTORIAL, "corner", "--size", "240x135", "--aov", "ao"],
                          "R,G,B,A,ao")


def test_light_cameras_hold_what_they_must() -> None:
    """A directional light's orthographic fit holds every corner of the scene's bounds inside its clip
    volume; a point light's six faces each see the point straight along their axis, at the right depth."""
    from rgraph.scene.cameras import CUBE_FACES, light_camera
    from rgraph.scene.load import load_scene

    scene = load_scene("sunlit")
    lo, hi = scene.bounds()
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    sun = light_camera(scene, 0)
    clip = corners @ sun.view_proj.T
    assert np.all(np.abs(clip[:, :3] / clip[:, 3:]) <= 1.0)
    fill = scene.lights[1]
    for face, (axis, _) in enumerate(CUBE_FACES):
        cam = light_camera(scene, 1, face)
        p = np.array([*(np.asarray(fill.position) + 2.0 * np.asarray(axis)), 1.0]) @ cam.view_proj.T
        ndc = p[:3] / p[3]
        assert np.allclose(ndc[:2], 0.0, atol=1e-9)
        z_view = -2.0  # 2 units along the face's axis, in front of the camera (clip w = -z_view)
        n, f = cam.near, cam.far
        assert p[3] == pytest.approx(-z_view, rel=1e-9)
        # OpenGL's depth of a view-space z: -1 at the near plane, +1 at the far one (the sign was left open)
        assert ndc[2] == pytest.approx((f + n) / (f - n) + 2 * f * n / ((f - n) * z_view), rel=1e-9)


def test_point_light_faces_into_an_atlas_with_viewports() -> None:
    """Six repeat copies render the fill light's cube faces into six viewports of one atlas: every face
    the scene is in gets depth, the atlas outside the viewports keeps its clear, and the Frame block
    lists the six views in face order."""
    pipe = {"version": 1, "params": {"res": {"type": "int", "default": 64}},
            "resources": {"atlas": {"type": "texture", "format": "depth32f", "size": ["${6 * res}", "${res}"]}},
            "passes": {"faces": {"kind": "raster", "repeat": {"count": 6}, "vertex": "depth_prepass.vert",
                                 "camera": {"light": "fill", "face": "${repeat.index}"}, "cull": "none",
                                 "viewport": ["${repeat.index * res}", 0, "${res}", "${res}"],
                                 "depth": {"target": "atlas"}}},
            "outputs": {"color": "atlas"}}
    with Renderer(size=(64, 64)) as r:
        job = r.prepare(r.pipeline(pipe, base_dir=ROOT / "pipelines"), "sunlit")
        assert job.plan.light_views == [(1, f) for f in range(6)]
        assert [p.camera.view if p.camera else None for p in job.plan.passes] == list(range(6))
        ex = r.executor(job)
        ex.run_frame()
        atlas = ex.read_texture("atlas")[..., 0]
    faces = [atlas[:, 64 * f: 64 * (f + 1)] for f in range(6)]
    covered = [float(np.mean(f < 1.0)) for f in faces]
    assert covered[3] > 0.3  # -Y: the ground (up to its edge) under the face looking down
    assert covered[2] < 0.05  # +Y: nothing above the light
    assert covered[1] > 0.05 and covered[5] > 0.05 and covered[0] == 0.0, covered  # the objects lie towards -X, -Z


def test_duplicate_light_names_are_located() -> None:
    from rgraph.core.errors import SceneError
    from rgraph.scene.load import load_scene

    text = ("lights:\n  - {type: point, name: key, position: [0, 1, 0]}\n"
            "  - {type: directional, name: key, direction: [0, -1, 0]}\n")
    with pytest.raises(SceneError) as e:
        load_scene(__import__("yaml").safe_load(text) | {})
    assert "two lights are named 'key'" in str(e.value) and e.value.diagnostics[0].rule == "duplicate-name"


def test_draw_uniform_defaults_fill_missing_properties() -> None:
    """object.<name> from the object's properties where it has one, else from draw.defaults."""
    pipe = load_pipeline({"version": 1, "extends": TUTORIAL, "passes": {"geometry": {"draw": {
        "uniforms": {"model": "${object.model}", "u_albedo": "${object.tint}"}, "defaults": {"tint": [0.25, 0.5, 1.0]}}}}},
        base_dir=ROOT)
    import yaml

    corner = yaml.safe_load((ROOT / "scenes" / "corner.yaml").read_text())
    corner["objects"][2]["properties"] = {"tint": [0.8, 1.0, 0.9]}
    with Renderer(size=(32, 32)) as r:
        plain = r.prepare(pipe, "corner").plan
        tinted = r.prepare(pipe, r.scene(corner, base_dir=ROOT / "scenes")).plan
    geometry = next(p for p in plain.passes if p.name == "geometry")
    assert geometry.draw_uniforms["u_albedo"] == tuple([[0.25, 0.5, 1.0]] * 4)
    assert next(p for p in tinted.passes if p.name == "geometry").draw_uniforms["u_albedo"][1:3] == \
        ([0.25, 0.5, 1.0], [0.8, 1.0, 0.9])


def test_a_property_only_undrawn_objects_lack_is_no_error() -> None:
    """`draw: {tags: [...]}` selects the objects: one the pass never draws may lack the property its
    per-draw uniform reads (no object-property error, no value); one it draws still may not."""
    import yaml

    corner = yaml.safe_load((ROOT / "scenes" / "corner.yaml").read_text())
    for i, o in enumerate(corner["objects"]):
        o["tags"] = ["tinted"] if i == 2 else ["plain"]
    corner["objects"][2]["properties"] = {"tint": [0.8, 1.0, 0.9]}
    draw = {"uniforms": {"model": "${object.model}", "u_albedo": "${object.tint}"}, "tags": ["tinted"]}
    pipe = load_pipeline({"version": 1, "extends": TUTORIAL, "passes": {"geometry": {"draw": draw}}}, base_dir=ROOT)
    with Renderer(size=(32, 32)) as r:
        scene = r.scene(corner, base_dir=ROOT / "scenes")
        geometry = next(p for p in r.prepare(pipe, scene).plan.passes if p.name == "geometry")
        assert geometry.draw_uniforms["u_albedo"] == (None, None, [0.8, 1.0, 0.9], None)
        assert r.render(pipe, scene)["color"][..., :3].max() > 0
        draw["tags"] = ["tinted", "plain"]
        pipe = load_pipeline({"version": 1, "extends": TUTORIAL, "passes": {"geometry": {"draw": draw}}}, base_dir=ROOT)
        with pytest.raises(PipelineError) as e:
            r.prepare(pipe, scene)
    assert "has no property 'tint'" in str(e.value) and e.value.diagnostics[0].rule == "object-property"
