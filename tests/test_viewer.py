"""``rgraph view``: the pipeline live in a real window (Xvfb + llvmpipe GLX), driven by a script.

One scripted session (module fixture) opens ssao.yaml on corner from a copy of the pipelines and shaders,
orbits, changes ssao.radius, edits a shader, breaks an included shader and fixes it, inspects the AO and
captures it; the tests check its screenshots, captures and report. Reload leaks, uniform-only changes,
the camera maths and the script format are tested in-process (headless EGL, no window).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, run_cli

SIZE = (640, 360)
GREEN = ["o_color = compose(ivec2(gl_FragCoord.xy));", "o_color = compose(ivec2(gl_FragCoord.xy)) * vec4(0.2, 1.0, 0.2, 1.0);"]
BROKEN = "\nfloat this_is_not_glsl = ;\n"


def _display_runner() -> list[str]:
    if shutil.which("xvfb-run"):
        return ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"]
    if os.environ.get("DISPLAY"):
        return []
    pytest.skip("no X server: install Debian's xvfb (xvfb-run) to run the viewer tests")


def _need_view_extra() -> None:
    for mod in ("moderngl_window", "imgui_bundle"):
        pytest.importorskip(mod, reason="the 'view' extra is not installed")


def _script(tmp: Path, original_blur: str) -> list[dict]:
    return [
        {"frame": 0, "ui": False},
        {"frame": 2, "screenshot": "01_start.png"},
        {"frame": 3, "orbit": [35, 10]},
        {"frame": 4, "screenshot": "02_orbit.png"},
        {"frame": 5, "select": "ao"},
        {"frame": 6, "screenshot": "03_ao.png"},
        {"frame": 6, "capture": "ao_before"},
        {"frame": 7, "set": {"ssao.radius": 2.0}},
        {"frame": 8, "screenshot": "04_ao_radius.png"},
        {"frame": 8, "capture": "ao_radius"},
        {"frame": 9, "select": "color"},
        {"frame": 10, "edit": {"file": "shaders/composition.frag", "replace": GREEN}},
        {"frame": 11, "sleep": 0.2},
        {"frame": 14, "screenshot": "05_shader_edit.png"},
        {"frame": 15, "edit": {"file": "shaders/lib/box_blur.glsl", "append": BROKEN}},
        {"frame": 16, "sleep": 0.2},
        {"frame": 19, "screenshot": "06_broken.png"},
        {"frame": 20, "orbit": [-10, 0]},
        {"frame": 21, "screenshot": "07_broken_still_running.png"},
        {"frame": 22, "edit": {"file": "shaders/lib/box_blur.glsl", "text": original_blur}},
        {"frame": 23, "sleep": 0.2},
        {"frame": 26, "screenshot": "08_fixed.png"},
        {"frame": 27, "write_camera": "camera_scene.yaml"},
        {"frame": 27, "select": "ao"},
        {"frame": 28, "screenshot": "09_inspect_ao.png"},
        {"frame": 28, "capture": "inspect"},
        {"frame": 29, "ui": True},
        {"frame": 31, "screenshot": "10_ui.png"},
        {"frame": 32, "quit": True},
    ]


@pytest.fixture(scope="module")
def viewed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    _need_view_extra()
    runner = _display_runner()
    tmp = tmp_path_factory.mktemp("view")
    shutil.copytree(ROOT / "pipelines", tmp / "pipelines")
    shutil.copytree(ROOT / "shaders", tmp / "shaders")
    original = (tmp / "shaders/lib/box_blur.glsl").read_text()
    (tmp / "script.yaml").write_text(json.dumps(_script(tmp, original)))  # JSON is YAML
    cmd = [*runner, sys.executable, "-m", "rgraph", "view", str(tmp / "pipelines/ssao.yaml"), "corner", "--size", "640x360",
           "--aov", "ao", "--script", str(tmp / "script.yaml"), "--report", str(tmp / "report.json")]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp)
    assert done.returncode == 0, done.stderr[-3000:]
    return tmp, json.loads((tmp / "report.json").read_text())


def _png(path: Path) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(path).convert("RGB"), np.float64) / 255.0


def _event(report: dict, path: str) -> dict:
    return next(e for e in report["events"] if any(p.endswith(path) for p in e.get("paths", [])))


def _exr_channel(path: Path, name: str) -> np.ndarray:
    from rgraph.images.exr import read_exr

    return read_exr(path).channel(name)


TOP = slice(0, 200)  # rows above the error overlay (bottom of the window)


def test_opens_ssao_on_corner(viewed: tuple[Path, dict]) -> None:
    tmp, report = viewed
    start = _png(tmp / "01_start.png")
    assert start.shape == (360, 640, 3) and start.mean() > 0.1
    assert report["frames"] == 33 and _event(report, "01_start.png")["errors"] == []


def test_scripted_orbit_changes_the_image(viewed: tuple[Path, dict]) -> None:
    tmp, _ = viewed
    assert np.abs(_png(tmp / "01_start.png") - _png(tmp / "02_orbit.png")).mean() > 0.02


def test_radius_change_changes_the_ao(viewed: tuple[Path, dict]) -> None:
    tmp, report = viewed
    before, after = _exr_channel(tmp / "ao_before.exr", "ao"), _exr_channel(tmp / "ao_radius.exr", "ao")
    assert np.abs(before - after).mean() > 0.01
    assert np.abs(_png(tmp / "03_ao.png") - _png(tmp / "04_ao_radius.png")).mean() > 0.005
    change = next(e for e in report["events"] if e["action"] == "set")
    assert change["result"] == "rebuild" and change["errors"] == []  # a define: recompiled


def test_shader_edit_on_disk_is_shown(viewed: tuple[Path, dict]) -> None:
    tmp, _ = viewed
    before, after = _png(tmp / "02_orbit.png"), _png(tmp / "05_shader_edit.png")
    assert before[..., 1].mean() < 1.0 * before[..., 0].mean()
    assert after[..., 1].mean() > 1.5 * after[..., 0].mean()  # the edited composition tints green


def test_broken_shader_shows_the_error_while_the_last_image_keeps_rendering(viewed: tuple[Path, dict]) -> None:
    tmp, report = viewed
    errors = _event(report, "06_broken.png")["errors"]
    assert errors and any("box_blur.glsl:" in e and "error" in e for e in errors), errors
    good, broken, moved = (_png(tmp / f) for f in ("05_shader_edit.png", "06_broken.png", "07_broken_still_running.png"))
    assert np.abs(good[TOP] - broken[TOP]).max() < 2 / 255  # the previous graph's image, unchanged above the overlay
    assert np.abs(good[300:] - broken[300:]).mean() > 0.02  # the overlay
    assert np.abs(broken[TOP] - moved[TOP]).mean() > 0.01  # and it keeps running: the orbit is shown
    assert _event(report, "07_broken_still_running.png")["errors"]


def test_fixing_the_shader_recovers(viewed: tuple[Path, dict]) -> None:
    tmp, report = viewed
    fixed, broken = _event(report, "08_fixed.png"), _event(report, "06_broken.png")
    assert fixed["errors"] == [] and fixed["rebuilds"] > broken["rebuilds"]
    img = _png(tmp / "08_fixed.png")
    assert img[..., 1].mean() > 1.5 * img[..., 0].mean()  # the green edit is still in place


def test_inspected_resource_matches_render_aov(viewed: tuple[Path, dict], tmp_path: Path) -> None:
    tmp, report = viewed
    assert _event(report, "09_inspect_ao.png")["selected"] == "ao_full"
    out = tmp_path / "render.exr"
    r = run_cli("render", str(tmp / "pipelines/ssao.yaml"), str(tmp / "camera_scene.yaml"), "-o", str(out), "--size", "640x360",
                "--aov", "ao", "--set", "ssao.radius=2.0", "-q")
    assert r.exit_code == 0, r.stderr
    from rgraph.images.compare import Tolerance, compare_images

    res = compare_images(str(tmp / "inspect.exr"), str(out), channels=["ao"])
    assert res.problems(Tolerance(max_abs=1e-3)) == [], res.summary()
    shown = _png(tmp / "09_inspect_ao.png")[..., 0]  # the window's grey 0..1 display of the AO
    assert np.abs(shown - np.clip(_exr_channel(out, "ao"), 0, 1)).max() < 1.5 / 255


def test_closing_releases_everything_and_overhead_is_small(viewed: tuple[Path, dict]) -> None:
    _, report = viewed
    assert report["live_objects_after_close"] == 0
    assert report["overhead"]["median_ms"] < 1.0, report["overhead"]
    assert report["counts"]["failures"] >= 1 and report["counts"]["rebuilds"] >= 3


# ------------------------------------------------------------- in process, no window


@pytest.mark.slow
def test_no_gl_object_leaks_over_100_reloads(tmp_path: Path) -> None:
    pytest.importorskip("moderngl")
    from rgraph.gl.context import live_object_count
    from rgraph.viewer.session import LiveSession

    shutil.copytree(ROOT / "pipelines", tmp_path / "pipelines")
    shutil.copytree(ROOT / "shaders", tmp_path / "shaders")
    blur = tmp_path / "shaders/lib/box_blur.glsl"
    good = blur.read_text()
    base = live_object_count()
    s = LiveSession(str(tmp_path / "pipelines/ssao.yaml"), "corner", (32, 18))
    s.run_frame()
    running = live_object_count()
    for i in range(100):
        blur.write_text(good + BROKEN if i % 10 == 5 else good)  # every tenth reload fails to compile
        ok = s.reload({"shaders", "pipeline"} if i % 2 else {"shaders"})
        assert ok == (i % 10 != 5)
        s.run_frame()
        assert live_object_count() == running
    assert s.counts["rebuilds"] == 90 and s.counts["failures"] == 10
    s.close()
    assert live_object_count() == base


def test_uniform_only_change_keeps_the_executor() -> None:
    pytest.importorskip("moderngl")
    from rgraph.viewer.session import LiveSession

    s = LiveSession(str(ROOT / "examples/fog/fog.yaml"), "corner", (64, 36))
    try:
        s.run_frame()
        before, ex = s.ex.read_texture(s.plan.color_output), s.ex
        assert s.set_params({"fog.density": 2.0}) and s.last_change == "uniforms" and s.ex is ex
        s.run_frame()
        assert np.abs(s.ex.read_texture(s.plan.color_output) - before).mean() > 0.01
        assert s.set_params({"fog.enabled": False}) and s.last_change == "rebuild"  # a when: flips
        assert not s.set_params({"fog.density": 99.0}) and "above the maximum" in s.errors[0].message
        assert s.ex is not ex and s.param_value("fog.density") == 2.0
    finally:
        s.close()


def test_camera_controller_and_write_back(tmp_path: Path) -> None:
    from rgraph.scene.load import load_scene
    from rgraph.viewer.camera import CameraController, write_scene_with_camera

    cam = load_scene("corner").camera
    c = CameraController(cam)
    assert np.allclose(c.position, cam.position) and np.allclose(c.target, cam.target)
    d = c.distance
    c.orbit(90, 20)
    assert np.isclose(np.linalg.norm(c.position - c.target), d)
    c.pan(0.1, 0.0)
    c.zoom(0.5)
    assert np.isclose(c.distance, d / 2)
    eye = c.position.copy()
    c.fly(dyaw_deg=30)  # turning in fly mode keeps the eye
    assert np.allclose(c.position, eye)
    c.fly(forward=1.0)
    assert np.isclose(np.linalg.norm(c.position - eye), 1.0)
    out = write_scene_with_camera("corner", c.camera(), tmp_path / "v.yaml")
    again = load_scene(str(out)).camera
    assert np.allclose(again.position, c.position, atol=1e-5) and np.allclose(again.target, c.target, atol=1e-5)
    c.reset()
    assert np.allclose(c.position, cam.position)


def test_script_formats(tmp_path: Path) -> None:
    from rgraph.core.errors import UsageError
    from rgraph.viewer.script import load_script

    (tmp_path / "s.jsonl").write_text('{"frame": 2, "orbit": [10, 0]}\n# a comment\n{"after": 3, "screenshot": "a.png"}\n')
    s = load_script(tmp_path / "s.jsonl")
    assert [(e.frame, e.action) for e in s.events] == [(2, "orbit"), (5, "screenshot")]
    assert s.events[1].value == str(tmp_path / "a.png") and s.due(4) == [s.events[0]] and s.due(5) == [s.events[1]]
    (tmp_path / "bad.jsonl").write_text('{"frame": 1, "orbit": [1, 0], "zoom": 2}\n')
    with pytest.raises(UsageError, match="exactly one action"):
        load_script(tmp_path / "bad.jsonl")


@pytest.mark.parametrize("event, message", [
    ({"zoom": "abc"}, "zoom must be a finite number"),
    ({"orbit": [1]}, "orbit [yaw, pitch] must be a list of 2 numbers"),
    ({"pan": [1, float("nan")]}, "pan [dx, dy] must be a finite number"),
    ({"fly": {"x": 1}}, "fly: unknown key 'x'"),
    ({"select": {"bogus": 1}}, "select: unknown key 'bogus'"),
    ({"select": {"resource": "ao", "mode": "heat"}}, "select mode must be one of"),
    ({"select": {"exposure": 1e6}}, "select exposure (stops) must be a finite number in [-64, 64]"),
    ({"select": {"channel": 7}}, "select channel (-1: all) must be a whole number in [-1, 3]"),
    ({"light": {"index": -1}}, "light index must be a whole number"),
    ({"light": {"color": [-1, 0, 0]}}, "light color must be a finite number in [0,"),
    ({"light": {"direction": [0, 0, 0]}}, "light direction must not be the zero vector"),
    ({"sleep": 1e9}, "sleep (seconds) must be a finite number in [0, 60]"),
    ({"ui": "yes"}, "ui must be true or false"),
    ({"set": [1, 2]}, "set takes a mapping"),
    ({"edit": {"file": "a.glsl"}}, "edit needs {file: PATH"),
    ({"screenshot": 3}, "screenshot needs a file path"),
    ({"key": "bogus"}, "key must be one of capture, reset, fly, ui, quit"),  # it was 'applied', and did nothing
    ({"quit": False}, "quit takes true"),  # it quit
    ({"frame": 3, "zoom": 2}, "an event has frame: N or after: N, not both"),  # after was ignored
    ({"after": True, "zoom": 2}, "after must be a whole number >= 0, got True"),
])
def test_a_malformed_script_value_is_located_before_the_first_frame(tmp_path: Path, event: dict, message: str) -> None:
    """Each of these ended a run with an internal error (or slept for 30 years) when its frame came."""
    from rgraph.core.errors import UsageError
    from rgraph.viewer.script import load_script

    (tmp_path / "s.jsonl").write_text('{"frame": 0, "orbit": [1, 0]}\n' + json.dumps({"after": 1, **event}) + "\n")
    with pytest.raises(UsageError) as err:
        load_script(tmp_path / "s.jsonl")
    d = err.value.diagnostics[0]
    assert (d.loc.line, d.rule) == (2, "bad-script") and message in d.message, d.text()
    (tmp_path / "s.yaml").write_text("- {frame: 0, orbit: [1, 0]}\n- " + json.dumps({"after": 1, **event}) + "\n")
    with pytest.raises(UsageError) as err:
        load_script(tmp_path / "s.yaml")
    assert err.value.diagnostics[0].loc.line == 2  # YAML scripts are located per event too


def test_script_values_come_back_normalised(tmp_path: Path) -> None:
    from rgraph.viewer.script import load_script

    (tmp_path / "s.yaml").write_text("- {fly: {yaw: 10, forward: 1}}\n- {select: ao}\n- {light: {index: 0, color: [1, 0.5, 0]}}\n"
                                     "- {key: capture}\n- {key: tab}\n- {select: {resource: depth, mode: false}}\n")
    fly, select, light, capture, tab, false_colour = load_script(tmp_path / "s.yaml").events
    assert fly.value == {"dyaw_deg": 10.0, "forward": 1.0} and select.value == {"resource": "ao"}
    assert light.value == {"index": 0, "color": (1.0, 0.5, 0.0)}
    assert (capture.value, tab.value) == ("c", "tab")  # docs/viewer.md's names, as the window's keys
    assert false_colour.value == {"resource": "depth", "mode": "false"}  # YAML's false: the false-colour mode


def test_script_outputs_that_cannot_be_written_are_failed_changes_and_late_events_are_errors(tmp_path: Path) -> None:
    """A write_camera, screenshot or capture into a file's 'folder' was an internal error (or ended the run);
    --report there failed only after the whole run; an event past --frames was dropped without a word."""
    _need_view_extra()
    (tmp_path / "afile").write_text("")
    script = [{"frame": 1, "write_camera": "afile/c.yaml"}, {"frame": 1, "screenshot": "afile/x.png"},
              {"frame": 2, "capture": "afile/y"}, {"frame": 3, "key": "capture"}]
    report = _offscreen(tmp_path, script, "64x36", 4)
    results = [(e["action"], e["result"]) for e in report["events"]]
    assert results == [("write_camera", "failed"), ("screenshot", "failed"), ("capture", "failed"), ("key", "applied")]
    assert all("afile" in e["errors"][0] and "script.yaml:" in e["errors"][0] for e in report["events"][:3])
    assert report["counts"]["failures"] == 3 and list(tmp_path.glob("rgraph-view-*.exr"))  # key: capture captured
    for args, words in ((["--frames", "4", "--report", "afile/r.json"], "--report:1:1: error: cannot write afile/r.json"),
                        (["--frames", "3", "--script", "late.yaml"], "this event is at frame 5, but the run has 3 frames")):
        (tmp_path / "late.yaml").write_text("- {frame: 5, zoom: 2}\n")
        done = subprocess.run([sys.executable, "-m", "rgraph", "view", "ssao", "corner", "--size", "64x36", "--offscreen",
                               *args], capture_output=True, text=True, timeout=300, cwd=tmp_path)
        assert done.returncode == 2 and words in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr


def _offscreen(tmp_path: Path, script: list[dict], size: str, frames: int) -> dict:
    """Run ``rgraph view --offscreen ssao corner`` (no display) with ``script`` in ``tmp_path``; its report."""
    return _offscreen_run(tmp_path, "ssao", "corner", script, size, frames)


def _offscreen_run(tmp_path: Path, pipeline: str, scene: str, script: list[dict], size: str, frames: int) -> dict:
    (tmp_path / "script.yaml").write_text(json.dumps(script))
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    cmd = [sys.executable, "-m", "rgraph", "view", pipeline, scene, "--size", size, "--offscreen", "--frames",
           str(frames), "--script", "script.yaml", "--report", "report.json"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    return dict(json.loads((tmp_path / "report.json").read_text()))


def _assert_shows_the_rendered_ao(tmp_path: Path, png: str) -> None:
    out = tmp_path / "render.exr"
    r = run_cli("render", "ssao", "corner", "-o", str(out), "--size", "320x180", "--aov", "ao", "-q")
    assert r.exit_code == 0, r.stderr
    shown = _png(tmp_path / png)
    assert shown.shape == (180, 320, 3)
    assert np.abs(shown[..., 0] - np.clip(_exr_channel(out, "ao"), 0, 1)).max() < 1.5 / 255


def test_a_script_naming_what_the_plan_lacks_is_a_failed_change_not_a_crash(tmp_path: Path) -> None:
    """Which lights and resources exist is known only while running (a reload may change them): a light
    index or resource that is not there is logged as a failed change at the event, and the run goes on."""
    _need_view_extra()
    script = [{"frame": 0, "light": {"index": 9, "intensity": 2}}, {"frame": 1, "select": "gbuf_albdo"},
              {"frame": 2, "edit": {"file": "missing/x.glsl", "append": "x"}}, {"frame": 3, "select": "ao"},
              {"frame": 4, "set": {"nosuch.param": 1}}]
    events = _offscreen(tmp_path, script, "64x36", 5)["events"]
    assert [e["result"] for e in events] == ["failed", "failed", "failed", "selected", "failed"]
    assert events[4]["errors"][0].startswith("script.yaml:1:") and "has no param 'nosuch.param'" in events[4]["errors"][0]
    assert "light 9: the scene has" in events[0]["errors"][0] and "script.yaml:1:" in events[0]["errors"][0]
    assert "(did you mean 'gbuf_albedo'?)" in events[1]["errors"][0]
    assert "edit " in events[2]["errors"][0] and events[3]["errors"] == []


def test_view_without_a_display_is_a_one_line_error(monkeypatch: pytest.MonkeyPatch) -> None:
    _need_view_extra()
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    r = run_cli("view", "ssao", "corner")
    assert r.exit_code == 2 and "needs a display" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_offscreen_viewer_shows_what_render_writes(tmp_path: Path) -> None:
    """``--offscreen`` (no display: an EGL context and a framebuffer) runs the same loop: what it shows of the
    AO is the AO ``render`` writes, and it closes with nothing alive."""
    _need_view_extra()
    script: list[dict] = [{"frame": 0, "ui": False}, {"frame": 0, "select": "ao"}, {"frame": 2, "screenshot": "ao.png"}]
    report = _offscreen(tmp_path, script, "320x180", 4)
    assert report["frames"] == 4 and report["live_objects_after_close"] == 0
    _assert_shows_the_rendered_ao(tmp_path, "ao.png")


def test_offscreen_viewer_needs_a_frame_count() -> None:
    _need_view_extra()
    r = run_cli("view", "ssao", "corner", "--offscreen")
    assert r.exit_code == 2 and "--frames" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_small_window_starts_with_its_panels_hidden(tmp_path: Path) -> None:
    """At 320x180 the two side panels (up to 250 px each, full height) covered the whole image: there they
    start hidden, so what shows is the image itself, as ``render`` writes it."""
    _need_view_extra()
    _offscreen(tmp_path, [{"frame": 0, "select": "ao"}, {"frame": 2, "screenshot": "ao.png"}], "320x180", 3)
    _assert_shows_the_rendered_ao(tmp_path, "ao.png")


def test_the_viewer_shows_the_shadows_render_writes(tmp_path: Path) -> None:
    """The viewer compiled its plan from the scene's features alone: the shadow passes had no light views
    and rendered from the main camera, and the image was exactly pbr's, without shadows."""
    _need_view_extra()
    report = _offscreen_run(tmp_path, "shadows", "sunlit", [{"frame": 2, "capture": "shown"}], "160x90", 3)
    assert report["live_objects_after_close"] == 0
    out = tmp_path / "render.exr"
    assert run_cli("render", "shadows", "sunlit", "-o", str(out), "--size", "160x90", "-q").exit_code == 0
    cmp = run_cli("compare", str(out), str(tmp_path / "shown.exr"), "--max-abs", "1e-3")
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr


