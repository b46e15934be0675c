"""A once-pass skipped after the first frame takes its memory barrier with it unless the executor keeps
it: the compiler drops a barrier a later pass needs where an earlier one (the once-pass's) already
covers it, so from frame 1 on that pass would race with the image stores before it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

from rgraph import Renderer, load_pipeline

SHADERS = Path(__file__).parent / "pipelines" / "shaders"


def _store(target: str, **kw: Any) -> dict[str, Any]:
    return {"kind": "compute", "compute": "write_image.comp", "dispatch": {"over": target},
            "images": {"u_out": {"image": target, "access": "write"}}, **kw}


PIPELINE = {
    "version": 1,
    "resources": {n: {"type": "texture", "format": "rgba16f"} for n in ("img", "src", "baked", "out")},
    "passes": {
        "gen": _store("img"),
        "pre": _store("src", once=True),
        "bake": {"kind": "compute", "compute": "copy_image.comp", "dispatch": {"over": "baked"}, "once": True,
                 "images": {"u_in": {"image": "src", "access": "read"}, "u_out": {"image": "baked", "access": "write"}}},
        "use": {"kind": "compute", "compute": "add_images.comp", "dispatch": {"over": "out"},
                "samplers": {"u_b": "baked"},
                "images": {"u_a": {"image": "img", "access": "read"}, "u_out": {"image": "out", "access": "write"}}},
    },
    "outputs": {"color": "out"},
}


def test_a_skipped_once_pass_still_issues_the_barrier_the_next_pass_relies_on(monkeypatch: pytest.MonkeyPatch) -> None:
    lp = load_pipeline(PIPELINE, base_dir=SHADERS)
    with Renderer(size=(16, 8), cache=False) as r:
        job = r.prepare(lp, "default")
        by_name = {p.name: p for p in job.plan.passes}
        assert [p.name for p in job.plan.passes] == ["gen", "pre", "bake", "use"]
        assert by_name["bake"].barriers == ["shader_image_access"] and by_name["use"].barriers == ["texture_fetch"]  # bake's covers gen's store
        first = r.run(job)
        ex = r.executor(job)
        calls: list[int] = []
        real = ex.ctx.memory_barrier

        def recording(bits: int) -> None:
            calls.append(bits)
            real(bits)

        monkeypatch.setattr(ex.ctx, "memory_barrier", recording)  # the shared context: restored after the test
        second = r.run(job)
        image_bit = 0x20  # GL_SHADER_IMAGE_ACCESS_BARRIER_BIT
        assert calls and calls[0] & image_bit, calls  # before `use`, for gen's store this frame
        assert np.array_equal(first["color"], second["color"]) and np.allclose(second["color"], 2.0)
