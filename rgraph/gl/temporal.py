"""What changes from one frame to the next in a temporal plan (``Plan.temporal``): the ``Frame`` block's
per-frame fields and the histories.

Every ``Frame`` a plan's jitter cycle needs is packed once, on first use (and again after the view
changes): a frame then writes one of them and its frame index, and copies each history's current
contents into its ``@prev``; with a still camera nothing is packed or allocated per frame. A plan that is not
temporal never comes here: its Frame block is written once.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..compiler.plan import Plan
from ..core.contract import FRAME_LAYOUT
from ..core.gpu_scene import GPUScene
from .shaped import HistoryCopy

__all__ = ["TemporalFrames"]

GL_TEXTURE_UPDATE_BARRIER_BIT = 0x100  # image stores seen by glCopyImageSubData (the end-of-frame copies)
_INDEX_OFFSET = FRAME_LAYOUT.offset("u_counts") + 4  # u_counts.y: the frame index


class TemporalFrames:
    """The per-frame side of one executor: ``begin`` before a frame's passes, ``end`` after them."""

    def __init__(self, ctx: Any, plan: Plan, scene: GPUScene, frame_buffers: Sequence[Any], history: list[HistoryCopy]) -> None:
        self.ctx, self.plan, self.buffers, self.history = ctx, plan, list(frame_buffers), history
        self.index = np.zeros(1, np.int32)  # written in place: no allocation per frame
        self.offsets = plan.jitter or [(0.0, 0.0)]
        self.scene, self.prev = scene, None  # the view, and last frame's matrix where it differs (a moved view)
        self.cycle: list[bytes | None] = [None] * len(self.offsets)  # packed on first use, kept while the view stays
        self.settle = False  # after a moved view: this view's own matrix as last frame's, from the frame after next

    def _block(self, i: int) -> bytes:
        block = self.cycle[i]
        if block is None:
            block = self.cycle[i] = self.scene.frame_block(self.plan.size, self.plan.light_views, jitter=self.offsets[i],
                                                           prev_view_proj=self.prev)
        return block

    def view_changed(self, old: GPUScene, new: GPUScene) -> None:
        """The next frame sees ``new`` with ``old``'s matrix as last frame's; the ones after, ``new``'s. (A
        camera moving every frame packs one block a frame, as an unjittered plan does.)"""
        self.scene, self.prev = new, old.view_proj(self.plan.size)
        self.cycle = [None] * len(self.offsets)
        self.settle = True

    def begin(self, frame: int) -> None:
        data = self._block(frame % len(self.offsets))
        self.index[0] = frame
        for buf in self.buffers:
            buf.write(data)
            buf.write(self.index, offset=_INDEX_OFFSET)

    def end(self) -> None:
        if self.history:  # this frame's contents become the next one's @prev (after any image store is visible)
            self.ctx.memory_barrier(GL_TEXTURE_UPDATE_BARRIER_BIT)
            for h in self.history:
                h.copy()
        if self.settle:
            self.prev, self.settle = None, False
            self.cycle = [None] * len(self.offsets)
