"""Textured scenes on the visibility path: the scene's material images as one texture array the compute
resolve samples with derivatives from the triangle (lib/vis_material.glsl), instead of falling back to the
raster G-buffer passes. Both paths are measured against the truth, an 8x8 supersampled raster G-buffer box-
filtered down: the visibility path's textured G-buffer is as close to it as the raster path's (measured at
160x90 on llvmpipe, mean error from the truth, visibility / raster: albedo 0.0096 / 0.0126, roughness 0.0033 /
0.0033, metallic 0.0038 / 0.0030, normal 0.0124 / 0.0115; the raster draws sample with 8x anisotropy, the
array trilinearly: llvmpipe's anisotropic textureGrad was 2x further from the truth)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from rgraph.renderer import Renderer
from rgraph.scene.material_layers import layer_pixels, material_layers, srgb_to_linear

SIZE = (160, 90)
AOVS = ["N", "albedo", "material", "roughness", "metallic", "Z"]


def _textured_scene(folder: Path) -> Path:
    """Checkerboard base colour, a bumpy normal map, a metallic-roughness ramp and step, occlusion and
    emission, on a floor, a sphere and a box; one untextured object."""
    n = 64
    y, x = np.mgrid[0:n, 0:n]
    one = np.full((n, n), 255)
    chk = (x // 8 + y // 8) % 2
    a, b = 2 * np.pi * x / 16, 2 * np.pi * y / 16
    nx, ny = 0.5 * np.cos(a), 0.5 * np.cos(b)
    nz = np.sqrt(np.maximum(0.0, 1 - nx**2 - ny**2))
    images = {"base.png": [120 + 100 * chk, 60 + 150 * (1 - chk), 90 + 0 * x, one],
              "normal.png": [(nx * 0.5 + 0.5) * 255, (ny * 0.5 + 0.5) * 255, (nz * 0.5 + 0.5) * 255, one],
              "mr.png": [0 * x, 60 + 150 * x / n, 255 * (y > n // 2), one],
              "occ.png": [200 + 50 * chk] * 3 + [one], "em.png": [255 * ((x // 16) % 2), 0 * x, 0 * x, one]}
    for name, channels in images.items():
        Image.fromarray(np.stack(channels, -1).astype(np.uint8)).save(folder / name)
    scene = folder / "scene.yaml"
    scene.write_text("""camera: {position: [0.0, 2.2, 4.5], target: [0.0, 0.4, 0.0], fov: 50}
lights:
  - {type: directional, direction: [-0.4, -1.0, -0.3], intensity: 2.5}
  - {type: point, position: [1.5, 2.0, 1.5], color: [1, 0.9, 0.8], intensity: 6}
materials:
  all: {model: pbr, albedo: [1, 1, 1], roughness: 1.0, metallic: 1.0, emissive: [0.5, 0.5, 0.5],
        textures: {base_color: base.png, normal: normal.png, metallic_roughness: mr.png, occlusion: occ.png, emissive: em.png}}
  floor: {model: pbr, albedo: [1, 1, 1], roughness: 0.8, textures: {base_color: base.png}}
  plain: {model: pbr, albedo: [0.7, 0.7, 0.7], roughness: 0.4}
objects:
  - {shape: {type: plane, size: [6, 6]}, material: floor}
  - {shape: {type: sphere, radius: 0.6}, material: all, transform: {translate: [-0.8, 0.6, 0]}}
  - {shape: {type: box, size: [0.8, 0.8, 0.8]}, material: all, transform: {translate: [0.9, 0.4, 0.2], rotate: [0, 30, 0]}}
  - {shape: {type: box, size: [0.4, 1.2, 0.4]}, material: plain, transform: {translate: [0, 0.6, -1.2]}}
