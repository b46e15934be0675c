"""The viewer layer: ``rgraph view`` — a compiled pipeline run live in a window.

Everything here is GL-free logic over the public API (camera controller maths, the input script,
parameter widgets, the reload watcher, the inspector's state, the live session that recompiles and
rebuilds executors); the GL side — the window, presenting a texture, the UI's renderer — lives in
:mod:`rgraph.gl.window` and :mod:`rgraph.gl.present`. Only :mod:`rgraph.viewer.ui` and the GL layer
import ``imgui_bundle``; only the GL layer imports ``moderngl`` or ``moderngl_window``.
"""
