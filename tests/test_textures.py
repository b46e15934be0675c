"""Textures with a shape — mip chains, cube maps, 2D arrays — and the views passes take of them: each
(mip, layer) ordered and versioned on its own, written and read on llvmpipe, checked against numpy."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from rgraph import PipelineError, compile_plan, load_pipeline
from rgraph.compiler.plan import Plan
from rgraph.gl.executor import Executor
from rgraph.scene.gpu_view import SceneGPUView
from rgraph.scene.load import load_scene

SHADERS = Path(__file__).parent / "pipelines" / "shaders"
CHAIN = 7  # a 64x32 texture's levels down to 1x1


def _pipeline(resources: dict[str, Any], passes: dict[str, Any], output: str = "out") -> dict[str, Any]:
    return {"version": 1, "resources": {"out": {"type": "texture", "format": "rgba16f", "size": [12, 2]}, **resources},
            "passes": passes, "outputs": {"color": output}}


def _chain_pipeline(sampled_mip: str = "${repeat.index}", shown: int | None = None) -> dict[str, Any]:
    """Level 0 filled by a compute pass, each next level averaged from the one before by a repeated pass,
    the chain (or one level of it) shown: the downsample chain of a bloom or a Hi-Z pyramid."""
    return _pipeline(
        {"chain": {"type": "texture", "format": "rgba16f", "size": [64, 32], "mips": "full"}},
        {
            "fill": {"kind": "compute", "compute": "pattern.comp", "images": {"u_out": {"image": "chain", "access": "write"}},
                     "dispatch": {"over": "chain"}},
            "down": {"kind": "compute", "compute": "downsample.comp", "repeat": {"count": CHAIN - 1},
                     "samplers": {"u_src": {"texture": "chain", "mip": sampled_mip}},
                     "images": {"u_dst": {"image": "chain", "access": "write", "mip": "${repeat.index + 1}"}},
                     "dispatch": {"over": "chain", "mip": "${repeat.index + 1}"}},
            "show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}],
                     "samplers": {"u_src": {"texture": "chain", **({"mip": shown} if shown is not None else {})}}},
        })


def _compile(data: dict[str, Any]) -> Plan:
    return compile_plan(load_pipeline(data, base_dir=SHADERS), size=(64, 32))


def _run(plan: Plan) -> Executor:
    ex = Executor(plan, SceneGPUView(load_scene("default")))
    ex.run_frame()
    return ex


def _box_chain(level0: np.ndarray) -> list[np.ndarray]:
    out = [level0.astype(np.float64)]
    while out[-1].shape[0] > 1 or out[-1].shape[1] > 1:
        a = out[-1]
        h, w = max(1, a.shape[0] // 2), max(1, a.shape[1] // 2)
        a = a[: h * 2 if a.shape[0] > 1 else 1, : w * 2 if a.shape[1] > 1 else 1]
        a = a.reshape(h, a.shape[0] // h, w, a.shape[1] // w, -1).mean(axis=(1, 3))
        out.append(a)
    return out


def test_a_mip_chain_written_level_by_level_equals_the_box_average() -> None:
    plan = _compile(_chain_pipeline())
    assert plan.resources["chain"].mips == CHAIN
    assert plan.resources["chain"].nbytes == 8 * sum(max(1, 64 >> m) * max(1, 32 >> m) for m in range(CHAIN))
    ex = _run(plan)
    try:
        levels = [ex.read_texture("chain", mip=m) for m in range(CHAIN)]
        shown = ex.read_texture("out")
    finally:
        ex.close()
    # each level from the GPU's level above it (fp16 storage rounds each step): every level of the chain
    for m in range(1, CHAIN):
        want = _box_chain(levels[m - 1])[1]
        assert levels[m].shape == want.shape
        np.testing.assert_allclose(levels[m], want, atol=2e-3)
    # and the whole chain against level 0 in float64
    np.testing.assert_allclose(levels[-1], _box_chain(levels[0])[-1], atol=5e-3)
    assert shown.shape == (2, 12, 4)


def test_a_view_of_one_level_reads_that_level_and_culls_the_levels_after_it() -> None:
    """``show`` reads mip 3 alone: the passes making mips 4.. feed nothing, and are culled."""
    plan = _compile(_chain_pipeline(shown=3))
    assert [p.name for p in plan.passes] == ["fill", "down.0", "down.1", "down.2", "show"]
    assert {c.name for c in plan.culled} == {"down.3", "down.4", "down.5"}
    ex = _run(plan)
    try:
        level3, shown = ex.read_texture("chain", mip=3), ex.read_texture("out")
    finally:
        ex.close()
    assert shown.shape == (2, 12, 4)
    # an 8x4 level drawn over 12x2: bilinear between its texel centres, from level 3 alone
    u = (np.arange(12) + 0.5) / 12 * 8 - 0.5
    v = (np.arange(2) + 0.5) / 2 * 4 - 0.5
    x0, y0 = np.clip(np.floor(u).astype(int), 0, 7), np.clip(np.floor(v).astype(int), 0, 3)
    x1, y1 = np.minimum(x0 + 1, 7), np.minimum(y0 + 1, 3)
    fx, fy = np.clip(u - x0, 0, 1)[None, :, None], np.clip(v - y0, 0, 1)[:, None, None]
    img = level3[::-1]  # bottom row first, as the texture coordinates run
    want = ((img[y0][:, x0] * (1 - fx) + img[y0][:, x1] * fx) * (1 - fy) + (img[y1][:, x0] * (1 - fx) + img[y1][:, x1] * fx) * fy)
    np.testing.assert_allclose(shown[::-1], want, atol=2e-3)


def test_each_mip_is_its_own_sub_resource_in_the_order_and_the_versions() -> None:
    plan = _compile(_chain_pipeline())
    assert [p.name for p in plan.passes] == ["fill", *(f"down.{i}" for i in range(CHAIN - 1)), "show"]
    reads = {p: {str(v) for v in pv.reads} for p, pv in plan.versions.items()}
    assert "chain[mip 0]@fill" in reads["down.0"] and "chain[mip 2]@down.1" in reads["down.2"]
    assert reads["show"] == {f"chain[mip {m}]@{'fill' if m == 0 else f'down.{m - 1}'}" for m in range(CHAIN)}
    assert [str(v) for v in plan.versions["down.4"].writes] == ["chain[mip 5]@down.4"]


def test_sampling_the_mip_a_pass_stores_to_is_an_error_at_the_sampler() -> None:
    with pytest.raises(PipelineError) as exc:
        _compile(_chain_pipeline(sampled_mip="${repeat.index + 1}"))
    d = exc.value.diagnostics[0]
    assert d.rule == "subresource-hazard" and d.loc.path == "passes.down.samplers.u_src"
    assert "chain[mip 1]" in d.message


def _faces_pipeline() -> dict[str, Any]:
    return _pipeline(
        {"cube": {"type": "texture", "dimension": "cube", "format": "rgba16f", "size": [8, 8]}},
        {
            "face": {"kind": "fullscreen", "fragment": "face_fill.frag", "repeat": {"count": 6},
                     "uniforms": {"u_value": "${repeat.index}"},
                     "color": [{"target": "cube", "face": "${repeat.index}"}]},
            "show": {"kind": "fullscreen", "fragment": "sample_cube.frag", "color": [{"target": "out"}],
                     "samplers": {"u_cube": "cube"}},
        })


def test_each_face_of_a_cube_map_is_rendered_and_sampled_along_its_axis() -> None:
    plan = _compile(_faces_pipeline())
    assert plan.resources["cube"].describe() == "rgba16f cube 8x8"
    assert plan.resources["cube"].nbytes == 6 * 8 * 8 * 8
    assert {str(v) for v in plan.versions["show"].reads} == {f"cube[layer {f}]@face.{f}" for f in range(6)}
    ex = _run(plan)
    try:
        faces = [ex.read_texture("cube", layer=f)[..., 0] for f in range(6)]
        shown = ex.read_texture("out")[..., 0]
    finally:
        ex.close()
    for f in range(6):
        assert np.all(faces[f] == f)
    assert np.array_equal(shown[0], np.repeat(np.arange(6.0), 2))  # column pairs: faces +x, -x, +y, -y, +z, -z


def test_each_layer_of_an_array_is_rendered_and_read() -> None:
    data = _pipeline(
        {"layers": {"type": "texture", "dimension": "2d_array", "layers": 4, "format": "rgba16f", "size": [8, 8]}},
        {
            "layer": {"kind": "fullscreen", "fragment": "face_fill.frag", "repeat": {"count": 4},
                      "uniforms": {"u_value": "${repeat.index}"},
                      "color": [{"target": "layers", "layer": "${repeat.index}"}]},
            "show": {"kind": "fullscreen", "fragment": "sample_layers.frag", "color": [{"target": "out"}],
                     "samplers": {"u_layers": "layers"}, "defines": {"LAYERS": 4}},
        })
    ex = _run(_compile(data))
    try:
        layers = [ex.read_texture("layers", layer=i)[..., 0] for i in range(4)]
        shown = ex.read_texture("out")[..., 0]
    finally:
        ex.close()
    assert [float(np.unique(a)[0]) for a in layers] == [0.0, 1.0, 2.0, 3.0]
    assert np.array_equal(shown[0], np.repeat(np.arange(4.0), 3))


@pytest.mark.parametrize("view", ["layer-face", "cube and face"])
def test_each_face_of_each_cube_of_a_cube_array_is_rendered_and_sampled(view: str) -> None:
    """What point-light shadows stand on: two cubes in one cube-map array, each face written by one
    repeated pass (GL's layer-face index, or the cube and its face), read by direction and cube index."""
    target: dict[str, Any] = ({"layer": "${repeat.index}"} if view == "layer-face"
                              else {"layer": "${repeat.index // 6}", "face": "${repeat.index % 6}"})
    data = _pipeline(
        {"cubes": {"type": "texture", "dimension": "cube_array", "layers": 2, "format": "rgba16f", "size": [8, 8]}},
        {
            "face": {"kind": "fullscreen", "fragment": "face_fill.frag", "repeat": {"count": 12},
                     "uniforms": {"u_value": "${repeat.index}"}, "color": [{"target": "cubes", **target}]},
            "show": {"kind": "fullscreen", "fragment": "sample_cube_array.frag", "color": [{"target": "out"}],
                     "samplers": {"u_cubes": "cubes"}, "defines": {"CUBES": 2}},
        })
    plan = _compile(data)
    assert plan.resources["cubes"].describe() == "rgba16f cube 8x8x2 array"
    assert plan.resources["cubes"].nbytes == 12 * 8 * 8 * 8
    assert len(plan.versions["show"].reads) == 12
    ex = _run(plan)
    try:
        faces = [ex.read_texture("cubes", layer=i)[..., 0] for i in range(12)]
        shown = ex.read_texture("out")[..., 0]
    finally:
        ex.close()
    assert [float(np.unique(a)[0]) for a in faces] == [float(i) for i in range(12)]
    assert np.array_equal(shown[0], np.arange(12.0))


@pytest.mark.parametrize(("resource", "binding", "path", "rule", "words"), [
    ({"type": "texture", "format": "rgba16f", "size": [8, 8]}, {"face": 2}, "passes.p.color[0].face", "bad-view",
     "a face of 'tex', which is a 2d texture"),
    ({"type": "texture", "format": "rgba16f", "size": [8, 8], "mips": 2}, {"mip": 2}, "passes.p.color[0].mip", "bad-view",
     "mip level 2 of 'tex', which has 2"),
    ({"type": "texture", "dimension": "cube", "format": "rgba16f", "size": [8, 8]}, {}, "passes.p.color[0].target",
     "bad-view", "name the face"),
    ({"type": "texture", "dimension": "cube", "format": "rgba16f", "size": [8, 4]}, {"face": 0}, "resources.tex.size",
     "texture-shape", "faces are square"),
    ({"type": "texture", "format": "rgba16f", "size": [8, 8], "layers": 3}, {}, "resources.tex.layers",
     "texture-shape", "'layers' is for a 2d_array or cube_array texture"),
    ({"type": "texture", "format": "rgba16f", "size": [8, 8], "mips": 5}, {}, "resources.tex.mips", "bad-size",
     "1..4"),
    ({"type": "texture", "dimension": "cube_array", "format": "rgba16f", "size": [8, 8], "layers": 2}, {"face": 1},
     "passes.p.color[0].face", "bad-view", "name the cube ('layer') with the face"),
    ({"type": "texture", "dimension": "cube_array", "format": "rgba16f", "size": [8, 8], "layers": 2},
     {"layer": 2, "face": 1}, "passes.p.color[0].layer", "bad-view", "cube 2 of 'tex', which has 2"),
    ({"type": "texture", "dimension": "cube_array", "format": "rgba16f", "size": [8, 8], "layers": 2},
     {"layer": 12}, "passes.p.color[0].layer", "bad-view", "layer-face 12 of 'tex', which has 12"),
    ({"type": "texture", "dimension": "cube_array", "format": "rgba16f", "size": [8, 8]}, {"layer": 0},
     "resources.tex.dimension", "texture-shape", "a cube_array texture needs 'layers'"),
])
def test_a_view_or_shape_a_texture_does_not_have_is_one_located_error(
        resource: dict[str, Any], binding: dict[str, Any], path: str, rule: str, words: str) -> None:
    data = _pipeline({"tex": resource}, {
        "p": {"kind": "fullscreen", "fragment": "fill.frag", "color": [{"target": "tex", **binding}]},
        "show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}], "samplers": {"u_src": "tex"}},
    })
    with pytest.raises(PipelineError) as exc:
        _compile(data)
    [d] = exc.value.diagnostics
    assert (d.loc.path, d.rule) == (path, rule) and words in d.message, d.text


@pytest.mark.parametrize("how", ["image", "attachment"])
def test_generate_mips_builds_the_chain_after_the_pass_that_writes_level_0(how: str) -> None:
    chain = {"chain": {"type": "texture", "format": "rgba16f", "size": [64, 32], "mips": "full"}}
    writer = ({"kind": "compute", "compute": "pattern.comp", "dispatch": {"over": "chain"},
               "images": {"u_out": {"image": "chain", "access": "write", "generate_mips": True}}} if how == "image" else
              {"kind": "fullscreen", "fragment": "pattern.frag", "color": [{"target": "chain", "generate_mips": True}]})
    plan = _compile(_pipeline(chain, {
        "fill": writer,
        "show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}],
                 "samplers": {"u_src": {"texture": "chain", "mip": 4}}},
    }))
    assert "chain[mip 4]@fill" in {str(v) for v in plan.versions["show"].reads}
    ex = _run(plan)
    try:
        levels = [ex.read_texture("chain", mip=m) for m in range(CHAIN)]
    finally:
        ex.close()
    want = _box_chain(levels[0])
    for m in range(1, CHAIN):  # the driver's chain is a box filter of a power-of-two level
        np.testing.assert_allclose(levels[m], want[m], atol=3e-3)
    assert float(np.ptp(levels[0])) > 0.5  # a pattern, not a flat colour: the average is not trivially right


