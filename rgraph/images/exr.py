"""Images: float32 EXR through OpenImageIO, PNG previews and contact sheets, tolerant comparison.

Writes are atomic: data goes to a temporary file next to the target, which is
renamed over it only when complete, so a failed run leaves nothing
half-written.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.errors import ImageError, Loc

__all__ = [
    "write_exr", "write_channels", "read_exr", "write_png", "tonemap", "contact_sheet", "compare_images", "CompareResult",
    "channel_names", "atomic_path",
]


@contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """A temporary path beside ``target`` (same extension), renamed onto it on success."""
    target = Path(target)
    if target.parent and not target.parent.exists():
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ImageError.at(Loc(str(target)), f"cannot create folder: {exc.strerror}", "io") from None
    fd, tmp = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=target.suffix, dir=target.parent or ".")
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        yield tmp_path
        os.replace(tmp_path, target)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def channel_names(aovs: dict[str, tuple[list[str], np.ndarray]]) -> list[str]:
    names = ["R", "G", "B", "A"]
    for name, (chans, _) in aovs.items():
        names += [name if ch == "" else f"{name}.{ch}" for ch in chans]
    return names


def write_exr(path: str | os.PathLike[str], color: np.ndarray, aovs: dict[str, tuple[list[str], np.ndarray]],
              metadata: dict[str, str] | None = None) -> list[str]:
    """Write RGBA plus AOV channels as one float32 EXR; returns the channel names."""
    planes = [color[..., :4]] + [data for _, data in aovs.values()]
    names = channel_names(aovs)
    write_channels(path, np.concatenate(planes, axis=2), names, metadata)
    return names


def write_channels(path: str | os.PathLike[str], pixels: np.ndarray, names: Sequence[str],
                   metadata: dict[str, str] | None = None) -> None:
    """Write (h, w, c) float32 pixels with the given channel names, atomically."""
    import OpenImageIO as oiio

    h, w, c = pixels.shape
    pixels = np.ascontiguousarray(pixels.astype(np.float32))
    spec = oiio.ImageSpec(w, h, c, oiio.FLOAT)
    spec.channelnames = tuple(names)
    if "A" in names:
        spec.alpha_channel = list(names).index("A")
    spec.attribute("compression", "zip")
    for k, v in (metadata or {}).items():
        spec.attribute(f"rgraph:{k}", str(v))
    with atomic_path(path) as tmp:
        out = oiio.ImageOutput.create(str(tmp))
        if out is None or not out.open(str(tmp), spec):
            raise ImageError.at(Loc(str(path)), f"cannot write image: {oiio.geterror() or (out and out.geterror())}", "io")
        ok = out.write_image(pixels)
        out.close()
        if not ok:
            raise ImageError.at(Loc(str(path)), f"cannot write image: {out.geterror()}", "io")


@dataclass
class EXRImage:
    pixels: np.ndarray  # (h, w, c) float32
    channels: list[str]
    metadata: dict[str, str]

    def channel(self, name: str) -> np.ndarray:
        return self.pixels[..., self.channels.index(name)]

    def group(self, prefix: str) -> np.ndarray:
        """All channels ``prefix.X`` (or the single channel ``prefix``) as (h, w, k)."""
        idx = [i for i, c in enumerate(self.channels) if c == prefix or c.startswith(prefix + ".")]
        if not idx:
            raise KeyError(prefix)
        return self.pixels[..., idx]


def read_exr(path: str | os.PathLike[str]) -> EXRImage:
    """Read any image OpenImageIO understands as float32 with its channel names."""
    import OpenImageIO as oiio

    p = Path(path)
    if not p.is_file():
        raise ImageError.at(Loc(str(path)), "no such image file", "io")
    inp = oiio.ImageInput.open(str(p))
    if inp is None:
        why = oiio.geterror().splitlines()[0] if oiio.geterror() else "unknown format"
        raise ImageError.at(Loc(str(path)), f"cannot read image: {why}", "io")
    try:
        spec = inp.spec()
        data = inp.read_image(oiio.FLOAT)
        if data is None:
            raise ImageError.at(Loc(str(path)), f"cannot read image: {inp.geterror()}", "io")
        meta = {a.name[len("rgraph:"):]: str(a.value) for a in spec.extra_attribs if a.name.startswith("rgraph:")}
        arr = np.asarray(data, dtype=np.float32).reshape(spec.height, spec.width, spec.nchannels)
        return EXRImage(arr, list(spec.channelnames), meta)
    finally:
        inp.close()


# --------------------------------------------------------------- previews


def tonemap(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """HDR linear -> 8-bit sRGB with the ACES filmic fit (Narkowicz 2015); NaN shows as magenta."""
    x = np.nan_to_num(rgb.astype(np.float64), nan=0.0, posinf=1e4, neginf=0.0) * (2.0 ** exposure)
    x = np.clip(x, 0.0, None)
    a, b, c, d, e = 2.51, 0.03, 2.43, 0.59, 0.14
    y = np.clip((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0)
    srgb = np.where(y <= 0.0031308, 12.92 * y, 1.055 * np.power(y, 1 / 2.4) - 0.055)
    out = (np.clip(srgb, 0, 1) * 255 + 0.5).astype(np.uint8)
    bad = ~np.isfinite(rgb).all(axis=-1)
    out[bad] = (255, 0, 255)
    return np.asarray(out, np.uint8)


def write_png(path: str | os.PathLike[str], rgb8: np.ndarray) -> None:
    from PIL import Image

    with atomic_path(path) as tmp:
        Image.fromarray(rgb8).save(tmp, format="PNG")


def _display(name: str, chans: list[str], data: np.ndarray) -> np.ndarray:
    """An AOV as 8-bit RGB for a person: normals remapped, depth normalised, ids coloured."""
    d = np.nan_to_num(data.astype(np.float64))
    if name == "N" or (chans == ["X", "Y", "Z"] and name.startswith("N")):
        rgb = d * 0.5 + 0.5
    elif name == "material":
        palette = np.array([[0, 0, 0], [0.8, 0.6, 0.2], [0.2, 0.6, 0.9], [0.7, 0.2, 0.7], [0.3, 0.8, 0.3]])
        ids = np.clip(d[..., 0].astype(int), 0, len(palette) - 1)
        rgb = palette[ids]
    elif d.shape[2] == 1:
        v = d[..., 0]
        if name in ("Z",) or v.max() > 1.0 or v.min() < 0.0:
            lo, hi = float(v.min()), float(v.max())
            v = (v - lo) / (hi - lo) if hi > lo else v * 0
        rgb = np.repeat(v[..., None], 3, axis=2)
    elif name == "P":
        lo, hi = d.min(axis=(0, 1)), d.max(axis=(0, 1))
        rgb = (d - lo) / np.where(hi > lo, hi - lo, 1)
    else:
        rgb = d[..., :3] if d.shape[2] >= 3 else np.concatenate([d, np.zeros((*d.shape[:2], 3 - d.shape[2]))], axis=2)
        if name in ("albedo",):  # reflectances in [0, 1]: plain sRGB encoding, no tone curve
            rgb = np.clip(rgb, 0, 1)
            rgb = np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * np.power(rgb, 1 / 2.4) - 0.055)
        else:
            return tonemap(rgb)
    return (np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)


def contact_sheet(color: np.ndarray, aovs: dict[str, tuple[list[str], np.ndarray]], title: str = "") -> np.ndarray:
    """A labelled grid of the final image and every AOV, for a look at the G-buffer at a glance."""
    from PIL import Image, ImageDraw, ImageFont

    tiles = [("final (tonemapped)", tonemap(color[..., :3]))]
    tiles += [(f"{name} [{', '.join(c or name for c in chans)}]", _display(name, chans, data)) for name, (chans, data) in aovs.items()]
    h, w = color.shape[:2]
    scale = min(1.0, 480 / max(w, 1))
    tw, th = max(1, int(w * scale)), max(1, int(h * scale))
    cols = min(3, len(tiles))
    rows = math.ceil(len(tiles) / cols)
    label_h = 22
    sheet = Image.new("RGB", (cols * tw, rows * (th + label_h) + (label_h if title else 0)), (24, 24, 24))
    draw = ImageDraw.Draw(sheet)
    try:
        font = ImageFont.load_default(size=14)
    except TypeError:  # Pillow < 10.1
        font = ImageFont.load_default()
    y0 = label_h if title else 0
    if title:
        draw.text((6, 3), title, fill=(230, 230, 230), font=font)
    for i, (label, img) in enumerate(tiles):
        r, c = divmod(i, cols)
        tile = Image.fromarray(img).resize((tw, th), Image.Resampling.BILINEAR)
        x, y = c * tw, y0 + r * (th + label_h)
        sheet.paste(tile, (x, y))
        draw.text((x + 6, y + th + 3), label, fill=(230, 230, 230), font=font)
    return np.asarray(sheet)


# -------------------------------------------------------------- comparison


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

    def summary(self) -> str:
        x, y = self.max_pixel
        return (f"channels {','.join(self.channels)}: mean {self.mean:.6g}, rms {self.rms:.6g}, "
                f"max {self.max:.6g} at pixel ({x}, {y}) channel {self.max_channel}, "
                f"fail ratio {self.fail_ratio:.4%}" + (f", {self.nonfinite} non-finite values" if self.nonfinite else ""))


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
    chans = list(channels) if channels else names_a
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
