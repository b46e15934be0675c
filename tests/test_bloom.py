"""The bloom pyramid (pipelines/fragments/bloom.yaml) against a float64 reference of its filters, and
its promise: the light in the frame is the same at any strength (each filter keeps what it is given)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from rgraph import compile_plan, load_pipeline
from rgraph.gl.executor import Executor
from rgraph.scene.gpu_view import SceneGPUView
from rgraph.scene.load import load_scene

SIZE = (256, 144)
LEVELS = 5


def _run(strength: float) -> dict[str, Any]:
    lp = load_pipeline("bloom")
    plan = compile_plan(lp, size=SIZE, scene=load_scene("pbr_spheres"),
                        overrides=[f"bloom.strength={strength}", f"bloom.levels={LEVELS}"])
    ex = Executor(plan, SceneGPUView(load_scene("pbr_spheres")))
    try:
        ex.run_frame()
        return {"bloomed": ex.read_texture("bloomed")[..., :3],
                "down": [ex.read_texture("bloom_down", mip=m)[..., :3] for m in range(LEVELS)],
                "up": [ex.read_texture("bloom_up", mip=m)[..., :3] for m in range(LEVELS - 1)]}
    finally:
        ex.close()


@pytest.fixture(scope="module")
def full() -> dict[str, Any]:
    """All bloom (strength 1), with the lit image of the same frame (strength 0: the bloomed image is it;
    the lit image's own texture is taken in place by the bloomed one, so it cannot be read after)."""
    out = _run(1.0)
    out["hdr"] = _run(0.0)["bloomed"]
    return out


PAD = 4


def _bilinear(img: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``img`` (h, w, c; row 0 at the bottom, as texture coordinates run) at texel-space points, bilinear,
    mirrored outside (wrap: mirror: texel -1 is texel 0, -2 is 1)."""
    h, w = img.shape[:2]
    pad = np.pad(img, ((PAD, PAD), (PAD, PAD), (0, 0)), mode="symmetric")
    fx, fy = x - 0.5 + PAD, y - 0.5 + PAD  # texel centres at +0.5, shifted by the padding
    x0, y0 = np.clip(np.floor(fx).astype(int), 0, w + 2 * PAD - 2), np.clip(np.floor(fy).astype(int), 0, h + 2 * PAD - 2)
    ax, ay = np.clip(fx - x0, 0, 1)[..., None], np.clip(fy - y0, 0, 1)[..., None]
    top = pad[y0, x0] * (1 - ax) + pad[y0, x0 + 1] * ax
    bottom = pad[y0 + 1, x0] * (1 - ax) + pad[y0 + 1, x0 + 1] * ax
    return top * (1 - ay) + bottom * ay


def _downsample(src: np.ndarray) -> np.ndarray:
    """Jimenez's 13 taps in float64: what bloom_down.comp computes, from its definition (the step is a
    source texel where the level halves exactly, stretched with the ratio where a side is odd)."""
    h, w = max(1, src.shape[0] // 2), max(1, src.shape[1] // 2)
    img = src[::-1].astype(np.float64)
    sx, sy = src.shape[1] / w / 2.0, src.shape[0] / h / 2.0
    cy, cx = np.mgrid[0:h, 0:w]
    x, y = (cx + 0.5) * 2.0 * sx, (cy + 0.5) * 2.0 * sy  # the destination centre in source texels
    taps = {(-1, 1): 0.125, (1, 1): 0.125, (-1, -1): 0.125, (1, -1): 0.125, (0, 0): 0.125,
            (-2, 2): 0.03125, (2, 2): 0.03125, (-2, -2): 0.03125, (2, -2): 0.03125,
            (0, 2): 0.0625, (-2, 0): 0.0625, (2, 0): 0.0625, (0, -2): 0.0625}
    out = sum(wt * _bilinear(img, x + dx * sx, y + dy * sy) for (dx, dy), wt in taps.items())
    return np.asarray(out)[::-1]


def test_each_level_is_the_13_tap_downsample_of_the_one_above(full: dict[str, Any]) -> None:
    above = [full["hdr"], *full["down"][:-1]]
    for m in range(LEVELS):
        np.testing.assert_allclose(full["down"][m], _downsample(above[m]), atol=2e-3, rtol=2e-3)


def test_the_light_is_kept_by_every_level_and_by_the_mix(full: dict[str, Any]) -> None:
    """Energy (mean radiance times area) in = out within 1 %: each level, the sum of the way up (it holds
    every level: ``LEVELS - 1`` of them at the top, plus the chain's top level), and the bloomed frame."""
    light = float(full["hdr"].mean())
    assert light > 0.05
    for m, level in enumerate(full["down"]):
        assert abs(float(level.mean()) / light - 1.0) < 0.01, m
    assert abs(float(full["up"][0].mean()) / (LEVELS * light) - 1.0) < 0.01
    assert abs(float(full["bloomed"].mean()) / light - 1.0) < 0.01
    assert np.isfinite(full["bloomed"]).all()


def test_bloom_spreads_light_beyond_the_spheres(full: dict[str, Any]) -> None:
    """At full strength the dark background between the spheres takes the light the spheres lose."""
    lum = full["hdr"].mean(axis=2)
    dark = lum < 0.02  # the background colour (0.010, 0.010, 0.012)
    assert dark.mean() > 0.3
    assert float(full["bloomed"][dark].mean()) > 1.5 * float(full["hdr"][dark].mean())
    assert float(full["bloomed"][~dark].mean()) < float(full["hdr"][~dark].mean())


def test_strength_zero_is_the_lit_image() -> None:
    """At strength 0 the mix passes the lit image through: what the pbr pipeline renders."""
    from rgraph import Renderer

    with Renderer(size=SIZE) as r:
        lit = r.render("pbr", "pbr_spheres")["color"][..., :3]
    assert np.array_equal(_run(0.0)["bloomed"], lit)
