"""SSAO accumulated over frames (pipelines/ssao_temporal.yaml): the second user of history. Frame 0 is
SSAO's own raw AO; each later frame takes the next rotation of the noise tile, and the running mean's
noise falls with the frames until, at 16 (a 4x4 tile's rotations), it is their exact mean."""

from __future__ import annotations

import numpy as np
import pytest

from rgraph import Renderer

SIZE = (160, 90)
FRAMES = (1, 2, 4, 8, 16, 32)


@pytest.fixture(scope="module")
def renders() -> dict[object, np.ndarray]:
    with Renderer(size=SIZE) as r:
        out: dict[object, np.ndarray] = {n: r.render("ssao_temporal", "default", frames=n, aovs=["ao_temporal"])["ao_temporal"][..., 0]
                                         for n in FRAMES}
        out["raw"] = r.render("ssao_compute", "default", aovs=["ao_raw"])["ao_raw"][..., 0]
    return out


def test_the_first_frame_is_ssaos_raw_ao(renders: dict[object, np.ndarray]) -> None:
    np.testing.assert_allclose(renders[1], renders["raw"], atol=1e-3)  # r16f raw AO, r32f accumulation


def test_noise_falls_with_frames_and_sixteen_is_the_rotations_mean(renders: dict[object, np.ndarray]) -> None:
    converged = renders[32]
    noise = [float(np.abs(renders[n] - converged).mean()) for n in FRAMES[:-1]]
    assert all(a > b for a, b in zip(noise, noise[1:])), noise
    assert noise[-1] < 1e-4  # 16 frames: every rotation once, the exact mean (measured in docs/temporal.md)
    assert noise[0] > 10 * max(noise[-1], 1e-6)
    assert all(np.isfinite(v).all() for v in renders.values())
