"""What ships, listed: ``rgraph list`` and ``rgraph.builtins()`` name every built-in the commands take, with a
summary and a location that is never a machine path; not-found errors point there; ``rgraph.compare`` judges
Frames, arrays or files strictly by default."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, run_cli

import rgraph
from rgraph.core.errors import ImageError, UsageError


def test_every_builtin_is_listed_by_the_name_commands_take() -> None:
    names = {kind: {b.name for b in rgraph.builtins(kind)} for kind in ("pipelines", "scenes", "studies", "examples")}
    assert names["pipelines"] == {p.stem for p in (ROOT / "pipelines").glob("*.yaml")}
    assert names["scenes"] == {p.stem for p in (ROOT / "scenes").glob("*.yaml")}
    assert names["studies"] == {p.stem for p in (ROOT / "benchmarks" / "studies").glob("*.yaml")}
    assert {"fog", "bloom", "batch"} <= names["examples"]
    for b in rgraph.builtins():
        assert b.summary and "\n" not in b.summary and len(b.summary) <= 110, b
        assert b.location.startswith("builtin:") and str(ROOT) not in b.location, b


def test_a_summary_is_the_description_or_the_first_sentence_of_the_comment(tmp_path) -> None:
    from rgraph.lang.catalog import summary

    (tmp_path / "a.yaml").write_text("# First sentence, on\n# two lines. Second sentence.\nversion: 1\n")
    (tmp_path / "b.yaml").write_text("# ignored\ndescription: the   description\n")
    assert summary(tmp_path / "a.yaml") == "First sentence, on two lines"
    assert summary(tmp_path / "b.yaml") == "the description"


def test_list_prints_text_and_json() -> None:
    text = run_cli("list")
    assert text.exit_code == 0 and "pipelines:" in text.stdout and "scenes:" in text.stdout
    assert any(line.split()[:1] == ["default"] for line in text.stdout.splitlines())
    js = run_cli("list", "scenes", "--format", "json")
    assert js.exit_code == 0
    rows = json.loads(js.stdout)
    assert {r["kind"] for r in rows} == {"scenes"} and "sunlit" in {r["name"] for r in rows}
    bad = run_cli("list", "nope")
    assert bad.exit_code == 2 and "[usage]" in bad.stderr


def test_an_unknown_kind_in_the_api_is_one_located_error() -> None:
    with pytest.raises(UsageError) as e:
        rgraph.builtins("scene")
    assert str(e.value) == ("kind:1:1: error: no kind of built-in 'scene' (did you mean 'scenes'?); there are: "
                            "pipelines, scenes, studies, examples [unknown-kind]")


def test_a_bare_name_that_is_no_builtin_points_to_the_list() -> None:
    res = run_cli("render", "nosuch", "default", "-o", "out/x.exr")
    assert res.exit_code == 2
    assert "built-in: bloom, deferred" in res.stderr and "`rgraph list pipelines` describes them" in res.stderr


def test_a_closed_pipe_ends_the_command_quietly() -> None:
    """`rgraph list | head -1`: the reader goes away; no internal error, no traceback."""
    code = "import sys; sys.argv = ['rgraph', 'list']; from rgraph.cli import main; main()"
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.read(1)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(60) in (0, 141) and "internal error" not in err and "Traceback" not in err, err


def test_compare_is_strict_by_default_and_takes_a_tolerance() -> None:
    a = np.zeros((4, 6, 3), np.float32)
    b = a + 1e-3
    strict = rgraph.compare(a, b)
    assert not strict.passed and not strict and strict.tolerance.strict
    assert strict.problems(strict.tolerance)[0].startswith("max error 0.001 > 1e-06")
    loose = rgraph.compare(a, b, tolerance=rgraph.Tolerance(max_abs=1e-2))
    assert loose.passed and loose.max == pytest.approx(1e-3)
    assert rgraph.compare(a, a).passed


def test_a_tolerance_error_names_the_field_in_the_api_and_the_flag_in_the_cli() -> None:
    with pytest.raises(ImageError) as e:
        rgraph.Tolerance(max_mean=-1)
    assert str(e.value).startswith("tolerance.max_mean:1:1: error: max_mean must be")
    res = run_cli("compare", "a.exr", "b.exr", "--max-mean", "-1")
    assert res.exit_code == 2 and res.stderr.startswith("--max-mean:1:1: error: --max-mean must be a finite number")


def test_a_kind_that_is_no_string_is_one_located_error() -> None:
    with pytest.raises(UsageError) as e:
        rgraph.builtins(3)  # type: ignore[arg-type]
    assert e.value.diagnostics[0].rule == "bad-argument" and "got int 3" in str(e.value)
