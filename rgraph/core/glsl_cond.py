"""Which GLSL lines are live without a GL compiler: ``#if``/``#ifdef``/``#else``/``#endif`` and the
``#define``s they test, for ``rgraph plan`` and ``rgraph lint --no-gl`` (the sampler, image and output
scans) and for the include expander.

The ``#if`` expressions are evaluated by a small parser of the GLSL preprocessor's integer expressions
(GLSL 4.30 section 3.3: integer literals, ``defined``, unary ``+ - ~ !``, ``* / % + - << >> < > <= >=
== != & ^ | && ||`` and parentheses, at C's precedences), with object-like macros expanded and an
undefined name read as 0. An expression it cannot read (a float, a function-like macro, a stray token,
a division by zero) is a located ``[shader-if]`` error, not a guess: the scan would otherwise hide or
show declarations the driver sees differently. Inputs are bounded (expression length, macro expansion,
nesting) so a hostile shader cannot make it hang.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from .errors import Loc, ShaderError

__all__ = ["Conditions", "define_value", "eval_if", "MAX_IF_CHARS", "MAX_IF_TOKENS", "MAX_IF_DEPTH"]

MAX_IF_CHARS = 1000  # one #if expression, as written
MAX_IF_TOKENS = 4096  # after macro expansion
MAX_IF_DEPTH = 64  # parentheses and unary operators nested, and macros expanded inside macros
_MASK, _SIGN = (1 << 64) - 1, 1 << 63  # values are 64-bit signed, as in the C preprocessors GL drivers use

_COND = re.compile(r"^\s*#\s*(ifdef|ifndef|if|elif|else|endif|define|undef)\b(.*)$")
_TOKEN = re.compile(r"\s*(?:(?P<num>0[xX][0-9a-fA-F]+|\d+)[uU]?(?![\w.])|(?P<id>[A-Za-z_]\w*)"
                    r"|(?P<op>&&|\|\||<<|>>|<=|>=|==|!=|[-+*/%()!~<>&^|]))")
_COMMENT = re.compile(r"/\*.*?(?:\*/|$)|//.*$")
_BINARY: dict[str, int] = {"||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7,
                           ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10}
_FUNCTION_LIKE = "\0function-like"  # the value recorded for `#define F(x) ...`


class _Bad(Exception):
    """An expression the evaluator cannot read; the message says why."""


def define_value(v: Any) -> str:
    """A Python define's value as GLSL text (``True`` -> ``1``, ``0.5`` -> ``0.5``, ``2.0`` -> ``2.0``)."""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        r = repr(v)
        return r if ("." in r or "e" in r) else r + ".0"
    return str(v)


def _wrap(v: int) -> int:
    v &= _MASK
    return v - (1 << 64) if v & _SIGN else v


def _tokens(text: str) -> list[str]:
    out, pos, text = [], 0, _COMMENT.sub(" ", text).rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            bad = text[pos:].strip()[:20]
            raise _Bad(f"unexpected {bad!r}" + (" (a #if takes integers only)" if bad[:1].isdigit() or bad[:1] == "." else ""))
        out.append(m.group(m.lastgroup or "op"))
        pos = m.end()
    return out


def _expand(tokens: list[str], defs: Mapping[str, str], hidden: frozenset[str], depth: int) -> list[str]:
    """Macros replaced by their bodies (each not inside itself), ``defined X`` left for the parser."""
    if depth > MAX_IF_DEPTH:
        raise _Bad("macros expand deeper than 64 levels")
    out: list[str] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t == "defined":  # its operand is a name, never expanded
            j = i + (4 if i + 1 < len(tokens) and tokens[i + 1] == "(" else 2)
            out += tokens[i:j]
            i = j
            continue
        body = defs.get(t) if t not in hidden and (t[0].isalpha() or t[0] == "_") else None
        if body == _FUNCTION_LIKE:
            raise _Bad(f"function-like macro {t!r} in #if (the scan does not expand those)")
        if body is not None and len(body) > MAX_IF_CHARS:
            raise _Bad(f"macro {t!r} is longer than {MAX_IF_CHARS} characters")
        out += _expand(_tokens(body), defs, hidden | {t}, depth + 1) if body is not None else [t]
        if len(out) > MAX_IF_TOKENS:
            raise _Bad(f"the expression expands to more than {MAX_IF_TOKENS} tokens")
        i += 1
    return out


class _Parser:
    """Precedence climbing over the expanded tokens; names left after expansion are 0."""

    def __init__(self, tokens: list[str], defs: Mapping[str, str]) -> None:
        self.t, self.i, self.defs, self.depth = tokens, 0, defs, 0
        self.skip = 0  # > 0 inside the unevaluated side of && or ||, where 1 / 0 is no error

    def peek(self) -> str:
        return self.t[self.i] if self.i < len(self.t) else ""

    def take(self, want: str = "") -> str:
        tok = self.peek()
        if not tok or (want and tok != want):
            raise _Bad(f"expected {want!r}" if want else "the expression ends early")
        self.i += 1
        return tok

    def binary(self, floor: int) -> int:
        left = self.unary()
        while self.peek() in _BINARY and _BINARY[self.peek()] >= floor:
            op = self.take()
            if op in ("&&", "||"):  # the right side is parsed, but evaluated only if the left leaves it open (C)
                decided = bool(left) == (op == "||")
                self.skip += decided
                right = self.binary(_BINARY[op] + 1)
                self.skip -= decided
                left = int(bool(left) or bool(right)) if op == "||" else int(bool(left) and bool(right))
            else:
                left = _apply(op, left, self.binary(_BINARY[op] + 1), self.skip > 0)
        return left

    def unary(self) -> int:
        self.depth += 1
        if self.depth > MAX_IF_DEPTH:
            raise _Bad("nested deeper than 64 levels")
        tok = self.take()
        if tok in ("+", "-", "!", "~"):
            v = self.unary()
            out = v if tok == "+" else _wrap(-v) if tok == "-" else int(not v) if tok == "!" else _wrap(~v)
        elif tok == "(":
            out = self.binary(1)
            self.take(")")
        elif tok == "defined":
            paren = self.peek() == "("
            if paren:
                self.take()
            name = self.take()
            if not (name[0].isalpha() or name[0] == "_"):
                raise _Bad("defined takes a macro name")
            if paren:
                self.take(")")
            out = int(name in self.defs)
        elif tok[0].isdigit():
            out = _number(tok)
        elif tok[0].isalpha() or tok[0] == "_":
            out = 0  # an undefined name, as in C
        else:
            raise _Bad(f"unexpected {tok!r}")
        self.depth -= 1
        return out


