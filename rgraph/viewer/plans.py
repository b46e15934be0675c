"""Deciding what a change needs: the same graph with other uniform values (set them on the running
programs) or another graph (recompile, rebuild the executor)."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..compiler.plan import Plan

__all__ = ["structure_key", "only_uniforms_differ"]

_IGNORED_PLAN = ("params", "warnings", "notes")
_IGNORED_PASS = ("uniforms", "notes")


def _encode(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return hashlib.sha1(np.ascontiguousarray(v).tobytes()).hexdigest() + str(v.dtype) + str(v.shape)
    if isinstance(v, (Path, np.generic)):
        return str(v)
    if isinstance(v, (set, frozenset)):
        return sorted(str(x) for x in v)
    return repr(v)


def structure_key(plan: Plan) -> str:
    """Everything about a plan but its params' values, notes and uniform values (what an executor is built from)."""
    d = {f.name: getattr(plan, f.name) for f in dataclasses.fields(plan) if f.name not in _IGNORED_PLAN}
    d["passes"] = [{f.name: (dataclasses.asdict(getattr(p, f.name)) if dataclasses.is_dataclass(getattr(p, f.name))
                             and not isinstance(getattr(p, f.name), type) else getattr(p, f.name))
                    for f in dataclasses.fields(p) if f.name not in _IGNORED_PASS and f.name != "sources"}
                   | {"sources": {k: getattr(s, "text", s) for k, s in p.sources.items()}}
                   for p in plan.passes]
    d = {k: (v if k == "passes" else _plain(v)) for k, v in d.items()}
    return json.dumps(d, sort_keys=True, default=_encode)


def _plain(v: Any) -> Any:
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return dataclasses.asdict(v)
    if isinstance(v, list):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    return v


def only_uniforms_differ(old: Plan, new: Plan) -> bool:
    """True when ``new`` can run on ``old``'s executor once its uniform values are set."""
    return structure_key(old) == structure_key(new)