def test_generate_mips_needs_a_chain() -> None:
    data = _pipeline({"tex": {"type": "texture", "format": "rgba16f", "size": [8, 8]}}, {
        "p": {"kind": "fullscreen", "fragment": "fill.frag", "color": [{"target": "tex", "generate_mips": True}]},
        "show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}], "samplers": {"u_src": "tex"}},
    })
    with pytest.raises(PipelineError) as exc:
        _compile(data)
    [d] = exc.value.diagnostics
    assert (d.loc.path, d.rule) == ("passes.p.color[0].generate_mips", "bad-view") and "one mip level" in d.message


def _history_pipeline(show: str = "acc", **acc: Any) -> dict[str, Any]:
    return _pipeline({"acc": {"type": "texture", "format": "rgba32f", "size": [12, 2], "history": True, "clear": [10.0], **acc}}, {
        "add": {"kind": "fullscreen", "fragment": "accumulate.frag", "samplers": {"u_prev": "acc@prev"},
                "color": [{"target": "acc"}]},
        "show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}], "samplers": {"u_src": show}},
    })


@pytest.mark.parametrize("frames", [1, 2, 5])
def test_a_history_holds_last_frames_contents_and_its_clear_before_the_first(frames: int) -> None:
    plan = _compile(_history_pipeline())
    prev = plan.resources["acc@prev"]
    assert prev.history_of == "acc" and prev.persistent and plan.resources["acc"].persistent
    ex = Executor(plan, SceneGPUView(load_scene("default")))
    try:
        for _ in range(frames):
            ex.run_frame()
        acc = ex.read_texture("acc")
    finally:
        ex.close()
    assert np.all(acc == 10.0 + frames)  # the clear, plus one a frame


