"""Comparing two images (read by OpenImageIO) value by value, as ``idiff`` does, with explicit tolerances."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import ImageError, Loc
from .display import write_png
from .exr import EXRImage, read_exr, write_channels

__all__ = ["compare", "compare_images", "CompareResult", "Tolerance", "STRICT_MAX_ABS"]

STRICT_MAX_ABS = 1e-6  # with no tolerance given, any value differing by more fails (as OpenImageIO's idiff)


@dataclass(frozen=True)
class Tolerance:
    """What a comparison allows. With none of ``max_mean``, ``max_abs`` and ``max_fail_ratio`` given it is
    strict: every value within :data:`STRICT_MAX_ABS` and the same channels in both images."""

    max_mean: float | None = None
    max_abs: float | None = None
    max_fail_ratio: float | None = None
    fail_threshold: float = 1e-2

    def __post_init__(self) -> None:
        for name in ("max_mean", "max_abs", "max_fail_ratio", "fail_threshold"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, (int, float)) and np.isfinite(v) and v >= 0):
                raise ImageError.at(Loc(f"tolerance.{name}", 1, 1), f"{name} must be a finite number >= 0, got {v!r}",
                                    "bad-tolerance")
        if self.max_fail_ratio is not None and self.max_fail_ratio > 1:  # a fraction: above 1 allows everything
            raise ImageError.at(Loc("tolerance.max_fail_ratio", 1, 1), "max_fail_ratio is a fraction of the pixels, "
                                f"0..1, got {self.max_fail_ratio!r}", "bad-tolerance")

    @property
    def strict(self) -> bool:
        return self.max_mean is None and self.max_abs is None and self.max_fail_ratio is None


@dataclass
class CompareResult:
    channels: list[str]
    mean: float
    rms: float
    max: float
    max_pixel: tuple[int, int]
    max_channel: str
    fail_ratio: float
    nonfinite: int
    width: int
    height: int
    only_a: list[str]  # channels only the first image has (not compared)
    only_b: list[str]
    tolerance: Tolerance = Tolerance()  # what :func:`compare` judged it by (strict unless told)

    @property
    def passed(self) -> bool:
        """Within :attr:`tolerance` (strict by default, as ``rgraph compare``)."""
        return not self.problems(self.tolerance)

    def __bool__(self) -> bool:
        return self.passed

    def problems(self, tol: Tolerance, *, cli: bool = False) -> list[str]:
        """Why the images are outside ``tol`` (empty when within), each naming the tolerance that failed: as
        the Tolerance field (``max_mean``), or with ``cli`` as ``rgraph compare``'s flag (``--max-mean``)."""
        def name(field: str) -> str:
            return "--" + field.replace("_", "-") if cli else field

        out = []
        if self.nonfinite:
            out.append(f"{self.nonfinite} non-finite values")
        if tol.strict:
            if self.max > STRICT_MAX_ABS:
                out.append(f"max error {self.max:.6g} > {STRICT_MAX_ABS:g} (the default, strict tolerance; loosen it "
                           f"with {name('max_abs')}, {name('max_mean')} or {name('max_fail_ratio')})")
            if self.only_a or self.only_b:
                out.append("the images have different channels")
            return out
        if tol.max_mean is not None and self.mean > tol.max_mean:
            out.append(f"mean error {self.mean:.6g} > {name('max_mean')} {tol.max_mean:g}")
        if tol.max_abs is not None and self.max > tol.max_abs:
            out.append(f"max error {self.max:.6g} > {name('max_abs')} {tol.max_abs:g}")
        if tol.max_fail_ratio is not None and self.fail_ratio > tol.max_fail_ratio:
            out.append(f"fail ratio {self.fail_ratio:.4%} > {name('max_fail_ratio')} {tol.max_fail_ratio:.4%} "
                       f"(pixels off by more than {tol.fail_threshold:g})")
        return out

    def summary(self) -> str:
        x, y = self.max_pixel
        text = (f"channels {','.join(self.channels)}: mean {self.mean:.6g}, rms {self.rms:.6g}, "
                f"max {self.max:.6g} at pixel ({x}, {y}) channel {self.max_channel}, "
                f"fail ratio {self.fail_ratio:.4%}" + (f", {self.nonfinite} non-finite values" if self.nonfinite else ""))
        if self.only_a or self.only_b:
            text += (f"; not compared: only in the first {','.join(self.only_a) or '-'}, "
                     f"only in the second {','.join(self.only_b) or '-'}")
        return text


_DISPLAY_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".gif", ".tga")  # 8-bit, display-encoded (sRGB)


