"""The viewer's main loop: input and script events, file polling, the UI, the pipeline, presentation.

One frame: apply due script events and held fly keys, poll the watched files, build the UI (CPU), write
the Frame block if the camera moved, run the executor, draw the selected resource and the UI, swap, and
read the pass timers. The viewer's own CPU time (everything but running the pipeline, drawing and the
swap, and any recompile a change set off) is measured each frame; ``--report`` writes those numbers.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..core.atomic import atomic_path, check_writable
from ..core.errors import Diagnostic, Loc, RGraphError, UsageError
from ..gl.context import live_object_count
from ..gl.window import ViewerWindow
from ..lang.expr import suggest
from .camera import camera_mapping, write_scene_with_camera
from .inspector import OUTPUT, Inspector
from .script import Script, ScriptEvent, load_script
from .session import LiveSession
from .ui import ViewerUI

__all__ = ["ViewerApp"]

_CAMERA_ACTIONS = ("orbit", "pan", "zoom", "fly")


def _stats(values: Sequence[float]) -> dict[str, float]:
    if not values:
        return {}
    a = np.asarray(values) * 1e3
    return {"median_ms": round(float(np.median(a)), 4), "p95_ms": round(float(np.percentile(a, 95)), 4),
            "max_ms": round(float(a.max()), 4), "n": len(a)}


PANELS_MIN_SIZE = (640, 360)


class ViewerApp:
    """``rgraph view``: a window running a :class:`LiveSession`, driven by a person or a script."""

    def __init__(self, pipeline: str, scene: str, size: tuple[int, int], *, overrides: Sequence[str] = (),
                 aovs: Sequence[str] | str = (), allow_paths: Sequence[str] = (), script: Script | None = None,
                 frames: int | None = None, screenshot: str | None = None, vsync: bool = False,
                 offscreen: bool = False) -> None:
        self.size = size
        self.window = ViewerWindow(size, f"rgraph view — {pipeline} / {scene}", self, vsync=vsync, offscreen=offscreen)
        try:
            self.session = LiveSession(pipeline, scene, size, overrides, aovs, ctx=self.window.ctx, allow_paths=allow_paths)
        except BaseException:
            self.window.close()
            raise
        self.inspector = Inspector()
        self.inspector.reset(self.session.plan)
        self.session.on_rebuild = lambda: self.inspector.reset(self.session.plan)
        self.ui = ViewerUI(self)
        self.script, self.frames, self.screenshot = script or Script([]), frames, screenshot
        # the panels are up to 250 px a side and the whole height: on a window smaller than this they would
        # cover the image, so they start hidden there (Tab shows them)
        self.show_ui = size[0] >= PANELS_MIN_SIZE[0] and size[1] >= PANELS_MIN_SIZE[1]
        self.fly, self.quit = False, False
        self.fps = 0.0
        self.held: set[str] = set()
        self.captures = 0
        self._hover: tuple[int, int] | None = None
        self._probed_at = 0.0
        self._input_at: float | None = None  # when the first input not yet on screen arrived
        self.log: list[dict[str, Any]] = []
        self.times: dict[str, list[float]] = {"frame": [], "overhead": [], "latency": [], "poll": [], "ui": [], "overhead_cpu": []}

    # ---------------------------------------------------------------- input (InputHandler)

    def _mark_input(self) -> None:
        if self._input_at is None:
            self._input_at = time.perf_counter()

    def key(self, name: str, pressed: bool) -> None:
        if name in "wasdqe" and len(name) == 1:
            (self.held.add if pressed else self.held.discard)(name)
            return
        if not pressed:
            return
        actions: dict[str, Callable[[], Any]] = {"c": self.capture, "r": self.session.camera.reset, "p": self.print_camera,
                   "escape": self._quit, "f": self._toggle_fly, "tab": self._toggle_ui}
        if name in actions:
            self._mark_input()
            actions[name]()

    def _quit(self) -> None:
        self.quit = True

    def _toggle_fly(self) -> None:
        self.fly = not self.fly

    def _toggle_ui(self) -> None:
        self.show_ui = not self.show_ui

    def drag(self, dx: float, dy: float, button: str) -> None:
        cam = self.session.camera
        self._mark_input()
        if button == "left" and self.fly:
            cam.fly(dyaw_deg=-dx * 0.2, dpitch_deg=dy * 0.2)
        elif button == "left":
            cam.orbit(dx * 0.4, dy * 0.4)
        elif button in ("right", "middle"):
            cam.pan(-dx / self.size[1], dy / self.size[1])

    def scroll(self, dy: float) -> None:
        self._mark_input()
        self.session.camera.zoom(0.9 ** dy)

    def hover(self, x: int, y: int) -> None:
        self._hover = (x, y)

    def _fly_step(self, dt: float) -> None:
        if not self.held:
            return
        h = self.held
        step = self.session.camera.distance * 0.8 * min(dt, 0.1)
        self._mark_input()
        self.session.camera.fly(forward=step * (("w" in h) - ("s" in h)), right=step * (("d" in h) - ("a" in h)),
                                up=step * (("e" in h) - ("q" in h)))

    # ---------------------------------------------------------------- actions

    def set_params(self, values: dict[str, Any]) -> bool:
        self._mark_input()
        return self.session.set_params(values)

    def select(self, name: str) -> None:
        s = self.session
        tex = s.plan.color_output if name == OUTPUT else {a.name: a.texture for a in s.plan.aovs}.get(name, name)
        values = s.ex.read_texture(tex) if tex in s.ex.textures and name != OUTPUT else None
        self.inspector.select(s.plan, name, values)

    def capture(self, stem: str | None = None) -> list[Path]:
        self.captures += 1
        return self.session.capture(stem or f"rgraph-view-{self.captures:03d}")

    def print_camera(self) -> None:
        sys.stdout.write(yaml.safe_dump({"camera": camera_mapping(self.session.camera.camera())},
                                        default_flow_style=None, sort_keys=False))
        sys.stdout.flush()

    def _apply(self, ev: ScriptEvent, pending: list[ScriptEvent]) -> None:
        v, cam = ev.value, self.session.camera
        self.session.last_change = ""  # what this event did, not an earlier one's
        if ev.action in _CAMERA_ACTIONS:
            self._mark_input()
            if ev.action == "fly":
                cam.fly(**v)
            elif ev.action == "zoom":
                cam.zoom(v)
            else:
                getattr(cam, ev.action)(*v)
        elif ev.action == "set":
            if not self.set_params(dict(v)):  # a param error is the script's: at its event, not at --set
                self.session.errors = [dataclasses.replace(d, loc=ev.loc) if d.loc.file == "--set" else d
                                       for d in self.session.errors]
        elif ev.action == "light":
            self._mark_input()
            fields = dict(v)
            self.session.edit_light(int(fields.pop("index", 0)), fields, ev.loc)
        elif ev.action == "edit":
            self.session.edit_file(v, ev.loc)
        elif ev.action == "select":
            self._select_event(v, ev.loc)
        elif ev.action == "key":
            self.key(str(v), True)
            self.key(str(v), False)
        elif ev.action in ("screenshot", "capture"):
            pending.append(ev)
            return  # logged when written
        elif ev.action == "write_camera":
            failed = self._write_at_event(ev, lambda: write_scene_with_camera(
                self.session.scene_src, cam.camera(), v, self.session.edited_lights(), self.session.writes, ev.loc))
            self.log.append({"frame": ev.frame, "action": ev.action, "result": "failed" if failed else "written",
                             "errors": [d.text() for d in [*self.session.errors, *failed]]})
            return
        elif ev.action == "ui":
            self.show_ui = bool(v)
        elif ev.action == "sleep":
            time.sleep(v)
        elif ev.action == "quit":
            self.quit = True
        self.log.append({"frame": ev.frame, "action": ev.action, "result": self.session.last_change or "applied",
                         "errors": [d.text() for d in self.session.errors]})

    def _select_event(self, v: dict[str, Any], loc: Loc) -> None:
        """A script's ``select``: its values were checked when it was loaded, but which resources exist
        depends on the plan running now: an unknown name is a failed change located at the event."""
        spec = dict(v)
        name = str(spec.pop("resource", OUTPUT))

        def apply() -> None:
            plan = self.session.plan
            known = [OUTPUT, *self.inspector.textures(plan), *(a.name for a in plan.aovs if a.constant is None)]
            if name not in known:
                raise UsageError.at(loc, f"select: {name!r} is not a texture or AOV of this plan{suggest(name, known)}",
                                    "bad-script")
            self.select(name)
            for k, x in spec.items():
                setattr(self.inspector.display, k, x)
            self.session.last_change = "selected"

        self.session.attempt(apply)

    # ---------------------------------------------------------------- frames

    def run(self) -> dict[str, Any]:
        i = 0
        self._t_prev = time.perf_counter()
        try:
            while not self.window.closing and (self.frames is None or i < self.frames):
                self._frame(i)
                i += 1
                if self.quit:
                    break
        finally:
            report = self._finish(i)
        return report

    def _frame(self, i: int) -> None:
        t0, c0 = time.perf_counter(), time.thread_time()
        dt, self._t_prev = t0 - self._t_prev, t0
        if i:
            self.times["frame"].append(dt)
            self.fps = 0.9 * self.fps + 0.1 / max(dt, 1e-6) if self.fps else 1.0 / max(dt, 1e-6)
        pending: list[ScriptEvent] = []
        changes = self.session.counts["rebuilds"] + self.session.counts["failures"]
        due = self.script.due(i)
        for ev in due:
            self._apply(ev, pending)
        self._fly_step(dt)
        t1, c1 = time.perf_counter(), time.thread_time()
        reloaded = self.session.poll_files(t1)
        if reloaded:  # a file edit's outcome (a script's or a person's), known only once the watcher saw it
            self.log.append({"frame": i, "action": "reload", "files": sorted(reloaded), "result": self.session.last_change,
                             "errors": [d.text() for d in self.session.errors]})
        t2, c2 = time.perf_counter(), time.thread_time()
        self.window.begin_ui(dt)
        self.ui.build(self.show_ui)
        self.window.end_ui()
        self.session.update_frame_block()
        t3, c3 = time.perf_counter(), time.thread_time()
        self._draw()
        last = self.quit or (self.frames is not None and i == self.frames - 1)
        if last and self.screenshot:
            pending.append(ScriptEvent(i, "screenshot", self.screenshot, Loc("--screenshot")))
        for ev in pending:
            self._output(ev)
        self.window.swap()
        t4, c4 = time.perf_counter(), time.thread_time()
        self._after_swap(t4)
        t5, c5 = time.perf_counter(), time.thread_time()
        busy = self.session.counts["rebuilds"] + self.session.counts["failures"] != changes or due
        if not busy:  # a scripted event (a recompile, a file written, a sleep) or a reload is not per-frame overhead
            self.times["overhead"].append((t1 - t0) + (t3 - t2) + (t5 - t4))
            self.times["overhead_cpu"].append((c1 - c0) + (c3 - c2) + (c5 - c4))  # this thread's CPU time only
            self.times["poll"].append(t2 - t1)
            self.times["ui"].append(t3 - t2)

    def _draw(self) -> None:
        s, ins = self.session, self.inspector
        s.ex.run_frame()
        s.counts["frames"] += 1
        name = ins.texture_name(s.plan)
        if name not in s.ex.textures:
            self.inspector.selected, name = OUTPUT, s.plan.color_output
        self.window.presenter.draw(s.ex.textures[name], s.plan.resources[name].texture_format, ins.display,
                                   (0, 0, *self.size))
        if self.show_ui or s.errors:
            self.window.draw_ui()

    def _after_swap(self, now: float) -> None:
        s = self.session
        if self._input_at is not None:
            self.window.ctx.finish()  # on screen: the input-to-display time ends here
            self.times["latency"].append(time.perf_counter() - self._input_at)
            self._input_at = None
        s.ex.timings_into(self.inspector.ring.row())
        if self._hover is not None and self.show_ui and now - self._probed_at > 0.25:
            self._probe(*self._hover)
            self._probed_at = now

    def _probe(self, x: int, y: int) -> None:
        s, ins = self.session, self.inspector
        name = ins.texture_name(s.plan)
        data = s.ex.read_texture(name)
        h, w = data.shape[:2]
        px, py = min(w - 1, max(0, x * w // self.size[0])), min(h - 1, max(0, y * h // self.size[1]))
        ins.probe, ins.probe_value = (px, py), [float(v) for v in data[py, px]]

    def _output(self, ev: ScriptEvent) -> None:
        """A screenshot or capture; one that cannot be written is a failed change at its event (the run goes
        on), as a failed edit is."""
        s = self.session
        paths: list[str] = []

        def write() -> None:
            if ev.action == "capture":
                paths.extend(str(p) for p in self.capture(str(ev.value)))
            else:
                from ..images.display import write_png

                write_png(str(ev.value), self.window.presenter.read_screen(self.size))
                paths.append(str(ev.value))

        failed = self._write_at_event(ev, write)
        self.log.append({"frame": ev.frame, "action": ev.action, "result": "failed" if failed else "written",
                         "paths": paths, "errors": [d.text() for d in [*s.errors, *failed]],
                         "selected": self.inspector.selected, "rebuilds": s.counts["rebuilds"]})

    def _write_at_event(self, ev: ScriptEvent, fn: Callable[[], Any]) -> list[Diagnostic]:
        """Run an output of the script (``fn``); what it could not write, located at its event and counted
        as a failed change (the run goes on). The overlay's errors (a broken shader's) are left as they are."""
        try:
            fn()
            return []
        except RGraphError as exc:
            why = exc.diagnostics[0].message if exc.diagnostics else str(exc)
        except OSError as exc:
            why = exc.strerror or str(exc)
        self.session.counts["failures"] += 1
        return [Diagnostic(ev.loc, "error", f"{ev.action} {ev.value}: {why}", "bad-script")]

    def _finish(self, frames: int) -> dict[str, Any]:
        s = self.session
        counts = dict(s.counts)
        s.close()
        self.window.close()
        after_close = live_object_count()  # executors' and the presenter's GL objects still alive
        return {"frames": frames, "size": list(self.size), "counts": counts,
                "frame": _stats(self.times["frame"]), "overhead": _stats(self.times["overhead"]),
                "overhead_cpu": _stats(self.times["overhead_cpu"]),
                "poll": _stats(self.times["poll"]), "ui_build": _stats(self.times["ui"]),
                "latency": _stats(self.times["latency"]),
                "fps": round(1e3 / _stats(self.times["frame"])["median_ms"], 2) if self.times["frame"] else None,
                "watched_files": len(s.watcher.files), "live_objects_after_close": after_close,
                "events": self.log}


def write_report(report: dict[str, Any], path: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")


def view_command(pipeline: str, scene: str, size: tuple[int, int], overrides: Sequence[str], aovs: Sequence[str] | str,
                 allow_paths: Sequence[str], frames: int | None, script: str | None, screenshot: str | None,
                 report: str | None, vsync: bool, offscreen: bool = False) -> str:
    """``rgraph view``: run the window until it closes (or the frames or script end); the summary line."""
    if offscreen and frames is None:
        raise UsageError.at(Loc("--offscreen", 1, 1), "an off-screen viewer has no window to close: give --frames N",
                            "bad-option")
    if not offscreen and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise UsageError.at(Loc("view", 1, 1), "rgraph view needs a display: none is set (DISPLAY); "
                            "`xvfb-run -a rgraph view ...` gives a virtual one", "no-display")
    if report:
        check_writable(report, "--report")  # before the run, not after it
    events = load_script(script, allow_paths) if script else None
    late = [e for e in (events.events if events else []) if frames is not None and e.frame >= frames]
    if late and frames is not None:  # it would never happen: said before the run, not dropped without a word
        raise UsageError.at(late[0].loc, f"this event is at frame {late[0].frame}, but the run has {frames} frames "
                            f"(0..{frames - 1}): raise --frames or move the event", "bad-script")
    app = ViewerApp(pipeline, scene, size, overrides=overrides, aovs=aovs, allow_paths=allow_paths,
                    script=events, frames=frames, screenshot=screenshot, vsync=vsync, offscreen=offscreen)
    result = app.run()
    if report:
        write_report(result, report)
    o, c = result["overhead_cpu"], result["counts"]
    fps = "—" if result["fps"] is None else result["fps"]  # no frame timed (a script that quit at frame 0)
    over = f"{o['median_ms']:.3f}" if "median_ms" in o else "—"
    return (f"{result['frames']} frames, {fps} fps; viewer overhead {over} ms CPU a frame (median); {c['rebuilds']} rebuilds, "
            f"{c['uniform_updates']} uniform updates, {c['failures']} failed changes")
