"""The depth pre-pass: no fragment stage, G-buffer loads its depth, overdraw drops to exactly one."""

from __future__ import annotations

import pytest
from conftest import run_cli

from rgraph.renderer import prepare
from rgraph.studies.bench import run_bench


def _gbuffer(result, name="gbuffer_lambert"):
    return next(p for p in result["passes"] if p["name"] == name)


def test_prepass_plan_matches_the_practice() -> None:
    plan = prepare("deferred_prepass", "overdraw", (64, 36)).plan
    assert [p.name for p in plan.passes] == ["depth_prepass", "gbuffer_lambert", "composition"]
    pre, gb = plan.passes[0], plan.passes[1]
    assert pre.depth is not None and gb.depth is not None
    assert set(pre.shaders) == {"vertex"} and not pre.color  # vertex stage only, no fragment shader
    assert (pre.depth.load, pre.depth.compare, pre.depth.write, pre.depth.clear) == ("clear", "less_equal", True, (1.0,))
    assert (gb.depth.load, gb.depth.compare, gb.depth.write, gb.depth.test) == ("load", "less_equal", False, True)
    assert "depth" in gb.reads() and "depth" not in gb.writes()


def test_overdraw_is_one_with_the_prepass_and_images_match(tmp_path) -> None:
    size = (192, 108)
    without = run_bench("deferred", "overdraw", size, frames=2, warmup=0)
    with_pre = run_bench("deferred_prepass", "overdraw", size, frames=2, warmup=0)
    assert _gbuffer(without)["overdraw"] > 5.0
    assert _gbuffer(with_pre)["overdraw"] == pytest.approx(1.0, abs=0.01)
    pre = _gbuffer(with_pre, "depth_prepass")
    assert pre["fragments"] == pytest.approx(_gbuffer(without)["fragments"], rel=1e-3)
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    for pipe, out in (("deferred", a), ("deferred_prepass", b)):
        res = run_cli("render", pipe, "overdraw", "-o", str(out), "--size", "192x108", "--aov", "N", "--aov", "P", "-q")
        assert res.exit_code == 0, res.stderr
    cmp = run_cli("compare", str(a), str(b), "--max-abs", "0")
    assert cmp.exit_code == 0, cmp.stdout + cmp.stderr


def test_pbr_prepass_covers_both_gbuffer_passes(tmp_path) -> None:
    plan = prepare("pbr_prepass", "pbr_spheres", (64, 36)).plan
    assert [p.name for p in plan.passes] == ["depth_prepass", "gbuffer_pbr", "composition"]
    gb = plan.pass_named("gbuffer_pbr")
    assert gb.depth is not None
    assert (gb.depth.load, gb.depth.write) == ("load", False)
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    for pipe, out in (("pbr", a), ("pbr_prepass", b)):
        assert run_cli("render", pipe, "pbr_spheres", "-o", str(out), "--size", "128x96", "-q").exit_code == 0
    assert run_cli("compare", str(a), str(b), "--max-abs", "0").exit_code == 0
