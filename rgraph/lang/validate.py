"""Validation of located trees by pydantic models: every pydantic error becomes one located diagnostic
(``unknown key 'x'; did you mean 'y'?`` at the key, ``expected a number`` at the value, ...)."""

from __future__ import annotations

import types
import typing
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

import pydantic
from pydantic import BaseModel

from ..core.errors import Diagnostic, Loc, PipelineError, RGraphError
from ..core.pass_kinds import PASS_KINDS
from .expr import suggest
from .model_resources import RESOURCE_TAGS
from .yaml_tree import locate

__all__ = ["validate_tree"]

M = TypeVar("M", bound=BaseModel)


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


_PASS_KINDS = tuple(PASS_KINDS)  # the pass union's tags (pydantic puts them in error locations)


def _model_for_tag(candidates: list[Any], tag: Any) -> Any | None:
    if tag in RESOURCE_TAGS:
        return RESOURCE_TAGS[tag]
    for c in candidates:
        if isinstance(c, type) and issubclass(c, BaseModel):
            kind = c.model_fields.get("kind")
            if kind is not None and typing.get_args(kind.annotation) == (tag,):
                return c
    return None


def _is_container(t: Any) -> bool:
    return (isinstance(t, type) and issubclass(t, BaseModel)) or typing.get_origin(t) in (dict, list, tuple)


def _fields_at(root: type[BaseModel], loc: Sequence[Any]) -> list[str]:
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
        if not any(_is_container(t) for tp in nxt for t in _unwrap(tp)):
            # maybe a union tag: choose the member it names (`compute` in passes.x.compute.dispatch is the
            # compute-pass branch, not the pass's `compute:` file name, a string with nothing inside)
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


def _kinds_with_field(loc: Sequence[Any], key: str) -> str:
    """For a pass key another kind of pass has (``fragment:`` under ``kind: compute``): which kinds."""
    tag = next((p for p in loc if isinstance(p, str) and p in _PASS_KINDS), None)
    if tag is None:
        return ""
    have = [k for k in _PASS_KINDS if k != tag and key in _pass_model(k).model_fields]
    if not have:
        return ""
    return f" for a {tag} pass: {key!r} belongs to {' and '.join(have)} passes (is its kind: right?)"


def _clean_msg(msg: str) -> str:
    for prefix in ("Value error, ", "Assertion failed, "):
        if msg.startswith(prefix):
            msg = msg[len(prefix):]
    return msg


@dataclass(frozen=True)
class _Err:
    """One pydantic error with what its message is made of: the located tree (where things are), the root model
    (which keys a place allows) and where to point when the error's place is not in the tree."""

    err: Any
    tree: Any
    root: type[BaseModel]
    fallback: Loc

    @property
    def loc(self) -> list[Any]:
        return list(self.err["loc"])

    @property
    def type(self) -> str:
        return str(self.err["type"])

    @property
    def ctx(self) -> dict[str, Any]:
        return dict(self.err.get("ctx") or {})

    @property
    def input(self) -> Any:
        return self.err.get("input")

    @property
    def where(self) -> Loc:
        """The value's location in the file."""
        return locate(self.tree, self.loc) or self.fallback

    def field(self, default: str = "") -> str:
        """The innermost key of the error's place (not a list index): the name the message gives."""
        return next((str(p) for p in reversed(self.loc) if isinstance(p, str)), default)


def _pydantic_diag(err: Any, tree: Any, root: type[BaseModel], file: str) -> Diagnostic:
    """One pydantic error as one located diagnostic: an invalid mapping key first (its place holds ``[key]``,
    whatever the type), then the handler of its type (:data:`_BY_TYPE`), else those of families of types."""
    e = _Err(err, tree, root, getattr(tree, "loc", None) or Loc(file, 1, 1))
    if "[key]" in e.loc:
        return _bad_key_diag(e)
    return _BY_TYPE.get(e.type, _other_diag)(e)


def _bad_key_diag(e: _Err) -> Diagnostic:
    """A mapping key that is no valid name (a pass or resource called ``1x``): at the key."""
    loc = e.loc
    i = loc.index("[key]")
    where = locate(e.tree, loc[:i], key=True) or e.fallback
    return Diagnostic(where, "error", f"invalid name {loc[i - 1]!r}: {_clean_msg(e.err['msg'])}", "bad-name")


def _unknown_key_diag(e: _Err) -> Diagnostic:
    """At the key: did you mean, or the kinds of pass that have it, or else every key allowed there."""
    key = e.loc[-1]
    where = locate(e.tree, e.loc, key=True) or e.fallback
    fields = _fields_at(e.root, e.loc)
    hint = suggest(str(key), fields) if fields else ""
    other = _kinds_with_field(e.loc, str(key)) if not hint else ""
    allowed = f"; allowed: {', '.join(fields)}" if fields and not hint and not other else ""
    return Diagnostic(where, "error", f"unknown key {key!r}{hint}{other}{allowed}", "unknown-key")


