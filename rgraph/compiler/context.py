"""What every compile phase reads: the pipeline, the evaluation environment and the diagnostics sink.

:func:`environment` resolves the params (defaults, ``--set`` overrides) and the scene's features
into the names expressions may read. Without a scene, ``scene.*`` names exist but cannot be read
(:class:`SceneUnknown`): sizes and formats may not depend on them, and ``when:`` conditions that do
are kept. :class:`Diagnostics` collects findings so one run reports every error it can.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from ..core.contract import MATERIAL_IDS
from ..core.errors import Diagnostic, Loc, PipelineError, RGraphError
from ..lang.expr import Deferred, KnownNames, expressions_in, interpolation, is_interpolated
from ..lang.loader import LoadedPipeline
from ..lang.params import resolve_params
from ..scene.data import FEATURE_NAMES, Features, SceneData
from ..scene.values import SCENE_VALUE_PREFIXES, is_scene_value, placeholder, scene_values

__all__ = ["Diagnostics", "SceneUnknown", "Environment", "Evaluator", "environment", "diag_key"]


def diag_key(d: Diagnostic) -> tuple[Any, ...]:
    """Findings sort by file, line, column and rule: the order ``lint`` prints them in."""
    return (d.loc.file, d.loc.line, d.loc.col, d.loc.path, d.rule)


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


class _WithoutScene(Mapping[str, Any]):
    """Names when no scene is given: ``base`` as given, and the scene's names (features, values) answered
    by :meth:`_scene_name` — the two views below differ only in that answer."""

    extra: tuple[str, ...] = ()  # names listed besides base

    def __init__(self, base: dict[str, Any]) -> None:
        self.base = base

    def _known(self, k: str) -> bool:
        return k in FEATURE_NAMES or is_scene_value(k)

    def _scene_name(self, k: str) -> Any:
        raise NotImplementedError

    def __getitem__(self, k: str) -> Any:
        if k in self.base:
            return self.base[k]
        if self._known(k):
            return self._scene_name(k)
        raise KeyError(k)

    def __contains__(self, k: object) -> bool:
        return k in self.base or (isinstance(k, str) and self._known(k))

    def __iter__(self) -> Iterator[str]:
        return iter([*self.base, *self.extra])

    def __len__(self) -> int:
        return len(self.base) + len(self.extra)


class SceneUnknown(_WithoutScene):
    """The environment when no scene is given: scene names exist but cannot be read."""

    extra = FEATURE_NAMES

    def _scene_name(self, k: str) -> Any:
        raise Deferred(k)


class _Placeholders(_WithoutScene):
    """The assumed scene when none is given: its values read as placeholders of the right shape (features
    are in ``base``, assumed present)."""

    def _known(self, k: str) -> bool:
        return is_scene_value(k)

    def _scene_name(self, k: str) -> Any:
        return placeholder(k)


@dataclass(frozen=True)
class Environment:
    """The names expressions read: ``base`` (params and output size) for sizes and formats, ``scene``
    (with the scene's features, or unreadable without one) for ``when:``, and ``assumed`` (every
    feature present when there is no scene) for pass defines and uniforms."""

    params: dict[str, Any]
    base: dict[str, Any]
    scene: Mapping[str, Any]
    assumed: Mapping[str, Any]
    known: frozenset[str]
    features: Features | None
    values: Mapping[str, Any] | None = None  # the scene's values (scene.light.*, ...) when a scene is given
    scene_data: SceneData | None = None  # the scene itself (per-object draw uniforms), when given

    def with_names(self, names: Mapping[str, Any]) -> Environment:
        """This environment with more names everywhere (a repeat copy's ``repeat.*``)."""
        assumed: Mapping[str, Any] = (_Placeholders({**self.assumed.base, **names}) if isinstance(self.assumed, _Placeholders)
                                      else {**self.assumed, **names})
        scene: Mapping[str, Any] = (SceneUnknown({**self.scene.base, **names}) if isinstance(self.scene, SceneUnknown)
                                    else {**self.scene, **names})
        return replace(self, base={**self.base, **names}, scene=scene, assumed=assumed, known=self.known | frozenset(names))


def environment(lp: LoadedPipeline, overrides: Sequence[str], features: Features | None,
                size: tuple[int, int], scene: SceneData | None = None) -> Environment:
    """The names of one compile; with ``scene``, its features and values (``features`` is then ignored)."""
    params = resolve_params(lp.model.params, list(overrides), lambda n: lp.loc("params", n, key=True),
                            Loc(lp.display))  # the pipeline named (its params: may be a fragment's)
    base: dict[str, Any] = dict(params)
    base["output.width"], base["output.height"] = size
    if scene is not None:
        features = scene.features()
    if features is None:
        assumed = Features(frozenset(MATERIAL_IDS), 1, 1, 1, 1, 1, 1, 1, 1, shadowed_lights=2, shadow_views=7,
                           shadow_atlas_views=1, shadow_cubes=1, shadow_resolution=1024, environment=1)
        known = KnownNames(frozenset(base) | frozenset(FEATURE_NAMES), SCENE_VALUE_PREFIXES)
        return Environment(params, base, SceneUnknown(base), _Placeholders({**base, **assumed.env()}), known, None)
    vals = scene_values(scene, size) if scene is not None else {}
    known = KnownNames(frozenset(base) | frozenset(FEATURE_NAMES) | frozenset(vals))
    names = {**base, **features.env(), **vals}  # with a scene, `when:` and uniforms read the same names
    return Environment(params, base, names, names, known, features, vals if scene is not None else None, scene)


def show_value(env: Mapping[str, Any], n: str) -> str | None:
    """``n``'s value as a message shows it; None for a scene value without a scene (``ssao.enabled and
    scene.occluders`` is false by its first name alone: the second was never read)."""
    try:
        v = env[n]
    except Deferred:
        return None
    if isinstance(v, list):
        return "{" + ", ".join(map(str, v)) + "}"
    return repr(v) if isinstance(v, str) else str(v)


class Evaluator:
    """Evaluates ``${...}`` values of one pipeline, recording what fails instead of stopping."""

    def __init__(self, lp: LoadedPipeline, env: Environment, diags: Diagnostics) -> None:
        self.lp = lp
        self.env = env
        self.diags = diags

    def loc(self, *path: Any, key: bool = False) -> Loc:
        return self.lp.loc(*path, key=key)

    def inputs(self, raws: Sequence[Any], *path: Any, scene: bool = False) -> str:
        """The names ``raws``' expressions read, with their values ("shadow.resolution = 0,
        scene.shadow_views = 10"): for an error about what they computed, so a scene-made value says
        which scene numbers made it."""
        env = self.env.assumed if scene else self.env.base
        try:
            names = dict.fromkeys(n for raw in raws if is_interpolated(raw)
                                  for e in expressions_in(raw, self.loc(*path)) for n, _ in e.names)
        except RGraphError:
            return ""
        return ", ".join(f"{n} = {shown}" for n in names if n in env and (shown := show_value(env, n)) is not None)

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
