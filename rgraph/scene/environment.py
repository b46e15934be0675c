"""Environment lighting: an equirectangular HDR image (``.exr``/``.hdr`` through OpenImageIO) or a small
procedural sky, as float32 radiance in world space.

Equirectangular convention (the GLSL side, ``shaders/lib/ibl.glsl``, uses the same): row 0 is the top
(+Y, up), column u runs with the azimuth phi = 2 pi u - pi measured from -Z towards +X, so a direction
d = (sin(theta) sin(phi), cos(theta), -sin(theta) cos(phi)) with theta the angle from +Y. ``rotation``
turns the environment about +Y (degrees, counter-clockwise seen from above).
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.errors import Loc, SceneError
from ..core.limits import MAX_SCENE_VALUE, max_render_bytes
from ..core.native_stderr import native_stderr_quiet
from .image_files import open_image

__all__ = ["EnvironmentData", "sky_image", "read_environment", "direction_to_uv", "uv_to_direction",
           "sample_environment", "MAX_ENVIRONMENT_PIXELS"]

MAX_ENVIRONMENT_PIXELS = 8192 * 4096


@dataclass(frozen=True)
class EnvironmentData:
    image: np.ndarray  # (h, w, 3) float32 linear radiance, row 0 = up
    intensity: float
    rotation: float  # degrees about +Y
    source: str

    def fingerprint(self) -> bytes:
        """A digest of what the environment looks like (its texels, intensity and rotation): what a cached
        precomputation over it depends on, whatever file or sky it came from."""
        h = hashlib.sha256(np.ascontiguousarray(self.image, np.float32).tobytes())
        h.update(repr((float(self.intensity), float(self.rotation))).encode())
        return h.digest()

    def radiance(self, d_world: np.ndarray) -> np.ndarray:
        """Radiance arriving from world directions (n, 3), bilinear, intensity applied (float64)."""
        out: np.ndarray = self.intensity * sample_environment(self.image, rotate_y(d_world, -self.rotation))
        return out

    def resampled(self, w: int, h: int) -> np.ndarray:
        """The environment as a (h, w, 3) equirectangular image, rotation and intensity applied (float64).
        Smaller than the source it is an area average weighted by solid angle, so the light it holds is the
        source's (bilinear point samples of a small sun gave 1.18 or 2.03 for the 1.57 the full image
        gives, by the size); not smaller, bilinear."""
        sh, sw = self.image.shape[:2]
        if w >= sw and h >= sh:
            v, u = np.mgrid[0:h, 0:w]
            d = uv_to_direction(np.stack([(u + 0.5) / w, (v + 0.5) / h], axis=-1).reshape(-1, 2))
            return self.radiance(d).reshape(h, w, 3)
        rows = np.cos(np.linspace(0.0, np.pi, sh + 1))
        omega = (rows[:-1] - rows[1:])[:, None, None]  # each source row's solid angle (over 2 pi)
        img = self.image.astype(np.float64)
        banded = _area_average(img * omega, h, 0, 0.0) / np.maximum(_area_average(np.broadcast_to(omega, img.shape),
                                                                                 h, 0, 0.0), 1e-300)
        out: np.ndarray = self.intensity * _area_average(banded, w, 1, self.rotation / 360.0, wrap=True)
        return out


def _area_average(f: np.ndarray, n: int, axis: int, shift: float, wrap: bool = False) -> np.ndarray:
    """``f`` (piecewise constant along ``axis``) averaged over ``n`` equal cells of that axis, the cells
    moved by ``shift`` (a fraction of the axis; with ``wrap`` they run round, as azimuth does)."""
    m = f.shape[axis]
    f = np.moveaxis(f, axis, 0)
    prefix = np.concatenate([np.zeros((1, *f.shape[1:])), np.cumsum(f, axis=0)], axis=0)

    def integral(x: np.ndarray) -> np.ndarray:  # of f from 0 to x (source texels), x may wrap
        turns = np.floor(x / m) if wrap else np.zeros_like(x)
        xr = np.clip(x - turns * m, 0.0, m)
        k = np.minimum(np.floor(xr).astype(int), m - 1)
        extra = (xr - k)[:, *([None] * (f.ndim - 1))]
        total: np.ndarray = turns[:, *([None] * (f.ndim - 1))] * prefix[m] + prefix[k] + extra * f[k]
        return total

    edges = (np.arange(n + 1) / n + shift) * m
    avg = (integral(edges[1:]) - integral(edges[:-1])) / (m / n)
    out: np.ndarray = np.moveaxis(avg, 0, axis)
    return out


def rotate_y(d: np.ndarray, degrees: float) -> np.ndarray:
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    out = d.astype(np.float64).copy()
    out[..., 0] = c * d[..., 0] + s * d[..., 2]
    out[..., 2] = -s * d[..., 0] + c * d[..., 2]
    return out


def direction_to_uv(d: np.ndarray) -> np.ndarray:
    """World direction(s) (..., 3) -> equirectangular (u, v), v = 0 at the top."""
    d = d / np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-30)
    phi = np.arctan2(d[..., 0], -d[..., 2])
    theta = np.arccos(np.clip(d[..., 1], -1.0, 1.0))
    return np.stack([(phi + np.pi) / (2 * np.pi), theta / np.pi], axis=-1)


def uv_to_direction(uv: np.ndarray) -> np.ndarray:
    phi = uv[..., 0] * 2 * np.pi - np.pi
    theta = uv[..., 1] * np.pi
    st = np.sin(theta)
    return np.stack([st * np.sin(phi), np.cos(theta), -st * np.cos(phi)], axis=-1)


def sample_environment(img: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Bilinear lookup (wrapping in u, clamped in v) of ``img`` along directions ``d`` (n, 3), float64."""
    h, w = img.shape[:2]
    uv = direction_to_uv(d)
    x = uv[..., 0] * w - 0.5
    y = np.clip(uv[..., 1] * h - 0.5, 0.0, h - 1.0)
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]
    x0 %= w
    x1, y1 = (x0 + 1) % w, np.minimum(y0 + 1, h - 1)
    f = img.astype(np.float64)
    top = f[y0, x0] * (1 - fx) + f[y0, x1] * fx
    bottom = f[y1, x0] * (1 - fx) + f[y1, x1] * fx
    return np.asarray(top * (1 - fy) + bottom * fy, np.float64)


