"""Comparing two EXR images with tolerances (OpenImageIO's ``ImageBufAlgo.compare``)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.errors import ImageError, Loc
from .display import write_png
from .exr import write_channels

__all__ = ["compare_images", "CompareResult", "Tolerance", "STRICT_MAX_ABS"]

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
                flag = "--" + name.replace("_", "-")
                raise ImageError.at(Loc(flag, 1, 1), f"{flag} must be a finite number >= 0, got {v!r}", "bad-tolerance")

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

    def problems(self, tol: Tolerance) -> list[str]:
        """Why the images are outside ``tol`` (empty when within), each naming the tolerance that failed."""
        out = []
        if self.nonfinite:
            out.append(f"{self.nonfinite} non-finite values")
        if tol.strict:
            if self.max > STRICT_MAX_ABS:
                out.append(f"max error {self.max:.6g} > {STRICT_MAX_ABS:g} (the default, strict tolerance; loosen it "
                           "with --max-abs, --max-mean or --max-fail-ratio)")
            if self.only_a or self.only_b:
                out.append("the images have different channels")
            return out
        if tol.max_mean is not None and self.mean > tol.max_mean:
            out.append(f"mean error {self.mean:.6g} > --max-mean {tol.max_mean:g}")
        if tol.max_abs is not None and self.max > tol.max_abs:
            out.append(f"max error {self.max:.6g} > --max-abs {tol.max_abs:g}")
        if tol.max_fail_ratio is not None and self.fail_ratio > tol.max_fail_ratio:
            out.append(f"fail ratio {self.fail_ratio:.4%} > --max-fail-ratio {tol.max_fail_ratio:.4%} "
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


def compare_images(a_path: str, b_path: str, channels: Sequence[str] | None = None, fail_threshold: float = 1e-2,
                   diff_path: str | None = None) -> CompareResult:
    """Compare two images channel by channel with OpenImageIO's ``ImageBufAlgo.compare``."""
    import OpenImageIO as oiio

    bufs = []
    for p in (a_path, b_path):
        if not Path(p).is_file():
            raise ImageError.at(Loc(p), "no such image file", "io")
        buf = oiio.ImageBuf(p)
        if buf.has_error or not buf.init_spec(p, 0, 0):
            why = buf.geterror().splitlines()[0] if buf.geterror() else "unknown format"
            raise ImageError.at(Loc(p), f"cannot read image: {why}", "io")
        bufs.append(buf)
    a, b = bufs
    sa, sb = a.spec(), b.spec()
    if (sa.width, sa.height) != (sb.width, sb.height):
        raise ImageError.at(Loc(b_path), f"size {sb.width}x{sb.height} does not match {a_path} ({sa.width}x{sa.height})", "size-mismatch")
    names_a, names_b = list(sa.channelnames), list(sb.channelnames)
    chans = list(channels) if channels else [c for c in names_a if c in names_b]
    if not chans:
        raise ImageError.at(Loc(b_path), f"no channel in common with {a_path} ({', '.join(names_a)} vs {', '.join(names_b)})",
                            "missing-channel")
    for name, names, path in ((c, n, p) for c in chans for n, p in ((names_a, a_path), (names_b, b_path))):
        if name not in names:
            raise ImageError.at(Loc(path), f"no channel {name!r} (it has {', '.join(names)})", "missing-channel")
    sel_a = oiio.ImageBufAlgo.channels(a, tuple(names_a.index(c) for c in chans))
    sel_b = oiio.ImageBufAlgo.channels(b, tuple(names_b.index(c) for c in chans))
    pa = np.asarray(sel_a.get_pixels(oiio.FLOAT)).reshape(sa.height, sa.width, len(chans))
    pb = np.asarray(sel_b.get_pixels(oiio.FLOAT)).reshape(sb.height, sb.width, len(chans))
    nonfinite = int((~np.isfinite(pa)).sum() + (~np.isfinite(pb)).sum())
    res = oiio.ImageBufAlgo.compare(sel_a, sel_b, fail_threshold, fail_threshold)
    diff = np.abs(np.nan_to_num(pa, nan=np.inf) - np.nan_to_num(pb, nan=np.inf))
    diff = np.nan_to_num(diff, nan=np.inf)
    npx = sa.width * sa.height
    mc = int(res.maxc) if 0 <= int(res.maxc) < len(chans) else 0
    out = CompareResult(
        channels=chans, mean=float(res.meanerror), rms=float(res.rms_error), max=float(res.maxerror),
        max_pixel=(int(res.maxx), int(res.maxy)), max_channel=chans[mc], fail_ratio=float(res.nfail) / max(npx, 1),
        nonfinite=nonfinite, width=sa.width, height=sa.height,
        only_a=[] if channels else [c for c in names_a if c not in names_b],
        only_b=[] if channels else [c for c in names_b if c not in names_a],
    )
    if diff_path:
        d = np.where(np.isfinite(diff), diff, 0.0).astype(np.float32)
        if diff_path.lower().endswith(".png"):
            m = d.max(axis=2)
            scale = max(float(m.max()), 1e-12)
            heat = np.stack([np.clip(m / scale * 3, 0, 1), np.clip(m / scale * 3 - 1, 0, 1), np.clip(m / scale * 3 - 2, 0, 1)], 2)
            heat[~np.isfinite(diff).all(axis=2)] = (1, 0, 1)
            write_png(diff_path, (heat * 255 + 0.5).astype(np.uint8))
        else:
            write_channels(diff_path, d, chans)
    return out