def test_write_camera_writes_the_lights_as_edited(tmp_path: Path) -> None:
    """write_camera copied the scene's lights as the file had them: after a light edit, the written scene
    rendered another picture than the one on screen. Now it renders what the viewer showed."""
    _need_view_extra()
    script = [{"frame": 0, "orbit": [25, 10]}, {"frame": 0, "light": {"index": 0, "intensity": 0.3, "color": [1, 0.5, 0.2]}},
              {"frame": 2, "capture": "shown"}, {"frame": 2, "write_camera": "seen.yaml"}]
    report = _offscreen_run(tmp_path, "deferred", "corner", script, "160x90", 3)
    assert [e["result"] for e in report["events"]][-1] == "written"
    out = tmp_path / "render.exr"
    assert run_cli("render", "deferred", str(tmp_path / "seen.yaml"), "-o", str(out), "--size", "160x90", "-q").exit_code == 0
    cmp = run_cli("compare", str(out), str(tmp_path / "shown.exr"), "--max-abs", "1e-3")
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr


@pytest.mark.parametrize("event", [
    '{"frame": 1, "screenshot": "../_outside/x.png"}',
    '{"frame": 1, "write_camera": "/tmp/rgraph-escape/scene.yaml"}',
    '{"frame": 1, "edit": {"file": "../elsewhere.yaml", "append": "x: 1\\n"}}',
    '{"frame": 1, "capture": "sub/../../up"}',
])
def test_a_script_writes_only_inside_its_folder(tmp_path: Path, event: str) -> None:
    """edit, screenshot, capture and write_camera paths were written wherever they pointed (../, absolute),
    where extends/include/mesh paths are refused: now the same rule, one located line."""
    from rgraph.core.errors import UsageError
    from rgraph.viewer.script import load_script

    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "s.jsonl").write_text(event + "\n")
    with pytest.raises(UsageError) as exc:
        load_script(tmp_path / "run" / "s.jsonl")
    [d] = exc.value.diagnostics
    assert d.rule == "path-escape" and (d.loc.line, d.loc.col) == (1, 1) and "outside the script's folder" in d.message
    allowed = load_script(tmp_path / "run" / "s.jsonl", allow_paths=[tmp_path, "/tmp"])  # where --allow-path says
    assert len(allowed.events) == 1


