"""A manifest file expanded into :class:`Job` s: plain, picklable records a worker on any machine can run.

Each job has a stable id (a hash of what it renders: pipeline, scene, size, overrides, camera, AOVs,
frames), so a rerun of the same manifest, or of one that only added jobs, recognises what is done.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import re
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..core.errors import Loc
from ..core.sizes import parse_size
from ..lang.builtins import BUILTIN_PIPELINES, BUILTIN_SCENES, display_path
from ..lang.expr import suggest
from ..lang.loader import load_pipeline
from ..lang.params import coerce_param, parse_set
from ..lang.validate import validate_tree
from ..lang.yaml_tree import YMap, load_yaml, locate
from ..renderer import overrides_of
from .manifest import CameraSet, Manifest, ManifestError, check_count, merged, product_size, resolve_source

__all__ = ["Job", "load_manifest", "expand", "camera_views"]

_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


@dataclass(frozen=True)
class Job:
    """One render: what it runs, where its EXR goes (relative to the output folder), and its manifest source."""

    id: str
    pipeline: str  # an absolute path or a built-in's name
    scene: str
    size: tuple[int, int]
    overrides: tuple[str, ...]
    camera: tuple[tuple[str, Any], ...]  # camera fields over the scene's own (empty: the scene's camera)
    view: str  # the camera's label: orbit03, explicit00, random12, scene
    aovs: tuple[str, ...]
    frames: int
    output: str
    where: str  # FILE:LINE:COL of the camera set, for a camera a scene rejects
    origins: tuple[tuple[str, tuple[str, int, int]], ...] = ()  # a command-line flag -> where the manifest says it

    def params(self) -> dict[str, Any]:
        """The job's parameters as the results table records them."""
        d = asdict(self)
        d["camera"] = dict(self.camera)
        d["size"] = f"{self.size[0]}x{self.size[1]}"
        d["overrides"] = list(self.overrides)
        d["aovs"] = list(self.aovs)
        del d["origins"]
        return d


def _vec(v: Any) -> list[float]:
    return [round(float(x), 9) + 0.0 for x in v]


def camera_views(cs: CameraSet) -> list[dict[str, Any]]:
    """The cameras of a set, each as the fields it sets over the scene's camera ({} = the scene's own)."""
    common = {k: (_vec(v) if k == "up" else v) for k in ("up", "fov", "near", "far") if (v := getattr(cs, k)) is not None}
    views: list[dict[str, Any]] = []
    if cs.explicit is not None:
        for v in cs.explicit:
            own = {k: (_vec(x) if isinstance(x, tuple) else x) for k, x in v.model_dump().items() if x is not None}
            views.append({**common, **own})
    elif cs.orbit is not None:
        o = cs.orbit
        step = o.arc / o.views if o.arc >= 360 else (o.arc / (o.views - 1) if o.views > 1 else 0.0)
        for i in range(o.views):
            a = math.radians(o.start + i * step)
            pos = (o.target[0] + o.radius * math.sin(a), o.target[1] + o.height, o.target[2] + o.radius * math.cos(a))
            views.append({**common, "position": _vec(pos), "target": _vec(o.target)})
    elif cs.random is not None:
        r = cs.random
        pts = np.random.default_rng(r.seed).uniform(r.min, r.max, size=(r.views, 3))
        views.extend({**common, "position": _vec(p), "target": _vec(r.target)} for p in pts)
    else:
        views.append(dict(common))
    return views


def _job_id(fields: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(fields, sort_keys=True, default=list).encode()).hexdigest()[:16]


def _stem(name: str) -> str:
    return _UNSAFE.sub("_", Path(name).stem)[:40] or "x"


def load_manifest(path: str | Path) -> tuple[Manifest, YMap, Path]:
    """Read and validate a manifest file: (model, located tree, its folder)."""
    p = Path(path)
    tree = load_yaml(p, display_path(p))
    if not isinstance(tree, YMap):
        raise ManifestError.at(getattr(tree, "loc", None) or Loc(str(p), 1, 1), "a manifest must be a mapping", "wrong-type")
    return validate_tree(Manifest, tree, display_path(p), ManifestError), tree, p.resolve().parent


def expand(path: str | Path) -> list[Job]:
    """Every job of a manifest, in manifest order (duplicates, which overlapping groups can make, once)."""
    m, tree, base = load_manifest(path)
    groups: Sequence[tuple[Any, tuple[Any, ...]]] = (
        [(g, ("groups", i)) for i, g in enumerate(m.groups)] if m.groups else [(None, ())])
    products = []
    total = 0
    for g, at in groups:
        keys = merged(m, g)
        where = locate(tree, at) or tree.loc
        for k in ("pipelines", "scenes"):
            if not keys[k]:
                raise ManifestError.at(where, f"missing required key {k!r} (here or at the top level)", "missing-key")
        total += product_size(keys)
        check_count(total, where)
        products.append((keys, at))
    jobs: dict[str, Job] = {}
    seen = _Seen()
    for keys, at in products:
        for job in _product_jobs(keys, at, tree, base, seen):
            jobs.setdefault(job.id, job)
    return list(jobs.values())


