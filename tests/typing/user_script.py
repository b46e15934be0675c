"""What a user writes against rgraph's public API, checked with ``mypy --strict`` in CI (the package ships
``py.typed`` and a literal ``__all__``): every name used here must be typed, importable from ``rgraph``, and
its signature what the docs say. Runs too: ``python tests/typing/user_script.py`` (a tiny render)."""

from __future__ import annotations

import numpy as np

import rgraph
from rgraph import Frame, Renderer, Tolerance


def occlusion(r: Renderer, samples: int) -> Frame:
    return r.render("ssao", "corner", size=(64, 36), aovs=["ao"], set={"ssao.samples": samples})


def main() -> int:
    names: list[str] = [b.name for b in rgraph.builtins("scenes")]
    assert "corner" in names
    with Renderer(size=(64, 36)) as r:
        many, few = occlusion(r, 64), occlusion(r, 8)
        ao: np.ndarray = many["ao"]
        result: rgraph.CompareResult = rgraph.compare(many["ao"], few["ao"], tolerance=Tolerance(max_mean=0.05))
        ms: float = many.gpu_ms
        print(f"{ao.shape} AO, {ms:.2f} ms; fewer samples within tolerance: {result.passed}")
        try:
            r.render("ssao", "corner", set={"ssao.sampels": 8})
        except rgraph.RGraphError as exc:
            first: rgraph.Diagnostic = exc.diagnostics[0]
            print(first.loc.file, first.rule)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
