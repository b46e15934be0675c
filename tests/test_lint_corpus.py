"""The broken-pipeline corpus: every file names the rule and the exact line:col it must trigger."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import TESTS, run_cli

from rgraph.compiler.lint_file import lint_file

CORPUS = TESTS / "lint_corpus"
CASES = sorted(p for p in CORPUS.glob("*.yaml") if p.read_text().startswith("# expect:"))
FATAL_RULES = {"yaml-syntax", "duplicate-key", "yaml-too-large", "yaml-too-deep", "yaml-encoding", "io"}


def _expected(path: Path) -> tuple[set[str], list[str]]:
    text = path.read_text()
    exp = re.match(r"# expect: (.*)", text).group(1)  # type: ignore[union-attr]
    args = re.findall(r"^# args: (.*)$", text, re.M)
    return {e.strip() for e in exp.split(",")}, (args[0].split() if args else [])


def _found(path: Path, diags) -> set[str]:
    out = set()
    for d in diags:
        pos = f"{d.loc.line}:{d.loc.col}"
        if Path(d.loc.file).name != path.name:
            pos = f"{Path(d.loc.file).name}:{pos}"
        out.add(f"{pos} {d.rule}")
    return out


def test_corpus_is_large_enough() -> None:
    assert len(CASES) >= 25
    rules = {e.split()[-1] for p in CASES for e in _expected(p)[0]}
    assert len(rules) >= 25, sorted(rules)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_rule_and_location(path: Path) -> None:
    expected, args = _expected(path)
    overrides = [args[i + 1] for i, a in enumerate(args) if a == "--set"]
    scene = next((args[i + 1] for i, a in enumerate(args) if a == "--scene"), None)
    diags, fatal = lint_file(str(path.relative_to(TESTS.parent)), overrides, scene=scene)
    assert _found(path, diags) == expected
    assert fatal == any(e.split()[-1] in FATAL_RULES for e in expected)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_cli_exit_code_and_one_line_per_finding(path: Path) -> None:
    expected, args = _expected(path)
    res = run_cli("lint", str(path.relative_to(TESTS.parent)), *args)
    want = 2 if any(e.split()[-1] in FATAL_RULES for e in expected) else 1
    assert res.exit_code == want
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    assert len(lines) == len(expected)
    assert all(re.match(r"^[^:]+:\d+:\d+: (error|warning): .+ \[[a-z-]+\]$", l) for l in lines), lines
    assert "Traceback" not in res.output + res.stderr


def test_json_and_github_formats() -> None:
    import json

    res = run_cli("lint", "tests/lint_corpus/cycle.yaml", "--format", "json")
    data = json.loads(res.stdout)
    assert res.exit_code == 1
    assert data[0]["rule"] == "cycle" and data[0]["loc"] == {"file": "tests/lint_corpus/cycle.yaml", "line": 7, "col": 3}
    res = run_cli("lint", "tests/lint_corpus/cycle.yaml", "--format", "github")
    assert res.stdout.startswith("::error file=tests/lint_corpus/cycle.yaml,line=7,col=3,title=cycle::cycle: first -> second -> first")


def test_builtin_pipelines_are_clean() -> None:
    files = sorted(str(p.relative_to(TESTS.parent)) for p in (TESTS.parent / "pipelines").glob("*.yaml"))
    assert files
    res = run_cli("lint", *files)
    assert res.exit_code == 0, res.stderr
    assert res.stderr == ""


def test_missing_file_is_exit_2() -> None:
    res = run_cli("lint", "tests/lint_corpus/nope.yaml")
    assert res.exit_code == 2
    assert res.stderr.strip() == "tests/lint_corpus/nope.yaml: error: no such pipeline file (nor a built-in pipeline of that name) [io]"


@pytest.mark.parametrize("source,locations", [
    ("layout(location = 0) out vec4 o;", {0}),
    ("out vec4 c;", {0}),
    ("layout(location = 0) out vec4 o[3];", {0, 1, 2}),
    ("layout(location = 1)\n  out vec4\n  o;", {1}),                       # a declaration over lines
    ("/* layout(location = 1) out vec4 x; */ layout(location = 0) out vec4 o;", {0}),
    ("void f(out vec3 S,\n       out ivec2 hit) { S = vec3(0); }\nlayout(location = 2) out vec4 o;", {2}),
    ("#if 0\nlayout(location = 1) out vec4 x;\n#endif\nlayout(location = 0) out vec4 o;", {0}),
    ("layout(location = 0) out vec4 o[NOUT];", None),                        # unknowable without the compiler
    ("out vec4 a, b;", None),
    ("layout(location = 0x1) out vec4 o;", None),
    ("out vec4 a;\nlayout(location = 1) out vec4 b;", None),
])
def test_fragment_output_locations_for_unwritten_attachment(source, locations) -> None:
    from rgraph.lang.shaders import active_outputs

    assert active_outputs("#version 430 core\n" + source) == locations


@pytest.mark.parametrize("source,count", [
    ("uniform writeonly image2D u_x;\nvoid main() { imageStore(u_x, ivec2(0), vec4(1)); }", 2),
    ("uniform writeonly image2D u_x;\nvoid main() { } // imageStore(u_x, ivec2(0), vec4(1));", 1),
    ("uniform writeonly image2D u_x;\n#if 0\nvoid main() { imageStore(u_x, ivec2(0), vec4(1)); }\n#endif", 1),
    ("uniform writeonly image2D u_x;\n#define OUT u_x\nvoid main() { imageStore(OUT, ivec2(0), vec4(1)); }", 2),
    ("uniform writeonly image2D u_x;\n#ifdef NOPE\n#define OUT u_x\n#endif", 1),
    ("uniform writeonly image2D u_x; /* u_x\n u_x */ void main() { }", 1),
    ("uniform writeonly image2D u_xy;\nvoid main() { imageStore(u_xy, ivec2(0), vec4(1)); }", 0),
])
def test_identifier_uses_for_unstored_images(source, count) -> None:
    """``u_x`` counted in live code only (comments and dead branches out, macro bodies in), whole words."""
    from rgraph.lang.shaders import active_identifier_counts

    assert active_identifier_counts("#version 430 core\n" + source)["u_x"] == count


def test_lint_takes_built_in_scenes_by_name() -> None:
    """`rgraph lint default` said no such pipeline file (and to give it as the SCENE argument of render)."""
    res = run_cli("lint", "default", "cornell")
    assert res.exit_code == 0 and res.stderr == "", res.stderr
