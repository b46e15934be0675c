"""Issue 18: the shader interface checked. The six silent failures of a ported tutorial pipeline, each now
an error at its YAML location or working as meant; a corpus case per new rule; and no binding of any
built-in pipeline is optional by accident."""

from __future__ import annotations

import copy
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import ROOT, TESTS, run_cli

import rgraph
from rgraph.compiler.compile import compile_plan
from rgraph.gl.context import ObjectTracker, gl_context
from rgraph.gl.interface import interface_diagnostics
from rgraph.gl.programs import build_program

GL_CORPUS = sorted((TESTS / "lint_corpus" / "gl").glob("*.yaml"))


@pytest.mark.parametrize("path", GL_CORPUS, ids=lambda p: p.stem)
def test_gl_rules_at_their_location(path: Path) -> None:
    expected = sorted(e.strip() for e in re.match(r"# expect: (.*)", path.read_text()).group(1).split(","))  # type: ignore[union-attr]
    res = run_cli("lint", str(path.relative_to(ROOT)))
    assert res.exit_code == 1 and "Traceback" not in res.stderr
    found = sorted(f"{m.group(1)}:{m.group(2)} {m.group(3)}"
                   for m in re.finditer(r"^[^\n]*?:(\d+):(\d+): error: .*\[([a-z-]+)\]$", res.stderr, re.M))
    assert found == expected, res.stderr


def _ssao_model() -> dict[str, Any]:
    return rgraph.load_pipeline("ssao").model.model_dump(mode="json", exclude_unset=True)


def test_1_a_tutorials_names_are_errors_not_black_images() -> None:
    # unknown attributes, model/view/projection never set, a buffer bound to a plain uniform array
    # the attribute is rgraph's own check now (at its declaration, on every driver, with --no-gl too)
    for args in ([], ["--no-gl"]):
        res = run_cli("lint", "tests/lint_corpus/gl/unknown_attribute.yaml", *args)
        assert "custom_attr.vert:3:9: error: vertex input 'aPos'" in res.stderr and "[unknown-attribute]" in res.stderr
    res = run_cli("lint", "tests/lint_corpus/gl/unset_uniform.yaml")
    assert "is used by the shaders but never set" in res.stderr
    assert "[buffer-to-uniform]" in run_cli("lint", "tests/lint_corpus/gl/buffer_to_uniform.yaml").stderr


def test_2_a_dropped_block_binding_cannot_read_another_buffer() -> None:
    m = _ssao_model()
    del m["passes"]["ssao"]["buffers"]["Kernel"]
    with pytest.raises(rgraph.ShaderError) as e:
        rgraph.Renderer(size=(16, 9)).render(m, "corner")
    d = e.value.diagnostics[0]
    assert d.rule == "unbound-block" and "'Kernel'" in d.message and "ssao.glsl" in d.message
    # Frame is the system's: a pass that omits it still reads the right camera, not the kernel
    m = _ssao_model()
    del m["passes"]["ssao"]["buffers"]["Frame"]
    with rgraph.Renderer(size=(48, 27)) as r:
        dropped = r.render(m, "corner", aovs=["ao"])["ao"]
        kept = r.render("ssao", "corner", aovs=["ao"])["ao"]
    np.testing.assert_array_equal(dropped, kept)


def test_3_a_misspelt_uniform_is_an_error() -> None:
    m = _ssao_model()
    m["passes"]["composition"].setdefault("uniforms", {})["u_exposre"] = 1.0
    with pytest.raises(rgraph.ShaderError) as e:
        rgraph.Renderer(size=(16, 9)).render(m, "corner")
    assert e.value.diagnostics[0].rule == "unknown-binding" and "'u_exposre'" in e.value.diagnostics[0].message


def test_4_a_shadow_sampler_compares(tmp_path: Path) -> None:
    # a depth texture cleared to 0.5 read through sampler2DShadow with compare: less_equal: ref 0.25 passes, 0.75 fails
    shader = ("#version 430 core\nuniform sampler2DShadow u_shadow;\nuniform float u_ref;\nin vec2 v_uv;\nout vec4 o_color;\n"
              "void main() { o_color = vec4(texture(u_shadow, vec3(v_uv, u_ref))); }\n")
    (tmp_path / "shadow.frag").write_text(shader)
    (tmp_path / "fill.frag").write_text((TESTS / "pipelines/shaders/fill.frag").read_text())
    def pipe(ref: float) -> dict[str, Any]:
        return {"version": 1, "resources": {"depth": {"type": "texture", "format": "depth32f"}, "c": {"type": "texture", "format": "rgba8"},
                                            "out": {"type": "texture", "format": "rgba32f"}},
                "passes": {"clear": {"kind": "fullscreen", "fragment": "fill.frag", "color": [{"target": "c"}],
                                     "depth": {"target": "depth", "load": "clear", "clear": 0.5, "test": False, "write": True}},
                           "show": {"kind": "fullscreen", "fragment": "shadow.frag", "uniforms": {"u_ref": ref},
                                    "samplers": {"u_shadow": {"texture": "depth", "compare": "less_equal", "filter": "linear"}},
                                    "color": [{"target": "out"}]}},
                "outputs": {"color": "out"}}
    with rgraph.Renderer(size=(8, 8)) as r:
        lit = r.render(r.pipeline(pipe(0.25), base_dir=tmp_path), "default")["color"]
        dark = r.render(r.pipeline(pipe(0.75), base_dir=tmp_path), "default")["color"]
    assert np.all(lit[..., 0] == 1.0) and np.all(dark[..., 0] == 0.0)


