"""benchmarks/peers.py runs with whatever is installed: rgraph's rows always, absent peers as notes."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT


@pytest.mark.slow
def test_peers_harness_runs_rgraph_and_reports_missing_peers(tmp_path) -> None:
    out = tmp_path / "peers.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "peers.py"), "--size", "96x54", "--frames", "2",
                           "--warmup", "0", "--json", str(out)], capture_output=True, text=True, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    rows = {r["label"]: r for r in data["results"]}
    for label in ("rgraph ssao (fragment, full-resolution AO)", "rgraph ssao (fragment, ssao.scale=0.5)", "rgraph pbr",
                  # the equal-quality rows of issue 22: full-resolution 64-sample AO + blur in every configuration
                  "rgraph ssao_compute (compute SSAO + blur, full-res AO)",
                  "rgraph full (compute SSAO + blur + composition, full-res AO)",
                  "rgraph visibility (full + compute visibility buffer, full-res AO)",
                  "rgraph ssao (fragment, full-res AO, position_format=r32f)"):
        assert rows[label]["wall"]["median_ms"] > 0
        if "full-res" in label:
            assert rows[label]["params"]["ssao.samples"] == 64 and rows[label]["params"]["ssao.scale"] == 1.0
    assert rows["rgraph ssao (fragment, full-resolution AO)"]["ssao_blur_gpu_ms"] > 0
    assert any("moderngl-window SSAO example: skipped (no --mglw-programs)" in n for n in data["notes"])
    assert not list(tmp_path.glob("*.tmp"))  # written through a temporary file


def test_merged_mesh_is_in_world_space() -> None:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from peers import merged_mesh

    from rgraph.scene.load import load_scene

    scene = load_scene(ROOT / "scenes" / "default.yaml")
    pos, nrm, idx = merged_mesh(scene)
    assert len(pos) == sum(len(scene.meshes[o.mesh].positions) for o in scene.objects)
    assert idx.max() == len(pos) - 1
    np.testing.assert_allclose(np.linalg.norm(nrm, axis=1), 1.0, atol=1e-5)
    # the box (translated to x = -1.6, 1 m wide) spans x in about [-2.3, -0.9] in the world
    box = next(i for i, o in enumerate(scene.objects) if o.name == "box")
    start = sum(len(scene.meshes[o.mesh].positions) for o in scene.objects[:box])
    xs = pos[start:start + len(scene.meshes[scene.objects[box].mesh].positions), 0]
    assert -2.4 < xs.min() < -1.6 < xs.max() < -0.8
