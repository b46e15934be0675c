"""Device profiles: which value of a pipeline's tunable params (``tune: true``: a compute or a fragment
resolve, a visibility or a raster G-buffer) is faster on one device, as ``rgraph tune`` measured it.

The same pipeline wants different passes on different devices: on a datacenter GPU anything through the
raster back-end costs 10-70x what compute costs for the same bytes, on llvmpipe it is the other way
round. So the choice is data measured once per device (its renderer and version strings) and kept in the
user cache folder (``device_profiles.json``); the compiler reads it, and ``plan`` says what it chose and
why. A profile that cannot be read is ignored (``rgraph tune`` writes a new one), never half-trusted.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .paths import cache_root

__all__ = ["Measurement", "TunedChoice", "DeviceProfile", "profile_path", "load_profile", "store_measurement"]

PROFILE_FILE = "device_profiles.json"
_MAX_PROFILE_BYTES = 4 << 20  # a profile is a few KiB; anything larger is not one of ours


def profile_path() -> Path:
    return cache_root() / PROFILE_FILE


@dataclass(frozen=True)
class Measurement:
    """One param's values timed on one device: frame GPU ms (median) by value, when, at what size, on what."""

    timings: dict[str, float]
    date: str
    size: tuple[int, int]
    scene: str

    def fastest(self) -> str:
        return min(self.timings, key=lambda v: self.timings[v])

    def describe(self) -> str:
        best = self.fastest()
        others = ", ".join(f"{v} {t:.3f} ms" for v, t in self.timings.items() if v != best)
        return (f"faster on this device ({best} {self.timings[best]:.3f} ms vs {others}; measured {self.date[:10]} "
                f"at {self.size[0]}x{self.size[1]} on {self.scene})")


@dataclass(frozen=True)
class TunedChoice:
    """What the compiler chose for a tunable param, and why (``plan`` prints it)."""

    param: str
    value: Any
    reason: str
    from_profile: bool = False


class DeviceProfile:
    """One device's measurements: pipeline name -> param -> :class:`Measurement`."""

    def __init__(self, device: str, entries: dict[str, dict[str, Measurement]]) -> None:
        self.device, self.entries = device, entries

    def measurement(self, pipeline: str, param: str) -> Measurement | None:
        return self.entries.get(pipeline, {}).get(param)


def _read_all(path: Path) -> dict[str, Any]:
    """Every device's raw entries, or nothing when the file is absent, too large or not a profile."""
    try:
        if path.stat().st_size > _MAX_PROFILE_BYTES:
            return {}
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, UnicodeDecodeError):
        return {}
    return data if isinstance(data, dict) and data.get("format") == "rgraph-device-profiles-1" else {}


def _measurement(raw: Any) -> Measurement | None:
    try:
        timings = {str(k): float(v) for k, v in raw["timings"].items()}
        size = (int(raw["size"][0]), int(raw["size"][1]))
        if len(timings) < 2 or not all(t == t and t >= 0.0 for t in timings.values()):
            return None
        return Measurement(timings, str(raw["date"]), size, str(raw["scene"]))
    except (KeyError, TypeError, ValueError, AttributeError, IndexError):
        return None


def load_profile(device: str, path: Path | None = None) -> DeviceProfile | None:
    """``device``'s profile, or None where none was measured (or the file is not a readable profile);
    an entry that does not parse is left out."""
    raw = _read_all(path or profile_path()).get("devices", {}).get(device)
    if not isinstance(raw, dict):
        return None
    entries: dict[str, dict[str, Measurement]] = {}
    for pipeline, params in raw.items():
        if isinstance(params, dict):
            parsed = {str(p): m for p, v in params.items() if (m := _measurement(v)) is not None}
            if parsed:
                entries[str(pipeline)] = parsed
    return DeviceProfile(device, entries)


def store_measurement(device: str, pipeline: str, param: str, m: Measurement, path: Path | None = None) -> Path:
    """``m`` into the profile file (written whole, atomically; an unreadable file is replaced)."""
    from .atomic import atomic_path

    target = path or profile_path()
    data = _read_all(target) or {"format": "rgraph-device-profiles-1", "devices": {}}
    devices = data.setdefault("devices", {})
    entry = {"timings": m.timings, "date": m.date, "size": list(m.size), "scene": m.scene}
    devices.setdefault(device, {}).setdefault(pipeline, {})[param] = entry
    target.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(target) as tmp:
        tmp.write_text(json.dumps(data, indent=1, sort_keys=True), encoding="utf-8")
    return target
