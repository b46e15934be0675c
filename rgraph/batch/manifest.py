"""The batch manifest: pipelines × scenes × sizes × ``set`` sweeps × camera sets × AOVs, as a pydantic model
validated on its located YAML tree (every mistake is one ``FILE:LINE:COL: error: ... [rule]`` line), and its
expansion into :class:`~rgraph.batch.jobs.Job` s.

A manifest is one product (the keys at its top level) or several (``groups:``, each a product whose unset
keys come from the top level)::

    size: 320x240
    aovs: [P, N, albedo]
    cameras: [{orbit: {views: 4, target: [0, 0.5, 0], radius: 6, height: 2}}]
    groups:
      - {pipelines: [deferred], scenes: [default, corner]}
      - {pipelines: [ssao], scenes: [default], aovs: [P, N, ao], sweep: {ssao.samples: [8, 32]}}
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Any

from pydantic import BeforeValidator, Field, model_validator
from pydantic_core import PydanticCustomError

from ..core.errors import Loc, RGraphError, UsageError
from ..core.limits import MAX_BATCH_JOBS, MAX_BATCH_VIEWS
from ..core.sizes import parse_size
from ..lang.model import Strict
from ..scene.model import Finite, Positive, Vec3

__all__ = ["Manifest", "Group", "CameraSet", "Orbit", "RandomViews", "View", "ManifestError", "GROUP_KEYS"]


class ManifestError(UsageError):
    """A batch manifest is malformed, names a file that does not exist, or asks for too many jobs."""


def _size(v: Any) -> Any:
    if not isinstance(v, str):
        raise PydanticCustomError("wrong_type", f"expected a size WIDTHxHEIGHT (e.g. 320x240), got {v!r}")
    try:
        parse_size(v)
    except RGraphError as exc:
        raise PydanticCustomError("invalid_value", exc.diagnostics[0].message) from None
    return v


Size = Annotated[str, BeforeValidator(_size)]
Count = Annotated[int, Field(ge=1, le=MAX_BATCH_VIEWS)]


class View(Strict):
    """One explicit camera; what it leaves out (target, up, fov, near, far) is the scene's."""

    position: Vec3
    target: Vec3 | None = None
    up: Vec3 | None = None
    fov: Annotated[float, Field(gt=1, lt=179)] | None = None
    near: Positive | None = None
    far: Positive | None = None


class Orbit(Strict):
    """``views`` cameras evenly around ``target``, ``radius`` away and ``height`` above it, all looking at it."""

    views: Count
    target: Vec3 = (0.0, 0.0, 0.0)
    radius: Positive
    height: Finite = 0.0
    start: Finite = Field(default=0.0, description="azimuth of the first view, degrees (0: on +Z)")
    arc: Annotated[float, Field(gt=0, le=360)] = Field(default=360.0, description="degrees the views span")


class RandomViews(Strict):
    """``views`` cameras at uniform random positions inside the box ``[min, max]``, looking at ``target``."""

    views: Count
    seed: Annotated[int, Field(ge=0, lt=2**63)] = 0
    min: Vec3
    max: Vec3
    target: Vec3 = (0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _box(self) -> RandomViews:
        if any(lo > hi for lo, hi in zip(self.min, self.max)):
            raise PydanticCustomError("invalid_value", f"the box's min {list(self.min)} exceeds its max {list(self.max)}")
        return self


class CameraSet(Strict):
    """Exactly one of: the scene's own camera (``scene: true``), ``explicit`` cameras, an ``orbit``, ``random``
    views; ``up``, ``fov``, ``near`` and ``far`` apply to every camera of the set (default: the scene's)."""

    name: Annotated[str, Field(pattern=r"^[A-Za-z0-9_-]{1,40}$")] | None = None
    scene: bool = False
    explicit: list[View] | None = Field(default=None, min_length=1, max_length=MAX_BATCH_VIEWS)
    orbit: Orbit | None = None
    random: RandomViews | None = None
    up: Vec3 | None = None
    fov: Annotated[float, Field(gt=1, lt=179)] | None = None
    near: Positive | None = None
    far: Positive | None = None

    @model_validator(mode="after")
    def _one(self) -> CameraSet:
        given = [k for k in ("explicit", "orbit", "random") if getattr(self, k) is not None] + (["scene"] if self.scene else [])
        if len(given) != 1:
            raise PydanticCustomError("invalid_value", "a camera set needs exactly one of 'scene: true', 'explicit', "
                                      f"'orbit' and 'random' (got {', '.join(given) or 'none'})")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in ("explicit", "orbit", "random", "scene") if getattr(self, k) not in (None, False))

    @property
    def count(self) -> int:
        if self.explicit is not None:
            return len(self.explicit)
        inner = self.orbit or self.random
        return inner.views if inner is not None else 1


