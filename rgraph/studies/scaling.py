"""``rgraph bench --scaling``: how frame time grows with resolution, SSAO samples and object count."""

from __future__ import annotations

import json
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..core.extras import require
from .bench import run_bench

__all__ = ["run_scaling", "SIZES", "SAMPLES", "OBJECTS"]

SIZES = [(640, 360), (1280, 720), (1920, 1080), (3840, 2160)]
SAMPLES = [8, 16, 32, 64, 128]
OBJECTS = [10, 100, 1000, 10000]


def _objects_scene(n: int, folder: Path) -> str:
    """A scene of n objects on a grid (half Lambert boxes, half PBR spheres), written to folder."""
    side = max(1, round((n / 2) ** 0.5))
    rows = max(1, (n // 2) // side)
    text = (
        "camera: {position: [0.0, 14.0, 24.0], target: [0.0, 0.0, 0.0], fov: 50, near: 0.1, far: 200}\n"
        "lights: [{type: point, position: [-5, 10, 6], intensity: 200, radius: 80}, {type: directional, direction: [-0.3, -1, -0.2]}]\n"
        "objects:\n"
        f"  - shape: {{type: box, size: [0.3, 0.3, 0.3]}}\n    grid: {{counts: [{side}, {rows}], spacing: [0.5, 0.5], axes: xz}}\n"
        "    material: {model: lambert, albedo: [0.7, 0.5, 0.3]}\n"
        "  - shape: {type: sphere, radius: 0.15, subdivisions: 1}\n"
        f"    grid: {{counts: [{side}, {rows}], spacing: [0.5, 0.5], axes: xz}}\n"
        "    transform: {translate: [0.25, 0.2, 0.25]}\n"
        "    material: {model: pbr, albedo: [0.9, 0.8, 0.5], roughness: 0.4, metallic: 1.0}\n"
    )
    p = folder / f"objects_{n}.yaml"
    p.write_text(text)
    return str(p)


def run_scaling(pipeline: str = "full", scene: str = "default", frames: int = 30, warmup: int = 5,
                progress: Callable[[str], None] | None = None, small: bool = False,
                warmup_seconds: float = 0.0) -> dict[str, Any]:
    sizes = SIZES[:2] if small else SIZES
    samples = SAMPLES[::2] if small else SAMPLES
    objects = OBJECTS[:3] if small else OBJECTS
    base = (320, 180) if small else (1920, 1080)
    out: dict[str, Any] = {"pipeline": pipeline, "scene": scene, "frames": frames, "resolution": [], "samples": [], "objects": []}

    def row(r: dict[str, Any], **extra: Any) -> dict[str, Any]:
        return {**extra, "frame_gpu_ms": r["frame_gpu_ms"]["median"], "frame_cpu_ms": r["frame_cpu_ms"]["median"],
                "passes": {p["name"]: p["gpu_ms"]["median"] for p in r["passes"]}}

    for w, h in sizes:
        if progress:
            progress(f"resolution {w}x{h}")
        r = run_bench(pipeline, scene, (w, h), [], frames, warmup, warmup_seconds=warmup_seconds)
        out["resolution"].append(row(r, width=w, height=h, pixels=w * h))
        out["device"], out["date"] = r["device"], r["date"]
    for s in samples:
        if progress:
            progress(f"ssao.samples={s}")
        r = run_bench(pipeline, scene, base, [f"ssao.samples={s}"], frames, warmup, warmup_seconds=warmup_seconds)
        out["samples"].append(row(r, samples=s))
    with tempfile.TemporaryDirectory() as tmp:
        for n in objects:
            scene_file = _objects_scene(n, Path(tmp))
            r = run_bench(pipeline, scene_file, base, [], frames, warmup, warmup_seconds=warmup_seconds)
            if progress:  # the count the scene has (a grid of about n), as scaling.md lists it
                progress(f"{r['objects']} objects")
            out["objects"].append(row(r, objects=r["objects"]))
    return out


def write_scaling(result: dict[str, Any], out_dir: str) -> None:
    matplotlib = require("matplotlib", "rgraph bench --scaling (its plot)", "plots")

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..core.atomic import atomic_path

    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    with atomic_path(d / "scaling.json") as tmp:
        tmp.write_text(json.dumps(result, indent=2))
    dev = result.get("device", {}).get("renderer")
    lines = [f"# Scaling of `{result['pipeline']}` ({dev}, {result.get('date')})", ""]
    units: list[tuple[str, str, Callable[[dict[str, Any]], str]]] = [
        ("resolution", "resolution", lambda r: f"{r['width']}x{r['height']}"),
        ("samples", "SSAO samples", lambda r: str(r["samples"])),
        ("objects", "objects", lambda r: str(r["objects"]))]
    for key, label, unit in units:
        lines += [f"## Frame time against {label}", "", f"| {label} | frame GPU ms | frame CPU ms |", "| --- | ---: | ---: |"]
        lines += [f"| {unit(r)} | {r['frame_gpu_ms']:.3f} | {r['frame_cpu_ms']:.3f} |" for r in result[key]]
        lines.append("")
    lines.append("![scaling](scaling.png)")
    with atomic_path(d / "scaling.md") as tmp:
        tmp.write_text("\n".join(lines) + "\n")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    res = result["resolution"]
    axes[0].plot([r["pixels"] / 1e6 for r in res], [r["frame_gpu_ms"] for r in res], "o-", label="GPU")
    axes[0].set_xlabel("megapixels")
    smp = result["samples"]
    axes[1].plot([r["samples"] for r in smp], [r["frame_gpu_ms"] for r in smp], "o-", label="GPU")
    axes[1].set_xlabel("SSAO samples")
    obj = result["objects"]
    axes[2].plot([r["objects"] for r in obj], [r["frame_gpu_ms"] for r in obj], "o-", label="GPU")
    axes[2].plot([r["objects"] for r in obj], [r["frame_cpu_ms"] for r in obj], "s--", label="CPU (submit)")
    axes[2].set_xscale("log")
    axes[2].set_xlabel("objects")
    for ax in axes:
        ax.set_ylabel("frame ms (median)")
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.suptitle(f"{result['pipeline']} scaling ({dev})")
    fig.tight_layout()
    with atomic_path(d / "scaling.png") as tmp:
        fig.savefig(tmp, dpi=100, format="png")
    plt.close(fig)
