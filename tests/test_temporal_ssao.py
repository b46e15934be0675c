"""SSAO accumulated over frames (ssao.filter: temporal; pipelines/ssao_temporal.yaml, visibility_temporal.yaml):
frame 0 is the blurred raw AO; each later frame takes the next rotation of the noise tile (and, with
ssao.slices, the next strided slice of the kernel), and a reprojected history keeps their running mean.
Converged it is nearer ray-traced AO than the blur; a moved camera keeps the history of every surface it
still sees and drops it where it reveals one."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.ndimage import binary_erosion

from rgraph import Renderer

SIZE = (160, 90)
FRAMES = (1, 2, 4, 8, 16, 32)


@pytest.fixture(scope="module")
def renders() -> dict[object, np.ndarray]:
    with Renderer(size=SIZE) as r:
        job = r.prepare("ssao_temporal", "default", aovs=["ao_temporal"])
        out: dict[object, np.ndarray] = {}
        for n, more in zip(FRAMES, np.diff((0, *FRAMES))):
            out[n] = r.run(job, frames=int(more))["ao_temporal"][..., 0].copy()
        out["blurred"] = r.render("ssao_compute", "default", aovs=["ao"])["ao"][..., 0]
        sliced = r.prepare("ssao_temporal", "default", aovs=["ao_temporal"], set={"ssao.slices": 8, "ssao.temporal_alpha": 0.004})
        out["sliced128"] = r.run(sliced, frames=128)["ao_temporal"][..., 0]
        whole = r.prepare("ssao_temporal", "default", aovs=["ao_temporal"], set={"ssao.temporal_alpha": 0.004})
        out["whole16"] = r.run(whole, frames=16)["ao_temporal"][..., 0]
    return out


def test_the_first_frame_is_the_blurred_raw_ao(renders: dict[object, np.ndarray]) -> None:
    np.testing.assert_allclose(renders[1], renders["blurred"], atol=1e-3)  # nothing to reuse yet: the blur's image


def test_noise_falls_with_frames_and_sixteen_is_the_rotations_mean(renders: dict[object, np.ndarray]) -> None:
    converged = renders[32]
    noise = [float(np.abs(renders[n] - converged).mean()) for n in FRAMES[:-1]]
    assert all(a > b for a, b in zip(noise, noise[1:])), noise
    assert noise[-1] < 4e-4  # 16 frames: every rotation once (frame 0 its blur); measured 2.1e-4 (docs/temporal.md)
    assert noise[0] > 10 * max(noise[-1], 1e-6)
    assert all(np.isfinite(v).all() for v in renders.values())


def test_eight_slices_over_128_frames_are_the_whole_kernel_at_every_rotation(renders: dict[object, np.ndarray]) -> None:
    """8 samples a frame, the kernel's strided slice and the noise rotation advancing: 128 frames hold every
    (rotation, sample) pair once, the same mean as 16 frames of the whole kernel (an exact mean: alpha small)."""
    diff = np.abs(renders["sliced128"] - renders["whole16"])
    # the rest is frame 0, the blur's image, weighing 1/16 in one and 1/128 in the other (at edges the
    # blur is up to ~0.4 off the raw AO): measured mean 2.8e-4, max 0.027
    assert float(diff.mean()) < 4e-4 and float(diff.max()) < 0.04, (diff.mean(), diff.max())
    assert float(np.abs(renders[1] - renders["whole16"]).mean()) > 5 * float(diff.mean())  # a real difference to close


def _kept(r: Renderer, scene: str, move: tuple[float, float, float], size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """After 8 still frames and a move: (geometry where the answer is clear, history kept, surface visible
    last frame) at the new view.
    The history's frame count tells which: 9 where it was kept, 1 where it started again."""
    from rgraph.scene.data import look_at
    from rgraph.scene.gpu_view import SceneGPUView

    job = r.prepare("visibility_temporal", scene, size=size, aovs=["material", "P"])
    before = r.run(job, frames=8)
    depth_a = -before.aovs["P"][1][..., 2].astype(np.float64)
    cam = job.scene.camera
    moved = cam.model_copy(update={"position": tuple(p + d for p, d in zip(cam.position, move))})
    after = r.run(job, frames=1, camera=moved)
    geo = after.aovs["material"][1][..., 0] > 0
    frames = r.executor(job).read_texture("ao_history", raw=True)[..., 1] & 0xFF  # each texel's own frame count
    kept = frames == 9  # 8 still frames, then this one; a dropped history starts again at 1
    assert set(np.unique(frames[geo])) <= {1, 9}
    P = after.aovs["P"][1].astype(np.float64)
    inv = np.linalg.inv(look_at(moved.position, moved.target, moved.up))
    world = P @ inv[:3, :3].T + inv[:3, 3]
    clip = np.c_[world.reshape(-1, 3), np.ones(world.size // 3)] @ SceneGPUView(job.scene).view_proj(size).T.astype(np.float64)
    w, h = size
    ndc = clip[:, :2] / clip[:, 3:4]
    px = np.floor((ndc * 0.5 + 0.5) * (w, h)).astype(int)
    on = (clip[:, 3] > 0) & np.all((px >= 0) & (px < (w, h)), axis=1)
    rel = np.full(len(px), -1.0)  # off screen last frame: hidden
    rows = h - 1 - px[on, 1]  # the AOVs are top row first
    rel[on] = depth_a[rows, px[on, 0]] / clip[on, 3] - 1.0  # what last frame saw there against the point's depth
    # seen: last frame's pixel held the point's own depth (a slanted surface varies ~1 % across a pixel);
    # hidden: something at least 10 % nearer; between the two (silhouettes' footprints), either answer
    seen, hidden = np.abs(rel) < 0.015, rel < -0.1
    return geo & (seen | hidden).reshape(h, w), kept, seen.reshape(h, w)


@pytest.mark.parametrize("scene", ["default", "cornell"])
def test_a_moved_camera_keeps_the_history_of_what_it_still_sees(scene: str) -> None:
    with Renderer() as r:
        geo, kept, seen = _kept(r, scene, (0.4, 0.1, 0.0), (160, 90))
    g = geo & ~_edges(geo)
    revealed = binary_erosion(g & ~seen, np.ones((3, 3)))  # hidden last frame, and so are its neighbours
    assert revealed.sum() > 10, "the move reveals nothing: the test cannot tell"
    assert kept[g & seen].all()  # every surface seen last frame keeps its history
    assert not kept[revealed].any()  # none takes it from the surface that hid it (ghosting)


def _edges(mask: np.ndarray) -> np.ndarray:
    """Pixels next to a silhouette, where a pixel's footprint straddles two surfaces (either answer is right)."""
    e = np.zeros_like(mask)
    e[1:] |= mask[1:] != mask[:-1]
    e[:-1] |= mask[1:] != mask[:-1]
    e[:, 1:] |= mask[:, 1:] != mask[:, :-1]
    e[:, :-1] |= mask[:, 1:] != mask[:, :-1]
    return e


def test_converged_temporal_ao_is_nearer_ray_traced_ao_than_the_blur() -> None:
    """What visibility_temporal promises: 8 of 64 samples a frame, converged, at least full's AO quality
    against converged ray-traced AO (not the estimator's own blurred reference)."""
    from rgraph.studies.oracle import AO_AOVS
    from rgraph.studies.references import converged_ao

    with Renderer(size=(320, 180)) as r:
        blur_job = r.prepare("visibility", "default", aovs=AO_AOVS)
        blur = r.run(blur_job)
        temporal = r.render("visibility_temporal", "default", aovs=AO_AOVS, frames=64)
    pick, truth = converged_ao(blur_job, blur, np.random.default_rng(5))
    mae = {name: float(np.abs(out.aovs["ao"][1][..., 0].reshape(-1)[pick] - truth).mean())
           for name, out in (("blur", blur), ("temporal", temporal))}
    assert mae["temporal"] <= mae["blur"], mae


def test_far_surfaces_keep_their_history_past_fp16s_range(tmp_path) -> None:
    """Depths beyond 65504 scene units (fp16's largest): the history keeps float32 depth."""
    s = 1e5
    (tmp_path / "far.yaml").write_text(
        f"camera: {{position: [0, {3 * s}, {5 * s}], target: [0, 0, 0], near: {0.1 * s}, far: {1000 * s}}}\n"
        "lights: [{type: directional, direction: [-0.3, -1, -0.4], intensity: 3}]\n"
        "materials: {g: {model: lambert, albedo: [0.7, 0.7, 0.7]}}\n"
        f"objects:\n  - {{shape: {{type: plane, size: [{20 * s}, {20 * s}]}}, material: g}}\n"
        f"  - {{shape: {{type: box, size: [{s}, {s}, {s}]}}, material: g, transform: {{translate: [0, {0.5 * s}, 0]}}}}\n")
    with Renderer() as r:
        geo, kept, seen = _kept(r, str(tmp_path / "far.yaml"), (0.3 * s, 0.0, 0.0), (160, 90))
    g = geo & ~_edges(geo)
    assert g.mean() > 0.3 and kept[g & seen].all() and seen[g].mean() > 0.5


def test_a_history_written_as_a_colour_target_is_kept_for_the_next_frame() -> None:
    """Only next frame reads ao_history (as ao_history@prev): the fragment accumulation's second target was
    dropped as unread, and the executor failed on the missing texture (an internal error)."""
    with Renderer(size=(32, 18)) as r:
        job = r.prepare("ssao", "default", set={"ssao.filter": "temporal"})
        acc = next(p for p in job.plan.passes if p.name == "ao_accumulate")
        assert [a.resource for a in acc.color] == ["ao", "ao_history"]
        assert "ao_history" not in job.plan.unallocated
        compute = r.render("ssao_temporal", "default", frames=3)["color"]
        fragment = r.run(job, frames=3)["color"]
    np.testing.assert_allclose(fragment, compute, atol=2e-3)  # the same functions: fragment and compute SSAO
