"""What every compile phase reads: the pipeline, the evaluation environment and the diagnostics sink.

:func:`environment` resolves the params (defaults, ``--set`` overrides) and the scene's features
into the names expressions may read. Without a scene, ``scene.*`` names exist but cannot be read
(:class:`SceneUnknown`): sizes and formats may not depend on them, and ``when:`` conditions that do
are kept. :class:`Diagnostics` collects findings so one run reports every error it can.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..core.contract import MATERIAL_IDS
from ..core.errors import Diagnostic, Loc, PipelineError, RGraphError
from ..lang.expr import Deferred, expressions_in, interpolation, is_interpolated
from ..lang.loader import LoadedPipeline
from ..lang.params import resolve_params
from ..scene.data import FEATURE_NAMES, Features

__all__ = ["Diagnostics", "SceneUnknown", "Environment", "Evaluator", "environment", "diag_key"]


def diag_key(d: Diagnostic) -> tuple[Any, ...]:
    """Findings sort by file, line, column and rule: the order ``lint`` prints them in."""
    return (d.loc.file, d.loc.line, d.loc.col, d.rule)


class Diagnostics:
    """The findings of one compile; :meth:`raise_errors` ends a phase that found errors."""

    def __init__(self) -> None:
        self.items: list[Diagnostic] = []

    def error(self, loc: Loc, msg: str, rule: str) -> None:
        self.items.append(Diagnostic(loc, "error", msg, rule))

    def warn(self, loc: Loc, msg: str, rule: str) -> None:
        self.items.append(Diagnostic(loc, "warning", msg, rule))

    def absorb(self, exc: RGraphError) -> None:
        self.items.extend(exc.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity == "error"]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity != "error"]

    def raise_errors(self) -> None:
        if self.errors:
            raise PipelineError(sorted(self.items, key=diag_key))


class SceneUnknown(Mapping[str, Any]):
    """The environment when no scene is given: scene names exist but cannot be read."""

    def __init__(self, base: dict[str, Any]) -> None:
        self.base = base

    def __getitem__(self, k: str) -> Any:
        if k in self.base:
            return self.base[k]
        if k in FEATURE_NAMES:
            raise Deferred(k)
        raise KeyError(k)

    def __contains__(self, k: object) -> bool:
        return k in self.base or k in FEATURE_NAMES

    def __iter__(self) -> Iterator[str]:
        return iter([*self.base, *FEATURE_NAMES])

    def __len__(self) -> int:
        return len(self.base) + len(FEATURE_NAMES)


@dataclass(frozen=True)
class Environment:
    """The names expressions read: ``base`` (params and output size) for sizes and formats, ``scene``
    (with the scene's features, or unreadable without one) for ``when:``, and ``assumed`` (every
    feature present when there is no scene) for pass defines and uniforms."""

    params: dict[str, Any]
    base: dict[str, Any]
    scene: Mapping[str, Any]
    assumed: dict[str, Any]
    known: frozenset[str]
    features: Features | None


def environment(lp: LoadedPipeline, overrides: Sequence[str], features: Features | None,
                size: tuple[int, int]) -> Environment:
    params = resolve_params(lp.model.params, list(overrides), lambda n: lp.loc("params", n, key=True),
                            lp.loc("params", key=True) if "params" in lp.tree else lp.tree.loc)
    base: dict[str, Any] = dict(params)
    base["output.width"], base["output.height"] = size
    scene: Mapping[str, Any] = {**base, **features.env()} if features is not None else SceneUnknown(base)
    assumed = features or Features(frozenset(MATERIAL_IDS), 1, 1, 1, 1, 1, 1, 1, 1)
    return Environment(params, base, scene, {**base, **assumed.env()}, frozenset(base) | frozenset(FEATURE_NAMES),
                       features)


class Evaluator:
    """Evaluates ``${...}`` values of one pipeline, recording what fails instead of stopping."""

    def __init__(self, lp: LoadedPipeline, env: Environment, diags: Diagnostics) -> None:
        self.lp = lp
        self.env = env
        self.diags = diags

    def loc(self, *path: Any, key: bool = False) -> Loc:
        return self.lp.loc(*path, key=key)

    def value(self, raw: Any, *path: Any, scene: bool = False) -> Any:
        """Evaluate ``${...}`` in a value (recursively in lists); errors are recorded, None returned.

        With ``scene=True`` (pass defines and uniforms) the value may read scene features.
        """
        if isinstance(raw, list):
            return [self.value(v, *path, i, scene=scene) for i, v in enumerate(raw)]
        if not is_interpolated(raw):
            return raw
        loc = self.loc(*path)
        try:
            for e in expressions_in(raw, loc):
                e.check_names(self.env.known)
            return interpolation(raw, loc)(self.env.assumed if scene else self.env.base)
        except Deferred as d:
            self.diags.error(loc, f"{d.name} cannot be used here: sizes, formats and defines must not depend on the scene",
                             "scene-dependent")
        except RGraphError as exc:
            self.diags.absorb(exc)
        return None
