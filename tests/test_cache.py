"""Once-pass results kept across processes (rgraph/gl/once_cache.py): a miss computes and stores them, a
hit uploads them and runs no once-pass, and a corrupt or foreign entry is never trusted."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import run_cli

from rgraph import Renderer
from rgraph.gl.once_cache import OnceCache

SIZE = (96, 54)


@pytest.fixture()
def cache_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("RGRAPH_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _render() -> tuple[np.ndarray, dict[str, float], bool]:
    """A fresh renderer (a new process's view of the cache): the image, the once-passes' times, and
    whether they came from the cache."""
    with Renderer(size=SIZE) as r:
        job = r.prepare("ibl", "sky_spheres")
        frame = r.run(job)
        ex = r.executor(job)
        once = {t.name: t.gpu_ms for t, p in zip(frame.timings, job.plan.passes) if p.once}
        return frame["color"], once, ex.once_from_cache


def test_a_miss_computes_and_stores_a_hit_uploads_and_runs_nothing(cache_dir: Path) -> None:
    first, once_first, hit_first = _render()
    assert not hit_first and set(once_first) == {"ibl_irradiance", "ibl_prefilter", "ibl_brdf_lut"}
    assert all(ms != 0.0 for ms in once_first.values())  # they ran (NaN where llvmpipe's timer reads none)
    [(entry, size)] = OnceCache(cache_dir).entries()
    assert size > 1000
    second, once_second, hit_second = _render()
    assert hit_second and all(ms == 0.0 for ms in once_second.values())  # not run
    assert np.array_equal(first, second)


@pytest.mark.parametrize("damage", ["truncate", "flip_byte", "foreign"])
def test_a_corrupt_or_foreign_entry_is_ignored_and_written_anew(cache_dir: Path, damage: str) -> None:
    want, _, _ = _render()
    [(entry, _)] = OnceCache(cache_dir).entries()
    raw = entry.read_bytes()
    if damage == "truncate":
        entry.write_bytes(raw[: len(raw) // 2])
    elif damage == "flip_byte":  # a texel changed: the manifest's checksum no longer matches
        with np.load(entry) as z:
            arrays = {n: z[n].copy() for n in z.files}
        name = next(n for n in arrays if n.startswith("prefiltered"))
        arrays[name][len(arrays[name]) // 2] ^= 0x40
        np.savez(entry, **arrays)
    else:  # another plan's (or device's) entry under this name
        other = cache_dir / "other.npz"
        entry.rename(other)
        with np.load(other) as z:
            arrays = {n: z[n] for n in z.files}
        arrays["brdf_lut/0"] = np.zeros_like(arrays["brdf_lut/0"])  # wrong contents, a valid-looking file
        np.savez(entry, **arrays)
    again, _, hit = _render()
    assert not hit  # recomputed, not trusted
    assert np.array_equal(again, want)
    _, _, hit_after = _render()
    assert hit_after  # the entry was written anew


def test_no_cache_and_cache_info_and_clear(cache_dir: Path, tmp_path: Path) -> None:
    out = tmp_path / "ibl.exr"
    assert run_cli("render", "ibl", "sky_spheres", "-o", str(out), "--size", "48x27", "--no-cache", "-q").exit_code == 0
    assert OnceCache(cache_dir).entries() == []
    assert run_cli("render", "ibl", "sky_spheres", "-o", str(out), "--size", "48x27", "-q").exit_code == 0
    info = run_cli("cache", "info")
    assert info.exit_code == 0 and "1 entries" in info.stdout
    plan = run_cli("plan", "ibl", "--scene", "sky_spheres", "--size", "48x27")
    assert "once-passes (ibl_irradiance, ibl_prefilter, ibl_brdf_lut): from the cache on" in plan.stdout
    (cache_dir / "keep.txt").write_text("not an entry")
    assert "removed 1 entries" in run_cli("cache", "clear").stdout
    assert (cache_dir / "keep.txt").exists() and OnceCache(cache_dir).entries() == []
    assert "not in the cache" in run_cli("plan", "ibl", "--scene", "sky_spheres", "--size", "48x27").stdout


def test_cube_maps_and_their_mip_chains_are_kept_too(cache_dir: Path) -> None:
    """ibl_cube's once-passes write two cube maps with mip chains (every face of every level is kept)."""
    def render() -> tuple[np.ndarray, bool]:
        with Renderer(size=SIZE) as r:
            job = r.prepare("ibl_cube", "sky_spheres")
            assert job.plan.once_key is not None and job.plan.once_uncached is None
            return r.run(job)["color"], r.executor(job).once_from_cache

    first, hit_first = render()
    second, hit_second = render()
    assert (hit_first, hit_second) == (False, True)
    assert np.array_equal(first, second)
