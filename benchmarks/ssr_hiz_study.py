"""SSR's linear march against the Hi-Z traversal (ssr.trace): hit rate, mean ray-march steps and the
reflections' agreement, on one scene at one size, as JSON and a line per trace.

    python benchmarks/ssr_hiz_study.py [--scene mirror] [--size 1920x1080] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> int:
    from rgraph import Renderer

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default="mirror")
    ap.add_argument("--size", default="320x180")
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    rows = {}
    with Renderer(size=(w, h)) as r:
        for trace in ("linear", "hiz"):
            f = r.render("ssr_compute", a.scene, set={"ssr.trace": trace}, aovs=["reflection", "ssr_steps"])
            steps, refl = f["ssr_steps"][..., 0], f["reflection"]
            marched = steps > 0
            hit = refl.max(axis=2) > 0
            rows[trace] = {"marched": int(marched.sum()), "hit_rate": float(hit[marched].mean()),
                           "mean_steps": float(steps[marched].mean()), "reflection": refl}
    both = (rows["linear"]["reflection"].max(axis=2) > 0) & (rows["hiz"]["reflection"].max(axis=2) > 0)
    diff = float(np.abs(rows["linear"]["reflection"] - rows["hiz"]["reflection"])[both].mean())
    out = {t: {k: v for k, v in row.items() if k != "reflection"} for t, row in rows.items()}
    out["agreement_mean_abs"] = diff
    out["size"], out["scene"] = [w, h], a.scene
    for t in ("linear", "hiz"):
        print(f"{t}: hit rate {out[t]['hit_rate']:.3f}, mean steps {out[t]['mean_steps']:.1f} over {out[t]['marched']} pixels")
    print(f"reflections where both hit: mean |difference| {diff:.2e}")
    if a.json:
        Path(a.json).write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
