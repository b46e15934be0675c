"""The compiler: pipeline + scene features + size -> an ordered, culled, allocated :class:`Plan`.

One module per phase (see :mod:`rgraph.compiler.compile` for the sequence); ``plan`` holds the data
passed between them, ``explain`` prints a plan. May import :mod:`rgraph.core`, :mod:`rgraph.lang` and
:mod:`rgraph.scene` (for :class:`~rgraph.scene.data.Features`); never GL.
"""
