"""Once-pass results kept across processes: what ``once: true`` passes computed, read back after the
first frame and stored under the plan's ``once_key`` and the device, so the next process with the same
key on the same device uploads them instead of computing them again.

An entry is one ``.npz`` file in the user cache folder (``platformdirs``; ``RGRAPH_CACHE_DIR`` overrides
it): the resources' contents, and a manifest with the key, the device, rgraph's version and a SHA-256
of the contents. An entry whose manifest or checksum does not match — corrupt, truncated, another
key's, another device's — is ignored (and written anew once the passes have run): it is never trusted.
Writes are atomic (a temporary file renamed into place), so a concurrent reader sees a whole entry or
none.
"""

from __future__ import annotations

import ctypes
import hashlib
import io
import json
import os
import re
import zipfile
from pathlib import Path
from typing import Any

import numpy as np

from ..compiler.plan import Plan, PlannedResource
from ..core.atomic import atomic_path
from ..core.errors import RGraphError
from ..core.formats import FORMATS
from ..core.paths import cache_root
from ..core.version import package_version
from .readback import GL_FLOAT, GL_FORMATS_BY_COMPONENTS

__all__ = ["OnceCache", "cache_dir", "device_name", "once_outputs", "read_once_outputs", "upload_once_outputs"]

FORMAT = 1  # of an entry; a change makes every older entry foreign
_ENTRY = re.compile(r"[0-9a-f]{64}-[0-9a-f]{16}\.npz")


def cache_dir() -> Path:
    """Where entries live: ``$RGRAPH_CACHE_DIR``, else the user cache folder's ``rgraph/once``."""
    return cache_root() if os.environ.get("RGRAPH_CACHE_DIR") else cache_root() / "once"


def device_name(ctx: Any) -> str:
    """What identifies a device's results: its renderer and version strings."""
    return f"{ctx.info.get('GL_RENDERER', '?')} | {ctx.info.get('GL_VERSION', '?')}"


def _digest(arrays: dict[str, np.ndarray]) -> str:
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"{name}:{a.dtype.str}:{a.shape}".encode())
        h.update(a.tobytes())
    return h.hexdigest()


class OnceCache:
    """The entries of one cache folder (``rgraph cache info``/``clear`` read and empty it)."""

    def __init__(self, directory: Path | None = None) -> None:
        self.directory = directory if directory is not None else cache_dir()

    def path(self, plan: Plan, device: str) -> Path:
        assert plan.once_key is not None
        dev = hashlib.sha256(device.encode()).hexdigest()[:16]
        return self.directory / plan.once_key[:2] / f"{plan.once_key}-{dev}.npz"

    def load(self, plan: Plan, device: str) -> dict[str, np.ndarray] | None:
        """The stored contents for this plan's once-passes on ``device``, or None (missing, or not to be
        trusted: its manifest or checksum disagrees)."""
        try:
            with np.load(self.path(plan, device), allow_pickle=False) as z:
                arrays = {n: z[n] for n in z.files}
            meta = json.loads(bytes(arrays.pop("__meta__")).decode())
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, UnicodeDecodeError):
            return None
        want = {"format": FORMAT, "key": plan.once_key, "device": device, "version": package_version()}
        if any(meta.get(k) != v for k, v in want.items()) or meta.get("sha256") != _digest(arrays):
            return None
        return arrays

    def store(self, plan: Plan, device: str, arrays: dict[str, np.ndarray]) -> Path | None:
        meta = {"format": FORMAT, "key": plan.once_key, "device": device, "version": package_version(),
                "sha256": _digest(arrays), "pipeline": plan.name}
        buf = io.BytesIO()
        contents: dict[str, Any] = {"__meta__": np.frombuffer(json.dumps(meta).encode(), np.uint8), **arrays}
        np.savez(buf, **contents)
        path = self.path(plan, device)
        try:  # a cache that cannot be written (a read-only home, a full disk) costs the next run time, no more
            path.parent.mkdir(parents=True, exist_ok=True)
            with atomic_path(path) as tmp:
                tmp.write_bytes(buf.getvalue())
        except (OSError, RGraphError):
            return None
        return path

    def entries(self) -> list[tuple[Path, int]]:
        """Every entry file (named as :meth:`path` names them: nothing else in the folder) and its size."""
        if not self.directory.is_dir():
            return []
        return sorted((p, p.stat().st_size) for p in self.directory.glob("??/*.npz") if _ENTRY.fullmatch(p.name))

    def devices_for(self, key: str) -> list[str]:
        """The devices an entry of ``key`` was stored for (read from their manifests, for ``plan``)."""
        out = []
        for p in self.directory.glob(f"{key[:2]}/{key}-*.npz") if self.directory.is_dir() else []:
            try:
                with np.load(p, allow_pickle=False) as z:
                    out.append(str(json.loads(bytes(z["__meta__"]).decode()).get("device", "?")))
            except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, UnicodeDecodeError):
                continue
        return out

    def clear(self) -> int:
        """Remove every entry (its files alone: a folder set by mistake to one holding other files keeps them);
        the number removed."""
        entries = self.entries()
        for p, _ in entries:
            p.unlink(missing_ok=True)
            try:
                p.parent.rmdir()  # its two-letter folder, once empty
            except OSError:
                pass
        return len(entries)