def test_a_history_read_only_as_prev_keeps_its_writer() -> None:
    """``show`` reads last frame's ``acc``: this frame's ``add`` feeds the next frame, and is not culled."""
    plan = _compile(_history_pipeline(show="acc@prev"))
    assert [p.name for p in plan.passes] == ["add", "show"]


@pytest.mark.parametrize(("change", "path", "rule"), [
    ({"history": False}, "passes.add.samplers.u_prev", "no-history"),
    ("write_prev", "passes.add.color[0].target", "history-write"),
])
def test_prev_of_a_texture_without_history_or_written_is_a_located_error(change: Any, path: str, rule: str) -> None:
    data = _history_pipeline(**(change if isinstance(change, dict) else {}))
    if change == "write_prev":
        data["passes"]["add"]["color"] = [{"target": "acc@prev"}]
    with pytest.raises(PipelineError) as exc:
        _compile(data)
    assert (exc.value.diagnostics[0].loc.path, exc.value.diagnostics[0].rule) == (path, rule)


def _write_image(path: Path, img: np.ndarray) -> None:
    """A float EXR through OpenImageIO, or an 8-bit PNG through Pillow (straight alpha, as PNGs store it)."""
    if path.suffix == ".png":
        from PIL import Image

        Image.fromarray((img * 255).round().astype(np.uint8), "RGBA").save(path)
        return
    import OpenImageIO as oiio

    h, w, c = img.shape
    out = oiio.ImageOutput.create(str(path))
    assert out is not None, oiio.geterror()
    out.open(str(path), oiio.ImageSpec(w, h, c, oiio.FLOAT))
    out.write_image(img)
    out.close()


