"""Phase 1, declare (frame settings): what changes in the ``Frame`` block from frame to frame.

``frame: {jitter: halton, samples: N}`` moves the projection by a sub-pixel offset each frame, cycling
through N points of the Halton(2, 3) sequence: what temporal anti-aliasing accumulates. The offsets are
computed here, once per plan, so the executor only picks one a frame.
"""

from __future__ import annotations

from .context import Evaluator

__all__ = ["declare_jitter", "MAX_JITTER_SAMPLES"]

MAX_JITTER_SAMPLES = 256


def _halton(index: int, base: int) -> float:
    """The ``index``-th (from 1) point of the van der Corput sequence in ``base``: in (0, 1)."""
    f, r = 1.0, 0.0
    while index > 0:
        f /= base
        r += f * (index % base)
        index //= base
    return r


def declare_jitter(ev: Evaluator) -> list[tuple[float, float]]:
    """The sub-pixel offsets (pixels, -0.5..0.5) the frames cycle through; empty without jitter."""
    settings = ev.lp.model.frame
    if settings.jitter == "none":
        return []
    n = ev.value(settings.samples, "frame", "samples")
    if n is None:
        return []
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_JITTER_SAMPLES:
        ev.diags.error(ev.loc("frame", "samples"), f"jitter samples must be an integer in 1..{MAX_JITTER_SAMPLES}, "
                       f"got {n!r}", "bad-count")
        return []
    return [(_halton(i, 2) - 0.5, _halton(i, 3) - 0.5) for i in range(1, n + 1)]
