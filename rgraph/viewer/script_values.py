"""What each script action's value may be, checked when the script is loaded.

A script is input like a pipeline file: a malformed value (``zoom: abc``, ``orbit: [1]``, a display
setting that does not exist, ``sleep: 1e9``) is one located ``bad-script`` line before the first frame,
never an exception in the middle of a run nor a window that sleeps for a day. Values come back
normalised (floats, tuples), so the viewer applies them without converting again.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from ..core.errors import Loc, UsageError
from ..core.limits import MAX_EXPOSURE_STOPS, MAX_SCENE_VALUE
from ..gl.present import MODES as DISPLAY_MODES
from ..lang.expr import suggest

__all__ = ["check_value", "MAX_SLEEP_S", "DISPLAY_MODES"]

MAX_SLEEP_S = 60.0  # one sleep event: long enough for any file watcher, short enough to bound a run
FLY_KEYS = {"forward": "forward", "right": "right", "up": "up", "yaw": "dyaw_deg", "pitch": "dpitch_deg"}
LIGHT_KEYS = ("index", "position", "direction", "color", "intensity", "radius")
SELECT_KEYS = ("resource", "channel", "mode", "lo", "hi", "exposure")


class _Bad(Exception):
    """A value that does not fit its action; the message says what would."""


def _number(v: Any, what: str, lo: float = -MAX_SCENE_VALUE, hi: float = MAX_SCENE_VALUE) -> float:
    # an int is compared as it is (math.isfinite on one of 400 digits overflowed converting it to a float)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or (isinstance(v, float) and not math.isfinite(v)) \
            or not lo <= v <= hi:
        shown = f"{v!r:.40}" if not isinstance(v, int) else (str(v) if abs(v) < 10**30 else f"an integer of {len(str(abs(v)))} digits")
        raise _Bad(f"{what} must be a finite number in [{lo:g}, {hi:g}], got {shown}")
    return float(v)


def _integer(v: Any, what: str, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
        raise _Bad(f"{what} must be a whole number in [{lo}, {hi}], got {v!r}")
    return v


def _typed(kind: type, what: str) -> Callable[[Any], Any]:
    def check(v: Any) -> Any:
        if not isinstance(v, kind):
            raise _Bad(f"{what}, got {v!r}")
        return v
    return check


def _vector(v: Any, what: str, n: int, lo: float = -MAX_SCENE_VALUE) -> tuple[float, ...]:
    if not isinstance(v, (list, tuple)) or len(v) != n:
        raise _Bad(f"{what} must be a list of {n} numbers, got {v!r}")
    return tuple(_number(x, what, lo) for x in v)


def _mapping(v: Any, what: str, keys: tuple[str, ...] | dict[str, str]) -> dict[str, Any]:
    if not isinstance(v, dict):
        raise _Bad(f"{what} takes a mapping of {', '.join(keys)}, got {v!r}")
    unknown = [k for k in v if k not in keys]
    if unknown:
        raise _Bad(f"{what}: unknown key {unknown[0]!r} (known: {', '.join(keys)})")
    return dict(v)


def _fly(v: Any) -> dict[str, float]:
    return {FLY_KEYS[k]: _number(x, f"fly {k}") for k, x in _mapping(v, "fly", FLY_KEYS).items()}


def _light(v: Any) -> dict[str, Any]:
    fields = _mapping(v, "light", LIGHT_KEYS)
    out: dict[str, Any] = {}
    for k, x in fields.items():
        if k == "index":
            out[k] = _integer(x, "light index", 0, 1 << 16)
        elif k in ("position", "direction"):
            out[k] = _vector(x, f"light {k}", 3)
        elif k == "color":
            out[k] = _vector(x, "light color", 3, 0.0)
        else:
            out[k] = _number(x, f"light {k}", 0.0)
    if "direction" in out and not any(out["direction"]):
        raise _Bad("light direction must not be the zero vector")
    return out


def _select(v: Any) -> dict[str, Any]:
    if isinstance(v, str):
        return {"resource": v}
    spec = _mapping(v, "select", SELECT_KEYS)
    out: dict[str, Any] = {"resource": str(spec.pop("resource", "color"))}
    for k, x in spec.items():
        if k == "mode":
            x = "false" if x is False else x  # YAML reads the false-colour mode's name as a boolean
            if x not in DISPLAY_MODES:
                raise _Bad(f"select mode must be one of {', '.join(DISPLAY_MODES)}, got {x!r}")
            out[k] = x
        elif k == "channel":
            out[k] = _integer(x, "select channel (-1: all)", -1, 3)
        elif k == "exposure":
            out[k] = _number(x, "select exposure (stops)", -MAX_EXPOSURE_STOPS, MAX_EXPOSURE_STOPS)
        else:
            out[k] = _number(x, f"select {k}")
    return out


def _pair(action: str) -> Callable[[Any], tuple[float, ...]]:
    return lambda v: _vector(v, action, 2)


def _edit(v: Any) -> dict[str, Any]:
    spec = _mapping(v, "edit", ("file", "text", "replace", "append"))
    modes = [k for k in ("text", "replace", "append") if k in spec]
    if "file" not in spec or len(modes) != 1:
        raise _Bad("edit needs {file: PATH, text | replace: [old, new] | append: TEXT}")
    if "replace" in spec and not (isinstance(spec["replace"], list) and len(spec["replace"]) == 2):
        raise _Bad(f"edit replace must be [old, new], got {spec['replace']!r}")
    return spec


# a script's key names: the long ones the docs use, and the keys themselves (what the window sends)
KEY_NAMES = {"capture": "c", "reset": "r", "fly": "f", "ui": "tab", "quit": "escape", "print": "p"}
KEYS = {*KEY_NAMES.values(), *"wasdqe"}


def _key(v: Any) -> str:
    """A key press, as the key the window would send (``capture`` is ``c``)."""
    if isinstance(v, str) and (v in KEYS or v in KEY_NAMES):
        return KEY_NAMES.get(v, v)
    names = ", ".join([*KEY_NAMES, *sorted(KEYS)])
    raise _Bad(f"key must be one of {names}, got {v!r}{suggest(str(v), [*KEY_NAMES, *KEYS])}")


def _quit(v: Any) -> bool:
    if v is not True:  # `quit: false` quit all the same
        raise _Bad(f"quit takes true (leave the event out not to quit), got {v!r}")
    return True


_CHECKS: dict[str, Callable[[Any], Any]] = {
    "orbit": _pair("orbit [yaw, pitch]"),
    "pan": _pair("pan [dx, dy]"),
    "zoom": lambda v: _number(v, "zoom", 1e-6, 1e6),
    "fly": _fly,
    "set": _typed(dict, "set takes a mapping of param: value"),
    "light": _light,
    "edit": _edit,
    "select": _select,
    "key": lambda v: _key(v),
    "ui": _typed(bool, "ui must be true or false"),
    "sleep": lambda v: _number(v, "sleep (seconds)", 0.0, MAX_SLEEP_S),
    "quit": lambda v: _quit(v),
}


def check_value(action: str, value: Any, where: Loc) -> Any:
    """``value`` normalised for ``action``, or a located ``bad-script`` error saying what it should be."""
    check = _CHECKS.get(action)
    if check is None:
        return value  # paths (screenshot, capture, write_camera): resolved by the loader
    try:
        return check(value)
    except _Bad as exc:
        raise UsageError.at(where, str(exc), "bad-script") from None
