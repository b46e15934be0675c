"""Loading pipeline files: ``extends``/``include`` chains merged into one located tree, then validated."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..core.errors import Loc, PipelineError, YAMLError
from ..core.limits import MAX_EXTENDS_DEPTH, MAX_INCLUDED_FILES
from ..core.paths import inside, is_dir, is_file, why_not_a_file
from .builtins import BUILTIN_PIPELINES, BUILTIN_SCENES, BUILTIN_SHADERS, display_path, find_builtin, not_found_hint
from .model import PIPELINE_KEYS, Pipeline
from .validate import validate_tree
from .yaml_tree import YList, YMap, data_tree, load_yaml, locate

__all__ = ["LoadedPipeline", "load_pipeline", "merge_trees", "strip_nulls"]


# ------------------------------------------------------------------ merging


def merge_trees(base: Any, over: Any) -> Any:
    """Deep-merge ``over`` onto ``base``: mappings merge by key, ``null`` deletes, anything else replaces.

    A ``null`` that deletes nothing (the key is not in ``base``) stays, so validation still sees the key: a
    misspelt ``colour:`` with no value is an unknown key, not silently nothing."""
    if isinstance(base, YMap) and isinstance(over, YMap):
        out = YMap(over.loc)
        for k, v in base.items():
            out[k] = v
            out.key_locs[k] = base.key_locs[k]
            out.value_locs[k] = base.value_locs[k]
        for k, v in over.items():
            if v is None and k in out:
                out.pop(k)
                out.key_locs.pop(k, None)
                out.value_locs.pop(k, None)
                continue
            out[k] = merge_trees(out[k], v) if k in out else v
            out.key_locs[k] = over.key_locs[k]
            out.value_locs[k] = over.value_locs[k]
        return out
    return over


def strip_nulls(tree: Any) -> Any:
    """``key: null`` in a file that overrides nothing just means "absent"."""
    if isinstance(tree, YMap):
        for k in [k for k, v in tree.items() if v is None]:
            del tree[k]
        for v in tree.values():
            strip_nulls(v)
    elif isinstance(tree, YList):
        for v in tree:
            strip_nulls(v)
    return tree


def _load_chain(path: Path, seen: tuple[Path, ...], via: Loc | None, roots: Sequence[Path]) -> tuple[YMap, list[Path]]:
    real = path.resolve()
    if real in seen:
        chain = " -> ".join(display_path(p) for p in (*seen, real))
        raise PipelineError.at(via or Loc(display_path(path)), f"include cycle: {chain}", "include-cycle")
    if len(seen) >= MAX_EXTENDS_DEPTH:
        raise PipelineError.at(via or Loc(display_path(path)), f"extends/include nested deeper than {MAX_EXTENDS_DEPTH} "
                               "files", "include-depth")
    return _resolve_chain(load_yaml(path, display_path(path)), path, seen, roots)


# top-level keys only a scene file has (the scene layer's SceneFile is above this one: named here)
_SCENE_KEYS = {"camera", "lights", "materials", "objects", "ambient", "background", "environment"}


def _not_a_scene(tree: YMap) -> None:
    """A scene given where a pipeline goes (``rgraph render scene.yaml pipeline``) is one line saying so,
    not an unknown-key error for each of its keys."""
    keys = {str(k) for k in tree}
    if keys & _SCENE_KEYS and not keys & PIPELINE_KEYS:
        found = ", ".join(sorted(keys & _SCENE_KEYS))
        raise PipelineError.at(tree.loc, f"this is a scene file ({found}), not a pipeline: give it as the SCENE "
                               "argument (rgraph render PIPELINE SCENE)", "wrong-file-kind")


def _resolve_chain(tree: Any, path: Path, seen: tuple[Path, ...], roots: Sequence[Path]) -> tuple[YMap, list[Path]]:
    """Merge what ``tree`` (read from ``path``) extends and includes under it; ``path`` anchors relative names."""
    if not isinstance(tree, YMap):
        raise PipelineError.at(getattr(tree, "loc", Loc(display_path(path), 1, 1)) or Loc(display_path(path), 1, 1),
                               "a pipeline file must be a mapping at the top level", "wrong-type")
    _not_a_scene(tree)
    real = path.resolve()
    files = [real]
    merged: Any = YMap(tree.loc)
    bases: list[tuple[Any, Loc]] = []
    ext = tree.get("extends")
    if ext is not None:
        bases.append((ext, tree.value_locs["extends"]))
    inc = tree.get("include")
    if inc is not None:
        if not isinstance(inc, YList):
            raise PipelineError.at(tree.value_locs["include"], "'include' must be a list of file names", "wrong-type")
        bases.extend((item, inc.item_locs[i]) for i, item in enumerate(inc))
    for ref, loc in bases:
        if not isinstance(ref, str) or not ref:
            raise PipelineError.at(loc, f"expected a file name, got {ref!r}", "bad-include")
        target = (path.parent / ref)
        if not is_file(target):
            found = find_builtin(ref, BUILTIN_PIPELINES)
            if found is None:
                raise PipelineError.at(loc, f"cannot find included pipeline {ref!r}", "bad-include")
            target = found
        if not inside(target, roots):
            raise PipelineError.at(loc, f"{ref!r} is outside the pipeline's folder and the built-in pipelines; "
                                        "allow its folder with `rgraph --allow-path DIR COMMAND ...` (before the command)",
                                   "include-escape")
        sub, sub_files = _load_chain(target, (*seen, real), loc, roots)
        merged = merge_trees(merged, sub)
        files.extend(sub_files)
        if len(files) > MAX_INCLUDED_FILES:  # depth is bounded; so is width (20 x 20 x 20 includes: a minute)
            raise PipelineError.at(loc, f"the pipeline reads more than {MAX_INCLUDED_FILES} files through extends and "
                                   "include (a file counts each time it is included)", "include-depth")
    own = YMap(tree.loc)
    for k, v in tree.items():
        if k in ("extends", "include"):
            continue
        own[k] = v
        own.key_locs[k] = tree.key_locs[k]
        own.value_locs[k] = tree.value_locs[k]
    if not bases:
        return own, files  # nulls stay: they delete keys when this file is merged onto a base
    return merge_trees(merged, own), files


# ------------------------------------------------------------------ loading


@dataclass
class LoadedPipeline:
    """A validated pipeline with the located tree its values came from."""

    model: Pipeline
    tree: YMap
    path: Path
    files: list[Path] = field(default_factory=list)

    @property
    def display(self) -> str:
        return display_path(self.path)

    def loc(self, *path: Any, key: bool = False) -> Loc:
        return locate(self.tree, path, key=key) or self.tree.loc

    def shader_roots(self, defining_file: str | None = None) -> list[Path]:
        """Folders searched for shader files: the defining file's, its ``shaders/``s, then built-ins."""
        roots: list[Path] = []
        files = list(self.files)
        if defining_file is not None:
            files.insert(0, Path(defining_file).resolve())
        for f in files:
            d = f.parent
            for cand in (d, d / "shaders", d.parent / "shaders"):
                if is_dir(cand) and cand.resolve() not in roots:
                    roots.append(cand.resolve())
        if is_dir(BUILTIN_SHADERS) and BUILTIN_SHADERS.resolve() not in roots:
            roots.append(BUILTIN_SHADERS.resolve())
        return roots


