"""The visibility-buffer path (pipelines/visibility.yaml, issue 22) against the raster G-buffer it replaces.

Both paths fill the same G-buffer targets; away from triangle edges they agree to rounding: the same
material id and albedo, depth within 1e-4 relative (the raster path interpolates z/w in fixed function,
the compute rasteriser in float edge functions), normals within 1e-3. At edges the compute rasteriser
follows the hardware's rules (visibility.edge_rule: bottom_left, vertices snapped to 1/256 pixel, exact
edge functions): measured at 96x72 on llvmpipe, no pixel differs on any of the six scenes (at 640x360:
at most 0.0009 %); with the float `inclusive` rule it was up to 0.42 % (cornell). On an H200 coverage and
material agree at every pixel too, but the raster path's interpolated depth and normals differ from the
compute path's beyond 1e-4 / 1e-3 on up to 1.95 % of the pixels at 96x72 (mirror; 0.17 % at 320x180), all
on edges: the bound is 2.5 % of the pixels, all on edges. No timings are asserted.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from rgraph.core.errors import RGraphError

SIZE = (96, 72)
AOVS = ["N", "Z", "albedo", "material", "roughness", "metallic"]
SCENES = ["default", "cornell", "many_objects_100", "pbr_spheres", "sunlit", "mirror"]
EDGE_BOUND = 0.025  # see the module docstring: 0 on llvmpipe, up to 1.95 % on an H200


@pytest.fixture(scope="module")
def renderer():
    from rgraph.renderer import Renderer

    with Renderer(size=SIZE) as r:
        yield r


def _edges(frame) -> np.ndarray:
    """Pixels next to a change of material id, a depth discontinuity or a crease (a normal turning by
    more than ~25 degrees, where two walls meet at one depth), 1-pixel dilated."""
    m = frame["material"][..., 0]
    zz = frame["Z"][..., 0]
    n = frame["N"]
    edge = np.zeros(m.shape, bool)
    for axis in (0, 1):
        dm = (np.diff(m, axis=axis) != 0) | (np.abs(np.diff(n, axis=axis)).max(axis=-1) > 0.4)
        dz = np.abs(np.diff(zz, axis=axis)) > 0.02 * np.maximum(zz[:-1, :] if axis == 0 else zz[:, :-1], 1e-3)
        d = dm | dz
        if axis == 0:
            edge[:-1, :] |= d
            edge[1:, :] |= d
        else:
            edge[:, :-1] |= d
            edge[:, 1:] |= d
    return edge


def _pair(renderer, scene: str, **settings):
    ras = renderer.render("pipelines/visibility.yaml", scene, aovs=AOVS, set={"gbuffer.path": "raster"})
    vis = renderer.render("pipelines/visibility.yaml", scene, aovs=AOVS, set=settings or None)
    return ras, vis


def _differing(ras, vis) -> np.ndarray:
    za, zb = ras["Z"][..., 0], vis["Z"][..., 0]
    bad = ras["material"][..., 0] != vis["material"][..., 0]
    bad |= np.abs(za - zb) > 1e-4 * np.maximum(za, 1e-3)
    bad |= np.abs(ras["albedo"] - vis["albedo"]).max(axis=-1) > 1.5 / 255
    bad |= np.abs(ras["N"] - vis["N"]).max(axis=-1) > 1e-3
    bad |= np.abs(ras["roughness"] - vis["roughness"])[..., 0] > 1e-3
    bad |= np.abs(ras["metallic"] - vis["metallic"])[..., 0] > 1.5 / 255
    return bad


@pytest.mark.parametrize("scene", SCENES)
def test_gbuffer_agrees_with_raster(renderer, scene):
    ras, vis = _pair(renderer, scene)
    names = [p.name for p in vis.plan.passes if not p.name.startswith("shadow_maps")]
    assert names[:5] == ["vis_raster", "vis_raster_tiles", "vis_ids", "vis_ids_tiles", "vis_resolve_compute"]
    assert {"gbuffer_lambert", "gbuffer_pbr"} & {p.name for p in ras.plan.passes}
    bad = _differing(ras, vis)
    edges = _edges(ras) | _edges(vis)
    assert not (bad & ~edges).any(), f"{int((bad & ~edges).sum())} differing pixels away from edges"
    assert bad.mean() <= EDGE_BOUND, f"{bad.mean():.4%} of the pixels differ at edges"
    # the lit image follows: the same composition on the same G-buffer (SSAO and SSR read neighbours,
    # so an edge pixel's difference reaches a few pixels inside)
    diff = np.abs(ras["color"] - vis["color"]).max(axis=-1)[~(edges | bad)]
    assert np.percentile(diff, 99.9) <= 5e-3 and diff.max() <= 0.1


@pytest.mark.parametrize("scene", ["default", "pbr_spheres", "cornell", "many_objects_100"])
def test_the_compute_resolve_is_the_fragment_resolve(renderer, scene):
    """The resolve as a compute pass (images, a linear-depth target, no gl_FragDepth: the form datacenter
    GPUs run ~30x cheaper) stores the very texels the fullscreen fragment pass writes: the lit image and
    the G-buffer AOVs bit for bit; and against the fragment resolve on a hardware depth (position_format
    depth), within fp rounding (measured max 0.03 on cornell's 16-bit colours, 0.002 elsewhere)."""
    comp = renderer.render("pipelines/visibility.yaml", scene, aovs=AOVS)
    frag = renderer.render("pipelines/visibility.yaml", scene, aovs=AOVS, set={"visibility.resolve": "fragment"})
    on_depth = renderer.render("pipelines/visibility.yaml", scene,
                               set={"visibility.resolve": "compute", "gbuffer.position_format": "depth"})
    assert "vis_resolve_compute" in {p.name for p in comp.plan.passes}
    assert "vis_resolve" in {p.name for p in frag.plan.passes} and "vis_resolve" in {p.name for p in on_depth.plan.passes}
    for k in ("color", *AOVS):
        assert np.array_equal(comp[k], frag[k]), k
    diff = np.abs(comp["color"] - on_depth["color"])[..., :3]
    assert np.all(np.isfinite(comp["color"])) and diff.max() <= 0.05 and (diff.max(-1) > 1e-2).mean() < 1e-3


def test_two_pass_and_auto_agree(renderer):
    auto = renderer.render("pipelines/visibility.yaml", "many_objects_100", aovs=["material", "Z"])
    two = renderer.render("pipelines/visibility.yaml", "many_objects_100", aovs=["material", "Z"],
                          set={"visibility.atomics": "two_pass"})
    assert np.array_equal(auto["material"], two["material"]) and np.array_equal(auto["Z"], two["Z"])


def test_tile_bins_overflow_still_complete(renderer):
    """Bins too small for the large triangles: they are rasterised per triangle instead, same image."""
    full = renderer.render("pipelines/visibility.yaml", "default", aovs=["material", "Z"])
    tiny = renderer.render("pipelines/visibility.yaml", "default", aovs=["material", "Z"],
                           set={"visibility.bin_capacity": 1024, "visibility.small_area": 1})
    assert np.array_equal(full["material"], tiny["material"])
    assert np.allclose(full["Z"], tiny["Z"], rtol=1e-6, atol=0)


def test_raster_path_is_full(renderer):
    """gbuffer.path=raster culls every visibility pass: the image is full.yaml's with the same position
    target (visibility's default is r32f: its compute resolve writes no hardware depth), bit for bit."""
    ras = renderer.render("pipelines/visibility.yaml", "pbr_spheres", aovs=["N", "material"], set={"gbuffer.path": "raster"})
    full = renderer.render("pipelines/full.yaml", "pbr_spheres", aovs=["N", "material"],
                           set={"gbuffer.position_format": "r32f"})
    assert not any(p.name.startswith("vis_") for p in ras.plan.passes)
    for k in ("color", "N", "material"):
        assert np.array_equal(ras[k], full[k])


def test_empty_scene_is_background(renderer):
    scene = {"camera": {"position": [0, 0, 5], "target": [0, 0, 0]}, "objects": []}
    vis = renderer.render("pipelines/visibility.yaml", scene, aovs=["material"])
    assert not vis["material"].any()


def test_forced_int64_without_the_extension_is_one_line(renderer):
    ctx = renderer.ctx if hasattr(renderer, "ctx") else None
    from rgraph.gl.context import gl_context
    from rgraph.gl.scene_blocks import atomic_int64

    if atomic_int64(ctx or gl_context()):
        pytest.skip("this device has 64-bit atomics")
    with pytest.raises(RGraphError) as exc:
        renderer.render("pipelines/visibility.yaml", "default", set={"visibility.atomics": "int64"})
    text = str(exc.value)
    assert "vis_raster.comp" in text and "Traceback" not in text


def test_scene_blocks_tables():
    """SceneDraws and SceneTriangles as the contract describes them."""
    from rgraph.gl.scene_blocks import draw_tables
    from rgraph.scene.load import load_scene

    class Geo:  # what draw_tables reads of SceneGeometry
        pass

    sd = load_scene("scenes/default.yaml")
    geo: Any = Geo()
    geo.scene = sd
    first, base, count, ni, nv = [], [], [], 0, 0
    for m in sd.meshes:
        first.append(ni)
        base.append(nv)
        count.append(m.indices.size)
        ni += m.indices.size
        nv += len(m.positions)
    geo.mesh_first, geo.mesh_base, geo.mesh_count = first, base, count
    draws, tris = draw_tables(geo)  # type: ignore[arg-type]
    assert draws[0, 0] == sd.triangle_count == len(tris) and draws[0, 1] == len(sd.objects)
    for oi, o in enumerate(sd.objects):
        row = draws[1 + oi]
        assert (row[0], row[1] * 3, row[2]) == (first[o.mesh], count[o.mesh], base[o.mesh])
        assert (tris[row[3]: row[3] + row[1]] == oi).all()


@pytest.mark.parametrize("settings", [{}, {"visibility.atomics": "two_pass"},
                                      {"visibility.bin_capacity": 1024, "visibility.small_area": 1},
                                      {"visibility.resolve": "fragment"}],
                         ids=["auto", "two_pass", "bins_overflow", "fragment_resolve"])
def test_the_carried_buffer_starts_every_frame_empty(renderer, settings):
    """No clear pass with the compute resolve: the buffer starts zeroed and each resolve leaves it empty
    for the next frame. Frames seen from nearer, then one from farther back (every stale key would be
    nearer than the new surfaces and win), give the image a fresh executor renders from there; and
    after a frame the buffer and the bins' count are zero again (the fragment resolve keeps its clear)."""
    job = renderer.prepare("pipelines/visibility.yaml", "default", aovs=["material", "Z"], set=settings)
    cam = job.scene.camera
    near = cam.model_copy(update={"position": tuple(0.5 * p for p in cam.position)})
    renderer.run(job, frames=3, camera=near)
    again = renderer.run(job, frames=1)
    from rgraph.renderer import Renderer

    with Renderer(size=SIZE) as other:  # a new executor (the same renderer would reuse this job's)
        fresh = other.render("pipelines/visibility.yaml", "default", aovs=["material", "Z"], set=settings)
    assert (fresh["material"][..., 0] > 0).mean() > 0.3
    assert np.array_equal(again["material"], fresh["material"]) and np.array_equal(again["Z"], fresh["Z"])
    names = {p.name for p in job.plan.passes}
    ex = renderer.executor(job)
    if settings.get("visibility.resolve") == "fragment":
        assert "vis_clear" in names
        return
    from rgraph.compiler.explain import plan_dict, plan_text

    [row] = [ln for ln in plan_text(job.plan).splitlines() if ln.strip().startswith("vis ")]
    assert plan_dict(job.plan)["resources"]["vis"]["carried"] and ", carried" in row
    assert "vis_clear" not in names and "shader_storage" in next(p for p in job.plan.passes if p.name == "vis_raster").barriers  # last frame's resolve wrote it
    assert not ex.read_buffer("vis").any() and not ex.read_buffer("vis_bins")[:4].any()
