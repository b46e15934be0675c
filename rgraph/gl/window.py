"""The viewer's window: a moderngl-window (pyglet) window with an OpenGL 4.3+ context, Dear ImGui
(imgui-bundle) drawn through moderngl-window's renderer, and input turned into plain names for the
viewer layer (which imports no window library: it gets ``key("w", True)``, ``drag(dx, dy, "left")``...).

Off screen (``offscreen=True``) the same window is moderngl-window's headless one: an EGL context with a
framebuffer of the window's size instead of a display's surface, and a "swap" that waits for the GPU. It is
how the viewer is measured where no display can be shown (a GPU server) and scripted without Xvfb.
"""

from __future__ import annotations

from typing import Any, Protocol

from ..core.extras import require
from .present import Presenter

__all__ = ["ViewerWindow", "InputHandler"]

_KEY_NAMES = ("W", "A", "S", "D", "Q", "E", "C", "R", "F", "P", "H", "TAB", "ESCAPE", "SPACE", "LEFT_SHIFT")


class InputHandler(Protocol):
    def key(self, name: str, pressed: bool) -> None: ...
    def drag(self, dx: float, dy: float, button: str) -> None: ...
    def scroll(self, dy: float) -> None: ...
    def hover(self, x: int, y: int) -> None: ...


class ViewerWindow:
    """A window of ``size`` (its framebuffer is the image); :attr:`ctx` is the moderngl context executors run on."""

    def __init__(self, size: tuple[int, int], title: str, handler: InputHandler, vsync: bool = False,
                 offscreen: bool = False) -> None:
        mglw = require("moderngl_window", "rgraph view", "view")
        self.imgui = require("imgui_bundle", "rgraph view", "view").imgui
        integration = require("moderngl_window.integrations.imgui_bundle", "rgraph view", "view")

        if offscreen:
            self.wnd = mglw.get_local_window_cls("headless")(size=size, title=title, gl_version=(4, 3), backend="egl",
                                                             aspect_ratio=None)
        else:
            self.wnd = mglw.get_local_window_cls("pyglet")(size=size, title=title, gl_version=(4, 3), resizable=False,
                                                           vsync=vsync, aspect_ratio=None)
        mglw.activate_context(window=self.wnd)
        self.ctx = self.wnd.ctx
        # what the window shows: the display's default framebuffer, or the headless window's own
        self.framebuffer = self.wnd.fbo if offscreen else self.ctx.screen
        self.ctx.gc_mode = None  # everything is released explicitly
        self.size = size
        self.handler = handler
        self.imgui.create_context()
        self.imgui.get_io().font_global_scale = 0.85  # small panels: the image is what matters
        self.imgui.get_io().set_ini_filename("")  # no imgui.ini next to the user's files
        self.ui = integration.ModernglWindowRenderer(self.wnd)
        self.presenter = Presenter(self.ctx, self.framebuffer)
        keys = self.wnd.keys
        self._names = {getattr(keys, k): k.lower() for k in _KEY_NAMES if hasattr(keys, k)}
        self.wnd.key_event_func = self._key
        self.wnd.mouse_drag_event_func = self._drag
        self.wnd.mouse_scroll_event_func = self._scroll
        self.wnd.mouse_position_event_func = self._move
        self.wnd.mouse_press_event_func = lambda x, y, b: self.ui.mouse_press_event(x, y, b)
        self.wnd.mouse_release_event_func = lambda x, y, b: self.ui.mouse_release_event(x, y, b)
        self.wnd.unicode_char_entered_func = lambda c: self.ui.unicode_char_entered(c)

    # ---------------------------------------------------------------- input

    def _captured(self, mouse: bool) -> bool:
        io = self.imgui.get_io()
        return bool(io.want_capture_mouse if mouse else io.want_capture_keyboard)

    def _key(self, key: Any, action: Any, modifiers: Any) -> None:
        self.ui.key_event(key, action, modifiers)
        name = self._names.get(key)
        if name is not None and not self._captured(False):
            self.handler.key(name, action == self.wnd.keys.ACTION_PRESS)

    def _drag(self, x: int, y: int, dx: int, dy: int) -> None:
        self.ui.mouse_drag_event(x, y, dx, dy)
        if self._captured(True):
            return
        st = self.wnd.mouse_states
        button = "left" if st.left else "right" if st.right else "middle" if st.middle else ""
        self.handler.drag(float(dx), float(dy), button)
        self.handler.hover(x, y)

    def _scroll(self, xo: float, yo: float) -> None:
        self.ui.mouse_scroll_event(xo, yo)
        if not self._captured(True):
            self.handler.scroll(float(yo))

    def _move(self, x: int, y: int, dx: int, dy: int) -> None:
        self.ui.mouse_position_event(x, y, dx, dy)
        self.handler.hover(x, y)

    # --------------------------------------------------------------- frames

    @property
    def closing(self) -> bool:
        return bool(self.wnd.is_closing)

    def begin_ui(self, dt: float) -> None:
        self.imgui.get_io().delta_time = max(dt, 1e-4)
        self.imgui.new_frame()

    def end_ui(self) -> None:
        """Finish the UI frame (CPU) — :meth:`draw_ui` then issues its GL draws."""
        self.imgui.render()

    def draw_ui(self) -> None:
        self.framebuffer.use()
        self.ui.render(self.imgui.get_draw_data())

    def swap(self) -> None:
        """Show the frame and dispatch the window's input events (the handler's callbacks run here)."""
        self.wnd.swap_buffers()

    def close(self) -> None:
        self.presenter.close()
        self.ui.shutdown()
        self.imgui.destroy_context()
        self.wnd.destroy()
