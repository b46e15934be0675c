"""The public Python API: docs/python-api.md's example runs, one Renderer serves many renders without leaking GL
objects, its images equal the CLI's, and `compare` is strict unless told otherwise."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT, run_cli

import rgraph
from rgraph.gl.context import live_object_count


def _readme_block(name: str) -> str:
    text = (ROOT / "docs" / "python-api.md").read_text()
    m = re.search(rf"<!-- docs-example: {name}\b.*?-->\n```python\n(.*?)```", text, re.S)
    assert m, f"docs/python-api.md has no example block {name!r}"
    return m.group(1)


def test_readme_api_example_runs(tmp_path) -> None:
    # in its own process and folder, as a user would run it
    script = tmp_path / "example.py"
    script.write_text(_readme_block("api"))
    res = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert res.stdout.splitlines()[0] == "(180, 320, 4) (180, 320, 1)"
    assert (tmp_path / "corner.exr").stat().st_size > 0 and (tmp_path / "corner.png").read_bytes()[:4] == b"\x89PNG"


def test_public_names_resolve_and_are_typed() -> None:
    for name in rgraph.__all__:
        assert getattr(rgraph, name) is not None
    assert (ROOT / "rgraph" / "py.typed").is_file()
    assert re.fullmatch(r"\d+\.\d+\.\d+.*", rgraph.__version__)


def test_twenty_renders_share_one_context_and_leak_nothing() -> None:
    with rgraph.Renderer(size=(48, 27), max_executors=2) as r:
        first = r.render("ssao", "corner", aovs=["ao"])
        live_after_one = live_object_count()
        for i in range(19):
            frame = r.render("ssao", "corner", set={"ssao.samples": 8 + 8 * (i % 3)}, aovs=["ao"])
            assert np.isfinite(frame["color"]).all()
        # at most two executors alive at once, whatever was rendered
        assert live_object_count() <= 2 * live_after_one
        again = r.render("ssao", "corner", aovs=["ao"])
        np.testing.assert_array_equal(again["color"], first["color"])
    assert live_object_count() == 0


def test_frame_is_a_mapping_with_plan_timings_and_previews() -> None:
    with rgraph.Renderer(size=(40, 24)) as r:
        f = r.render("deferred", "default", aovs=["N", "Z"])
    assert list(f) == ["color", "N", "Z"] and f["N"].shape == (24, 40, 3) and f["color"].dtype == np.float32
    assert f.channels("N") == ["N.X", "N.Y", "N.Z"] and f.channels("color") == ["R", "G", "B", "A"]
    assert [t.name for t in f.timings] == [p.name for p in f.plan.passes]
    assert f._repr_png_()[:4] == b"\x89PNG" and f.preview().shape == (24, 40, 3)


def test_api_images_equal_the_cli_with_compare_defaults(tmp_path) -> None:
    cli_exr, api_exr = tmp_path / "cli.exr", tmp_path / "api.exr"
    res = run_cli("render", "ssao", "corner", "-o", str(cli_exr), "--size", "64x36", "--set", "ssao.samples=16",
                  "--aov", "ao", "-q")
    assert res.exit_code == 0, res.stderr
    with rgraph.Renderer(size=(64, 36)) as r:
        r.render("ssao", "corner", set={"ssao.samples": 16}, aovs=["ao"]).save_exr(api_exr)
    cmp = run_cli("compare", str(cli_exr), str(api_exr))
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr


def test_pipelines_and_scenes_as_python_data(tmp_path) -> None:
    scene = {"camera": {"position": [0, 2, 3], "target": [0, 0, 0]}, "ambient": [0, 0, 0],
             "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 1.0}],
             "materials": {"m": {"model": "lambert", "albedo": [0.6, 0.6, 0.6]}},  # 153/255: exact in rgba8
             "objects": [{"shape": {"type": "plane", "size": [10, 10]}, "material": "m"}]}
    pipeline = rgraph.load_pipeline("deferred").model  # a pydantic model works as well as a dict
    with rgraph.Renderer(size=(32, 18)) as r:
        f = r.render(pipeline, scene, set={"hdr_format": "rgba32f"})
    # a Lambert plane facing a unit light straight down: albedo / pi * 1 * cos(0)
    centre = f["color"][9, 16, :3]
    np.testing.assert_allclose(centre, 0.6 / np.pi, rtol=1e-5)
    with pytest.raises(rgraph.SceneError) as e:
        rgraph.Renderer().scene({"objects": [{"shape": {"type": "cube"}}]})
    assert e.value.diagnostics[0].loc.file == "<scene>" and e.value.diagnostics[0].rule == "bad-enum"


@pytest.fixture(scope="module")
def images(tmp_path_factory):
    d = tmp_path_factory.mktemp("cmp")
    with rgraph.Renderer(size=(32, 18)) as r:
        f = r.render("deferred", "default", aovs=["Z"])
    import OpenImageIO as oiio

    from rgraph.images.exr import write_channels, write_exr

    write_exr(d / "a.exr", f.color, f.aovs)
    write_exr(d / "plain.exr", f.color, {})
    for name, delta in (("red", 0.5), ("tiny", 1e-5)):
        c = f.color.copy()
        c[..., 0] += delta
        write_exr(d / f"{name}.exr", c, f.aovs)
    one = f.color.copy()
    one[3, 4, 1] += 0.25  # a single value
    write_exr(d / "one.exr", one, f.aovs)
    write_channels(d / "nan.exr", np.full((18, 32, 1), np.nan, np.float32), ["R"])
    assert oiio.ImageInput.open(str(d / "a.exr")) is not None
    return d


def test_compare_is_strict_by_default(images) -> None:
    same = run_cli("compare", str(images / "a.exr"), str(images / "a.exr"))
    assert same.exit_code == 0
    for changed in ("red", "tiny", "one"):
        res = run_cli("compare", str(images / "a.exr"), str(images / f"{changed}.exr"))
        assert res.exit_code == 1, changed
        assert "the default, strict tolerance" in res.stderr and res.stderr.count("\n") == 1


def test_tolerances_loosen_it_and_name_what_failed(images) -> None:
    a, red, tiny = (str(images / f"{n}.exr") for n in ("a", "red", "tiny"))
    assert run_cli("compare", a, tiny, "--max-abs", "1e-4").exit_code == 0
    res = run_cli("compare", a, red, "--max-mean", "0.01")
    assert res.exit_code == 1 and "mean error" in res.stderr and "--max-mean 0.01" in res.stderr
    assert run_cli("compare", a, red, "--max-mean", "1").exit_code == 0
    res = run_cli("compare", a, red, "--max-fail-ratio", "0.5")
    assert res.exit_code == 1 and "--max-fail-ratio" in res.stderr


@pytest.mark.parametrize("flags, words", [(["--max-mean", "nan"], "--max-mean must be a finite number"),
                                          (["--max-fail-ratio", "5"], "--max-fail-ratio is a fraction of the pixels")])
def test_compare_refuses_meaningless_tolerances(images, flags, words) -> None:
    res = run_cli("compare", str(images / "a.exr"), str(images / "red.exr"), *flags)
    assert res.exit_code == 2 and words in res.stderr


@pytest.mark.parametrize("diff, words", [("a.exr", "is image A: writing the difference there would destroy it"),
                                         ("red.exr", "is image B"), ("d.txt", "written as .exr or .png")])
def test_compare_never_writes_its_difference_over_an_input(images, tmp_path, diff, words) -> None:
    """``--diff A.exr`` replaced A with the difference image."""
    a, b = tmp_path / "a.exr", tmp_path / "red.exr"
    a.write_bytes((images / "a.exr").read_bytes())
    b.write_bytes((images / "red.exr").read_bytes())
    before = a.read_bytes(), b.read_bytes()
    res = run_cli("compare", str(a), str(b), "--diff", str(tmp_path / diff))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and words in lines[0] and lines[0].endswith("[bad-output]"), lines
    assert (a.read_bytes(), b.read_bytes()) == before and not (tmp_path / "d.txt").exists()


def test_frames_write_only_what_their_names_say(tmp_path) -> None:
    """OpenImageIO picks a format by extension: ``save_exr("x.txt")`` failed naming the temporary file,
    and ``png("x.jpg")`` wrote PNG bytes under a JPEG name."""
    with rgraph.Renderer(size=(8, 8)) as r:
        f = r.render("deferred", "default")
    for write, name, words in ((f.save_exr, "x.txt", "an EXR is written to a .exr file"),
                               (f.png, "y.jpg", "a PNG is written to a .png file")):
        with pytest.raises(rgraph.RGraphError) as e:
            write(str(tmp_path / name))
        assert words in str(e.value) and e.value.diagnostics[0].rule == "bad-output"
        assert list(tmp_path.iterdir()) == []


def test_compare_channels_both_have(images) -> None:
    a, plain = str(images / "a.exr"), str(images / "plain.exr")
    res = run_cli("compare", a, plain)  # strict: a channel only one image has is a difference
    assert res.exit_code == 1 and "only in the first Z" in res.stdout and "different channels" in res.stderr
    assert run_cli("compare", a, plain, "--max-abs", "0").exit_code == 0  # the common channels are equal
    nan = run_cli("compare", a, str(images / "nan.exr"), "--max-abs", "1")
    assert nan.exit_code == 1 and "non-finite" in nan.stderr


TINT = """#version 430 core
in vec2 v_uv;
uniform sampler2D u_src;
uniform float u_gain;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(texture(u_src, v_uv).rgb * u_gain, 1.0); }
"""


def _tint_pipeline(**tint: object) -> dict:
    return {"version": 1, "extends": "deferred", "resources": {"out": {"type": "texture", "format": "rgba16f"}},
            "passes": {"tint": {"kind": "fullscreen", "fragment": "tint.frag", "samplers": {"u_src": "hdr"},
                                "uniforms": {"u_gain": 2.0}, "color": [{"target": "out"}], **tint}},
            "outputs": {"color": "out"}}


def test_a_pipeline_as_data_finds_its_shaders_in_base_dir_and_errors_name_key_paths(tmp_path, monkeypatch) -> None:
    """A mapping has no file: its shaders resolve against ``base_dir`` (not wherever the process happens to
    be), and a mistake is located by key path (``<pipeline>:passes.tint.uniforms.u_gian``), not by a line of
    YAML text the user never saw."""
    (tmp_path / "tint.frag").write_text(TINT)
    monkeypatch.chdir(Path(rgraph.__file__).parent)  # somewhere without tint.frag
    with rgraph.Renderer(size=(16, 9)) as r:
        base = r.render("deferred", "default")["color"]
        tinted = r.render(_tint_pipeline(), "default", base_dir=tmp_path)["color"]
        np.testing.assert_allclose(tinted[..., :3], np.minimum(base[..., :3] * 2, 65504), rtol=2e-3, atol=1e-3)
        with pytest.raises(rgraph.RGraphError) as e:
            r.render(_tint_pipeline(uniforms={"u_gian": 2.0}), "default", base_dir=tmp_path)
        (d,) = e.value.diagnostics
        assert str(d.loc) == "<pipeline>:passes.tint.uniforms.u_gian" and "did you mean 'u_gain'" in d.message
        with pytest.raises(rgraph.RGraphError) as e:
            r.render(_tint_pipeline(kind="fullscren"), "default", base_dir=tmp_path)
        assert [str(d.loc) for d in e.value.diagnostics] == ["<pipeline>:passes.tint.kind"]
        with pytest.raises(rgraph.SceneError) as e:
            r.scene({"objects": [{"shape": {"type": "sphere"}, "material": {"model": "pbr", "roughness": 3}}]})
        assert e.value.diagnostics[0].text().startswith("<scene>:objects[0].material.roughness: error: the material "
                                                        "of object 0: roughness must be in [0, 1], got 3")


@pytest.mark.parametrize("kwargs, words", [
    ({"camera": "front"}, "camera must be a Camera or a mapping"),
    ({"camera": {"position": [0, 0, 0], "target": [0, 0, 0]}}, "camera position and target coincide"),
    ({"aovs": [1]}, 'aovs must be a list of AOV names or "all"'),
    ({"frames": "2"}, "frames must be a whole number, got str '2'"),
    ({"size": (64.5, 32)}, "size must be (width, height) in whole pixels"),
    ({"base_dir": 5}, "base_dir must be a folder"),
    ({"set": [1]}, "set must be a mapping"),
    ({"pipeline": 42}, "pipeline must be a file, a built-in name, a mapping or a model, got int 42"),
    ({"scene": [1, 2, 3]}, "scene must be a file, a built-in name, a mapping or a model, got list"),
])
def test_api_arguments_of_the_wrong_kind_are_usage_errors(kwargs: dict, words: str) -> None:
    """They were AttributeError and TypeError from deep inside (a camera as a dict, frames="2"), or
    silently something else (size 64.5 cut to 64)."""
    args = {"pipeline": "deferred", "scene": "default", **kwargs}
    with rgraph.Renderer(size=(8, 8)) as r:
        with pytest.raises(rgraph.RGraphError) as e:
            r.render(args.pop("pipeline"), args.pop("scene"), **args)
    assert words in str(e.value) and "Traceback" not in str(e.value)


def test_api_takes_a_camera_as_a_mapping_and_one_aov_by_name() -> None:
    """``camera={...}`` is the scene file's camera: (rgraph.Camera is public); ``aovs="albedo"`` is that
    AOV, not its letters."""
    view = {"position": [0.0, 3.0, 4.0], "target": [0.0, 0.0, 0.0], "fov": 50.0}
    with rgraph.Renderer(size=(16, 9)) as r:
        as_dict = r.render("deferred", "default", camera=view, aovs="albedo")
        as_model = r.render("deferred", "default", camera=rgraph.Camera(**view))
        scene_own = r.render("deferred", "default")
    assert list(as_dict) == ["color", "albedo"]
    np.testing.assert_array_equal(as_dict["color"], as_model["color"])
    assert not np.array_equal(as_dict["color"], scene_own["color"])


def _exr_with(path, pixels: np.ndarray, origin: tuple[int, int] = (0, 0), parts: list[np.ndarray] | None = None) -> None:
    """An EXR written with OpenImageIO directly: a shifted data window, or several parts."""
    import OpenImageIO as oiio

    images = [pixels, *(parts or [])]
    specs = []
    for img in images:
        spec = oiio.ImageSpec(img.shape[1], img.shape[0], img.shape[2], oiio.FLOAT)
        spec.x, spec.y = origin
        specs.append(spec)
    out = oiio.ImageOutput.create(str(path))
    assert out is not None, oiio.geterror()
    assert out.open(str(path), specs)
    for i, img in enumerate(images):
        if i:
            assert out.open(str(path), specs[i], "AppendSubimage")
        assert out.write_image(np.ascontiguousarray(img))
    out.close()


def test_compare_refuses_what_it_cannot_compare_whole(tmp_path) -> None:
    """A strict compare passed two different EXRs: one whose data window was shifted (the same values,
    elsewhere) and a two-part file whose second part differed (only part 0 was read)."""
    img = np.random.default_rng(1).random((8, 12, 3)).astype(np.float32)
    _exr_with(tmp_path / "a.exr", img)
    _exr_with(tmp_path / "shifted.exr", img, origin=(1, 0))
    _exr_with(tmp_path / "two.exr", img, parts=[img + 1])
    res = run_cli("compare", str(tmp_path / "a.exr"), str(tmp_path / "shifted.exr"))
    assert res.exit_code == 2 and "data window starts at (1, 0)" in res.stderr and res.stderr.endswith("[size-mismatch]\n")
    res = run_cli("compare", str(tmp_path / "two.exr"), str(tmp_path / "two.exr"))
    assert res.exit_code == 2 and "a multi-part image (2 parts)" in res.stderr and res.stderr.endswith("[multi-part]\n")


def test_compare_in_blocks_gives_the_whole_images_figures(tmp_path, monkeypatch) -> None:
    """Compared a block of rows at a time (a 16384^2 RGBA pair took ~46 bytes a value): the same mean, RMS,
    max and its pixel, and fail ratio as the whole arrays, wherever the blocks fall."""
    import rgraph.images.compare as compare
    from rgraph.images.exr import write_channels

    rng = np.random.default_rng(2)
    a = rng.random((37, 23, 3)).astype(np.float32)
    b = a + rng.normal(0, 0.01, a.shape).astype(np.float32)
    b[30, 5, 2] += 0.5
    write_channels(tmp_path / "a.exr", a, ["R", "G", "B"])
    write_channels(tmp_path / "b.exr", b, ["R", "G", "B"])
    monkeypatch.setattr(compare, "_CHUNK_VALUES", 23 * 3 * 4)  # four rows a block
    r = compare.compare_images(str(tmp_path / "a.exr"), str(tmp_path / "b.exr"))
    d = np.abs(a.astype(np.float64) - b.astype(np.float64))
    assert r.mean == pytest.approx(d.mean(), rel=1e-12) and r.rms == pytest.approx(np.sqrt((d ** 2).mean()), rel=1e-12)
    y, x, c = np.unravel_index(int(np.argmax(d)), d.shape)
    assert r.max == pytest.approx(d.max()) and r.max_pixel == (int(x), int(y)) and r.max_channel == "RGB"[c]
    assert r.fail_ratio == pytest.approx(float((d > 1e-2).any(axis=2).mean()))


def test_allow_paths_given_as_one_string_is_one_folder(tmp_path) -> None:
    """Renderer(allow_paths="DIR") was iterated per character: "/" was allowed, and extends read any file."""
    import rgraph

    (tmp_path / "secret").mkdir()
    (tmp_path / "secret" / "s.yaml").write_text("password_is_hunter2: 1\n")
    (tmp_path / "proj").mkdir()
    (tmp_path / "proj" / "p.yaml").write_text("version: 1\nextends: ../secret/s.yaml\n")
    r = rgraph.Renderer(allow_paths=str(tmp_path / "elsewhere"))
    assert r.allow_paths == [str(tmp_path / "elsewhere")]
    with pytest.raises(rgraph.PipelineError) as exc:
        r.pipeline(str(tmp_path / "proj" / "p.yaml"))
    assert exc.value.diagnostics[0].rule == "include-escape" and "hunter2" not in str(exc.value)


def test_numpy_values_and_paths_in_a_mapping_are_plain_values() -> None:
    """numpy numbers and arrays (and Path objects) in a scene or camera mapping were a raw RepresenterError;
    an object no file could hold is one located line."""
    import rgraph

    scene = {"camera": {"position": np.array([0.0, 2.0, 5.0]), "target": (np.float32(0), 0, 0), "fov": np.float64(45)},
             "lights": [{"type": "point", "position": [0, 3, 0], "intensity": np.int64(5)}],
             "objects": [{"shape": {"type": "sphere"}, "material": {"model": "lambert"}}]}
    with rgraph.Renderer(size=(32, 18)) as r:
        plain = {**scene, "camera": {"position": [0.0, 2.0, 5.0], "target": [0, 0, 0], "fov": 45.0},
                 "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 5}]}
        assert np.array_equal(r.render("deferred", scene)["color"], r.render("deferred", plain)["color"])
        with pytest.raises(rgraph.RGraphError) as exc:
            r.render("deferred", {**scene, "camera": {"position": object()}})
    assert exc.value.diagnostics[0].rule == "bad-value" and len(str(exc.value).splitlines()) == 1


def test_api_errors_speak_python_not_cli(tmp_path) -> None:
    """From the API: a bad `set` is located at `set` (it said --set:1:1), a tolerance by its field name, a bad
    Camera one line (pydantic's multi-line ValidationError with a URL), a missing image names those there
    are, the params are values, and a closed renderer says so (it silently reopened)."""
    import ast

    import rgraph
    from rgraph.images.compare import CompareResult

    with rgraph.Renderer(size=(16, 9)) as r:
        with pytest.raises(rgraph.PipelineError) as exc:
            r.render("deferred", "default", set={"hdr_format": "rgba32f", "nope": 1})
        assert str(exc.value) == "set['nope']: error: the pipeline pipelines/deferred.yaml has no param 'nope' [bad-set]"
        with pytest.raises(rgraph.PipelineError) as exc:
            r.plan("deferred", set={"hdr_format": "rgba1f"})
        assert str(exc.value).startswith("set['hdr_format']: error: ")
    # the CLI says which --set, by its place on the command line
    res = run_cli("render", "deferred", "default", "-o", str(tmp_path / "x.exr"), "--set", "hdr_format=rgba32f", "--set", "nope=1")
    assert res.exit_code == 2
    assert res.stderr.strip() == "--set:2:1: error: the pipeline pipelines/deferred.yaml has no param 'nope' [bad-set]"
    with rgraph.Renderer(size=(16, 9)) as r:
        f = r.render("deferred", "default")
        with pytest.raises(KeyError) as missing:
            f["ao"]
        assert "it has color" in str(missing.value) and "aovs=['ao']" in str(missing.value)
        assert isinstance(f.metadata["params"], dict) and f.metadata["params"]["hdr_format"] == "rgba16f"
    with pytest.raises(rgraph.UsageError) as closed:
        r.render("deferred", "default")
    assert closed.value.diagnostics[0].rule == "closed"
    with pytest.raises(rgraph.SceneError) as cam:
        rgraph.Camera(fov=500)
    assert str(cam.value) == "Camera:fov: error: Input should be less than 179 [bad-value]"
    res = CompareResult(["R"], 0.5, 0.5, 0.5, (0, 0), "R", 0.0, 0, 1, 1, [], [])
    assert res.problems(rgraph.Tolerance(max_mean=1e-3)) == ["mean error 0.5 > max_mean 0.001"]
    assert res.problems(rgraph.Tolerance(max_mean=1e-3), cli=True) == ["mean error 0.5 > --max-mean 0.001"]
    tree = ast.parse((Path(rgraph.__file__)).read_text())
    [value] = [n.value for n in tree.body if isinstance(n, ast.Assign) and any(getattr(t, "id", "") == "__all__" for t in n.targets)]
    assert isinstance(value, ast.List) and all(isinstance(e, ast.Constant) for e in value.elts)  # mypy --strict reads it
    assert sorted(rgraph.__all__) == sorted([*rgraph._EXPORTS, "__version__"])


def test_compare_takes_frames_and_arrays_and_refuses_exr_against_png(tmp_path) -> None:
    import rgraph

    with rgraph.Renderer(size=(32, 18)) as r:
        f = r.render("deferred", "default", aovs=["N"])
    f.save_exr(tmp_path / "f.exr")
    same = rgraph.compare_images(f, str(tmp_path / "f.exr"))
    assert same.max == 0.0 and same.channels[:4] == ["R", "G", "B", "A"] and "N.X" in same.channels
    moved = f["color"].copy()
    moved[2, 3, 0] += 0.5
    r2 = rgraph.compare_images(f["color"], moved)
    assert r2.max == pytest.approx(0.5) and r2.max_pixel == (3, 2) and r2.max_channel == "R"
    f.save_exr(tmp_path / "f.exr")
    from rgraph.images.display import write_png
    write_png(tmp_path / "f.png", f.preview())
    res = run_cli("compare", str(tmp_path / "f.exr"), str(tmp_path / "f.png"))
    assert res.exit_code == 2 and res.stderr.strip().endswith("[mixed-encoding]")


def test_built_in_files_are_named_without_machine_paths_and_listed_when_missing(tmp_path, monkeypatch) -> None:
    """From any folder (an installed wheel's built-ins live in site-packages) a built-in is named by its place
    among the built-ins, in plans, frames' metadata and the EXR header; a name that is none lists them."""
    import rgraph

    monkeypatch.chdir(tmp_path)
    with rgraph.Renderer(size=(16, 9)) as r:
        f = r.render("deferred", "default")
    assert f.metadata["pipeline"] == "pipelines/deferred.yaml" and f.metadata["scene"] == "scenes/default.yaml"
    res = run_cli("render", "nosuch", "default", "-o", str(tmp_path / "o.exr"))
    assert res.exit_code == 2 and "built-in: bloom, deferred," in res.stderr and "visibility" in res.stderr