@dataclass
class _Seen:
    """What checking one manifest has already found, so that it takes time in proportion to its size: each
    distinct pipeline is loaded once (1,000 entries naming one pipeline loaded it 1,000 times: 16 s before
    the one job) and each name resolved once."""

    params: dict[str, Any] = field(default_factory=dict)  # pipeline source -> its declared params
    sources: dict[tuple[str, str], str] = field(default_factory=dict)  # (kind, name as written) -> resolved

    def pipeline_params(self, source: str) -> Any:
        if source not in self.params:
            self.params[source] = load_pipeline(source).model.params
        return self.params[source]


def _key_path(tree: YMap, at: tuple[Any, ...], key: str) -> list[Any]:
    """Where a product's ``key`` is written: in its group, or else at the top level."""
    if at:
        group = tree[at[0]][at[1]]
        if isinstance(group, YMap) and key in group:
            return [*at, key]
    return [key]


def _sources(keys: dict[str, Any], at: tuple[Any, ...], tree: YMap, base: Path,
             seen: _Seen) -> tuple[list[tuple[str, str]], ...]:
    """(as written, resolved) for each distinct pipeline and scene; one that is neither a file nor a built-in
    is an error at its name in the manifest."""
    out = []
    for k, folder, what in (("pipelines", BUILTIN_PIPELINES, "pipeline"), ("scenes", BUILTIN_SCENES, "scene")):
        prefix = _key_path(tree, at, k)
        row: dict[str, str] = {}
        for i, name in enumerate(keys[k]):
            if name in row:
                continue
            if (what, name) not in seen.sources:
                seen.sources[(what, name)] = resolve_source(name, base, folder, what, locate(tree, [*prefix, i]) or tree.loc)
            row[name] = seen.sources[(what, name)]
        out.append(list(row.items()))
    return out[0], out[1]


def _triple(loc: Loc) -> tuple[str, int, int]:
    return (loc.file, loc.line, loc.col)


def _check_params(keys: dict[str, Any], at: tuple[Any, ...], tree: YMap, pipelines: list[tuple[str, str]],
                  seen: _Seen) -> None:
    """Every value the manifest gives a param (``set`` and each ``sweep`` value) checked against each
    pipeline's declaration before anything runs, at the value: one bad sweep value became a failed job
    among rendered ones. A param both set and swept is a mistake (the sweep replaced the set)."""
    for name in set(keys["set"]) & set(keys["sweep"]):
        where = locate(tree, [*_key_path(tree, at, "sweep"), name], key=True) or tree.loc
        raise ManifestError.at(where, f"{name} is both set and swept: the sweep would replace the set", "bad-set")
    given = [(k, v, ["set", k]) for k, v in keys["set"].items()]
    given += [(k, v, ["sweep", k, i]) for k, vs in keys["sweep"].items() for i, v in enumerate(vs)]
    for pname, psrc in pipelines:
        params = seen.pipeline_params(psrc)
        for name, value, path in given:
            at_value = locate(tree, [*_key_path(tree, at, path[0]), *path[1:]], key=len(path) == 2 and name not in params)
            if name not in params:
                raise ManifestError.at(at_value or tree.loc, f"pipeline {pname} has no param {name!r}"
                                       f"{suggest(name, params)}", "bad-set")
            try:
                coerce_param(params[name], parse_set(overrides_of({name: value})[0])[1], name)
            except ValueError as exc:
                raise ManifestError.at(at_value or tree.loc, f"{exc} (pipeline {pname})", "bad-set") from None


def _product_jobs(keys: dict[str, Any], at: tuple[Any, ...], tree: YMap, base: Path, seen: _Seen) -> list[Job]:
    pipelines, scenes = _sources(keys, at, tree, base, seen)
    _check_params(keys, at, tree, pipelines, seen)
    sweep_names = list(keys["sweep"])
    combos = [dict(zip(sweep_names, c)) for c in itertools.product(*(keys["sweep"][n] for n in sweep_names))]
    cams_at = _key_path(tree, at, "cameras")
    views: list[tuple[str, dict[str, Any], str]] = []
    for ci, cs in enumerate(keys["cameras"]):
        where = str(locate(tree, [*cams_at, ci]) or tree.loc)
        label = cs.name or cs.kind
        views.extend((f"{label}{vi:02d}" if cs.kind != "scene" else label, cam, where)
                     for vi, cam in enumerate(camera_views(cs)))
    origins = tuple((flag, _triple(locate(tree, _key_path(tree, at, k)) or tree.loc))
                    for flag, k in (("--aov", "aovs"), ("--set", "sweep" if keys["sweep"] else "set"),
                                    ("--size", "size" if keys["size"] else "sizes"), ("frames", "frames")))
    jobs = []
    for (pname, psrc), (sname, ssrc), size in itertools.product(pipelines, scenes, keys["sizes"]):
        wh = parse_size(size)
        for combo in combos:
            overrides = tuple(overrides_of({**keys["set"], **combo}))
            for view, cam, where in views:
                fields = {"pipeline": pname, "scene": sname, "size": list(wh), "overrides": list(overrides), "camera": cam,
                          "aovs": list(keys["aovs"]), "frames": keys["frames"]}
                jid = _job_id(fields)
                out = f"{_stem(pname)}/{_stem(sname)}/{view}_{wh[0]}x{wh[1]}_{jid[:10]}.exr"
                jobs.append(Job(jid, psrc, ssrc, wh, overrides, tuple(sorted(cam.items())), view, tuple(keys["aovs"]),
                                keys["frames"], out, where, origins))
    return jobs
