"""Aliasing changes memory, never pixels: a frame whose lit image (or SSR's reflection) takes the normal
target's memory in place renders exactly what it renders with every target in its own texture."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT, render_job


@pytest.mark.parametrize("pipeline,scene,shared", [
    ("deferred", "default", "hdr"),        # fragment composition: sampled and rendered to, own texel only
    ("full", "default", "hdr"),            # compute composition: texelFetch, then imageStore to the same texel
    ("full", "mirror", "reflection"),      # compute SSR writes the reflection over the normals it reads
])
def test_in_place_aliasing_leaves_the_image_unchanged(pipeline: str, scene: str, shared: str) -> None:
    own = ROOT / "pipelines" / f".{pipeline}_no_alias.yaml"
    own.write_text(f"version: 1\nextends: {pipeline}.yaml\nresources:\n  gbuf_normal: {{persistent: true}}\n")
    try:
        job, aliased = render_job(pipeline, scene, (160, 96), aovs=["reflection"] if shared == "reflection" else ())
        ref_job, separate = render_job(str(own.relative_to(ROOT)), scene, (160, 96),
                                       aovs=["reflection"] if shared == "reflection" else ())
    finally:
        own.unlink()
    r = job.plan.resources
    assert r[shared].slot is not None and r[shared].slot == r["gbuf_normal"].slot
    assert ref_job.plan.resources[shared].slot != ref_job.plan.resources["gbuf_normal"].slot
    assert ref_job.plan.attachment_memory[1] - job.plan.attachment_memory[1] == 160 * 96 * 8
    np.testing.assert_array_equal(aliased.color, separate.color)
    for name, (_, img) in separate.aovs.items():
        np.testing.assert_array_equal(aliased.aovs[name][1], img)
