"""A scene's material textures as one texture array, for passes that shade every material at once (the
visibility path's compute resolve: one dispatch, no per-material draw to bind a material's textures to).

Every distinct image of the drawn materials' slots becomes one layer, resampled to a common square side
(the largest of the images, at most the pipeline's limit) and stored linear: base colour and emission are
decoded from sRGB first, as GL decodes an sRGB texture before it filters, the data slots (metallic-roughness,
normal, occlusion) are taken as they are. A per-object table names each slot's layer (-1: none).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..core.contract import TEXTURE_SLOTS
from ..core.gpu_scene import GPUMaterial, GPUObject

__all__ = ["LAYER_TABLE_INTS", "MaterialLayers", "material_layers", "texture_features", "srgb_to_linear", "layer_pixels"]

LAYER_TABLE_INTS = 8  # per object: the five slots' layers, three unused (two ivec4 in std430)
_SRGB_SLOTS = ("base_color", "emissive")


@dataclass(frozen=True)
class MaterialLayers:
    images: list[np.ndarray]  # the distinct images, (h, w, 4) uint8, in layer order
    srgb: list[bool]  # whether each is colour (decoded from sRGB)
    table: np.ndarray  # (objects, LAYER_TABLE_INTS) int32: each slot's layer, -1 for none


def material_layers(objects: Sequence[GPUObject], materials: Sequence[GPUMaterial]) -> MaterialLayers:
    """The distinct images of the objects' materials, by first use (objects in order, slots in order)."""
    index: dict[int, int] = {}
    images: list[np.ndarray] = []
    srgb: list[bool] = []
    table = np.full((max(1, len(objects)), LAYER_TABLE_INTS), -1, np.int32)
    for oi, o in enumerate(objects):
        textures = materials[o.material].textures
        for si, slot in enumerate(TEXTURE_SLOTS):
            img = textures.get(slot)
            if img is None:
                continue
            if id(img) not in index:
                index[id(img)] = len(images)
                images.append(img)
                srgb.append(slot in _SRGB_SLOTS)
            table[oi, si] = index[id(img)]
    return MaterialLayers(images, srgb, table)


def texture_features(objects: Sequence[GPUObject], materials: Sequence[GPUMaterial]) -> tuple[int, int]:
    """(layers, side): how many distinct material images the objects use and the largest side among them."""
    layers = material_layers(objects, materials)
    return len(layers.images), max((max(i.shape[:2]) for i in layers.images), default=0)


def srgb_to_linear(v: np.ndarray) -> np.ndarray:
    """The sRGB transfer function inverted (IEC 61966-2-1), as GL's sRGB texture decode."""
    out: np.ndarray = np.where(v <= 0.04045, v / 12.92, ((np.maximum(v, 0.04045) + 0.055) / 1.055) ** 2.4)
    return out


_LINEAR = np.arange(256, dtype=np.float32) / np.float32(255.0)
_DECODED = srgb_to_linear(_LINEAR.astype(np.float64)).astype(np.float32)  # sRGB byte -> linear


def layer_pixels(img: np.ndarray, srgb: bool, side: int) -> np.ndarray:
    """One layer: ``img`` as linear float32 RGBA (alpha linear), resampled to ``side`` x ``side`` (box-filtered
    when smaller, bilinear when larger: the area-averaged light of the image is kept), row 0 at the top. A
    channel at a time through a 256-entry table: an 8192^2 image costs one float channel, not four."""
    from PIL import Image  # (Pillow is loaded only where a scene's textures are resampled)

    h, w = img.shape[:2]
    method = Image.Resampling.BOX if side <= min(w, h) else Image.Resampling.BILINEAR
    out = np.empty((side, side, 4), np.float32)
    for c in range(4):
        channel = (_DECODED if srgb and c < 3 else _LINEAR)[img[..., c]]
        out[..., c] = channel if (w, h) == (side, side) else np.asarray(
            Image.fromarray(channel, mode="F").resize((side, side), method))
        del channel
    return out
