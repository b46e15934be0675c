"""Loading pipeline and scene files: ``extends``/``include`` merging and pydantic errors with locations."""

from __future__ import annotations

import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence, Type, TypeVar

import pydantic
from pydantic import BaseModel

from ..core.errors import Diagnostic, Loc, PipelineError, RGraphError, YAMLError
from .expr import suggest
from .yaml_tree import YList, YMap, load_yaml, locate

__all__ = [
    "LoadedPipeline", "load_pipeline", "validate_tree", "merge_trees", "ROOT", "BUILTIN_PIPELINES",
    "BUILTIN_SHADERS", "BUILTIN_SCENES", "find_builtin",
]

ROOT = Path(__file__).resolve().parents[2]
BUILTIN_PIPELINES = ROOT / "pipelines"
BUILTIN_SHADERS = ROOT / "shaders"
BUILTIN_SCENES = ROOT / "scenes"

M = TypeVar("M", bound=BaseModel)


def find_builtin(name: str, folder: Path) -> Path | None:
    """``name`` as given, or ``folder/name[.yaml]`` for built-in pipelines and scenes."""
    p = Path(name)
    if p.is_file():
        return p
    for cand in (folder / name, folder / f"{name}.yaml"):
        if cand.is_file():
            return cand
    return None


def display_path(p: Path) -> str:
    """A short path for messages: relative to the working directory when inside it."""
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)


# ------------------------------------------------------------------ merging


def merge_trees(base: Any, over: Any) -> Any:
    """Deep-merge ``over`` onto ``base``: mappings merge by key, ``null`` deletes, anything else replaces."""
    if isinstance(base, YMap) and isinstance(over, YMap):
        out = YMap(over.loc)
        for k, v in base.items():
            out[k] = v
            out.key_locs[k] = base.key_locs[k]
            out.value_locs[k] = base.value_locs[k]
        for k, v in over.items():
            if v is None:
                out.pop(k, None)
                out.key_locs.pop(k, None)
                out.value_locs.pop(k, None)
                continue
            out[k] = merge_trees(out[k], v) if k in out else v
            out.key_locs[k] = over.key_locs[k]
            out.value_locs[k] = over.value_locs[k]
        return out
    return over


def _strip_nulls(tree: Any) -> Any:
    """``key: null`` in a file that overrides nothing just means "absent"."""
    if isinstance(tree, YMap):
        for k in [k for k, v in tree.items() if v is None]:
            del tree[k]
        for v in tree.values():
            _strip_nulls(v)
    elif isinstance(tree, YList):
        for v in tree:
            _strip_nulls(v)
    return tree


def _load_chain(path: Path, seen: tuple[Path, ...], via: Loc | None) -> tuple[YMap, list[Path]]:
    real = path.resolve()
    if real in seen:
        chain = " -> ".join(display_path(p) for p in (*seen, real))
        raise PipelineError.at(via or Loc(display_path(path)), f"include cycle: {chain}", "include-cycle")
    tree = load_yaml(path, display_path(path))
    if not isinstance(tree, YMap):
        raise PipelineError.at(getattr(tree, "loc", Loc(display_path(path), 1, 1)) or Loc(display_path(path), 1, 1),
                               "a pipeline file must be a mapping at the top level", "wrong-type")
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
        if not target.is_file():
            found = find_builtin(ref, BUILTIN_PIPELINES)
            if found is None:
                raise PipelineError.at(loc, f"cannot find included pipeline {ref!r}", "bad-include")
            target = found
        sub, sub_files = _load_chain(target, (*seen, real), loc)
        merged = merge_trees(merged, sub)
        files.extend(sub_files)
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


# --------------------------------------------------------- pydantic errors


def _unwrap(tp: Any) -> list[Any]:
    """The concrete types behind Annotated/Optional/Union."""
    origin = typing.get_origin(tp)
    if origin is typing.Annotated:
        return _unwrap(typing.get_args(tp)[0])
    if origin in (typing.Union, types.UnionType):
        out: list[Any] = []
        for a in typing.get_args(tp):
            out.extend(_unwrap(a))
        return out
    return [tp]


