"""GPU time of passes: GL time-elapsed queries, read without allocating per frame."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["PassTiming", "elapsed_ms"]

_NO_TIME = 0xFFFFFFFF  # what llvmpipe's first time-elapsed query of a context reads


@dataclass(frozen=True)
class PassTiming:
    name: str
    kind: str
    gpu_ms: float
    samples: int = 0


def elapsed_ms(query: Any) -> float:
    """A timer query's result in ms, NaN for the all-ones value a context's first query can return."""
    ns = query.elapsed
    return float("nan") if ns == _NO_TIME else ns * 1e-6
