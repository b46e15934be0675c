"""Shared test helpers: paths, an in-process CLI runner, and GL / asset availability."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

ROOT = Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests"
ASSETS = ROOT.parent / "shared" / "assets"


def run_cli(*args: str):
    """Run ``rgraph ARGS`` in-process; the result has .exit_code, .stdout and .stderr."""
    from rgraph.cli import cli

    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


@pytest.fixture(autouse=True, scope="session")
def _own_cache(tmp_path_factory: pytest.TempPathFactory) -> None:
    """The once-pass cache in a folder of the test session's own (subprocesses inherit it): no test reads
    what an earlier run, or the user, left in the user cache folder, and none leaves anything there."""
    import os

    os.environ["RGRAPH_CACHE_DIR"] = str(tmp_path_factory.mktemp("once-cache"))


@pytest.fixture(autouse=True)
def _in_root(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tests run from the project root so that displayed paths are stable."""
    monkeypatch.chdir(ROOT)


def asset(*parts: str) -> Path:
    """A shared test asset, or a clean skip when ../shared/assets is absent."""
    p = ASSETS.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"shared asset not available: {p}")
    return p


def render_job(pipeline: str, scene: str, size: tuple[int, int], overrides=(), aovs=()):
    """Compile, run one frame and read back: (job, outputs)."""
    from rgraph.renderer import prepare

    job = prepare(pipeline, scene, size, list(overrides), aovs)
    with job.executor() as ex:
        ex.run_frame()
        ex.check()
        out = ex.outputs()
    return job, out


def world_positions(job, out):
    """The P AOV (view space) moved to world space, float64."""
    import numpy as np

    from rgraph.scene.data import view_matrix

    P = out.aovs["P"][1].astype(np.float64)
    inv = np.linalg.inv(view_matrix(job.scene))
    return P @ inv[:3, :3].T + inv[:3, 3]


def assert_matches_golden(name: str, tmp_path, render_args, channels: str) -> None:
    """Render with the CLI and compare with tests/golden/NAME.exr under the shared golden tolerances."""
    out = tmp_path / f"{name}.exr"
    res = run_cli("render", *render_args, "-o", str(out), "-q")
    assert res.exit_code == 0, res.stderr
    cmp = run_cli("compare", f"tests/golden/{name}.exr", str(out), "--channels", channels,
                  "--max-mean", "2e-3", "--fail-threshold", "0.02", "--max-fail-ratio", "0.005")
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr


_MISSING_EXTRA = re.compile(r"needs ([A-Za-z0-9_.-]+), which is not installed")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Any:
    """A test that fails only because an optional extra (embreex, flip-evaluator, ...) is not installed on this
    machine (a GPU host with the core wheels alone) is skipped, naming it; where the package is importable, a
    missing-extra error is a real failure and stays one."""
    outcome = yield
    report = outcome.get_result()
    if report.when != "call" or not report.failed or call.excinfo is None:
        return
    found = _MISSING_EXTRA.search(str(call.excinfo.value))
    if found is None:
        return
    module = {"flip-evaluator": "flip_evaluator"}.get(found.group(1), found.group(1).replace("-", "_"))
    if importlib.util.find_spec(module) is None:
        report.outcome, report.longrepr = "skipped", (str(item.path), item.location[1] or 0,
                                                      f"Skipped: needs the optional {found.group(1)} (not installed here)")
