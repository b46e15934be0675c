"""The second fuzz campaign's findings on the surfaces added in the last rounds (tests/fuzz/harness.py's
long run), each reproduced here and fixed at its cause: no internal error, one located line, before any
work."""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import run_cli


def _one_line(res, exit_code: int = 2) -> str:
    lines = res.stderr.strip().splitlines()
    assert res.exit_code == exit_code and len(lines) == 1 and "internal error" not in res.stderr, res.stderr
    return lines[0]


def test_an_integer_of_too_many_digits_in_any_yaml_is_located(tmp_path: Path) -> None:
    """Python refuses str-to-int past 4,300 digits: every YAML file rgraph reads raised that ValueError."""
    f = tmp_path / "p.yaml"
    f.write_text("version: 1\nextends: deferred\nparams:\n  fuzz.k: {type: int, default: " + "9" * 5000 + "}\n")
    line = _one_line(run_cli("lint", str(f)))
    assert line.startswith(f"{f}:4:32: error: an integer of too many digits") and line.endswith("[yaml-value]")


def test_a_viewer_script_of_huge_numbers_is_located(tmp_path: Path) -> None:
    from rgraph.core.errors import UsageError
    from rgraph.viewer.script import load_script

    for text, words in (('{"frame": 1, "zoom": ' + "9" * 5000 + "}\n", "bad JSON: a number of too many digits"),
                        ('{"frame": 1, "zoom": 1' + "0" * 400 + "}\n", "got an integer of 401 digits")):
        (tmp_path / "s.jsonl").write_text(text)
        with pytest.raises(UsageError) as e:
            load_script(tmp_path / "s.jsonl")
        assert words in str(e.value) and e.value.diagnostics[0].rule == "bad-script"
    os.mkfifo(tmp_path / "f.jsonl")  # a named pipe as the script: read without a check, it hung
    with pytest.raises(UsageError, match="not a regular file"):
        load_script(tmp_path / "f.jsonl")


@pytest.mark.parametrize("value", ["ssao.samples=[1", "ssao.samples=*a", "ssao.samples=8\n9"])
def test_a_sweep_value_is_read_as_a_set_value(tmp_path: Path, value: str) -> None:
    res = run_cli("tradeoff", "ssao", "corner", "--sweep", value, "--reference", "config", "--size", "16x9", "--frames", "1",
                  "--out", str(tmp_path / "o"))
    assert _one_line(res).startswith("--sweep:1:1: error: ") and not (tmp_path / "o").exists()


def test_a_tradeoff_out_that_cannot_be_written_is_said_before_rendering(tmp_path: Path) -> None:
    (tmp_path / "afile").write_text("")
    for out, words in ((tmp_path / ("n" * 300), "longer than 255 bytes"), (tmp_path / "afile" / "x", "is a file, not a folder"),
                       (Path("/proc/x"), "no permission to write in /proc")):
        res = run_cli("tradeoff", "ssao", "corner", "--sweep", "ssao.samples=8", "--reference", "config", "--size", "16x9",
                      "--frames", "1", "--out", str(out))
        line = _one_line(res)
        assert line.startswith("--out:1:1: error: cannot write the study's files") and words in line


def test_view_options_are_checked_before_the_window(tmp_path: Path) -> None:
    pytest.importorskip("moderngl_window")
    pytest.importorskip("imgui_bundle")
    base = ["view", "deferred", "corner", "--offscreen", "--size", "16x9"]
    assert _one_line(run_cli(*base, "--frames", "2", "--set", "ssao.samples")) == \
        "--set:1:1: error: --set 'ssao.samples': expected name=value [bad-set]"
    assert "is not in the range 1<=x<=100000" in _one_line(run_cli(*base, "--frames", "1000000000"))
    assert _one_line(run_cli(*base, "--frames", "2", "--screenshot", str(tmp_path / "x.jpg"))).startswith(
        "--screenshot:1:1: error: a screenshot is a PNG file")


def test_compare_of_an_empty_name_and_of_infinities(tmp_path: Path) -> None:
    import rgraph

    assert _one_line(run_cli("compare", "", "b.exr")) == "'': error: an empty file name [io]"
    a = np.zeros((2, 2, 3), np.float32)
    a[0, 0, 0] = np.inf
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy's "invalid value in subtract" was printed on stderr
        res = rgraph.compare(a, a.copy())
    assert res.nonfinite == 2 and not res.passed


def test_a_corrupt_png_is_one_located_line_without_libpngs_own(tmp_path: Path) -> None:
    """libpng printed "libpng error: ..." on stderr itself before the located error."""
    import subprocess
    import sys

    (tmp_path / "bad.png").write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    (tmp_path / "s.yaml").write_text("environment: {file: bad.png}\nobjects: [{shape: {type: sphere}, material: {model: pbr}}]\n")
    done = subprocess.run([sys.executable, "-m", "rgraph", "render", "ibl", "s.yaml", "-o", "out.exr", "--size", "16x16"],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120)
    lines = done.stderr.strip().splitlines()
    assert done.returncode == 2 and len(lines) == 1 and lines[0].startswith("s.yaml:1:21: error: cannot read environment image")
