"""The inspector's state: passes in execution order with rolling-median GPU times, culled passes and why,
memory, and the resource shown full-window with how it is shown (channel, range, false colour)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..compiler.plan import Plan
from ..core.formats import FORMATS
from ..gl.present import Display

__all__ = ["Inspector", "TimingRing", "default_display", "OUTPUT"]

OUTPUT = "color"  # the name the final image is selected by


class TimingRing:
    """The last ``window`` frames' per-pass GPU times (ms), preallocated: a frame writes one row."""

    def __init__(self, passes: int, window: int = 32) -> None:
        self.data = np.full((window, max(passes, 1)), np.nan)
        self.i = 0
        self._medians = np.full(self.data.shape[1], np.nan)
        self._at = -1

    def row(self) -> np.ndarray:
        r: np.ndarray = self.data[self.i % len(self.data)]
        self.i += 1
        return r

    def medians(self) -> np.ndarray:
        """Per-pass medians, recomputed every 8 frames (NaN for a pass whose timer has no result yet)."""
        if self._at < 0 or self.i - self._at >= 8:
            self._at = self.i
            rows = self.data[: min(self.i, len(self.data))]
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns: no timings yet
                self._medians = np.asarray(np.nanmedian(rows, axis=0)) if len(rows) else self._medians
        return self._medians


def default_display(fmt: str, is_output: bool, values: np.ndarray | None = None) -> Display:
    """Tonemapped for the final image; hashed colours for integer ids; false colour over the value range
    for depth; grey 0..1 for one channel (AO, masks); the value range otherwise."""
    info = FORMATS[fmt]
    if is_output:
        return Display("tonemap")
    if info.is_integer:
        return Display("ids", channel=0)
    lo, hi = 0.0, 1.0
    if values is not None:
        finite = values[np.isfinite(values)]
        if finite.size:
            lo, hi = float(finite.min()), float(finite.max())
            if hi <= lo:
                hi = lo + 1.0
    if info.is_depth:
        return Display("false", channel=0, lo=lo, hi=hi)
    if info.components == 1:
        return Display("range", channel=0, lo=min(lo, 0.0), hi=max(hi, 1.0))
    return Display("range", lo=min(lo, 0.0), hi=max(hi, 1.0))


@dataclass
class PassRow:
    name: str
    kind: str
    median_ms: float  # NaN until its timer has reported
    once: bool = False  # runs on the first frame only: later frames time nothing

    @property
    def label(self) -> str:
        """What the inspector prints: the median in ms, "once" for a first-frame pass that has run and now
        costs nothing, "—" while no timer has reported (never a 0.00 that was not measured)."""
        if math.isnan(self.median_ms):
            return "—"
        if self.once and self.median_ms == 0.0:
            return "once"
        return f"{self.median_ms:.2f}"


class Inspector:
    """What the inspector panel shows and which resource the window displays."""

    def __init__(self) -> None:
        self.selected = OUTPUT
        self.display = Display("tonemap")
        self.ring = TimingRing(1)
        self.probe: tuple[int, int] | None = None  # pixel under the mouse (image coordinates, row 0 at the top)
        self.probe_value: list[float] = []

    def reset(self, plan: Plan) -> None:
        """A new executor: new pass list; the selection stays if the resource still exists."""
        self.ring = TimingRing(len(plan.passes))
        if self.selected != OUTPUT and self.selected not in self.textures(plan):
            self.selected = OUTPUT
            self.display = Display("tonemap")

    @staticmethod
    def textures(plan: Plan) -> list[str]:
        """Resources that can be shown: the plan's allocated textures (culled passes' targets are not)."""
        return [n for n, r in plan.resources.items() if r.kind == "texture" and n not in plan.unallocated]

    def texture_name(self, plan: Plan) -> str:
        return plan.color_output if self.selected == OUTPUT else self.selected

    def select(self, plan: Plan, name: str, values: np.ndarray | None = None) -> None:
        """Show ``name`` (a texture, an AOV's name, or ``color``) with its default display."""
        aov = {a.name: a.texture for a in plan.aovs if a.constant is None}
        name = aov.get(name, name)
        if name != OUTPUT and name not in self.textures(plan):
            raise KeyError(name)
        self.selected = OUTPUT if name == plan.color_output else name
        fmt = plan.resources[self.texture_name(plan)].texture_format
        self.display = default_display(fmt, self.selected == OUTPUT, values)

    def rows(self, plan: Plan) -> list[PassRow]:
        med = self.ring.medians()
        return [PassRow(p.name, p.kind, float(med[i]) if i < len(med) else float("nan"), p.once)
                for i, p in enumerate(plan.passes)]

    @staticmethod
    def memory(plan: Plan) -> tuple[int, int]:
        """(naive, aliased) bytes."""
        return plan.memory_naive, plan.memory_aliased
