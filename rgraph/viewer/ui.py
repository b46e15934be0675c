"""The viewer's panels, in Dear ImGui (imgui-bundle): params, camera and lights, the inspector, and the
error overlay. Building them is CPU work only; :mod:`rgraph.gl.window` draws them."""

from __future__ import annotations

import math
from typing import Any

from imgui_bundle import imgui

from .inspector import OUTPUT
from .widgets import Widget, coerce_widget_value, widgets_of

__all__ = ["ViewerUI"]

_RED = imgui.ImVec4(1.0, 0.35, 0.3, 1.0)
_DIM = imgui.ImVec4(0.7, 0.7, 0.7, 1.0)
_MODES = ["tonemap", "range", "false", "ids"]
_CHANNELS = ["all", "r", "g", "b", "a"]


def _mib(n: int) -> str:
    return f"{n / 2**20:.1f} MiB"


class ViewerUI:
    """Builds the panels each frame from the app's state and applies what the user changes."""

    def __init__(self, app: Any) -> None:  # a rgraph.viewer.app.ViewerApp (which imports this module)
        self.app = app
        self.widgets: list[Widget] = widgets_of(app.session.lp)
        self._lp = app.session.lp

    def build(self, show_panels: bool) -> None:
        s = self.app.session
        if s.lp is not self._lp:  # reloaded: the params may have changed
            self.widgets, self._lp = widgets_of(s.lp), s.lp
        if show_panels:
            self._left_panel()
            self._inspector_panel()
        if s.errors:
            self._error_overlay()

    # -------------------------------------------------------------- params

    def _left_panel(self) -> None:
        w, h = self.app.size
        imgui.set_next_window_pos(imgui.ImVec2(4, 4), imgui.Cond_.first_use_ever)
        imgui.set_next_window_size(imgui.ImVec2(min(250, w // 2 - 8), h - 8), imgui.Cond_.first_use_ever)
        imgui.set_next_window_bg_alpha(0.6)
        imgui.begin("rgraph view")
        imgui.push_item_width(90)
        s = self.app.session
        imgui.text(f"{s.plan.name}  {s.plan.size[0]}x{s.plan.size[1]}  {self.app.fps:.1f} fps")
        if imgui.collapsing_header("Parameters", imgui.TreeNodeFlags_.default_open):
            changed = {}
            for wd in self.widgets:
                new = self._param_widget(wd, s.param_value(wd.name))
                if new is not None:
                    changed[wd.name] = coerce_widget_value(wd, new)
            if changed:
                self.app.set_params(changed)
        if imgui.collapsing_header("Camera", imgui.TreeNodeFlags_.default_open):
            self._camera()
        if imgui.collapsing_header("Lights"):
            self._lights()
        imgui.pop_item_width()
        imgui.end()

    @staticmethod
    def _param_widget(wd: Widget, value: Any) -> Any:
        """The widget; the new value when the user changed it, else None."""
        label = wd.name
        if wd.kind == "checkbox":
            ch, v = imgui.checkbox(label, bool(value))
        elif wd.kind == "combo":
            idx = wd.choices.index(value) if value in wd.choices else 0
            ch, i = imgui.combo(label, idx, list(wd.choices))
            v = wd.choices[i]
        elif wd.kind == "slider_int":
            ch, v = imgui.slider_int(label, int(value), int(wd.lo or 0), int(wd.hi or 0))
        elif wd.kind == "input_int":
            ch, v = imgui.input_int(label, int(value))
        elif wd.kind == "slider_float":
            ch, v = imgui.slider_float(label, float(value), float(wd.lo or 0), float(wd.hi or 0))
        elif wd.kind == "drag_float":
            ch, v = imgui.drag_float(label, float(value), 0.01)
        elif wd.kind == "vector":
            fn = {2: imgui.drag_float2, 3: imgui.drag_float3, 4: imgui.drag_float4}[wd.size]
            ch, v = fn(label, list(value), 0.01, wd.lo or 0.0, wd.hi or 0.0)
        else:
            ch, v = imgui.input_text(label, str(value), imgui.InputTextFlags_.enter_returns_true)
        if wd.help and imgui.is_item_hovered():
            imgui.set_tooltip(wd.help)
        return v if ch else None

    def _camera(self) -> None:
        app, cam = self.app, self.app.session.camera
        p = cam.position
        imgui.text(f"eye    {p[0]:.2f} {p[1]:.2f} {p[2]:.2f}")
        imgui.text(f"target {cam.target[0]:.2f} {cam.target[1]:.2f} {cam.target[2]:.2f}")
        imgui.text_colored(_DIM, "drag: orbit, right/middle: pan, wheel: zoom")
        ch, fly = imgui.checkbox("fly mode (F; WASD QE + drag)", app.fly)
        if ch:
            app.fly = fly
        if imgui.button("reset (R)"):
            cam.reset()
        imgui.same_line()
        if imgui.button("print camera (P)"):
            app.print_camera()
        imgui.same_line()
        if imgui.button("capture (C)"):
            app.capture()

    def _lights(self) -> None:
        s = self.app.session
        for i, light in enumerate(s.lights):
            imgui.push_id(i)
            imgui.text(f"{i}: {light.kind}")
            if light.kind == "point":
                ch, v = imgui.drag_float3("position", list(light.position), 0.02)
                if ch:
                    s.set_light(i, position=v)
            ch, c = imgui.color_edit3("colour", list(light.color))
            if ch:
                s.set_light(i, color=c)
            ch, f = imgui.drag_float("intensity", float(light.intensity), 0.05, 0.0, 1e4)
            if ch:
                s.set_light(i, intensity=f)
            imgui.pop_id()

    # ----------------------------------------------------------- inspector

    def _inspector_panel(self) -> None:
        w, h = self.app.size
        pw = min(270, w // 2 - 8)
        imgui.set_next_window_pos(imgui.ImVec2(w - pw - 4, 4), imgui.Cond_.first_use_ever)
        imgui.set_next_window_size(imgui.ImVec2(pw, h - 8), imgui.Cond_.first_use_ever)
        imgui.set_next_window_bg_alpha(0.6)
        imgui.begin("Inspector")
        imgui.push_item_width(110)
        self._passes()
        self._resources()
        imgui.pop_item_width()
        imgui.end()

    def _passes(self) -> None:
        s, ins = self.app.session, self.app.inspector
        rows = ins.rows(s.plan)
        top = max([r.median_ms for r in rows if not math.isnan(r.median_ms)] + [1e-6])
        total = sum(r.median_ms for r in rows if not math.isnan(r.median_ms))
        timed = any(not math.isnan(r.median_ms) for r in rows)
        imgui.text(f"GPU ms (median of {len(ins.ring.data)}): {total:.2f}" if timed else "GPU ms: — (no timer has reported yet)")
        for r in rows:
            ms = 0.0 if math.isnan(r.median_ms) else r.median_ms
            imgui.progress_bar(ms / top, imgui.ImVec2(70, 0), r.label)
            imgui.same_line()
            imgui.text(f"{r.name} ({r.kind})")
        for c in s.plan.culled:
            imgui.text_colored(_DIM, f"culled {c.name}: {c.reason}")
        naive, aliased = ins.memory(s.plan)
        imgui.text(f"memory {_mib(aliased)} aliased / {_mib(naive)} naive")

    def _resources(self) -> None:
        s, ins = self.app.session, self.app.inspector
        imgui.separator()
        imgui.text("resources (click to show)")
        for name in [OUTPUT, *ins.textures(s.plan)]:
            label = f"{name}  {s.plan.resources[name].describe()}" if name != OUTPUT else "color (final image)"
            clicked, _ = imgui.selectable(label, ins.selected == name)
            if clicked:
                self.app.select(name)
        d = ins.display
        ch, mode = imgui.combo("mode", _MODES.index(d.mode), _MODES)
        if ch:
            d.mode = _MODES[mode]
        ch, c = imgui.combo("channel", d.channel + 1, _CHANNELS)
        if ch:
            d.channel = c - 1
        _, d.exposure = imgui.slider_float("exposure", d.exposure, -8.0, 8.0)
        _, d.lo = imgui.drag_float("range lo", d.lo, 0.01)
        _, d.hi = imgui.drag_float("range hi", d.hi, 0.01)
        if ins.probe is not None:
            vals = ", ".join(f"{v:.4g}" for v in ins.probe_value)
            imgui.text(f"pixel {ins.probe[0]},{ins.probe[1]}: {vals}")

    # -------------------------------------------------------------- errors

    def _error_overlay(self) -> None:
        w, h = self.app.size
        imgui.set_next_window_pos(imgui.ImVec2(8, h - 8), imgui.Cond_.always, imgui.ImVec2(0.0, 1.0))
        imgui.set_next_window_size(imgui.ImVec2(w - 16, 0), imgui.Cond_.always)
        imgui.set_next_window_bg_alpha(0.85)
        flags = imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_saved_settings
        imgui.begin("errors", None, flags)
        imgui.push_style_color(imgui.Col_.text, _RED)  # wrapped, as the errors are: a 320 px window cut it
        imgui.text_wrapped("error: the last good graph keeps running; save a fix to reload")
        imgui.pop_style_color()
        for d in self.app.session.errors[:8]:
            imgui.text_wrapped(d.text())
        imgui.end()
