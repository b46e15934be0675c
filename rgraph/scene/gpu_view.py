"""A loaded scene as the GL layer reads it (:class:`rgraph.core.gpu_scene.GPUScene`): its arrays as they
are, its blocks packed here, by the contract, so the executor needs no scene module."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

from .cameras import scene_camera
from .data import MaterialData, MeshData, ObjectData, SceneData
from .gpu_blocks import frame_block, light_frame_block, objects_block, texture_flags
from .material_layers import MaterialLayers, layer_pixels, material_layers
from .model import Camera

__all__ = ["SceneGPUView"]


@dataclass(frozen=True)
class SceneGPUView:
    """``scene`` for the executor (see :class:`rgraph.core.gpu_scene.GPUScene`)."""

    scene: SceneData

    @property
    def meshes(self) -> Sequence[MeshData]:
        return self.scene.meshes

    @property
    def objects(self) -> Sequence[ObjectData]:
        return self.scene.objects

    @property
    def materials(self) -> Sequence[MaterialData]:
        return self.scene.materials

    @property
    def camera(self) -> Camera:
        return self.scene.camera

    def environment_image(self, width: int, height: int) -> np.ndarray | None:
        env = self.scene.environment
        return None if env is None else env.resampled(width, height)

    def frame_block(self, size: tuple[int, int], views: Sequence[tuple[int, int]], jitter: tuple[float, float] = (0.0, 0.0),
                    prev_view_proj: Any = None) -> bytes:
        return frame_block(self.scene, size, views=views, jitter=jitter, prev_view_proj=prev_view_proj).tobytes()

    def view_proj(self, size: tuple[int, int]) -> np.ndarray:
        cam = scene_camera(self.scene, size)
        vp: np.ndarray = cam.proj @ cam.view
        return vp

    def light_frame_block(self, light: int, face: int, viewport: tuple[int, int], size: tuple[int, int],
                          views: Sequence[tuple[int, int]]) -> bytes:
        return light_frame_block(self.scene, light, face, viewport, size, views).tobytes()

    def objects_block(self) -> bytes:
        return objects_block(self.scene).tobytes()

    def texture_flags(self, material: int) -> int:
        return texture_flags(self.scene.materials[material].textures)

    @cached_property
    def _layers(self) -> MaterialLayers:
        """The scene's distinct material images and layer table, found once (a layer is asked for at a time)."""
        return material_layers(self.scene.objects, self.scene.materials)

    def material_layer(self, index: int, side: int) -> np.ndarray | None:
        found = self._layers
        if not 0 <= index < len(found.images):
            return None
        return layer_pixels(found.images[index], found.srgb[index], side)

    def material_layer_table(self) -> bytes:
        return self._layers.table.tobytes()

    def with_camera(self, camera: Any) -> SceneGPUView:
        return SceneGPUView(dataclasses.replace(self.scene, camera=camera))
