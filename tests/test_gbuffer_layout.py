"""The position may come from the depth buffer or from a target of any format; with a target, the unread
attachments before it leave holes (GL_NONE draw buffers) and the image is the same."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import render_job


@pytest.mark.parametrize("fmt", ["r32f", "rgba32f"])
def test_position_target_with_holes_renders_what_the_depth_buffer_does(fmt: str) -> None:
    job, target = render_job("full", "mirror", (160, 96), [f"gbuffer.position_format={fmt}"], aovs=["Z", "reflection"])
    locations = {a.resource: a.location for a in job.plan.pass_named("gbuffer_pbr").color}
    assert locations["gbuf_position"] == 5 and "gbuf_emissive" not in locations  # a hole at location 4
    _, depth = render_job("full", "mirror", (160, 96), aovs=["Z", "reflection"])
    geo = depth.aovs["Z"][1][..., 0] > 0
    np.testing.assert_array_equal(geo, target.aovs["Z"][1][..., 0] > 0)
    # hyperbolic depth (fp32) vs a linear target: the same surfaces, within fp32 rounding
    z_d, z_t = depth.aovs["Z"][1][..., 0][geo], target.aovs["Z"][1][..., 0][geo]
    assert np.max(np.abs(z_d - z_t) / z_t) < 1e-4
    diff = np.abs(depth.color[..., :3] - target.color[..., :3])
    assert diff.mean() < 1e-4 and np.quantile(diff, 0.999) < 5e-3