def load_pipeline(source: str | Path | Mapping[str, Any] | Pipeline, *, base_dir: str | Path | None = None,
                  name: str = "<pipeline>", allow_paths: Sequence[str | Path] = ()) -> LoadedPipeline:
    """Read a pipeline (resolving ``extends``/``include`` and built-in names) and validate it.

    ``source`` is a file, a built-in pipeline's name, or the pipeline itself as a mapping or a
    :class:`~rgraph.lang.model.Pipeline`; then ``extends``, ``include`` and shaders resolve against
    ``base_dir`` (the working directory by default) and messages locate values by key path, named ``name``
    (``<pipeline>:passes.blur.repeat.count``).

    ``extends`` and ``include`` may name files in the pipeline's folder tree, built-in pipelines, and files
    under ``allow_paths``: nothing else on the machine is read (nor quoted in an error).
    """
    allowed = [Path(p).resolve() for p in allow_paths]
    if isinstance(source, (Mapping, Pipeline)):
        data = source.model_dump(mode="json", exclude_unset=True) if isinstance(source, Pipeline) else dict(source)
        anchor = Path(base_dir or Path.cwd()) / name
        roots = [anchor.parent.resolve(), BUILTIN_PIPELINES.resolve(), *allowed]
        tree, files = _resolve_chain(data_tree(data, name), anchor, (), roots)
        return LoadedPipeline(model=validate_tree(Pipeline, tree, name), tree=tree, path=Path(name), files=files)
    p = Path(source)
    if not is_file(p):
        found = find_builtin(str(source), BUILTIN_PIPELINES)
        if found is None:
            why = why_not_a_file(str(source), "pipeline file")
            hint = not_found_hint(str(source), "pipeline", BUILTIN_PIPELINES, "scene", BUILTIN_SCENES) \
                if why.startswith("no such") else ""
            raise YAMLError.at(Loc(str(source) or "''"), why + hint, "io")
        p = found
    tree, files = _load_chain(p, (), None, [p.resolve().parent, BUILTIN_PIPELINES.resolve(), *allowed])
    model = validate_tree(Pipeline, tree, display_path(p))
    return LoadedPipeline(model=model, tree=tree, path=p, files=files)
