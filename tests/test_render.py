"""The GL executor and the base deferred pipeline, on llvmpipe: numbers against float64 references."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import reference as ref
from conftest import assert_matches_golden, asset, render_job, run_cli

from rgraph.gl.context import live_object_count
from rgraph.images.exr import read_exr
from rgraph.renderer import prepare

SIZE = (320, 180)


def render(pipeline="deferred", scene="default", size=SIZE, overrides=(), aovs=()):
    return render_job(pipeline, scene, size, overrides, aovs)




def test_lambert_composition_matches_float64_reference() -> None:
    job, out = render(overrides=["hdr_format=rgba32f"], aovs=["P", "N", "albedo", "material"])
    mat = out.aovs["material"][1][..., 0]
    ys, xs = np.nonzero(mat == 1)
    assert len(ys) > 10000
    pick = np.random.default_rng(7).choice(len(ys), 400, replace=False)
    ys, xs = ys[pick], xs[pick]
    P = out.aovs["P"][1][ys, xs].astype(np.float64)
    N = out.aovs["N"][1][ys, xs].astype(np.float64)
    A = out.aovs["albedo"][1][ys, xs].astype(np.float64)
    want = ref.lambert(job.scene, P, N, A)
    got = out.color[ys, xs, :3].astype(np.float64)
    rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-6)
    assert rel.max() < 1e-4, (rel.max(), got[rel.argmax() // 3], want[rel.argmax() // 3])
    assert np.all(out.color[ys, xs, 3] == 1.0)


def test_gbuffer_normals_are_unit_and_depth_grows_away_from_camera() -> None:
    job, out = render(aovs=["P", "Z", "N", "material"])
    mat = out.aovs["material"][1][..., 0]
    geo = mat > 0
    n = np.linalg.norm(out.aovs["N"][1][geo], axis=1)
    assert np.abs(n - 1).max() < 2e-3  # rgba16f normals
    Z = out.aovs["Z"][1][..., 0]
    P = out.aovs["P"][1]
    assert np.allclose(Z[geo], -P[..., 2][geo], rtol=1e-6)
    assert Z[geo].min() > job.scene.camera.near and Z[geo].max() < job.scene.camera.far
    assert np.all(Z[~geo] == 0) and np.all(mat[~geo] == 0)
    # the floor recedes towards the top of the image: depth grows row by row up the left edge
    col = 4
    rows = [y for y in range(SIZE[1]) if mat[y, col] == 1]
    z = Z[rows, col]
    assert len(rows) > 30 and np.all(np.diff(z) < 0)  # row 0 is the top: depth falls as y grows
    # and row 0 is the top: the topmost geometry pixel is higher in view space than the lowest one
    ys = np.nonzero(geo)[0]
    assert P[ys.min(), np.nonzero(geo[ys.min()])[0][0], 1] > P[ys.max(), np.nonzero(geo[ys.max()])[0][0], 1]


def test_golden_deferred_default(tmp_path) -> None:
    assert_matches_golden("deferred_default", tmp_path, ["deferred", "default", "--size", "320x180"], "R,G,B,A")


def test_exr_has_named_channels_and_metadata(tmp_path) -> None:
    out = tmp_path / "x.exr"
    res = run_cli("render", "deferred", "default", "-o", str(out), "--size", "64x36", "--aov", "N", "--aov", "Z",
                  "--aov", "material", "--png", str(tmp_path / "x.png"))
    assert res.exit_code == 0, res.stderr
    img = read_exr(out)
    assert img.channels[:4] == ["R", "G", "B", "A"]  # OpenEXR stores the rest sorted by name
    assert sorted(img.channels) == sorted(["R", "G", "B", "A", "N.X", "N.Y", "N.Z", "Z", "material"])
    assert img.metadata["pipeline"] == "pipelines/deferred.yaml" and img.metadata["size"] == "64x36"
    assert (tmp_path / "x.png").stat().st_size > 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.exr", "x.png"]  # no temp files left


def test_contact_sheet_with_all_aovs(tmp_path) -> None:
    from PIL import Image

    res = run_cli("render", "deferred", "default", "-o", str(tmp_path / "a.exr"), "--size", "96x54",
                  "--aov", "all", "--png", str(tmp_path / "a.png"))
    assert res.exit_code == 0, res.stderr
    img = Image.open(tmp_path / "a.png")
    assert img.width == 3 * 96 and img.height > 3 * 54  # 7 tiles in 3 columns, with labels


def test_fifty_renders_leak_no_gl_objects() -> None:
    from rgraph.gl.context import gl_context, raw_gl

    gl_context()
    names: list[tuple[str, int]] = []
    job = prepare("deferred", "default", (64, 36))
    for _ in range(50):
        with job.executor() as ex:
            ex.run_frame()
            ex.outputs()
            names += [("tex", t.glo) for t in ex.textures.values()] + [("buf", b.glo) for b in ex.buffers.values()]
            assert live_object_count() > 0
        assert live_object_count() == 0
    gl = raw_gl()

    gl.glIsBuffer.argtypes = [__import__("ctypes").c_uint]
    gl.glIsBuffer.restype = __import__("ctypes").c_ubyte
    alive = [(k, n) for k, n in set(names) if (gl.glIsTexture(n) if k == "tex" else gl.glIsBuffer(n))]
    assert alive == []


@pytest.mark.parametrize("scene_text, needle", [
    ("objects:\n  - {mesh: missing.glb}\n", "mesh file not found"),
    ("objects:\n  - {mesh: broken.gltf}\n", "cannot load mesh broken.gltf"),
    ("materials: {m: {model: lambert}}\nobjects:\n  - {shape: {type: box}, material: m, transform: {translate: [.nan, 0, 0]}}\n",
     "non-finite number nan"),
    ("camera: {fov: 400}\n", "scene.yaml:1:15: error: 'fov' must be < 179, got 400 [invalid-value]"),
    ("lights:\n  - {type: point, position: [1, 2, 3], color: [1, -0.5, 1]}\n", "scene.yaml:2:47: error: a colour or "
     "radiance cannot be negative, got [1.0, -0.5, 1.0] [invalid-value]"),
    ("environment: {sky: {ground: [0.2, 0.2, -1]}}\n", "scene.yaml:1:29: error: a colour or radiance cannot be negative"),
    ("materials: {m: {model: pbr, emissive: [0, -2, 0]}}\n", "cannot be negative"),
    ("materials: {m: {model: pbr, roughness: 5}}\n", "scene.yaml:1:40: error: material 'm': roughness must be in [0, 1], got 5.0"),
    ("objects:\n  - shape: {type: sphere}\n    grid: {counts: [3, 1], spacing: [1, 1]}\n    material: {model: pbr, metallic: \"${u * 2}\"}\n",
     "scene.yaml:4:39: error: the material of object 0: metallic must be in [0, 1], got 2.0"),  # per grid cell, not clamped
    ("objects:\n  - {shape: {type: box}, material: nope}\n", "a shape needs" ),
    ("", "scene.yaml:1:1: error: the scene file is empty"),  # rendered the background with exit 0
    ("camera: {near: 0.0001, far: 100000}\n", "far / near is 1e+09, more than float32 depth resolves"),  # a plane vanished
])
def test_bad_scenes_fail_cleanly(tmp_path, scene_text, needle) -> None:
    (tmp_path / "broken.gltf").write_text('{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}]')
    scene = tmp_path / "scene.yaml"
    scene.write_text(scene_text.replace("material: nope}", "material: nope}").replace("- {shape: {type: box}, material: nope}", "- {shape: {type: box}}"))
    out = tmp_path / "out.exr"
    res = run_cli("render", "deferred", str(scene), "-o", str(out), "--size", "32x32")
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0], lines
    assert lines[0].startswith(str(scene)) and "Traceback" not in res.stderr
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.suffix == ".exr"]


@pytest.mark.parametrize("size", ["100000x100000", "0x0", "0x100"])
def test_absurd_sizes_fail_before_allocating(tmp_path, size) -> None:
    out = tmp_path / "out.exr"
    res = run_cli("render", "deferred", "default", "-o", str(out), "--size", size)
    assert res.exit_code == 2
    assert res.stderr.strip().startswith("--size:1:1: error: size") and not out.exists()


def test_a_render_beyond_its_memory_share_fails_before_allocating(tmp_path, monkeypatch) -> None:
    """Host memory (the read-back's float32 copies, and llvmpipe's textures, which live in RAM) is
    bounded per render: RGRAPH_MAX_MEMORY, default half the machine."""
    from rgraph.gl.context import gl_context
    from rgraph.gl.limits import readback_bytes
    from rgraph.renderer import prepare

    monkeypatch.setenv("RGRAPH_MAX_MEMORY", "512M")
    out = tmp_path / "out.exr"
    res = run_cli("render", "full", "default", "-o", str(out), "--size", "4096x4096")
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    # the figure from the plan: its read-back, plus its textures where they live in RAM (a software
    # renderer): 976.0 MiB on llvmpipe, 640.0 MiB on a GPU
    plan = prepare("full", "default", (4096, 4096)).plan
    software = "llvmpipe" in str(gl_context().info.get("GL_RENDERER", "")).lower()
    need = (readback_bytes(plan) + (plan.memory_aliased if software else 0)) / 2**20
    assert len(lines) == 1 and lines[0].startswith(f"--size:1:1: error: at 4096x4096 this render needs {need:.1f} MiB "
                                                   "of host memory") and lines[0].endswith("[memory-limit]"), lines
    assert not out.exists()
    monkeypatch.setenv("RGRAPH_MAX_MEMORY", "2G")   # the same render within a larger share
    assert run_cli("render", "full", "default", "-o", str(out), "--size", "256x144").exit_code == 0


@pytest.mark.parametrize("value", ["8GB", "0", "-1G", "1.5G"])
def test_a_malformed_memory_limit_is_an_error_not_the_default(tmp_path, monkeypatch, value) -> None:
    """``RGRAPH_MAX_MEMORY=8GB`` (meant: lower the limit) must not silently become half the machine:
    one located line, exit 2, nothing written."""
    monkeypatch.setenv("RGRAPH_MAX_MEMORY", value)
    out = tmp_path / "out.exr"
    res = run_cli("render", "deferred", "default", "-o", str(out), "--size", "16x16")
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"RGRAPH_MAX_MEMORY:1:1: error: '{value}' is not") \
        and lines[0].endswith("[environment]"), lines
    assert not out.exists()


@pytest.mark.parametrize("exposure", ["1e6", "nan", "inf", "-65"])
def test_an_exposure_out_of_range_is_one_line_before_rendering(tmp_path, exposure) -> None:
    """--exposure 1e6 overflowed in the preview's tonemap (an internal error after the render); nan and inf
    wrote a black PNG with numpy warnings."""
    out, png = tmp_path / "o.exr", tmp_path / "o.png"
    res = run_cli("render", "deferred", "default", "-o", str(out), "--png", str(png), "--size", "16x16", "--exposure", exposure)
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("--exposure:1:1: error: exposure must be a finite number of stops") \
        and lines[0].endswith("[bad-option]"), lines
    assert not out.exists() and not png.exists()


def test_a_malformed_egl_device_index_is_an_error(monkeypatch) -> None:
    """Checked where the context is opened (once per process, so called directly here)."""
    from rgraph.core.errors import UsageError
    from rgraph.gl.context import _device
    monkeypatch.setenv("RGRAPH_EGL_DEVICE", "gpu0")
    with pytest.raises(UsageError) as err:
        _device()
    assert str(err.value.diagnostics[0].loc) == "RGRAPH_EGL_DEVICE:1:1" and err.value.diagnostics[0].rule == "environment"
    monkeypatch.setenv("RGRAPH_EGL_DEVICE", " 1 ")
    assert _device() == {"device_index": 1}


def test_unknown_material_is_located(tmp_path) -> None:
    scene = tmp_path / "s.yaml"
    scene.write_text("objects:\n  - {shape: {type: box}, material: nope}\n")
    res = run_cli("render", "deferred", str(scene), "-o", str(tmp_path / "o.exr"), "--size", "8x8")
    assert res.exit_code == 2
    assert res.stderr.strip() == f"{scene}:2:36: error: unknown material 'nope' [unknown-material]"


def test_damaged_helmet_shows_its_base_colour_texture(tmp_path) -> None:
    path = asset("DamagedHelmet", "glTF", "DamagedHelmet.gltf")
    scene = tmp_path / "helmet.yaml"
    scene.write_text(
        "camera: {position: [0, 0, 3.2], target: [0, 0, 0], fov: 40}\n"
        "lights: [{type: directional, direction: [0, 0, -1], intensity: 3.0}]\n"
        f"objects:\n  - {{mesh: {path}}}\n"
    )
    job, out = render(scene=str(scene), size=(256, 256), aovs=["albedo", "material"])
    geo = out.aovs["material"][1][..., 0] > 0
    assert geo.mean() > 0.3
    albedo = out.aovs["albedo"][1][geo]
    # a constant material would give one colour; the texture gives thousands, with real contrast
    assert len(np.unique((albedo * 255).round().astype(int), axis=0)) > 2000
    assert albedo.std(axis=0).mean() > 0.05
    # and their average matches the texture's own (linearised) average colour, within texture coverage
    tex = job.scene.materials[0].textures["base_color"][..., :3] / 255.0
    lin = np.where(tex <= 0.04045, tex / 12.92, ((tex + 0.055) / 1.055) ** 2.4)
    assert np.allclose(albedo.mean(0), lin.reshape(-1, 3).mean(0), atol=0.08)


def test_bench_reports_every_pass(tmp_path) -> None:
    import json

    res = run_cli("bench", "deferred", "default", "--size", "64x36", "--frames", "3", "--warmup", "1",
                  "--json", str(tmp_path / "b.json"))
    assert res.exit_code == 0, res.stderr
    data = json.loads((tmp_path / "b.json").read_text())
    assert [p["name"] for p in data["passes"]] == ["gbuffer_lambert", "composition"]
    g = data["passes"][0]
    assert g["gpu_ms"]["min"] > 0 and g["fragments"] > 0 and g["overdraw"] >= 1.0
    # the frame's GPU time is its passes' (the mean of sums is the sum of means), and the device is named
    frame = data["frame_gpu_ms"]
    assert frame["median"] > 0 and frame["mean"] == pytest.approx(sum(p["gpu_ms"]["mean"] for p in data["passes"]))
    assert isinstance(data["device"]["renderer"], str) and data["device"]["renderer"], data["device"]
    assert "gbuffer_lambert" in res.stdout and "frame CPU" in res.stdout


def test_a_fresh_process_times_its_first_pass(tmp_path) -> None:
    """llvmpipe's first timer query with work in a context reads all ones: absorbed when the context is
    made, so a single `rgraph render` reports a GPU time (it printed "GPU time n/a" every time)."""
    import subprocess
    import sys

    code = ("import math, rgraph\nwith rgraph.Renderer(size=(32, 18)) as r:\n    f = r.render('deferred', 'default')\n"
            "print(all(math.isfinite(t.gpu_ms) and t.gpu_ms > 0 for t in f.timings), len(f.timings))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split() == ["True", "2"], done.stdout


@pytest.mark.parametrize("args, start, kind", [
    (["scenes/default.yaml", "deferred"], "scenes/default.yaml:2:1: error: this is a scene file", "SCENE"),
    (["deferred", "pipelines/ssao.yaml"], "pipelines/ssao.yaml:5:1: error: this is a pipeline file", "PIPELINE"),
    (["default", "deferred"], "default: error: no such pipeline file ('default' is a built-in scene", "SCENE"),
    (["deferred", "ssao"], "ssao: error: no such scene file ('ssao' is a built-in pipeline", "PIPELINE"),
])
def test_swapped_pipeline_and_scene_is_one_line_naming_the_mix_up(tmp_path, args, start, kind) -> None:
    """They gave one unknown-key line per top-level key (7 and 8)."""
    res = run_cli("render", *args, "-o", str(tmp_path / "o.exr"), "--size", "8x8")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(start) and f"give it as the {kind} argument" in lines[0]
    assert lines[0].endswith("[wrong-file-kind]" if ".yaml" in args[0] + args[1] else "[io]")


@pytest.mark.parametrize("args, words", [(["ssoa", "default"], "did you mean 'ssao'?"),
                                         (["deferred", "defualt"], "did you mean 'default'?")])
def test_a_misspelt_builtin_name_is_suggested(tmp_path, args, words) -> None:
    res = run_cli("render", *args, "-o", str(tmp_path / "o.exr"), "--size", "8x8")
    assert res.exit_code == 2 and words in res.stderr and len(res.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("args, line", [
    (["render", "deferred", "default"], "rgraph render: error: Missing option '-o' / '--output'. (see rgraph render --help) [usage]"),
    (["rendr"], "rgraph: error: No such command 'rendr'. Did you mean 'render'? (see rgraph --help) [usage]"),
    (["plan", "deferred", "--format", "yaml"], "rgraph plan: error: Invalid value for '--format': 'yaml' is not one of "
     "'text', 'json', 'dot'. (see rgraph plan --help) [usage]"),
])
def test_a_usage_mistake_is_one_line(args, line) -> None:
    """Click's own errors were a four-line usage block; every rgraph error is one line."""
    done = subprocess.run([sys.executable, "-m", "rgraph", *args], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.strip() == line, done.stderr


@pytest.mark.parametrize("effect, pipeline, words", [
    ("ao", "deferred", "oracle ao needs the AOVs P, N, material, ao_raw, ao; pipeline deferred lacks ao_raw, ao"),
    ("reflection", "ssao", "pipeline ssao lacks reflection (built-in ones that have them: full, ssr, ssr_compute"),
])
def test_oracle_on_a_pipeline_without_the_effect_says_what_it_needs(effect, pipeline, words) -> None:
    """It was an error about an --aov that nobody gave."""
    res = run_cli("oracle", effect, pipeline, "default", "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and words in lines[0] and "--aov" not in lines[0], lines


@pytest.mark.parametrize("args, start, words, rule", [
    # a matte scene: SSR is culled, no pixel is reflective (numpy's empty-slice warnings, then an internal error)
    (["reflection", "ssr", "default"], "scenes/default.yaml: error: no pixel in view is reflective",
     "the plan culled ssr (when `scene.reflective > 0` is false (scene.reflective = 0))", "nothing-to-compare"),
    # SSAO turned off: it said 'an SSAO pipeline' of the ssao pipeline
    (["ao", "ssao", "corner", "--set", "ssao.enabled=false"], "pipelines/ssao.yaml: error: the AO oracle needs ssao_kernel",
     "the plan culled ssao (when `ssao.enabled and scene.occluders > 0` is false (ssao.enabled = False", "no-ssao"),
])
def test_oracle_where_the_plan_culled_the_effect_says_why(args, start, words, rule) -> None:
    res = run_cli("oracle", *args, "--size", "32x18")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(start) and words in lines[0] and lines[0].endswith(f"[{rule}]"), lines


def test_a_mirroring_transform_draws_the_outside(tmp_path) -> None:
    """scale: [-1, 1, 1] reverses a mesh's winding: back-face culling kept the sphere's inside (view-space
    normals facing away, lit from the wrong side). Mirrored, a sphere is the same sphere."""
    text = ("camera: {position: [0, 1, 4], target: [0, 0.3, 0]}\n"
            "lights: [{type: directional, direction: [-0.3, -1, -0.5], intensity: 3}]\n"
            "materials: {g: {model: pbr, albedo: [0.7, 0.7, 0.7], roughness: 0.5}}\n"
            "objects:\n  - {shape: {type: sphere, radius: 0.5}, material: g, transform: {translate: [-0.7, 0.5, 0], "
            "scale: [SX, 1, 1]}}\n")
    frames = {}
    for sx in ("-1", "1"):
        (tmp_path / f"s{sx}.yaml").write_text(text.replace("SX", sx))
        job = prepare("pbr", str(tmp_path / f"s{sx}.yaml"), (160, 90), ["hdr_format=rgba32f"], ["N", "material"])
        with job.executor() as ex:
            ex.run_frame()
            frames[sx] = ex.outputs()
    geo = frames["1"].aovs["material"][1][..., 0] > 0
    mirrored_geo = frames["-1"].aovs["material"][1][..., 0] > 0
    assert geo.sum() > 500 and (geo != mirrored_geo).sum() < 0.02 * geo.sum()
    both = geo & mirrored_geo
    assert frames["-1"].aovs["N"][1][both][:, 2].min() > -0.05  # faces the camera, as the outside does
    diff = np.abs(frames["-1"].color[..., :3][both] - frames["1"].color[..., :3][both])
    assert diff.mean() < 0.01 * frames["1"].color[..., :3][both].mean(), diff.mean()


@pytest.mark.parametrize("near, warned", [(1e-6, True), (1e-4, True), (0.1, False)])
def test_a_near_plane_too_small_for_the_scene_is_warned_of(tmp_path, near: float, warned: bool) -> None:
    """far/near = 1e8 is allowed, but depth is hyperbolic: near 1e-6 with geometry at 4-11 units resolved
    depth steps of units there (Z off by up to 3, a false highlight, a flipped shadow), silently."""
    scene = tmp_path / "s.yaml"
    scene.write_text(f"camera: {{position: [0, 1.5, 4], target: [0, 0.3, 0], near: {near}, far: 100}}\n"
                     "lights: [{type: point, position: [0, 3, 2]}]\n"
                     "objects: [{shape: {type: plane, size: [10, 10]}, material: {model: lambert}}]\n")
    res = run_cli("render", "deferred", str(scene), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    assert res.exit_code == 0, res.stderr
    warning = [line for line in res.stderr.splitlines() if line.endswith("[depth-precision]")]
    assert bool(warning) == warned, res.stderr
    if warned:
        assert warning[0].startswith(f"{scene}: warning: camera near = {near:g} with geometry out to 11.3")
        assert "near = 0.000676 or more keeps them within 0.1%" in warning[0]