def test_5_include_comments_and_small_aovs() -> None:
    m = _ssao_model()
    m["outputs"]["aovs"]["ao_half"] = {"texture": "ao", "select": "r"}
    with rgraph.Renderer(size=(64, 36)) as r:
        f = r.render(m, "corner", set={"ssao.scale": 0.5}, aovs=["ao_half", "ao"])
    assert f["ao_half"].shape == f["ao"].shape == (36, 64, 1)
    assert float(np.abs(f["ao_half"] - f["ao"]).mean()) < 0.01  # bilinear vs the pipeline's depth-aware upsample


def test_6_lint_lints_a_scene_as_a_scene() -> None:
    res = run_cli("lint", "scenes/corner.yaml")
    assert res.exit_code == 0 and res.stderr == ""


def test_uniform_arrays_from_yaml(tmp_path: Path) -> None:
    base = rgraph.load_pipeline("tests/lint_corpus/gl/unknown_uniform.yaml")  # frame_blit.frag: u_taps[4], u_gain
    m = base.model.model_dump(mode="json", exclude_unset=True)
    m["resources"]["out"]["format"] = "rgba32f"
    m["passes"]["show"]["uniforms"] = {"u_gain": 0.0, "u_taps": [[0, 0, 0], [1, 2, 3], [0, 0, 0], [0, 0, 0]]}
    with rgraph.Renderer(size=(4, 4)) as r:
        f = r.render(r.pipeline(m, base_dir=TESTS / "lint_corpus" / "gl"), "default")
    np.testing.assert_allclose(f["color"][0, 0, :3], [1, 2, 3])


def _bindings(model: dict[str, Any]) -> list[tuple[str, str, str]]:
    out = []
    for name, p in model["passes"].items():
        for kind in ("samplers", "images", "buffers"):
            for b, spec in (p.get(kind) or {}).items():
                optional = isinstance(spec, dict) and (spec.get("optional") or spec.get("when"))
                if not optional and not (kind == "buffers" and b == "Frame"):  # Frame: the system's, by design
                    out.append((name, kind, b))
    return out


@pytest.mark.slow
@pytest.mark.parametrize("pipeline", sorted(p.stem for p in (ROOT / "pipelines").glob("*.yaml")))
def test_every_binding_of_every_builtin_pipeline_is_needed(pipeline: str) -> None:
    """Delete each binding in turn: the compiler or the interface check must report it."""
    model = rgraph.load_pipeline(pipeline).model.model_dump(mode="json", exclude_unset=True)
    ctx = gl_context()
    for pass_name, kind, binding in _bindings(model):
        m = copy.deepcopy(model)
        del m["passes"][pass_name][kind][binding]
        try:
            lp = rgraph.load_pipeline(m, base_dir=ROOT / "pipelines")
            plan = compile_plan(lp, lint=True)
        except rgraph.RGraphError:
            continue  # reported by the compiler (the graph changed: read-before-write, missing producer, ...)
        p = next((q for q in plan.passes if q.name == pass_name), None)
        if p is None:
            continue  # culled without it: reported as culled by plan
        own = ObjectTracker()
        try:
            diags = interface_diagnostics(p, build_program(ctx, own, p), p.sources, plan.resources)
        except rgraph.ShaderError:
            diags = ["compile error"]  # type: ignore[list-item]
        finally:
            own.release()
        assert diags, f"{pipeline}: deleting {kind}.{binding} of {pass_name} went unnoticed"