def _missing_diag(e: _Err) -> Diagnostic:
    """At the mapping that lacks the key; a fixed-length list (groups: [x, y, z]) given too few items says so."""
    loc = e.loc
    where = locate(e.tree, loc[:-1]) or e.fallback
    if isinstance(loc[-1], int):
        n = loc[-1]
        return Diagnostic(where, "error", f"{e.field('the list')!r} has {n} item{'s' if n != 1 else ''}, too few: "
                          f"item {n + 1} is missing", "missing-key")
    return Diagnostic(where, "error", f"missing required key {loc[-1]!r}", "missing-key")


def _union_tag_diag(e: _Err) -> Diagnostic:
    return _union_diag(e.type, e.loc, e.ctx, e.tree, e.fallback)


def _bad_enum_diag(e: _Err) -> Diagnostic:
    return Diagnostic(e.where, "error", e.err["msg"], "bad-enum")


def _scalar_type_diag(e: _Err) -> Diagnostic:
    """A number, integer, boolean or string expected: said in those words, not pydantic's."""
    want = {"float": "a number", "int": "an integer", "bool": "a boolean", "string": "a string"}[e.type.split("_")[0]]
    return Diagnostic(e.where, "error", f"expected {want}, got {e.input!r}", "wrong-type")


def _choice_diag(e: _Err) -> Diagnostic:
    return Diagnostic(e.where, "error", f"expected one of {e.ctx.get('expected', '')}, got {e.input!r}", "bad-enum")


def _pattern_diag(e: _Err) -> Diagnostic:
    return Diagnostic(e.where, "error", f"invalid value {e.input!r}: must match {e.ctx.get('pattern')}", "bad-name")


def _container_diag(e: _Err) -> Diagnostic:
    """A list or a mapping expected, the value shown as the file spells it (null, true)."""
    want = "a list" if e.type in ("list_type", "tuple_type") else "a mapping"
    return Diagnostic(e.where, "error", f"{e.field()!r} must be {want}, got {_yaml_value(e.input)}", "wrong-type")


def _other_diag(e: _Err) -> Diagnostic:
    """The types no handler names: other wrong types, bounds, too long a list, and pydantic's own message."""
    typ = e.type
    if typ == "wrong_type" or typ.endswith("_type") or typ.endswith("_parsing") or typ.startswith("int_from"):
        return _wrong_type_diag(e)
    if typ in _BOUNDS and e.field():
        return _bound_diag(e)
    if typ == "too_long" and e.field():
        return _too_long_diag(e)
    return Diagnostic(e.where, "error", _lower(_clean_msg(e.err["msg"])), "invalid-value")


def _wrong_type_diag(e: _Err) -> Diagnostic:
    """Pydantic's message, lower-cased, with the type and value given (ours, ``wrong_type``, says them already)."""
    if e.type == "wrong_type":
        msg = e.err["msg"]
    else:
        msg = f"{_clean_msg(e.err['msg'])}, got {type(e.input).__name__} {e.input!r}"
    return Diagnostic(e.where, "error", _lower(msg), "wrong-type")


def _too_long_diag(e: _Err) -> Diagnostic:
    """At the list's key: how many items it may hold and how many it has."""
    where = locate(e.tree, e.loc, key=True) or e.where
    return Diagnostic(where, "error", f"{e.field()!r} holds at most {e.ctx.get('max_length')} items, got "
                      f"{e.ctx.get('actual_length')}", "invalid-value")


def _bound_diag(e: _Err) -> Diagnostic:
    """A number out of its field's bound (``ge``, ``lt``, ...): the comparison, the bound and the value."""
    op, key = _BOUNDS[e.type]
    limit = e.ctx.get(key)
    shown = f"{limit:g}" if isinstance(limit, float) else limit
    return Diagnostic(e.where, "error", f"{e.field()!r} must be {op} {shown}, got {_yaml_value(e.input)}",
                      "invalid-value")


# the handler of each pydantic error type that has one of its own
_BY_TYPE: dict[str, Callable[[_Err], Diagnostic]] = {
    "extra_forbidden": _unknown_key_diag, "missing": _missing_diag,
    "union_tag_invalid": _union_tag_diag, "union_tag_not_found": _union_tag_diag,
    "bad_enum": _bad_enum_diag, "literal_error": _choice_diag, "enum": _choice_diag,
    "string_pattern_mismatch": _pattern_diag,
    **dict.fromkeys(("float_parsing", "int_parsing", "bool_parsing", "float_type", "int_type", "bool_type",
                     "string_type", "int_from_float"), _scalar_type_diag),
    **dict.fromkeys(("dict_type", "list_type", "tuple_type", "model_type", "model_attributes_type"), _container_diag),
}


# pydantic's bound errors: the comparison and the ctx key holding the bound
_BOUNDS = {"greater_than": (">", "gt"), "greater_than_equal": (">=", "ge"), "less_than": ("<", "lt"),
           "less_than_equal": ("<=", "le")}


