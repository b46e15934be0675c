"""Cube-map arrays, which moderngl does not make: one GL texture of ``6 x cubes`` layer-faces, with the few
methods the executor asks of a moderngl texture (``use``, ``build_mipmaps``, ``filter``, ``release``, ``glo``).

A point light's shadow is a cube of depths; several lights' cubes are one cube-map array, which one
``samplerCubeArrayShadow`` reads by direction and cube index (lib/shadows.glsl). The storage is immutable
(``glTexStorage3D``), every level allocated at once, so nothing is reallocated while frames run.
"""

from __future__ import annotations

import ctypes
from typing import Any

import moderngl

__all__ = ["CubeArrayTexture", "GL_TEXTURE_CUBE_MAP_ARRAY"]

GL_TEXTURE_CUBE_MAP_ARRAY = 0x9009
GL_TEXTURE0 = 0x84C0
GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER = 0x2801, 0x2800


class CubeArrayTexture:
    """``cubes`` cube maps of ``size`` texels a side and ``levels`` mip levels in one GL texture."""

    def __init__(self, gl: Any, size: tuple[int, int], cubes: int, levels: int, internal_format: int) -> None:
        u, i = ctypes.c_uint, ctypes.c_int
        gl.glGenTextures.argtypes = [i, ctypes.POINTER(u)]
        gl.glDeleteTextures.argtypes = [i, ctypes.POINTER(u)]
        gl.glBindTexture.argtypes = [u, u]
        gl.glActiveTexture.argtypes = [u]
        gl.glTexStorage3D.argtypes = [u, i, u, i, i, i]
        gl.glTexParameteri.argtypes = [u, u, i]
        gl.glGenerateMipmap.argtypes = [u]
        self.gl, self.size, self.layers = gl, size, cubes * 6
        self._name = ctypes.c_uint(0)
        self._filter = (moderngl.NEAREST_MIPMAP_LINEAR, moderngl.LINEAR)  # OpenGL's initial state
        gl.glGenTextures(1, ctypes.byref(self._name))
        gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, self._name.value)
        gl.glTexStorage3D(GL_TEXTURE_CUBE_MAP_ARRAY, levels, internal_format, size[0], size[1], self.layers)
        gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, 0)

    @property
    def glo(self) -> int:
        return int(self._name.value)

    def use(self, location: int = 0) -> None:
        """Bound to texture unit ``location`` (what a moderngl ``Sampler.use`` asks of its texture)."""
        self.gl.glActiveTexture(GL_TEXTURE0 + location)
        self.gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, self.glo)

    def build_mipmaps(self, base: int = 0, max_level: int = 1000) -> None:
        """Every level below ``base`` filtered from it (OpenGL builds the whole chain)."""
        self.gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, self.glo)
        self.gl.glGenerateMipmap(GL_TEXTURE_CUBE_MAP_ARRAY)
        self.gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, 0)

    @property
    def filter(self) -> tuple[int, int]:
        return self._filter

    @filter.setter
    def filter(self, value: tuple[int, int]) -> None:
        """The texture's own filter (samplers override it; a texture without one still needs a complete state)."""
        self.gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, self.glo)
        self.gl.glTexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_MIN_FILTER, value[0])
        self.gl.glTexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_MAG_FILTER, value[1])
        self.gl.glBindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, 0)
        self._filter = value

    def release(self) -> None:
        if self._name.value:
            self.gl.glDeleteTextures(1, ctypes.byref(self._name))
            self._name = ctypes.c_uint(0)