def _model_for_tag(candidates: list[Any], tag: Any) -> Any | None:
    from .model import RESOURCE_TAGS

    if tag in RESOURCE_TAGS:
        return RESOURCE_TAGS[tag]
    for c in candidates:
        if isinstance(c, type) and issubclass(c, BaseModel):
            kind = c.model_fields.get("kind")
            if kind is not None and typing.get_args(kind.annotation) == (tag,):
                return c
    return None


def _fields_at(root: Type[BaseModel], loc: Sequence[Any]) -> list[str]:
    """Field names of the model that ``loc`` (minus its last part) points into."""
    types: list[Any] = [root]
    for part in loc[:-1]:
        nxt: list[Any] = []
        for tp in types:
            for t in _unwrap(tp):
                origin = typing.get_origin(t)
                if isinstance(t, type) and issubclass(t, BaseModel):
                    if isinstance(part, str) and part in t.model_fields:
                        nxt.append(t.model_fields[part].annotation)
                elif origin is dict:
                    nxt.append(typing.get_args(t)[1])
                elif origin in (list, tuple):
                    args = typing.get_args(t)
                    if args:
                        nxt.append(args[0])
        if not nxt:
            # maybe a union tag: choose the member it names
            cands = [t for tp in types for t in _unwrap(tp)]
            m = _model_for_tag(cands, part)
            if m is None:
                continue
            nxt = [m]
        types = nxt
    for tp in types:
        for t in _unwrap(tp):
            if isinstance(t, type) and issubclass(t, BaseModel):
                return list(t.model_fields)
    return []


def _clean_msg(msg: str) -> str:
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix):]
    return msg


def _pydantic_diag(err: Any, tree: Any, root: Type[BaseModel], file: str) -> Diagnostic:
    loc = list(err["loc"])
    typ = err["type"]
    ctx = err.get("ctx") or {}
    inp = err.get("input")
    fallback = getattr(tree, "loc", None) or Loc(file, 1, 1)
    if "[key]" in loc:
        i = loc.index("[key]")
        where = locate(tree, loc[:i], key=True) or fallback
        return Diagnostic(where, "error", f"invalid name {loc[i - 1]!r}: {_clean_msg(err['msg'])}", "bad-name")
    if typ == "extra_forbidden":
        key = loc[-1]
        where = locate(tree, loc, key=True) or fallback
        fields = _fields_at(root, loc)
        hint = suggest(str(key), fields) if fields else ""
        allowed = f"; allowed: {', '.join(fields)}" if fields and not hint else ""
        return Diagnostic(where, "error", f"unknown key {key!r}{hint}{allowed}", "unknown-key")
    if typ == "missing":
        where = locate(tree, loc[:-1]) or fallback
        return Diagnostic(where, "error", f"missing required key {loc[-1]!r}", "missing-key")
    if typ in ("union_tag_invalid", "union_tag_not_found"):
        disc = str(ctx.get("discriminator", "")).strip("'")
        tag = ctx.get("tag")
        node = _node_at(tree, loc)
        if disc.startswith("_resource_tag") or disc == "_resource_tag()" or disc == "":
            # our callable discriminator on resources: decide which key is wrong
            from .model import RESOURCE_TAGS

            types = sorted({t.split(":")[0] for t in RESOURCE_TAGS})
            rtype = node.get("type") if isinstance(node, dict) else None
            if rtype not in types:
                key = "type"
                msg = (f"missing required key 'type'" if rtype is None
                       else f"unknown resource type {rtype!r}{suggest(str(rtype), types)}; expected one of {', '.join(types)}")
                rule = "missing-key" if rtype is None else "bad-enum"
            else:
                key = "generator"
                gens = [t.split(":")[1] for t in RESOURCE_TAGS if t.startswith(f"{rtype}:")]
                gen = node.get("generator")
                msg = f"unknown {rtype} generator {gen!r}{suggest(str(gen), gens)}; expected one of {', '.join(gens)}"
                rule = "bad-enum"
            where = locate(tree, [*loc, key]) or fallback
            return Diagnostic(where, "error", msg, rule)
        if typ == "union_tag_not_found":
            where = locate(tree, loc) or fallback
            return Diagnostic(where, "error", f"missing required key {disc!r}", "missing-key")
        expected = ctx.get("expected_tags", "")
        where = locate(tree, [*loc, disc]) or fallback
        return Diagnostic(where, "error", f"unknown {disc} {tag!r}; expected one of {expected}", "bad-enum")
    where = locate(tree, loc) or fallback
    if typ == "bad_enum":
        return Diagnostic(where, "error", err["msg"], "bad-enum")
    if typ in ("float_parsing", "int_parsing", "bool_parsing", "float_type", "int_type", "bool_type", "string_type"):
        want = {"float": "a number", "int": "an integer", "bool": "a boolean", "string": "a string"}[typ.split("_")[0]]
        return Diagnostic(where, "error", f"expected {want}, got {inp!r}", "wrong-type")
    if typ in ("literal_error", "enum"):
        expected = ctx.get("expected", "")
        return Diagnostic(where, "error", f"expected one of {expected}, got {inp!r}", "bad-enum")
    if typ == "string_pattern_mismatch":
        return Diagnostic(where, "error", f"invalid value {inp!r}: must match {ctx.get('pattern')}", "bad-name")
    if typ == "wrong_type" or typ.endswith("_type") or typ.endswith("_parsing") or typ.startswith("int_from"):
        msg = err["msg"] if typ == "wrong_type" else f"{_clean_msg(err['msg'])}, got {type(inp).__name__} {inp!r}"
        return Diagnostic(where, "error", msg[0].lower() + msg[1:] if msg else msg, "wrong-type")
    return Diagnostic(where, "error", _lower(_clean_msg(err["msg"])), "invalid-value")


