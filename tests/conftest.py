"""Shared test helpers: paths, an in-process CLI runner, and GL / asset availability."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from click.testing import CliRunner

ROOT = Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests"
ASSETS = ROOT.parent / "shared" / "assets"


def run_cli(*args: str):
    """Run ``rgraph ARGS`` in-process; the result has .exit_code, .stdout and .stderr."""
    from rgraph._cli import cli

    return CliRunner().invoke(cli, list(args), catch_exceptions=False)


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