def once_outputs(plan: Plan) -> list[str]:
    """The resources the plan's once-passes write: what an entry holds."""
    return sorted({r for p in plan.passes if p.once for r in p.writes()})




def _level_bytes(r: PlannedResource, m: int) -> int:
    """A level's bytes as the cache keeps it: every layer (six faces, a 3D texture's slices), float32
    components for a shaped texture (read and written through OpenGL's conversion), the format's own
    bytes for a plain 2D one."""
    w, h = r.level_size(m)
    if r.dimension == "2d":
        return w * h * FORMATS[r.texture_format].bytes_per_texel
    return w * h * r.level_layers(m) * FORMATS[r.texture_format].components * 4


def _shaped_io(gl: Any) -> Any:
    u, i = ctypes.c_uint, ctypes.c_int
    gl.glGetTextureImage.argtypes = [u, i, u, u, i, ctypes.c_void_p]
    gl.glGetTextureSubImage.argtypes = [u, i, i, i, i, i, i, i, u, u, i, ctypes.c_void_p]
    gl.glTextureSubImage3D.argtypes = [u, i, i, i, i, i, i, i, u, u, ctypes.c_void_p]
    return gl


def _read_level(gl: Any, tex: Any, r: PlannedResource, m: int) -> np.ndarray:
    if r.dimension == "2d":
        return np.frombuffer(tex.read(level=m), np.uint8)
    out = np.empty(_level_bytes(r, m), np.uint8)
    fmt = GL_FORMATS_BY_COMPONENTS[FORMATS[r.texture_format].components]
    w, h = r.level_size(m)
    layers = r.level_layers(m)
    step = out.nbytes // max(1, layers)
    io = _shaped_io(gl)
    # a layer (a cube's face) at a time, each read bounded by its own size: one read of a whole mutable cube
    # map (moderngl makes its faces with glTexImage2D) crashed the NVIDIA driver
    for layer in range(layers):
        view = out[layer * step:(layer + 1) * step]
        io.glGetTextureSubImage(tex.glo, m, 0, 0, layer, w, h, 1, fmt, GL_FLOAT, view.nbytes, view.ctypes.data)
    return out


def _write_level(gl: Any, tex: Any, r: PlannedResource, m: int, data: np.ndarray) -> None:
    if r.dimension == "2d":
        tex.write(data.tobytes(), level=m)
        return
    w, h = r.level_size(m)
    buf = np.ascontiguousarray(data)
    layers = r.level_layers(m)
    step = buf.nbytes // max(1, layers)
    for layer in range(layers):  # a layer (a face) at a time, as it is read
        view = buf[layer * step:(layer + 1) * step]
        _shaped_io(gl).glTextureSubImage3D(tex.glo, m, 0, 0, layer, w, h, 1,
                                           GL_FORMATS_BY_COMPONENTS[FORMATS[r.texture_format].components], GL_FLOAT,
                                           view.ctypes.data)


def read_once_outputs(plan: Plan, textures: dict[str, Any], buffers: dict[str, Any], gl: Any) -> dict[str, np.ndarray]:
    """Every level of every once-written texture and every once-written buffer, as bytes (after the frame
    that computed them)."""
    out: dict[str, np.ndarray] = {}
    for name in once_outputs(plan):
        r = plan.resources[name]
        if r.kind == "texture":
            for m in range(r.mips):
                out[f"{name}/{m}"] = _read_level(gl, textures[name], r, m)
        else:
            out[name] = np.frombuffer(buffers[name].read(), np.uint8)
    return out


def upload_once_outputs(plan: Plan, textures: dict[str, Any], buffers: dict[str, Any], arrays: dict[str, np.ndarray],
                        gl: Any) -> bool:
    """Write a loaded entry's contents into the resources; False (nothing written) when its shapes are not
    the plan's (an entry the checksum vouches for but this plan cannot take)."""
    want: dict[str, int] = {}
    for name in once_outputs(plan):
        r = plan.resources[name]
        if r.kind == "texture":
            for m in range(r.mips):
                want[f"{name}/{m}"] = _level_bytes(r, m)
        else:
            want[name] = r.nbytes
    if {k: int(a.size) for k, a in arrays.items()} != want:
        return False
    for key, data in arrays.items():
        name, _, level = key.partition("/")
        if level:
            _write_level(gl, textures[name], plan.resources[name], int(level), data)
        else:
            buffers[name].write(data.tobytes())
    return True
