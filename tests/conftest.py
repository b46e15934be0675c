"""Shared test helpers: paths, an in-process CLI runner, and GL / asset availability."""

from __future__ import annotations

from pathlib import Path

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
