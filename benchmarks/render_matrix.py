"""Render every built-in pipeline x scene (small size, every AOV) into a folder, or compare two folders.

    python benchmarks/render_matrix.py render OUT_DIR [--size 64x48]
    python benchmarks/render_matrix.py compare BEFORE_DIR AFTER_DIR

``compare`` exits 1 unless every image of every (pipeline, scene) in BEFORE is bit-identical in AFTER:
the check that a change left the existing pipelines' images as they were.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def render(out: Path, size: tuple[int, int], skip: set[str]) -> int:
    from rgraph.core.errors import RGraphError
    from rgraph.renderer import Renderer

    out.mkdir(parents=True, exist_ok=True)
    with Renderer(size=size) as r:
        for pipe in sorted((ROOT / "pipelines").glob("*.yaml")):
            if pipe.stem in skip:
                continue
            for scene in sorted((ROOT / "scenes").glob("*.yaml")):
                try:
                    frame = r.render(str(pipe), str(scene), aovs="all")
                except RGraphError as exc:
                    print(f"{pipe.stem} x {scene.stem}: {exc}")
                    continue
                np.savez_compressed(out / f"{pipe.stem}__{scene.stem}.npz", **dict(frame))
                print(f"{pipe.stem} x {scene.stem}", flush=True)
    return 0


def compare(before: Path, after: Path) -> int:
    bad = 0
    files = sorted(before.glob("*.npz"))
    for f in files:
        g = after / f.name
        if not g.exists():
            print(f"{f.stem}: missing after")
            bad += 1
            continue
        a, b = np.load(f), np.load(g)
        for k in a.files:
            if k not in b.files or a[k].shape != b[k].shape or not np.array_equal(a[k], b[k], equal_nan=True):
                diff = "shape" if k not in b.files or a[k].shape != b[k].shape else f"{np.count_nonzero(a[k] != b[k])} values"
                print(f"{f.stem}/{k}: differs ({diff})")
                bad += 1
    print(f"{len(files)} renders compared, {bad} differences")
    return 1 if bad else 0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("render")
    r.add_argument("out", type=Path)
    r.add_argument("--size", default="64x48")
    r.add_argument("--skip", default="visibility", help="comma-separated pipeline stems not rendered")
    c = sub.add_parser("compare")
    c.add_argument("before", type=Path)
    c.add_argument("after", type=Path)
    a = ap.parse_args()
    if a.cmd == "render":
        w, h = (int(x) for x in a.size.split("x"))
        return render(a.out, (w, h), set(a.skip.split(",")))
    return compare(a.before, a.after)


if __name__ == "__main__":
    raise SystemExit(main())