def test_the_inspector_shows_a_dash_until_a_timer_reports() -> None:
    """Never a 0.00 that was not measured: '—' before any timer result, 'once' for a first-frame pass that
    has run (later frames time nothing), the median otherwise."""
    from rgraph.viewer.inspector import PassRow, TimingRing

    ring = TimingRing(3, window=4)
    assert np.isnan(ring.medians()).all()
    assert [PassRow("a", "raster", float(m)).label for m in ring.medians()] == ["—"] * 3
    ring.row()[:] = [0.25, 0.0, float("nan")]
    ring._at = -1  # recompute now (it does every 8 frames)
    med = ring.medians()
    rows = [PassRow("g", "raster", float(med[0])), PassRow("lut", "compute", float(med[1]), once=True),
            PassRow("x", "compute", float(med[2]))]
    assert [r.label for r in rows] == ["0.25", "once", "—"]


def test_a_scripts_sleeps_are_bounded_in_sum(tmp_path: Path) -> None:
    """Each sleep was at most 60 s, but a script of many slept for hours: their sum is bounded too."""
    from rgraph.core.errors import UsageError
    from rgraph.viewer.script import load_script

    (tmp_path / "s.jsonl").write_text('{"sleep": 60}\n' * 5 + '{"sleep": 0.5}\n')
    with pytest.raises(UsageError) as exc:
        load_script(tmp_path / "s.jsonl")
    [d] = exc.value.diagnostics
    assert (d.loc.line, d.rule) == (6, "bad-script") and "sleeps add up to more than 300 s" in d.message
    (tmp_path / "s.jsonl").write_text('{"sleep": 60}\n' * 5)
    assert len(load_script(tmp_path / "s.jsonl").events) == 5