def _image(source: Any, name: str) -> EXRImage:
    """An image to compare: a file, a rendered :class:`~rgraph.Frame` (its colour and AOVs under the EXR's
    channel names) or an (h, w) / (h, w, c) array (channels R, G, B, A)."""
    if isinstance(source, (str, os.PathLike)):
        return read_exr(source)
    if hasattr(source, "color") and hasattr(source, "aovs") and hasattr(source, "channels"):  # a Frame
        parts = [np.asarray(source.color, np.float32)] + [np.asarray(arr, np.float32) for _, arr in source.aovs.values()]
        chans = source.channels("color") + [c for n in source.aovs for c in source.channels(n)]
        return EXRImage(np.concatenate([p if p.ndim == 3 else p[..., None] for p in parts], axis=2), chans, {})
    if isinstance(source, np.ndarray) and source.ndim in (2, 3) and source.size:
        arr = np.asarray(source, np.float32)
        arr = arr[..., None] if arr.ndim == 2 else arr
        if arr.shape[2] > 4:
            raise ImageError.at(Loc(name), f"an array of {arr.shape[2]} channels: compare takes at most 4 (R, G, B, A)",
                                "bad-image")
        return EXRImage(arr, ["R", "G", "B", "A"][: arr.shape[2]], {})
    raise ImageError.at(Loc(name), f"expected an image file, a Frame or an (h, w[, c]) array, got {type(source).__name__}",
                        "bad-image")


def _same_encoding(a: Any, b: Any) -> None:
    """Linear EXR data against a display-encoded 8-bit PNG compares nothing meaningful: said, not computed."""
    kinds = [Path(x).suffix.lower() in _DISPLAY_SUFFIXES if isinstance(x, (str, os.PathLike)) else False for x in (a, b)]
    files = [isinstance(x, (str, os.PathLike)) for x in (a, b)]
    if kinds[0] != kinds[1] and any(kinds):
        shown = [str(x) if f else type(x).__name__ for x, f in zip((a, b), files)]
        raise ImageError.at(Loc(shown[1] if kinds[1] else shown[0]), "a display-encoded 8-bit image (sRGB, tonemapped) "
                            f"against linear float data ({shown[0]} vs {shown[1]}): compare two EXRs (what `rgraph render "
                            "-o` writes) or two PNGs", "mixed-encoding")


