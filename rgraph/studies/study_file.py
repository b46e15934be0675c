"""A tradeoff study file: the pipeline, scene and size, the knobs to sweep and the references to measure
against (``rgraph tradeoff --study``; the built-in ones in ``benchmarks/studies/``)."""

from __future__ import annotations

from typing import Any

from pydantic import Field, PrivateAttr

from ..core.errors import Loc
from ..core.limits import MAX_BENCH_FRAMES
from ..lang.builtins import display_path
from ..lang.model import Strict
from ..lang.validate import validate_tree
from ..lang.yaml_tree import load_yaml, locate

__all__ = ["Study", "load_study", "SPECIAL_SWEEPS"]

# sweep names that are not params: the pipeline itself, and the frames a temporal pipeline runs before its
# image is measured (its convergence: TAA, accumulated SSAO); the timing is the same frames' either way
SPECIAL_SWEEPS = ("pipeline", "frames")


class Study(Strict):
    """A tradeoff study: a pipeline, a scene, the knobs to sweep, the reference(s) to measure against."""

    name: str = Field(default="", description="what tables and plots are titled with (default: the study file's name)")
    description: str = ""
    pipeline: str
    scene: str
    size: str = "1920x1080"
    sweeps: dict[str, list[Any]] = Field(min_length=1, description="param -> values; 'pipeline' sweeps pipelines, "
                                         "'frames' the frames run (from a fresh history) before the image is measured")
    set: list[str] = Field(default_factory=list, description="fixed overrides for every configuration")
    references: list[str] = Field(min_length=1)
    reference_set: list[str] = Field(default_factory=list, description="overrides of the 'config' reference")
    reference_pipeline: str | None = Field(default=None, description="the pipeline the reference renders (default: pipeline)")
    supersample: int = Field(default=1, ge=1, le=8, description="the 'config' reference rendered at this many times "
                             "the size a side and box-filtered down: a supersampled truth for anti-aliasing studies")
    passes: list[str] = Field(default_factory=list, description="passes whose GPU time is the effect's cost")
    metric_aov: str | None = Field(default=None, description="the AOV the 'config' reference compares (default: the final image)")
    frames: int = Field(default=30, ge=1, le=MAX_BENCH_FRAMES)
    warmup: int = Field(default=5, ge=0, le=MAX_BENCH_FRAMES)
    warmup_seconds: float = Field(default=0.5, ge=0, le=60, description="warm up at least this long per row")
    _sweep_locs: dict[tuple[str, int], Loc] = PrivateAttr(default_factory=dict)  # a study file's values, where they are
    _key_locs: dict[str, Loc] = PrivateAttr(default_factory=dict)  # its top-level values, where they are
    _set_locs: list[Loc] = PrivateAttr(default_factory=list)  # its own `set:` entries (the command line's follow)

    def sweep_loc(self, name: str, index: int) -> Loc:
        """Where a swept value was given: its line in the study file, else the command line's --sweep."""
        return self._sweep_locs.get((name, index), Loc("--sweep", 1, 1))

    def set_loc(self, k: int) -> Loc:
        """Where ``set`` entry ``k`` (1-based) was given: its line in the study file, or the command line's
        ``--set`` by its own place there (the file's entries come first in ``set``)."""
        n = len(self._set_locs)
        return self._set_locs[k - 1] if 1 <= k <= n else Loc("--set", max(1, k - n), 1)

    def key_loc(self, key: str, fallback: str) -> Loc:
        """Where the study file gave ``key``; else the command-line flag ``fallback`` that stands for it."""
        return self._key_locs.get(key, Loc(fallback, 1, 1))


def load_study(path: str) -> Study:
    """A study file, or a built-in study by name (``ssr_steps``)."""
    from ..lang.builtins import BUILTIN_STUDIES, builtin_or_file

    p = builtin_or_file(path, BUILTIN_STUDIES, "study")
    tree = load_yaml(p, display_path(p))
    study: Study = validate_tree(Study, tree, display_path(p))
    study._sweep_locs = {(n, i): loc for n, vs in study.sweeps.items() for i in range(len(vs))
                         if (loc := locate(tree, ["sweeps", n, i])) is not None}
    study._key_locs = {k: loc for k in ("metric_aov",) if (loc := locate(tree, [k])) is not None}
    study._set_locs = [locate(tree, ["set", i]) or Loc(display_path(p), 1, 1) for i in range(len(study.set))]
    study.name = study.name or p.stem
    beside = p.parent / study.scene  # a scene file next to the study (scenes/sky_only.yaml), in a wheel too
    if beside.suffix in (".yaml", ".yml") and beside.is_file():
        study.scene = str(beside)  # (model_copy would drop the values' locations)
    return study
