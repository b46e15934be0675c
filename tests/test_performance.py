"""Performance in relative terms (CI never asserts absolute timings): no per-frame allocation, draw calls
that do not grow with the object count, cheaper options being cheaper on the same device."""

from __future__ import annotations

import gc
import tracemalloc

import numpy as np
import pytest
from conftest import run_cli

from rgraph.gl.context import live_object_count
from rgraph.renderer import prepare
from rgraph.studies.bench import run_bench


def test_frames_allocate_nothing() -> None:
    job = prepare("full", "mirror", (64, 36))
    with job.executor() as ex:
        for _ in range(5):
            ex.run_frame()
        ex.finish()
        objects = live_object_count()
        gc.collect()
        tracemalloc.start()
        before = tracemalloc.take_snapshot()
        for _ in range(200):
            ex.run_frame()
        ex.finish()
        gc.collect()
        after = tracemalloc.take_snapshot()
        tracemalloc.stop()
        grown = sum(s.size_diff for s in after.compare_to(before, "filename") if s.size_diff > 0)
        assert grown < 16 * 1024, grown  # 200 frames: nothing retained
        assert live_object_count() == objects  # and no GL object created


def test_draw_calls_do_not_grow_with_objects() -> None:
    for scene, n in (("many_objects_100", 100), ("many_objects", 1000)):
        job = prepare("full", scene, (32, 18))
        assert len(job.scene.objects) == n
        with job.executor() as ex:
            # one indirect multi-draw per material texture set, whatever the object count
            assert ex.draw_calls["gbuffer_lambert"] == 1 and ex.draw_calls["gbuffer_pbr"] == 1
            assert ex.draw_calls["depth_prepass"] == 1  # untextured materials share one texture set


def test_cheaper_options_are_cheaper_on_the_same_device() -> None:
    full = run_bench("ssao_compute", "corner", (320, 240), frames=3, warmup=1)
    size = (320, 240)
    if "llvmpipe" not in (full["device"]["renderer"] or ""):  # a GPU: at 320x240 both are a few microseconds
        size = (1920, 1080)
        full = run_bench("ssao_compute", "corner", size, frames=20, warmup=5)
    half = run_bench("ssao_compute", "corner", size, ["ssao.scale=0.5"], frames=20 if size[0] > 320 else 3, warmup=1)
    def cost(r):
        # llvmpipe runs compute synchronously at dispatch: its timer reads ~0, the wall clock has the cost;
        # a real GPU's timer is the measure (its wall clock at this size is mostly noise)
        if "llvmpipe" in (r["device"]["renderer"] or ""):
            return r["frame_wall_ms"]["median"]
        return sum(p["gpu_ms"]["median"] for p in r["passes"] if p["name"] in ("ssao", "ssao_blur"))

    assert cost(half) < cost(full)
    pre = run_bench("deferred_prepass", "overdraw", (160, 90), frames=1, warmup=0)
    plain = run_bench("deferred", "overdraw", (160, 90), frames=1, warmup=0)
    g = lambda r: next(p for p in r["passes"] if p["name"] == "gbuffer_lambert")["fragments"]
    assert g(pre) * 5 < g(plain)


def test_gbuffer_clears_no_colour_target_and_writes_only_what_is_read() -> None:
    # what made the G-buffer 2-3x cheaper on the GPU (clears cost as much as writes there): the depth
    # buffer is the position and marks the background, so no colour target is cleared, and unread
    # targets are not attached at all
    def gbuffer(scene: str, *overrides: str) -> dict[str, str]:
        plan = prepare("full", scene, (64, 36), list(overrides)).plan
        return {a.resource: a.load for a in plan.pass_named("gbuffer_lambert").color}

    assert gbuffer("default") == {"gbuf_normal": "dont_care", "gbuf_albedo": "dont_care", "gbuf_material": "dont_care"}
    assert gbuffer("mirror") == {"gbuf_normal": "dont_care", "gbuf_albedo": "dont_care", "gbuf_material": "dont_care",
                                 "gbuf_reflect": "dont_care"}
    # a position target, when asked for, is cleared (depth 0 marks its background); the unread targets
    # between (reflectivity, emissive) are still dropped: their locations' draw buffers are GL_NONE
    assert gbuffer("default", "gbuffer.position_format=r32f") == {
        "gbuf_normal": "dont_care", "gbuf_albedo": "dont_care", "gbuf_material": "dont_care", "gbuf_position": "clear"}
    plan = prepare("full", "default", (64, 36), ["gbuffer.position_format=r32f"]).plan
    g = plan.pass_named("gbuffer_lambert")
    assert [a.location for a in g.color] == [0, 1, 2, 5] and g.defines["OUT5_COMPONENTS"] == 1


def test_warm_up_lasts_its_frames_and_at_least_its_seconds() -> None:
    # an idle GPU clocks down; a fixed frame count of millisecond frames would not bring it back
    assert run_bench("deferred", "default", (32, 18), frames=1, warmup=3)["warmup_frames"] == 3
    timed = run_bench("deferred", "default", (32, 18), frames=1, warmup=0, warmup_seconds=0.3)
    assert timed["warmup_frames"] >= 1


def test_a_timer_query_without_a_result_reads_nan_not_four_seconds() -> None:
    from types import SimpleNamespace

    from rgraph.gl.timers import elapsed_ms as _elapsed_ms

    # llvmpipe's first time-elapsed query of a context reads all ones (4294.967 ms if taken at face value)
    assert np.isnan(_elapsed_ms(SimpleNamespace(elapsed=0xFFFFFFFF)))
    assert _elapsed_ms(SimpleNamespace(elapsed=1_500_000)) == 1.5
    r = run_bench("deferred", "default", (32, 18), frames=1, warmup=0)  # warm-up is at least one frame
    assert all(0 <= p["gpu_ms"]["median"] < 1000 for p in r["passes"])


@pytest.mark.parametrize("args, line", [
    (["--warmup-seconds", "-1"], "--warmup-seconds:1:1: error: --warmup-seconds must be in 0..60, got -1 [bad-count]"),
    (["--frames", "0"], "--frames:1:1: error: --frames must be >= 1, got 0 [bad-count]"),
    (["--markdown", "m.md"], "--markdown:1:1: error: --markdown writes a --suite's table: give --suite FILE too [bad-option]"),
])
def test_bench_usage_errors_are_at_their_flag(args, line) -> None:
    """A bad --warmup-seconds was reported at --frames; --markdown without --suite was ignored."""
    res = run_cli("bench", "deferred", "default", "--size", "16x9", *args)
    assert res.exit_code == 2 and res.stderr.strip() == line, res.stderr
