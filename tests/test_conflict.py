"""The other ``rgraph`` (an unrelated project owning that name on the index) installed beside rgraph-gl: the
two share ``site-packages/rgraph/``; ``import rgraph`` and the command say so in one line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from conftest import ROOT

from rgraph.core.conflict import foreign_rgraph


def test_the_other_projects_metadata_is_found_beside_the_package(tmp_path: Path) -> None:
    (tmp_path / "rgraph_gl-0.2.0.dist-info").mkdir()
    assert foreign_rgraph(tmp_path) is None  # ours
    (tmp_path / "rgraph-0.5.0.dist-info").mkdir()
    assert foreign_rgraph(tmp_path) == "rgraph 0.5.0"
    assert foreign_rgraph(tmp_path / "nope") is None
    assert foreign_rgraph() is None  # this checkout


def test_import_and_command_say_it_in_one_line(tmp_path: Path) -> None:
    site = tmp_path / "site-packages"
    site.mkdir()
    (site / "rgraph").symlink_to(ROOT / "rgraph", target_is_directory=True)
    (site / "rgraph-0.5.0.dist-info").mkdir()
    env = {**os.environ, "PYTHONPATH": str(site)}
    imp = subprocess.run([sys.executable, "-c", "import rgraph"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert imp.returncode == 1 and "ImportError: rgraph: the unrelated package 'rgraph 0.5.0'" in imp.stderr
    cmd = subprocess.run([sys.executable, "-m", "rgraph", "list"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert cmd.returncode == 2 and cmd.stdout == ""
    assert cmd.stderr.strip().splitlines() == [cmd.stderr.strip()] and "pip uninstall rgraph" in cmd.stderr
