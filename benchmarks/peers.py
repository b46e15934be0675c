"""rgraph against the Python peers, on one machine, at one size, in one run (issue 10).

    pip install -e '.[peers]'          # pyvista + vtk, pyrender (PyPI)
    git clone https://github.com/moderngl/moderngl-window   # for its SSAO example's shaders
    python benchmarks/peers.py --mglw-programs moderngl-window/examples/resources/programs/ssao \
        --json peers.json --markdown peers.md

Every contender renders the same triangles (an rgraph scene, merged into one world-space mesh for the
peers) from the same camera at the same size, and each frame is timed from submission to GPU idle
(median of ``--frames`` after ``--warmup``):

- moderngl-window's SSAO example: its four shader files, read from a checkout at run time (not copied
  into this repository), driven in the order and with the settings of the example's ``render()``:
  G-buffer (view z f2, normal f2), 64-sample SSAO from N(0, 0.1) samples, its 5x5 blur switched on, the
  shading pass. Timer queries give its per-pass GPU times as well.
- PyVista/VTK: ``Plotter.enable_ssao(kernel_size=64)`` (VTK's SSAO pass, blur on by default).
- pyrender: its PBR forward renderer (metallic-roughness materials, the scene's lights); its
  ``render()`` also reads the colour and depth back, which the others do not.
- Open3D (PyPI ``open3d``, Filament): ``OffscreenRenderer`` with ``set_ambient_occlusion(True)`` (Filament's
  SAO, its own sample count and blur) on the merged mesh, one ``defaultLit`` material, timed through
  ``render_to_image()`` (which reads the colour back). Headless it needs a Vulkan driver: on a machine
  without a GPU ``apt-get install libusb-1.0-0 libvulkan1 mesa-vulkan-drivers`` (Mesa's lavapipe).
- rgraph: ``pipelines/ssao.yaml`` (fragment SSAO + blur + composition) at full and half AO resolution,
  and ``pipelines/pbr.yaml`` for the PBR comparison, through ``rgraph bench``'s own loop. At the peers'
  quality (issue 22: full-resolution 64-sample AO with its blur, same scene, same size) also the
  configurations a user would pick: ``ssao_compute`` (compute SSAO and blur), ``full`` (pre-pass, PBR
  G-buffer, compute SSAO + blur + composition; SSR and shadows culled where the scene has none) and
  ``visibility`` (``full`` with the compute visibility-buffer G-buffer), and ``ssao`` with the linear-depth
  position target (``gbuffer.position_format=r32f``: SSAO's 64 reads a pixel are then plain r32f fetches).
  The ratio table gives each peer's frame time over each rgraph row's.

Absent peers are skipped with a note, so the script runs with whatever is installed.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rgraph.core.sizes import parse_size  # noqa: E402
from rgraph.scene.data import SceneData, look_at, projection_matrix, view_matrix  # noqa: E402  # noqa: E402
from rgraph.scene.load import load_scene  # noqa: E402
from rgraph.studies.bench import run_bench  # noqa: E402


def _scene_path(name: str) -> str:
    p = Path(name)
    return str(p if p.suffix else ROOT / "scenes" / f"{name}.yaml")


def merged_mesh(scene: SceneData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World-space positions, normals and triangle indices of every object, as one mesh."""
    pos, nrm, idx, base = [], [], [], 0
    for o in scene.objects:
        m = scene.meshes[o.mesh]
        M = o.model
        pos.append(m.positions @ M[:3, :3].T + M[:3, 3])
        n = m.normals @ np.linalg.inv(M[:3, :3])
        nrm.append(n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12))
        idx.append(m.indices + base)
        base += len(m.positions)
    return (np.concatenate(pos).astype("f4"), np.concatenate(nrm).astype("f4"),
            np.concatenate(idx).astype("u4"))


def timed(frame: Callable[[], None], finish: Callable[[], None], frames: int, warmup: int) -> dict[str, float]:
    for _ in range(warmup):
        frame()
        finish()
    wall = []
    for _ in range(frames):
        t0 = time.perf_counter()
        frame()
        finish()
        wall.append((time.perf_counter() - t0) * 1e3)
    return {"median_ms": float(np.median(wall)), "min_ms": float(np.min(wall)), "max_ms": float(np.max(wall))}