def _file_pipeline(tmp_path: Path, name: str, **tex: Any) -> dict[str, Any]:
    for shader in ("blit.frag",):
        (tmp_path / shader).write_text((SHADERS / shader).read_text())
    return {"version": 1, "resources": {"out": {"type": "texture", "format": "rgba32f", "size": [8, 4]},
                                        "img": {"type": "texture", "file": name, **tex}},
            "passes": {"show": {"kind": "fullscreen", "fragment": "blit.frag", "color": [{"target": "out"}],
                                "samplers": {"u_src": {"texture": "img", "filter": "nearest"}}}},
            "outputs": {"color": "out"}}


@pytest.mark.parametrize("suffix", [".exr", ".png"])
def test_an_image_file_is_a_texture_of_its_size_decoded_to_linear(tmp_path: Path, suffix: str) -> None:
    rng = np.random.default_rng(3)
    img = rng.uniform(0.0, 1.0, (4, 8, 4)).astype(np.float32)
    _write_image(tmp_path / f"lut{suffix}", img)
    (tmp_path / "p.yaml").write_text("")
    data = _file_pipeline(tmp_path, f"lut{suffix}", format="rgba32f")
    plan = compile_plan(load_pipeline(data, base_dir=tmp_path), size=(8, 4))
    r = plan.resources["img"]
    assert (r.generator, r.size, r.format) == ("file", (8, 4), "rgba32f")
    ex = _run(plan)
    try:
        shown = ex.read_texture("out")
    finally:
        ex.close()
    if suffix == ".png":  # 8-bit sRGB, decoded to linear light
        q = (img * 255).round() / 255
        want = np.where(q <= 0.04045, q / 12.92, ((q + 0.055) / 1.055) ** 2.4)
        want[..., 3] = q[..., 3]
        np.testing.assert_allclose(shown, want, atol=1e-5)
    else:
        np.testing.assert_allclose(shown, img, atol=1e-6)


