"""Scenes: the scene file's schema (``model``), loading (``load``), shapes and mesh files, the loaded
arrays and their features (``data``), and the GPU blocks packed from them (``gpu_blocks``).

May import :mod:`rgraph.core` and :mod:`rgraph.lang` (YAML with locations, expressions, ``Strict``);
nothing here touches GL.
"""