def test_script_file_writes_are_bounded_and_atomic(tmp_path: Path) -> None:
    """An edit reads only a regular file of bounded size (a link to /dev/zero read 2.6 GB), makes no file
    larger than that, and a script's writes have a budget (repeated appends rewrote the growing file: 0.2 MB
    of script wrote 30 MB); each write replaces the file whole, leaving no temporary beside it."""
    from rgraph.core.errors import Loc, UsageError
    from rgraph.core.limits import MAX_FILE_BYTES
    from rgraph.viewer.script_files import WriteBudget, read_bounded

    loc = Loc("s.yaml", 3, 1)
    (tmp_path / "zero").symlink_to("/dev/zero")
    (tmp_path / "big").write_bytes(b"x" * (MAX_FILE_BYTES + 1))
    for name, words in (("zero", "not a regular file"), ("big", "larger than 4 MiB"), ("nope", "No such file")):
        with pytest.raises(UsageError) as exc:
            read_bounded(tmp_path / name, loc, "edit")
        assert words in str(exc.value) and str(exc.value).startswith("s.yaml:3:1: error: edit ")
    budget = WriteBudget(total=1000)
    budget.write(tmp_path / "a.txt", "y" * 600, loc, "edit")
    with pytest.raises(UsageError, match="all a script may write"):
        budget.write(tmp_path / "a.txt", "y" * 600, loc, "edit")
    with pytest.raises(UsageError, match="more than the 4 MiB a script may write to one file"):
        WriteBudget().write(tmp_path / "b.txt", "z" * (MAX_FILE_BYTES + 1), loc, "edit")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "big", "zero"]
    assert (tmp_path / "a.txt").read_text() == "y" * 600