def test_depth_bias_moves_a_pass_behind_or_in_front_of_the_prepass_depth() -> None:
    model = rgraph.load_pipeline("deferred_prepass").model.model_dump(mode="json", exclude_unset=True)
    g = model["passes"]["gbuffer_lambert"]["depth"]
    with rgraph.Renderer(size=(32, 18)) as r:
        base = r.render(copy.deepcopy(model), "default", aovs=["albedo"])
        g["bias"] = [0.0, 2000.0]  # pushed back: fails less_equal against the pre-pass everywhere
        behind = r.render(copy.deepcopy(model), "default", aovs=["albedo"])
        g["bias"] = [-1.0, -2000.0]  # pulled forward: passes everywhere, the same image
        front = r.render(copy.deepcopy(model), "default", aovs=["albedo"])
    geo = base["albedo"].max(axis=2) > 0
    assert geo.mean() > 0.2
    assert behind["albedo"][geo].max() == 0.0  # no G-buffer fragment passed the biased test
    np.testing.assert_allclose(front["color"], base["color"], atol=2e-3)


@pytest.mark.parametrize("falloff, weight", [("quadratic", lambda t: t * t), ("linear", lambda t: t), ("none", lambda t: 1.0)])
def test_kernel_length_distribution_is_data(falloff: str, weight: Any) -> None:
    from rgraph.compiler.generators import generate

    k = generate("ssao_kernel", {"count": 32, "seed": 3, "min_scale": 0.2, "falloff": falloff})
    lengths = np.linalg.norm(k[:, :3], axis=1)
    want = [0.2 + 0.8 * weight(i / 32) for i in range(32)]
    np.testing.assert_allclose(lengths, want, rtol=1e-5)
    assert (k[:, 2] >= 0).all()


def test_tangent_noise_is_the_tutorials_z_zero_vectors() -> None:
    from rgraph.compiler.generators import generate

    n = generate("noise", {"size": 4, "seed": 1, "mode": "tangent"})
    assert np.all(n[..., 2:] == 0) and np.all(np.abs(n[..., :2]) <= 1) and np.ptp(np.linalg.norm(n[..., :2], axis=2)) > 0.1


def test_buffers_carry_constant_data_inline_or_from_npy(tmp_path: Path) -> None:
    (tmp_path / "show.comp").write_text(
        "#version 430 core\nlayout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;\n"
        "layout(std140) uniform Taps { vec4 taps[2]; };\n"
        "layout(std430) readonly buffer Weights { float weights[]; };\n"
        "layout(rgba32f) uniform writeonly image2D u_out;\n"
        "void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), taps[1] * weights[2]); }\n")
    np.save(tmp_path / "weights.npy", np.array([0.0, 0.0, 2.0, 0.0], np.float32))
    (tmp_path / "p.yaml").write_text(
        "version: 1\nresources:\n  out: {type: texture, format: rgba32f}\n"
        "  taps: {type: buffer, usage: uniform, data: [[0, 0, 0, 0], [1, 2, 3, 4]]}\n"
        "  weights: {type: buffer, data: weights.npy}\n"
        "passes:\n  show: {kind: compute, compute: show.comp, buffers: {Taps: taps, Weights: weights},"
        " images: {u_out: {image: out, access: write}}, dispatch: {over: out}}\noutputs: {color: out}\n")
    with rgraph.Renderer(size=(4, 4)) as r:
        f = r.render(str(tmp_path / "p.yaml"), "default")
    np.testing.assert_allclose(f["color"][0, 0], [2, 4, 6, 8])
    (tmp_path / "q.yaml").write_text((tmp_path / "p.yaml").read_text().replace("weights.npy", "../../etc/passwd.npy"))
    res = run_cli("plan", str(tmp_path / "q.yaml"))
    assert res.exit_code == 2 and "[bad-data]" in res.stderr


