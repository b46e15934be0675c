"""What people look at: tonemapped sRGB previews, PNG files and labelled contact sheets of AOVs."""

from __future__ import annotations

import math
import os

import numpy as np

from ..core.atomic import atomic_path
from ..core.errors import Loc, UsageError
from ..core.limits import MAX_EXPOSURE_STOPS
from .exr import require_suffix

__all__ = ["tonemap", "write_png", "contact_sheet", "check_exposure"]


def check_exposure(stops: float, loc: Loc) -> float:
    """An exposure a preview can apply: finite, within ±MAX_EXPOSURE_STOPS (2**1e6 overflows, NaN
    would make every pixel black), else one located error before anything is rendered."""
    if not (isinstance(stops, (int, float)) and math.isfinite(stops) and abs(stops) <= MAX_EXPOSURE_STOPS):
        raise UsageError.at(loc, f"exposure must be a finite number of stops in [-{MAX_EXPOSURE_STOPS:g}, "
                            f"{MAX_EXPOSURE_STOPS:g}], got {stops!r}", "bad-option")
    return float(stops)


def tonemap(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """HDR linear -> 8-bit sRGB with the ACES filmic fit (Narkowicz 2015); NaN shows as magenta."""
    exposure = check_exposure(exposure, Loc("exposure"))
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

    require_suffix(path, ".png", "a PNG")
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