# ----------------------------------------------------------------------------------- moderngl-window


def _program(ctx: Any, path: Path) -> Any:
    """A moderngl-window single-file program: one source, split by VERTEX_SHADER / FRAGMENT_SHADER."""
    src = path.read_text()
    head, _, body = src.partition("\n")

    def stage(define: str) -> str:
        return f"{head}\n#define {define} 1\n{body}"

    return ctx.program(vertex_shader=stage("VERTEX_SHADER"), fragment_shader=stage("FRAGMENT_SHADER"))


def _set(prog: Any, name: str, value: Any) -> None:
    """Set a uniform the way the example does; ones the GLSL compiler removed as unused are skipped
    (the example's shading shows the occlusion alone, so its lighting inputs are gone)."""
    if name in prog:
        if isinstance(value, bytes):
            prog[name].write(value)
        else:
            prog[name].value = value


def bench_mglw_ssao(programs: Path, scene: SceneData, size: tuple[int, int], frames: int, warmup: int) -> dict[str, Any]:
    import moderngl

    ctx = moderngl.create_standalone_context(backend="egl", require=330)
    pos, nrm, idx = merged_mesh(scene)
    view, proj = view_matrix(scene), projection_matrix(scene, size)
    mvp, inv_view, inv_proj = proj @ view, np.linalg.inv(view), np.linalg.inv(proj)
    eye = tuple(float(v) for v in scene.camera.position)

    def mat(m: np.ndarray) -> bytes:
        return m.T.astype("f4").tobytes()  # column-major, as the example's Matrix44 writes

    g_view_z = ctx.texture(size, 1, dtype="f2")
    g_normal = ctx.texture(size, 3, dtype="f2")
    g_depth = ctx.depth_texture(size)
    g_buffer = ctx.framebuffer(color_attachments=[g_view_z, g_normal], depth_attachment=g_depth)
    occ = ctx.texture(size, 1, dtype="f1")
    occ_fbo = ctx.framebuffer(color_attachments=[occ])
    blurred = ctx.texture(size, 1, dtype="f1")
    blurred_fbo = ctx.framebuffer(color_attachments=[blurred])
    screen = ctx.framebuffer(color_attachments=[ctx.texture(size, 4)])

    geometry = _program(ctx, programs / "geometry.glsl")
    ssao = _program(ctx, programs / "ssao.glsl")
    blur = _program(ctx, programs / "blur.glsl")
    shading = _program(ctx, programs / "shading.glsl")
    for prog, units in ((ssao, {"g_view_z": 0, "g_norm": 1, "noise": 2}), (blur, {"input_texture": 0}),
                        (shading, {"g_view_z": 0, "g_normal": 1, "ssao_occlusion": 2})):
        for k, unit in units.items():
            if k in prog:
                prog[k].value = unit

    vbo = ctx.buffer(np.hstack([pos, nrm]).tobytes())
    ibo = ctx.buffer(idx.tobytes())
    vao = ctx.vertex_array(geometry, [(vbo, "3f 3f", "in_position", "in_normal")], ibo)
    quad = ctx.buffer(np.array([-1, -1, 0, 0, 0, 1, -1, 0, 1, 0, -1, 1, 0, 0, 1, 1, 1, 0, 1, 1], "f4").tobytes())
    quad_vaos = {id(p): ctx.vertex_array(p, [(quad, "3f 2f", "in_position", "in_texcoord_0")])
                 for p in (ssao, blur, shading)}

    rng = np.random.default_rng(0)
    samples = rng.normal(0.0, 0.1, (64, 3))
    samples[:, 2] = np.abs(samples[:, 2])
    _set(ssao, "samples", samples.ravel().astype("f4").tobytes())
    noise = ctx.texture((32, 32), 3, dtype="f1", data=rng.integers(0, 256, 32 * 32 * 3, dtype=np.uint8).tobytes())
    noise.repeat_x = noise.repeat_y = True

    queries = {name: ctx.query(time=True) for name in ("geometry", "ssao", "blur", "shading")}
    gpu: dict[str, list[float]] = {name: [] for name in queries}

    def quad_render(p: Any) -> None:
        quad_vaos[id(p)].render(moderngl.TRIANGLE_STRIP)

    def frame() -> None:
        with queries["geometry"]:
            ctx.enable_only(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
            g_buffer.clear(0.0, 0.0, 0.0)
            g_buffer.use()
            _set(geometry, "mvp", mat(mvp))
            _set(geometry, "m_camera", mat(view))
            vao.render()
        with queries["ssao"]:
            ctx.disable(moderngl.DEPTH_TEST)
            occ_fbo.clear(0.0)
            occ_fbo.use()
            _set(ssao, "m_camera_inverse", mat(inv_view))
            _set(ssao, "m_projection_inverse", mat(inv_proj))
            _set(ssao, "v_camera_pos", eye)
            _set(ssao, "f_camera_pos", eye)
            _set(ssao, "mvp", mat(mvp))
            _set(ssao, "z_offset", 0.0)
            g_view_z.use(location=0)
            g_normal.use(location=1)
            noise.use(location=2)
            quad_render(ssao)
        with queries["blur"]:
            blurred_fbo.clear(0.0)
            blurred_fbo.use()
            occ.use(location=0)
            quad_render(blur)
        with queries["shading"]:
            screen.clear(1.0, 1.0, 1.0)
            screen.use()
            _set(shading, "m_camera_inverse", mat(inv_view))
            _set(shading, "m_projection_inverse", mat(inv_proj))
            for k in ("v_camera_pos", "camera_pos", "light_pos"):
                _set(shading, k, eye)
            g_view_z.use(location=0)
            g_normal.use(location=1)
            blurred.use(location=2)
            quad_render(shading)

    def finish() -> None:
        ctx.finish()
        for name, q in queries.items():
            gpu[name].append(q.elapsed / 1e6)

    wall = timed(frame, finish, frames, warmup)
    passes = {name: float(np.median(v[warmup:])) for name, v in gpu.items()}
    ao = np.frombuffer(blurred.read(), np.uint8).reshape(size[1], size[0])
    renderer = ctx.info["GL_RENDERER"]
    ctx.release()
    return {"wall": wall, "passes_gpu_ms": passes, "ssao_blur_gpu_ms": passes["ssao"] + passes["blur"],
            "mean_ao": float(ao.mean() / 255.0), "renderer": renderer}


# ----------------------------------------------------------------------------------------- PyVista


def bench_pyvista_ssao(scene: SceneData, size: tuple[int, int], frames: int, warmup: int) -> dict[str, Any]:
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")  # headless, Mesa's EGL
    import pyvista as pv

    pos, nrm, idx = merged_mesh(scene)
    faces = np.hstack([np.full((len(idx), 1), 3, np.int64), idx.astype(np.int64)]).ravel()
    mesh = pv.PolyData(pos, faces)
    mesh.point_data["Normals"] = nrm
    pl = pv.Plotter(off_screen=True, window_size=list(size))
    pl.add_mesh(mesh, color="white", smooth_shading=True)
    c = scene.camera
    pl.camera.position, pl.camera.focal_point, pl.camera.up = c.position, c.target, c.up
    pl.camera.view_angle = c.fov
    pl.camera.clipping_range = (c.near, c.far)
    pl.enable_ssao(kernel_size=64)
    pl.show(auto_close=False)
    rw = pl.ren_win
    wall = timed(rw.Render, rw.WaitForCompletion, frames, warmup)
    name = type(rw).__name__
    pl.close()
    return {"wall": wall, "window": name, "vtk": pv.vtk_version_info.__str__() if hasattr(pv, "vtk_version_info") else ""}


# ---------------------------------------------------------------------------------------- pyrender


def bench_pyrender_pbr(scene: SceneData, size: tuple[int, int], frames: int, warmup: int) -> dict[str, Any]:
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    import pyrender
    import trimesh

    prs = pyrender.Scene(ambient_light=list(scene.ambient), bg_color=[*scene.background, 1.0])
    for o in scene.objects:
        m, mat = scene.meshes[o.mesh], scene.materials[o.material]
        tm = trimesh.Trimesh(m.positions, m.indices, vertex_normals=m.normals, process=False)
        pm = pyrender.MetallicRoughnessMaterial(baseColorFactor=[*mat.albedo, 1.0], metallicFactor=mat.metallic,
                                                roughnessFactor=mat.roughness)
        prs.add(pyrender.Mesh.from_trimesh(tm, material=pm, smooth=True), pose=o.model)
    view = view_matrix(scene)
    c = scene.camera
    prs.add(pyrender.PerspectiveCamera(yfov=np.radians(c.fov), aspectRatio=size[0] / size[1], znear=c.near, zfar=c.far),
            pose=np.linalg.inv(view))
    for light in scene.lights:
        pose = np.eye(4)
        if light.kind == "point":
            pose[:3, 3] = light.position
            prs.add(pyrender.PointLight(color=light.color, intensity=light.intensity), pose=pose)
        else:
            d = np.asarray(light.direction, float)
            pose[:3, :3] = np.linalg.inv(look_at((0, 0, 0), d, (0, 1, 0) if abs(d[1]) < 0.99 else (1, 0, 0))[:3, :3])
            prs.add(pyrender.DirectionalLight(color=light.color, intensity=light.intensity), pose=pose)
    r = pyrender.OffscreenRenderer(*size)
    wall = timed(lambda: r.render(prs), lambda: None, frames, warmup)  # render() reads colour + depth back
    r.delete()
    return {"wall": wall}


# ------------------------------------------------------------------------------------------ Open3D


def bench_open3d_ssao(scene: SceneData, size: tuple[int, int], frames: int, warmup: int) -> dict[str, Any]:
    import open3d as o3d

    pos, nrm, idx = merged_mesh(scene)
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(pos.astype(np.float64)),
                                     o3d.utility.Vector3iVector(idx.reshape(-1, 3).astype(np.int32)))
    mesh.vertex_normals = o3d.utility.Vector3dVector(nrm.astype(np.float64))
    r = o3d.visualization.rendering.OffscreenRenderer(*size)
    mat = o3d.visualization.rendering.MaterialRecord()
    mat.shader = "defaultLit"
    r.scene.add_geometry("scene", mesh, mat)
    c = scene.camera
    r.setup_camera(float(c.fov), list(map(float, c.target)), list(map(float, c.position)), list(map(float, c.up)))
    r.scene.view.set_ambient_occlusion(True)
    wall = timed(lambda: r.render_to_image(), lambda: None, frames, warmup)  # render_to_image() reads back
    return {"wall": wall, "open3d": o3d.__version__}


