"""Hostile values in the pipeline features of issues 18 and 19 (light cameras, viewports, per-draw
uniforms, repeat counts that read the scene, once-passes, scene-sized textures, environments): each is
one located line with its rule and a non-zero exit, never an internal error."""

from __future__ import annotations

import re

import pytest
import yaml
from conftest import ROOT, run_cli

SHADOW = ROOT / "examples" / "shadow_map" / "shadow_map.yaml"
CASES = {
    "light index too large": ({"shadow_depth": {"camera": {"light": 10**9}}}, "camera-light"),
    "light a boolean": ({"shadow_depth": {"camera": {"light": True}}}, "wrong-type"),
    "shadow view -1": ({"shadow_depth": {"camera": {"light": None, "shadow": -1}}}, "camera-light"),
    "light by division by zero": ({"shadow_depth": {"camera": {"light": "${1/0}"}}}, "bad-expression"),
    "face 7": ({"shadow_depth": {"camera": {"light": "sun", "face": 7}}}, "bad-value"),
    "light and shadow": ({"shadow_depth": {"camera": {"light": "sun", "shadow": 0}}}, "invalid-value"),
    "viewport too wide": ({"shadow_depth": {"viewport": [0, 0, 10**9, 1]}}, "bad-viewport"),
    "viewport negative": ({"shadow_depth": {"viewport": [-1, 0, 1, 1]}}, "bad-viewport"),
    "viewport unknown name": ({"shadow_depth": {"viewport": ["${nope}", 0, 1, 1]}}, "unknown-name"),
    "unknown object property": ({"lit": {"draw": {"uniforms": {"u_sun": "${object.zzz}"}}}}, "object-property"),
    "vector for a scalar uniform": ({"lit": {"draw": {"uniforms": {"u_pcf": "${object.k}"}, "defaults": {"k": [1, 2, 3]}}}},
                                    "bad-uniform"),
    "huge per-draw value": ({"lit": {"draw": {"uniforms": {"u_pcf": "${object.index ** 999}"}}}}, "expression-limit"),
    "repeat a billion times": ({"shadow_depth": {"repeat": {"count": "${10**9}"}}}, "bad-size"),
    "once reading a per-frame target": ({"lit": {"once": True}}, "once-reads-frame"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_hostile_pipeline_values(tmp_path, name: str) -> None:
    passes, rule = CASES[name]
    for f in ("shadow_map.yaml", "shadow_lit.frag"):
        (tmp_path / f).write_text((SHADOW.parent / f).read_text())
    (tmp_path / "p.yaml").write_text(yaml.safe_dump({"version": 1, "extends": "shadow_map.yaml", "passes": passes}))
    res = run_cli("render", str(tmp_path / "p.yaml"), "sunlit", "-o", str(tmp_path / "o.exr"), "--size", "32x18")
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    assert res.exit_code == 2, res.stderr
    assert len(lines) == 1 and re.match(rf"^[^:]+:\d+:\d+: error: .+ \[{rule}\]$", lines[0]), lines
    assert "internal error" not in res.stderr and not (tmp_path / "o.exr").exists()


@pytest.mark.parametrize("scene, rule", [
    ({"environment": {"file": "nope.exr"}}, "missing-environment"),
    ({"environment": {"sky": {"resolution": 10**6}}}, "invalid-value"),
    ({"environment": {"sky": {}, "intensity": float("inf")}}, "invalid-value"),
    ({"lights": [{"type": "point", "position": [0, 1, 0], "shadow": {"pcf": 4}}]}, "invalid-value"),
    ({"lights": [{"type": "point", "position": [0, 1, 0], "shadow": {"resolution": 10**6}}]}, "invalid-value"),
    ({"objects": [{"shape": {"type": "sphere"}, "material": {"model": "lambert"}, "properties": {"t": [1, 2, 3, 4, 5]}}]},
     "wrong-type"),
])
def test_hostile_scene_values(tmp_path, scene: dict, rule: str) -> None:
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(scene))
    res = run_cli("render", "ibl", str(tmp_path / "s.yaml"), "-o", str(tmp_path / "o.exr"), "--size", "16x16")
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    assert res.exit_code == 2 and len(lines) == 1 and lines[0].endswith(f"[{rule}]"), res.stderr
    assert "internal error" not in res.stderr


def test_an_invalid_count_in_a_repeat_group_is_one_error(tmp_path) -> None:
    """``blur_h`` repeated ``bloom.passes * 100`` times was two errors: the bad count, and the group's
    members repeating different numbers of times ([0, 2]) because of it."""
    bloom = ROOT / "examples" / "bloom"
    for f in bloom.iterdir():
        (tmp_path / f.name).write_text(f.read_text())
    text = (tmp_path / "bloom.yaml").read_text()
    first = 'repeat: {count: "${bloom.passes}", group: blur}'
    assert text.count(first) == 2
    (tmp_path / "bloom.yaml").write_text(text.replace(first, 'repeat: {count: "${bloom.passes * 100}", group: blur}', 1))
    res = run_cli("lint", str(tmp_path / "bloom.yaml"))
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    assert res.exit_code != 0 and len(lines) == 1, lines
    assert re.match(r"^.*bloom\.yaml:\d+:\d+: error: repeat count must be an integer in 0\.\.64, got 400 \[bad-size\]$",
                    lines[0]), lines
