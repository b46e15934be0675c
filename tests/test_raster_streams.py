"""The hardware raster path's vertex and index streams (issue 22): depth-only passes read a positions-only
stream and draws read 16-bit indices where every mesh allows, 32-bit where one has 65,535 vertices or more.

Checked against the surface itself: a tessellated height field y = h(x, z), drawn by the depth pre-pass
(positions-only stream) and the G-buffer pass (interleaved stream, LEQUAL against the pre-pass's depth),
must put every pixel's world position on h within the tessellation's own error — a wrong index or a
misordered stream draws triangles off the surface, and a pre-pass that disagrees with the G-buffer leaves
holes where the LEQUAL test fails."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import rgraph
from rgraph.scene.data import view_matrix

SIZE = (64, 48)
CAMERA = {"position": [0.0, 3.0, 0.01], "target": [0.0, 0.0, 0.0], "fov": 60, "near": 0.1, "far": 20}


def _height(x: np.ndarray, z: np.ndarray) -> np.ndarray:
    return 0.4 * np.sin(1.3 * x) * np.cos(0.9 * z)


def _grid_ply(path: Path, n: int) -> Path:
    """An n x n vertex height field over [-5, 5]^2 as a binary PLY (trimesh writes it)."""
    trimesh = pytest.importorskip("trimesh")
    u = np.linspace(-5.0, 5.0, n)
    x, z = np.meshgrid(u, u, indexing="xy")
    verts = np.stack([x.ravel(), _height(x, z).ravel(), z.ravel()], axis=1)
    i = np.arange(n * n).reshape(n, n)[:-1, :-1].ravel()
    tris = np.stack([i, i + n, i + n + 1, i, i + n + 1, i + 1], axis=1).reshape(-1, 3)
    trimesh.Trimesh(verts, tris, process=False).export(path)
    return path


@pytest.mark.parametrize(("n", "bound", "degrees"), [(40, 0.02, 5.0), (260, 1e-3, 0.5)],
                         ids=["16-bit indices", "32-bit indices (67,600 vertices)"])
def test_every_pixel_lies_on_the_tessellated_surface(tmp_path: Path, n: int, bound: float, degrees: float) -> None:
    mesh = _grid_ply(tmp_path / f"grid{n}.ply", n)
    scene = {"camera": CAMERA, "lights": [{"type": "directional", "direction": [0.2, -1.0, 0.1], "intensity": 1.0}],
             "objects": [{"mesh": mesh.name, "material": {"model": "lambert", "albedo": [0.8, 0.8, 0.8]}}]}
    with rgraph.Renderer(size=SIZE) as r:
        sd = r.scene(scene, base_dir=tmp_path)
        f = r.render("full", sd, aovs=["P", "N"], set={"hdr_format": "rgba32f"})
    inv = np.linalg.inv(view_matrix(sd))
    world = f["P"].astype(np.float64) @ inv[:3, :3].T + inv[:3, 3]  # P: rebuilt from the pre-pass's depth
    assert (np.linalg.norm(f["P"], axis=2) > 0.5).all()  # the field fills the view (the camera is 3 units away)
    assert (np.linalg.norm(f["N"], axis=2) > 0.5).all()  # the G-buffer pass's LEQUAL test passed on every pixel
    x, z = world[..., 0], world[..., 2]
    err = np.abs(world[..., 1] - _height(x, z))
    assert err.max() < bound, err.max()
    dx, dz = 0.52 * np.cos(1.3 * x) * np.cos(0.9 * z), -0.36 * np.sin(1.3 * x) * np.sin(0.9 * z)
    normal = np.stack([-dx, np.ones_like(dx), -dz], axis=2)
    normal /= np.linalg.norm(normal, axis=2, keepdims=True)
    n_world = f["N"].astype(np.float64) @ inv[:3, :3].T
    n_world /= np.linalg.norm(n_world, axis=2, keepdims=True)  # rgba16f: unit length to ~1e-4 only
    angle = np.degrees(np.arccos(np.clip((n_world * normal).sum(axis=2), -1, 1)))
    assert angle.max() < degrees, angle.max()