def test_write_camera_after_an_edit_broke_the_scene_is_a_failed_change(tmp_path: Path) -> None:
    """write_camera after an edit made the scene's YAML invalid (ParserError) or a list (TypeError) was an
    internal error: a failed change at its event, and the run goes on."""
    _need_view_extra()
    shutil.copy(ROOT / "scenes" / "corner.yaml", tmp_path / "scene.yaml")
    script: list[dict] = [{"frame": 1, "edit": {"file": "scene.yaml", "text": "camera: [\n"}},
                          {"frame": 1, "write_camera": "a.yaml"},
                          {"frame": 2, "edit": {"file": "scene.yaml", "text": "- 1\n- 2\n"}},
                          {"frame": 2, "write_camera": "b.yaml"}, {"frame": 3, "zoom": 0.9}]
    events = _offscreen_run(tmp_path, "deferred", "scene.yaml", script, "64x36", 4)["events"]
    cams = [e for e in events if e["action"] == "write_camera"]
    assert [e["result"] for e in cams] == ["failed", "failed"]
    assert "is no longer valid YAML" in cams[0]["errors"][-1] and "script.yaml:" in cams[0]["errors"][-1]
    assert "no longer a scene mapping" in cams[1]["errors"][-1]
    assert not (tmp_path / "a.yaml").exists() and not (tmp_path / "b.yaml").exists()


def test_a_script_edit_is_bounded_before_it_is_made(tmp_path: Path) -> None:
    """A replace of an empty or frequent text grew a 4 MiB file to gigabytes in memory before its size was
    checked; a named pipe blocked the edit's open forever. Both are failed changes at once now."""
    from rgraph.core.errors import Loc, UsageError
    from rgraph.viewer.script_files import bounded_replace, read_bounded

    loc = Loc("s.yaml", 2, 1)
    with pytest.raises(UsageError, match="non-empty text to replace"):
        bounded_replace("abc", "", "x", tmp_path / "f", loc)
    with pytest.raises(UsageError, match=r"the result would be 1200 MiB"):
        bounded_replace("a" * (4 << 20), "a", "b" * 300, tmp_path / "f", loc)
    assert bounded_replace("a-a", "a", "bb", tmp_path / "f", loc) == "bb-bb"
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(UsageError, match="not a regular file"):
        read_bounded(tmp_path / "fifo", loc, "edit")  # returns at once: no writer is waited for
