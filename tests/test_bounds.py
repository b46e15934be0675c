"""Every count and value a user gives is bounded before anything is built (issue 33's fuzz findings): an
alias bomb in a --set value, a line break in one, a study's frames or sweep product, a suite's frames —
each one located line, never an out-of-memory internal error."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_cli

BOMB = ("[&a [1,1,1,1,1,1,1,1,1,1], &b [*a,*a,*a,*a,*a,*a,*a,*a,*a,*a], &c [*b,*b,*b,*b,*b,*b,*b,*b,*b,*b], "
        "&d [*c,*c,*c,*c,*c,*c,*c,*c,*c,*c], &e [*d,*d,*d,*d,*d,*d,*d,*d,*d,*d], &f [*e,*e,*e,*e,*e,*e,*e,*e,*e,*e]]")


@pytest.mark.parametrize("value, words", [
    (BOMB, "document expands to more than 200000 nodes"),
    ("8\n16", "a value is one line"),
])
def test_a_set_value_is_read_with_the_files_limits(value: str, words: str) -> None:
    res = run_cli("plan", "ssao", "--size", "16x9", "--set", f"ssao.samples={value}")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].startswith("--set:1:1: error: ") and words in lines[0], lines


@pytest.mark.parametrize("text, where, words", [
    ("frames: 1000000000\n", ":8:9:", "'frames' must be <= 100000, got 1000000000"),
    ("frames: -1\n", ":8:9:", "'frames' must be >= 1, got -1"),
    ("warmup: 1000000000\n", ":8:9:", "'warmup' must be <= 100000"),
])
def test_a_studys_frames_are_bounded_at_their_line(tmp_path: Path, text: str, where: str, words: str) -> None:
    study = tmp_path / "s.yaml"
    study.write_text("pipeline: ssao\nscene: corner\nsize: 16x9\nsweeps:\n  ssao.samples: [8, 16]\n"
                     "references: [config]\npasses: [ssao]\n" + text)
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and where in lines[0] and words in lines[0], lines
    assert not (tmp_path / "out").exists()


def test_a_sweep_product_beyond_the_bound_is_refused_before_rendering(tmp_path: Path) -> None:
    values = ", ".join(str(v) for v in range(1, 101))
    study = tmp_path / "s.yaml"
    study.write_text(f"pipeline: ssao\nscene: corner\nsize: 16x9\nsweeps:\n  ssao.samples: [{values}]\n"
                     f"  ssao.radius: [{values}]\n  ssao.bias: [0.01, 0.02]\nreferences: [config]\n")
    res = run_cli("tradeoff", "--study", str(study), "--out", str(tmp_path / "out"))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1, lines
    assert "the sweeps make 20000 configurations; a study renders at most 10000 [bad-sweep]" in lines[0], lines


def test_a_suites_frames_are_bounded(tmp_path: Path) -> None:
    suite = tmp_path / "suite.yaml"
    suite.write_text("frames: 1000000000\nruns:\n  - {name: d, pipeline: deferred, scene: default, size: 16x9}\n")
    res = run_cli("bench", "--suite", str(suite))
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 2 and len(lines) == 1 and f"{suite}:1:9:" in lines[0], lines


def test_include_width_is_bounded(tmp_path: Path) -> None:
    """Four 300-byte files each including the next twenty times (20 x 20 x 20) linted for 36-53 s."""
    import time

    for level in range(3):
        (tmp_path / f"f{level}.yaml").write_text(f"include: [{', '.join([f'f{level + 1}.yaml'] * 20)}]\n")
    (tmp_path / "f3.yaml").write_text("params: {x: {type: int, default: 1}}\n")
    (tmp_path / "p.yaml").write_text("version: 1\nextends: deferred\ninclude: [f0.yaml]\n")
    started = time.perf_counter()
    res = run_cli("lint", str(tmp_path / "p.yaml"), "--no-gl")
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == 1 and len(lines) == 1 and lines[0].endswith("[include-depth]"), lines
    assert "more than 256 files" in lines[0] and time.perf_counter() - started < 20


def test_a_ping_pong_whose_last_copy_is_culled_says_so(tmp_path: Path) -> None:
    """An even repeat count of a ping-pong leaves its result in the other texture: the last copy was culled
    and render said only "1 culled"; now lint and render warn at the pass, naming the copy and its target."""
    (tmp_path / "blur.frag").write_text("#version 430 core\nuniform sampler2D u_src;\nin vec2 v_uv;\n"
                                        "layout(location = 0) out vec4 o_color;\nvoid main() { o_color = texture(u_src, v_uv) * 0.5; }\n")
    (tmp_path / "p.yaml").write_text(
        "version: 1\nextends: deferred\nresources:\n  ping: {type: texture, format: rgba16f}\n"
        "  pong: {type: texture, format: rgba16f}\npasses:\n  seed:\n    kind: fullscreen\n    fragment: blur.frag\n"
        "    samplers: {u_src: hdr}\n    color: [{target: ping}]\n  blur:\n    kind: fullscreen\n    fragment: blur.frag\n"
        "    repeat: {count: 4}\n    samplers: {u_src: \"${'ping' if repeat.index % 2 == 0 else 'pong'}\"}\n"
        "    color: [{target: \"${'pong' if repeat.index % 2 == 0 else 'ping'}\"}]\noutputs: {color: pong}\n")
    for args in (["lint", str(tmp_path / "p.yaml"), "--no-gl"],
                 ["render", str(tmp_path / "p.yaml"), "default", "-o", str(tmp_path / "o.exr"), "--size", "16x9"]):
        res = run_cli(*args)
        warn = [line for line in (res.stdout + res.stderr).splitlines() if "[repeat-culled]" in line]
        assert len(warn) == 1 and warn[0].startswith(f"{tmp_path / 'p.yaml'}:12:3: warning: the last 1 of the 4 copies "
                                                     "of 'blur' (blur.3)") and "(ping)" in warn[0], res.stderr