""")
    return scene


@pytest.fixture(scope="module")
def scene(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _textured_scene(tmp_path_factory.mktemp("textured"))


@pytest.fixture(scope="module")
def renderer():
    with Renderer(size=SIZE) as r:
        yield r


def test_a_textured_scene_takes_the_visibility_path(renderer, scene) -> None:
    plan = renderer.prepare("visibility", str(scene)).plan
    names = [p.name for p in plan.passes]
    assert "vis_resolve_compute" in names and not {"gbuffer_pbr", "gbuffer_lambert", "depth_prepass"} & set(names)
    arr = plan.resources["material_textures"]
    assert (arr.dimension, arr.layers, arr.texture_size, arr.mips) == ("2d_array", 6, (64, 64), 7)  # base.png read twice
    plain = renderer.prepare("visibility", "default").plan
    assert "material_textures" in plain.unallocated and "material_layers" in plain.unallocated
    resolve = plain.pass_named("vis_resolve_compute")
    assert {"u_material_textures", "MaterialLayers"} <= set(resolve.unbound)


def _down(a: np.ndarray, k: int) -> np.ndarray:
    h, w, c = a.shape
    out: np.ndarray = a.reshape(h // k, k, w // k, k, c).mean(axis=(1, 3))
    return out


def test_the_textured_gbuffer_is_as_close_to_the_truth_as_the_raster_one(renderer, scene) -> None:
    k = 8
    big = renderer.render("visibility", str(scene), size=(SIZE[0] * k, SIZE[1] * k), aovs=AOVS, set={"gbuffer.path": "raster"})
    ras = renderer.render("visibility", str(scene), aovs=AOVS, set={"gbuffer.path": "raster"})
    vis = renderer.render("visibility", str(scene), aovs=AOVS)
    inside = (ras["material"][..., 0] > 0) & (vis["material"][..., 0] > 0)
    for aov in ("albedo", "roughness", "metallic", "N"):
        truth = _down(big[aov], k)
        e_ras = float(np.abs(ras[aov] - truth).max(-1)[inside].mean())
        e_vis = float(np.abs(vis[aov] - truth).max(-1)[inside].mean())
        print(f"{aov}: visibility {e_vis:.5f}, raster {e_ras:.5f} from the truth")
        assert e_vis <= 1.4 * e_ras + 1e-3, (aov, e_vis, e_ras)  # H200: albedo 0.0094 vs 0.0070 (anisotropic raster)
    assert float(np.abs(vis["albedo"] - ras["albedo"]).max(-1)[inside].mean()) < 0.02  # anisotropic vs trilinear: 0.013
    assert np.all(np.isfinite(vis["color"]))


def test_the_texture_array_holds_each_image_once_decoded_and_resampled(renderer, scene) -> None:
    sd = renderer.scene(str(scene))
    found = material_layers(sd.objects, sd.materials)
    assert len(found.images) == 6 and found.srgb == [True, True, False, False, False, True]
    assert found.table[0].tolist() == [0, -1, -1, -1, -1, -1, -1, -1]  # the floor: its base colour alone
    assert found.table[1, :5].tolist() == [1, 2, 3, 4, 5] and found.table[3, 0] == -1
    img = np.zeros((4, 4, 4), np.uint8)
    img[:, :2] = 255
    half = layer_pixels(img, True, 2)  # box-filtered down in linear light
    np.testing.assert_allclose(half[..., 0], [[1.0, 0.0], [1.0, 0.0]], atol=1e-6)
    np.testing.assert_allclose(layer_pixels(np.full((2, 2, 4), 128, np.uint8), True, 2)[0, 0, 0],
                               srgb_to_linear(np.array(128 / 255)), atol=1e-6)
    assert abs(float(srgb_to_linear(np.array(0.5))) - 0.21404) < 1e-4


@pytest.mark.assets
def test_the_damaged_helmet_takes_the_visibility_path_too(renderer, tmp_path) -> None:
    """The glTF asset's five texture slots (2048^2 each) through the array: the same G-buffer as its raster
    draws within filtering (measured at 128x128, mean difference over the helmet: albedo 0.011, metallic 0.013,
    roughness 0.010, normal 0.007; the raster draws filter anisotropically, the array trilinearly)."""
    from conftest import asset

    path = asset("DamagedHelmet", "glTF", "DamagedHelmet.gltf")
    scene = tmp_path / "helmet.yaml"
    scene.write_text("camera: {position: [0, 0, 3.2], target: [0, 0, 0], fov: 40}\n"
                     "lights: [{type: directional, direction: [0, 0, -1], intensity: 3.0}]\n"
                     f"objects:\n  - {{mesh: {path}}}\n")
    vis = renderer.render("visibility", str(scene), size=(128, 128), aovs=AOVS)
    ras = renderer.render("visibility", str(scene), size=(128, 128), aovs=AOVS, set={"gbuffer.path": "raster"})
    assert "vis_resolve_compute" in {p.name for p in vis.plan.passes}
    assert vis.plan.resources["material_textures"].layers == 5
    inside = (ras["material"][..., 0] > 0) & (vis["material"][..., 0] > 0)
    assert inside.mean() > 0.3
    for aov in ("albedo", "metallic", "roughness", "N"):
        diff = float(np.abs(vis[aov] - ras[aov]).max(-1)[inside].mean())
        print(f"{aov}: mean difference {diff:.4f}")
        assert diff < 0.02, aov


@pytest.mark.parametrize("scene", ["sunlit", "sky_spheres", "corner"])
def test_the_aov_passes_in_compute_store_what_the_fragment_ones_write(renderer, scene) -> None:
    """`full` (and `visibility`) take the AOV helpers as compute passes (fragments/aov_compute.yaml): the
    same functions (shaders/lib/aov_*.glsl), stored with image stores; the AOVs are the fragment passes',
    bit for bit."""
    import rgraph

    aovs = {"sunlit": ["P", "Z", "ao", "ao_raw", "shadow"], "sky_spheres": ["P", "irradiance", "shadow"],
            "corner": ["P", "Z", "ao", "ao_raw"]}[scene]
    from conftest import ROOT

    def dump(name: str) -> dict:
        return rgraph.load_pipeline(name).model.model_dump(mode="json", exclude_unset=True)

    model = dump("full")  # with each AOV pass as the pipeline that declares it has it: a fullscreen pass
    for name, source in (("aov_position", "deferred"), ("aov_ao", "ssao"), ("aov_ao_raw", "ssao"),
                         ("aov_shadow", "shadows"), ("aov_irradiance", "ibl")):
        model["passes"][name] = dump(source)["passes"][name]

    fragment = renderer.render(renderer.pipeline(model, base_dir=ROOT / "pipelines"), scene, aovs=aovs)
    compute = renderer.render("full", scene, aovs=aovs)
    kinds = {p.name: p.kind for p in compute.plan.passes if p.name.startswith("aov_")}
    assert kinds and set(kinds.values()) == {"compute"}, kinds
    assert {p.kind for p in fragment.plan.passes if p.name.startswith("aov_")} == {"fullscreen"}
    for a in aovs:
        assert np.array_equal(compute[a], fragment[a]), a


def test_more_images_than_an_array_holds_is_a_located_error_before_rendering(renderer, tmp_path) -> None:
    """2049 distinct images passed plan and lint, then the driver refused the array at allocation
    (GL_INVALID_VALUE, after seconds): the plan says so, with what to do."""
    import rgraph

    Image.fromarray(np.full((1, 1, 4), 200, np.uint8)).save(tmp_path / "t.png")
    n = 2049
    mats = "".join(f"  m{i}: {{model: pbr, textures: {{base_color: t.png}}}}\n" for i in range(n))
    objs = "".join(f"  - {{shape: {{type: box, size: [0.1, 0.1, 0.1]}}, material: m{i}}}\n" for i in range(n))
    (tmp_path / "s.yaml").write_text(f"materials:\n{mats}objects:\n{objs}")
    with pytest.raises(rgraph.PipelineError) as e:
        renderer.prepare("visibility", str(tmp_path / "s.yaml"))
    d = e.value.diagnostics[0]
    assert d.rule == "scene-limit" and "2049 distinct material images" in d.message and "gbuffer.path=raster" in d.message
    assert renderer.prepare("visibility", str(tmp_path / "s.yaml"), set={"gbuffer.path": "raster"}).plan