def compare_images(a_path: Any, b_path: Any, channels: Sequence[str] | None = None, fail_threshold: float = 1e-2,
                   diff_path: str | None = None) -> CompareResult:
    """Compare two images value by value (as OpenImageIO's ``idiff``): mean, RMS and largest absolute
    difference, and the fraction of pixels with a value off by more than ``fail_threshold``. Without
    ``channels``, the channels both images have (those only one has are listed in the result). Each image is
    a file, a rendered :class:`~rgraph.Frame` or an array."""
    _same_encoding(a_path, b_path)
    a_name = str(a_path) if isinstance(a_path, (str, os.PathLike)) else "A"
    b_name = str(b_path) if isinstance(b_path, (str, os.PathLike)) else "B"
    if diff_path:
        _check_diff_path(diff_path, a_name, b_name)
    a, b = _image(a_path, a_name), _image(b_path, b_name)
    a_path, b_path = a_name, b_name
    (ha, wa), (hb, wb) = a.pixels.shape[:2], b.pixels.shape[:2]
    if (wa, ha) != (wb, hb):
        raise ImageError.at(Loc(b_path), f"size {wb}x{hb} does not match {a_path} ({wa}x{ha})", "size-mismatch")
    if a.origin != b.origin:  # the same values shifted: different images (a strict compare passed them)
        raise ImageError.at(Loc(b_path), f"its data window starts at {b.origin}, {a_path}'s at {a.origin}",
                            "size-mismatch")
    for img, path in ((a, a_path), (b, b_path)):
        if img.parts > 1:  # only part 0 would be compared: a differing second part passed
            raise ImageError.at(Loc(path), f"a multi-part image ({img.parts} parts): compare reads single-part "
                                "images (split the parts, e.g. with oiiotool --subimage)", "multi-part")
    chans = list(channels) if channels else [c for c in a.channels if c in b.channels]
    if not chans:
        raise ImageError.at(Loc(b_path), f"no channel in common with {a_path} ({', '.join(a.channels)} vs "
                                         f"{', '.join(b.channels)})", "missing-channel")
    for name, img, path in ((c, i, p) for c in chans for i, p in ((a, a_path), (b, b_path))):
        if name not in img.channels:
            raise ImageError.at(Loc(path), f"no channel {name!r} (it has {', '.join(img.channels)})", "missing-channel")
    ia, ib = [a.channels.index(c) for c in chans], [b.channels.index(c) for c in chans]
    s = _Stats()
    d_out = np.empty((ha, wa, len(chans)), np.float32) if diff_path else None
    step = max(1, _CHUNK_VALUES // max(1, wa * len(chans)))  # rows at a time: float64 only for a block
    for y in range(0, ha, step):
        diff = s.add(a.pixels[y:y + step, :, ia], b.pixels[y:y + step, :, ib], y, fail_threshold)
        if d_out is not None:
            d_out[y:y + step] = diff
    n = ha * wa * len(chans)
    out = CompareResult(
        channels=chans, mean=s.total / n, rms=float(np.sqrt(s.squares / n)), max=s.max,
        max_pixel=s.max_at[:2], max_channel=chans[s.max_at[2]], fail_ratio=s.failing / (ha * wa),
        nonfinite=s.nonfinite, width=wa, height=ha,
        only_a=[] if channels else [c for c in a.channels if c not in b.channels],
        only_b=[] if channels else [c for c in b.channels if c not in a.channels],
    )
    if diff_path and d_out is not None:
        _write_diff(diff_path, d_out, chans)
    return out


def compare(a: Any, b: Any, tolerance: Tolerance | None = None, channels: Sequence[str] | None = None,
            diff: str | None = None) -> CompareResult:
    """Compare two images, each a file, a rendered :class:`~rgraph.Frame` or an array, and judge the result by
    ``tolerance`` (strict by default, as ``rgraph compare``): ``result.passed`` (or ``bool(result)``),
    ``result.problems(result.tolerance)`` says why not. ``diff`` writes the absolute difference as an EXR."""
    tol = Tolerance() if tolerance is None else tolerance
    if not isinstance(tol, Tolerance):
        raise ImageError.at(Loc("tolerance", 1, 1), f"expected a rgraph.Tolerance, got {type(tol).__name__}", "bad-tolerance")
    res = compare_images(a, b, channels, tol.fail_threshold, diff)
    res.tolerance = tol
    return res


_CHUNK_VALUES = 1 << 22  # values compared at once: a 16384x16384 RGBA pair took ~46 bytes a value, 8+ GB


class _Stats:
    """Running sums of |A - B| over blocks of rows (float64 within a block only)."""

    def __init__(self) -> None:
        self.total = self.squares = self.max = 0.0
        self.max_at = (0, 0, 0)
        self.failing = self.nonfinite = 0
        self.seen = False

    def add(self, pa32: np.ndarray, pb32: np.ndarray, y0: int, fail_threshold: float) -> np.ndarray:
        pa, pb = pa32.astype(np.float64), pb32.astype(np.float64)
        self.nonfinite += int((~np.isfinite(pa)).sum() + (~np.isfinite(pb)).sum())
        with np.errstate(invalid="ignore"):  # inf - inf: NaN, replaced on the next line (no warning on stderr)
            diff = np.abs(pa - pb)
        diff[~(np.isfinite(pa) & np.isfinite(pb))] = np.inf  # a NaN or Inf on either side is the largest error
        finite = np.where(np.isfinite(diff), diff, 0.0)
        self.total += float(finite.sum())
        self.squares += float((finite ** 2).sum())
        self.failing += int((diff > fail_threshold).any(axis=2).sum())
        worst = np.unravel_index(int(np.argmax(diff)), diff.shape)
        if not self.seen or float(diff[worst]) > self.max:
            self.max, self.max_at = float(diff[worst]), (int(worst[1]), int(worst[0]) + y0, int(worst[2]))
            self.seen = True
        return diff.astype(np.float32)


def _check_diff_path(diff_path: str, a_path: str, b_path: str) -> None:
    """Before anything is read: a diff written over A or B would destroy the image it describes."""
    if Path(diff_path).suffix.lower() not in (".exr", ".png"):
        raise ImageError.at(Loc("--diff", 1, 1), f"the difference is written as .exr or .png, got {diff_path!r}",
                            "bad-output")
    for name, p in (("A", a_path), ("B", b_path)):
        if Path(diff_path).resolve() == Path(p).resolve():
            raise ImageError.at(Loc("--diff", 1, 1), f"{diff_path} is image {name}: writing the difference there "
                                "would destroy it", "bad-output")


def _write_diff(path: str, diff: np.ndarray, chans: list[str]) -> None:
    """|A-B| as an EXR (same channels), or as a PNG heat map (black to white through red; magenta: non-finite)."""
    d = np.where(np.isfinite(diff), diff, 0.0).astype(np.float32, copy=False)
    if not path.lower().endswith(".png"):
        write_channels(path, d, chans)
        return
    m = d.max(axis=2)
    scale = max(float(m.max()), 1e-12)
    heat = np.stack([np.clip(m / scale * 3 - k, 0, 1) for k in range(3)], 2)
    heat[~np.isfinite(diff).all(axis=2)] = (1, 0, 1)
    write_png(path, (heat * 255 + 0.5).astype(np.uint8))
