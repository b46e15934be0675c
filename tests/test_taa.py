"""Temporal anti-aliasing (pipelines/taa.yaml) against a 16x supersampled reference: over the frames of
one still camera the jittered frames average to a box-filtered supersample, so the error of the
resolved image falls with the frames and ends well below the aliased image's."""

from __future__ import annotations

import numpy as np
import pytest

from rgraph import Renderer

W, H = 96, 54
SS = 4  # 4x4 samples a pixel: the reference


@pytest.fixture(scope="module")
def renders() -> dict[str, np.ndarray]:
    with Renderer(size=(W, H)) as r:
        out = {"aliased": r.render("deferred", "default")["color"]}
        for frames in (1, 4, 16):
            out[f"taa{frames}"] = r.render("taa", "default", frames=frames, set={"taa.clamp": False})["color"]
        out["taa16_clamp"] = r.render("taa", "default", frames=16)["color"]
    with Renderer(size=(W * SS, H * SS)) as r:
        big = r.render("deferred", "default")["color"].reshape(H, SS, W, SS, 4)
    out["reference"] = big.mean(axis=(1, 3))
    out["footprint_range"] = np.ptp(big[..., :3], axis=(1, 3)).max(axis=2)  # how much a pixel's 16 samples differ
    return out


def _error(a: np.ndarray, ref: np.ndarray) -> float:
    return float(np.abs(a[..., :3] - ref[..., :3]).mean())


def test_taa_converges_towards_the_supersampled_reference(renders: dict[str, np.ndarray]) -> None:
    ref = renders["reference"]
    aliased = _error(renders["aliased"], ref)
    errors = [_error(renders[f"taa{n}"], ref) for n in (1, 4, 16)]
    assert errors[2] < errors[1] < errors[0]  # more frames, more of the pixel's footprint averaged
    assert errors[2] < 0.4 * aliased, (errors, aliased)  # measured: 0.0011 against 0.0038 (docs/textures.md)
    assert _error(renders["taa16_clamp"], ref) < 0.5 * aliased  # the clamp costs some of it, not all
    assert all(np.isfinite(v).all() for v in renders.values())


def test_a_still_camera_reads_last_frame_at_the_same_pixel(renders: dict[str, np.ndarray]) -> None:
    """Where a pixel's footprint is flat every jittered frame sees the same colour, and so must their
    blend: a history read off its pixel (a wrong reprojection) would blur or shift it there too."""
    a, t = renders["aliased"][..., :3], renders["taa16"][..., :3]
    flat = renders["footprint_range"] < 1e-4
    assert flat.mean() > 0.3  # the background and the flat-lit faces (41% at this size)
    assert float(np.abs(t - a)[flat].max()) < 1e-3  # the lit image is fp16 each frame


def test_a_moved_camera_gives_the_next_frame_the_old_matrix_once() -> None:
    """u_prev_view_proj after a camera move: the old view's matrix for one frame, then the new one's; the
    frame index counts on, and the jitter cycles."""

    from rgraph import compile_plan, load_pipeline
    from rgraph.core.contract import FRAME_LAYOUT
    from rgraph.gl.executor import Executor
    from rgraph.scene.gpu_view import SceneGPUView
    from rgraph.scene.load import load_scene

    scene = load_scene("default")
    plan = compile_plan(load_pipeline("taa"), size=(W, H), scene=scene)
    view = SceneGPUView(scene)
    moved = scene.camera.model_copy(update={"position": tuple(p + 0.5 for p in scene.camera.position)})
    ex = Executor(plan, view)

    def frame_fields() -> tuple[np.ndarray, int, np.ndarray]:
        raw = np.frombuffer(ex._gpu.geometry.frame.read(), np.uint8)
        at = FRAME_LAYOUT.offset
        prev = raw[at("u_prev_view_proj"):at("u_prev_view_proj") + 64].view(np.float32).reshape(4, 4).T
        index = int(raw[at("u_counts") + 4:at("u_counts") + 8].view(np.int32)[0])
        jitter = raw[at("u_jitter"):at("u_jitter") + 16].view(np.float32)
        return prev, index, jitter

    try:
        ex.run_frame()
        prev0, index0, jitter0 = frame_fields()
        ex.set_camera(moved)
        ex.run_frame()
        prev1, index1, jitter1 = frame_fields()
        ex.run_frame()
        prev2, _, _ = frame_fields()
    finally:
        ex.close()
    old_vp, new_vp = view.view_proj((W, H)), view.with_camera(moved).view_proj((W, H))
    np.testing.assert_allclose(prev0, old_vp, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(prev1, old_vp, rtol=1e-5, atol=1e-6)  # the frame after the move: the old matrix
    np.testing.assert_allclose(prev2, new_vp, rtol=1e-5, atol=1e-6)  # then its own
    assert (index0, index1) == (0, 1) and not np.allclose(jitter0, jitter1)
    assert np.all(np.abs(jitter0[:2]) <= 0.5)


def test_the_velocity_target_is_where_the_surface_was_and_exists_only_for_taa() -> None:
    """taa.motion=velocity reads the G-buffer's velocity target (last frame's view_proj per fragment):
    after a camera move it reprojects as the position does (the same surface point, within rg16f's
    rounding), a still camera gives exactly 0, and no pipeline without a reader allocates the target."""

    def two_frames(motion: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        with Renderer(size=(W, H)) as r:
            job = r.prepare("taa", "default", set={"taa.motion": motion, "taa.clamp": False, "taa.alpha": 0.5})
            still = r.run(job, frames=2)["color"]
            moved = job.scene.camera.model_copy(update={"position": tuple(p + 0.2 for p in job.scene.camera.position)})
            after = r.run(job, frames=1, camera=moved)["color"]
            vel = r.executor(job).read_texture("gbuf_velocity") if motion == "velocity" else np.zeros(1)
        return still, after, vel

    still_v, after_v, vel = two_frames("velocity")
    still_p, after_p, _ = two_frames("position")
    assert np.abs(vel[..., :2]).max() > 1e-3  # the camera moved: the target holds motion
    assert np.abs(still_v - still_p).max() < 1e-3  # a still camera: velocity 0, the same reprojection
    diff = np.abs(after_v - after_p)[..., :3]
    assert diff.max() < 5e-3, diff.max()  # measured 1.4e-4 on llvmpipe, 1.7e-3 on an H200 (a sign error: 0.42)
    with Renderer(size=(W, H)) as r:
        for pipe in ("deferred", "pbr", "visibility"):
            plan = r.prepare(pipe, "default").plan
            assert "gbuf_velocity" in plan.unallocated, pipe
        assert "gbuf_velocity" not in r.prepare("taa", "default").plan.unallocated
        assert "gbuf_velocity" in r.prepare("taa", "default", set={"taa.motion": "position"}).plan.unallocated
