"""A user's own shader with a mistake gets the mistake, not the driver's cascade: one line a source line,
overload lists folded, link errors with the driver's words, and each finding once however many passes
(copies of a ``repeat:``) share the entry or the shader."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_cli

from rgraph.core.errors import Loc
from rgraph.lang.shaders import MAX_SHADER_ERRORS, ShaderSource, map_compile_log

SRC = ShaderSource(text="", display=["tint.frag"])
FALLBACK = Loc("p.yaml", 6, 15)

# Mesa 22.3's log for `o_color = vec4(max(lit - u_threshold, 0.0), 1.0);` (candidates shortened)
CASCADE = """0:7(27): error: `u_threshold' undeclared
0:7(21): error: operands to arithmetic operators must be numeric
0:7(17): error: no matching function for call to `max(error, float)'; candidates are:
0:7(17): error:    float max(float, float)
0:7(17): error:    vec2 max(vec2, float)
0:7(17): error:    dvec4 max(dvec4, dvec4)
0:7(12): error: cannot construct `vec4' from a non-numeric data type
"""


def test_a_cascade_on_one_line_is_its_first_error_with_a_count() -> None:
    (d,) = map_compile_log(CASCADE, SRC, FALLBACK)
    assert str(d.loc) == "tint.frag:7:27" and d.message == "`u_threshold' undeclared (and 3 more errors on this line)"


def test_an_overload_list_is_folded_into_its_error() -> None:
    log = ("0:6(13): error: no matching function for call to `texture(sampler2DShadow, vec2)'; candidates are:\n"
           "0:6(13): error:    vec4 texture(sampler2D, vec2)\n0:6(13): error:    float texture(sampler2DShadow, vec3)\n")
    (d,) = map_compile_log(log, SRC, FALLBACK)
    assert d.message == "no matching function for call to `texture(sampler2DShadow, vec2)'"


def test_errors_on_different_lines_are_kept_and_capped() -> None:
    two = "0:3(1): error: syntax error, unexpected IDENTIFIER\n0:9(5): error: `x' undeclared\n"
    assert [str(d.loc) for d in map_compile_log(two, SRC, FALLBACK)] == ["tint.frag:3:1", "tint.frag:9:5"]
    many = "".join(f"0:{i}(1): error: `v{i}' undeclared\n" for i in range(1, 31))
    out = map_compile_log(many, SRC, FALLBACK)
    assert len(out) == MAX_SHADER_ERRORS and out[-1].message.endswith("(and 20 more lines with errors)")


def test_a_link_error_keeps_the_drivers_message() -> None:
    log = "GLSL Linker failed\n\nProgram\n=======\nerror: fragment shader input `v_texcoord' has no matching output\n"
    (d,) = map_compile_log(log, SRC, FALLBACK)
    assert d.loc == FALLBACK and d.message == "linking the program: fragment shader input `v_texcoord' has no matching output"


PIPELINE = """version: 1
extends: deferred
resources:
  out: {type: texture, format: rgba16f}
passes:
  tint:
    kind: fullscreen
    fragment: tint.frag
    samplers: {u_src: hdr}
    color: [{target: out}]
outputs: {color: out}
"""
GOOD = """#version 430 core
in vec2 v_uv;
uniform sampler2D u_src;
layout(location = 0) out vec4 o_color;
void main() {
    vec3 lit = texture(u_src, v_uv).rgb;
    o_color = vec4(lit, 1.0);
}
"""


def _user_pipeline(tmp_path: Path, shader: str, pipeline: str = PIPELINE) -> Path:
    (tmp_path / "tint.frag").write_text(shader)
    (tmp_path / "p.yaml").write_text(pipeline)
    return tmp_path / "p.yaml"


@pytest.mark.parametrize("command", ["render", "lint"])
@pytest.mark.parametrize("mistake, where, words, rule", [
    (("vec4(lit, 1.0)", "vec4(max(lit - u_threshold, 0.0), 1.0)"), "tint.frag:7:", "u_threshold", "shader-compile"),
    # rgraph's own check, not the driver's link error: NVIDIA links this and renders with exit 0
    (("in vec2 v_uv;", "in vec2 v_texcoord;"), "tint.frag:2:9", "fragment input 'v_texcoord' (vec2) is fed by no output "
     "of shaders/lib/fullscreen.vert (it writes vec2 v_uv)", "varying-mismatch"),
])
def test_a_users_shader_mistake_is_one_line(tmp_path: Path, command: str, mistake: tuple[str, str], where: str,
                                              words: str, rule: str) -> None:
    shader = GOOD.replace(*mistake)
    if "v_texcoord" in shader:
        shader = shader.replace("texture(u_src, v_uv)", "texture(u_src, v_texcoord)")
    path = _user_pipeline(tmp_path, shader)
    args = ["render", str(path), "default", "-o", str(tmp_path / "o.exr"), "--size", "32x18"] if command == "render" \
        else ["lint", str(path)]
    res = run_cli(*args)
    assert res.exit_code in (1, 2), res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    assert where in lines[0] and words in lines[0] and lines[0].endswith(f"[{rule}]"), lines
    assert not (tmp_path / "o.exr").exists()


