"""IBL with the prefiltered environment in a real cube map (pipelines/ibl_cube.yaml): its faces follow
OpenGL's cube layout (checked against the scene's environment in numpy), its mip chain is the roughness
ladder, and the image matches the stacked-equirect ibl pipeline's within a stated tolerance."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import ROOT

from rgraph import Renderer, compile_plan, load_pipeline
from rgraph.gl.executor import Executor
from rgraph.scene.environment import uv_to_direction
from rgraph.scene.gpu_view import SceneGPUView
from rgraph.scene.load import load_scene

SIZE = (160, 90)


def _cube_dir(face: int, st: np.ndarray) -> np.ndarray:
    """lib/cube.glsl's directions, written again in numpy from OpenGL's table (sc, tc, ma per face)."""
    c = st * 2.0 - 1.0
    x, y = c[..., 0], c[..., 1]
    one = np.ones_like(x)
    d = [np.stack(v, -1) for v in ((one, -y, -x), (-one, -y, x), (x, one, y), (x, -one, -y), (x, -y, one), (-x, -y, -one))]
    out = d[face]
    return out / np.linalg.norm(out, axis=-1, keepdims=True)


def _direction_coded_scene(folder: Path) -> Any:
    """sky_spheres under an environment whose colour is its direction (d * 0.5 + 0.5): every face, every
    flip and every swapped axis shows (a sky is the same in every azimuth and would hide them)."""
    import OpenImageIO as oiio
    import yaml

    h, w = 128, 256
    v, u = np.mgrid[0:h, 0:w]
    d = uv_to_direction(np.stack([(u + 0.5) / w, (v + 0.5) / h], -1).reshape(-1, 2)).reshape(h, w, 3)
    img = (d * 0.5 + 0.5).astype(np.float32)
    out = oiio.ImageOutput.create(str(folder / "coded.exr"))
    assert out is not None, oiio.geterror()
    out.open(str(folder / "coded.exr"), oiio.ImageSpec(w, h, 3, oiio.FLOAT))
    out.write_image(img)
    out.close()
    scene = yaml.safe_load((ROOT / "scenes" / "sky_spheres.yaml").read_text())
    scene["environment"] = {"file": "coded.exr"}
    (folder / "coded.yaml").write_text(yaml.safe_dump(scene))
    return load_scene(folder / "coded.yaml")


@pytest.fixture(scope="module")
def cube_run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    scene = _direction_coded_scene(tmp_path_factory.mktemp("coded"))
    plan = compile_plan(load_pipeline("ibl_cube"), size=SIZE, scene=scene)
    ex = Executor(plan, SceneGPUView(scene))
    try:
        ex.run_frame()
        faces = [ex.read_texture("env_cube", layer=f)[..., :3] for f in range(6)]
        return {"plan": plan, "faces": faces, "scene": scene}
    finally:
        ex.close()


def test_each_face_holds_the_environment_along_its_directions(cube_run: dict[str, object]) -> None:
    scene = cube_run["scene"]
    faces: Any = cube_run["faces"]
    n = faces[0].shape[0]
    yy, xx = np.mgrid[0:n, 0:n]
    st = np.stack([(xx + 0.5) / n, (yy + 0.5) / n], -1)
    for f in range(6):
        want = scene.environment.radiance(_cube_dir(f, st).reshape(-1, 3)).reshape(n, n, 3)  # type: ignore[attr-defined]
        got = faces[f][::-1]  # type: ignore[index]  # read_texture puts row 0 last; the cube's row 0 is t = 0
        err = np.abs(got - want).mean() / max(float(want.mean()), 1e-6)
        assert err < 0.03, (f, err)


def test_the_prefiltered_cube_is_the_roughness_ladder(cube_run: dict[str, object]) -> None:
    plan = cube_run["plan"]
    r = plan.resources["prefiltered_cube"]  # type: ignore[attr-defined]
    assert (r.dimension, r.mips) == ("cube", plan.params["ibl.levels"])  # type: ignore[attr-defined]
    copies = [p for p in plan.passes if p.yaml_name == "ibl_prefilter_cube"]  # type: ignore[attr-defined]
    assert [p.images[0].mip for p in copies] == list(range(r.mips))
    assert "ibl_prefilter" in {c.name for c in plan.culled}  # type: ignore[attr-defined]  # the stacked levels: unused


def test_the_cube_version_matches_the_stacked_equirect_one() -> None:
    with Renderer(size=SIZE, cache=False) as r:
        a = r.render("ibl", "sky_spheres")["color"][..., :3]
        b = r.render("ibl_cube", "sky_spheres")["color"][..., :3]
    rel = float(np.abs(a - b).mean()) / float(a.mean())
    assert rel < 1e-3, rel  # measured 0.017 % at 320x180 (docs/textures.md)
    assert float(np.abs(a - b).max()) < 0.1
    assert np.isfinite(b).all()


def test_the_learnopengl_chapter_as_an_example_matches_the_built_in_ibl() -> None:
    """examples/ibl_cubemap: the tutorial's steps as passes over cube maps (face and mip views, once-passes,
    no atlas, no Python), with its own irradiance convolution and BRDF LUT, lints clean and lands within
    1 % of the built-in ibl (SH9 irradiance) on sky_spheres (measured 0.32 % at 320x180)."""
    from conftest import run_cli

    example = str(ROOT / "examples" / "ibl_cubemap" / "ibl_cubemap.yaml")
    lint = run_cli("lint", example)
    assert lint.exit_code == 0, lint.stdout + lint.stderr
    with Renderer(size=SIZE, cache=False) as r:
        a = r.render("ibl", "sky_spheres")["color"][..., :3]
        f = r.render(example, "sky_spheres")
        b = f["color"][..., :3]
    assert {"equirect_to_cube.5", "prefilter.35", "irradiance.0", "brdf_lut"} <= {p.name for p in f.plan.passes}
    assert float(np.abs(a - b).mean()) / float(a.mean()) < 0.01
    assert np.isfinite(b).all()
