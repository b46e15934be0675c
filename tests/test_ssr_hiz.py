"""Hierarchical SSR tracing on a Hi-Z pyramid (ssr.trace: hiz): the pyramid is the nearest depth of each
cell (checked in numpy), and the traversal finds the linear march's reflections in fewer steps."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from rgraph import Renderer, compile_plan, load_pipeline
from rgraph.gl.executor import Executor
from rgraph.scene.gpu_view import SceneGPUView
from rgraph.scene.load import load_scene

SIZE = (160, 90)


@pytest.fixture(scope="module")
def traces() -> dict[str, Any]:
    out = {}
    with Renderer(size=SIZE) as r:
        for trace in ("linear", "hiz"):
            f = r.render("ssr_compute", "mirror", set={"ssr.trace": trace}, aovs=["reflection", "ssr_steps"])
            out[trace] = {"color": f["color"][..., :3], "reflection": f["reflection"], "steps": f["ssr_steps"][..., 0]}
    return out


def test_the_pyramid_holds_each_cells_nearest_depth() -> None:
    scene = load_scene("mirror")
    plan = compile_plan(load_pipeline("ssr_compute"), size=SIZE, scene=scene, overrides=["ssr.trace=hiz"])
    ex = Executor(plan, SceneGPUView(scene))
    try:
        ex.run_frame()
        levels = [ex.read_texture("hiz", mip=m)[..., 0][::-1] for m in range(plan.resources["hiz"].mips)]
    finally:
        ex.close()
    assert len(levels) == 8 and float(levels[0].min()) > 0.0 and float(levels[0].max()) == pytest.approx(1e30)
    for m in range(1, len(levels)):  # 2x2 minima (and the extra row/column of an odd level above)
        above, h, w = levels[m - 1], *levels[m].shape
        want = np.full((h, w), np.inf, np.float32)
        for y in range(h):
            for x in range(w):
                y1 = above.shape[0] if y == h - 1 else 2 * y + 2
                x1 = above.shape[1] if x == w - 1 else 2 * x + 2
                want[y, x] = above[2 * y:y1, 2 * x:x1].min()
        np.testing.assert_array_equal(levels[m], want)


def test_hiz_finds_the_linear_marchs_reflections_in_fewer_steps(traces: dict[str, Any]) -> None:
    lin, hiz = traces["linear"], traces["hiz"]
    marched = lin["steps"] > 0
    assert marched.mean() > 0.1 and np.array_equal(marched, hiz["steps"] > 0)  # the same reflective pixels
    hit_l, hit_h = (t["reflection"].max(axis=2) > 0 for t in (lin, hiz))
    rate_l, rate_h = hit_l[marched].mean(), hit_h[marched].mean()
    assert rate_h >= 0.95 * rate_l, (rate_l, rate_h)  # measured 0.120 and 0.123 at 320x180 (docs/textures.md)
    assert hiz["steps"][marched].mean() < 0.6 * lin["steps"][marched].mean()  # measured 16.8 against 39.4
    both = hit_l & hit_h
    assert float(np.abs(lin["reflection"] - hiz["reflection"])[both].mean()) < 2e-3
    assert float(np.abs(lin["color"] - hiz["color"]).mean()) < 1e-3
    assert np.isfinite(hiz["color"]).all()