QUAD_VS = """#version 430 core
layout (location = 0) in vec3 aPos;
layout (location = 1) in vec2 aTexCoords;
out vec2 v_uv;
void main() {
    v_uv = aTexCoords;
    gl_Position = vec4(aPos, 1.0);
}
"""


@pytest.mark.parametrize("no_gl", [False, True])
def test_a_tutorials_quad_vertex_shader_on_a_fullscreen_pass_is_located_not_black(tmp_path: Path, no_gl: bool) -> None:
    """LearnOpenGL's quad shader reads aPos/aTexCoords, which a fullscreen pass (one triangle from
    gl_VertexID) never feeds: it rendered all black with lint and render exiting 0."""
    (tmp_path / "quad.vert").write_text(QUAD_VS)
    path = _user_pipeline(tmp_path, GOOD, PIPELINE.replace("    fragment: tint.frag", "    vertex: quad.vert\n    fragment: tint.frag"))
    res = run_cli("lint", str(path), *(["--no-gl"] if no_gl else []))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 1 and len(lines) == 2, lines
    assert lines[0].startswith(f"{tmp_path / 'quad.vert'}:2:31: error: vertex input 'aPos' (vec3): a fullscreen pass "
                               "draws one triangle from gl_VertexID"), lines
    assert "quad.vert:3:31" in lines[1] and "'aTexCoords'" in lines[1] and lines[1].endswith("[fullscreen-attribute]")


def test_a_fragment_input_of_another_type_than_the_vertex_output_is_located(tmp_path: Path) -> None:
    path = _user_pipeline(tmp_path, GOOD.replace("in vec2 v_uv;", "in vec3 v_uv;").replace("v_uv)", "v_uv.xy)"))
    res = run_cli("lint", str(path), "--no-gl")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 1 and len(lines) == 1 and "tint.frag:2:9" in lines[0], lines
    assert "fragment input 'v_uv' is vec3 but shaders/lib/fullscreen.vert writes it as vec2 [varying-mismatch]" in lines[0]


def test_a_declared_input_nothing_reads_is_not_an_error(tmp_path: Path) -> None:
    """The GL rule: an input the shader never reads is not part of the interface (every driver links it)."""
    path = _user_pipeline(tmp_path, GOOD.replace("in vec2 v_uv;", "in vec2 v_uv;\nin vec3 v_unused;"))
    assert run_cli("lint", str(path), "--no-gl").exit_code == 0


def test_a_repeated_pass_reports_its_mistake_once(tmp_path: Path) -> None:
    """Every copy of a ``repeat:`` pass is compiled from the same entry: its error is one line, not N."""
    pipeline = PIPELINE.replace("    samplers: {u_src: hdr}", "    samplers: {u_src: hdrr}\n    repeat: {count: 5}")
    path = _user_pipeline(tmp_path, GOOD, pipeline)
    for args in (["lint", str(path)], ["render", str(path), "default", "-o", str(tmp_path / "o.exr"), "--size", "8x8"]):
        res = run_cli(*args)
        lines = res.stderr.strip().splitlines()
        assert res.exit_code != 0 and len(lines) == 1 and "hdrr" in lines[0], lines


@pytest.mark.parametrize("command", ["render", "lint"])
@pytest.mark.parametrize("key, typo, where, words", [
    ("samplers: {u_src: hdr}", "samplers: {u_srcc: hdr}", "p.yaml:9:24", "sampler 'u_srcc' is not declared in the shaders "
     "of pass 'tint' (did you mean 'u_src'?"),
    ("samplers: {u_src: hdr}", "samplers: {u_src: hdr}\n    uniforms: {u_gian: 2.0}", "p.yaml:10:24",
     "declare no uniform 'u_gian' (did you mean 'u_gain'?"),
])
def test_a_misspelt_binding_is_one_finding_with_the_name_it_meant(tmp_path: Path, command: str, key: str, typo: str,
                                                                    where: str, words: str) -> None:
    """A typo in a binding's key was two findings: the binding unused (or undeclared) and the declaration
    unbound (or unset)."""
    shader = GOOD.replace("uniform sampler2D u_src;", "uniform sampler2D u_src;\nuniform float u_gain;")
    shader = shader.replace("vec4(lit, 1.0)", "vec4(lit * u_gain, 1.0)")
    pipeline = PIPELINE.replace(key, typo)
    if "uniforms" not in typo:
        pipeline = pipeline.replace(typo, typo + "\n    uniforms: {u_gain: 2.0}")
    path = _user_pipeline(tmp_path, shader, pipeline)
    args = ["render", str(path), "default", "-o", str(tmp_path / "o.exr"), "--size", "16x9"] if command == "render" \
        else ["lint", str(path)]
    res = run_cli(*args)
    lines = res.stderr.strip().splitlines()
    assert res.exit_code in (1, 2) and len(lines) == 1, lines
    assert where in lines[0] and words in lines[0], lines


