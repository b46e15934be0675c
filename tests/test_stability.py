"""Hard cases stay numerically stable: no NaN/Inf, values within physical bounds, and the float64
reference agrees on the same cases."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import reference as ref

from rgraph.renderer import prepare

ALL = ["P", "Z", "N", "albedo", "roughness", "metallic", "occlusion", "emissive", "material"]
PRECISE = ["hdr_format=rgba32f", "gbuffer.normal_format=rgba32f"]  # position: the depth buffer (default)

SWEEP = ('    material: {model: pbr, albedo: "${[w, w, w]}", roughness: "${u}", metallic: "${v}"}\n'
         "    grid: {counts: [2, 2, 2], spacing: [1.3, 1.3, 1.3], axes: xyz}\n")


def _write_assets(d: Path) -> None:
    from PIL import Image

    Image.fromarray(np.full((4, 4, 3), 128, np.uint8)).save(d / "flat_zero.png")  # decodes to a zero normal
    (d / "zero_normals.obj").write_text(
        "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nvn 0 0 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "f 1/1/1 3/3/1 2/2/1\nf 1/1/1 4/4/1 3/3/1\n"
    )


CASES = {
    "grazing_view": (
        "camera: {position: [0, 0.002, 6], target: [0, 0.0, -20], near: 0.001, far: 100}\n"
        "lights: [{type: directional, direction: [0.2, -1, -0.3], intensity: 3}, {type: point, position: [0, 0.3, 2], intensity: 5}]\n"
        "objects:\n  - shape: {type: plane, size: [200, 200]}\n"
        '    material: {model: pbr, albedo: "${[w, w, w]}", roughness: "${u}", metallic: "${v}"}\n'
        "    grid: {counts: [2, 2, 2], spacing: [0.0, 0.0, 0.0], axes: xyz}\n"
    ),
    "grazing_light": (
        "camera: {position: [0, 3, 4], target: [0, 0, 0]}\n"
        "lights: [{type: directional, direction: [1, -0.00001, 0], intensity: 50}, {type: point, position: [-3, 0.0001, 0], intensity: 30}]\n"
        "objects:\n  - shape: {type: plane, size: [8, 8]}\n    material: {model: pbr, albedo: [1, 1, 1], roughness: 0, metallic: 1}\n"
        "  - shape: {type: sphere, radius: 0.4}\n    transform: {translate: [0, 0.4, 0]}\n" + SWEEP
    ),
    "roughness_metallic_albedo_extremes": (
        "camera: {position: [2.5, 2, 5], target: [0, 0, 0]}\n"
        "lights: [{type: point, position: [0, 0, 4], intensity: 40}, {type: directional, direction: [0, 0, -1], intensity: 2}]\n"
        "objects:\n  - shape: {type: sphere, radius: 0.5, subdivisions: 4}\n" + SWEEP
    ),
    "light_on_surface": (
        "camera: {position: [0, 0, 3], target: [0, 0, 0]}\n"
        "lights: [{type: point, position: [0, 0, 0.5], intensity: 10, radius: 5}, {type: point, position: [0.5, 0, 0], intensity: 10}]\n"
        "objects:\n  - shape: {type: sphere, radius: 0.5, subdivisions: 5}\n"
        "    material: {model: pbr, albedo: [0.9, 0.9, 0.9], roughness: 0.0, metallic: 0.0}\n"
    ),
    "huge_intensity": (
        "camera: {position: [0, 0, 3], target: [0, 0, 0]}\n"
        "lights: [{type: point, position: [0, 0, 1.0], intensity: 1.0e7, radius: 100}, {type: directional, direction: [0, 0, -1], intensity: 1.0e6}]\n"
        "objects:\n  - shape: {type: sphere, radius: 0.5}\n" + SWEEP
    ),
    "far_plane": (
        "camera: {position: [0, 0, 0], target: [0, 0, -1], near: 0.01, far: 1000}\n"
        "lights: [{type: directional, direction: [0, 0, -1], intensity: 2}]\n"
        "objects:\n  - shape: {type: sphere, radius: 60}\n    transform: {translate: [0, 0, -930]}\n"
        "    material: {model: pbr, albedo: [0.5, 0.5, 0.5], roughness: 0.5, metallic: 0.0}\n"
        "  - shape: {type: box, size: [50, 50, 1]}\n    transform: {translate: [120, 0, -999]}\n"
        "    material: {model: lambert, albedo: [0.5, 0.5, 0.5]}\n"
    ),
    "far_over_near_1e8": (  # the largest ratio a camera may have (MAX_FAR_OVER_NEAR)
        "camera: {position: [0, 1.5, 5], target: [0, 0.5, 0], near: 0.001, far: 100000}\n"
        "lights: [{type: point, position: [1, 2, 1], intensity: 20, radius: 10}]\n"
        "objects:\n  - shape: {type: plane, size: [10, 10]}\n    material: {model: pbr, albedo: [0.7, 0.3, 0.3], roughness: 0.4}\n"
        "  - shape: {type: sphere, radius: 0.5}\n    transform: {translate: [0, 0.5, 0]}\n"
        "    material: {model: lambert, albedo: [0.5, 0.5, 0.5]}\n"
    ),
    "degenerate_normals": (
        "camera: {position: [0, 2, 2], target: [0, 0, 0]}\n"
        "lights: [{type: point, position: [0, 1, 0.5], intensity: 10}]\n"
        "objects:\n  - mesh: zero_normals.obj\n"
        "    material: {model: pbr, albedo: [0.8, 0.8, 0.8], roughness: 0.2, textures: {normal: flat_zero.png}}\n"
        "  - shape: {type: sphere, radius: 0.3}\n    transform: {translate: [0.5, 0.3, 0]}\n"
        "    material: {model: pbr, albedo: [0.8, 0.2, 0.2], roughness: 0.0, metallic: 1.0, textures: {normal: flat_zero.png}}\n"
    ),
}


def _render(tmp_path: Path, name: str, overrides: list[str]):
    _write_assets(tmp_path)
    scene = tmp_path / f"{name}.yaml"
    scene.write_text(CASES[name])
    job = prepare("pbr", str(scene), (160, 120), overrides, ALL)
    with job.executor() as ex:
        ex.run_frame()
        ex.check()
        out = ex.outputs()
    return job, out


@pytest.mark.parametrize("hdr", ["rgba16f", "rgba32f"])
@pytest.mark.parametrize("name", list(CASES))
def test_every_aov_is_finite_and_physical(tmp_path, name, hdr) -> None:
    job, out = _render(tmp_path, name, [f"hdr_format={hdr}"])
    a = {k: v[1] for k, v in out.aovs.items()}
    geo = a["material"][..., 0] > 0
    assert geo.sum() > 100, "the case must put geometry on screen"
    for k, v in [("color", out.color), *a.items()]:
        assert np.isfinite(v).all(), f"{k} has NaN/Inf"
    hdr_max = 64992.0 if hdr == "rgba16f" else 1e30
    assert out.color[..., :3].min() >= 0 and out.color[..., :3].max() <= hdr_max
    assert set(np.unique(out.color[..., 3])) <= {0.0, 1.0}
    assert set(np.unique(a["material"]).astype(int)) <= {0, 1, 2}
    assert np.abs(np.linalg.norm(a["N"][geo], axis=1) - 1).max() < 2e-3
    for k in ("albedo", "roughness", "metallic", "occlusion"):
        assert a[k].min() >= 0 and a[k].max() <= 1, k
    assert a["emissive"].min() >= 0
    z = a["Z"][..., 0]
    assert z[geo].min() > job.scene.camera.near * 0.999 and z[geo].max() < job.scene.camera.far * 1.001
    if name == "huge_intensity" and hdr == "rgba16f":
        assert out.color[..., :3].max() == pytest.approx(64992.0)  # the largest fp16 below 65504 that the clamp keeps exact


@pytest.mark.parametrize("name", list(CASES))
def test_reference_agrees_on_hard_cases(tmp_path, name) -> None:
    job, out = _render(tmp_path, name, PRECISE)
    a = {k: v[1].astype(np.float64) for k, v in out.aovs.items()}
    mat = a["material"][..., 0].astype(int)
    for mid in (1, 2):
        ys, xs = np.nonzero(mat == mid)
        if len(ys) == 0:
            continue
        P, N, A = a["P"][ys, xs], a["N"][ys, xs], a["albedo"][ys, xs]
        if mid == 2:
            want = ref.pbr(job.scene, P, N, A, a["roughness"][ys, xs, 0], a["metallic"][ys, xs, 0],
                           a["occlusion"][ys, xs, 0], a["emissive"][ys, xs])
        else:
            want = ref.lambert(job.scene, P, N, A)
        assert np.isfinite(want).all()
        got = out.color[ys, xs, :3].astype(np.float64)
        err = np.abs(got - want)
        worst = np.unravel_index((err - 1e-4 * np.abs(want)).argmax(), err.shape)
        assert np.all(err <= 1e-4 * np.abs(want) + 1e-7), (name, mid, got[worst[0]], want[worst[0]])


@pytest.mark.parametrize("fmt", ["r32f", "rgba32f"])
def test_positions_from_every_target_format_at_the_largest_far_over_near(tmp_path, fmt) -> None:
    """With r32f (linear depth) P was rebuilt along the ray through the far plane, whose w = 1/far is 0 in
    float32 at far/near = 1e8: P was NaN on every pixel and the lights were lost."""
    job, base = _render(tmp_path, "far_over_near_1e8", PRECISE)
    job, out = _render(tmp_path, "far_over_near_1e8", [*PRECISE, f"gbuffer.position_format={fmt}"])
    geo = out.aovs["material"][1][..., 0] > 0
    P, P0 = out.aovs["P"][1][geo], base.aovs["P"][1][geo]
    assert np.isfinite(P).all() and np.abs(P - P0).max() < 0.02  # the depth buffer's own resolution there
    np.testing.assert_allclose(out.color[..., :3].mean(), base.color[..., :3].mean(), rtol=2e-3)
