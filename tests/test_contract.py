"""The shader contract from one source: the block layouts (std140/std430 rules, held against the driver),
the GLSL generated from them, the packers that follow them, the reflection check, the #if evaluator."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import run_cli

from rgraph.core import contract
from rgraph.core.blocks import (
    FLOAT,
    INT,
    MAT2,
    MAT3,
    MAT4,
    UVEC4,
    VEC2,
    VEC3,
    VEC4,
    Block,
    Field,
    Layout,
    Member,
    Struct,
    glsl_include,
    layout,
)
from rgraph.core.errors import Loc, ShaderError
from rgraph.core.glsl_cond import Conditions, eval_if
from rgraph.lang.builtins import BUILTIN_SHADERS
from rgraph.lang.shaders import preprocess

# ------------------------------------------------------------ the layout rules

INNER = Struct("Inner", (Field("a", FLOAT), Field("b", VEC3)))
MIXED = (
    Field("f", FLOAT), Field("v2", VEC2), Field("v3", VEC3), Field("i", INT), Field("m3", MAT3), Field("m2", MAT2),
    Field("fa", FLOAT, 3), Field("v3a", VEC3, 2), Field("s", INNER), Field("tail", FLOAT), Field("sa", INNER, 2),
    Field("u", UVEC4), Field("last", VEC2),
)


@pytest.mark.parametrize(("std", "offsets", "size", "mat2_columns"), [
    ("std140", {"f": (0, 4, 0), "v2": (8, 8, 0), "v3": (16, 12, 0), "i": (28, 4, 0), "m3": (32, 48, 0), "m2": (80, 32, 0),
                "fa": (112, 48, 16), "v3a": (160, 32, 16), "s": (192, 32, 0), "tail": (224, 4, 0), "sa": (240, 64, 32),
                "u": (304, 16, 0), "last": (320, 8, 0)}, 336, 16),
    ("std430", {"f": (0, 4, 0), "v2": (8, 8, 0), "v3": (16, 12, 0), "i": (28, 4, 0), "m3": (32, 48, 0), "m2": (80, 16, 0),
                "fa": (96, 12, 4), "v3a": (112, 32, 16), "s": (144, 32, 0), "tail": (176, 4, 0), "sa": (192, 64, 32),
                "u": (256, 16, 0), "last": (272, 8, 0)}, 288, 8),
])
def test_offsets_worked_by_hand(std: str, offsets: dict[str, tuple[int, int, int]], size: int, mat2_columns: int) -> None:
    """(offset, size, array stride) of each member, worked by hand from GLSL 4.30 section 7.6.2.2: std140
    rounds arrays', structs' and matrix columns' alignment up to a vec4's, std430 does not."""
    lay = layout(Block("T", "buffer", std, MIXED))
    assert {n: (m.offset, m.size, m.stride) for n, m in lay.members.items()} == offsets
    assert lay.size == size and lay.members["m2"].column_stride == mat2_columns


def test_the_system_blocks_keep_their_bytes() -> None:
    """The layout as std140 lays it out: a 7904-byte Frame (the header of 30 vec4s: five matrices, four vec4s,
    the counts, last frame's view_proj and the jitter), 160-byte object rows."""
    assert (contract.FRAME_BYTES, contract.OBJECT_BYTES) == (7904, 160)
    assert (contract.FRAME_HEADER_VEC4S, contract.FRAME_VIEW_VEC4S, contract.FRAME_LIGHT_VEC4S) == (30, 6, 5)
    f = contract.FRAME_LAYOUT
    names = ("u_view", "u_viewport", "u_counts", "u_prev_view_proj", "u_jitter", "u_light_views[1].params",
             "u_lights[2].shadow")
    assert [f.offset(p) for p in names] == [0, 320, 384, 400, 464, 480 + 96 + 64, 480 + 24 * 96 + 2 * 80 + 64]
    o = contract.OBJECT_LAYOUT
    assert [o.offset(n) for n in ("model", "normal_matrix", "albedo_id", "params", "emissive")] == [0, 64, 112, 128, 144]


def test_a_bad_path_is_a_key_error() -> None:
    for path in ("u_nothing", "u_lights[64].shadow", "u_viewport.x", "u_lights[1].nothing"):
        with pytest.raises(KeyError):
            contract.FRAME_LAYOUT.offset(path)


def _leaves(lay: Layout, prefix: str = "") -> Iterator[tuple[str, Member]]:
    for name, m in lay.members.items():
        count = m.field.count
        for i in [None] if count is None else range(max(count, 1)):
            path = prefix + name + ("" if i is None else f"[{i}]")
            if m.struct is not None:
                yield from _leaves(m.struct, path + ".")
            else:
                yield path, m


def _driver_layout(ctx: Any, block: Block, defines: str = "") -> tuple[bytes, bytes]:
    """Each scalar component of the block written by a compute shader (GLSL generated from the
    description) and read back, beside the bytes the Python layout predicts."""
    lay = layout(block)
    want = np.zeros(lay.size // 4, dtype=np.float32)
    ints = want.view(np.int32)
    stmts: list[str] = []
    k = 0
    for path, m in _leaves(lay):
        t = m.field.type
        assert not isinstance(t, Struct)
        for c in range(t.cols):
            for r in range(t.rows):
                k += 1
                ref = path + (f"[{c}][{r}]" if t.cols > 1 else f"[{r}]" if t.rows > 1 else "")
                j = (lay.offset(path) + c * m.column_stride + r * 4) // 4
                if t.base == "float":
                    want[j], value = k, f"{k}.0"
                else:
                    ints[j], value = k, (f"{k}" if t.base == "int" else f"{k}u")
                stmts.append(f"    {ref} = {value};")
    src = "\n".join(["#version 430 core", defines, "layout(local_size_x = 1) in;", glsl_include("", block),
                     "void main() {", *stmts, "}"])
    buf = ctx.buffer(reserve=lay.size)
    prog = ctx.compute_shader(src)
    buf.bind_to_storage_buffer(0)
    prog.run(1)
    got = buf.read()
    buf.release()
    prog.release()
    return got, want.tobytes()


@pytest.mark.gl
@pytest.mark.parametrize("std", ["std140", "std430"])
def test_the_layout_rules_match_the_driver(gl_ctx: Any, std: str) -> None:
    got, want = _driver_layout(gl_ctx, Block("T", "buffer", std, MIXED, qualifiers="binding = 0"))
    assert got == want


@pytest.mark.gl
def test_the_system_blocks_match_the_driver(gl_ctx: Any) -> None:
    defines = f"#define MAX_LIGHTS {contract.MAX_LIGHTS}\n#define MAX_LIGHT_VIEWS {contract.MAX_LIGHT_VIEWS}"
    for block in (contract.FRAME, contract.OBJECTS):
        got, want = _driver_layout(gl_ctx, dataclasses.replace(block, kind="buffer", qualifiers="binding = 0",
                                                               access=""), defines)
        assert got == want, block.name
    prog = gl_ctx.program(vertex_shader="\n".join(["#version 430 core", defines, glsl_include("", contract.FRAME),
                                                   "void main() { gl_Position = u_view[0] + u_lights[1].shadow; }"]))
    assert prog["Frame"].size == contract.FRAME_BYTES


@pytest.fixture()
def gl_ctx() -> Any:
    """rgraph's own headless context (another one made current would be under the executors' feet)."""
    from rgraph.gl.context import gl_context

    return gl_context()


# ------------------------------------------------------------ GLSL and packers from one description

def test_the_generated_includes_on_disk_are_the_generator_s() -> None:
    """The files are the generated text, for readers and editors (the preprocessor serves the generated text
    itself). After a change to the descriptions: python -c 'from rgraph.lang.shaders import
    write_generated_includes as w; w()'."""
    for name, text in contract.generated_includes().items():
        assert (BUILTIN_SHADERS / name).read_text(encoding="utf-8") == text, name


def _expanded(tmp_path: Path, include: str) -> str:
    (tmp_path / "t.comp").write_text(f'#version 430 core\n#include "{include}"\nvoid main() {{}}\n')
    return preprocess(tmp_path / "t.comp", [tmp_path, BUILTIN_SHADERS], contract.global_defines(), Loc("p.yaml")).text


def test_a_changed_field_moves_the_glsl_and_the_packer_together(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from rgraph.scene.gpu_blocks import frame_block, objects_block
    from rgraph.scene.load import load_scene

    scene = load_scene("sunlit")
    before, rows_before = frame_block(scene, (64, 32)), objects_block(scene)
    fields = list(contract.FRAME.fields)
    at = next(i for i, f in enumerate(fields) if f.name == "u_jitter") + 1  # the header's last field
    fields.insert(at, Field("u_exposure", VEC4, doc="a new field"))
    monkeypatch.setattr(contract, "FRAME", dataclasses.replace(contract.FRAME, fields=tuple(fields)))
    rows = list(contract.OBJECT_DATA.fields)
    rows.insert(1, Field("prev_model", MAT4))
    monkeypatch.setattr(contract, "OBJECT_DATA", dataclasses.replace(contract.OBJECT_DATA, fields=tuple(rows)))
    monkeypatch.setattr(contract, "OBJECTS", dataclasses.replace(contract.OBJECTS, fields=(
        Field("objects", contract.OBJECT_DATA, 0),)))

    text = _expanded(tmp_path, "lib/frame.glsl")
    assert "vec4 u_exposure;" in text and text.index("u_jitter;") < text.index("u_exposure;") < text.index("u_light_views[")
    assert "mat4 prev_model;" in _expanded(tmp_path, "lib/objects.glsl")
    after = frame_block(scene, (64, 32)).view(np.int32)  # (ints in place: -1 reads as a NaN float)
    before = before.view(np.int32)
    split = contract.FRAME_LAYOUT.offset("u_light_views") // 4  # where the old layout's light views began
    assert after.size == before.size + 4
    assert np.array_equal(after[:split], before[:split]) and not after[split:split + 4].any()
    assert np.array_equal(after[split + 4:], before[split:])  # views and lights moved by the new vec4
    rows_after = objects_block(scene).reshape(len(scene.objects), -1)
    old = rows_before.reshape(len(scene.objects), -1)
    assert rows_after.shape[1] == old.shape[1] + 16
    assert np.array_equal(rows_after[:, :16], old[:, :16]) and np.array_equal(rows_after[:, 32:], old[:, 16:])


def test_the_bindings_reach_glsl_as_defines(tmp_path: Path) -> None:
    d = contract.global_defines()
    assert d["OBJECTS_SSBO_BINDING"] == contract.OBJECTS_SSBO_BINDING
    assert d["FIRST_PASS_SSBO_BINDING"] == contract.FIRST_PASS_SSBO_BINDING
    text = _expanded(tmp_path, "lib/objects.glsl")
    assert f"#define OBJECTS_SSBO_BINDING {contract.OBJECTS_SSBO_BINDING}" in text
    assert "layout(std430, binding = OBJECTS_SSBO_BINDING) readonly buffer Objects {" in text


def test_a_user_s_own_lib_frame_is_read_from_disk(tmp_path: Path) -> None:
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "frame.glsl").write_text("// mine\n")
    assert "// mine" in _expanded(tmp_path, "lib/frame.glsl")


# ------------------------------------------------------------ the reflection check, end to end

_HAND_FRAME = """#version 430 core
layout(local_size_x = 8, local_size_y = 8) in;
layout(std140) uniform Frame {
    mat4 u_view;
    mat4 u_proj;
    vec4 u_viewport;
};
layout(rgba8) uniform writeonly image2D u_out;
void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), u_viewport * u_view[0]); }
"""
_PIPELINE = ("version: 1\nresources:\n  out: {type: texture, format: rgba8}\n"
             "passes:\n  p: {kind: compute, compute: t.comp, images: {u_out: {image: out, access: write}},"
             " dispatch: {over: out}}\noutputs: {color: out}\n")


def _hand_edited(tmp_path: Path, shader: str = _HAND_FRAME) -> Path:
    (tmp_path / "t.comp").write_text(shader)
    (tmp_path / "p.yaml").write_text(_PIPELINE)
    return tmp_path / "p.yaml"


@pytest.mark.gl
@pytest.mark.parametrize("command", ["render", "lint"])
def test_a_hand_edited_frame_block_is_one_located_line(tmp_path: Path, command: str) -> None:
    p = _hand_edited(tmp_path)
    args = ["render", str(p), "default", "-o", str(tmp_path / "x.exr"), "--size", "8x8"] if command == "render" \
        else ["lint", str(p)]
    res = run_cli(*args)
    lines = [l for l in (res.stdout + res.stderr).splitlines() if "[block-layout]" in l]
    assert res.exit_code != 0 and "Traceback" not in res.stdout + res.stderr
    assert len(lines) == 1
    assert lines[0].startswith(f"{tmp_path / 't.comp'}:3:24: error: uniform block 'Frame' is 144 bytes")
    assert lines[0].endswith("[block-layout]")


_HAND_OBJECTS = """#version 430 core
layout(local_size_x = 8, local_size_y = 8) in;
struct Row { mat4 model; vec4 albedo_id; };
layout(std430, binding = 0) readonly buffer Objects { Row objects[]; };
layout(rgba8) uniform writeonly image2D u_out;
void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), objects[0].albedo_id); }
"""


@pytest.mark.gl
def test_a_hand_edited_objects_block_is_one_located_line(tmp_path: Path) -> None:
    res = run_cli("render", str(_hand_edited(tmp_path, _HAND_OBJECTS)), "default", "-o", str(tmp_path / "x.exr"),
                  "--size", "8x8")
    lines = [l for l in (res.stdout + res.stderr).splitlines() if "[block-layout]" in l]
    assert res.exit_code != 0 and len(lines) == 1
    assert lines[0].startswith(f"{tmp_path / 't.comp'}:4:45: error: storage block 'Objects' is 80 bytes as the shaders "
                               "declare it, but the system's Objects block is 160 bytes")


@pytest.mark.gl
def test_the_included_frame_block_passes_the_check(tmp_path: Path) -> None:
    shader = _HAND_FRAME.replace(_HAND_FRAME[_HAND_FRAME.index("layout(std140)"):_HAND_FRAME.index("layout(rgba8)")],
                                 '#include "lib/frame.glsl"\n#include "lib/objects.glsl"\n')
    shader = shader.replace("u_viewport * u_view[0]", "u_viewport * u_view[0] + objects[0].albedo_id")
    p = _hand_edited(tmp_path, shader)
    res = run_cli("render", str(p), "default", "-o", str(tmp_path / "x.exr"), "--size", "8x8")
    assert res.exit_code == 0, res.stdout + res.stderr


# ------------------------------------------------------------ the #if evaluator

@pytest.mark.parametrize(("expr", "value"), [
    ("1", True), ("0", False), ("A == 3", True), ("A >= 3 || B", True), ("A > 3 && B", False),
    ("defined(A) && !defined(C)", True), ("defined A", True), ("!(A - 3)", True), ("(A * 2 + 1) % 7 == 0", True),
    ("-A < 0", True), ("~0 == -1", True), ("1 << 4 == 16", True), ("0x10 == 16 && 010 == 8 && 3u == 3", True),
    ("7 / -2 == -3 && -7 % 2 == -1", True), ("NOT_DEFINED", False), ("E == 3", True), ("F == 0", True),
    ("A & 1 | 4 ^ 4", True), ("2 + 3 * 4 == 14", True), ("1 || 1 / 0 == 0 && 0", True),
    ("A == 3 // a comment", True), ("A /* a comment */ == 3", True),
])
def test_if_expressions(expr: str, value: bool) -> None:
    defs = {"A": "3", "B": "0", "E": "(A)", "F": "F"}
    assert eval_if(expr, defs, Loc("t.glsl", 1, 1)) is value


@pytest.mark.parametrize(("expr", "words"), [
    ("", "no expression"), ("1 +", "ends early"), ("(1", "expected ')'"), ("1 2", "unexpected '2'"),
    ("0.5 > 0", "integers only"), ("X > 0", "integers only"), ("1 / 0", "division by zero"), ("1 << 64", "shift"),
    ("G(1)", "function-like"), ("1 ? 2 : 3", "unexpected '?"), ("(" * 100 + "1" + ")" * 100, "nested deeper"),
    ("1" + " + 1" * 600, "longer than"), ("H", "more than"), ("08", "not an integer"),
])
def test_an_unreadable_if_is_a_located_error(expr: str, words: str) -> None:
    defs = {"X": "0.5", "G": "\0function-like", "H": "H1 + H1", **{f"H{i}": f"H{i + 1} + H{i + 1}" for i in range(1, 30)}}
    with pytest.raises(ShaderError) as err:
        eval_if(expr, defs, Loc("t.glsl", 4, 2))
    (d,) = err.value.diagnostics
    assert (str(d.loc), d.rule) == ("t.glsl:4:2", "shader-if") and words in d.message, d.message


def test_an_if_in_an_inactive_branch_is_not_evaluated() -> None:
    c = Conditions()
    live = [not c.feed(line) and c.active for line in ["#if 0", "#if 1.5 garbage", "a", "#endif", "#elif 1", "b", "#endif"]]
    assert live == [False, False, False, False, False, True, False]


def test_an_unreadable_if_in_a_pipeline_is_located(tmp_path: Path) -> None:
    (tmp_path / "t.comp").write_text("#version 430 core\nlayout(local_size_x = 8, local_size_y = 8) in;\n"
                                     "  #if MAX_LIGHTS > 0.5\n#endif\nlayout(rgba8) uniform writeonly image2D u_out;\n"
                                     "void main() { imageStore(u_out, ivec2(gl_GlobalInvocationID.xy), vec4(1)); }\n")
    (tmp_path / "p.yaml").write_text(_PIPELINE)
    res = run_cli("plan", str(tmp_path / "p.yaml"))
    assert res.exit_code != 0
    assert f"{tmp_path / 't.comp'}:3:3: error: cannot evaluate #if MAX_LIGHTS > 0.5" in res.stdout + res.stderr


def test_the_block_declaration_is_found_in_live_code(tmp_path: Path) -> None:
    from rgraph.lang.shaders import block_declaration

    (tmp_path / "inc.glsl").write_text("// uniform Frame in a comment\n#if MAX_LIGHTS < 0\nuniform Frame { vec4 a; };\n"
                                       "#endif\n  layout(std140) uniform   Frame { vec4 b; };\n")
    (tmp_path / "t.comp").write_text('#version 430 core\n#include "inc.glsl"\nvoid main() {}\n')
    src = preprocess(tmp_path / "t.comp", [tmp_path], contract.global_defines(), Loc("p.yaml"))
    assert str(block_declaration(src, "Frame")) == f"{tmp_path / 'inc.glsl'}:5:28"
    assert block_declaration(src, "Objects") is None


def test_the_arrays_sized_by_a_define_have_its_value() -> None:
    """``u_lights[MAX_LIGHTS]`` in the generated GLSL is as long as the description's count."""
    defines = contract.global_defines()
    sized = [f for block in (contract.FRAME, contract.OBJECTS) for f in block.fields if f.count_name]
    assert sized and all(defines[f.count_name] == f.count for f in sized)


@pytest.mark.parametrize(("body", "where", "message"), [
    ("#if 1\nint a;\n", "t.comp:2:1", "#if without #endif"),
    ("#endif\n", "t.comp:2:1", "#endif without #if"),
    ("#ifdef A\n#else\n#endif\n  #else\n", "t.comp:5:3", "#else without #if"),
])
def test_unbalanced_conditionals_are_located(tmp_path: Path, body: str, where: str, message: str) -> None:
    (tmp_path / "t.comp").write_text("#version 430 core\n" + body + "void main() {}\n")
    with pytest.raises(ShaderError) as err:
        preprocess(tmp_path / "t.comp", [tmp_path], {}, Loc("p.yaml"))
    (d,) = err.value.diagnostics
    assert str(d.loc) == f"{tmp_path}/{where}" and d.message == message and d.rule == "shader-if"
