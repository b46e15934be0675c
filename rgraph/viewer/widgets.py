"""A widget for every pipeline param, from its declared type, range and choices."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..lang.loader import LoadedPipeline

__all__ = ["Widget", "widgets_of"]


@dataclass(frozen=True)
class Widget:
    """``kind``: checkbox, combo, slider_int, input_int, slider_float, drag_float, vector, text."""

    name: str
    kind: str
    lo: float | None = None
    hi: float | None = None
    choices: tuple[str, ...] = ()
    size: int = 1
    help: str = ""


def _kind(t: str, ranged: bool) -> str:
    return {"bool": "checkbox", "enum": "combo", "str": "text", "int": "slider_int" if ranged else "input_int",
            "float": "slider_float" if ranged else "drag_float"}.get(t, "vector")


def widgets_of(lp: LoadedPipeline) -> list[Widget]:
    """The params in declaration order (``extends``/``include`` first, as the loader merged them)."""
    out = []
    for name, p in lp.model.params.items():
        ranged = p.min is not None and p.max is not None
        size = {"vec2": 2, "vec3": 3, "vec4": 4}.get(p.type, 1)
        out.append(Widget(name, _kind(p.type, ranged), p.min, p.max, tuple(p.choices or ()), size, p.description))
    return out


def coerce_widget_value(w: Widget, value: Any) -> Any:
    """What a widget hands back, typed as its param (ints stay ints, vectors lists)."""
    if w.kind in ("slider_int", "input_int"):
        return int(value)
    if w.kind in ("slider_float", "drag_float"):
        return float(value)
    if w.kind == "vector":
        return [float(v) for v in value]
    return value