def test_an_image_file_with_a_mip_chain(tmp_path: Path) -> None:
    img = np.zeros((4, 8, 3), np.float32)
    img[:, :4] = 1.0  # the left half white
    _write_image(tmp_path / "half.exr", img)
    data = _file_pipeline(tmp_path, "half.exr", mips="full", format="rgba32f")
    data["passes"]["show"]["samplers"]["u_src"] = {"texture": "img", "mip": 3}
    ex = _run(compile_plan(load_pipeline(data, base_dir=tmp_path), size=(8, 4)))
    try:
        assert ex.plan.resources["img"].mips == 4
        np.testing.assert_allclose(ex.read_texture("img", mip=2)[..., :3], [[[1, 1, 1], [0, 0, 0]]], atol=1e-6)
        np.testing.assert_allclose(ex.read_texture("out")[..., :3], 0.5, atol=1e-6)  # the 1x1 level: the mean
    finally:
        ex.close()


@pytest.mark.parametrize(("name", "rule"), [("../outside.exr", "file-path"), ("missing.exr", "missing-file"),
                                            ("not_an_image.exr", "bad-file")])
def test_an_image_file_outside_its_folder_missing_or_unreadable_is_located(tmp_path: Path, name: str, rule: str) -> None:
    (tmp_path / "not_an_image.exr").write_text("no image here")
    _write_image(tmp_path.parent / "outside.exr", np.ones((2, 2, 3), np.float32))
    with pytest.raises(PipelineError) as exc:
        compile_plan(load_pipeline(_file_pipeline(tmp_path, name), base_dir=tmp_path), size=(8, 4))
    [d] = exc.value.diagnostics
    assert (d.loc.path, d.rule) == ("resources.img.file", rule), d.text


def test_a_float_and_an_unsigned_image_of_one_pass_each_land_in_their_own_texture() -> None:
    """moderngl's uniform table lacks uimage2D: its unit stayed 0, so the unsigned stores went into the
    float image's texture (the compute visibility resolve's material id landed in the normals)."""
    data = _pipeline(
        {"f": {"type": "texture", "format": "rgba16f", "size": [8, 4]},
         "u": {"type": "texture", "format": "r32ui", "size": [8, 4]}},
        {"store": {"kind": "compute", "compute": "two_image_kinds.comp", "dispatch": {"over": "f"},
                   "images": {"u_float": {"image": "f", "access": "write"}, "u_uint": {"image": "u", "access": "write"}}},
         "show": {"kind": "fullscreen", "fragment": "usample.frag", "color": [{"target": "out"}], "samplers": {"u_src": "u"}}},
        output="out")
    data["outputs"]["aovs"] = {"f": {"texture": "f"}}
    ex = _run(_compile(data))
    try:
        f, u = ex.read_texture("f"), ex.read_texture("u")
    finally:
        ex.close()
    assert np.all(f == np.array([0.25, 0.5, 0.75, 1.0], np.float32))
    assert np.array_equal(u[0, :, 0], 7.0 + np.arange(8))
