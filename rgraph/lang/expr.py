"""A tiny, safe expression language for ``when:`` conditions and ``${...}`` values.

Expressions are parsed with :mod:`ast` and evaluated by walking a whitelist of
node types: literals, dotted names (``ssao.samples``, ``scene.materials``),
arithmetic, comparisons, ``in``, ``and/or/not``, ``x if c else y`` and a few
pure functions. Nothing else (no attribute access on objects, no subscripts
into Python values, no calls outside the whitelist) can run.
"""

from __future__ import annotations

import ast
import difflib
import math
import operator
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from ..core.errors import Loc, PipelineError
from ..core.limits import MAX_EXPR_CHARS, MAX_EXPR_DEPTH, MAX_EXPR_INT_BITS, MAX_EXPR_SEQUENCE

__all__ = ["Deferred", "Expr", "KnownNames", "parse_expr", "interpolation", "is_interpolated", "FUNCTIONS", "suggest"]

_INTERP = re.compile(r"\$\{([^}]*)\}")

FUNCTIONS: dict[str, Callable[..., Any]] = {
    "min": min,
    "max": max,
    "abs": abs,
    "int": int,
    "float": float,
    "bool": bool,
    "round": round,
    "floor": math.floor,
    "ceil": math.ceil,
    "sqrt": math.sqrt,
    "log2": math.log2,  # a mip chain's length: floor(log2(max(output.width, output.height))) + 1
    "clamp": lambda x, lo, hi: max(lo, min(hi, x)),
    "len": len,
}

_BINOPS: dict[type, Callable[[Any, Any], Any]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.FloorDiv: operator.floordiv,
    ast.Mod: operator.mod,
    ast.Pow: operator.pow,
}
_CMPOPS: dict[type, Callable[[Any, Any], bool]] = {
    ast.Eq: operator.eq,
    ast.NotEq: operator.ne,
    ast.Lt: operator.lt,
    ast.LtE: operator.le,
    ast.Gt: operator.gt,
    ast.GtE: operator.ge,
    ast.In: lambda a, b: a in b,
    ast.NotIn: lambda a, b: a not in b,
}


class _TooBig(Exception):
    """An operation would make a value past the expression limits (:mod:`rgraph.core.limits`)."""


def _bounded(v: Any) -> Any:
    """``v`` if within the limits; integers, strings and lists past them are errors, not allocations."""
    if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > MAX_EXPR_INT_BITS:
        raise _TooBig(f"an integer over {MAX_EXPR_INT_BITS} bits")
    if isinstance(v, (str, list)) and len(v) > MAX_EXPR_SEQUENCE:
        raise _TooBig(f"a {type(v).__name__} longer than {MAX_EXPR_SEQUENCE}")
    return v


def _size_of(v: Any) -> float:
    """Bits of an integer, length of a sequence: what a product or power of it grows with."""
    if isinstance(v, bool):
        return 1.0
    if isinstance(v, int):
        return float(max(v.bit_length(), 1))
    if isinstance(v, (str, list)):
        return float(len(v))
    return 0.0


def _binop(op: ast.operator, a: Any, b: Any) -> Any:
    """``a op b``, refused before it is computed when its result would be past the limits."""
    if isinstance(op, ast.Pow) and isinstance(a, int) and isinstance(b, int) and b > 0 and abs(a) > 1:
        if b * math.log2(abs(a)) > MAX_EXPR_INT_BITS:
            raise _TooBig(f"a power over {MAX_EXPR_INT_BITS} bits")
    if isinstance(op, ast.Mult):
        seq, n = (a, b) if isinstance(a, (str, list)) else (b, a)
        if isinstance(seq, (str, list)) and isinstance(n, int) and len(seq) * max(n, 0) > MAX_EXPR_SEQUENCE:
            raise _TooBig(f"a {type(seq).__name__} longer than {MAX_EXPR_SEQUENCE}")
        if isinstance(a, int) and isinstance(b, int) and _size_of(a) + _size_of(b) > MAX_EXPR_INT_BITS + 1:
            raise _TooBig(f"an integer over {MAX_EXPR_INT_BITS} bits")
    if isinstance(op, ast.Add) and isinstance(a, (str, list)) and isinstance(b, (str, list)):
        if len(a) + len(b) > MAX_EXPR_SEQUENCE:
            raise _TooBig(f"a {type(a).__name__} longer than {MAX_EXPR_SEQUENCE}")
    if isinstance(op, ast.Mod) and isinstance(a, str):
        raise TypeError("% on a string (formatting) is not supported")
    return _bounded(_BINOPS[type(op)](a, b))


