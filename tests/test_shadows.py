"""Shadow maps (pipelines/shadows.yaml, fragments/shadows.yaml, in full.yaml too) against ray-traced
visibility, and the promise that a scene without shadow-casting lights gets exactly today's image."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import ROOT, run_cli

from rgraph.renderer import Renderer
from rgraph.studies.raytrace import RayScene
from rgraph.studies.shadow_oracle import pixels, ray_traced_visibility, shadow_errors

pytest.importorskip("embreex")
AOVS = ["P", "N", "albedo", "shadow"]


def _sunlit(**lights: dict) -> dict:
    """The built-in sunlit scene with some light settings replaced (by light name)."""
    s = yaml.safe_load((ROOT / "scenes" / "sunlit.yaml").read_text())
    for li in s["lights"]:
        li.update(lights.get(li["name"], {}))
    return s


def _measure(pipeline: str, scene: dict | str, size=(320, 180), light: int = -1, **settings):
    """(frame, errors over every geometry pixel, errors away from the light's terminator, |N.L| > 0.15)."""
    with Renderer(size=size) as r:
        sd = r.scene(scene, base_dir=ROOT / "scenes")
        frame = r.render(pipeline, sd, aovs=AOVS, set={"shadow.aov_light": light, **settings})
    index = light if light >= 0 else next(i for i, l in enumerate(sd.lights) if l.shadow is not None)
    geo, P, N, albedo, vis = pixels(frame)
    truth = ray_traced_visibility(sd, index, P, N)
    rays = RayScene(sd)
    li = sd.lights[index]
    if li.kind == "directional":
        L = -(rays.view[:3, :3] @ np.asarray(li.direction))
        cos = N @ (L / np.linalg.norm(L))
    else:
        d = (rays.view @ np.array([*li.position, 1.0]))[:3] - P
        cos = (N * d).sum(1) / np.linalg.norm(d, axis=1)
    away = np.abs(cos) > 0.15
    return (frame, shadow_errors(sd, index, P, N, albedo, vis, truth),
            shadow_errors(sd, index, P[away], N[away], albedo[away], vis[away], truth[away]))


@pytest.mark.parametrize("pipeline", ["shadows", "full"])
def test_directional_shadow_matches_ray_tracing(pipeline: str) -> None:
    """The sun's shadow map against one Embree ray per pixel. Measured at 320x180: 1.06% of the pixels
    differ, over half of them where the sun grazes a tessellated curve (the shading normal faces the sun
    while the facets shadow each other: the ray sees that, the biased map does not); 0.45% elsewhere
    (PCF-softened edges, contact gaps of a texel)."""
    frame, e, away = _measure(pipeline, "sunlit")
    assert 0.05 < e["shadowed"] < 0.6, e  # there are shadows to get right
    assert e["mismatch"] < 0.015 and away["mismatch"] < 0.006, (e, away)
    assert e["radiance_mae"] < 0.02 * e["radiance_mean"], e
    assert np.all(np.isfinite(frame["color"]))


def test_point_light_cube_shadow_matches_ray_tracing() -> None:
    """A point light's shadow as one cube of the depth cube array, six faces rendered into its layer-faces
    and looked up by direction (samplerCubeArrayShadow); the atlas is not allocated."""
    scene = _sunlit(sun={"shadow": False}, fill={"shadow": {"resolution": 512, "pcf": 3},
                                                 "position": [1.5, 2.0, 1.0], "intensity": 6.0})
    with Renderer(size=(64, 64)) as r:
        plan = r.prepare("shadows", r.scene(scene, base_dir=ROOT / "scenes")).plan
    assert plan.light_views == [(1, f) for f in range(6)]
    cubes = plan.resources["shadow_cubes"]
    assert (cubes.dimension, cubes.size, cubes.layers) == ("cube_array", (512, 512), 6)
    assert "shadow_atlas" in plan.unallocated
    assert {c.name for c in plan.culled} >= {"shadow_maps"}
    frame, e, away = _measure("shadows", scene)
    assert 0.03 < e["shadowed"] < 0.7, e
    assert e["mismatch"] < 0.02 and away["mismatch"] < 0.01, (e, away)


def test_both_lights_cast_each_into_its_own_slots() -> None:
    scene = _sunlit(fill={"shadow": True, "position": [1.5, 2.0, 1.0]})
    sun = _measure("shadows", scene, light=0)[2]
    fill = _measure("shadows", scene, light=1)[2]
    assert sun["mismatch"] < 0.006 and fill["mismatch"] < 0.01, (sun, fill)


def test_no_shadow_casting_light_is_exactly_pbr_and_allocates_nothing(tmp_path) -> None:
    with Renderer(size=(160, 90)) as r:
        plain = r.render("pbr", "mirror")
        shadowed = r.render("shadows", "mirror")
        plan = shadowed.plan
    plain.save_exr(tmp_path / "a.exr")
    shadowed.save_exr(tmp_path / "b.exr")
    assert run_cli("compare", str(tmp_path / "a.exr"), str(tmp_path / "b.exr")).exit_code == 0  # compare's defaults
    assert np.array_equal(plain["color"], shadowed["color"])
    for tex in ("shadow_atlas", "shadow_cubes"):
        assert tex in plan.unallocated and tex not in {n for s in plan.slots for n in s.resources}
    culled = {c.name: c.reason for c in plan.culled}
    assert "is 0 for this scene" in culled["shadow_maps"] and "is 0 for this scene" in culled["point_shadow_maps"]
    res = run_cli("plan", "shadows", "--scene", "mirror")
    assert "shadow_maps: repeat count '${scene.shadow_atlas_views}' is 0 for this scene" in res.stdout


def test_shadows_do_not_break_at_grazing_sun() -> None:
    """A sun 1° above the horizon: long shadows, no NaN/Inf, nothing above the unshadowed image."""
    scene = _sunlit(sun={"direction": [0.75, -0.0175, -0.4]})
    with Renderer(size=(160, 90)) as r:
        sd = r.scene(scene, base_dir=ROOT / "scenes")
        lit = r.render("shadows", sd, aovs=["shadow"])
        unlit = r.render("pbr", sd)
    assert np.all(np.isfinite(lit["color"])) and np.all(np.isfinite(lit["shadow"]))
    assert np.all(lit["color"][..., :3] <= unlit["color"][..., :3] + 1e-3)


@pytest.mark.parametrize("light", [0, 1, 2])
def test_shadowed_default_scene_agrees_on_99_percent(light: int) -> None:
    """The built-in default scene with one of its point lights casting shadows (six cube faces), default
    settings: the lit/shadowed state of >= 99% of the geometry pixels agrees with one ray per pixel
    (measured 99.1 / 99.3 / 99.25%; away from the light's terminator 99.8 / 99.9 / 99.7% — the rest are
    the faceted spheres' terminators, where the ray sees the facets shadow each other)."""
    scene = yaml.safe_load((ROOT / "scenes" / "default.yaml").read_text())
    scene["lights"][light]["shadow"] = True
    _, e, away = _measure("shadows", scene, light=light)
    assert e["mismatch"] <= 0.01 and away["mismatch"] < 0.005, (e, away)


def _long_view(cascades: int) -> dict:
    """A ground 80 units deep seen from near it, posts near and far: one map spreads its texels thin."""
    objs = [{"name": "ground", "shape": {"type": "box", "size": [80, 0.1, 80]}, "material": "m",
             "transform": {"translate": [0, -0.05, -30]}}]
    for i, z in enumerate([2, -2, -8, -20, -40]):
        for x in (-1.5, 1.5):
            objs.append({"shape": {"type": "box", "size": [0.3, 1.0 + 0.3 * i, 0.3]}, "material": "m",
                         "transform": {"translate": [x + 0.3 * i, 0.5 + 0.15 * i, z]}})
    return {"camera": {"position": [0, 1.6, 6], "target": [0, 0.8, 0], "fov": 50, "near": 0.1, "far": 120},
            "materials": {"m": {"model": "lambert", "albedo": [0.7, 0.7, 0.7]}},
            "lights": [{"name": "sun", "type": "directional", "direction": [0.6, -0.5, -0.3], "intensity": 3,
                        "shadow": {"resolution": 512, "cascades": cascades}}],
            "objects": objs}


def test_cascades_fit_the_view_and_beat_one_map() -> None:
    """2-4 cascades (practical split scheme) against one scene-wide map of the same resolution, on a long
    view: the pixels whose state differs from the ray-traced truth fall from 1.79% to 0.32 / 0.22 / 0.20%
    (measured, 320x180, 512 texels a map)."""
    with Renderer(size=(64, 36)) as r:
        plan = r.prepare("shadows", r.scene(_long_view(3))).plan
    assert plan.light_views == [(0, 0), (0, 1), (0, 2)] and plan.resources["shadow_atlas"].size == (3 * 512, 512)
    one = _measure("shadows", _long_view(1))[1]["mismatch"]
    three = _measure("shadows", _long_view(3))[1]["mismatch"]
    assert one > 0.01 and three < 0.005 and three < one / 3, (one, three)


def test_one_far_tall_object_leaves_the_cascades_fitted_to_the_view() -> None:
    """A 1e5-tall box 100 units off screen made each cascade's margin 1 % of the scene's size (hundreds of
    units): every cascade as coarse as one scene-wide map, every shadow gone (mismatch 2.78 %, as one map).
    The margin is 1 % of the slice's own size now: 0.32 % (measured, 3 cascades)."""
    spiked = _long_view(3)
    spiked["objects"].append({"shape": {"type": "box", "size": [1, 100000, 1]}, "material": "m",
                              "transform": {"translate": [100, 0, 0]}})
    assert _measure("shadows", spiked)[1]["mismatch"] < 0.005


def test_cascades_are_for_directional_lights_only(tmp_path) -> None:
    (tmp_path / "s.yaml").write_text(yaml.safe_dump({"lights": [{"type": "point", "position": [0, 1, 0],
                                                                  "shadow": {"cascades": 2}}]}))
    res = run_cli("plan", "shadows", "--scene", str(tmp_path / "s.yaml"))
    assert res.exit_code == 2 and "cascades are for directional lights" in res.stderr


def test_too_many_shadow_views_names_the_scene_lights_that_ask_for_them(tmp_path) -> None:
    """Five shadowed point lights are 30 shadow views, more than the Frame block's 24: the error was at
    the shadow pass, and said nothing of the scene's lights, which are the mistake; now it is at the
    shadow: of the first light past the limit (the fifth), and says why."""
    lights = ",".join(f"{{type: point, position: [{i}, 2, 0], intensity: 5, shadow: true}}" for i in range(5))
    (tmp_path / "s.yaml").write_text(f"lights: [{lights}]\nmaterials: {{m: {{model: lambert}}}}\n"
                                     "objects:\n  - {shape: {type: plane, size: [8, 8]}, material: m}\n"
                                     "  - {shape: {type: box}, material: m, transform: {translate: [0, 0.5, 0]}}\n")
    res = run_cli("render", "shadows", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith("[light-views]"), lines
    assert "5 shadow-casting light(s) (30 shadow views; a point light takes 6)" in lines[0]
    text = (tmp_path / "s.yaml").read_text()
    col = [i for i in range(len(text)) if text.startswith("shadow: true", i)][4] + len("shadow: ") + 1
    assert lines[0].startswith(f"{tmp_path / 's.yaml'}:1:{col}: error: "), lines


def test_an_atlas_too_large_is_one_line_naming_the_scene_numbers_that_made_it(tmp_path) -> None:
    """Eight 8192-texel directional maps (two 4-cascade suns; a point light's faces go to the cube array)
    need a 32768x16384 atlas: that was one bad-size line and then one bad-viewport line per shadow map,
    none of them saying which scene numbers had made the size."""
    (tmp_path / "s.yaml").write_text(
        "lights:\n  - {type: directional, direction: [0, -1, 0.3], shadow: {resolution: 8192, cascades: 4}}\n"
        "  - {type: directional, direction: [0.2, -1, 0.3], shadow: {resolution: 8192, cascades: 4}}\n"
        "  - {type: point, position: [0, 2.5, 0], shadow: {resolution: 8192}}\n"
        "objects: [{shape: {type: plane, size: [10, 10]}, material: {model: lambert}}]\n")
    res = run_cli("render", "shadows", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith("[bad-size]"), lines
    assert "texture size 32768x16384 is outside 1..16384 (shadow.resolution = 0, scene.shadow_resolution = 8192, " \
           "scene.shadow_atlas_views = 8, shadow.columns = 4)" in lines[0]
    assert not (tmp_path / "o.exr").exists()


@pytest.mark.parametrize("light", [
    {"name": "sun", "type": "directional", "direction": [0.6, -0.5, -0.3], "intensity": 3},
    {"name": "bulb", "type": "point", "position": [1.0, 1.5, 0.5], "intensity": 6, "radius": 30},
])
@pytest.mark.parametrize("pcf", [1, 3, 5, 7, 9])
def test_open_ground_is_fully_lit_at_every_pcf_size(light: dict, pcf: int) -> None:
    """Nothing casts on an open plane: its visibility is 1 everywhere, whatever the kernel. One reference
    depth for every tap made the tilted receiver rise above it at a wide kernel's edge (PCF 9: 0.974 mean
    on a sun-lit ground, 0.818 under a point light); each tap now compares with the receiver's plane
    where its own ray meets it."""
    scene = {"camera": {"position": [0, 3, 8], "target": [0, 0, 0], "fov": 50},
             "materials": {"m": {"model": "lambert", "albedo": [0.7, 0.7, 0.7]}},
             "lights": [{**light, "shadow": {"resolution": 1024 if light["type"] == "directional" else 512, "pcf": pcf}}],
             "objects": [{"shape": {"type": "plane", "size": [20, 20]}, "material": "m"}]}
    with Renderer(size=(160, 90)) as r:
        f = r.render("shadows", scene, aovs=["shadow", "material"])
    v = f["shadow"][..., 0][f["material"][..., 0] > 0]
    assert v.size > 5000 and float(v.min()) >= 0.999, (float(v.mean()), float(v.min()))