def _number(tok: str) -> int:
    """A decimal, hexadecimal (``0x``) or octal (leading ``0``) literal, its ``u`` suffix dropped."""
    digits = tok.rstrip("uU")
    try:
        base = 16 if digits[:2].lower() == "0x" else 8 if len(digits) > 1 and digits[0] == "0" else 10
        return _wrap(int(digits, base))
    except ValueError:
        raise _Bad(f"{tok!r} is not an integer") from None


def _apply(op: str, a: int, b: int, unevaluated: bool = False) -> int:
    if op in ("/", "%", "<<", ">>") and unevaluated:
        return 0
    if op in ("/", "%"):
        if b == 0:
            raise _Bad("division by zero")
        q = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)  # C truncates toward zero
        return _wrap(q) if op == "/" else _wrap(a - q * b)
    if op in ("<<", ">>"):
        if not 0 <= b < 64:
            raise _Bad(f"shift by {b}")
        return _wrap(a << b) if op == "<<" else a >> b
    table = {"*": lambda: a * b, "+": lambda: a + b, "-": lambda: a - b, "<": lambda: int(a < b),
             ">": lambda: int(a > b), "<=": lambda: int(a <= b), ">=": lambda: int(a >= b), "==": lambda: int(a == b),
             "!=": lambda: int(a != b), "&": lambda: a & b, "^": lambda: a ^ b, "|": lambda: a | b}
    return _wrap(table[op]())


def eval_if(expr: str, defs: Mapping[str, str], where: Loc) -> bool:
    """The value of a ``#if``/``#elif`` expression; one ``[shader-if]`` error at ``where`` if unreadable."""
    try:
        if len(expr) > MAX_IF_CHARS:
            raise _Bad(f"longer than {MAX_IF_CHARS} characters")
        p = _Parser(_expand(_tokens(expr), defs, frozenset(), 0), defs)
        if not p.t:
            raise _Bad("no expression")
        value = p.binary(1)
        if p.peek():
            raise _Bad(f"unexpected {p.peek()!r}")
        return bool(value)
    except _Bad as exc:
        shown = " ".join(expr.split())[:60]
        raise ShaderError.at(where, f"cannot evaluate #if {shown}: {exc}", "shader-if") from None


class Conditions:
    """Tracks #if/#ifdef/#else/#endif and #define well enough to know which lines are live."""

    def __init__(self, defines: Mapping[str, Any] | None = None) -> None:
        self.defs: dict[str, str] = {k: define_value(v) for k, v in (defines or {}).items()}
        self.stack: list[tuple[bool, bool, Loc | None]] = []  # (parent active, branch taken, where it opened)
        self.active = True

    def feed(self, line: str, where: Loc | None = None) -> bool:
        """Consume a line; True when it was a preprocessor conditional/define line. An ``#if`` inside an
        inactive branch is not evaluated (as in C), only counted. With ``where`` (the expander's own
        reading of a file), an unreadable ``#if`` and an ``#else``/``#elif``/``#endif`` that closes
        nothing are errors there; the scans of already-expanded text pass none."""
        m = _COND.match(line)
        if not m:
            return False
        kw, rest = m.group(1), m.group(2).strip()
        here = where or Loc("<glsl>")
        if kw in ("elif", "else", "endif") and not self.stack:
            if where is not None:
                raise ShaderError.at(where, f"#{kw} without #if", "shader-if")
        elif kw in ("ifdef", "ifndef", "if"):
            if kw == "if":
                cond = self.active and eval_if(rest, self.defs, here)
            else:
                cond = self.active and ((rest.split()[0] in self.defs) if rest else False) == (kw == "ifdef")
            self.stack.append((self.active, cond, where))
            self.active = cond
        elif kw == "elif":
            parent, taken, opened = self.stack[-1]
            cond = parent and not taken and eval_if(rest, self.defs, here)
            self.stack[-1] = (parent, taken or cond, opened)
            self.active = cond
        elif kw == "else":
            parent, taken, opened = self.stack[-1]
            self.active = parent and not taken
            self.stack[-1] = (parent, True, opened)
        elif kw == "endif":
            self.active = self.stack.pop()[0]
        elif self.active and rest:
            self._define(kw, rest)
        return True

    def unterminated(self) -> Loc | None:
        """Where the innermost ``#if`` still open was written (None: every one is closed)."""
        return self.stack[-1][2] if self.stack else None

    def _define(self, kw: str, rest: str) -> None:
        name = re.match(r"\w+", rest)
        if name is None:
            return
        if kw == "undef":
            self.defs.pop(name.group(0), None)
        elif rest[name.end():].startswith("("):
            self.defs[name.group(0)] = _FUNCTION_LIKE
        else:
            self.defs[name.group(0)] = rest[name.end():].strip()