def _depth(tree: ast.AST) -> int:
    """How deeply nested an expression is (iteratively: a deep tree must not exhaust the stack here)."""
    deepest, todo = 0, [(tree, 1)]
    while todo:
        node, d = todo.pop()
        deepest = max(deepest, d)
        todo.extend((c, d + 1) for c in ast.iter_child_nodes(node))
    return deepest


class Deferred(Exception):
    """Raised by an environment for a name whose value is not known yet (the scene, in ``lint``)."""

    def __init__(self, name: str) -> None:
        super().__init__(name)
        self.name = name


def suggest(name: str, candidates: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` when a close candidate exists, else ``''``."""
    close = difflib.get_close_matches(name, list(candidates), n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _dotted(node: ast.AST) -> str | None:
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        base = _dotted(node.value)
        return f"{base}.{node.attr}" if base else None
    return None


class KnownNames(frozenset[str]):
    """Names an expression may use, plus every name under ``prefixes`` (values of a scene not given)."""

    prefixes: tuple[str, ...]

    def __new__(cls, names: Iterable[str] = (), prefixes: Iterable[str] = ()) -> KnownNames:
        self = super().__new__(cls, names)
        self.prefixes = tuple(prefixes)
        return self

    def __or__(self, other: Iterable[str]) -> KnownNames:  # type: ignore[override]
        return KnownNames(frozenset(self) | frozenset(other), self.prefixes + getattr(other, "prefixes", ()))


@dataclass(frozen=True)
class Expr:
    """A parsed expression with the location of its first character."""

    source: str
    loc: Loc
    tree: ast.Expression

    @property
    def names(self) -> list[tuple[str, int]]:
        """Dotted names used, with their column offset inside the source."""
        out: list[tuple[str, int]] = []

        def visit(n: ast.AST) -> None:
            d = _dotted(n)
            if d is not None and isinstance(n, (ast.Name, ast.Attribute)):
                out.append((d, n.col_offset))
                return
            if isinstance(n, ast.Call):
                for a in n.args:
                    visit(a)
                return
            for child in ast.iter_child_nodes(n):
                visit(child)

        visit(self.tree.body)
        return out

    def check_names(self, known: Iterable[str], rule: str = "unknown-name") -> None:
        """Raise on the first dotted name that is not known (a :class:`KnownNames` may also admit every
        name under some prefixes: the scene's values when no scene is given)."""
        prefixes = known.prefixes if isinstance(known, KnownNames) else ()
        known = known if isinstance(known, frozenset) else set(known)
        for name, col in self.names:
            if name in known or name.startswith(prefixes):
                continue
            raise PipelineError.at(
                self.loc.shifted(col), f"unknown name {name!r} in expression{suggest(name, known)}", rule
            )

    def evaluate(self, env: Mapping[str, Any]) -> Any:
        """Evaluate against a flat mapping of dotted names to values."""
        try:
            return self._eval(self.tree.body, env)
        except (PipelineError, Deferred):
            raise
        except _TooBig as exc:
            raise PipelineError.at(self.loc, f"cannot evaluate {self.source!r}: it would make {exc}", "expression-limit") from None
        except Exception as exc:  # arithmetic on wrong types, division by zero, ...
            raise PipelineError.at(self.loc, f"cannot evaluate {self.source!r}: {exc}", "bad-expression") from None

    def _eval(self, n: ast.AST, env: Mapping[str, Any]) -> Any:
        if isinstance(n, ast.Constant):
            return _bounded(n.value)
        d = _dotted(n)
        if d is not None:
            if d in env:
                return env[d]
            raise PipelineError.at(
                self.loc.shifted(getattr(n, "col_offset", 0)), f"unknown name {d!r} in expression{suggest(d, env)}", "unknown-name"
            )
        if isinstance(n, ast.BoolOp):
            if isinstance(n.op, ast.And):
                val: Any = True
                for v in n.values:
                    val = self._eval(v, env)
                    if not val:
                        return val
                return val
            val = False
            for v in n.values:
                val = self._eval(v, env)
                if val:
                    return val
            return val
        if isinstance(n, ast.UnaryOp):
            v = self._eval(n.operand, env)
            if isinstance(n.op, ast.Not):
                return not v
            if isinstance(n.op, ast.USub):
                return -v  # never larger than v
            if isinstance(n.op, ast.UAdd):
                return +v
        if isinstance(n, ast.BinOp) and type(n.op) in _BINOPS:
            return _binop(n.op, self._eval(n.left, env), self._eval(n.right, env))
        if isinstance(n, ast.Compare):
            left = self._eval(n.left, env)
            for op, comp in zip(n.ops, n.comparators):
                right = self._eval(comp, env)
                if not _CMPOPS[type(op)](left, right):
                    return False
                left = right
            return True
        if isinstance(n, ast.IfExp):
            return self._eval(n.body, env) if self._eval(n.test, env) else self._eval(n.orelse, env)
        if isinstance(n, (ast.List, ast.Tuple)):
            return [self._eval(e, env) for e in n.elts]
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and not n.keywords:
            return _bounded(FUNCTIONS[n.func.id](*[self._eval(a, env) for a in n.args]))
        raise PipelineError.at(self.loc.shifted(getattr(n, "col_offset", 0)), "unsupported expression", "bad-expression")


_ALLOWED = (
    ast.Expression, ast.Constant, ast.Name, ast.Attribute, ast.Load, ast.BoolOp, ast.And, ast.Or,
    ast.UnaryOp, ast.Not, ast.USub, ast.UAdd, ast.BinOp, ast.Compare, ast.IfExp, ast.List, ast.Tuple,
    ast.Call, *_BINOPS, *_CMPOPS,
)


def parse_expr(source: str, loc: Loc) -> Expr:
    """Parse ``source``; errors point at the offending column inside ``loc``'s line."""
    text = source.strip()
    lead = len(source) - len(source.lstrip())
    if not text:
        raise PipelineError.at(loc, "empty expression", "bad-expression")
    if len(text) > MAX_EXPR_CHARS:
        raise PipelineError.at(loc, f"expression longer than {MAX_EXPR_CHARS} characters", "expression-limit")
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        col = (exc.offset - 1 if exc.offset else len(text)) + lead
        raise PipelineError.at(loc.shifted(col), f"invalid expression {text!r}: {exc.msg}", "bad-expression") from None
    except (RecursionError, MemoryError):
        raise PipelineError.at(loc, f"expression nested deeper than {MAX_EXPR_DEPTH} levels", "expression-limit") from None
    if _depth(tree) > MAX_EXPR_DEPTH:
        raise PipelineError.at(loc, f"expression nested deeper than {MAX_EXPR_DEPTH} levels", "expression-limit")
    for node in ast.walk(tree):
        if not isinstance(node, _ALLOWED):
            col = getattr(node, "col_offset", 0) + lead
            raise PipelineError.at(
                loc.shifted(col), f"{type(node).__name__} is not allowed in expressions", "bad-expression"
            )
        if isinstance(node, ast.Attribute) and _dotted(node) is None:
            raise PipelineError.at(loc.shifted(node.col_offset + lead), "attributes only on names", "bad-expression")
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS or node.keywords:
                raise PipelineError.at(
                    loc.shifted(node.col_offset + lead),
                    f"unknown function; allowed: {', '.join(sorted(FUNCTIONS))}",
                    "bad-expression",
                )
    if lead:
        loc = loc.shifted(lead)
    return Expr(text, loc, tree)


def is_interpolated(value: Any) -> bool:
    return isinstance(value, str) and "${" in value


def interpolation(value: str, loc: Loc) -> Callable[[Mapping[str, Any]], Any]:
    """Compile a string with ``${expr}`` parts into a function of the environment.

    A string that is exactly one ``${expr}`` yields the typed value of the
    expression; otherwise the parts are formatted into a string. ``loc`` is the
    location of the string's first character (inside its quotes if quoted).
    """
    parts: list[str | Expr] = []
    pos = 0
    for m in _INTERP.finditer(value):
        if m.start() > pos:
            parts.append(value[pos : m.start()])
        parts.append(parse_expr(m.group(1), loc.shifted(m.start(1))))
        pos = m.end()
    if "${" in value[pos:]:
        raise PipelineError.at(loc.shifted(value.index("${", pos)), "unterminated '${'", "bad-expression")
    if pos < len(value):
        parts.append(value[pos:])
    exprs = [p for p in parts if isinstance(p, Expr)]
    if len(parts) == 1 and exprs:
        only = exprs[0]
        return only.evaluate

    def fmt(env: Mapping[str, Any]) -> str:
        return "".join(p if isinstance(p, str) else str(p.evaluate(env)) for p in parts)

    fmt.exprs = exprs  # type: ignore[attr-defined]
    return fmt


def expressions_in(value: str, loc: Loc) -> list[Expr]:
    """The ``${...}`` expressions inside a string (for name checking)."""
    return [parse_expr(m.group(1), loc.shifted(m.start(1))) for m in _INTERP.finditer(value)]
