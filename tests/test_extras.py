"""A command that needs an optional dependency it lacks says so in one line, naming the extra, and exits 2
before it renders anything (``bench --scaling`` rendered for 9 minutes on llvmpipe before saying it)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
from conftest import run_cli


@pytest.mark.parametrize("hidden, args, extra", [
    ("matplotlib", ["bench", "deferred", "default", "--scaling", "{tmp}/scal"], "plots"),
    ("matplotlib", ["tradeoff", "--study", "benchmarks/studies/shadow_map.yaml", "--out", "{tmp}/tr"], "tradeoff"),
    ("flip_evaluator", ["tradeoff", "--study", "benchmarks/studies/ibl.yaml", "--out", "{tmp}/tr"], "tradeoff"),
    ("moderngl_window", ["view", "ssao", "corner", "--offscreen", "--frames", "2"], "view"),
    ("ray", ["tradeoff", "--study", "fresnel", "--workers", "2", "--out", "{tmp}/tr"], "batch"),
])
def test_a_missing_extra_is_one_line_before_any_work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, hidden: str,
                                                       args: list[str], extra: str) -> None:
    monkeypatch.setitem(sys.modules, hidden, None)  # `import hidden` now raises ImportError
    res = run_cli(*(a.format(tmp=tmp_path) for a in args))
    assert res.exit_code == 2, res.stdout + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and f"pip install 'rgraph-gl[{extra}]'" in lines[0] and lines[0].endswith("[missing-extra]"), lines
    assert not any(tmp_path.iterdir())  # nothing measured, nothing written
    assert hidden != "ray" or "error: rgraph tradeoff on Ray workers" in lines[0], lines  # it said "rgraph batch"