def test_a_pass_repeated_with_ping_pong_targets(tmp_path: Path) -> None:
    (tmp_path / "zero.frag").write_text("#version 430 core\nout vec4 o_color;\nvoid main() { o_color = vec4(0.0); }\n")
    (tmp_path / "add.frag").write_text(
        "#version 430 core\nuniform sampler2D u_src;\nuniform float u_step;\nout vec4 o_color;\n"
        "void main() { o_color = texelFetch(u_src, ivec2(gl_FragCoord.xy), 0) + vec4(u_step); }\n")
    (tmp_path / "p.yaml").write_text(
        "version: 1\nparams:\n  steps: {type: int, default: 5, min: 1, max: 20}\n"
        "resources:\n  pp_a: {type: texture, format: rgba32f}\n  pp_b: {type: texture, format: rgba32f}\n"
        "  out: {type: texture, format: rgba32f}\n"
        "passes:\n  start: {kind: fullscreen, fragment: zero.frag, color: [{target: pp_a}]}\n"
        "  add:\n    kind: fullscreen\n    fragment: add.frag\n    repeat: {count: \"${steps}\", pingpong: [pp_a, pp_b]}\n"
        "    samplers: {u_src: \"${repeat.read}\"}\n    uniforms: {u_step: \"${repeat.index + 1}\"}\n"
        "    color: [{target: \"${repeat.write}\", load: dont_care}]\n"
        "  show:\n    kind: fullscreen\n    fragment: add.frag\n"
        "    samplers: {u_src: \"${'pp_b' if steps % 2 == 1 else 'pp_a'}\"}\n    uniforms: {u_step: 0.0}\n"
        "    color: [{target: out}]\n"
        "outputs: {color: out}\n")
    with rgraph.Renderer(size=(4, 4)) as r:
        for steps in (1, 4, 5):
            f = r.render(str(tmp_path / "p.yaml"), "default", set={"steps": steps})
            assert float(f["color"][0, 0, 0]) == steps * (steps + 1) / 2, steps
            assert [p.name for p in f.plan.passes] == ["start", *(f"add.{i}" for i in range(steps)), "show"]
    bad = (tmp_path / "p.yaml").read_text().replace('count: "${steps}"', "count: 1000")
    (tmp_path / "q.yaml").write_text(bad)
    assert "repeat count must be an integer in 0..64" in run_cli("plan", str(tmp_path / "q.yaml")).stderr


def test_a_raster_pass_draws_by_tag() -> None:
    scene = {"camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
             "materials": {"m": {"model": "lambert", "albedo": [0.6, 0.6, 0.6]}},
             "objects": [{"shape": {"type": "box", "size": [1, 1, 1]}, "material": "m", "tags": ["left"],
                          "transform": {"translate": [-1.5, 0, 0]}},
                         {"shape": {"type": "box", "size": [1, 1, 1]}, "material": "m", "tags": ["right"],
                          "transform": {"translate": [1.5, 0, 0]}}]}
    model = rgraph.load_pipeline("deferred").model.model_dump(mode="json", exclude_unset=True)
    with rgraph.Renderer(size=(64, 32)) as r:
        both = r.render(copy.deepcopy(model), scene, aovs=["albedo"])["albedo"].max(axis=2) > 0
        model["passes"]["gbuffer_lambert"]["draw"] = {"tags": ["left"]}
        left = r.render(model, scene, aovs=["albedo"])["albedo"].max(axis=2) > 0
    assert both[:, :32].any() and both[:, 32:].any()
    assert left[:, :32].sum() == both[:, :32].sum() and not left[:, 32:].any()


_TINT = """version: 1
extends: deferred
resources:
  tinted: {type: texture, format: rgba16f}
outputs: {color: tinted}
passes:
  tint:
    kind: fullscreen
    fragment: tint.frag
    defines: {SRC_T: DEFINED_TYPE}
    samplers: {u_src: hdr, u_extra: gbuf_albedo}
    color: [{target: tinted, load: dont_care}]
"""
_TINT_FRAG = """#version 430 core
in vec2 v_uv;
out vec4 o;
uniform sampler2D u_src;
uniform SRC_T u_extra;
void main() { o = texture(u_src, v_uv) * texture(u_extra, v_uv); }
"""


@pytest.mark.parametrize("no_gl", [False, True])
def test_a_sampler_typed_by_a_pass_define_is_checked_as_declared(tmp_path: Path, no_gl: bool) -> None:
    """`uniform SRC_T u_extra;` with `defines: {SRC_T: ...}` is the type the define gives, with or without GL:
    declared and bound (no unused-binding warning), and its type checked against the texture."""
    (tmp_path / "tint.frag").write_text(_TINT_FRAG)
    f = tmp_path / "tint.yaml"
    flags = ["--no-gl"] if no_gl else []
    f.write_text(_TINT.replace("DEFINED_TYPE", "sampler2D"))
    ok = run_cli("lint", *flags, str(f))
    assert ok.exit_code == 0, ok.stdout + ok.stderr
    f.write_text(_TINT.replace("DEFINED_TYPE", "usampler2D"))
    bad = run_cli("lint", *flags, str(f))
    assert bad.exit_code == 1
    assert f"{f}:11:37: error: 'gbuf_albedo' is rgba8 (unorm) but 'u_extra' is declared usampler2D; use sampler2D " \
           "[sampler-type]" in bad.stdout + bad.stderr


def test_a_sampler_type_defined_in_the_shader_with_a_comment_is_read() -> None:
    from rgraph.lang.shaders import active_declarations

    text = "#define SRC_T sampler2DArray // the layers\nuniform SRC_T u_src;\n#if 0\n#define X_T image2D\n#endif\n"
    assert active_declarations(text) == {"u_src": "sampler2DArray"}