# ------------------------------------------------------------------------------------------ rgraph


def bench_rgraph(pipeline: str, scene: str, size: tuple[int, int], overrides: list[str], frames: int,
                 warmup: int, flush_each_pass: bool = False) -> dict[str, Any]:
    r = run_bench(pipeline, scene, size, overrides, frames=frames, warmup=warmup, flush_each_pass=flush_each_pass)
    passes = {p["name"]: p["gpu_ms"]["median"] for p in r["passes"]}
    w = r["frame_wall_ms"]
    return {"wall": {"median_ms": w["median"], "min_ms": w["min"], "max_ms": w["max"]},
            "passes_gpu_ms": passes, "ssao_blur_gpu_ms": passes.get("ssao", 0.0) + passes.get("ssao_blur", 0.0) + passes.get("ao_accumulate", 0.0),
            "renderer": r["device"]["renderer"], "params": r["params"]}


def contenders(a: argparse.Namespace) -> dict[str, tuple[str, str, Callable[[], dict[str, Any]]]]:
    """key -> (label, what it is compared on, how to run it)."""
    size = parse_size(a.size)
    ssao, pbr = _scene_path(a.ssao_scene), _scene_path(a.pbr_scene)
    f, w = a.frames, a.warmup
    return {
        "mglw": ("moderngl-window SSAO example", "ssao",
                 lambda: bench_mglw_ssao(a.mglw_programs, load_scene(ssao), size, f, w)),
        "pyvista": ("PyVista/VTK enable_ssao(kernel_size=64)", "ssao", lambda: bench_pyvista_ssao(load_scene(ssao), size, f, w)),
        "rgraph_ssao": ("rgraph ssao (fragment, full-resolution AO)", "ssao", lambda: bench_rgraph("ssao", ssao, size, [], f, w)),
        "rgraph_ssao_half": ("rgraph ssao (fragment, ssao.scale=0.5)", "ssao",
                             lambda: bench_rgraph("ssao", ssao, size, ["ssao.scale=0.5"], f, w)),
        "open3d": ("Open3D OffscreenRenderer + set_ambient_occlusion", "ssao",
                   lambda: bench_open3d_ssao(load_scene(ssao), size, f, w)),
        # equal quality (issue 22): full-resolution 64-sample AO with its blur, the configurations a user picks
        "rgraph_ssao_r32f": ("rgraph ssao (fragment, full-res AO, position_format=r32f)", "ssao",
                             lambda: bench_rgraph("ssao", ssao, size, ["gbuffer.position_format=r32f"], f, w)),
        "rgraph_ssao_compute": ("rgraph ssao_compute (compute SSAO + blur, full-res AO)", "ssao",
                                lambda: bench_rgraph("ssao_compute", ssao, size, [], f, w)),
        "rgraph_full": ("rgraph full (compute SSAO + blur + composition, full-res AO)", "ssao",
                        lambda: bench_rgraph("full", ssao, size, [], f, w)),
        "rgraph_visibility": ("rgraph visibility (full + compute visibility buffer, full-res AO)", "ssao",
                              lambda: bench_rgraph("visibility", ssao, size, [], f, w)),
        # the same 64-sample kernel at full resolution taken over 8 frames (ssao.filter=temporal, a reprojected
        # history): converged, nearer converged ray-traced AO than the blurred 64 (benchmarks/studies/ssao_temporal.yaml)
        "rgraph_ssao_temporal": ("rgraph ssao, temporal (fragment SSAO, 8 of 64 samples a frame, reprojected)", "ssao",
                                 lambda: bench_rgraph("ssao", ssao, size, ["ssao.filter=temporal", "ssao.slices=8"], f, w)),
        "rgraph_visibility_temporal": ("rgraph visibility_temporal (all compute, 8 of 64 samples a frame, reprojected)", "ssao",
                                       lambda: bench_rgraph("visibility_temporal", ssao, size, [], f, w)),
        "rgraph_visibility_temporal_flush": ("rgraph visibility_temporal, a glFlush after each pass", "ssao",
                                             lambda: bench_rgraph("visibility_temporal", ssao, size, [], f, w, True)),
        "pyrender": ("pyrender PBR forward", "pbr", lambda: bench_pyrender_pbr(load_scene(pbr), size, f, w)),
        "rgraph_pbr": ("rgraph pbr", "pbr", lambda: bench_rgraph("pbr", pbr, size, [], f, w)),
    }


