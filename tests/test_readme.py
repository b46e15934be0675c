"""The README's example pipeline is real: it lints clean, plans as described and renders."""

from __future__ import annotations

import re

import numpy as np
from conftest import ROOT, run_cli


def _example() -> str:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"## The pipeline language.*?```yaml\n(.*?)```", text, re.S)
    assert block
    return block.group(1)


def test_readme_example_lints_plans_and_renders(tmp_path) -> None:
    f = ROOT / "pipelines" / ".readme_example.yaml"
    f.write_text(_example())
    try:
        rel = str(f.relative_to(ROOT))
        res = run_cli("lint", rel)
        assert res.exit_code == 0, res.stderr
        plan = run_cli("plan", rel, "--scene", "default", "--format", "json")
        assert plan.exit_code == 0, plan.stderr
        import json

        data = json.loads(plan.stdout)
        assert [p["name"] for p in data["passes"]] == ["gbuffer", "glow", "composition"]
        assert data["passes"][2]["barriers"] == ["texture_fetch"]
        out = tmp_path / "tiny.exr"
        res = run_cli("render", rel, "default", "-o", str(out), "--size", "64x36", "--aov", "depth")
        assert res.exit_code == 0, res.stderr
        from rgraph.images.exr import read_exr

        img = read_exr(out)
        depth = img.group("depth")
        assert np.isfinite(img.pixels).all()
        assert depth.max() == 1.0 and 0.5 < depth.min() < 1.0  # background at the far plane, geometry nearer
    finally:
        f.unlink()
