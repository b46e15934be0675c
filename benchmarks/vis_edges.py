"""Where the visibility path's G-buffer and the raster G-buffer differ, and why, on this device.

    python benchmarks/vis_edges.py OUT.json [--size 96x72] [--set k=v ...]   (and OUT.npz: every AOV)

For each scene of tests/test_visibility.py: the fraction of pixels that differ (the test's criteria),
split by cause: coverage (one path has the background, the other a surface), another material,
depth, normal, albedo/roughness/metallic where both hit the same material. The test's edge bound is
stated from these figures per device; `--set visibility.*=...` compares a rasteriser variant.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SCENES = ["default", "cornell", "many_objects_100", "pbr_spheres", "sunlit", "mirror"]
AOVS = ["N", "Z", "albedo", "material", "roughness", "metallic"]


def causes(ras, vis) -> dict[str, float]:
    """Fractions of pixels differing by each criterion of the test (a pixel may count under several)."""
    ma, mb = ras["material"][..., 0], vis["material"][..., 0]
    za, zb = ras["Z"][..., 0], vis["Z"][..., 0]
    background = float(np.min(ma))
    coverage = (ma == background) != (mb == background)
    other_material = (ma != mb) & ~coverage
    same = ma == mb
    depth = same & (np.abs(za - zb) > 1e-4 * np.maximum(za, 1e-3))
    normal = same & (np.abs(ras["N"] - vis["N"]).max(axis=-1) > 1e-3)
    albedo = same & (np.abs(ras["albedo"] - vis["albedo"]).max(axis=-1) > 1.5 / 255)
    any_bad = coverage | other_material | depth | normal | albedo
    return {k: float(v.mean()) for k, v in
            {"any": any_bad, "coverage": coverage, "other_material": other_material, "depth": depth,
             "normal": normal, "albedo": albedo}.items()}


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--size", default="96x72")
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    from rgraph.renderer import Renderer

    size = tuple(int(v) for v in a.size.split("x"))
    settings = dict(kv.split("=", 1) for kv in a.set)
    rows: dict[str, object] = {"size": a.size, "set": settings}
    arrays: dict[str, np.ndarray] = {}
    with Renderer(size=size) as r:
        for scene in SCENES:
            ras = r.render("pipelines/visibility.yaml", scene, aovs=AOVS, set={"gbuffer.path": "raster"})
            vis = r.render("pipelines/visibility.yaml", scene, aovs=AOVS, set=settings or None)
            rows[scene] = causes(ras, vis)
            arrays.update({f"{scene}_{path}_{k}": f[k] for path, f in (("ras", ras), ("vis", vis)) for k in AOVS})
            print(scene, {k: f"{v:.4%}" for k, v in rows[scene].items()}, flush=True)  # type: ignore[union-attr]
    a.out.write_text(json.dumps(rows, indent=2))
    np.savez_compressed(a.out.with_suffix(".npz"), **arrays)  # the AOVs of both paths, to look at offline
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