def sky_image(zenith: tuple[float, float, float], horizon: tuple[float, float, float],
              ground: tuple[float, float, float], sun_direction: tuple[float, float, float] | None,
              sun_color: tuple[float, float, float], sun_size: float, width: int = 256) -> np.ndarray:
    """A procedural sky: zenith to horizon by the elevation (sqrt falloff), a darker ground below a soft
    horizon line, and optionally a sun disk of angular radius ``sun_size`` degrees (smooth edge)."""
    h = width // 2
    v, u = np.mgrid[0:h, 0:width]
    d = uv_to_direction(np.stack([(u + 0.5) / width, (v + 0.5) / h], axis=-1))
    y = d[..., 1:2]
    up = np.sqrt(np.clip(y, 0.0, 1.0))
    sky = np.asarray(horizon) * (1 - up) + np.asarray(zenith) * up
    below = np.clip(-y * 8.0, 0.0, 1.0)  # a soft horizon line instead of a hard step
    img = sky * (1 - below) + np.asarray(ground) * below
    if sun_direction is not None:
        s = -np.asarray(sun_direction, np.float64)  # towards the sun
        s /= np.linalg.norm(s)
        ang = np.degrees(np.arccos(np.clip((d * s).sum(-1), -1.0, 1.0)))[..., None]
        disk = np.clip((sun_size - ang) / max(sun_size * 0.25, 1e-6) + 0.5, 0.0, 1.0)
        img = img + disk * np.asarray(sun_color)
    return np.asarray(img, np.float32)


ENVIRONMENT_BYTES_PER_PIXEL = 3 * (4 + 8 + 8)  # RGB read as float32, then resampled through float64 copies


def _check_environment_memory(path: Path, w: int, h: int, where: Loc) -> None:
    """What reading and resampling the file takes, against one render's share of host memory
    (RGRAPH_MAX_MEMORY): the largest legal map took 3.66 GB under RGRAPH_MAX_MEMORY=1G."""
    need, limit = w * h * ENVIRONMENT_BYTES_PER_PIXEL, max_render_bytes()
    if need > limit:
        raise SceneError.at(where, f"environment image {path.name} ({w}x{h}) needs {need / 2**20:.0f} MiB of host memory "
                            f"to read and resample, beyond the {limit / 2**20:.0f} MiB one render may take "
                            "(RGRAPH_MAX_MEMORY)", "memory-limit")


def read_environment(path: Path, where: Loc) -> np.ndarray:
    """An equirectangular HDR image file as (h, w, 3) float32, checked (2:1, finite, within the size limit)."""
    inp = open_image(path, where, "environment image", SceneError, ("missing-environment", "bad-environment"))
    try:
        spec = inp.spec()
        if spec.width * spec.height > MAX_ENVIRONMENT_PIXELS or spec.nchannels < 3:
            raise SceneError.at(where, f"environment image {path.name} is {spec.width}x{spec.height} with "
                                       f"{spec.nchannels} channels: at most {MAX_ENVIRONMENT_PIXELS} pixels, RGB", "bad-environment")
        _check_environment_memory(path, spec.width, spec.height, where)
        with native_stderr_quiet():  # a corrupt PNG: libpng's own line on stderr, then the located error
            pixels = inp.read_image(0, 0, 0, 3, "float")  # R, G, B only: a file of many channels is not read whole
    finally:
        inp.close()
    if pixels is None:
        raise SceneError.at(where, f"cannot read environment image {path.name}", "bad-environment")
    img = np.asarray(pixels, np.float32).reshape(spec.height, spec.width, 3)
    if spec.width != 2 * spec.height:
        raise SceneError.at(where, f"environment image {path.name} is {spec.width}x{spec.height}: an equirectangular "
                                   "map is twice as wide as high", "bad-environment")
    if not np.all(np.isfinite(img)) or img.min() < 0:
        raise SceneError.at(where, f"environment image {path.name} has negative or non-finite pixels", "bad-environment")
    if img.max() > MAX_SCENE_VALUE:  # times an intensity of up to as much, it stays finite through the prefilter's sums
        raise SceneError.at(where, f"environment image {path.name} has pixels up to {float(img.max()):.3g}, beyond "
                                   f"{MAX_SCENE_VALUE:g}, the range a scene's numbers may take", "bad-environment")
    return img