def _yaml_value(v: Any) -> str:
    """A value as the file spells it: null, true, 0.5."""
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v)


def _union_diag(typ: str, loc: list[Any], ctx: dict[str, Any], tree: Any, fallback: Loc) -> Diagnostic:
    """A discriminated union (pass kinds, resource types and generators) with a bad or missing tag."""
    disc = str(ctx.get("discriminator", "")).strip("'")
    tag = ctx.get("tag")
    node = _node_at(tree, loc)
    if disc.startswith("_resource_tag") or disc == "_resource_tag()" or disc == "":
        # our callable discriminator on resources: decide which key is wrong
        types = sorted({t.split(":")[0] for t in RESOURCE_TAGS})
        rtype = node.get("type") if isinstance(node, dict) else None
        if rtype not in types:
            key = "type"
            msg = ("missing required key 'type'" if rtype is None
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
        near = [k for k in node if isinstance(k, str) and suggest(k, [disc])] if isinstance(node, dict) else []
        if near:  # `knid: fullscreen`: the misspelt key, not a missing one
            where = locate(tree, [*loc, near[0]], key=True) or fallback
            return Diagnostic(where, "error", f"unknown key {near[0]!r}{suggest(near[0], [disc])}", "unknown-key")
        where = locate(tree, loc) or fallback
        return Diagnostic(where, "error", f"missing required key {disc!r}", "missing-key")
    expected = ctx.get("expected_tags", "")
    where = locate(tree, [*loc, disc]) or fallback
    return Diagnostic(where, "error", f"unknown {disc} {tag!r}; expected one of {expected}", "bad-enum")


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
        key = tuple(p for p in e["loc"] if not (isinstance(p, str) and (":" in p or p in _PASS_KINDS)))
        if key in seen:
            continue
        seen.add(key)
        out.append(e)
    return out


def _wrong_kind(errors: list[Any], tree: Any) -> tuple[list[Any], list[Diagnostic]]:
    """A pass whose ``kind:`` was changed (fullscreen to compute) but not its keys: one finding at the kind,
    naming the keys of other kinds it has and those of its own it lacks, not a line for each."""
    groups: dict[tuple[Any, ...], list[Any]] = {}
    for e in errors:
        loc = tuple(e["loc"])
        if len(loc) == 4 and loc[0] == "passes" and loc[2] in _PASS_KINDS and e["type"] in ("missing", "extra_forbidden"):
            groups.setdefault(loc[:3], []).append(e)
    out: list[Diagnostic] = []
    dropped: set[int] = set()
    for (_, name, tag), group in groups.items():
        foreign = [str(e["loc"][3]) for e in group
                   if e["type"] == "extra_forbidden" and _kinds_with_field(e["loc"], str(e["loc"][3]))]
        if not foreign:
            continue
        lacking = [str(e["loc"][3]) for e in group if e["type"] == "missing"]
        where = locate(tree, ["passes", name, "kind"]) or tree.loc  # (locate gives at least the tree's own)
        others = [k for k in _PASS_KINDS if k != tag and any(f in _pass_model(k).model_fields for f in foreign)]
        lacks = f" and lacks {', '.join(lacking)}" if lacking else ""
        out.append(Diagnostic(where, "error", f"pass {name!r} is kind {tag} but has {', '.join(foreign)} (keys of "
                              f"{' and '.join(others)} passes){lacks}: is its kind right?", "wrong-kind"))
        dropped |= {id(e) for e in group if e["type"] == "missing" or str(e["loc"][3]) in foreign}
    return [e for e in errors if id(e) not in dropped], out


def _pass_model(kind: str) -> type[BaseModel]:
    from .model import PASS_MODELS

    return PASS_MODELS[kind]


def _misspelt_not_missing(errors: list[Any]) -> list[Any]:
    """``fragmnet: x.frag`` is one mistake: an unknown key (with did-you-mean 'fragment'), not also the
    required ``fragment`` missing beside it."""
    unknown = {(tuple(e["loc"][:-1]), str(e["loc"][-1])) for e in errors if e["type"] == "extra_forbidden"}

    def misspelt(e: Any) -> bool:
        parent, key = tuple(e["loc"][:-1]), e["loc"][-1]
        return isinstance(key, str) and any(p == parent and suggest(k, [key]) for p, k in unknown)

    return [e for e in errors if not (e["type"] == "missing" and misspelt(e))]


def validate_tree(model: type[M], tree: Any, file: str, error: type[RGraphError] = PipelineError) -> M:
    """Validate a located tree; every pydantic error becomes a located diagnostic."""
    try:
        return model.model_validate(tree)
    except pydantic.ValidationError as exc:
        errors, diags = _wrong_kind(_misspelt_not_missing(_dedupe(exc.errors())), tree)
        diags += [_pydantic_diag(e, tree, model, file) for e in errors]
        diags.sort(key=lambda d: (d.loc.file, d.loc.line, d.loc.col, d.loc.path))
        raise error(diags) from None
