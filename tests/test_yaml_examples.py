"""The examples written as data only (examples/shadow_map, examples/bloom, examples/tutorial_ssao): each
lints clean, renders, matches its golden, and is checked against an independent reference — ray-traced
visibility for the shadow map, a float64 blur for the bloom chain, the system transform for the
tutorial-style uniforms."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT, assert_matches_golden, run_cli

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
        assert r.prepare(TUTORIAL, "corner").executor().draw_calls["geometry"] == 4  # one per object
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