def _lower(s: str) -> str:
    return s[:1].lower() + s[1:]


def _node_at(tree: Any, loc: Sequence[Any]) -> Any:
    node = tree
    for part in loc:
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
    return node


def _dedupe(errors: list[Any]) -> list[Any]:
    """Keep one error per location: pydantic may report every union branch."""
    seen: set[tuple[Any, ...]] = set()
    out = []
    for e in errors:
        key = tuple(p for p in e["loc"] if not (isinstance(p, str) and (":" in p or p in ("raster", "fullscreen", "compute"))))
        if key in seen:
            continue
        seen.add(key)
        out.append(e)
    return out


def validate_tree(model: Type[M], tree: Any, file: str, error: type[RGraphError] = PipelineError) -> M:
    """Validate a located tree; every pydantic error becomes a located diagnostic."""
    try:
        return model.model_validate(tree)
    except pydantic.ValidationError as exc:
        diags = [_pydantic_diag(e, tree, model, file) for e in _dedupe(exc.errors())]
        diags.sort(key=lambda d: (d.loc.file, d.loc.line, d.loc.col))
        raise error(diags) from None


# ------------------------------------------------------------------ loading


@dataclass
class LoadedPipeline:
    """A validated pipeline with the located tree its values came from."""

    model: Any  # _model.Pipeline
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
                if cand.is_dir() and cand.resolve() not in roots:
                    roots.append(cand.resolve())
        if BUILTIN_SHADERS.is_dir() and BUILTIN_SHADERS.resolve() not in roots:
            roots.append(BUILTIN_SHADERS.resolve())
        return roots


def load_pipeline(path: str | Path) -> LoadedPipeline:
    """Read a pipeline (resolving ``extends``/``include`` and built-in names) and validate it."""
    from .model import Pipeline

    p = Path(path)
    if not p.is_file():
        found = find_builtin(str(path), BUILTIN_PIPELINES)
        if found is None:
            raise YAMLError.at(Loc(str(path)), "no such pipeline file (nor a built-in pipeline of that name)", "io")
        p = found
    tree, files = _load_chain(p, (), None)
    tree = _strip_nulls(tree)
    model = validate_tree(Pipeline, tree, display_path(p))
    return LoadedPipeline(model=model, tree=tree, path=p, files=files)