def _run_isolated(key: str, argv: list[str], timeout: float) -> tuple[dict[str, Any] | None, str]:
    """One contender in its own process: GL contexts of different libraries never share a thread."""
    try:
        proc = subprocess.run([sys.executable, __file__, *argv, "--run", key], capture_output=True, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {timeout:.0f} s"
    if proc.returncode == 0:
        return json.loads(proc.stdout.strip().splitlines()[-1]), ""
    err = (proc.stderr.strip().splitlines() or ["exit status %d" % proc.returncode])[-1]
    return None, err


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    out = {}
    for dist in ("rgraph", "moderngl", "pyvista", "vtk", "pyrender", "open3d", "PyOpenGL"):
        try:
            out[dist] = version(dist)
        except PackageNotFoundError:
            pass
    return out


def _source_of(programs: Path) -> str:
    """Where the example's shaders came from: the checkout's commit when there is one."""
    top = subprocess.run(["git", "-C", str(programs), "rev-parse", "--show-toplevel"], capture_output=True, text=True)
    if top.returncode != 0 or Path(top.stdout.strip()).resolve() == ROOT:  # not a checkout (or inside this one)
        return f"files in {programs}"
    proc = subprocess.run(["git", "-C", str(programs), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return f"commit {proc.stdout.strip()}"


def ratio_table(rows: list[tuple[str, str, dict[str, Any] | None]]) -> list[str]:
    """Each SSAO peer's frame time over each rgraph SSAO row's (> 1: rgraph is faster), per setting."""
    peers = [(l, r) for l, k, r in rows if r and k == "ssao" and not l.startswith("rgraph")]
    ours = [(l, r) for l, k, r in rows if r and k == "ssao" and l.startswith("rgraph")]
    if not peers or not ours:
        return []
    out = ["| rgraph setting | frame ms | " + " | ".join(f"{l} / rgraph" for l, _ in peers) + " |",
           "| --- | ---: | " + " | ".join("---:" for _ in peers) + " |"]
    for label, r in ours:
        ms = r["wall"]["median_ms"]
        out.append(f"| {label} | {ms:.1f} | " + " | ".join(f"{p['wall']['median_ms'] / ms:.2f}x" for _, p in peers) + " |")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mglw-programs", type=Path, help="moderngl-window's examples/resources/programs/ssao")
    ap.add_argument("--ssao-scene", default="default")
    ap.add_argument("--pbr-scene", default="pbr_spheres")
    ap.add_argument("--size", default="640x360")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--markdown", type=Path)
    ap.add_argument("--skip", default="", help="comma-separated contender keys not run (e.g. open3d)")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds a contender may take (then skipped)")
    ap.add_argument("--run", help=argparse.SUPPRESS)  # internal: run one contender, print its JSON
    a = ap.parse_args()
    table = contenders(a)
    if a.run:
        print(json.dumps(table[a.run][2]()))
        return 0
    argv = list(sys.argv[1:])
    for opt in ("--json", "--markdown"):
        if opt in argv:
            i = argv.index(opt)
            del argv[i:i + 2]
    notes: list[str] = []
    rows: list[tuple[str, str, dict[str, Any] | None]] = []
    for key, (label, kind, _) in table.items():
        if key in a.skip.split(","):
            notes.append(f"{label}: skipped (--skip)")
            continue
        if key == "mglw" and not a.mglw_programs:
            notes.append(f"{label}: skipped (no --mglw-programs)")
            continue
        print(f"... {label}", file=sys.stderr, flush=True)
        r, err = _run_isolated(key, argv, a.timeout)
        if r is None:
            notes.append(f"{label}: skipped ({err})")
        rows.append((label, kind, r))

    versions = _versions()
    if a.mglw_programs:
        versions["moderngl-window example shaders"] = _source_of(a.mglw_programs)
    result = {"date": time.strftime("%Y-%m-%d"), "versions": versions, "machine": platform.platform(), "processor": platform.processor(),
              "cpus": os.cpu_count(), "size": list(parse_size(a.size)), "frames": a.frames, "warmup": a.warmup,
              "ssao_scene": a.ssao_scene, "pbr_scene": a.pbr_scene,
              "results": [{"label": l, "kind": k, **(r or {"skipped": True})} for l, k, r in rows], "notes": notes}
    md = ["| contender | scene | frame ms (median, submit to idle) | SSAO + blur (or accumulation) GPU ms | |",
          "| --- | --- | ---: | ---: | --- |"]
    best = {k: min((r["wall"]["median_ms"] for l, kk, r in rows if r and kk == k and l.startswith("rgraph")), default=None)
            for k in ("ssao", "pbr")}
    for label, kind, r in rows:
        if r is None:
            continue
        ms = r["wall"]["median_ms"]
        ao = f"{r['ssao_blur_gpu_ms']:.1f}" if r.get("ssao_blur_gpu_ms") else ""
        vs = "" if label.startswith("rgraph") or not best[kind] else f"{ms / best[kind]:.1f}x rgraph's best"
        md.append(f"| {label} | {a.ssao_scene if kind == 'ssao' else a.pbr_scene} | {ms:.1f} | {ao} | {vs} |")
    md += ["", *ratio_table(rows)]
    renderers = sorted({r["renderer"] for _, _, r in rows if r and r.get("renderer")})
    md += ["", f"Renderer: {', '.join(renderers)}; {a.size}, median of {a.frames} frames after {a.warmup}; "
           f"{result['date']}. Versions: {', '.join(f'{k} {v}' for k, v in versions.items())}.",
           *[f"- {n}" for n in notes]]
    text = "\n".join(md)
    print(text)
    for path, data in ((a.json, json.dumps(result, indent=2)), (a.markdown, text + "\n")):
        if path:
            tmp = path.with_suffix(path.suffix + ".tmp")
            tmp.write_text(data)
            tmp.replace(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
