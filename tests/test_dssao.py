"""DSSAO: directional occlusion and one bounce — colour bleeding, directionality, stability."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import assert_matches_golden, render_job, run_cli
from conftest import world_positions as world

AOVS = ["P", "material", "dssao_ao", "dssao_sh", "bounce", "direct"]


def render(pipeline, scene, size, overrides=(), aovs=AOVS):
    return render_job(pipeline, scene, size, overrides, aovs)






def chroma_red(rgb: np.ndarray) -> np.ndarray:
    """How much redder than grey: (R - (G + B) / 2) / luminance."""
    lum = rgb.mean(axis=-1)
    return (rgb[..., 0] - 0.5 * (rgb[..., 1] + rgb[..., 2])) / np.maximum(lum, 1e-6)


def test_white_floor_next_to_the_red_wall_is_tinted_by_the_bounce() -> None:
    job, lit = render("dssao", "cornell", (320, 320))
    _, flat = render("dssao", "cornell", (320, 320), ["dssao.bounce=0"])
    W = world(job, lit)
    floor = (np.abs(W[..., 1]) < 1e-3) & (lit.aovs["material"][1][..., 0] > 0)
    near_red = floor & (W[..., 0] < -0.8) & (np.abs(W[..., 2]) < 0.8)
    far_from_red = floor & (W[..., 0] > -0.2) & (W[..., 0] < 0.2) & (W[..., 2] > 0.7)
    assert near_red.sum() > 200 and far_from_red.sum() > 100
    shift_lit = chroma_red(lit.color[..., :3][near_red]).mean() - chroma_red(lit.color[..., :3][far_from_red]).mean()
    shift_flat = chroma_red(flat.color[..., :3][near_red]).mean() - chroma_red(flat.color[..., :3][far_from_red]).mean()
    print(f"red shift of the floor next to the red wall: {shift_flat:.4f} without bounce, {shift_lit:.4f} with")
    assert abs(shift_flat) < 0.01  # the warm light tints all the floor alike: no shift without the bounce
    assert shift_lit > 0.03  # measurably red with it
    # the bounce itself is red next to the red wall
    b = lit.aovs["bounce"][1]
    assert chroma_red(b[near_red]).mean() > 0.5


def _corner_scene(tmp_path, direction) -> str:
    f = tmp_path / "corner.yaml"
    f.write_text(
        "camera: {position: [2.6, 2.2, 2.6], target: [0.0, 0.4, 0.0], fov: 50, near: 0.05, far: 30}\n"
        "ambient: [0.0, 0.0, 0.0]\n"
        f"lights: [{{type: directional, direction: {direction}, intensity: 3.0}}]\n"
        "materials: {white: {model: lambert, albedo: [0.8, 0.8, 0.8]}}\n"
        "objects:\n"
        "  - {shape: {type: box, size: [4, 0.1, 4]}, material: white, transform: {translate: [1.0, -0.05, 1.0]}}\n"
        "  - {shape: {type: box, size: [0.1, 2.5, 4]}, material: white, transform: {translate: [-1.05, 1.25, 1.0]}}\n"
    )
    return str(f)


@pytest.mark.parametrize("side, darker", [("open", "ssao"), ("blocked", "dssao")])
def test_directionality_against_ssao(tmp_path, side, darker) -> None:
    # the wall stands at x = -1; "open": light from +x (over the open floor), "blocked": from over the wall
    direction = "[-1.0, -1.0, 0.0]" if side == "open" else "[1.0, -0.55, 0.0]"
    scene = _corner_scene(tmp_path, direction)
    job, ss = render("ssao", scene, (320, 240), aovs=["P", "material"])
    _, ds = render("dssao", scene, (320, 240), ["dssao.bounce=0"], aovs=["P", "material"])
    W = world(job, ss)
    corner = (np.abs(W[..., 1]) < 1e-3) & (W[..., 0] > -1.0) & (W[..., 0] < -0.85) & (W[..., 2] > 0.3) & (W[..., 2] < 2.5)
    assert corner.sum() > 200
    l_ss = ss.color[..., :3][corner].mean()
    l_ds = ds.color[..., :3][corner].mean()
    print(f"light from the {side} side: corner luminance SSAO {l_ss:.4f}, DSSAO {l_ds:.4f}")
    if darker == "ssao":
        assert l_ss < 0.9 * l_ds
    else:
        assert l_ds < 0.9 * l_ss


@pytest.mark.parametrize("scene", ["corner", "cornell", "default", "pbr_spheres"])
@pytest.mark.parametrize("pipeline", ["dssao", "dssao_compute"])
def test_no_nan_or_inf_anywhere(scene, pipeline) -> None:
    _, out = render(pipeline, scene, (160, 120), aovs="all")
    assert np.isfinite(out.color).all()
    for name, (_, data) in out.aovs.items():
        assert np.isfinite(data).all(), name
    assert out.aovs["dssao_ao"][1].min() >= 0 and out.aovs["dssao_ao"][1].max() <= 1 + 1e-3
    assert out.aovs["bounce"][1].min() >= 0


def test_fragment_and_compute_agree() -> None:
    _, f = render("dssao", "cornell", (160, 160))
    job, c = render("dssao_compute", "cornell", (160, 160))
    assert job.plan.pass_named("dssao").kind == "compute"
    assert np.abs(f.color - c.color).max() <= 1e-3
    assert np.abs(f.aovs["bounce"][1] - c.aovs["bounce"][1]).max() <= 1e-3


def test_disabled_dssao_is_exactly_the_base_image(tmp_path) -> None:
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    assert run_cli("render", "pbr_prepass", "cornell", "-o", str(a), "--size", "96x96", "-q").exit_code == 0
    assert run_cli("render", "dssao", "cornell", "-o", str(b), "--size", "96x96", "--set", "dssao.enabled=false", "-q").exit_code == 0
    assert run_cli("compare", str(a), str(b), "--max-abs", "0").exit_code == 0


def test_shared_cornell_box_glTF_bleeds_red(tmp_path) -> None:
    from conftest import asset

    path = asset("CornellBox", "CornellBox.gltf")
    scene = tmp_path / "cb.yaml"
    scene.write_text(
        "camera: {position: [0.278, 0.273, 1.05], target: [0.278, 0.273, 0.0], fov: 40, near: 0.01, far: 5}\n"
        "ambient: [0.05, 0.05, 0.05]\n"
        "lights: [{type: point, position: [0.278, 0.5, 0.28], intensity: 0.4, radius: 3}]\n"
        f"objects:\n  - {{mesh: {path}}}\n"
    )
    job, out = render("dssao", str(scene), (256, 256), ["ssao.radius=0.1"])
    sd = job.scene
    red = next(i for i, m in enumerate(sd.materials) if m.albedo[0] > 0.5 and m.albedo[1] < 0.1)
    xs = [float((sd.meshes[o.mesh].positions @ o.model[:3, :3].T + o.model[:3, 3])[:, 0].mean())
          for o in sd.objects if o.material == red]
    W = world(job, out)
    floor_y = min(float((sd.meshes[o.mesh].positions @ o.model[:3, :3].T + o.model[:3, 3])[:, 1].min()) for o in sd.objects)
    near_red = (np.abs(W[..., 1] - floor_y) < 2e-3) & (np.abs(W[..., 0] - xs[0]) < 0.04)
    assert near_red.sum() > 50
    assert chroma_red(out.aovs["bounce"][1][near_red]).mean() > 0.3


def test_golden_dssao_cornell(tmp_path) -> None:
    assert_matches_golden("dssao_cornell", tmp_path, ["dssao", "cornell", "--size", "256x256", "--aov", "bounce"],
                          "R,G,B,A,bounce.R,bounce.G,bounce.B")