STRUCT_FRAG = """#version 430 core
in vec2 v_uv;
struct LightParams { vec3 Position; vec3 Color; };
uniform LightParams lightParams;
uniform sampler2D u_src;
layout(location = 0) out vec4 o_color;
void main() {
    o_color = vec4(texture(u_src, v_uv).rgb * lightParams.Color, 1.0);
}
"""


def test_an_unread_member_of_a_used_uniform_struct_is_not_demanded(tmp_path: Path) -> None:
    """Mesa reports every member of a used struct as active, NVIDIA only those read: the unset-uniform
    check asks the code, so a pass that sets the members its shader reads passes on both (five ported
    LearnOpenGL pipelines failed on Mesa with `lightParams.Position ... never set`)."""
    pipeline = PIPELINE.replace("    samplers: {u_src: hdr}", "    samplers: {u_src: hdr}\n    uniforms: {lightParams.Color: [1, 0.5, 0.25]}")
    path = _user_pipeline(tmp_path, STRUCT_FRAG, pipeline)
    res = run_cli("lint", str(path))
    assert res.exit_code == 0, res.stderr
    unset = _user_pipeline(tmp_path, STRUCT_FRAG, PIPELINE)  # the member it reads, unset: still an error
    res = run_cli("lint", str(unset))
    assert res.exit_code == 1 and "uniform 'lightParams.Color' is used by the shaders but never set" in res.stderr, res.stderr
    assert "Position" not in res.stderr


def test_a_raster_vertex_input_the_scene_has_no_stream_for_is_located(tmp_path: Path) -> None:
    """A raster pass's vertex shader reads the scene's streams (vec3 in_position, vec3 in_normal, vec2 in_uv,
    uint in_object); another name or type reads nothing: located at its declaration, on every driver."""
    (tmp_path / "r.vert").write_text("#version 430 core\nlayout(location = 0) in vec3 aPos;\n"
                                     "layout(location = 1) in vec2 in_normal;\nout vec3 v_view_pos;\nout vec3 v_view_normal;\n"
                                     "out vec2 v_uv;\nflat out uint v_object;\n"
                                     "void main() { v_view_pos = aPos; v_view_normal = vec3(in_normal, 1.0); v_uv = vec2(0.0);\n"
                                     "  v_object = 0u; gl_Position = vec4(aPos, 1.0); }\n")
    (tmp_path / "p.yaml").write_text("version: 1\nextends: deferred\npasses:\n  gbuffer_lambert:\n    vertex: r.vert\n")
    res = run_cli("lint", str(tmp_path / "p.yaml"), "--no-gl")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 1 and len(lines) == 2, lines
    assert lines[0].startswith(f"{tmp_path / 'r.vert'}:2:30: error: vertex input 'aPos' (vec3) is not a stream the scene provides")
    assert lines[1].startswith(f"{tmp_path / 'r.vert'}:3:30: error: vertex input 'in_normal' is vec2; the scene provides it as vec3")


def test_a_struct_declared_again_names_where_the_first_is(tmp_path: Path) -> None:
    """A ported shader's `struct Light` beside lib/frame.glsl's: the driver's redefinition error named one
    place; rgraph's names both (and that the first is the system's), the same with --no-gl."""
    frag = ("#version 430 core\n#include \"lib/frame.glsl\"\nstruct Light { vec3 Position; vec3 Color; };\n"
            "uniform Light lightParams;\nuniform sampler2D u_src;\nin vec2 v_uv;\nlayout(location = 0) out vec4 o_color;\n"
            "void main() { o_color = vec4(texture(u_src, v_uv).rgb * lightParams.Color * float(u_counts.x), 1.0); }\n")
    path = _user_pipeline(tmp_path, frag, PIPELINE.replace("    samplers: {u_src: hdr}",
                                                           "    samplers: {u_src: hdr}\n    uniforms: {lightParams.Color: [1, 1, 1]}"))
    for args in (["--no-gl"], []):
        res = run_cli("lint", str(path), *args)
        lines = res.stderr.strip().splitlines()
        assert res.exit_code == 1 and lines[0].startswith(f"{tmp_path / 'tint.frag'}:3:8: error: struct 'Light' is declared "
                                                          "again here; the first is at "), lines
        assert "lib/frame.glsl:" in lines[0] and lines[0].endswith("[duplicate-struct]"), lines
