"""Performance in relative terms (CI never asserts absolute timings): no per-frame allocation, draw calls
that do not grow with the object count, cheaper options doing less work (counted: which is faster is
benchmarks/cheaper_options.py's to time)."""

from __future__ import annotations

import gc
import math
import tracemalloc
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from conftest import run_cli

from rgraph.gl.context import live_object_count
from rgraph.renderer import prepare
from rgraph.studies import bench
from rgraph.studies.bench import run_bench


@pytest.mark.parametrize("flush_each_pass", [False, True])
def test_frames_allocate_nothing(flush_each_pass: bool) -> None:
    job = prepare("full", "mirror", (64, 36))
    with job.executor() as ex:
        ex.flush_each_pass = flush_each_pass  # a glFlush after each pass allocates nothing either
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
        diffs = [s for s in after.compare_to(before, "filename") if s.size_diff > 0]
        grown = sum(s.size_diff for s in diffs)
        assert grown < 16 * 1024, [str(s) for s in diffs[:5]]  # 200 frames: nothing retained
        assert live_object_count() == objects  # and no GL object created


def test_draw_calls_do_not_grow_with_objects() -> None:
    for scene, n in (("many_objects_100", 100), ("many_objects", 1000)):
        job = prepare("full", scene, (32, 18))
        assert len(job.scene.objects) == n
        with job.executor() as ex:
            # one indirect multi-draw per material texture set, whatever the object count
            assert ex.draw_calls["gbuffer_lambert"] == 1 and ex.draw_calls["gbuffer_pbr"] == 1
            assert ex.draw_calls["depth_prepass"] == 1  # untextured materials share one texture set


def test_cheaper_options_do_less_work() -> None:
    """Half-scale SSAO dispatches a quarter of the invocations of full scale, into quarter-size targets, and a
    depth prepass shades a fifth of the fragments: the work counted, not timed. (Which one is faster, by the
    timer or on llvmpipe by the wall clock, is benchmarks/cheaper_options.py's to measure: a test comparing
    wall-clock times fails when the machine is busy.)"""
    full = prepare("ssao_compute", "corner", (320, 240)).plan
    half = prepare("ssao_compute", "corner", (320, 240), ["ssao.scale=0.5"]).plan

    def invocations(plan: Any, name: str) -> int:
        p = plan.pass_named(name)
        assert p.groups is not None, name
        return math.prod(p.groups) * math.prod(p.local_size)

    for name in ("ssao", "ssao_blur"):
        assert 4 * invocations(half, name) == invocations(full, name) >= 320 * 240, name
    assert [half.resources[n].size for n in ("ao_raw", "ao")] == [(160, 120)] * 2
    assert [full.resources[n].size for n in ("ao_raw", "ao")] == [(320, 240)] * 2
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


def test_warm_up_lasts_its_frames_and_at_least_its_seconds(monkeypatch: pytest.MonkeyPatch) -> None:
    """An idle GPU clocks down; a fixed frame count of millisecond frames would not bring it back. The seconds
    are checked on a clock that each frame moves by 0.25 s (a real run's ``>= 1`` held with them ignored)."""
    assert run_bench("deferred", "default", (32, 18), frames=1, warmup=3)["warmup_frames"] == 3
    clock = SimpleNamespace(now=0.0)

    class Frames:  # an executor whose every frame takes a quarter second
        def run_frame(self) -> None:
            clock.now += 0.25

        def timings_into(self, row: np.ndarray, samples: np.ndarray | None = None) -> None:
            row[:] = 1.0

        def check(self) -> None:
            pass

    monkeypatch.setattr(bench, "time", SimpleNamespace(perf_counter=lambda: clock.now))

    def warmup_frames(warmup: int, seconds: float) -> int:
        return bench._time_frames(Frames(), 1, 1, warmup, seconds)[4]

    assert [warmup_frames(0, 0.6), warmup_frames(2, 0.6), warmup_frames(5, 0.6)] == [3, 3, 5]
    assert warmup_frames(0, 0.0) == 1  # at least one: a context's first frame compiles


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
    (["--frames", "0"], "--frames:1:1: error: --frames must be in 1..100000, got 0 [bad-count]"),
    (["--frames", "1000000000"], "--frames:1:1: error: --frames must be in 1..100000, got 1000000000 [bad-count]"),
    (["--warmup", "1000000000"], "--warmup:1:1: error: --warmup must be in 0..100000, got 1000000000 [bad-count]"),
    (["--markdown", "m.md"], "--markdown:1:1: error: --markdown writes a --suite's table: give --suite FILE too [bad-option]"),
])
def test_bench_usage_errors_are_at_their_flag(args, line) -> None:
    """A bad --warmup-seconds was reported at --frames; --markdown without --suite was ignored."""
    res = run_cli("bench", "deferred", "default", "--size", "16x9", *args)
    assert res.exit_code == 2 and res.stderr.strip() == line, res.stderr
