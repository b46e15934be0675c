"""Issue 17, item by item: every bad input a clear error in bounded time, every valid scene rendered as
written. Each test is the reproduction of one numbered finding (the fuzz corpus holds them too)."""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from conftest import ROOT, run_cli

import rgraph
from rgraph.core.contract import MAX_LIGHTS

ERROR_LINE = r"^\S.*:\d+:\d+: error: .+ \[[a-z-]+\]$"


def quickly(*args: str) -> Any:
    """``run_cli(*args)``, asserted to return in under a second: the best of two runs, so that a stall of a
    loaded machine is not taken for unbounded work (which takes minutes, not seconds)."""
    times, res = [], None
    for _ in range(2):
        t = time.perf_counter()
        res = run_cli(*args)
        times.append(time.perf_counter() - t)
    assert min(times) < 1.0, times
    return res


def one_error(res: Any, rule: str, code: int = 2) -> str:
    """The command failed with exactly one located error line of ``rule``, no traceback."""
    assert res.exit_code == code, (res.exit_code, res.stdout, res.stderr)
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.stderr and "internal error" not in res.stderr, res.stderr
    assert lines[0].endswith(f"[{rule}]"), lines[0]
    return lines[0]


def scene_file(tmp_path: Path, data: dict[str, Any], name: str = "scene.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


LIT_PLANE = {"camera": {"position": [0, 3, 0.01], "target": [0, 0, 0]}, "ambient": [0, 0, 0],
             "materials": {"m": {"model": "lambert", "albedo": [0.6, 0.6, 0.6]}},
             "objects": [{"shape": {"type": "plane", "size": [20, 20]}, "material": "m"}]}


# 1 ---------------------------------------------------------------------------------------------------
def test_01_every_light_the_schema_allows_reaches_the_shader() -> None:
    dark = [{"type": "point", "position": [5, 1, 5], "intensity": 0.0}] * (MAX_LIGHTS - 1)
    sun = {"type": "directional", "direction": [0, -1, 0], "intensity": 1.0}
    with rgraph.Renderer(size=(16, 16)) as r:
        many = r.render("deferred", {**LIT_PLANE, "lights": [*dark, sun]}, set={"hdr_format": "rgba32f"})
        one = r.render("deferred", {**LIT_PLANE, "lights": [sun]}, set={"hdr_format": "rgba32f"})
    np.testing.assert_allclose(many["color"], one["color"], atol=1e-6)
    assert abs(float(one["color"][8, 8, 0]) - 0.6 / np.pi) < 1e-4  # the last light is the one that lights it
    with pytest.raises(rgraph.SceneError) as e:
        rgraph.Renderer().scene({**LIT_PLANE, "lights": [sun] * (MAX_LIGHTS + 1)})
    assert f"at most {MAX_LIGHTS}" in e.value.diagnostics[0].message


# 2 ---------------------------------------------------------------------------------------------------
GL_DEPTH_FUNC = 0x0B74
GL_ENUMS = {"never": 0x0200, "less": 0x0201, "equal": 0x0202, "less_equal": 0x0203, "greater": 0x0204,
            "not_equal": 0x0205, "greater_equal": 0x0206, "always": 0x0207}


@pytest.mark.parametrize("op", list(GL_ENUMS))
def test_02_every_depth_compare_op_reaches_gl_as_meant(op: str, tmp_path: Path) -> None:
    from typing import get_args

    from rgraph.gl.context import gl_context, raw_gl
    from rgraph.gl.state import COMPARE_FUNCS
    from rgraph.lang.model import CompareOp

    assert set(get_args(CompareOp)) == set(GL_ENUMS)  # a test per value of the language
    ctx, gl = gl_context(), raw_gl()
    ctx.depth_func = COMPARE_FUNCS[op]
    value = ctypes.c_int(0)
    gl.glGetIntegerv.argtypes = [ctypes.c_uint, ctypes.POINTER(ctypes.c_int)]
    gl.glGetIntegerv(GL_DEPTH_FUNC, ctypes.byref(value))
    assert value.value == GL_ENUMS[op]
    # and a pipeline using it renders
    model = rgraph.load_pipeline("deferred_prepass").model.model_dump(mode="json", exclude_unset=True)
    model["passes"]["gbuffer_lambert"]["depth"]["compare"] = op
    with rgraph.Renderer(size=(16, 9)) as r:
        assert np.isfinite(r.render(model, "default")["color"]).all()


# 3 ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("pipeline", ["ssr", "ssr_compute"])
def test_03_reflections_on_a_bright_scene_stay_within_fp16(pipeline: str) -> None:
    scene = yaml.safe_load((ROOT / "scenes" / "mirror.yaml").read_text())
    for light in scene["lights"]:
        light["intensity"] = 1e7
    with rgraph.Renderer(size=(96, 54)) as r:
        lit = r.render(pipeline, scene)["color"]
    assert np.isfinite(lit).all() and lit[..., :3].max() <= 64992.0


# 4 ---------------------------------------------------------------------------------------------------
def test_04_zero_vertex_normals_use_the_geometric_normal(tmp_path: Path) -> None:
    def quad(normal: str) -> Path:
        p = tmp_path / f"quad_{normal.replace(' ', '_')}.obj"
        p.write_text("v -5 0 -5\nv 5 0 -5\nv 5 0 5\nv -5 0 5\n" + f"vn {normal}\n" * 4 + "f 1//1 3//3 2//2\nf 1//1 4//4 3//3\n")
        return p

    def render(mesh: Path) -> np.ndarray:
        scene = {**LIT_PLANE, "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 1.0}],
                 "objects": [{"mesh": mesh.name, "material": "m"}]}
        with rgraph.Renderer(size=(16, 16)) as r:
            f = r.render("deferred", r.scene(scene, base_dir=tmp_path), aovs=["N"], set={"hdr_format": "rgba32f"})
        return np.concatenate([f["color"][..., :3], f["N"]], axis=2)

    zero, up = render(quad("0 0 0")), render(quad("0 1 0"))
    centre = zero[8, 8]
    assert abs(centre[0] - 0.6 / np.pi) < 1e-3  # lit from above, not black
    np.testing.assert_allclose(zero[4:12, 4:12], up[4:12, 4:12], atol=2e-3)


# 5 ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("pipeline", ["deferred", "pbr", "full", "ssao", "ssr", "dssao", "ssao_compute", "pbr_prepass"])
def test_05_an_empty_scene_renders_its_background(pipeline: str) -> None:
    with rgraph.Renderer(size=(16, 9)) as r:
        f = r.render(pipeline, {"objects": [], "background": [0.25, 0.5, 0.75]}, set={"hdr_format": "rgba32f"})
    np.testing.assert_allclose(f["color"][..., :3], np.broadcast_to([0.25, 0.5, 0.75], (9, 16, 3)), atol=1e-6)


# 6 ---------------------------------------------------------------------------------------------------
def test_06_numbers_in_scientific_notation_are_numbers(tmp_path: Path) -> None:
    (tmp_path / "s.yaml").write_text("lights:\n  - {type: point, position: [0, 3, 2e0], intensity: 1e-3}\n")
    assert rgraph.load_scene(tmp_path / "s.yaml").lights[0].position == (0.0, 3.0, 2.0)
    (tmp_path / "p.yaml").write_text("version: 1\nextends: deferred\nparams:\n  x.k: {type: float, default: 1e-3}\n")
    assert rgraph.compile_plan(rgraph.load_pipeline(tmp_path / "p.yaml")).params["x.k"] == 0.001
    assert rgraph.compile_plan(rgraph.load_pipeline("ssao"), overrides=["ssao.bias=1e-3"]).params["ssao.bias"] == 0.001


# 7 ---------------------------------------------------------------------------------------------------
def test_07_outputs_get_the_umask_mode(tmp_path: Path) -> None:
    old = os.umask(0o022)
    try:
        res = run_cli("render", "deferred", "default", "-o", str(tmp_path / "a.exr"), "--png", str(tmp_path / "a.png"),
                      "--size", "16x9", "-q")
    finally:
        os.umask(old)
    assert res.exit_code == 0, res.stderr
    assert {(p.name, p.stat().st_mode & 0o777) for p in tmp_path.iterdir()} == {("a.exr", 0o644), ("a.png", 0o644)}


# 8 ---------------------------------------------------------------------------------------------------
def test_08_a_cycle_with_its_reader_declared_first(tmp_path: Path) -> None:
    blit = "version: 1\nresources:\n" + "".join(f"  {n}: {{type: texture, format: rgba8}}\n" for n in ("x", "y", "out"))
    blit += ("passes:\n  final: {kind: fullscreen, fragment: blit.frag, samplers: {u_src: x}, color: [{target: out}]}\n"
             "  b: {kind: fullscreen, fragment: blit.frag, samplers: {u_src: y}, color: [{target: x}]}\n"
             "  c: {kind: fullscreen, fragment: blit.frag, samplers: {u_src: x}, color: [{target: y}]}\n"
             "outputs: {color: out}\n")
    (tmp_path / "cyc.yaml").write_text(blit)
    (tmp_path / "blit.frag").write_text((ROOT / "tests/pipelines/shaders/blit.frag").read_text())
    line = one_error(run_cli("plan", str(tmp_path / "cyc.yaml")), "cycle")
    assert "cycle: b -> c -> b" in line and line.startswith(f"{tmp_path / 'cyc.yaml'}:8:3:")


# 9 ---------------------------------------------------------------------------------------------------
def test_09_long_names_and_unwritable_outputs_are_one_line_errors(tmp_path: Path) -> None:
    long = "a" * 300
    (tmp_path / "ext.yaml").write_text(f"version: 1\nextends: {long}.yaml\n")
    (tmp_path / "inc.yaml").write_text(f"version: 1\ninclude: [{long}.yaml]\n")
    (tmp_path / "mesh.yaml").write_text(f"objects:\n  - {{mesh: {long}.glb}}\n")
    one_error(run_cli("plan", str(tmp_path / "ext.yaml")), "bad-include")
    one_error(run_cli("plan", str(tmp_path / "inc.yaml")), "bad-include")
    one_error(run_cli("render", "deferred", str(tmp_path / "mesh.yaml"), "-o", str(tmp_path / "m.exr")), "missing-mesh")
    one_error(run_cli("plan", long), "io")
    assert "longer than 255 bytes" in one_error(run_cli("render", "deferred", "default", "-o", f"{tmp_path}/{long}.exr"), "io")
    (tmp_path / "d.exr").mkdir()
    assert "is a folder" in one_error(run_cli("render", "deferred", "default", "-o", str(tmp_path / "d.exr")), "io")
    one_error(run_cli("render", "deferred", "default", "-o", "/sys/x.exr", "--size", "8x8"), "io")
    # the PNG cannot be written: the EXR must not stay behind
    one_error(run_cli("render", "deferred", "default", "-o", str(tmp_path / "ok.exr"), "--png", "/sys/x.png",
                      "--size", "8x8"), "io")
    assert not (tmp_path / "ok.exr").exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


# 10 and 13: each refused in under a second ---------------------------------------------------------
PIPE_HEAD = ("version: 1\nresources:\n  out: {type: texture, format: rgba8}\n  frame: {type: buffer, generator: frame}\n"
             "passes:\n  p:\n    kind: compute\n    compute: ssao_blur.comp\n    images: {u_out: {image: out, access: write}}\n")


@pytest.mark.parametrize("body, rule", [
    ("    samplers: {u_normal: \"${1}\"}\n    dispatch: {over: out}\n", "wrong-type"),
    ("    defines: {X: \"${10**5000}\"}\n    dispatch: {over: out}\n", "expression-limit"),
    ("    defines: {X: \"${9**9**9}\"}\n    dispatch: {over: out}\n", "expression-limit"),
    ("    when: \"9**9**9 > 0\"\n    dispatch: {over: out}\n", "expression-limit"),
    ("    when: \"len([0]*10**9) > 0\"\n    dispatch: {over: out}\n", "expression-limit"),
    ("    when: \"len('a'*10**9) > 0\"\n    dispatch: {over: out}\n", "expression-limit"),
    ("    when: \"" + "-" * 998 + "1\"\n    dispatch: {over: out}\n", "expression-limit"),
    ("    dispatch: {groups: [65535, 65535, 1]}\n", "dispatch-limit"),
])
def test_10_13_pipelines_asking_too_much(tmp_path: Path, body: str, rule: str) -> None:
    (tmp_path / "p.yaml").write_text(PIPE_HEAD + body + "outputs: {color: out}\n")
    one_error(quickly("plan", str(tmp_path / "p.yaml"), "--scene", "default"), rule)


@pytest.mark.parametrize("objects, rule", [
    ([{"shape": {"type": "box", "size": [1, 2]}, "material": "m"}], "invalid-value"),
    ([{"shape": {"type": "sphere", "radius": int("1" * 401)}, "material": "m"}], "wrong-type"),
    ([{"shape": {"type": "sphere"}, "material": "m", "grid": {"counts": [100, 1000], "spacing": [1, 1]}}] * 10, "scene-limit"),
])
def test_10_13_scenes_asking_too_much(tmp_path: Path, objects: list[Any], rule: str) -> None:
    scene = scene_file(tmp_path, {"materials": {"m": {"model": "lambert"}}, "objects": objects})
    res = quickly("plan", "deferred", "--scene", str(scene))
    assert res.exit_code == 2 and f"[{rule}]" in res.stderr and "Traceback" not in res.stderr


def test_10_a_long_chain_of_extends(tmp_path: Path) -> None:
    for i in range(1200):
        (tmp_path / f"p{i}.yaml").write_text(f"version: 1\nextends: p{i + 1}.yaml\n")
    (tmp_path / "p1200.yaml").write_text("version: 1\nextends: deferred\n")
    one_error(quickly("plan", str(tmp_path / "p0.yaml")), "include-depth")


# 11 --------------------------------------------------------------------------------------------------
def test_11_compare_on_files_that_are_not_images(tmp_path: Path) -> None:
    good = tmp_path / "good.exr"
    assert run_cli("render", "deferred", "default", "-o", str(good), "--size", "64x64", "-q").exit_code == 0
    (tmp_path / "text.exr").write_text("hello\n")
    (tmp_path / "empty.exr").write_bytes(b"")
    data = good.read_bytes()
    (tmp_path / "half.exr").write_bytes(data[: len(data) // 2])
    for bad in ("text", "empty", "half"):
        line = one_error(run_cli("compare", str(good), str(tmp_path / f"{bad}.exr"), "--max-mean", "0.5"), "io")
        assert "cannot read image" in line


# 12 --------------------------------------------------------------------------------------------------
def test_12_an_output_the_device_cannot_hold(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Driven by a declared limit, not this machine's memory (16384x16384 renders on a 139 GiB card)."""
    monkeypatch.setenv("RGRAPH_MAX_DEVICE_MEMORY", "256M")
    out = tmp_path / "too-big.exr"
    res = run_cli("render", "deferred", "default", "-o", str(out), "--size", "4096x4096")
    line = one_error(res, "device-memory")
    assert "RGRAPH_MAX_DEVICE_MEMORY allows 0.25 GiB" in line and not out.exists()
    monkeypatch.setenv("RGRAPH_MAX_DEVICE_MEMORY", "1G")
    assert run_cli("render", "deferred", "default", "-o", str(out), "--size", "64x36").exit_code == 0


# 14 --------------------------------------------------------------------------------------------------
def test_14_extends_and_include_stay_in_the_pipeline_folder(tmp_path: Path) -> None:
    (tmp_path / "secret").mkdir()
    (tmp_path / "proj").mkdir()
    (tmp_path / "secret" / "s.yaml").write_text("password_is_hunter2: 1\n")
    (tmp_path / "proj" / "p.yaml").write_text("version: 1\nextends: ../secret/s.yaml\n")
    line = one_error(run_cli("plan", str(tmp_path / "proj" / "p.yaml")), "include-escape")
    assert "hunter2" not in line and "--allow-path" in line
    allowed = run_cli("--allow-path", str(tmp_path / "secret"), "plan", str(tmp_path / "proj" / "p.yaml"))
    assert allowed.exit_code == 2 and "unknown key 'password_is_hunter2'" in allowed.stderr  # read, as asked


# 15 --------------------------------------------------------------------------------------------------
def test_15_sigterm_during_a_write_leaves_no_temporary_file(tmp_path: Path) -> None:
    script = ("import os, signal, sys\nfrom rgraph.core.atomic import atomic_path\nfrom rgraph.core.termination import install_signal_cleanup, Terminated\n"
              "install_signal_cleanup()\n"
              "try:\n    with atomic_path(sys.argv[1]) as tmp:\n        tmp.write_text('half')\n"
              "        os.kill(os.getpid(), signal.SIGTERM)\n        import time; time.sleep(5)\n"
              "except Terminated:\n    sys.exit(143)\n")
    res = subprocess.run([sys.executable, "-c", script, str(tmp_path / "out.exr")], capture_output=True, timeout=30)
    assert res.returncode == 143 and list(tmp_path.iterdir()) == []


_SWALLOWED = """
import os, signal, sys, time
sys.path.insert(0, sys.argv[1])
from rgraph.guard import run_guarded
def swallow():  # what trimesh does around its optional imports and in some methods
    try:
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.5)
    except BaseException:
        pass
def body():
    if sys.argv[2] == "import":
        import swallowing_module  # noqa: F401  (the SIGTERM lands while it is imported)
    else:
        swallow()
    time.sleep(5)  # a long command after it: the termination must still come
    return 0
run_guarded(body, [])
"""


@pytest.mark.parametrize("where", ["import", "call"])
def test_15_sigterm_swallowed_by_a_library_still_terminates(tmp_path: Path, where: str) -> None:
    """Library code that catches BaseException (trimesh's optional imports) must not lose the SIGTERM:
    during an import it waits for the import to finish, and a swallowed one is raised again."""
    (tmp_path / "swallowing_module.py").write_text(
        "import os, signal, time\ntry:\n    os.kill(os.getpid(), signal.SIGTERM)\n    time.sleep(0.5)\n"
        "except BaseException:\n    pass\n")
    t0 = time.monotonic()
    res = subprocess.run([sys.executable, "-c", _SWALLOWED, str(tmp_path), where], capture_output=True, timeout=30, cwd=ROOT)
    assert res.returncode == 143 and b"terminated" in res.stderr, res.stderr
    assert time.monotonic() - t0 < 4.5  # not after the 5 s sleep


def test_15_sigterm_to_a_render_leaves_nothing_behind(tmp_path: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-m", "rgraph", "render", "full", "mirror", "-o", str(tmp_path / "x.exr"),
                             "--size", "640x360"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(1.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    # 143: the guard unwound it; -15: it was still importing (nothing written yet); 0: it had finished
    assert proc.returncode in (0, 143, -signal.SIGTERM), err
    assert "Traceback" not in err.decode()
    assert [p.name for p in tmp_path.iterdir()] in ([], ["x.exr"])


def test_15_temporary_files_of_dead_writers_are_removed(tmp_path: Path) -> None:
    dead = 4_000_000  # above any pid_max: no such process
    stale = tmp_path / f".x.rgraph-{dead}-deadbeef.exr"
    stale.write_text("half")
    other = tmp_path / f".y.rgraph-{dead}-deadbeef.exr"  # another target's: left alone
    other.write_text("half")
    assert run_cli("render", "deferred", "default", "-o", str(tmp_path / "x.exr"), "--size", "8x8", "-q").exit_code == 0
    assert not stale.exists() and other.exists() and (tmp_path / "x.exr").exists()


# 16 --------------------------------------------------------------------------------------------------
def test_16_lint_knows_scenes_and_fragments(tmp_path: Path) -> None:
    assert run_cli("lint", "scenes/default.yaml").exit_code == 0
    assert run_cli("lint", "pipelines/fragments/ssr.yaml").exit_code == 0
    bad_scene = scene_file(tmp_path, {"objects": [{"shape": {"type": "cube"}}]})
    line = one_error(run_cli("lint", str(bad_scene)), "bad-enum", code=1)
    assert "'cube'" in line and "outputs" not in line
    (tmp_path / "frag.yaml").write_text("passes:\n  x: {kind: raster, colour: []}\n")
    assert "did you mean 'color'" in one_error(run_cli("lint", str(tmp_path / "frag.yaml")), "unknown-key", code=1)


def test_16_io_errors_say_what_the_path_is(tmp_path: Path) -> None:
    (tmp_path / "folder").mkdir()
    assert "a folder, not a pipeline file" in one_error(run_cli("plan", str(tmp_path / "folder")), "io")
    os.mkfifo(tmp_path / "pipe.yaml")
    assert "not a regular file" in one_error(run_cli("plan", str(tmp_path / "pipe.yaml")), "io")
    (tmp_path / "s.frag").write_text("")
    (tmp_path / "p.yaml").write_text("version: 1\nresources:\n  out: {type: texture, format: rgba8}\n"
                                     "passes:\n  p: {kind: fullscreen, fragment: s.frag, color: [{target: out}]}\n"
                                     "outputs: {color: out}\n")
    one_error(run_cli("plan", str(tmp_path / "p.yaml")), "empty-shader")


def test_16_huge_numbers_print_no_numpy_warning(tmp_path: Path) -> None:
    scene = tmp_path / "s.yaml"
    scene.write_text("materials: {m: {model: lambert}}\nobjects:\n"
                     "  - {shape: {type: sphere}, material: m, transform: {translate: [1.0e+308, 0, 0]}}\n")
    res = subprocess.run([sys.executable, "-m", "rgraph", "render", "deferred", str(scene), "-o", str(tmp_path / "x.exr")],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "Warning" not in res.stderr


def test_16_include_with_a_trailing_comment(tmp_path: Path) -> None:
    (tmp_path / "t.comp").write_text("#version 430 core\n#include \"lib/frame.glsl\"   // the camera\n"
                                     "layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;\n"
                                     "layout(rgba8) uniform writeonly image2D u_out;\n"
                                     "void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), vec4(1.0)); }\n")
    (tmp_path / "p.yaml").write_text("version: 1\nresources:\n  out: {type: texture, format: rgba8}\n"
                                     "passes:\n  p: {kind: compute, compute: t.comp, images: {u_out: {image: out, access: write}},"
                                     " dispatch: {over: out}}\noutputs: {color: out}\n")
    assert run_cli("render", str(tmp_path / "p.yaml"), "default", "-o", str(tmp_path / "x.exr"), "--size", "8x8").exit_code == 0


# 17 --------------------------------------------------------------------------------------------------
def test_17_the_reflection_oracle_counts_pixels() -> None:
    pytest.importorskip("embreex")
    from rgraph.studies.oracle import REFLECTION_AOVS, reflection_oracle

    with rgraph.Renderer(size=(64, 36)) as r:
        job = r.prepare("ssr", "mirror", aovs=REFLECTION_AOVS)
        res = reflection_oracle(job, r.run(job))
    assert res["reflection"].pixels == int(res["mask"].sum())


# the guard -------------------------------------------------------------------------------------------
def test_an_internal_error_is_one_line_with_a_report(monkeypatch: pytest.MonkeyPatch) -> None:
    import rgraph.compiler.explain as explain

    def broken(*a: Any, **k: Any) -> str:
        raise KeyError("boom")

    monkeypatch.setattr(explain, "plan_text", broken)
    res = run_cli("plan", "deferred")
    assert res.exit_code == 3 and len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    report = Path(res.stderr.split("a report with its inputs is in ")[1].split(";")[0])
    assert "KeyError: 'boom'" in (report / "report.txt").read_text()


@pytest.mark.parametrize("obj_text, mesh, at, words", [
    # vertices of 3e38 rendered with exit 0: the GPU blocks' float32 overflowed into Inf shadow cameras
    ("{mesh: m.obj}", "v 0 0 0\nv 1 0 0\nv 0 3e38 0\nf 1 2 3\n", "m.obj", "vertex coordinates reach 3e+38, beyond ±1e+12"),
    ("{mesh: m.obj, transform: {scale: 1e12}}", "v 0 0 0\nv 1 0 0\nv 0 1e6 0\nf 1 2 3\n", "{scale",
     "reaches 1e+18 in the world, beyond ±1e+12"),
    # a tiny scale was reported at 1:1
    ("{shape: {type: sphere}, material: {model: lambert}, transform: {scale: 1e-12}}", "", "{scale",
     "degenerate or non-finite transform"),
    # NaN vertices: "contains no triangle meshes"; a bad face index: numpy's 0-based words
    ("{mesh: m.obj}", "v nan 0 0\nv 1 nan 0\nv 0 1 nan\nf 1 2 3\n", "m.obj", "no triangle with finite vertex positions"),
    ("{mesh: m.obj}", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "m.obj", "a face refers to a vertex the file does not have"),
])
def test_meshes_and_transforms_beyond_the_scene_range_are_located(tmp_path: Path, obj_text: str, mesh: str, at: str,
                                                                  words: str) -> None:
    if mesh:
        (tmp_path / "m.obj").write_text(mesh)
    scene = tmp_path / "s.yaml"
    scene.write_text("lights: [{type: directional, direction: [0, -1, 0.3], shadow: true}]\nobjects:\n"
                     "  - {shape: {type: plane, size: [4, 4]}, material: {model: lambert}}\n"
                     f"  - {obj_text}\n")
    res = run_cli("render", "shadows", str(scene), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and "Warning" not in res.stderr, lines
    col = len("  - ") + obj_text.index(at) + 1  # the value of the key at fault
    assert lines[0].startswith(f"{scene}:4:{col}: error: ") and words in lines[0], (lines, col)


def test_a_space_around_an_expression_is_named_as_the_cause(tmp_path: Path) -> None:
    """roughness: '${u} ' is the string '0.0 ': the error said so, but not why."""
    scene = tmp_path / "s.yaml"
    scene.write_text("objects:\n  - shape: {type: sphere}\n    grid: {counts: [2, 1], spacing: [1, 1]}\n"
                     "    material: {model: pbr, roughness: '${u} '}\n")
    res = run_cli("render", "pbr", str(scene), "-o", str(tmp_path / "o.exr"), "--size", "16x9")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert lines[0] == (f"{scene}:4:40: error: the material of object 0: roughness must be a finite number, got '0.0 ' "
                        "(a space around ${...} makes the value a string: drop it) [invalid-value]"), lines
