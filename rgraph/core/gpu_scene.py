"""What the GL layer reads of a scene: the interface a scene offers the executor, declared below both.

The executor uploads a scene's geometry, material images and environment once, and rewrites its
``Frame`` blocks when the camera or the lights change. It needs arrays and packed bytes, not the scene's
models, so it is typed against these protocols; the scene layer's :class:`rgraph.scene.gpu_view.SceneGPUView`
implements them over a loaded scene (packing the blocks by the contract), and ``rgraph/gl/`` imports no
scene module.
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence
from typing import Any, Protocol

__all__ = ["GPUMesh", "GPUObject", "GPUMaterial", "GPUScene", "drawn_by"]


class GPUMesh(Protocol):
    """One mesh's vertex streams and triangles (numpy arrays: (n, 3), (n, 3), (n, 2) float32; (m, 3) uint32)."""

    @property
    def positions(self) -> Any: ...
    @property
    def normals(self) -> Any: ...
    @property
    def uvs(self) -> Any: ...
    @property
    def indices(self) -> Any: ...


class GPUObject(Protocol):
    """One drawn object: the mesh and material it uses, the tags a pass's ``draw: tags`` selects by."""

    @property
    def mesh(self) -> int: ...
    @property
    def material(self) -> int: ...
    @property
    def tags(self) -> tuple[str, ...]: ...


class GPUMaterial(Protocol):
    """A material's model (what ``draw: materials`` selects by) and its images ((h, w, 4) uint8 by slot)."""

    @property
    def model(self) -> str: ...
    @property
    def textures(self) -> Mapping[str, Any]: ...
    def texture_key(self) -> Hashable: ...


class GPUScene(Protocol):
    """A scene as the executor uploads it and repacks its ``Frame`` blocks."""

    @property
    def meshes(self) -> Sequence[GPUMesh]: ...
    @property
    def objects(self) -> Sequence[GPUObject]: ...
    @property
    def materials(self) -> Sequence[GPUMaterial]: ...
    @property
    def camera(self) -> Any: ...

    def environment_image(self, width: int, height: int) -> Any | None:
        """The environment as a (height, width, 3) equirectangular image, or None without one."""

    def frame_block(self, size: tuple[int, int], views: Sequence[tuple[int, int]], jitter: tuple[float, float] = (0.0, 0.0),
                    prev_view_proj: Any = None) -> bytes:
        """The ``Frame`` block seen from the scene camera at output ``size``, listing light ``views``, its
        projection moved by ``jitter`` pixels, ``prev_view_proj`` last frame's (default: this one's)."""

    def view_proj(self, size: tuple[int, int]) -> Any:
        """The scene camera's unjittered view-projection matrix at ``size`` (what a next frame's
        ``u_prev_view_proj`` is)."""

    def light_frame_block(self, light: int, face: int, viewport: tuple[int, int], size: tuple[int, int],
                          views: Sequence[tuple[int, int]]) -> bytes:
        """The ``Frame`` block seen from light ``light``'s camera (cube face ``face``) in a ``viewport``."""

    def objects_block(self) -> bytes:
        """The per-object table (the ``Objects`` storage block)."""

    def texture_flags(self, material: int) -> int:
        """The ``TEX_*`` bits of material ``material``'s images."""

    def material_layer(self, index: int, side: int) -> Any:
        """Distinct material image ``index`` as a (side, side, 4) float32 linear layer, row 0 at the top (None
        past the scene's images): a layer of the texture array a pass shading all materials at once reads,
        made one at a time so that only one is ever in memory."""

    def material_layer_table(self) -> bytes:
        """Per object, the layer of each ``TEXTURE_SLOTS`` image in :meth:`material_array` (-1: none), as
        ``LAYER_TABLE_INTS`` int32s (std430 ``ivec4[2]``): the ``MaterialLayers`` storage block."""

    def with_camera(self, camera: Any) -> GPUScene:
        """This scene seen from another camera (same geometry, lights and materials)."""


class _Selectable(Protocol):
    @property
    def objects(self) -> Sequence[GPUObject]: ...
    @property
    def materials(self) -> Sequence[GPUMaterial]: ...


def drawn_by(scene: _Selectable, materials: Sequence[str] | None, tags: Sequence[str] | None) -> list[int]:
    """The objects a scene draw selects (``draw: {materials: [...], tags: [...]}``; None: no filter), by
    index: what the executor draws and what the compiler's per-draw uniform checks look at, from one place."""
    wanted = set(materials) if materials is not None else None
    tagged = set(tags) if tags is not None else None
    return [oi for oi, o in enumerate(scene.objects)
            if (wanted is None or scene.materials[o.material].model in wanted) and (tagged is None or tagged & set(o.tags))]

