"""``rgraph lint FILE``: every finding for one file, whatever kind of rgraph file it is.

A pipeline is compiled with every lint check; a scene (a file of camera, lights, materials, objects) is
loaded as a scene; a fragment (pipeline keys meant for ``include:``, with no ``outputs``) is checked
against the pipeline schema alone, since it cannot compile by itself. The kind is told from the file's
top-level keys unless given.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Literal

from ..core.errors import Diagnostic, RGraphError, YAMLError
from ..lang.builtins import BUILTIN_PIPELINES, BUILTIN_SCENES, display_path, find_builtin
from ..lang.loader import LoadedPipeline, load_pipeline, strip_nulls
from ..lang.model import PIPELINE_KEYS, Fragment
from ..lang.validate import validate_tree
from ..lang.yaml_tree import YMap, load_yaml
from ..scene.load import load_scene
from ..scene.model import SceneFile
from .compile import compile_plan
from .plan import Plan

__all__ = ["lint_file", "FileKind", "file_kind"]

FileKind = Literal["pipeline", "scene", "fragment"]
_SCENE_ONLY = set(SceneFile.model_fields) - {"description"}
_PIPELINE_ONLY = PIPELINE_KEYS


def file_kind(tree: object) -> FileKind:
    """What a parsed file is, from its top-level keys."""
    if not isinstance(tree, dict):
        return "pipeline"
    keys = set(tree)
    if keys & _SCENE_ONLY and not keys & _PIPELINE_ONLY:
        return "scene"
    outputs = tree.get("outputs")
    has_color = isinstance(outputs, dict) and "color" in outputs
    if not has_color and "extends" not in keys and keys & {"passes", "resources", "params", "outputs"}:
        return "fragment"
    return "pipeline"


# checks that need more than the compiler (the GL layer's shader-interface check), given the compiled pipeline
ExtraChecks = Callable[[LoadedPipeline, Plan], list[Diagnostic]]


def lint_file(path: str, overrides: Sequence[str] = (), allow_paths: Sequence[str] = (),
              kind: FileKind | None = None, extra: ExtraChecks | None = None,
              scene: str | None = None) -> tuple[list[Diagnostic], bool]:
    """Findings for one file, and whether the file could not be read at all. ``extra`` runs on a pipeline
    the compiler found no error in; ``scene`` lints a pipeline against one scene (its lights, objects and
    values) instead of any."""
    try:
        kind = kind or _kind_of(path)
        if kind == "scene":
            load_scene(path)
            return [], False
        if kind == "fragment":
            return _lint_fragment(path), False
        lp = load_pipeline(path, allow_paths=allow_paths)
        plan = compile_plan(lp, overrides=overrides, lint=True, scene=load_scene(scene) if scene is not None else None)
        if extra is not None:  # compiled: no error (errors raise), only warnings
            return plan.warnings + extra(lp, plan), False
    except YAMLError as exc:
        return exc.diagnostics, True
    except RGraphError as exc:
        return exc.diagnostics, False
    return plan.warnings, False


def _lint_fragment(path: str) -> list[Diagnostic]:
    """A fragment overrides parts of what it is merged onto: every key must be known and every value of
    the right type, but nothing is required (``null`` deletes)."""
    p = find_builtin(path, BUILTIN_PIPELINES) or Path(path)
    tree = strip_nulls(load_yaml(p, display_path(p)))
    try:
        validate_tree(Fragment, tree, display_path(p))
    except RGraphError as exc:
        return [d for d in exc.diagnostics if d.rule != "missing-key"]
    return []


def _kind_of(path: str) -> FileKind:
    found = find_builtin(path, BUILTIN_PIPELINES)
    if found is None:  # `rgraph lint default`: a built-in scene by name is linted as the scene it is
        return "scene" if find_builtin(path, BUILTIN_SCENES) is not None else "pipeline"
    tree = load_yaml(found, display_path(found))
    return file_kind(tree) if isinstance(tree, YMap) else "pipeline"
