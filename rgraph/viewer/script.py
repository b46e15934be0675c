"""Recorded input for ``rgraph view --script``: timed events replayed without a person.

A script is YAML (a list of mappings) or JSON Lines (one mapping a line). Each event names the frame it
happens at — ``frame: N`` (0-based) or ``after: N`` frames after the previous event — and one action:

=====================================  ====================================================================
``orbit: [yaw, pitch]``                turn the eye around the target (degrees)
``pan: [dx, dy]``                      slide the view (fractions of the view height)
``zoom: f``                            scale the distance to the target (< 1 is closer)
``fly: {forward, right, up, yaw, pitch}``  fly-mode move (world units) and turn (degrees)
``set: {param: value, ...}``           change pipeline params, as the widgets do
``light: {index, position, direction, color, intensity, radius}``  edit a scene light
``edit: {file, text | replace: [old, new] | append}``  write a file on disk (the watcher picks it up)
``select: name`` or ``{resource, channel, mode, lo, hi, exposure}``  inspect a resource (``color``: the output)
``key: name``                          a key press: capture, reset, fly, ui, quit
``screenshot: PATH``                   write what the window shows (PNG)
``capture: PATH``                      write PATH.exr (colour + AOVs, as ``render``) and PATH.png
``write_camera: PATH``                 write the scene with the current camera (for ``rgraph render``)
``ui: true|false``                     show or hide the panels (the error overlay always shows)
``sleep: seconds``                     wait (wall time, at most 60 s; 300 s a script) before the frame
``quit: true``                         close the window
=====================================  ====================================================================

Relative paths are relative to the script's folder, and every path a script writes (``edit``,
``screenshot``, ``capture``, ``write_camera``) must lie inside that folder or one ``--allow-path`` names,
as ``extends`` and ``include`` must (``../outside`` or an absolute path elsewhere is a located
``path-escape`` error). Every value is checked when the script is loaded (``script_values``): a malformed
one is a located ``bad-script`` error before the first frame. What a script may do to the disk is
bounded too (``script_files``): files it edits are read and written only up to a size, written atomically,
and a script writes at most 64 MiB in all.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..core.errors import Loc, UsageError
from ..core.paths import inside
from ..lang.yaml_tree import YList, load_yaml
from .script_files import read_bounded
from .script_values import check_value

__all__ = ["ScriptEvent", "load_script", "ACTIONS", "Script", "MAX_SCRIPT_SLEEP_S"]

MAX_SCRIPT_SLEEP_S = 300.0  # all of a script's sleep events together (each is at most 60 s)

ACTIONS = ("orbit", "pan", "zoom", "fly", "set", "light", "edit", "select", "key", "screenshot", "capture",
           "write_camera", "ui", "sleep", "quit")
PATH_ACTIONS = ("screenshot", "capture", "write_camera")


@dataclass(frozen=True)
class ScriptEvent:
    frame: int
    action: str
    value: Any
    loc: Loc


def _confined(path: Path, roots: Sequence[Path], act: str, where: Loc) -> str:
    """``path`` if it resolves inside one of ``roots`` (the script's folder, the allowed ones)."""
    if not inside(path, roots):
        raise UsageError.at(where, f"{act} writes {path}, outside the script's folder; a script writes only there "
                            "(or where `rgraph --allow-path DIR view ...` allows)", "path-escape")
    return str(path)


def _event(raw: Any, prev: int, where: Loc, base: Path, roots: Sequence[Path]) -> ScriptEvent:
    if not isinstance(raw, dict):
        raise UsageError.at(where, f"a script event must be a mapping, got {type(raw).__name__}", "bad-script")
    if "frame" in raw and "after" in raw:
        raise UsageError.at(where, "an event has frame: N or after: N, not both", "bad-script")
    for key in ("frame", "after"):
        if key in raw and (isinstance(raw[key], bool) or not isinstance(raw[key], int) or raw[key] < 0):
            raise UsageError.at(where, f"{key} must be a whole number >= 0, got {raw[key]!r}", "bad-script")
    frame = raw["frame"] if "frame" in raw else prev + raw.get("after", 1)
    acts = [k for k in raw if k not in ("frame", "after")]
    if len(acts) != 1 or acts[0] not in ACTIONS:
        raise UsageError.at(where, f"a script event needs exactly one action of {', '.join(ACTIONS)}; got {acts}", "bad-script")
    if not isinstance(frame, int) or frame < 0 or frame < prev:
        raise UsageError.at(where, f"event frames must be integers >= 0 in order, got {frame!r}", "bad-script")
    act = acts[0]
    value = raw[act]
    if act in PATH_ACTIONS:
        if not isinstance(value, str) or not value:
            raise UsageError.at(where, f"{act} needs a file path, got {value!r}", "bad-script")
        value = _confined(base / value, roots, act, where)
    else:
        value = check_value(act, value, where)
    if act == "edit":
        value = {**value, "file": _confined(base / str(value["file"]), roots, act, where)}
    return ScriptEvent(frame, act, value, where)


class Script:
    """Events by frame; :meth:`due` hands out those of one frame."""

    def __init__(self, events: list[ScriptEvent]) -> None:
        self.events = events
        self._next = 0

    def due(self, frame: int) -> list[ScriptEvent]:
        out = []
        while self._next < len(self.events) and self.events[self._next].frame <= frame:
            out.append(self.events[self._next])
            self._next += 1
        return out

    @property
    def last_frame(self) -> int:
        return self.events[-1].frame if self.events else 0


def load_script(path: str | Path, allow_paths: Sequence[str | Path] = ()) -> Script:
    """A script file's events, every value checked: YAML through the bounded, located loader pipelines use
    (each event located at its line), JSON Lines a line each; either at most MAX_FILE_BYTES. The paths it
    writes stay inside its folder and ``allow_paths``."""
    p = Path(path)
    roots = [p.parent.resolve(), *(Path(a).resolve() for a in allow_paths)]
    if p.suffix in (".jsonl", ".ndjson"):
        rows = _json_lines(p)
    else:
        data = load_yaml(p)
        if not isinstance(data, YList):
            raise UsageError.at(getattr(data, "loc", Loc(str(p), 1, 1)), "a script is a list of events", "bad-script")
        rows = [(ev, data.item_locs[i]) for i, ev in enumerate(data)]
    events: list[ScriptEvent] = []
    slept = 0.0
    for i, (raw, loc) in enumerate(rows):
        try:
            events.append(_event(raw, events[-1].frame if events else 0, loc, p.parent, roots))
        except (TypeError, ValueError):
            raise UsageError.at(loc, f"event {i + 1}: malformed", "bad-script") from None
        if events[-1].action == "sleep":
            slept += float(events[-1].value)
            if slept > MAX_SCRIPT_SLEEP_S:
                raise UsageError.at(loc, f"the script's sleeps add up to more than {MAX_SCRIPT_SLEEP_S:g} s, the most "
                                    "one run waits", "bad-script")
    return Script(events)


def _json_lines(p: Path) -> list[tuple[Any, Loc]]:
    text = read_bounded(p, Loc(str(p), 1, 1), "script")  # a regular file of at most 4 MiB (not a FIFO, not /dev/zero)
    rows: list[tuple[Any, Loc]] = []
    for i, line in enumerate(text.splitlines(), start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            try:
                rows.append((json.loads(line), Loc(str(p), i, 1)))
            except (ValueError, RecursionError) as exc:  # (JSONDecodeError; an integer of over 4,300 digits)
                col = getattr(exc, "colno", 1)
                what = getattr(exc, "msg", "nested too deep" if isinstance(exc, RecursionError) else "a number of too many digits")
                raise UsageError.at(Loc(str(p), i, col), f"bad JSON: {what}",
                                    "bad-script") from None
    return rows