SetValue = bool | int | float | str | list[bool | int | float | str]


class Group(Strict):
    """One product of jobs. At the top level, and in ``groups:`` (where an unset key takes the top level's)."""

    pipelines: list[str] | None = Field(default=None, min_length=1, max_length=1000,
                                        description="pipeline files (relative to the manifest) or built-in names")
    scenes: list[str] | None = Field(default=None, min_length=1, max_length=1000,
                                     description="scene files (relative to the manifest) or built-in names")
    sizes: list[Size] | None = Field(default=None, min_length=1, max_length=100)
    size: Size | None = Field(default=None, description="shorthand for sizes: [WxH]")
    cameras: list[CameraSet] | None = Field(default=None, min_length=1, max_length=100)
    aovs: list[str] | None = Field(default=None, max_length=64)
    set: dict[str, SetValue] | None = Field(default=None, description="overrides every job gets")
    sweep: dict[str, Annotated[list[SetValue], Field(min_length=1, max_length=1000)]] | None = Field(
        default=None, max_length=16, description="param -> values: one job per combination")
    frames: Annotated[int, Field(ge=1, le=1000)] | None = Field(default=None, description="frames run per job (the last is kept)")

    @model_validator(mode="after")
    def _sizes(self) -> Group:
        if self.size is not None and self.sizes is not None:
            raise PydanticCustomError("invalid_value", "give 'size' or 'sizes', not both")
        return self


GROUP_KEYS = tuple(Group.model_fields)


class Manifest(Group):
    """A whole batch manifest."""

    description: str = ""
    groups: list[Group] | None = Field(default=None, min_length=1, max_length=1000)


def merged(top: Manifest, group: Group | None) -> dict[str, Any]:
    """The keys of one product: the group's, else the top level's, else the defaults."""
    out: dict[str, Any] = {}
    for k in GROUP_KEYS:
        v = getattr(group, k) if group is not None else None
        out[k] = v if v is not None else getattr(top, k)
    if group is not None and group.size is not None:
        out["sizes"] = None  # a group's own size replaces the top level's sizes
    out["sizes"] = out["sizes"] or [out["size"] or "640x360"]
    out["cameras"] = out["cameras"] or [CameraSet(scene=True)]
    out["aovs"] = out["aovs"] or []
    out["set"] = out["set"] or {}
    out["sweep"] = out["sweep"] or {}
    out["frames"] = out["frames"] or 1
    return out


def product_size(keys: dict[str, Any]) -> int:
    """How many jobs a product makes, counted before any is built."""
    views = sum(c.count for c in keys["cameras"])
    return math.prod([len(keys["pipelines"]), len(keys["scenes"]), len(keys["sizes"]), views,
                      *(len(v) for v in keys["sweep"].values())])


def check_count(total: int, where: Loc) -> None:
    if total > MAX_BATCH_JOBS:
        raise ManifestError.at(where, f"the manifest makes {total} jobs, more than {MAX_BATCH_JOBS}", "batch-limit")


def resolve_source(name: str, base: Path, builtin: Path, what: str, where: Loc) -> str:
    """A manifest's pipeline or scene: an absolute path (a file beside the manifest) or a built-in's name."""
    p = base / name
    if name and p.is_file():
        return str(p.resolve())
    if name and ((builtin / name).is_file() or (builtin / f"{name}.yaml").is_file()):
        return name
    raise ManifestError.at(where, f"no such {what} file {name!r} (relative to the manifest), nor a built-in {what} of "
                                  "that name", "io")
