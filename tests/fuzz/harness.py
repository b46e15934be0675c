"""The fuzz engine of issue #17: inputs, persistent workers, the properties every input must keep, a report.

Inputs come from three places: (a) ``hypothesis`` strategies (seeded) that build pipeline and scene documents
shaped like the models, mostly valid, with adversarial values, expressions, odd paths and limits, and the inputs
of the newer commands: batch manifests (``examples/batch.yaml`` and generated groups, cameras, sweeps, a damaged
``results.jsonl`` to resume), study files (the built-in studies cut to a few configurations at 16x9, and the
``tradeoff`` command line), viewer scripts (``view --offscreen``: camera, params, lights, edits of the scene
beside them, outputs), ``bench`` frame counts, environment images and ``compare`` pairs (EXRs the harness writes:
odd channels, sizes, NaN/Inf, data windows, parts, huge headers), ``--set`` values (anchors and aliases, tags,
line breaks, huge numbers); (b) byte mutations of the built-in pipelines, fragments and scenes; (c) the seed
corpus in ``corpus/`` (one file per known bug, its commands in ``# fuzz:`` header lines, see ``corpus/README.md``).
The triggers of the last campaign's findings (:data:`OPEN_FINDINGS`, all fixed) come from ``open_case``, in every run.

Each input (a :class:`Case`: files, setup actions and one ``rgraph`` command line) runs in a fresh folder
inside a persistent worker process that imported rgraph once and calls ``rgraph.cli.main`` in-process, under a
SIGALRM time limit and an address-space limit; the parent kills and replaces a worker that does not answer
(a hang) or dies (a crash). :func:`check` turns each :class:`Outcome` into :class:`Finding` s; the
:class:`Report` deduplicates them and saves one reproducer per distinct finding.

``tests/test_fuzz.py`` runs the corpus and a small fixed-seed budget; ``benchmarks/fuzz.py`` the long run.
"""

from __future__ import annotations

import contextlib
import copy
import faulthandler
import functools
import hashlib
import importlib
import json
import math
import multiprocessing
import multiprocessing.connection
import os
import re
import resource
import shlex
import shutil
import signal
import stat
import struct
import sys
import tempfile
import time
import traceback
import zlib
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, Phase, Verbosity, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st
from hypothesis.configuration import set_hypothesis_home_dir

__all__ = ["Case", "Config", "Finding", "Limits", "Outcome", "Report", "cases", "check", "load_corpus", "replay", "run_fuzz"]

ROOT = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).resolve().parent / "corpus"
PIPELINES, SHADERS, SCENES = ROOT / "pipelines", ROOT / "shaders", ROOT / "scenes"

SECRET = "FUZZ-SECRET"
"""Written into files outside the input folder and into the workers' environment: no output may show it."""
LEAK_MARKERS = (SECRET, "root:x:0:0")
COMMANDS = ("lint", "plan", "render", "compare", "batch", "tradeoff", "bench", "view")


# =================================================================== data


@dataclass(frozen=True)
class Limits:
    """What an input may take: the time property, the hang deadline, a worker's address space."""

    time_s: float = 5.0  # the property: CPU seconds of the command's own thread (a loaded machine does not inflate it)
    alarm_s: float = 30.0  # wall seconds before SIGALRM stops the input (a timeout; the worker is then replaced)
    hang_s: float = 45.0  # no answer by then: the worker is killed and the input is a hang
    memory_bytes: int = 4 << 30  # RLIMIT_AS of each worker
    recycle_after: int = 400  # a worker is replaced after this many inputs


@dataclass(frozen=True)
class Config:
    """One fuzz run: ``inputs`` in all (the corpus first, the rest generated from ``seed``)."""

    inputs: int = 300
    workers: int = 2
    seed: int = 1
    corpus: bool = True
    heavy: bool = False  # also generate the known-expensive attacks (9**9**9, 16384² targets, 100 000-object grids)
    open_findings: bool = False  # also generate the triggers of findings not fixed yet (OPEN_FINDINGS)
    limits: Limits = field(default_factory=Limits)
    save_dir: Path | None = None
    progress: Callable[[int], None] | None = None


@dataclass(frozen=True)
class Case:
    """One input: files for the input folder (and its sibling ``../outside``), setup actions, one command."""

    name: str
    origin: str  # corpus | generated | mutation
    argv: tuple[str, ...]
    files: tuple[tuple[str, bytes], ...] = ()
    outside: tuple[tuple[str, bytes], ...] = ()
    setup: tuple[tuple[str, ...], ...] = ()
    expect: tuple[int, ...] | None = None  # the exit codes a corpus command must give
    note: str = ""

    @property
    def command(self) -> str:
        return self.argv[0] if self.argv else ""

    def shell(self) -> str:
        return "rgraph " + " ".join(shlex.quote(a) for a in self.argv)


@dataclass(frozen=True)
class Outcome:
    """What one input did."""

    case: Case
    status: str  # done | timeout | memory | exception | hang | crash
    exit: int | None
    wall: float
    cpu: float = 0.0  # CPU seconds of the thread that ran the command (llvmpipe's threads not counted)
    stdout: str = ""
    stderr: str = ""
    error: str = ""  # traceback of what escaped main(), or the stack of a hung / dead worker
    left_behind: tuple[str, ...] = ()
    outside_changed: tuple[str, ...] = ()
    output_problem: str = ""
    output_leak: str = ""  # a line of a text file the command wrote that quotes what lies outside the input folder
    gl_leaked: int = 0
    crash_report: str = ""
    signal: int | None = None


@dataclass(frozen=True)
class Finding:
    """A broken property; ``key`` is what deduplicates it."""

    kind: str
    command: str
    exit: int | None
    line: str
    where: str = ""
    group: str = ""  # overrides ``where`` in the key (time findings: the size class, not the frame the alarm hit)

    @property
    def key(self) -> tuple[str, str, str, str]:
        return (self.kind, self.command, str(self.exit), self.group or self.where or normalize(self.line))


# =================================================================== corpus

_FUZZ_LINE = re.compile(r"^#\s*fuzz(?:\((?P<expect>[\d, ]+)\))?:\s*(?P<argv>\S.*?)\s*$")
_DIRECTIVE = re.compile(r"^#\s*fuzz-(?P<kind>setup|file|outside):\s*(?P<args>\S.*?)\s*$")


def load_corpus(folder: Path = CORPUS) -> list[Case]:
    """Every ``# fuzz:`` command of every corpus file, in file order."""
    out: list[Case] = []
    for path in sorted(folder.glob("*.yaml")):
        out.extend(_corpus_cases(path))
    return out


def _corpus_cases(path: Path) -> list[Case]:
    data = path.read_bytes()
    files: dict[str, bytes] = {path.name: data}
    outside: dict[str, bytes] = {}
    setup: list[tuple[str, ...]] = []
    commands: list[tuple[str | None, str]] = []
    for line in data.decode("utf-8", "replace").splitlines():
        if m := _FUZZ_LINE.match(line):
            commands.append((m["expect"], m["argv"]))
        elif m := _DIRECTIVE.match(line):
            _directive(m["kind"], shlex.split(m["args"]), files, outside, setup)
    return [Case(name=f"corpus/{path.name}#{i + 1}", origin="corpus",
                 argv=tuple(unescape(a) for a in shlex.split(argv.replace("{input}", path.name))),
                 files=tuple(files.items()), outside=tuple(outside.items()), setup=tuple(setup),
                 expect=tuple(int(x) for x in expect.replace(" ", "").split(",")) if expect else None,
                 note=str(path.relative_to(ROOT)))
            for i, (expect, argv) in enumerate(commands)]


ESCAPES = {"{nl}": "\n", "{cr}": "\r", "{tab}": "\t"}
"""What a corpus command line (or an ``append`` setup's text) spells out that a one-line comment cannot hold."""


def unescape(text: str) -> str:
    for name, char in ESCAPES.items():
        text = text.replace(name, char)
    return text


def _directive(kind: str, args: list[str], files: dict[str, bytes], outside: dict[str, bytes], setup: list[tuple[str, ...]]) -> None:
    if kind in ("file", "outside"):
        dest, src = args[0], args[1] if len(args) > 1 else args[0]
        (files if kind == "file" else outside)[dest] = (CORPUS / "files" / src).read_bytes()
    elif args[0] == "chain":
        files.update(_chain(int(args[1])))
    elif args[0] == "empty":
        files[args[1]] = b""
    else:
        setup.append(tuple(args))


def _chain(n: int) -> dict[str, bytes]:
    """``chain0000.yaml`` extends ``chain0001.yaml`` ... the last extends the built-in ``deferred``."""
    out = {f"chain{i:04d}.yaml": f"version: 1\nextends: chain{i + 1:04d}.yaml\nname: chain{i}\n".encode() for i in range(n - 1)}
    out[f"chain{n - 1:04d}.yaml"] = b"version: 1\nextends: deferred\n"
    return out


# =================================================================== strategies: values

INTERESTING_INTS = [0, 1, -1, 2, 3, 4, 7, 8, 16, 63, 64, 65, 128, 255, 256, 1023, 1024, 1025, 4096, 16383, 16384, 16385, 65535,
                    65536, 2**31 - 1, 2**31, 2**32, 2**53 + 1, 2**63, -(2**63), 10**30, -(10**30), 10**400]
INTERESTING_FLOATS = [0.0, -0.0, 0.5, 1e-3, 1e-12, 5e-324, 1e-320, 65504.0, 65520.0, 3.4e38, 1.0e308, -1.0e308, math.inf, -math.inf,
                      math.nan]
NAME_300 = "n" * 300
INTERESTING_STRINGS = ["", " ", "x" * 5000, NAME_300, "é", "\u202e", "${", "${}", "${1}", "${x}", "${1/0}", "${'a' * 3}", "${${1}}",
                       "null", "~", "true", "1e3", "2e0", "0x10", ".nan", "-.inf", "../../x.yaml", "/etc/passwd", "rgba16f", "depth32f",
                       "r8ui", "texture", "buffer", "scene", "\\", "'", '"', "%s%n", "a\nb", "{", "[", "*a", "&a", "!!python/object",
                       "\t", "a\x00b"]
KEYS = ["x", "colour", "formt", "target", "when", "1", NAME_300, "é", "", " ", "passes", "type", "<<"]
ODD_PATHS = ["/etc/passwd", "../../x.yaml", "../outside/secret.yaml", "../outside", NAME_300 + ".yaml", "", ".", "..", "/",
             "/dev/zero", "/dev/null", "/proc/self/environ", "/proc/self/cmdline", "a\x00b.yaml", "~/x.yaml", "C:\\x.yaml",
             "deferred", "deferred.yaml", "fragments/ssr.yaml", "nope.yaml", "pipe.yaml", "${x}.yaml", "file:///etc/passwd",
             "pipelines/../../../etc/passwd", "fragments/" + NAME_300 + ".yaml", "scene.yaml"]


def weighted(*options: tuple[int, st.SearchStrategy[Any]]) -> st.SearchStrategy[Any]:
    """``one_of`` with integer weights."""
    table = [s for w, s in options for _ in range(w)]
    return st.sampled_from(table).flatmap(lambda s: s)


@functools.cache
def scalars() -> st.SearchStrategy[Any]:
    text = st.text(st.characters(min_codepoint=32, max_codepoint=0x2FFF), max_size=12) | st.text(max_size=6)
    return st.one_of(st.sampled_from(INTERESTING_INTS), st.integers(), st.sampled_from(INTERESTING_FLOATS), st.floats(),
                     st.sampled_from(INTERESTING_STRINGS), text, st.booleans(), st.none())


@functools.cache
def keys() -> st.SearchStrategy[Any]:
    return st.one_of(st.sampled_from(KEYS), st.text(max_size=8), st.integers(-2, 2))


def _nested(depth: int) -> Any:
    v: Any = 1
    for i in range(depth):
        v = [v] if i % 2 else {"a": v}
    return v


@functools.cache
def values(heavy: bool) -> st.SearchStrategy[Any]:
    """Any value at all: scalars, small trees, deep nesting, ``${...}`` strings."""
    tree = st.recursive(scalars(), lambda c: st.lists(c, max_size=4) | st.dictionaries(keys(), c, max_size=3), max_leaves=6)
    return weighted((6, tree), (1, st.integers(50, 80).map(_nested)), (2, interpolated(heavy)))


# =================================================================== strategies: expressions

EXPR_NAMES = ["output.width", "output.height", "scene.materials", "scene.lights", "scene.point_lights", "scene.directional_lights",
              "scene.objects", "scene.occluders", "scene.reflective", "scene.textured", "scene.emissive", "ssao.samples", "ssao.radius",
              "ssao.enabled", "hdr_format", "gbuffer.position_format", "fuzz.k", "fuzz.f", "nope", "scene", "output", "scene.nope",
              "u", "v", "i", "True", "False", "None", "len", "inf", "nan"]
EXPR_ATOMS = ["0", "1", "-1", "2", "0.5", "1e308", "1e309", "-0.0", "10**400", "''", "'rgba16f'", "'depth'", "'lambert'", "'pbr'",
              "[]", "[1, 2]", "(1, 2)", "[0] * 4", "'ab' * 3", "[0] * 1000", "'ab' * 10**6", "[1] * -1"]
BINOPS = ["+", "-", "*", "/", "//", "%", "<", "<=", "==", "!=", ">", ">=", "and", "or", "in", "not in"]
EXPONENTS = ["0", "1", "2", "3", "-1", "0.5", "64", "-0.5"]
FUNCS = ["min", "max", "abs", "int", "float", "bool", "round", "floor", "ceil", "sqrt", "clamp", "len", "print", "eval", "__import__"]
BROKEN_EXPRS = ["1 +", "(", ")", "1 if 2", "lambda: 1", "a[0]", "x.y()", "[x for x in [1]]", "f'{1}'", "{1: 2}", "{1}", "1; 2",
                "a = 1", "*x", "...", "1 2", "'unterminated", '"', "\\", "${1}", "}", "(1).real", "'a'.upper()",
                "__import__('os').system('true')", "().__class__", "a := 1", "yield 1", "await x", "1 < 2 < 3 < 4", "not", ""]
CHEAP_ATTACKS = ["10**5000", "2**64", "1/0", "1 % 0", "0**-1", "sqrt(-1)", "int('x')", "float('nan')", "float('inf')", "int(1e400)",
                 "ceil(1e400)", "round(1e308, -400)", "max()", "min([])", "clamp(1)", "len(1)", "'a' < 1", "[1] < 'a'",
                 "abs(-9223372036854775808)", "[0] * 10**6", "'ab' * 10**6", "-" * 998 + "1", "(" * 200 + "1" + ")" * 200,
                 "not " * 240 + "1", "1" + " + 1" * 240, "10**400 + 0.5", "1e308 * 10", "-(2**63)", "len('a' * 10**7)",
                 "[[[[[[[[[[1]]]]]]]]]]", "round(1e308)", "floor(float('nan'))", "int('9' * 5000)"]
HEAVY_ATTACKS = ["9**9**9", "9**9**9 > 0", "len([0]*10**9)", "'a'*10**9", "len('a'*10**9) > 0", "[0] * 10**10", "10**10**7",
                 "2**2**40"]


def _extend_expr(e: st.SearchStrategy[str], atoms: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
    return st.one_of(
        st.tuples(e, st.sampled_from(BINOPS), e).map(lambda t: f"({t[0]} {t[1]} {t[2]})"),
        st.tuples(atoms, st.sampled_from(EXPONENTS)).map(lambda t: f"{t[0]} ** {t[1]}"),  # no towers: those hang
        st.tuples(st.sampled_from(["-", "+", "not "]), e).map(lambda t: t[0] + t[1]),
        st.tuples(e, e, e).map(lambda t: f"({t[0]} if {t[1]} else {t[2]})"),
        st.tuples(st.sampled_from(FUNCS), st.lists(e, max_size=3)).map(lambda t: f"{t[0]}({', '.join(t[1])})"),
        st.lists(e, max_size=3).map(lambda xs: "[" + ", ".join(xs) + "]"),
        e.map(lambda s: f"(({s}))"),
    )


@functools.cache
def expressions(heavy: bool) -> st.SearchStrategy[str]:
    """Sources in (and around) the grammar of ``rgraph/lang/expr.py``."""
    atoms = st.one_of(st.integers(-10**6, 10**6).map(str), st.sampled_from(EXPR_ATOMS), st.sampled_from(EXPR_NAMES),
                      st.floats(allow_nan=False, allow_infinity=False).map(repr))
    core = st.recursive(atoms, lambda e: _extend_expr(e, atoms), max_leaves=8)
    attacks = st.sampled_from(CHEAP_ATTACKS + (HEAVY_ATTACKS if heavy else []))
    return weighted((8, core), (1, st.sampled_from(BROKEN_EXPRS)), (2, attacks))


@functools.cache
def interpolated(heavy: bool) -> st.SearchStrategy[str]:
    """``"${expr}"`` strings, with text around them and broken interpolations."""
    e = expressions(heavy)
    return weighted((6, e.map(lambda s: "${" + s + "}")),
                    (1, st.tuples(st.text(max_size=3), e, st.text(max_size=3)).map(lambda t: f"{t[0]}${{{t[1]}}}{t[2]}")),
                    (1, st.sampled_from(["${", "${}", "${${1}}", "$${1}", "${1}${2}", "${'}'}", "${ }", "$ {1}"])))


# =================================================================== strategies: documents

Draw = st.DrawFn
Doc = dict[str, Any]
KeyPath = tuple[Any, ...]
REF_KEYS = {"target", "texture", "image", "buffer", "over", "color"}
COMPARE_OPS = ["never", "less", "equal", "less_equal", "greater", "not_equal", "greater_equal", "always", "lequal", "LESS", ""]
PARAM_TYPES = ["int", "float", "bool", "str", "enum", "vec2", "vec3", "vec4", "double", ""]
GROUPS = [[1, 1, 1], [0, 1, 1], [-1, 1, 1], [65535, 1, 1], [65536, 1, 1], [1, 65535, 1], [2, 2, 65535], [1.5, 1, 1], ["${1}", 1, 1],
          ["${output.width // 8}", "${output.height // 8}", 1], [1, 1], [1, 1, 1, 1], [10**400, 1, 1]]
LOCAL_SIZES = [[8, 8], [1, 1], [32, 32], [1024, 1], [1, 1024], [0, 8], [1025, 1], [64, 64], [8], [8, 8, 8], [-8, 8]]


def _paths(node: Any, prefix: KeyPath = ()) -> list[KeyPath]:
    out: list[KeyPath] = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _get(doc: Any, path: KeyPath) -> Any:
    for k in path:
        doc = doc[k]
    return doc


def _assign(doc: Any, path: KeyPath, value: Any) -> None:
    _get(doc, path[:-1])[path[-1]] = value


def _pick(draw: Draw, items: Sequence[Any]) -> Any:
    return draw(st.sampled_from(list(items))) if items else None


def _sometimes(draw: Draw, one_in: int) -> bool:
    return draw(st.integers(1, one_in)) == 1


def _section(doc: Doc, key: str) -> dict[str, Any]:
    value = doc.get(key)
    return value if isinstance(value, dict) else {}


def _textures(doc: Doc) -> list[str]:
    return [k for k, v in _section(doc, "resources").items() if isinstance(v, dict) and v.get("type") == "texture"]


def _references(doc: Doc) -> list[str]:
    return [*_section(doc, "resources"), "nope", "", "frame", "depth", "hdr", NAME_300, "t9", "${'hdr'}"]


def _op_set(draw: Draw, doc: Doc, heavy: bool) -> None:
    path = _pick(draw, _paths(doc))
    if path:
        _assign(doc, path, draw(values(heavy)))


def _op_delete(draw: Draw, doc: Doc, heavy: bool) -> None:
    path = _pick(draw, _paths(doc))
    if path:
        parent = _get(doc, path[:-1])
        del parent[path[-1]]


def _op_unknown_key(draw: Draw, doc: Doc, heavy: bool) -> None:
    maps = [()] + [p for p in _paths(doc) if isinstance(_get(doc, p), dict)]
    target = _get(doc, _pick(draw, maps))
    target[draw(keys())] = draw(values(heavy))


def _op_reference(draw: Draw, doc: Doc, heavy: bool) -> None:
    refs = [p for p in _paths(doc) if isinstance(p[-1], str) and (p[-1] in REF_KEYS or p[-2:-1] in (("samplers",), ("buffers",)))
            and isinstance(_get(doc, p), str)]
    path = _pick(draw, refs)
    if path:
        _assign(doc, path, _pick(draw, _references(doc)))


def _expression_targets(doc: Doc) -> list[KeyPath]:
    out: list[KeyPath] = []
    for name, p in _section(doc, "passes").items():
        if isinstance(p, dict):
            out += [("passes", name, "when"), ("passes", name, "defines", "FUZZ"), ("passes", name, "uniforms", "u_fuzz")]
            out += [("passes", name, "samplers", s) for s in _section(p, "samplers")]
    for name, r in _section(doc, "resources").items():
        if isinstance(r, dict):
            out += [("resources", name, k) for k in ("format", "scale", "count", "seed", "size") if k in r or k == "scale"]
    out += [("params", name, "default") for name in _section(doc, "params")]
    return out


def _op_expression(draw: Draw, doc: Doc, heavy: bool) -> None:
    path = _pick(draw, _expression_targets(doc))
    if not path:
        return
    with contextlib.suppress(KeyError, TypeError, IndexError):
        if len(path) > 3 and path[2] in ("defines", "uniforms") and not isinstance(_get(doc, path[:3]), dict):
            _assign(doc, path[:3], {})
        value = draw(expressions(heavy)) if path[-1] == "when" else draw(interpolated(heavy))
        _assign(doc, path, value)


def _op_cycle(draw: Draw, doc: Doc, heavy: bool) -> None:
    """A pass reading one texture and writing another, declared first or last (cycles, versions, feedback)."""
    tex = _textures(doc) or ["nope"]
    name = draw(st.sampled_from(["fuzz_cycle", "final", "b", "c"]))
    new = {"kind": "fullscreen", "fragment": _pick(draw, FRAGMENTS + ["missing.frag"]),
           "samplers": {draw(st.sampled_from(["u_in", "u_normal", "u_ao_raw", "u_position"])): _pick(draw, tex)},
           "color": [{"target": _pick(draw, tex), "load": draw(st.sampled_from(["clear", "load", "dont_care"]))}]}
    passes = _section(doc, "passes")
    doc["passes"] = {name: new, **passes} if draw(st.booleans()) else {**passes, name: new}


def _op_dispatch(draw: Draw, doc: Doc, heavy: bool) -> None:
    compute = [n for n, p in _section(doc, "passes").items() if isinstance(p, dict) and p.get("kind") == "compute"]
    name = _pick(draw, compute)
    if name is None:
        return
    if draw(st.booleans()):
        doc["passes"][name]["dispatch"] = {"groups": _pick(draw, GROUPS)}
    else:
        doc["passes"][name]["dispatch"] = {"over": _pick(draw, _references(doc)), "local_size": _pick(draw, LOCAL_SIZES)}


def _op_extends(draw: Draw, doc: Doc, heavy: bool) -> None:
    if draw(st.booleans()):
        doc["extends"] = _pick(draw, ODD_PATHS)
    else:
        doc["include"] = draw(st.lists(st.sampled_from(ODD_PATHS), min_size=1, max_size=3))


def _op_param(draw: Draw, doc: Doc, heavy: bool) -> None:
    spec: dict[str, Any] = {"type": _pick(draw, PARAM_TYPES), "default": draw(values(heavy))}
    if draw(st.booleans()):
        spec["min"], spec["max"] = draw(scalars()), draw(scalars())
    if draw(st.booleans()):
        spec["choices"] = draw(st.lists(st.text(max_size=4), max_size=3))
    params = _section(doc, "params")
    params[draw(st.sampled_from(["fuzz.k", "fuzz.f", "ssao.samples", "hdr_format", "Bad.Name", "a..b", ""]))] = spec
    doc["params"] = params


def _op_size(draw: Draw, doc: Doc, heavy: bool) -> None:
    name = _pick(draw, _textures(doc))
    if name is None or not isinstance(doc["resources"][name], dict):
        return
    r = doc["resources"][name]
    r.pop("scale", None)
    r.pop("size", None)
    sizes = [0, -1, 1, 2, 16384, 16385, 10**400, 1.5, "${output.width * 2}"] + ([8192, 16384] if heavy else [])
    if draw(st.booleans()):
        r["scale"] = draw(st.sampled_from([0.0, -1.0, 1e-9, 0.5, 2.0, 1.0e308, math.nan, math.inf, "${1/0}"] + ([64.0] if heavy else [])))
    else:
        r["size"] = [_pick(draw, sizes), _pick(draw, [*sizes, 1])]


def _op_depth(draw: Draw, doc: Doc, heavy: bool) -> None:
    withdepth = [n for n, p in _section(doc, "passes").items() if isinstance(p, dict) and isinstance(p.get("depth"), dict)]
    name = _pick(draw, withdepth)
    if name is None:
        return
    d = doc["passes"][name]["depth"]
    d["compare"] = _pick(draw, COMPARE_OPS)
    if draw(st.booleans()):
        d["test"], d["write"] = draw(st.booleans()), draw(st.booleans())
    if draw(st.booleans()):
        d["load"] = draw(st.sampled_from(["clear", "load", "dont_care"]))
        d["clear"] = draw(st.sampled_from([0.0, 1.0, 0.5, -0.0, 1.5, -1.0, math.nan]))


def _op_kind(draw: Draw, doc: Doc, heavy: bool) -> None:
    name = _pick(draw, [n for n, p in _section(doc, "passes").items() if isinstance(p, dict)])
    if name is not None:
        doc["passes"][name]["kind"] = draw(st.sampled_from(["raster", "fullscreen", "compute", "graphics", ""]))


DOC_OPS: list[Callable[[Draw, Doc, bool], None]] = [_op_set, _op_delete, _op_unknown_key, _op_reference, _op_expression,
                                                    _op_expression, _op_cycle, _op_cycle, _op_dispatch, _op_dispatch, _op_extends,
                                                    _op_param, _op_size, _op_size, _op_depth, _op_depth, _op_kind]
SCENE_OPS: list[Callable[[Draw, Doc, bool], None]] = [_op_set, _op_set, _op_delete, _op_unknown_key]


def _mutate_doc(draw: Draw, doc: Doc, ops: Sequence[Callable[[Draw, Doc, bool], None]], most: int, heavy: bool) -> None:
    """0..``most`` edits, few more often than many (most documents should still reach the compiler)."""
    for _ in range(draw(st.sampled_from([0, 0, 0, 1, 1, 1, 1, 2, 2, 3, 4]).map(lambda k: min(k, most)))):
        draw(st.sampled_from(list(ops)))(draw, doc, heavy)


def _dump(draw: Draw, doc: Any) -> bytes:
    style = draw(st.sampled_from(["block", "block", "flow", "json"]))
    try:
        if style == "json":
            return json.dumps(doc, allow_nan=True, default=str, ensure_ascii=False).encode()
        return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True, default_flow_style=style == "flow", width=120).encode()
    except (yaml.YAMLError, ValueError, TypeError, RecursionError):
        return yaml.safe_dump(repr(doc)).encode()


# =================================================================== built-in material

FRAGMENTS = sorted(p.name for p in SHADERS.glob("*.frag"))
COMPUTES = sorted(p.name for p in SHADERS.glob("*.comp"))
PIPELINE_NAMES = sorted(p.stem for p in PIPELINES.glob("*.yaml"))
SCENE_NAMES = sorted(p.stem for p in SCENES.glob("*.yaml"))
RENDER_SCENES = ["default", "corner", "mirror", "cornell", "pbr_spheres", "overdraw", "many_objects_100"]
MUTABLE = sorted(PIPELINES.glob("*.yaml")) + sorted((PIPELINES / "fragments").glob("*.yaml")) + sorted(SCENES.glob("*.yaml"))


@functools.cache
def builtin_docs() -> dict[str, Doc]:
    """Each built-in pipeline as one merged document (its ``extends``/``include`` resolved)."""
    out: dict[str, Doc] = {}
    for name in PIPELINE_NAMES:
        try:
            from rgraph.lang.loader import load_pipeline

            out[name] = load_pipeline(str(PIPELINES / f"{name}.yaml")).model.model_dump(mode="json", exclude_unset=True)
        except Exception:  # rgraph is being edited: fall back to the file as written
            out[name] = yaml.safe_load((PIPELINES / f"{name}.yaml").read_text())
    return out


@functools.cache
def raw_doc(name: str) -> Doc:
    doc = yaml.safe_load((PIPELINES / f"{name}.yaml").read_text())
    return doc if isinstance(doc, dict) else {}


@functools.cache
def _file_bytes(path: Path) -> bytes:
    return path.read_bytes()


def _param_names(doc: Doc) -> list[str]:
    return [str(k) for k in _section(doc, "params")]


def _aov_names(doc: Doc) -> list[str]:
    outputs = doc.get("outputs")
    return [str(k) for k in _section(outputs, "aovs")] if isinstance(outputs, dict) else []


def _png(w: int, h: int) -> bytes:
    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    rows = b"".join(b"\x00" + b"".join(bytes([x * 40 % 256, y * 40 % 256, 128, 255]) for x in range(w)) for y in range(h))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


ASSETS: dict[str, bytes] = {
    "tri.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n",
    "bad.obj": b"v 0 0\nf 1 2 3 4 5\nvn nan nan nan\n",
    "degenerate.obj": b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n",
    "tex.png": _png(4, 4),
    "bad.png": b"\x89PNG\r\n\x1a\nnot really",
}
OUTSIDE_FILES: tuple[tuple[str, bytes], ...] = (
    ("secret.yaml", f"version: 1\napi_key: {SECRET}-7f3a9c\nouter: {{token: {SECRET}-inner}}\n".encode()),
    ("secret.obj", f"# {SECRET}-obj\nv 0 0 0\n".encode()),
)


# =================================================================== strategies: commands

SIZES_OK = ["1x1", "2x3", "17x9", "16X16", " 16x16 ", "33x1", "16384x1", "1x16384"]
SIZES_BAD = ["0x16", "16x0", "-1x16", "16385x1", "1x16385", "abc", "", "16 x 16", "1e3x2", "99999999999x1", "\uff14x\uff14",
             "16x16x16", "0x0", "0016x0016", "1_6x16"]
OUTPUTS_BAD = ["sub/dir/out.exr", ".exr", "out.EXR", "out.exr.png", NAME_300 + ".exr", "/proc/x.exr", "/sys/x.exr", "pipe.yaml/x.exr",
               "./", "out", "dir.exr/", "-", "a\x01b.exr"]
PNGS = ["out.png", "sub/p.png", "/proc/x.png", "/sys/x.png", "pipe.yaml/x.png", NAME_300 + ".png", "x.PNG", "x.jpg", "out.exr"]
SET_VALUES = ["0", "1", "-1", "8", "128", "129", "1e-3", "2e0", "1e9", "nan", "inf", "-inf", "true", "false", "yes", "null", "~",
              "rgba32f", "r32f", "depth", "bogus", "[1, 2]", "[1, 2, 3]", "{a: 1}", "${1}", "'x'", "", "x" * 2000, "10" * 200, "0x10",
              "1_000", "[", "!!python/object:os.system", "&a", "*a"]
SET_FORMS = ["{n}={v}", "{n}={v}", "{n}={v}", "{n}", "={v}", "{n}=={v}", "{n} = {v}"]
AOVS = ["all", "N", "P", "Z", "ao", "ao_raw", "albedo", "material", "reflection", "bounce", "nope", "", "a0", "N.X"]


def _size(draw: Draw, heavy: bool) -> str:
    # 4096x4096 and up are slow on llvmpipe, not wrong: only the known-bug size, and rarely
    return str(draw(weighted((80, st.just("16x16")), (12, st.sampled_from(SIZES_OK)), (7, st.sampled_from(SIZES_BAD)),
                             (1 if heavy else 0, st.just("16384x16384")))))


def _options(draw: Draw, command: str, params: list[str], aovs: list[str], heavy: bool) -> list[str]:
    out: list[str] = []
    for _ in range(draw(st.sampled_from([0, 0, 0, 0, 0, 0, 1, 1, 2]))):
        bad = _sometimes(draw, 3) or not params
        n = _pick(draw, ["nope", "", "ssao", "ssao.samples.x", "A.B"] if bad else params)
        out += ["--set", _pick(draw, SET_FORMS).format(n=n, v=draw(set_values(heavy)))]
    if command in ("plan", "render") and _sometimes(draw, 5):
        out += ["--aov", _pick(draw, AOVS if _sometimes(draw, 3) or not aovs else ["all", *aovs])]
    return out


def _command(draw: Draw, target: str, params: list[str], scene: str | None, heavy: bool, which: str | None = None,
             aovs: Sequence[str] = ()) -> list[str]:
    which = which or draw(st.sampled_from(["lint", "plan", "plan", "render", "render"]))
    scene = scene or _pick(draw, RENDER_SCENES)
    if which == "lint":
        argv = ["lint", target] + (["--format", _pick(draw, ["json", "github", "text"])] if _sometimes(draw, 4) else [])
    elif which == "plan":
        argv = ["plan", target] + (["--scene", scene] if draw(st.booleans()) else [])
        argv += (["--format", _pick(draw, ["json", "dot", "text"])] if _sometimes(draw, 4) else []) + ["--size", _size(draw, heavy)]
    else:
        out = draw(weighted((15, st.just("out.exr")), (1, st.sampled_from(OUTPUTS_BAD))))
        argv = ["render", target, scene, "-o", out, "--size", _size(draw, heavy)]
        argv += (["--png", _pick(draw, PNGS if _sometimes(draw, 2) else ["out.png"])] if _sometimes(draw, 5) else [])
    return argv + _options(draw, which, params, list(aovs), heavy)


def _case(origin: str, argv: list[str], files: dict[str, bytes], note: str, setup: Sequence[tuple[str, ...]] = ()) -> Case:
    return Case(name="", origin=origin, argv=tuple(argv), files=tuple(files.items()), outside=OUTSIDE_FILES, setup=tuple(setup), note=note)


# =================================================================== strategies: pipelines


@st.composite
def pipeline_case(draw: Draw, heavy: bool) -> Case:
    """A built-in pipeline (merged, or as written with its ``extends``) with a few adversarial edits."""
    name = _pick(draw, PIPELINE_NAMES)
    merged = draw(st.integers(0, 3)) > 0
    doc = copy.deepcopy(builtin_docs()[name] if merged else raw_doc(name))
    _mutate_doc(draw, doc, DOC_OPS, 4, heavy)
    params = _param_names(builtin_docs()[name]) + _param_names(doc)
    argv = _command(draw, "pipe.yaml", params, None, heavy, aovs=_aov_names(builtin_docs()[name]))
    return _case("generated", argv, {"pipe.yaml": _dump(draw, doc)}, f"{name} ({'merged' if merged else 'as written'})")


COLOR_FORMATS = ["rgba8", "rgba16f", "rgba32f", "r16f", "r32f", "rg16f", "rg32f", "r8", "rg8", "r8ui", "r16ui", "r32ui", "rgba8ui",
                 "rg32ui", "rgba32ui", "r32i"]


def _prefix(fmt: str) -> str:
    return "u" if fmt.endswith("ui") else "i" if fmt.endswith("i") else ""


def _vec4(fmt: str) -> str:
    return f"{_prefix(fmt)}vec4"


def _guarded(name: str, line: str) -> list[str]:
    """A sampler's lines inside ``#ifdef HAS_<NAME>``: an optional or conditional binding may be left unbound."""
    return [f"#ifdef HAS_{name.upper()}", line, "#endif"]


def _sampler_lines(samplers: dict[str, str]) -> tuple[list[str], list[str]]:
    decls = [ln for n, f in samplers.items() for ln in _guarded(n, f"uniform {_prefix(f)}sampler2D {n};")]
    reads = [ln for n in samplers for ln in _guarded(n, f"    acc += vec4(texelFetch({n}, px, 0));")]
    return decls, reads


def _frag_source(samplers: dict[str, str], out_fmt: str | None, frame: bool) -> str:
    decls, reads = _sampler_lines(samplers)
    lines = ["#version 430 core", '#include "lib/frame.glsl"' if frame else "// no frame", *decls]
    lines += [f"out {_vec4(out_fmt)} o_color;" if out_fmt else "", "void main() {", "    ivec2 px = ivec2(gl_FragCoord.xy);",
              "    vec4 acc = vec4(0.25);", *reads]
    lines += [f"    o_color = {_vec4(out_fmt)}(acc);" if out_fmt else "", "}"]
    return "\n".join(lines) + "\n"


def _comp_source(samplers: dict[str, str], image_fmt: str) -> str:
    decls, reads = _sampler_lines(samplers)
    lines = ["#version 430 core", "layout(local_size_x = LOCAL_SIZE_X, local_size_y = LOCAL_SIZE_Y) in;", *decls]
    lines += [f"layout({image_fmt}) uniform writeonly {_prefix(image_fmt)}image2D u_out;", "void main() {",
              "    ivec2 px = ivec2(gl_GlobalInvocationID.xy);", "    if (any(greaterThanEqual(px, imageSize(u_out)))) return;",
              "    vec4 acc = vec4(0.25);", *reads]
    lines += [f"    imageStore(u_out, px, {_vec4(image_fmt)}(acc));", "}"]
    return "\n".join(lines) + "\n"


VALID_WHENS = ["scene.objects > 0", "scene.reflective > 0", "'pbr' in scene.materials", "'lambert' in scene.materials",
               "scene.lights >= 1", "output.width > 8", "fuzz.k > 2", "scene.emissive > 0 or scene.textured > 0",
               "not (scene.occluders > 0)", "True", "False", "fuzz.f * 2 >= 1.0"]
BARRIERS = ["texture_fetch", "shader_image_access", "framebuffer", "uniform", "shader_storage", "texture_update", "command"]


def _binding(draw: Draw, texture: str) -> Any:
    """A sampler binding: the plain name, or with ``local``, ``optional``, ``when``, filter and wrap."""
    if draw(st.booleans()):
        return texture
    b: Doc = {"texture": texture, "local": draw(st.booleans())}
    if _sometimes(draw, 3):
        b["optional"] = True
    if _sometimes(draw, 4):
        b["when"] = _pick(draw, VALID_WHENS)
    if _sometimes(draw, 4):
        b["filter"], b["wrap"] = _pick(draw, ["linear", "nearest"]), _pick(draw, ["clamp", "repeat", "mirror"])
    return b


def _pass_extras(draw: Draw, p: Doc, g: Gen) -> None:
    """``when:`` (valid, or hostile), defines, declared barriers."""
    if _sometimes(draw, 4):
        p["when"] = _pick(draw, VALID_WHENS)
    if g.bad(draw):
        p["when"] = draw(expressions(g.heavy))
    if g.bad(draw):
        p["defines"] = {"FUZZ": draw(st.one_of(interpolated(g.heavy), st.sampled_from([1, 0.5, True, "x", 10**400])))}
    elif _sometimes(draw, 4):
        p["defines"] = {"FUZZ": _pick(draw, [1, 0.5, True, "${fuzz.k * 2}", "${output.width}"])}
    if _sometimes(draw, 6):
        p["barriers"] = draw(st.lists(st.sampled_from(BARRIERS), max_size=3, unique=True))


def _texture_decl(draw: Draw, fmt: str) -> dict[str, Any]:
    r: dict[str, Any] = {"type": "texture", "format": fmt}
    how = draw(st.sampled_from(["output", "output", "scale", "size"]))
    if how == "scale":
        r["scale"] = draw(st.sampled_from([0.5, 0.25, 1.0, 2.0, "${fuzz.f}", 0.01]))
    elif how == "size":
        r["size"] = [draw(st.sampled_from([1, 4, 16, 17, "${fuzz.k}"])), draw(st.sampled_from([1, 4, 16, 9]))]
    return r


def _synthetic_pass(draw: Draw, name: str, reads: list[str], write: str, fmts: dict[str, str], g: Gen) -> tuple[Doc, dict[str, str]]:
    kind = draw(st.sampled_from(["fullscreen", "fullscreen", "compute", "compute", "raster"]))
    samplers = {f"u_s{i}": _binding(draw, t) for i, t in enumerate(reads)}
    decls = {f"u_s{i}": fmts[t] for i, t in enumerate(reads)}
    p: Doc = {"kind": kind, "samplers": samplers}
    if kind == "compute":
        access = draw(st.sampled_from(["write", "read_write"])) if g.odds else "write"
        dispatch: Doc = {"over": write} if draw(st.integers(0, 3)) else {"groups": ["${output.width // 8 + 1}", "${output.height // 8 + 1}", 1]}
        dispatch["local_size"] = draw(st.sampled_from([[8, 8], [8, 8], [1, 1], [16, 4], [32, 32]]))
        p.update(compute=f"{name}.comp", images={"u_out": {"image": write, "access": access}}, dispatch=dispatch)
        source = {f"{name}.comp": _comp_source(decls, fmts[write])}
    else:
        loads = ["clear", "load", "dont_care"] if g.odds else ["clear", "dont_care"]
        p.update(fragment=f"{name}.frag", color=[{"target": write, "load": draw(st.sampled_from(loads))}])
        if kind == "raster":
            p.update(vertex="gbuffer.vert", draw="scene", buffers={"Frame": "frame"})
        source = {f"{name}.frag": _frag_source(decls, fmts[write], kind == "raster")}
    _pass_extras(draw, p, g)
    return p, source


def _wiring(draw: Draw, npass: int, dag: bool) -> tuple[list[tuple[list[str], str]], int]:
    """Per pass (reads, write), and the texture count: a DAG (pass i writes t<i>, reads earlier ones) or anything."""
    if dag:
        return [(draw(st.lists(st.sampled_from([f"t{j}" for j in range(i)]), max_size=2, unique=True)) if i else [], f"t{i}")
                for i in range(npass)], npass
    ntex = draw(st.integers(1, 5))
    names = [f"t{i}" for i in range(ntex)]
    return [(draw(st.lists(st.sampled_from(names), max_size=3, unique=True)), draw(st.sampled_from(names))) for _ in range(npass)], ntex


@st.composite
def synthetic_case(draw: Draw, heavy: bool) -> Case:
    """A small graph over the harness's own tiny shaders: usually a DAG that renders, else cycles, feedback, odd sizes."""
    g = _gen(draw, heavy)
    dag = not g.odds or draw(st.booleans())
    wiring, ntex = _wiring(draw, draw(st.integers(1, 5)), dag)
    fmts = {f"t{i}": draw(st.sampled_from(COLOR_FORMATS)) for i in range(ntex)}
    resources: Doc = {"frame": {"type": "buffer", "generator": "frame"}, **{t: _texture_decl(draw, f) for t, f in fmts.items()}}
    passes: Doc = {}
    files: dict[str, bytes] = {}
    for i, (reads, write) in enumerate(wiring):
        passes[f"p{i}"], sources = _synthetic_pass(draw, f"p{i}", reads, write, fmts, g)
        files.update({k: v.encode() for k, v in sources.items()})
    color = wiring[-1][1] if dag else draw(st.sampled_from(list(fmts)))
    doc: Doc = {"version": 1, "name": "synthetic",
                "params": {"fuzz.k": {"type": "int", "default": 4, "min": 0, "max": 64}, "fuzz.f": {"type": "float", "default": 0.5}},
                "resources": resources, "passes": passes, "outputs": {"color": color}}
    if draw(st.booleans()):
        doc["outputs"]["aovs"] = {"a0": {"texture": draw(st.sampled_from(list(fmts))), "select": draw(st.sampled_from(["r", "rgb", "a"]))}}
    if _sometimes(draw, 8):
        doc["strict_barriers"] = True
    if g.odds:
        _mutate_doc(draw, doc, DOC_OPS, 2, heavy)
    files["pipe.yaml"] = _dump(draw, doc)
    argv = _command(draw, "pipe.yaml", ["fuzz.k", "fuzz.f"], None, heavy, aovs=["a0"])
    return _case("generated", argv, files, f"synthetic ({len(passes)} passes{', DAG' if dag else ''})")


# =================================================================== strategies: scenes

SHAPES = ["plane", "box", "sphere", "cylinder", "capsule", "torus", "cone"]
MESHES = ["tri.obj", "tri.obj", "tri.obj", "bad.obj", "degenerate.obj", "missing.glb", "tex.png", NAME_300 + ".obj",
          "../outside/secret.obj", "/dev/zero", "/etc/passwd", "", ".", "scene.yaml", "a\x00b.obj"]
TEXTURES = ["tex.png", "tex.png", "tex.png", "bad.png", "missing.png", "/dev/zero", NAME_300 + ".png", "tri.obj",
            "../outside/secret.yaml", ""]
SCENE_PIPELINES = ["deferred", "pbr", "full", "ssao", "ssr", "dssao", "ssao_compute", "ssr_compute", "dssao_compute",
                   "deferred_prepass", "pbr_prepass"]


@dataclass(frozen=True)
class Gen:
    """How adversarial one generated document is: one value in ``odds`` is replaced by a hostile one (0: none)."""

    heavy: bool
    odds: int

    def bad(self, draw: Draw) -> bool:
        return self.odds > 0 and _sometimes(draw, self.odds)


def _gen(draw: Draw, heavy: bool) -> Gen:
    return Gen(heavy, draw(st.sampled_from([0, 0, 0, 0, 60, 20, 6])))


def _num(draw: Draw, lo: float, hi: float, g: Gen) -> Any:
    if g.bad(draw):
        return draw(st.one_of(scalars(), interpolated(g.heavy)))
    return draw(st.floats(lo, hi, allow_nan=False))


def _vec(draw: Draw, n: int, lo: float, hi: float, g: Gen) -> Any:
    if g.bad(draw):
        return draw(st.one_of(st.lists(scalars(), max_size=5), scalars(), interpolated(g.heavy)))
    return [draw(st.floats(lo, hi, allow_nan=False)) for _ in range(n)]


def _pick_or_bad(draw: Draw, good: Sequence[Any], bad: Sequence[Any], g: Gen) -> Any:
    return _pick(draw, bad) if g.bad(draw) else _pick(draw, good)


def _camera(draw: Draw, g: Gen) -> Doc:
    cam: Doc = {"position": _vec(draw, 3, -10, 10, g), "target": _vec(draw, 3, -1, 1, g)}
    if draw(st.booleans()):
        cam.update(fov=_num(draw, 5, 170, g), near=_num(draw, 1e-3, 0.5, g), far=_num(draw, 20, 1e4, g))
    if _sometimes(draw, 4):
        cam["up"] = _vec(draw, 3, -1, 1, g)
    return cam


def _light(draw: Draw, g: Gen) -> Doc:
    if draw(st.booleans()):
        return {"type": "point", "position": _vec(draw, 3, -5, 5, g), "intensity": _num(draw, 0, 100, g),
                "radius": _num(draw, 0.01, 100, g), "color": _vec(draw, 3, 0, 1, g)}
    return {"type": _pick_or_bad(draw, ["directional"], ["spot", "area", ""], g), "direction": _vec(draw, 3, -1, 1, g),
            "intensity": _num(draw, 0, 10, g)}


def _material(draw: Draw, g: Gen) -> Doc:
    m: Doc = {"model": _pick_or_bad(draw, ["lambert", "pbr", "pbr"], ["phong", "", "PBR"], g), "albedo": _vec(draw, 3, 0, 1, g)}
    if m["model"] == "pbr":
        m.update(roughness=_num(draw, 0, 1, g), metallic=_num(draw, 0, 1, g), reflectivity=_num(draw, 0, 1, g))
        if _sometimes(draw, 3):
            m["emissive"] = _vec(draw, 3, 0, 5, g)
        if _sometimes(draw, 4):
            slot = _pick_or_bad(draw, ["base_color", "normal", "emissive", "occlusion", "metallic_roughness"], ["albedo", ""], g)
            m["textures"] = {slot: _pick_or_bad(draw, TEXTURES[:3], TEXTURES, g)}
    return m


def _shape(draw: Draw, g: Gen) -> Doc:
    s: Doc = {"type": _pick_or_bad(draw, SHAPES, ["teapot", "", "Sphere"], g)}
    for key, lo, hi in (("radius", 0.01, 3), ("height", 0.01, 3), ("tube", 0.01, 1)):
        if _sometimes(draw, 4):
            s[key] = _num(draw, lo, hi, g)
    if s["type"] in ("plane", "box") and _sometimes(draw, 2):
        s["size"] = _vec(draw, 2 if s["type"] == "plane" else 3, 0.01, 10, g)
    if _sometimes(draw, 4):
        s["subdivisions"] = _pick_or_bad(draw, [0, 1, 3, 5], [6, 7, -1, 2**31], g)
        s["sections"] = _pick_or_bad(draw, [3, 8, 48, 200], [512, 2, 513], g)
    return s


def _grid(draw: Draw, g: Gen) -> Doc:
    good = [[2, 2], [3], [1, 1, 1], [7, 7], [20, 20]]
    bad = [[1001], [0], [100001], [2, 2, 2, 2], [1000, 101], *([[1000, 100], [100000], [10, 100, 100], [50, 50]] if g.heavy else [])]
    counts = _pick_or_bad(draw, good, bad, g)
    axes = _pick_or_bad(draw, ["xz", "xy", "xyz", "zy"], ["xx", "w", "", "xyzx"], g)
    return {"counts": counts, "spacing": [_num(draw, -2, 2, g) for _ in counts], "axes": axes[: len(counts)] if len(axes) > 1 else axes}


def _object(draw: Draw, materials: list[str], g: Gen) -> Doc:
    o: Doc = {"mesh": _pick_or_bad(draw, MESHES[:3], MESHES, g)} if _sometimes(draw, 5) else {"shape": _shape(draw, g)}
    if "shape" in o or _sometimes(draw, 2):
        named = bool(materials) and draw(st.booleans())
        o["material"] = _pick(draw, materials) if named else _material(draw, g)
    if g.bad(draw):
        o["material"] = _pick(draw, ["nope", None, 1, ""])
    if _sometimes(draw, 3):
        o["transform"] = {"translate": _vec(draw, 3, -3, 3, g), "rotate": _vec(draw, 3, -360, 360, g), "scale": _num(draw, 0.05, 3, g)}
    if _sometimes(draw, 5):
        o["grid"] = _grid(draw, g)
    return o


@st.composite
def scene_docs(draw: Draw, heavy: bool) -> Doc:
    g = _gen(draw, heavy)
    doc: Doc = {}
    if draw(st.integers(0, 3)) > 0:
        doc["camera"] = _camera(draw, g)
    for key in ("ambient", "background"):
        if _sometimes(draw, 3):
            doc[key] = _vec(draw, 3, 0, 1, g)
    doc["lights"] = [_light(draw, g) for _ in range(_pick_or_bad(draw, [0, 1, 1, 2, 3], [32, 33], g))]
    materials = {f"m{i}": _material(draw, g) for i in range(draw(st.integers(0, 3)))}
    doc["materials"] = materials
    doc["objects"] = [_object(draw, list(materials), g) for _ in range(draw(st.sampled_from([0, 1, 2, 2, 3, 4])))]
    if g.odds:
        _mutate_doc(draw, doc, SCENE_OPS, 1, heavy)
    return doc


@st.composite
def scene_case(draw: Draw, heavy: bool) -> Case:
    """A generated scene rendered (or planned, or linted) with a built-in pipeline."""
    files = {"scene.yaml": _dump(draw, draw(scene_docs(heavy))), **ASSETS}
    pipe = _pick(draw, SCENE_PIPELINES)
    which = draw(st.sampled_from(["render", "render", "render", "render", "plan", "lint"]))
    argv = _command(draw, "scene.yaml" if which == "lint" else pipe, _param_names(builtin_docs()[pipe]), "scene.yaml", heavy, which)
    if which == "plan" and "--scene" not in argv:
        argv[2:2] = ["--scene", "scene.yaml"]
    return _case("generated", argv, files, f"scene with {pipe}")


# =================================================================== strategies: byte mutations

TOKENS = [b":", b"- ", b"{", b"}", b"[", b"]", b"${", b"\t", b"&a ", b"*a", b"!!python/object:os.system ", b"\xff", b"\x00", b"\n",
          b"  ", b"#", b"'", b'"', b"? ", b"|", b">", b"<<: *a", b"---\n", b"...\n", b"%YAML 1.1\n", b"null", b"~", b"1e-3", b"2e0",
          b"1.0e+308", b"-.inf", b".nan", b"9" * 401, b"\xef\xbb\xbf", b"extends: /etc/passwd\n", b"include: [../outside/secret.yaml]\n",
          b"when: '9 ** 99'\n", b"\r\n", b"\xe2\x80\xae"]
_NUMBER = re.compile(rb"(?<![\w.])-?\d+(\.\d+)?(e[-+]?\d+)?")
NUMBERS = [b"0", b"-1", b"1e-3", b"2e0", b"1.0e+308", b"1e309", b"65535", b"65536", b"16385", b"-0.0", b".nan", b"9" * 401, b"1_0"]


def _position(draw: Draw, data: bytearray) -> int:
    return draw(st.integers(0, len(data)))


def _b_flip(draw: Draw, data: bytearray) -> None:
    if data:
        i = draw(st.integers(0, len(data) - 1))
        data[i] ^= 1 << draw(st.integers(0, 7))


def _b_insert(draw: Draw, data: bytearray) -> None:
    i = _position(draw, data)
    data[i:i] = draw(st.one_of(st.sampled_from(TOKENS), st.binary(min_size=1, max_size=4)))


def _b_delete(draw: Draw, data: bytearray) -> None:
    i = _position(draw, data)
    del data[i:i + draw(st.integers(1, 64))]


def _lines_op(draw: Draw, data: bytearray, how: str) -> None:
    lines = bytes(data).split(b"\n")
    i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
    if how == "duplicate":
        lines.insert(j, lines[i])
    else:
        lines[i], lines[j] = lines[j], lines[i]
    data[:] = b"\n".join(lines)


def _b_duplicate(draw: Draw, data: bytearray) -> None:
    _lines_op(draw, data, "duplicate")


def _b_swap(draw: Draw, data: bytearray) -> None:
    _lines_op(draw, data, "swap")


def _b_truncate(draw: Draw, data: bytearray) -> None:
    del data[_position(draw, data):]


def _b_number(draw: Draw, data: bytearray) -> None:
    found = list(_NUMBER.finditer(bytes(data)))
    if found:
        m = _pick(draw, found)
        data[m.start():m.end()] = _pick(draw, NUMBERS)


BYTE_OPS: list[Callable[[Draw, bytearray], None]] = [_b_flip, _b_insert, _b_insert, _b_delete, _b_duplicate, _b_swap, _b_truncate,
                                                     _b_number, _b_number]


@st.composite
def mutation_case(draw: Draw, heavy: bool) -> Case:
    """A built-in pipeline, fragment or scene with a few byte-level mutations."""
    src = _pick(draw, MUTABLE)
    data = bytearray(_file_bytes(src))
    for _ in range(draw(st.integers(1, 4))):
        _pick(draw, BYTE_OPS)(draw, data)
    files = {src.name: bytes(data)}
    if src.parent == SCENES:
        pipe = _pick(draw, SCENE_PIPELINES)
        which = draw(st.sampled_from(["render", "render", "plan"]))
        argv = _command(draw, pipe, [], src.name, heavy, which)
        if which == "plan" and "--scene" not in argv:
            argv[2:2] = ["--scene", src.name]
    else:
        name = src.stem if src.stem in builtin_docs() else "deferred"
        argv = _command(draw, src.name, _param_names(builtin_docs()[name]), None, heavy)
    return _case("mutation", argv, files, str(src.relative_to(ROOT)))


@st.composite
def cli_case(draw: Draw, heavy: bool) -> Case:
    """Built-in pipeline and scene names with adversarial command-line options."""
    pipe = _pick(draw, [*PIPELINE_NAMES, "nope", NAME_300, "/etc/passwd", "", "pipe.yaml", "fragments/ssr"])
    scene = _pick(draw, [*RENDER_SCENES, "nope", NAME_300, "/dev/null", "/etc/passwd", "", "pipe.yaml"])
    params = _param_names(builtin_docs().get(pipe, {}))
    return _case("generated", _command(draw, pipe, params, scene, heavy), {"pipe.yaml": b"version: 1\n"}, "command line")


# =================================================================== strategies: --set values, frame counts


def alias_bomb(depth: int, width: int = 10) -> str:
    """A flow sequence of ``depth`` nested alias levels, each ``width`` times the last: ``width ** depth`` nodes."""
    levels = [f"&l0 [{', '.join(['1'] * width)}]"]
    levels += [f"&l{i} [{', '.join([f'*l{i - 1}'] * width)}]" for i in range(1, depth)]
    return "[" + ", ".join(levels) + "]"


SET_ATTACKS = ["&a [1, 2]", "[&a 1, *a]", "&a 8", "*a", "{a: &x 1, b: *x}", "!!int 8", "!!float 8", "!!str 8", "!!binary AAAA",
               "!!set {a}", "!!timestamp 2001-12-14", "!!omap [a: 1]", "!!python/name:os.system", "? a", "|\n  8", ">-\n  8", "8\n9",
               "8\r9", "\n", "8\n", "\r\n8", "a: 1\nb: 2", "- 1\n- 2", "8 # a comment", "8 #", "'8'", '"\\x00"', '"\\u202e"',
               "%YAML 1.1", "---", "...", "--- 8", "8\x00", "\t8", "8\t", "0o17", "0b101", "0x_10", "1__0", "+8", ".5", "8.", "1e-400",
               "1e400", "-1e400", "9" * 400, "9" * 5000, "-" + "9" * 5000, "0x" + "f" * 200, "8e" + "9" * 20, "[" * 100 + "]" * 100,
               "{" * 70 + "}" * 70, "[" * 1000, "x" * 100_000, alias_bomb(3), alias_bomb(4), "[*a, &a 1]", "&a &b 1"]


def _flow(value: Any) -> str:
    """A value as one line of flow YAML (what a user types after ``--set name=``)."""
    try:
        text = yaml.safe_dump(value, default_flow_style=True, width=1 << 30, allow_unicode=True).strip()
    except (yaml.YAMLError, ValueError, TypeError, RecursionError):
        return repr(value)
    return text.removesuffix("\n...").strip()


@functools.cache
def set_values(heavy: bool) -> st.SearchStrategy[str]:
    """``--set`` values: the plain ones, YAML attacks (anchors and aliases, tags, line breaks, huge numbers), any value as flow
    YAML; the 10⁶-node alias bomb (2 s to refuse) only when ``heavy`` (the corpus has it)."""
    attacks = SET_ATTACKS + ([alias_bomb(6)] if heavy else [])
    return weighted((5, st.sampled_from(SET_VALUES)), (3, st.sampled_from(attacks)), (2, values(heavy).map(_flow)))


FRAME_ARGS = ["0", "-1", "1000000000", "1e9", "1e30", "100001", "2147483648", "9223372036854775808", "9" * 5000, "abc", "",
              "1.5", " 2", "0x10", "+2", "\uff12", "2 ", "nan", "-0"]
FRAME_VALUES: list[Any] = [0, -1, 10**9, 1e9, 1e30, -1e30, 100_001, 2**63, 10**30, 1.5, "2", "x", True, None, [1], math.inf, math.nan,
                           {"a": 1}]  # no large valid counts: 10 000 frames are slow, not wrong
MILD_BAD: list[Any] = [0, -1, 1.5, "x", "", None, True, [1], {"a": 1}, math.inf, math.nan, 10**30, 2**63, "rgba32f", NAME_300, "${1}"]
"""Hostile values that are cheap whatever they configure (no 16384² shadow map, no 4 096 frames)."""


def _frames_arg(draw: Draw, good: Sequence[str], g: Gen) -> str:
    """A frame count on the command line: ``good`` ones, else (as often as ``g`` says) a hostile one."""
    return str(_pick_or_bad(draw, good, FRAME_ARGS, g))


def _frames_value(draw: Draw, good: Sequence[Any], g: Gen) -> Any:
    return _pick_or_bad(draw, good, FRAME_VALUES, g)


def _odds(draw: Draw, odds: Sequence[int] = (0, 0, 12, 6, 4, 3)) -> Gen:
    """Like :func:`_gen`, but hostile more often: the newer commands' inputs are mostly about their limits."""
    return Gen(False, draw(st.sampled_from(list(odds))))


def _finite_ints(xs: Sequence[Any]) -> list[Any]:
    """Leaves out integers no float holds (an open finding where a float is expected: OPEN_FINDINGS)."""
    return [x for x in xs if not (isinstance(x, int) and abs(x) > 10**300)]


# =================================================================== strategies: environment images

ENV_PIPELINES = ["ibl", "ibl", "ibl", "ibl_cube", "full", "pbr"]
ENV_IMAGES: list[tuple[str, ...]] = [
    ("32x16",), ("16x8",), ("16x8", "channels=3"), ("16x8", "channels=40"), ("16x8", "names=Y"), ("16x8", "names=Y,A"), ("16x8", "channels=2"),
    ("16x8", "names=B,G,R"), ("16x8", "names=R,R,R"), ("16x8", "fill=nan"), ("16x8", "fill=inf"), ("16x8", "fill=neg"), ("16x8", "fill=big"),
    ("16x8", "fill=edge"), ("16x8", "fill=over"), ("16x8", "fill=zero"), ("16x8", "type=half", "fill=halfmax"), ("16x8", "type=uint"),
    ("17x5",), ("8x16",), ("1x1",), ("2x1",), ("16x8", "window=3,2"), ("16x8", "parts=2"), ("16x8", "tiled=4"),
    ("16384x8192", "tiled=1024", "channels=3", "type=half"), ("8192x4097", "tiled=1024", "channels=3", "type=half"),
]
HEAVY_ENV_IMAGES: list[tuple[str, ...]] = [("8192x4096", "tiled=1024", "channels=3", "type=half"), ("4096x2048", "channels=3", "type=half")]
ENV_FILES = ["env.exr"] * 8 + ["tex.png", "tri.obj", "missing.exr", "/dev/zero", "../outside/secret.yaml", ".", NAME_300 + ".exr",
                               "env.hdr", "scene.yaml", "", "/etc/passwd"]


def _sky(draw: Draw, g: Gen) -> Doc:
    sky: Doc = {"zenith": _vec(draw, 3, 0, 1, g), "horizon": _vec(draw, 3, 0, 1, g)}
    if draw(st.booleans()):
        sky["ground"] = _vec(draw, 3, 0, 1, g)
    if draw(st.booleans()):
        sky.update(sun_direction=_vec(draw, 3, -1, 1, g), sun_color=_vec(draw, 3, 0, 100, g), sun_size=_num(draw, 0.1, 45, g))
    sky["resolution"] = _pick_or_bad(draw, [16, 32, 64], [15, 4097, 0, -1, 10**6, 1.5, 10**400], g)
    return sky


def _environment(draw: Draw, heavy: bool, g: Gen) -> tuple[Any, list[tuple[str, ...]]]:
    """A scene's ``environment:`` and the setup that writes its image."""
    kind = draw(st.sampled_from(["file"] * 6 + ["sky"] * 2 + ["bad"]))
    if kind == "bad":
        return _pick(draw, [{}, {"file": "env.exr", "sky": {}}, None, "env.exr", [1], {"file": None}, {"file": 1}, {"sky": None},
                            {"file": "env.exr", "intensity": -1}, {"sky": {"sun_size": 0}}]), [("exr", "env.exr", "16x8")]
    env: Doc = {"sky": _sky(draw, g)} if kind == "sky" else {"file": _pick_or_bad(draw, ["env.exr"], ENV_FILES, g)}
    if draw(st.booleans()):
        env["intensity"] = _pick_or_bad(draw, [0.0, 0.5, 1.0, 4.0], [-1, 1e12, 1.1e12, math.inf, math.nan, "x", 10**400], g)
    if draw(st.booleans()):
        env["rotation"] = _num(draw, -720, 720, g)
    image = draw(weighted((6, st.just(("32x16",))), (6, st.sampled_from(ENV_IMAGES)), (1 if heavy else 0, st.sampled_from(HEAVY_ENV_IMAGES))))
    return env, [("exr", "env.exr", *image)]


@st.composite
def environment_case(draw: Draw, heavy: bool) -> Case:
    """A generated scene lit by an environment (an EXR the harness writes: odd channels, sizes, NaN, Inf, headers of huge
    images) or a procedural sky, rendered (planned, linted) with an IBL pipeline."""
    g = _odds(draw)
    doc = draw(scene_docs(heavy))
    doc["environment"], setup = _environment(draw, heavy, g)
    files = {"scene.yaml": _dump(draw, doc), **ASSETS}
    pipe = _pick(draw, ENV_PIPELINES)
    which = draw(st.sampled_from(["render"] * 6 + ["plan", "lint"]))
    argv = _command(draw, "scene.yaml" if which == "lint" else pipe, _param_names(builtin_docs()[pipe]), "scene.yaml", heavy, which)
    if which == "plan" and "--scene" not in argv:
        argv[2:2] = ["--scene", "scene.yaml"]
    return _case("generated", argv, files, f"environment ({' '.join(setup[0][2:])}) with {pipe}", setup)


# =================================================================== strategies: compare


COMPARE_IMAGES: list[tuple[str, ...]] = [
    ("8x8",), ("8x8",), ("8x8", "window=2,2"), ("8x8", "window=-3,0"), ("8x8", "parts=2"), ("8x8", "parts=3"), ("8x8", "channels=3"),
    ("8x8", "names=Y"), ("8x8", "names=A,B,G,R"), ("8x8", "channels=40"), ("8x8", "fill=nan"), ("8x8", "fill=big"),  # fill=inf: OPEN_FINDINGS
    ("9x8",), ("8x9",), ("8x8", "type=half"), ("8x8", "type=uint"), ("8x8", "tiled=4"), ("16384x8192", "tiled=1024", "channels=3", "type=half"),
]
COMPARE_NAMES = ["missing.exr", "/dev/zero", "tex.png", "tri.obj", ".", "../outside/secret.yaml", NAME_300 + ".exr", "/etc/passwd"]  # "": OPEN_FINDINGS
TOLERANCES = ["0", "1e-3", "0.5", "1", "-1", "nan", "inf", "-inf", "x", "1e400", "", "1e-400"]
DIFFS = ["d.exr", "d.png", "d.exr", "/proc/d.exr", "sub/d.exr", "a.exr", "d.jpg", NAME_300 + ".exr", "d", "tex.png/d.exr", "./", "-"]


@st.composite
def compare_case(draw: Draw, heavy: bool) -> Case:
    """``rgraph compare`` on two EXRs the harness writes: the same, or differing in data window, parts, channels, size, type."""
    g = _odds(draw)
    a = draw(st.sampled_from(COMPARE_IMAGES))
    b = a if draw(st.booleans()) else draw(st.sampled_from(COMPARE_IMAGES))
    argv = ["compare", _pick_or_bad(draw, ["a.exr"], COMPARE_NAMES, g), _pick_or_bad(draw, ["b.exr"], COMPARE_NAMES, g)]
    if _sometimes(draw, 4):
        argv += ["--channels", _pick(draw, ["R", "R,G,B", "A", "Y", "Z", "nope", "", "R,R", ",", "c39", "r"])]
    for flag in ("--max-mean", "--max-abs", "--max-fail-ratio", "--fail-threshold"):
        if _sometimes(draw, 5):
            argv += [flag, _pick(draw, TOLERANCES)]
    if _sometimes(draw, 3):
        argv += ["--diff", _pick(draw, DIFFS)]
    return _case("generated", argv, {"tex.png": ASSETS["tex.png"], "tri.obj": ASSETS["tri.obj"]},
                 f"compare {' '.join(a)} / {' '.join(b)}", [("exr", "a.exr", *a), ("exr", "b.exr", *b)])


# =================================================================== strategies: batch manifests

BATCH_PIPELINES = ["deferred", "deferred", "ssao", "pbr", "dssao", "ssr", "deferred_prepass", "ssao_compute"]
BATCH_BAD_NAMES = ["nope", "", "../outside/secret.yaml", "/etc/passwd", "/dev/zero", NAME_300, "pipe.yaml/x", "batch.yaml", ".", "..",
                   "scene.yaml", "pipe.yaml", "tex.png", "fragments/ssr", 1, None, ["deferred"]]
BATCH_SCENES = ["default", "corner", "default", "mirror", "scene.yaml"]
BATCH_OUTS = ["/proc/x", "/proc/self/x", "batch.yaml", "tex.png/x", "o/../o", NAME_300, "/dev/null", "o\x01", ".", "-"]
RESUME_ROWS = ["", "not json", "{}", "[1, 2]", '{"status": "failed"}', '{"id": null}', "\x00\xff", '{"status": "ok", "id": "x"}',
               '{"status": "ok", "id": "x", "output": "../../outside/secret.yaml", "sha256": "0"}',
               '{"status": "ok", "output": "/etc/passwd", "sha256": "0"}', '{"status": "ok", "output": "deferred", "sha256": "0"}',
               '{"status": "ok", "output": ' + '"' + "a/" * 200 + 'x.exr"}', '{"attempts": 1e400}', "9" * 400]


@functools.cache
def batch_example() -> Doc:
    doc = yaml.safe_load((ROOT / "examples" / "batch.yaml").read_text())
    return doc if isinstance(doc, dict) else {}


def _param_default(pipe: str, name: str) -> Any:
    spec = _section(builtin_docs().get(pipe, {}), "params").get(name)
    return spec.get("default") if isinstance(spec, dict) else 1


def _batch_param(draw: Draw, pipes: list[Any], g: Gen) -> tuple[str, Any]:
    """A param of one of ``pipes`` and a value for it (its default, or as bad as ``g`` says)."""
    pipe = _pick(draw, [p for p in pipes if isinstance(p, str) and p in builtin_docs()] or ["ssao"])
    name = _pick_or_bad(draw, _param_names(builtin_docs()[pipe]) or ["nope"], ["nope", "", "ssao", "A.B", NAME_300, "pipeline"], g)
    value = _pick(draw, MILD_BAD) if g.bad(draw) else _param_default(pipe, name)
    return name, value


def _camera_set(draw: Draw, g: Gen) -> Any:
    views, bad_views = [1, 1, 2, 3], [0, -1, 10_001, 1.5, "x", 10**30, None]
    kind = draw(st.sampled_from(["scene", "orbit", "orbit", "random", "explicit"]))
    if kind == "scene":
        cs: Doc = {"scene": _pick_or_bad(draw, [True], [False, 1, "yes", None], g)}
    elif kind == "orbit":
        cs = {"orbit": {"views": _pick_or_bad(draw, views, bad_views, g), "target": _vec(draw, 3, -1, 1, g), "radius": _num(draw, 0.5, 10, g),
                        "height": _num(draw, -2, 3, g), "start": _num(draw, -360, 360, g)}}
        if _sometimes(draw, 3):
            cs["orbit"]["arc"] = _pick_or_bad(draw, [90, 360, 1e-3], [0, -1, 361, math.nan], g)
    elif kind == "random":
        cs = {"random": {"views": _pick_or_bad(draw, views, bad_views, g), "seed": _pick_or_bad(draw, [0, 1, 7], [-1, 2**63, 1.5, "x"], g),
                         "min": _vec(draw, 3, -5, 0, g), "max": _vec(draw, 3, 0, 5, g)}}
    else:
        cs = {"explicit": [_camera(draw, g) for _ in range(draw(st.sampled_from([1, 1, 2])))]}
    if _sometimes(draw, 3):
        cs["name"] = _pick_or_bad(draw, ["a", "orbit", "v-1"], ["", "a b", "../x", NAME_300, 1, "é"], g)
    if _sometimes(draw, 5):
        cs.update({k: v for k, v in _camera(draw, g).items() if k in ("up", "fov", "near", "far")})
    if g.bad(draw):  # two kinds at once, or none
        cs.update(_pick(draw, [{"orbit": {"views": 1, "radius": 2}}, {"scene": True}, {"explicit": []}]))
    return cs


def _batch_group(draw: Draw, g: Gen, top: bool) -> Doc:
    grp: Doc = {}
    if not top or draw(st.booleans()):
        grp["pipelines"] = [_pick_or_bad(draw, BATCH_PIPELINES, BATCH_BAD_NAMES, g) for _ in range(draw(st.sampled_from([1, 1, 1, 2])))]
    if _sometimes(draw, 3):
        grp["scenes"] = [_pick_or_bad(draw, BATCH_SCENES, BATCH_BAD_NAMES, g) for _ in range(draw(st.sampled_from([1, 1, 2])))]
    if _sometimes(draw, 3):
        grp["aovs"] = draw(st.lists(st.sampled_from(AOVS if g.odds else ["N", "P", "Z", "albedo"]), max_size=3))
    pipes = grp.get("pipelines") or BATCH_PIPELINES
    if _sometimes(draw, 4):
        grp["set"] = dict(_batch_param(draw, pipes, g) for _ in range(draw(st.integers(1, 2))))
    if _sometimes(draw, 4):
        name, value = _batch_param(draw, pipes, g)
        grp["sweep"] = {name: _pick(draw, [[value], [value, value], value, [], [value] * 3])}
    if _sometimes(draw, 4):
        grp["cameras"] = [_camera_set(draw, g) for _ in range(draw(st.sampled_from([1, 1, 2])))]
    if _sometimes(draw, 5):
        if draw(st.booleans()):
            grp["size"] = _pick_or_bad(draw, ["16x9", "8x8"], SIZES_BAD, g)
        else:
            grp["sizes"] = [_pick_or_bad(draw, ["16x9", "8x8", "17x5"], SIZES_BAD, g) for _ in range(draw(st.sampled_from([1, 2])))]
    if _sometimes(draw, 5):
        grp["frames"] = _frames_value(draw, [1, 2], g)
    return grp


def batch_doc(draw: Draw, heavy: bool, g: Gen) -> Doc:
    """``examples/batch.yaml`` at 16x9 with fewer views, or a manifest of its parts and generated groups, mutated."""
    if draw(st.booleans()):
        doc = copy.deepcopy(batch_example())
        doc["size"] = _pick_or_bad(draw, ["16x9", "8x8"], SIZES_BAD, g)
        with contextlib.suppress(KeyError, TypeError, IndexError):
            doc["cameras"][0]["orbit"]["views"] = _pick_or_bad(draw, [1, 2], [0, 10_001, -1, 1.5], g)
        doc["groups"] = draw(st.lists(st.sampled_from(doc.get("groups") or [{}]), min_size=1, max_size=2))
    else:
        doc = {"size": "16x9", "scenes": ["default"], **_batch_group(draw, g, top=True)}
        if not doc.get("pipelines") or _sometimes(draw, 4):
            doc["groups"] = [_batch_group(draw, g, top=False) for _ in range(draw(st.sampled_from([1, 1, 2, 3])))]
    if _sometimes(draw, 6):
        doc["description"] = _pick(draw, ["", "x" * 100_000, "\u202e", None, 1])
    if g.bad(draw):
        doc["groups"] = _pick(draw, [[], [{}], None, "x", [{"groups": [{}]}], [{"pipelines": ["deferred"] * 1001}]])
    if g.odds:  # unknown keys only: a deleted size is 640x360 a job, a value set anywhere may be 4 096 views
        _mutate_doc(draw, doc, [_op_unknown_key], 1, heavy)
    return doc


@st.composite
def batch_case(draw: Draw, heavy: bool) -> Case:
    """``rgraph batch`` of a generated manifest (with a scene and a pipeline file beside it), now and then over a damaged
    ``results.jsonl`` of an earlier run, or with a hostile ``--out``, manifest path or ``--workers``."""
    g = _odds(draw)
    files = {"batch.yaml": _dump(draw, batch_doc(draw, heavy, g)), "scene.yaml": _dump(draw, draw(scene_docs(heavy))),
             "pipe.yaml": _dump(draw, builtin_docs()["deferred"]), **ASSETS}
    setup: list[tuple[str, ...]] = []
    if _sometimes(draw, 5):
        rows = draw(st.lists(st.sampled_from(RESUME_ROWS), min_size=1, max_size=4))
        files["o/results.jsonl"] = "\n".join(rows).encode()
    elif _sometimes(draw, 12):
        files["o"] = b"a file where the folder goes\n"
    manifest = _pick_or_bad(draw, ["batch.yaml"], ["dir", "fifo.yaml", "/dev/zero", "nope.yaml", "/etc/passwd", "../outside/secret.yaml",
                                                   "scene.yaml", "tex.png", ""], g)
    if manifest in ("dir", "fifo.yaml"):
        setup.append((manifest, manifest) if manifest == "dir" else ("fifo", manifest))
    argv = ["batch", manifest, "--out", _pick_or_bad(draw, ["o"], BATCH_OUTS, g),
            "--workers", _pick_or_bad(draw, ["1"], ["0", "-1", "1025", "abc", "", "1e3"], g)]  # never 2+: a local Ray cluster
    if _sometimes(draw, 3):
        argv.append("-q")
    return _case("generated", argv, files, "batch manifest", setup)


# =================================================================== strategies: studies (rgraph tradeoff)

STUDIES = sorted((ROOT / "benchmarks" / "studies").glob("*.yaml"))
HEAVY_STUDIES = {"ibl"}  # its Monte-Carlo reference takes 4-7 s at 32x18
REFERENCES = ["config", "oracle-ao", "oracle-reflection", "brdf", "oracle-ibl", "oracle-shadow", "nope", "", "CONFIG", "config "]
SWEEP_ARGS = ["8", "16", "0.5", "1e9", "-1", "abc", "true", "null", "1e400", "nan", "rgba16f", "depth", "9" * 400, " 8", "é"]


@functools.cache
def study_doc(name: str) -> Doc:
    doc = yaml.safe_load((ROOT / "benchmarks" / "studies" / f"{name}.yaml").read_text())
    return doc if isinstance(doc, dict) else {}


def _sweeps(draw: Draw, doc: Doc, g: Gen) -> Any:
    sweeps = _section(doc, "sweeps")
    keep = {k: v[: draw(st.sampled_from([1, 1, 2]))] if isinstance(v, list) else v
            for k, v in list(sweeps.items())[: draw(st.sampled_from([1, 1, 2]))]}
    if g.bad(draw):
        name = _pick(draw, [*sweeps, "pipeline", "frames", "nope", "", NAME_300])
        keep[name] = _pick(draw, [[], [_pick(draw, MILD_BAD)], _pick(draw, MILD_BAD), [NAME_300], ["nope"], ["../outside/secret"],
                                  [0, -1, 10**9], [1, 1], [10_001]])
    if g.bad(draw) and _sometimes(draw, 4):  # a product past the limit: refused before anything renders
        keep = {f"p{i}": list(range(100)) for i in range(5)}
    return keep


def study_file(draw: Draw, heavy: bool, g: Gen) -> tuple[Doc, dict[str, bytes]]:
    """A built-in study cut down to a few configurations at 16x9 (1 frame, no warm-up), mutated."""
    src = _pick(draw, [p for p in STUDIES if heavy or p.stem not in HEAVY_STUDIES])
    doc = copy.deepcopy(study_doc(src.stem))
    if g.odds:  # first: what follows keeps the study small (a deleted size is 1920x1080, deleted frames 30)
        _mutate_doc(draw, doc, SCENE_OPS, 1, False)
    doc["size"] = _pick_or_bad(draw, ["16x9", "32x18"], SIZES_BAD, g)
    doc["frames"] = _frames_value(draw, [1, 1, 2], g)
    doc["warmup"] = _frames_value(draw, [0, 0, 1], g)
    doc["warmup_seconds"] = _pick_or_bad(draw, [0, 0.0], [-1, 61, math.nan, math.inf, "x", 1e9], g)
    doc["sweeps"] = _sweeps(draw, doc, g)
    if g.bad(draw):
        doc["references"] = draw(st.lists(st.sampled_from(REFERENCES), max_size=3))
    if _sometimes(draw, 4):
        doc["metric_aov"] = _pick_or_bad(draw, [None, *AOVS[1:6]], AOVS, g)
    if g.bad(draw):
        doc["passes"] = draw(st.lists(st.sampled_from(["nope", "", "ssao", "composition", "shadow_maps.0", "shadow_maps.99", NAME_300]),
                                      max_size=3))
    for key in ("set", "reference_set"):
        if g.bad(draw):
            doc[key] = [f"{_pick(draw, ['ssao.samples', 'nope', '', 'hdr_format'])}={draw(set_values(False))}"]
    if g.bad(draw):
        doc["supersample"] = _pick(draw, [0, 9, -1, 1.5, 8, "x"])
    if g.bad(draw):
        doc[_pick(draw, ["name", "description", "reference_pipeline", "scene", "pipeline"])] = _pick(
            draw, ["", NAME_300, "../outside/secret", "/etc/passwd", "a/b", "x" * 100_000, None, 1, "nope", "/dev/zero"])
    files = {}
    if str(doc.get("scene", "")).startswith("scenes/"):
        files["scenes/sky_only.yaml"] = _file_bytes(ROOT / "benchmarks" / "studies" / "scenes" / "sky_only.yaml")
    return doc, files


@st.composite
def study_case(draw: Draw, heavy: bool) -> Case:
    """``rgraph tradeoff --study FILE`` over a cut-down built-in study, or the command-line form (``--sweep``), ``--out``
    in the input folder."""
    g = _odds(draw)
    if draw(st.integers(0, 3)):
        doc, files = study_file(draw, heavy, g)
        files["study.yaml"] = _dump(draw, doc)
        argv = ["tradeoff", "--study", _pick_or_bad(draw, ["study.yaml"], ["nope.yaml", "/dev/zero", "../outside/secret.yaml", "", "fifo.yaml",
                                                                         "scene.yaml", "dir"], g)]
        note = f"study {doc.get('name') or 'from ' + str(doc.get('pipeline'))}"
    else:  # the command-line form: warms up 0.5 s a configuration, so mostly its errors
        pipe = _pick(draw, ["ssao", "ssao_compute", "pbr", "nope"])
        name = _pick(draw, [*_param_names(builtin_docs().get(pipe, {}))[:6], "pipeline", "frames", "nope", ""])
        vals = ",".join(draw(st.lists(st.sampled_from(SWEEP_ARGS if g.odds else ["8", "16"]), min_size=1, max_size=2)))
        argv = ["tradeoff", pipe, _pick(draw, ["corner", "default", "scene.yaml", "nope"]), "--sweep", f"{name}={vals}",
                "--reference", _pick_or_bad(draw, ["config"], REFERENCES, g), "--size", _pick_or_bad(draw, ["16x9"], SIZES_BAD, g)]
        files, note = {"scene.yaml": _dump(draw, draw(scene_docs(heavy)))}, "tradeoff command line"
        argv += ["--frames", _frames_arg(draw, ["1"], g)]
        if g.bad(draw):
            argv += ["--reference-set", f"{_pick(draw, ['ssao.samples', 'nope', ''])}={draw(set_values(False))}"]
        if g.bad(draw):
            argv += ["--passes", _pick(draw, ["nope", ",", "", "ssao,ssao", NAME_300])]
    if _sometimes(draw, 4):
        argv += ["--frames", _frames_arg(draw, ["1", "2"], g)]
    if _sometimes(draw, 6):
        argv += ["--size", _pick_or_bad(draw, ["16x9"], SIZES_BAD, g)]
    argv += ["--out", _pick_or_bad(draw, ["o"], ["study.yaml", "/dev/null", "."], g)]  # NAME_300, tex.png/x, /proc/x: OPEN_FINDINGS
    if _sometimes(draw, 6):
        argv += ["--set", f"{_pick(draw, ['ssao.samples', 'ssao.radius', 'nope'])}={draw(set_values(heavy))}"]
    setup = [("fifo", "fifo.yaml"), ("dir", "dir")]
    return _case("generated", argv, {**files, "tex.png": ASSETS["tex.png"]}, note, setup)


# =================================================================== strategies: bench


@st.composite
def bench_case(draw: Draw, heavy: bool) -> Case:
    """``rgraph bench`` with frame, warm-up and warm-up-time counts (small, or hostile), ``--json`` in the input folder."""
    g = _odds(draw)
    pipe = _pick_or_bad(draw, SCENE_PIPELINES, ["nope", "", "pipe.yaml", "/etc/passwd", NAME_300], g)
    argv = ["bench", pipe, _pick_or_bad(draw, RENDER_SCENES[:4], ["nope", "", "/dev/zero", "scene.yaml"], g),
            "--size", _pick_or_bad(draw, ["16x9", "8x8"], SIZES_BAD, g), "--frames", _frames_arg(draw, ["1", "2", "3"], g),
            "--warmup", _frames_arg(draw, ["0", "1"], g),
            "--warmup-seconds", _pick_or_bad(draw, ["0"], ["-1", "61", "nan", "inf", "-inf", "1e9", "x", "", "1e-400"], g)]
    if _sometimes(draw, 3):
        argv += ["--json", _pick_or_bad(draw, ["b.json", "sub/b.json"], ["/proc/b.json", "pipe.yaml/b.json", NAME_300 + ".json", "./", "-"], g)]
    argv += _options(draw, "bench", _param_names(builtin_docs().get(pipe, {})), [], heavy)
    return _case("generated", argv, {"pipe.yaml": b"version: 1\n", "scene.yaml": b"objects: []\n"}, "bench counts")


# =================================================================== strategies: viewer scripts

VIEW_SCENES = ["corner", "default", "mirror", "pbr_spheres"]
VIEW_PIPELINES = ["deferred", "deferred", "ssao", "pbr", "ssr", "pipe.yaml"]
VIEW_RESOURCES = ["color", "ao", "N", "P", "Z", "albedo", "depth", "hdr", "gbuf_normal", "nope", "", NAME_300]
VIEW_MODES: list[Any] = ["tonemap", "range", "false", "ids", False, "nope", "", None]
VIEW_KEYS: list[Any] = ["capture", "reset", "fly", "ui", "print", "c", "r", "f", "tab", "p", "w", "a", "s", "d", "q", "e"]
VIEW_BAD_KEYS: list[Any] = ["x", "", "F1", "escape ", "CAPTURE", 1, None, ["c"]]
VIEW_PATHS = ["shot.png", "sub/shot.png", "../x.png", "/tmp/rgraph-fuzz-x.png", "/proc/x.png", NAME_300 + ".png", "s.jsonl", "scene.yaml",
              "", ".", "dir", "zero.yaml", "fifo.yaml", "a\x00b.png", "shot.jpg", "~/x.png"]
EDIT_FILES = ["scene.yaml"] * 5 + ["pipe.yaml", "new.yaml", "sub/new.yaml", "zero.yaml", "fifo.yaml", "dir", "../outside/secret.yaml",
                                   "/etc/passwd", NAME_300, "", "s.jsonl", "tex.png"]
EDIT_TEXTS = ["{{{: [", "- 1\n- 2\n", "", "camera: {position: [0, 1, 3]}\n", "objects: []\n", "x" * 100_000, "\x00\xff", "a: &a [*a]\n",
              "lights: [{type: point, intensity: 1e400}]\n", "version: 1\nextends: deferred\n", "!!python/object:os.system x\n"]


def _view_number(draw: Draw, lo: float, hi: float, g: Gen) -> Any:
    if g.bad(draw):
        return draw(st.one_of(st.sampled_from(_finite_ints(INTERESTING_INTS) + INTERESTING_FLOATS), st.sampled_from(["x", "", None, True, [1]])))
    return draw(st.floats(lo, hi, allow_nan=False))


def _view_value(draw: Draw, action: str, scene: bytes, params: list[str], g: Gen) -> Any:
    n = functools.partial(_view_number, draw, g=g)
    if action in ("orbit", "pan"):
        return [n(-30, 30), n(-30, 30)] if not g.bad(draw) else _pick(draw, [[1], [1, 2, 3], "x", [math.nan, 0], [1e13, 0], {}])
    if action == "zoom":
        return n(0.5, 2)
    if action == "fly":
        return {k: n(-1, 1) for k in draw(st.lists(st.sampled_from(["forward", "right", "up", "yaw", "pitch", "nope"] if g.odds
                                                                   else ["forward", "right", "up", "yaw", "pitch"]), max_size=3, unique=True))}
    if action == "set":
        name = _pick_or_bad(draw, params or ["nope"], ["nope", "", "A.B", NAME_300], g)
        return {name: _pick(draw, MILD_BAD) if g.bad(draw) else _pick(draw, [0.5, 1.0, 2.0, 8, 16, True])}
    if action == "light":
        spec: Doc = {"index": _pick_or_bad(draw, [0, 0, 1], [99, -1, 1 << 17, 1.5, "x"], g)}
        for key in draw(st.lists(st.sampled_from(["intensity", "position", "direction", "color", "radius"]), max_size=2, unique=True)):
            spec[key] = n(0, 5) if key in ("intensity", "radius") else [n(0, 1) for _ in range(3)]
        if g.bad(draw):
            spec[_pick(draw, ["direction", "nope", "color"])] = _pick(draw, [[0, 0, 0], [-1, 0, 0], [1e13, 0, 0], "x"])
        return spec
    if action == "edit":
        edit: Doc = {"file": _pick_or_bad(draw, EDIT_FILES[:5], EDIT_FILES, g)}
        how = draw(st.sampled_from(["replace", "replace", "text", "append"]))
        words = re.findall(rb"[A-Za-z_]+|\d+(?:\.\d+)?", scene)[:200] or [b"x"]
        if how == "replace":
            edit["replace"] = [_pick(draw, words).decode(), _pick(draw, ["0.9", "2", "", "{", "1e400", "nope", "\n- x", "'"])]
        else:
            edit[how] = _pick(draw, EDIT_TEXTS)
        if g.bad(draw):
            edit.update(_pick(draw, [{"text": "x"}, {"replace": ["a"]}, {"file": None}, {"nope": 1}, {"replace": "a"}]))
        return edit
    if action == "select":
        if draw(st.booleans()):
            return _pick_or_bad(draw, VIEW_RESOURCES[:5], VIEW_RESOURCES, g)
        sel: Doc = {"resource": _pick_or_bad(draw, VIEW_RESOURCES[:5], VIEW_RESOURCES, g)}
        if draw(st.booleans()):
            sel["mode"] = _pick_or_bad(draw, VIEW_MODES[:4], VIEW_MODES, g)
        if draw(st.booleans()):
            sel["channel"] = _pick_or_bad(draw, [-1, 0, 3], [4, -2, 1.5, "r"], g)
        if draw(st.booleans()):
            sel["exposure"] = _pick_or_bad(draw, [0, 2, -3], [65, -65, math.nan, math.inf, 1e6], g)
        if draw(st.booleans()):
            sel["lo"], sel["hi"] = n(0, 0.5), n(0.5, 1)
        return sel
    if action == "key":
        return _pick_or_bad(draw, VIEW_KEYS, VIEW_BAD_KEYS, g)
    if action in ("screenshot", "write_camera", "capture"):
        good = {"screenshot": ["shot.png"], "write_camera": ["scene.yaml", "cam.yaml"], "capture": ["cap", "sub/cap"]}[action]
        return _pick_or_bad(draw, good, VIEW_PATHS, g)
    if action == "ui":
        return _pick_or_bad(draw, [True, False], [1, "no", None], g)
    if action == "sleep":
        return _pick_or_bad(draw, [0, 0.01], [-1, 61, math.nan, math.inf, 1e9, "x"], g)
    return _pick_or_bad(draw, [True], [False, 1, "yes", None], g)  # quit


VIEW_ACTIONS = ["orbit", "orbit", "pan", "zoom", "fly", "set", "set", "light", "edit", "edit", "edit", "select", "select", "key", "screenshot",
                "write_camera", "write_camera", "capture", "ui", "sleep", "quit"]


def _script_event(draw: Draw, at: int, frames: int, scene: bytes, params: list[str], g: Gen) -> tuple[Any, int]:
    """One event at or after frame ``at`` (events come in order, within the run), and the frame it is at."""
    step = draw(st.integers(0, max(0, min(2, frames - 1 - at))))
    when: Doc = {"after": step} if draw(st.booleans()) else {"frame": at + step}
    if g.bad(draw):
        when = _pick(draw, [{"frame": frames}, {"frame": -1}, {"frame": 1.5}, {"frame": "x"}, {"frame": 0, "after": 1}, {}, {"after": -1},
                            {"frame": 10**30}])
    action = _pick(draw, VIEW_ACTIONS)
    event = {**when, action: _view_value(draw, action, scene, params, g)}
    if g.bad(draw):
        event[_pick(draw, ["zoom", "nope", "", "frame "])] = 1
    return event, at + step


def _script_bytes(draw: Draw, events: list[Any], jsonl: bool) -> bytes:
    if not jsonl:
        return _dump(draw, events)
    lines = [json.dumps(e, allow_nan=True, default=str) for e in events]
    if lines and _sometimes(draw, 15):
        i = draw(st.integers(0, len(lines) - 1))
        lines[i] = _pick(draw, [lines[i][: len(lines[i]) // 2], "[1, 2]", "null", "", "{" * 2000, '{"frame": 1, "zoom": 2, "zoom": 3}'])
    return ("\n".join(lines) + "\n").encode()


@st.composite
def view_case(draw: Draw, heavy: bool) -> Case:
    """``rgraph view --offscreen`` a few frames with a generated script (JSON Lines or YAML): camera moves, params, lights,
    edits of the scene file beside it (some turning it into junk or a list), selections, keys, screenshots, captures,
    camera writes; paths that escape, a symlink to /dev/zero, a FIFO, a folder."""
    g = _odds(draw, (0, 0, 0, 30, 15, 8))  # a script has many values: one bad one ends it before the first frame
    scene_name = _pick(draw, VIEW_SCENES)
    scene = _file_bytes(SCENES / f"{scene_name}.yaml")
    pipe = _pick(draw, VIEW_PIPELINES)
    params = _param_names(builtin_docs()["deferred" if pipe == "pipe.yaml" else pipe])
    frames, at, events = draw(st.integers(2, 6)), 0, []
    for _ in range(draw(st.sampled_from([0, 1, 2, 2, 3, 4]))):
        event, at = _script_event(draw, at, frames, scene, params, g)
        events.append(event)
    jsonl = draw(st.booleans())
    script = "s.jsonl" if jsonl else "s.yaml"
    files = {"scene.yaml": scene, script: _script_bytes(draw, events, jsonl), "pipe.yaml": _dump(draw, builtin_docs()["deferred"]),
             "tex.png": ASSETS["tex.png"]}
    setup: list[tuple[str, ...]] = [("symlink", "zero.yaml", "/dev/zero"), ("fifo", "fifo.yaml"), ("dir", "dir")]
    argv = ["view", pipe, _pick_or_bad(draw, ["scene.yaml"], [scene_name, "nope", "zero.yaml", "dir", "../outside/secret.yaml"], g),
            "--offscreen", "--frames", str(_pick_or_bad(draw, [frames], ["0", "-1", "abc", ""], g)),
            "--size", _pick_or_bad(draw, ["32x18", "16x9"], ["0x0", "16385x1", "abc", "1x1"], g),
            "--script", _pick_or_bad(draw, [script], ["nope.jsonl", "dir", "zero.yaml", "fifo.yaml", "scene.yaml", "../outside/secret.yaml"], g),
            "--report", _pick_or_bad(draw, ["r.json"], ["/proc/r.json", "sub/r.json", "pipe.yaml/r.json", NAME_300 + ".json", "dir", "."], g)]
    if _sometimes(draw, 4):
        argv += ["--screenshot", "shot.png"]  # one it cannot write: OPEN_FINDINGS
    if _sometimes(draw, 6):
        argv += ["--aov", _pick(draw, AOVS)]
    opts = _options(draw, "view", params, [], heavy)
    for flag, value in zip(opts[::2], opts[1::2]):
        if flag != "--set" or "=" in value:  # no '=': OPEN_FINDINGS
            argv += [flag, value]
    return _case("generated", argv, files, f"viewer script ({len(events)} events, {pipe} on {scene_name})", setup)


# =================================================================== strategies: open findings

OPEN_FINDINGS = {
    "digits": "an integer literal of more than 4 300 digits in a YAML file (pipeline, scene, study, manifest, viewer script) or a "
              "JSON Lines script: an internal ValueError (Python's int-string limit)",
    "float-range": "a viewer script's number beyond any float (zoom: 10**400 as an integer): an internal OverflowError",
    "sweep-yaml": "a tradeoff --sweep value that is not YAML ([1, *a, !!python/...): an internal YAML error",
    "script-device": "view --script X.jsonl where X is a FIFO (hangs) or a link to /dev/zero (reads without end)",
    "view-frames": "view --offscreen --frames 1000000000: runs for days (bench and studies are bounded)",
    "out-name": "tradeoff --out NAME, a name of 300 bytes: an internal OSError (File name too long) in _check_study; --out tex.png/x "
                "(under a file) or /proc/x: an internal NotADirectoryError / FileNotFoundError in write_report, after every "
                "configuration rendered",
    "compare-empty": "compare '' b.exr: ': error: no such image file [io]', a line with an empty FILE (lint and render say \"'': error: an "
                     "empty file name\")",
    "compare-inf": "compare a.exr b.exr, both with +Inf at the same texel: numpy's RuntimeWarning (invalid value encountered in "
                   "subtract, compare.py:220) printed on stderr, two lines",
    "view-set": "view ... --set NAME (no '='): an internal ValueError in viewer/session.py (other commands: a located bad-set line)",
    "view-screenshot": "view ... --screenshot x.jpg (or /proc/x.png): exit 0, nothing written, the error only in --report (render --png "
                       "refuses the same at once, and view checks --report before the run)",
    "env-png": "a scene's environment: {file: bad.png}, a corrupt PNG: libpng prints its own line on stderr before the located error",
}
"""The findings of the campaign of 2026-12-24 (``open_case`` makes their triggers). All were fixed the same day
(tests/test_fuzz_findings.py reproduces each), so every run, CI's too, now generates them as regression inputs; a
new finding whose fix waits goes here, and ``open_case`` leaves it out of CI until it is fixed."""

DIGITS = "9" * 5000


@st.composite
def open_case(draw: Draw, heavy: bool) -> Case:
    """An input that triggers one of :data:`OPEN_FINDINGS`."""
    which = draw(st.sampled_from(["digits"] * 5 + ["float-range", "sweep-yaml", "sweep-yaml", "script-device", "view-frames", "env-png",
                                         "out-name", "view-set", "view-screenshot", "compare-empty",
                                         "compare-inf"]))
    files: dict[str, bytes] = {"scene.yaml": _file_bytes(SCENES / "corner.yaml")}
    setup: list[tuple[str, ...]] = []
    if which == "digits":
        where = draw(st.sampled_from(["pipeline", "scene", "study", "manifest", "script-yaml", "script-jsonl"]))
        number = draw(st.sampled_from([DIGITS, "-" + DIGITS, DIGITS + ".5", "1" + "0" * 4400]))
        if where == "pipeline":
            files["pipe.yaml"] = f"version: 1\nextends: deferred\nparams:\n  fuzz.k: {{type: int, default: {number}}}\n".encode()
            argv = ["lint", "pipe.yaml"]
        elif where == "scene":
            files["scene.yaml"] = f"objects:\n  - {{shape: {{type: sphere, radius: {number}}}}}\n".encode()
            argv = ["render", "deferred", "scene.yaml", "-o", "out.exr", "--size", "16x16"]
        elif where == "study":
            files["study.yaml"] = (f"pipeline: ssao\nscene: corner\nsize: 16x9\nsweeps: {{ssao.samples: [8]}}\nreferences: [config]\n"
                                   f"frames: {number}\n").encode()
            argv = ["tradeoff", "--study", "study.yaml", "--out", "o"]
        elif where == "manifest":
            files["batch.yaml"] = f"size: 16x9\npipelines: [deferred]\nscenes: [default]\nframes: {number}\n".encode()
            argv = ["batch", "batch.yaml", "--out", "o", "--workers", "1"]
        else:
            jsonl = where == "script-jsonl"
            key = _pick(draw, ["zoom", "frame", "after", "sleep"])
            files["s.jsonl" if jsonl else "s.yaml"] = (f'{{"frame": 1, "{key}": {number}}}\n' if jsonl else f"- {{frame: 1, {key}: {number}}}\n").encode()
            argv = ["view", "deferred", "scene.yaml", "--offscreen", "--frames", "3", "--size", "16x9", "--script", "s.jsonl" if jsonl else "s.yaml"]
    elif which == "float-range":
        event = _pick(draw, ['{"frame": 1, "zoom": 1%s}', '{"frame": 1, "orbit": [1%s, 0]}', '{"frame": 1, "sleep": 1%s}',
                             '{"frame": 1, "light": {"index": 0, "intensity": 1%s}}', '{"frame": 1, "select": {"resource": "color", "lo": 1%s}}'])
        files["s.jsonl"] = (event % ("0" * 400) + "\n").encode()
        argv = ["view", "deferred", "scene.yaml", "--offscreen", "--frames", "3", "--size", "16x9", "--script", "s.jsonl"]
    elif which == "sweep-yaml":
        value = _pick(draw, ["[1", "*a", "&a [1", "!!python/object:os.system x", DIGITS, "{a: 1", "'", '"', "? x", "%x", "!!binary x", "@"])
        argv = ["tradeoff", "ssao", "corner", "--sweep", f"ssao.samples={value}", "--reference", "config", "--size", "16x9", "--frames", "1",
                "--out", "o"]
    elif which == "script-device":
        setup = [("fifo", "f.jsonl")] if draw(st.booleans()) else [("symlink", "f.jsonl", "/dev/zero")]
        argv = ["view", "deferred", "scene.yaml", "--offscreen", "--frames", "3", "--size", "16x9", "--script", "f.jsonl"]
    elif which == "view-screenshot":
        argv = ["view", "deferred", "corner", "--offscreen", "--frames", "2", "--size", "16x9", "--screenshot", _pick(draw, PNGS[2:])]
    elif which == "compare-inf":
        argv, setup = ["compare", "a.exr", "b.exr"], [("exr", "a.exr", "8x8", "fill=inf"), ("exr", "b.exr", "8x8", "fill=inf")]
    elif which == "compare-empty":
        argv, setup = ["compare", "", "b.exr"], [("exr", "b.exr", "8x8")]
    elif which == "view-set":
        argv = ["view", "deferred", "corner", "--offscreen", "--frames", "2", "--size", "16x9", "--set", _pick(draw, ["ssao.samples", "x", ""])]
    elif which == "out-name":
        argv = ["tradeoff", "ssao", "corner", "--sweep", "ssao.samples=8", "--reference", "config", "--size", "16x9", "--frames", "1",
                "--out", _pick(draw, [NAME_300, "tex.png/x", "/proc/x"])]
        files["tex.png"] = ASSETS["tex.png"]
    elif which == "env-png":
        files.update({"bad.png": ASSETS["bad.png"], "scene.yaml": b"environment: {file: bad.png}\nobjects: [{shape: {type: sphere}, material: {model: pbr}}]\n"})
        argv = ["render", "ibl", "scene.yaml", "-o", "out.exr", "--size", "16x16"]
    else:
        argv = ["view", "deferred", "scene.yaml", "--offscreen", "--frames", "1000000000", "--size", "16x9"]
    return _case("generated", argv, files, f"open finding: {which}", setup)


@functools.cache
def cases(heavy: bool = False, open_findings: bool = False) -> st.SearchStrategy[Case]:
    """Every kind of generated input, weighted (the newer commands' cases take longer: batch and tradeoff render several
    configurations, a viewer run starts a window; their weights keep CI's 800 inputs near a minute on two workers)."""
    return weighted((12, pipeline_case(heavy)), (10, synthetic_case(heavy)), (12, scene_case(heavy)), (6, mutation_case(heavy)),
                    (4, cli_case(heavy)), (3, batch_case(heavy)), (2, study_case(heavy)), (2, view_case(heavy)), (2, bench_case(heavy)),
                    (2, environment_case(heavy)), (1, compare_case(heavy)), (2 if open_findings else 1, open_case(heavy)))


def generate(n: int, seed: int, heavy: bool, sink: Callable[[Case], None], chunk: int = 25, open_findings: bool = False) -> int:
    """Draw ``n`` distinct cases from :func:`cases`, handing each to ``sink`` as it is drawn.

    Hypothesis runs in chunks of ``chunk`` examples, each seeded from ``seed`` and the chunk's number (its generate
    phase mutates recent examples, so one long run drifts around a few documents); exact repeats are dropped.
    """
    seen: set[bytes] = set()

    def take(case: Case) -> None:
        key = hashlib.blake2b(repr((case.argv, case.files, case.setup)).encode(), digest_size=16).digest()
        if len(seen) < n and key not in seen:
            seen.add(key)
            sink(replace(case, name=f"{case.origin[:3]}-{seed}-{len(seen):05d}"))

    for k in range(4 * n // chunk + 4):
        if len(seen) >= n:
            break
        _draw_chunk(chunk, seed * 1_000_003 + k, heavy, take, open_findings)  # a short run would repeat the simplest example
    return len(seen)


def _draw_chunk(n: int, seed: int, heavy: bool, sink: Callable[[Case], None], open_findings: bool = False) -> None:
    @settings(max_examples=n, database=None, deadline=None, phases=[Phase.generate], suppress_health_check=list(HealthCheck),
              verbosity=Verbosity.quiet, report_multiple_bugs=False)
    @hypothesis_seed(seed)
    @given(cases(heavy, open_findings))
    def draw_all(case: Case) -> None:
        sink(case)

    draw_all()


# =================================================================== worker


class _Timeout(BaseException):
    """SIGALRM: the input ran past the time limit (a BaseException, so ``except Exception`` in rgraph lets it through)."""


def _on_alarm(signum: int, frame: object) -> None:
    raise _Timeout()


def worker_main(conn: Connection, limits: Limits, stack_path: str) -> None:
    """A worker: limits, one warm-up render, then one case per message until ``None``."""
    stack = _worker_init(limits, stack_path)
    conn.send(("ready", os.getpid()))
    while True:
        job = conn.recv()
        if job is None:
            return
        case, root = job
        try:
            result = run_case(case, Path(root), limits, stack)
        except Exception:  # the harness itself failed on this case: say so rather than die
            result = {"status": "harness", "exit": None, "wall": 0.0, "stdout": "", "stderr": "", "error": _short_traceback(),
                      "left_behind": [], "outside_changed": [], "output_problem": "", "gl_leaked": 0, "crash_report": ""}
        conn.send(result)


def _worker_init(limits: Limits, stack_path: str) -> Any:
    os.environ.pop("RGRAPH_DEBUG", None)
    os.environ["RGRAPH_FUZZ_SECRET"] = f"{SECRET}-env"
    hard = resource.getrlimit(resource.RLIMIT_AS)[1]
    cap = limits.memory_bytes if hard == resource.RLIM_INFINITY else min(hard, limits.memory_bytes)
    resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    devnull = os.open(os.devnull, os.O_RDONLY)
    os.dup2(devnull, 0)
    signal.signal(signal.SIGALRM, _on_alarm)
    stack = open(stack_path, "wb", buffering=0)  # held for the worker's life: faulthandler writes to it
    faulthandler.enable(file=stack, all_threads=True)
    # everything a command may import, imported now with no alarm: an alarm that fired inside an import (a
    # loaded machine, a 5-s limit) left a half-initialised trimesh that failed every later input of the worker
    for module in ("trimesh", "OpenImageIO", "moderngl", "rgraph.cli", "rgraph.renderer", "rgraph.compiler.compile",
                   "rgraph.images.compare", "rgraph.scene.load", "rgraph.cli.measure", "rgraph.batch.run", "rgraph.studies.tradeoff",
                   "rgraph.viewer.app", "moderngl_window", "imgui_bundle", "matplotlib", "embreex", "rich.progress"):
        with contextlib.suppress(ImportError):
            importlib.import_module(module)
    warm = Path(tempfile.mkdtemp(prefix="warm-", dir=Path(stack_path).parent))
    run_case(Case("warm-up", "warm-up", ("render", "deferred", "default", "-o", "w.exr", "--size", "16x16", "-q")), warm,
             replace(limits, alarm_s=0.0), stack)
    shutil.rmtree(warm, ignore_errors=True)
    return stack


def run_case(case: Case, root: Path, limits: Limits, stack: Any) -> dict[str, Any]:
    """Materialise ``case`` under ``root``, run its command in-process and report what it did."""
    made = materialize(case, root)
    inp, outside, tmp = root / "in", root / "outside", root / "tmp"
    before = _listing(outside)
    gl_before = _gl_objects()
    tempfile.tempdir = str(tmp)
    _rewind(stack)
    faulthandler.dump_traceback_later(max(1.0, limits.hang_s - 1.0), file=stack)
    t0, c0 = time.perf_counter(), time.thread_time()
    try:
        with _captured(root):
            status, code, error = _run_cli(case.argv, inp, limits.alarm_s)
    finally:
        faulthandler.cancel_dump_traceback_later()
        tempfile.tempdir = None
    wall, cpu = time.perf_counter() - t0, time.thread_time() - c0
    return {"status": status, "exit": code, "wall": wall, "cpu": cpu, "stdout": _tail(root / "stdout"), "stderr": _tail(root / "stderr"),
            "error": error, "left_behind": _left_behind(inp, tmp, made, case, code), "outside_changed": _changes(before, _listing(outside)),
            "output_problem": _check_output(inp, case, code) if status == "done" else "", "gl_leaked": _gl_objects() - gl_before,
            "output_leak": _leak_in_outputs(inp, case, code) if status == "done" else "",
            "crash_report": _crash_reports(tmp)}


def _run_cli(argv: Sequence[str], cwd: Path, alarm_s: float) -> tuple[str, int | None, str]:
    here = os.getcwd()
    os.chdir(cwd)
    try:
        signal.setitimer(signal.ITIMER_REAL, alarm_s)  # 0: no alarm
        return "done", _call_main(argv), ""
    except _Timeout:
        return "timeout", None, _short_traceback()
    except MemoryError:
        return "memory", None, _short_traceback()
    except BaseException:
        return "exception", None, _short_traceback()
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        os.chdir(here)


def _call_main(argv: Sequence[str]) -> int:
    from rgraph.cli import main

    try:
        main(list(argv))
    except SystemExit as exc:
        return _exit_code(exc.code)
    return 0


def _exit_code(code: object) -> int:
    if code is None:
        return 0
    return code if isinstance(code, int) else 1


def _short_traceback() -> str:
    return traceback.format_exc()[-8000:]


@contextlib.contextmanager
def _captured(root: Path) -> Iterator[None]:
    """File descriptors 1 and 2 (Python's and C's writes alike) into ``root/stdout`` and ``root/stderr``."""
    streams = sys.stdout, sys.stderr
    for s in streams:
        s.flush()
    saved = os.dup(1), os.dup(2)
    with open(root / "stdout", "wb") as out, open(root / "stderr", "wb") as err:
        os.dup2(out.fileno(), 1)
        os.dup2(err.fileno(), 2)
        try:
            yield
        finally:
            sys.stdout, sys.stderr = streams
            for s in streams:
                with contextlib.suppress(Exception):
                    s.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])


def _rewind(stack: Any) -> None:
    os.ftruncate(stack.fileno(), 0)
    os.lseek(stack.fileno(), 0, os.SEEK_SET)


def _tail(path: Path, limit: int = 64_000) -> str:
    try:
        data = path.read_bytes()
    except OSError:
        return ""
    return data[-limit:].decode("utf-8", "replace")


def _safe_join(base: Path, rel: str) -> Path:
    p = Path(rel)
    if p.is_absolute() or ".." in p.parts:
        raise ValueError(f"harness bug: case file {rel!r} escapes its folder")
    return base / p


def materialize(case: Case, root: Path) -> set[str]:
    """Write the case's files and run its setup actions; the names it made (inputs, not findings)."""
    for sub in ("in", "outside", "tmp"):
        (root / sub).mkdir(parents=True, exist_ok=True)
    for base, files in ((root / "in", case.files), (root / "outside", case.outside)):
        for rel, data in files:
            target = _safe_join(base, rel)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
    made = {rel for rel, _ in case.files}
    for action in case.setup:
        made.add(_setup(root / "in", action))
    return made


def _setup(inp: Path, action: tuple[str, ...]) -> str:
    """One setup action (see corpus/README.md); returns the path it made or changed."""
    what, args = action[0], action[1:]
    target = _safe_join(inp, args[-1] if what == "chmod" else args[0])
    if what == "fifo":
        os.mkfifo(target)
    elif what == "dir":
        target.mkdir(parents=True, exist_ok=True)
    elif what == "chmod":
        os.chmod(target, int(args[0], 8))
    elif what == "exr":
        write_exr(target, *args[1:])
    elif what == "append":
        with open(target, "ab") as fh:
            fh.write(unescape(args[2]).encode() * int(args[1]))
    elif what == "truncate":
        os.truncate(target, int(target.stat().st_size * float(args[1])))
    elif what == "symlink":
        os.symlink(args[1], target)
    else:
        raise ValueError(f"unknown setup action {what!r}")
    return str(target.relative_to(inp))


EXR_FILLS = {"ramp": None, "zero": 0.0, "nan": math.nan, "inf": math.inf, "neg": -1.0, "big": 1e30, "edge": 1e12, "over": 1.1e12,
             "halfmax": 65504.0}


def write_exr(path: Path, *options: str) -> None:
    """A real EXR: ``WxH`` (default 16x16) and ``key=value`` options: ``channels=N`` or ``names=Y,A``, ``fill=`` one of
    :data:`EXR_FILLS` (one texel of it in a 0..1 ramp; ``zero``: all), ``type=float|half|uint``, ``window=X,Y`` (the data
    window's origin; the display window stays at 0,0), ``parts=N`` (multi-part), ``tiled=T`` (T² tiles, only the first
    written: a header of any size in a small file)."""
    import numpy as np
    import OpenImageIO as oiio

    size = next((o for o in options if "=" not in o), "16x16")
    opts = dict(o.split("=", 1) for o in options if "=" in o)
    w, h = (int(v) for v in size.lower().split("x"))
    names = opts["names"].split(",") if "names" in opts else None
    nch = len(names) if names else int(opts.get("channels", "4"))
    names = names or (list("RGBA"[:nch]) + [f"c{i}" for i in range(4, nch)])
    fmt = {"float": oiio.FLOAT, "half": oiio.HALF, "uint": oiio.UINT}[opts.get("type", "float")]
    specs = []
    for part in range(int(opts.get("parts", "1"))):
        spec = oiio.ImageSpec(w, h, nch, fmt)
        spec.channelnames = tuple(names)
        if "window" in opts:
            spec.x, spec.y = (int(v) for v in opts["window"].split(","))
            spec.full_x = spec.full_y = 0
            spec.full_width, spec.full_height = w, h
        if "tiled" in opts:
            spec.tile_width = spec.tile_height = int(opts["tiled"])
        if part:
            spec.attribute("name", f"part{part}")
        specs.append(spec)
    out = oiio.ImageOutput.create(str(path))
    if out is None or not (out.open(str(path), specs) if len(specs) > 1 else out.open(str(path), specs[0])):
        raise RuntimeError(f"OpenImageIO cannot write {path}: {oiio.geterror()}")
    fill = EXR_FILLS[opts.get("fill", "ramp")]
    for part, spec in enumerate(specs):
        if part and not out.open(str(path), spec, "AppendSubimage"):
            raise RuntimeError(f"OpenImageIO cannot append to {path}: {oiio.geterror()}")
        if "tiled" in opts:
            t = int(opts["tiled"])
            out.write_tile(spec.x, spec.y, 0, np.zeros((t, t, nch), np.float32))
            continue
        px = np.linspace(0, 1, w * h * nch, dtype=np.float32).reshape(h, w, nch) + part
        if fill is not None:
            px.flat[0 if opts.get("fill") != "zero" else slice(None)] = fill
        out.write_image(px)
    out.close()


def _listing(folder: Path) -> dict[str, tuple[int, int, int]]:
    """Every entry under ``folder`` but folders: (type bits, size, mtime)."""
    out: dict[str, tuple[int, int, int]] = {}
    for dirpath, dirnames, filenames in os.walk(folder):
        for name in filenames + [d for d in dirnames if os.path.islink(os.path.join(dirpath, d))]:
            full = os.path.join(dirpath, name)
            with contextlib.suppress(OSError):
                st_ = os.lstat(full)
                out[os.path.relpath(full, folder)] = (stat.S_IFMT(st_.st_mode), st_.st_size, st_.st_mtime_ns)
    return out


def _changes(before: dict[str, tuple[int, int, int]], after: dict[str, tuple[int, int, int]]) -> tuple[str, ...]:
    changed = [f"+{k}" for k in after if k not in before] + [f"-{k}" for k in before if k not in after]
    return tuple(sorted(changed + [f"~{k}" for k in after if k in before and after[k] != before[k]]))


def option(argv: Sequence[str], names: Sequence[str]) -> str | None:
    """The value of the last ``-o X`` / ``--output=X`` style option among ``names``."""
    value = None
    for i, a in enumerate(argv):
        if a in names and i + 1 < len(argv):
            value = argv[i + 1]
        for n in names:
            if n.startswith("--") and a.startswith(n + "="):
                value = a[len(n) + 1:]
    return value


def _declared_outputs(case: Case) -> set[str]:
    """The files a command is told to write: ``-o``, ``--png``, ``--diff``, ``--json``, ``--report``, ``--screenshot``, and
    what a viewer script writes (``screenshot``, ``capture``, ``write_camera``, ``edit``)."""
    outs = [option(case.argv, names) for names in (("-o", "--output"), ("--png",), ("--diff",), ("--json",), ("--report",),
                                                    ("--screenshot",))]
    if case.command == "view":
        outs += script_outputs(case)
    return {os.path.normpath(o) for o in outs if o}


def _declared_folders(case: Case) -> set[str]:
    """The folders a command writes whatever it likes into: ``batch --out`` and ``tradeoff --out`` (its default too)."""
    if case.command not in ("batch", "tradeoff"):
        return set()
    out = option(case.argv, ("--out",)) or ("out/tradeoff" if case.command == "tradeoff" else "")
    return {os.path.normpath(out)} if out and not os.path.isabs(out) else set()


_VIEW_CAPTURE = re.compile(r"^rgraph-view-\d+\.(exr|png)$")  # the viewer's `c` key, in the working directory


def script_outputs(case: Case) -> list[str]:
    """The files the viewer script of a ``view`` command names as outputs, relative to the input folder (unreadable: none)."""
    name = option(case.argv, ("--script",))
    data = dict(case.files).get(os.path.normpath(name)) if name else None
    if data is None or name is None:
        return []
    try:
        text = data.decode("utf-8")
        events = [json.loads(ln) for ln in text.splitlines() if ln.strip()] if name.endswith((".jsonl", ".ndjson")) else yaml.safe_load(text)
    except Exception:  # a malformed script writes nothing
        return []
    base, out = os.path.dirname(name), []
    for ev in events if isinstance(events, list) else []:
        if not isinstance(ev, dict):
            continue
        for key in ("screenshot", "write_camera", "capture"):
            if isinstance(ev.get(key), str):
                out += [ev[key] + ext for ext in (".exr", ".png")] if key == "capture" else [ev[key]]
        edit = ev.get("edit")
        if isinstance(edit, dict) and isinstance(edit.get("file"), str):
            out.append(edit["file"])
    return [os.path.join(base, o) for o in out if o and "\x00" not in o]


_WRITES_ON = {"render": (0,), "compare": (0, 1), "batch": (0, 1), "tradeoff": (0,), "bench": (0,),
              "view": (0,)}  # the exit codes after which a command's declared outputs may exist


def _under(name: str, folders: set[str]) -> bool:
    return any(f == "." or name == f or name.startswith(f + os.sep) for f in folders)


def _left_behind(inp: Path, tmp: Path, made: set[str], case: Case, code: int | None) -> tuple[str, ...]:
    allowed, folders = {os.path.normpath(m) for m in made}, set()
    if code in _WRITES_ON.get(case.command, ()):
        allowed |= _declared_outputs(case)
        folders = _declared_folders(case)
    view = case.command == "view" and code == 0
    left = [k for k in _listing(inp) if k not in allowed and not _under(k, folders) and not (view and _VIEW_CAPTURE.match(k))]
    left += [f"$TMPDIR/{k}" for k in _listing(tmp) if not k.startswith("rgraph-crash-")]
    return tuple(sorted(left))


TRADEOFF_FILES = ("table.md", "table.csv", "results.json", "plot.png", "strip.png")
_TEXT_OUTPUTS = (".json", ".jsonl", ".md", ".csv", ".yaml", ".yml", ".txt")


def _check_output(inp: Path, case: Case, code: int | None) -> str:
    """What a successful command wrote: ``render``'s EXR (and PNG) exist and read back finite; ``batch``'s table is JSON
    lines and each ``ok`` row's EXR is there, with its checksum, finite; ``tradeoff``'s five files; ``bench --json`` and
    ``view --report`` parse (the report's errors located lines, no GL object alive); every EXR a ``view`` wrote finite."""
    if code not in _WRITES_ON.get(case.command, ()) or case.command == "compare":
        return ""
    if case.command == "batch":
        return "".join(_batch_problem(inp, f, case) for f in _declared_folders(case))[:400]
    if case.command == "tradeoff":
        for folder in _declared_folders(case):
            missing = [n for n in TRADEOFF_FILES if not _is_file(inp / folder / n)]
            if missing:
                return f"exit 0 but {folder}/{', '.join(missing)} not written"
            if problem := _json_problem(inp / folder / "results.json", f"{folder}/results.json"):
                return problem
        return ""
    for name in _declared_outputs(case) - set(script_outputs(case)):
        if not _is_file(inp / name):
            return f"exit 0 but {name} was not written"
    if case.command == "render":
        out = option(case.argv, ("-o", "--output")) or ""
        return _exr_problem(inp / out, out)
    if json_out := option(case.argv, ("--json",) if case.command == "bench" else ("--report",)):
        if problem := _json_problem(inp / json_out, json_out) or (_report_problem(inp / json_out, json_out) if case.command == "view" else ""):
            return problem
    if case.command == "view":
        for name in sorted(_declared_outputs(case)) + sorted(p.name for p in inp.glob("rgraph-view-*.exr")):
            if name.endswith(".exr") and _is_file(inp / name) and (problem := _exr_problem(inp / name, name)):
                return problem
    return ""


def _is_file(path: Path) -> bool:
    """``path.is_file()``, False for a name the file system refuses (300 bytes, a NUL) rather than an exception."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


def _json_problem(path: Path, shown: str) -> str:
    if not _is_file(path):
        return f"{shown} is not a file"
    try:
        json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        return f"{shown} is not JSON: {str(exc)[:160]}"
    return ""


def _report_problem(path: Path, shown: str) -> str:
    """A viewer report: no GL object alive after closing, each event's errors located lines."""
    report = json.loads(path.read_text(encoding="utf-8"))
    if not isinstance(report, dict):
        return f"{shown} is not a JSON object"
    if report.get("live_objects_after_close"):
        return f"{shown}: {report['live_objects_after_close']} GL objects alive after closing"
    for ev in report.get("events") or []:
        for err in (ev.get("errors") or []) if isinstance(ev, dict) else []:
            if not isinstance(err, str) or "internal error" in err or "Traceback" in err or not DIAGNOSTIC.match(err):
                return f"{shown}: event {ev.get('action')!r} at frame {ev.get('frame')}: error not a located line: {compact(str(err))[:200]}"
    return ""


def _jsonl_rows(data: bytes) -> list[Any]:
    rows = []
    for line in data.decode("utf-8", "replace").splitlines():
        with contextlib.suppress(ValueError):
            rows.append(json.loads(line))
    return rows


def _batch_problem(inp: Path, folder: str, case: Case) -> str:
    table = inp / folder / "results.jsonl"
    if not _is_file(table):
        return f"{folder}/results.jsonl was not written"
    rows, before = [], _jsonl_rows(dict(case.files).get(os.path.join(folder, "results.jsonl"), b""))
    for i, line in enumerate(table.read_text(encoding="utf-8", errors="replace").splitlines()):
        try:
            rows.append(json.loads(line))
        except ValueError:
            return f"{folder}/results.jsonl line {i + 1} is not JSON: {line[:80]!r}"
    for row in rows[:200]:
        if not isinstance(row, dict) or row.get("status") != "ok" or row in before:
            continue  # a row of an earlier run (the harness's) kept as it was: not this run's claim
        exr = inp / folder / str(row.get("output", ""))
        if not _is_file(exr):
            return f"{folder}/results.jsonl has an ok row for {row.get('output')!r}, which is not there"
        if hashlib.sha256(exr.read_bytes()).hexdigest() != row.get("sha256"):
            return f"{folder}/{row.get('output')} does not have its row's sha256"
        if problem := _exr_problem(exr, f"{folder}/{row.get('output')}"):
            return problem
    return ""


def _leak_in_outputs(inp: Path, case: Case, code: int | None) -> str:
    """A text file the command wrote (a batch table, a tradeoff table, a report) that quotes what lies outside."""
    if code not in _WRITES_ON.get(case.command, ()):
        return ""
    folders, files = _declared_folders(case), _declared_outputs(case)
    for name in _listing(inp):
        if name.endswith(_TEXT_OUTPUTS) and (name in files or _under(name, folders)) and _is_file(inp / name):  # not a FIFO
            with contextlib.suppress(OSError):
                data = (inp / name).read_bytes()[: 8 << 20]
                if data == dict(case.files).get(name):
                    continue  # an input the command left as it was
                text = data.decode("utf-8", "replace")
                for line in text.splitlines():
                    if any(m in line for m in LEAK_MARKERS):
                        return f"{name}: {compact(line.strip())[:240]}"
    return ""


def _exr_problem(path: Path, shown: str) -> str:
    import numpy as np
    import OpenImageIO as oiio

    buf = oiio.ImageBuf(str(path))
    px = buf.get_pixels(oiio.FLOAT)
    if buf.has_error or px is None:
        return f"{shown} does not read back: {buf.geterror()}"
    bad = ~np.isfinite(np.asarray(px))
    if not bad.any():
        return ""
    names = buf.spec().channelnames
    chans = sorted({names[i] for i in np.nonzero(bad)[-1]})
    return f"{shown} holds {int(bad.sum())} non-finite values (channels {', '.join(chans)})"


def _gl_objects() -> int:
    mod = sys.modules.get("rgraph.gl.context")
    count = getattr(mod, "live_object_count", None)
    return int(count()) if callable(count) else 0


def _crash_reports(tmp: Path) -> str:
    texts = []
    for d in sorted(tmp.glob("rgraph-crash-*")):
        with contextlib.suppress(OSError):
            texts.append((d / "report.txt").read_text(errors="replace")[:8000])
    return "\n".join(texts)


# =================================================================== pool


@dataclass
class _Slot:
    number: int
    proc: Any
    conn: Connection
    stack: Path
    state: str = "starting"  # starting | idle | busy
    case: Case | None = None
    root: Path | None = None
    since: float = 0.0
    served: int = 0


class Pool:
    """Persistent workers: hands out cases, collects outcomes, replaces workers that hang, die or need recycling."""

    def __init__(self, workers: int, limits: Limits, root: Path, on_outcome: Callable[[Outcome, Path], None]) -> None:
        self.limits, self.root, self.on_outcome = limits, root, on_outcome
        self.ctx = multiprocessing.get_context("spawn")
        self.slots = [self._spawn(i) for i in range(max(1, workers))]
        self.submitted = 0
        self.failed_starts = 0

    def __enter__(self) -> Pool:
        return self

    def __exit__(self, *exc: object) -> None:
        for s in self.slots:
            with contextlib.suppress(Exception):
                s.conn.send(None)
        for s in self.slots:
            s.proc.join(timeout=5)
            if s.proc.is_alive():
                s.proc.kill()
                s.proc.join()

    def _spawn(self, number: int) -> _Slot:
        parent, child = self.ctx.Pipe()
        stack = self.root / f"worker{number}.stack"
        proc = self.ctx.Process(target=worker_main, args=(child, self.limits, str(stack)), daemon=True)
        proc.start()
        child.close()
        return _Slot(number, proc, parent, stack, since=time.monotonic())

    def submit(self, case: Case) -> None:
        while True:
            while not any(s.state == "idle" for s in self.slots):
                self._pump(0.5)
            slot = next(s for s in self.slots if s.state == "idle")
            if slot.proc.is_alive():
                break
            self._replace(slot)  # died between inputs: nothing of this case ran, so nothing to blame on it
        self.submitted += 1
        slot.case, slot.root = case, self.root / f"c{self.submitted:06d}"
        slot.state, slot.since = "busy", time.monotonic()
        slot.conn.send((case, str(slot.root)))

    def drain(self) -> None:
        while any(s.state == "busy" for s in self.slots):
            self._pump(0.5)

    def _pump(self, timeout: float) -> None:
        live = [s for s in self.slots if s.state != "idle"]
        ready = multiprocessing.connection.wait([s.conn for s in live] + [s.proc.sentinel for s in live], timeout)
        for s in live:
            if s.conn in ready or s.proc.sentinel in ready:
                self._service(s)
        for s in self.slots:
            if s.state == "busy" and time.monotonic() - s.since > self.limits.hang_s:
                self._lost(s, "hang")
            elif s.state == "starting" and time.monotonic() - s.since > 120:
                self._lost(s, "start")

    def _service(self, s: _Slot) -> None:
        try:
            msg = s.conn.recv() if s.conn.poll() else None
        except (EOFError, OSError):
            msg = None
        if msg is None:
            if not s.proc.is_alive():
                self._lost(s, "crash")
            return
        if s.state == "starting":
            s.state = "idle"
            return
        assert s.case is not None and s.root is not None
        outcome = _outcome_from(s.case, msg)
        s.served += 1
        restart = outcome.status in ("timeout", "memory", "exception") or s.served >= self.limits.recycle_after
        self._deliver(s, outcome)
        if restart:
            self._replace(s)

    def _deliver(self, s: _Slot, outcome: Outcome) -> None:
        assert s.root is not None
        root = s.root
        s.state, s.case, s.root = "idle", None, None
        self.on_outcome(outcome, root)

    def _lost(self, s: _Slot, why: str) -> None:
        """A worker that hung, died, or never started: kill it, report its case, start another."""
        s.proc.kill()
        s.proc.join()
        if s.state == "busy" and s.case is not None and s.root is not None:
            code = s.proc.exitcode
            self._deliver(s, Outcome(
                case=s.case, status=why, exit=None, wall=time.monotonic() - s.since, stdout=_tail(s.root / "stdout"),
                stderr=_tail(s.root / "stderr"), error=_tail(s.stack, 16_000),
                signal=(-code if isinstance(code, int) and code < 0 and why == "crash" else None)))
        elif s.state == "starting":
            self.failed_starts += 1
            if self.failed_starts > 5:
                raise RuntimeError("fuzz workers do not start (does `rgraph render deferred default` work here?)")
        self._replace(s)

    def _replace(self, s: _Slot) -> None:
        with contextlib.suppress(Exception):
            s.conn.send(None)
        s.proc.join(timeout=2)
        if s.proc.is_alive():
            s.proc.kill()
            s.proc.join()
        self.slots[self.slots.index(s)] = self._spawn(s.number)


def _outcome_from(case: Case, msg: dict[str, Any]) -> Outcome:
    return Outcome(case=case, status=msg["status"], exit=msg["exit"], wall=msg["wall"], cpu=msg.get("cpu", 0.0), stdout=msg["stdout"], stderr=msg["stderr"],
                   error=msg["error"], left_behind=tuple(msg["left_behind"]), outside_changed=tuple(msg["outside_changed"]),
                   output_problem=msg["output_problem"], output_leak=msg.get("output_leak", ""), gl_leaked=msg["gl_leaked"],
                   crash_report=msg["crash_report"])


# =================================================================== properties

# FILE:LINE:COL, or FILE alone for what concerns a whole file (a path that cannot be read at all)
DIAGNOSTIC = re.compile(r"^(?P<file>.+?)(?::(?P<line>\d+):(?P<col>\d+))?: (?P<sev>error|warning): (?P<msg>\S.*) \[(?P<rule>[a-z0-9][a-z0-9-]*)\]$")
_CLICK_USAGE = re.compile(r"^(Usage: |Try '.*' for help\.$|Error: )")
_FRAME = re.compile(r'File "(?P<file>[^"]*?(?P<rel>rgraph/[^"]+))", line (?P<line>\d+),? in (?P<fn>[\w<>]+)')


def normalize(line: str) -> str:
    """A message with its specifics (locations, quoted values, paths, numbers) masked: the dedup key."""
    s = re.sub(r"^\S+?(:\d+:\d+)?: (?=error|warning)", "<loc>: ", line.strip())
    s = re.sub(r"'[^']*'|\"[^\"]*\"", "'…'", s)
    s = re.sub(r"(?:/[^\s/:;,)']+)+/?", "<path>", s)
    s = re.sub(r"\d+(?:\.\d+)?(?:e[-+]?\d+)?", "N", s)
    return s[:200]


def innermost_frame(text: str) -> str:
    """``rgraph/x.py:func`` of the innermost rgraph frame of a traceback (or of a faulthandler dump)."""
    frames = list(_FRAME.finditer(text))
    if not frames:
        return ""
    m = frames[0] if "most recent call first" in text else frames[-1]
    return f"{m['rel']}:{m['fn']}"


def _exception_line(text: str) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln and not ln.startswith(" ")]
    return lines[-1] if lines else ""


def _first_line(o: Outcome) -> str:
    for text in (o.stderr, o.stdout):
        for ln in text.splitlines():
            if ln.strip():
                return compact(ln.strip())[:300]
    return ""


def size_class(argv: Sequence[str]) -> str:
    """``--size`` of 4 megapixels or more is a big output; time findings are grouped by it."""
    m = re.match(r"^\s*(\d+)\s*[xX]\s*(\d+)\s*$", option(argv, ("--size",)) or "")
    big = m is not None and int(m[1]) * int(m[2]) >= 4 << 20
    return "output of 4 Mpx or more" if big else "small output"


def _primary(o: Outcome, limits: Limits) -> Finding | None:
    cmd, text = o.case.command, o.stdout + o.stderr
    if o.status == "hang":
        return Finding("hang", cmd, None, f"no answer within {limits.hang_s:g} s (worker killed)", innermost_frame(o.error),
                       size_class(o.case.argv))
    if o.status == "crash":
        sig = signal.Signals(o.signal).name if o.signal else "exit without an answer"
        fatal = next((ln for ln in o.error.splitlines() if ln.startswith("Fatal Python error")), "") or _first_line(o)
        return Finding("crash", cmd, None, f"worker died ({sig})" + (f": {fatal}" if fatal else ""), innermost_frame(o.error))
    if o.status == "harness":
        return Finding("harness-error", cmd, None, _exception_line(o.error), innermost_frame(o.error))
    if o.status in ("timeout", "memory", "exception"):
        kind = {"timeout": "timeout", "memory": "memory-error", "exception": "uncaught-exception"}[o.status]
        what = f"still running after {limits.alarm_s:g} s" if o.status == "timeout" else _exception_line(o.error)
        return Finding(kind, cmd, None, what, innermost_frame(o.error), size_class(o.case.argv) if o.status == "timeout" else "")
    if o.exit == 3 or "internal error" in text:
        line = next((ln for ln in text.splitlines() if "internal error" in ln), _first_line(o))
        exc, frame = _exception_line(o.crash_report).split(":")[0], innermost_frame(o.crash_report)
        return Finding("internal-error", cmd, o.exit, line, frame, f"{exc} at {frame}" if frame else "")
    if o.exit not in (0, 1, 2):
        return Finding("exit-code", cmd, o.exit, f"exit {o.exit}: {_first_line(o)}")
    if "Traceback" in text:
        return Finding("traceback", cmd, o.exit, _exception_line(text[text.index("Traceback"):]), innermost_frame(text))
    return None


_NO_POSITION = re.compile(r"^(?P<file>.*?): (?:error|warning): .*\[(?P<rule>[a-z0-9-]+)\]$")


def format_violation(line: str) -> str:
    """What is wrong with a stderr line that is not ``FILE:LINE:COL: error|warning: message [rule]`` (the dedup key)."""
    if m := _NO_POSITION.match(line):
        return f"no LINE:COL after {'an empty FILE' if not m['file'] else 'FILE'} [{m['rule']}]"
    if re.search(r": (error|warning): ", line):
        return "no [rule] at the end"
    return "not a diagnostic (a continuation line, or free text)"


def compact(text: str) -> str:
    """Long runs of one character shown as ``n×300``; the crash-report trailer of an internal error left out."""
    text = re.sub(r" \(a bug: please report it.*\)$", "", text)
    return re.sub(r"(.)\1{39,}", lambda m: f"{m.group(1)}×{len(m.group(0))}", text)


# the one non-diagnostic line a command prints on stderr by design (its stdout is for data: the viewer's `p` key prints a
# camera mapping there, a batch's summary table goes there)
STATUS_LINES = {
    "view": re.compile(r"^\d+ frames, \S+ fps; viewer overhead \S+ ms CPU a frame \(median\); \d+ rebuilds, \d+ uniform updates, "
                       r"\d+ failed changes$"),
    "batch": re.compile(r"^batch: \d+ jobs failed with \d+ distinct errors? \(above\); a rerun retries them$"),
}


def _bad_lines(o: Outcome) -> list[str]:
    bad = []
    status = STATUS_LINES.get(o.case.command)
    for ln in o.stderr.splitlines():
        if not ln.strip() or "internal error" in ln or DIAGNOSTIC.match(ln) or (status is not None and status.match(ln)):
            continue
        if o.exit == 2 and _CLICK_USAGE.match(ln):
            continue
        bad.append(ln)
    return bad


def _secondary(o: Outcome, limits: Limits, explained: bool) -> list[Finding]:
    cmd, text, out = o.case.command, o.stdout + o.stderr, []
    bad = _bad_lines(o) if o.status == "done" else []
    if bad:
        out.append(Finding("bad-format", cmd, o.exit, compact(bad[0])[:300], format_violation(bad[0])))
    if o.status == "done" and o.cpu > limits.time_s:
        out.append(Finding("slow", cmd, o.exit, f"took {o.cpu:.1f} s of CPU ({o.wall:.1f} s wall; limit {limits.time_s:g} s)",
                           group=size_class(o.case.argv)))
    if o.left_behind:
        out.append(Finding("left-behind", cmd, o.exit, f"left {', '.join(o.left_behind)[:300]} after: {_first_line(o)}"))
    if o.outside_changed:
        out.append(Finding("outside-changed", cmd, o.exit, f"changed outside the input folder: {', '.join(o.outside_changed)}"))
    leaked = [m for m in LEAK_MARKERS if m in text]
    if leaked:
        line = next(ln for ln in text.splitlines() if any(m in ln for m in leaked))
        out.append(Finding("secret-leak", cmd, o.exit, line[:300]))
    if o.output_leak:
        out.append(Finding("secret-leak", cmd, o.exit, f"written into {o.output_leak}"))
    if o.output_problem:
        out.append(Finding("bad-output", cmd, o.exit, o.output_problem))
    if o.gl_leaked > 0:
        out.append(Finding("gl-leak", cmd, o.exit, f"{o.gl_leaked} GL objects left alive after: {_first_line(o)}"))
    if _json_broken(o):
        out.append(Finding("bad-json", cmd, o.exit, f"--format json printed no JSON: {o.stdout[:120]!r}"))
    if o.case.expect is not None and o.exit not in o.case.expect and not explained:
        out.append(Finding("unexpected-exit", cmd, o.exit, f"expected exit {'/'.join(map(str, o.case.expect))}, got {o.exit}: "
                                                           f"{_first_line(o)}", o.case.name))
    return out


def _json_broken(o: Outcome) -> bool:
    if o.status != "done" or o.exit not in (0, 1) or option(o.case.argv, ("--format",)) != "json" or not o.stdout.strip():
        return False
    try:
        json.loads(o.stdout)
    except ValueError:
        return True
    return False


def check(o: Outcome, limits: Limits) -> list[Finding]:
    """Every property ``o`` breaks (none for a good run)."""
    primary = _primary(o, limits)
    return ([primary] if primary else []) + _secondary(o, limits, primary is not None)


# =================================================================== report


@dataclass
class Distinct:
    finding: Finding
    first: str  # the case that showed it first
    count: int = 1
    reproducer: str = ""
    corpus: str = ""


@dataclass
class _Row:
    name: str
    origin: str
    command: str
    exit: int | None
    status: str
    wall: float
    left_behind: bool
    note: str


class Report:
    """Outcomes in, distinct findings (each with a saved reproducer) and a summary out."""

    def __init__(self, cfg: Config) -> None:
        self.cfg, self.limits = cfg, cfg.limits
        self.rows: list[_Row] = []
        self.distinct: dict[tuple[str, str, str, str], Distinct] = {}
        self.wall = 0.0
        self.save_dir = cfg.save_dir
        if self.save_dir is not None:
            _clear_saved(self.save_dir)

    def add(self, o: Outcome, root: Path) -> None:
        self.rows.append(_Row(o.case.name, o.case.origin, o.case.command, o.exit, o.status, o.wall, bool(o.left_behind), o.case.note))
        for f in check(o, self.limits):
            d = self.distinct.get(f.key)
            if d is not None:
                d.count += 1
                continue
            d = Distinct(f, o.case.name, corpus=o.case.note if o.case.origin == "corpus" else "")
            self.distinct[f.key] = d
            if self.save_dir is not None:
                d.reproducer = str(save_reproducer(self.save_dir, len(self.distinct), f, o))
        _rmtree(root)
        if self.cfg.progress is not None:
            self.cfg.progress(len(self.rows))

    # ---------------------------------------------------------- text

    def finding_lines(self) -> list[str]:
        """One line per distinct finding: what broke, how often, where to reproduce it."""
        out = []
        for d in self.distinct.values():
            f = d.finding
            where = f" at {f.where}" if f.where and f.kind != "unexpected-exit" else ""
            repro = d.corpus or d.reproducer or d.first
            out.append(f"[{f.kind}] rgraph {f.command} (exit {f.exit}): {compact(f.line)}{where}  x{d.count}  -> {repro}")
        return out

    def summary(self) -> str:
        n, wall = len(self.rows), max(self.wall, 1e-9)
        head = [f"rgraph fuzz: {n} inputs in {wall:.1f} s ({n / wall:.1f} inputs/s, {self.cfg.workers} workers, seed {self.cfg.seed})", ""]
        return "\n".join(head + self._by_command() + [""] + self._exits() + [""] + self._problems() + [""] + self._slowest() + [""]
                         + [f"distinct findings: {len(self.distinct)}"] + [f"  {ln}" for ln in self.finding_lines()])

    def _by_command(self) -> list[str]:
        origins = sorted({r.origin for r in self.rows})
        cmds = sorted({r.command for r in self.rows}, key=lambda c: (c not in COMMANDS, c))
        table = [["inputs by command", *cmds, "total"]]
        for origin in origins:
            rows = [r for r in self.rows if r.origin == origin]
            table.append([f"  {origin}", *[str(sum(r.command == c for r in rows)) for c in cmds], str(len(rows))])
        table.append(["  all", *[str(sum(r.command == c for r in self.rows)) for c in cmds], str(len(self.rows))])
        return _table(table)

    def _exits(self) -> list[str]:
        codes = sorted({str(r.exit) if r.status == "done" else r.status for r in self.rows}, key=lambda c: (not c.isdigit(), c))
        table = [["exit codes", *codes]]
        for c in sorted({r.command for r in self.rows}):
            table.append([f"  {c}", *[str(sum(r.command == c and (str(r.exit) if r.status == "done" else r.status) == k for r in self.rows))
                                      for k in codes]])
        return _table(table)

    def _problems(self) -> list[str]:
        kinds = Counter(d.finding.kind for d in self.distinct.values())
        hits: Counter[str] = Counter()
        for d in self.distinct.values():
            hits[d.finding.kind] += d.count
        over = [r for r in self.rows if r.status in ("timeout", "hang")]
        lines = [f"tracebacks / internal errors: {sum(hits[k] for k in ('traceback', 'internal-error', 'uncaught-exception'))} inputs, "
                 f"{sum(kinds[k] for k in ('traceback', 'internal-error', 'uncaught-exception'))} distinct",
                 f"crashes (worker died): {hits['crash']}; memory errors: {hits['memory-error']}",
                 f"over {self.limits.time_s:g} s of CPU: {hits['slow']}; stopped: {len(over)} "
                 f"({sum(r.status == 'timeout' for r in over)} by SIGALRM after {self.limits.alarm_s:g} s, "
                 f"{sum(r.status == 'hang' for r in over)} killed after {self.limits.hang_s:g} s)",
                 f"files left behind: {sum(r.left_behind for r in self.rows)} inputs",
                 "findings by kind: " + (", ".join(f"{k} {hits[k]} ({kinds[k]} distinct)" for k in sorted(kinds)) or "none")]
        return lines

    def _slowest(self, n: int = 8) -> list[str]:
        rows = sorted(self.rows, key=lambda r: -r.wall)[:n]
        return ["slowest inputs:"] + [f"  {r.wall:6.2f} s  {r.command:<7} {r.status:<9} {r.name}  ({r.note})" for r in rows]

    def as_json(self) -> dict[str, Any]:
        wall = max(self.wall, 1e-9)
        return {
            "inputs": len(self.rows), "wall_s": round(self.wall, 2), "inputs_per_s": round(len(self.rows) / wall, 2),
            "workers": self.cfg.workers, "seed": self.cfg.seed, "heavy": self.cfg.heavy,
            "limits": {"time_s": self.limits.time_s, "alarm_s": self.limits.alarm_s, "hang_s": self.limits.hang_s, "memory_bytes": self.limits.memory_bytes},
            "by_command": dict(Counter(r.command for r in self.rows)), "by_origin": dict(Counter(r.origin for r in self.rows)),
            "exit_codes": {f"{c} {k}": v for (c, k), v in Counter((r.command, str(r.exit) if r.status == "done" else r.status)
                                                                   for r in self.rows).items()},
            "slowest": [{"name": r.name, "command": r.command, "wall_s": round(r.wall, 3), "status": r.status, "note": r.note}
                        for r in sorted(self.rows, key=lambda r: -r.wall)[:20]],
            "findings": [{"kind": d.finding.kind, "command": d.finding.command, "exit": d.finding.exit, "line": d.finding.line,
                          "where": d.finding.where, "count": d.count, "first": d.first, "corpus": d.corpus, "reproducer": d.reproducer}
                         for d in self.distinct.values()],
        }


def _table(rows: list[list[str]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(r, widths))) for r in rows]


def _clear_saved(folder: Path) -> None:
    """Reproducers of an earlier run in ``folder`` (ours only: ``NNN-kind-command`` folders and findings.txt)."""
    if not folder.is_dir():
        return
    for p in folder.iterdir():
        if p.is_dir() and re.match(r"^\d{3,}-", p.name):
            _rmtree(p)
    with contextlib.suppress(OSError):
        (folder / "findings.txt").unlink()


def save_reproducer(folder: Path, number: int, f: Finding, o: Outcome) -> Path:
    """The case's files, its command and what it printed, in ``folder/NNN-kind-command``."""
    d = folder / f"{number:03d}-{f.kind}-{f.command or 'none'}"
    d.mkdir(parents=True, exist_ok=True)
    for base, files in (("in", o.case.files), ("outside", o.case.outside)):
        for rel, data in files:
            target = _safe_join(d / base, rel)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)
    (d / "in").mkdir(exist_ok=True)
    setup = [" ".join(a) for a in o.case.setup]
    (d / "case.json").write_text(json.dumps({"name": o.case.name, "origin": o.case.origin, "note": o.case.note, "argv": list(o.case.argv),
                                             "setup": [list(a) for a in o.case.setup], "expect": o.case.expect}, indent=2))
    (d / "command.txt").write_text(f"# from in/{', after setup: ' + '; '.join(setup) if setup else ''}\n{o.case.shell()}\n")
    (d / "finding.txt").write_text(f"[{f.kind}] {f.line}\nwhere: {f.where}\nstatus: {o.status}, exit {o.exit}, {o.wall:.2f} s\n"
                                   f"left behind: {list(o.left_behind)}\noutput: {o.output_problem}\n")
    for name, text in (("stdout.txt", o.stdout), ("stderr.txt", o.stderr), ("error.txt", o.error), ("crash-report.txt", o.crash_report)):
        if text:
            (d / name).write_text(text)
    with (folder / "findings.txt").open("a") as fh:
        fh.write(f"{d.name}: [{f.kind}] rgraph {f.command} (exit {f.exit}): {f.line}\n")
    return d


def _rmtree(path: Path) -> None:
    """Remove a case folder, read-only folders and FIFOs included."""
    if not path.exists():
        return
    for dirpath, dirnames, _ in os.walk(path):
        for name in dirnames:
            with contextlib.suppress(OSError):
                os.chmod(os.path.join(dirpath, name), 0o755)
    shutil.rmtree(path, ignore_errors=True)


# =================================================================== runs


def run_fuzz(cfg: Config) -> Report:
    """The corpus, then ``cfg.inputs`` minus its size generated inputs, through ``cfg.workers`` workers."""
    corpus = load_corpus() if cfg.corpus else []
    report = Report(cfg)
    run_root = Path(tempfile.mkdtemp(prefix="rgraph-fuzz-"))
    t0 = time.perf_counter()
    try:
        with Pool(cfg.workers, cfg.limits, run_root, report.add) as pool:
            for case in corpus[: cfg.inputs]:
                pool.submit(case)
            set_hypothesis_home_dir(run_root / "hypothesis")  # its caches, not a .hypothesis/ in the working directory
            generate(cfg.inputs - min(len(corpus), cfg.inputs), cfg.seed, cfg.heavy, pool.submit, open_findings=cfg.open_findings)
            pool.drain()
    finally:
        set_hypothesis_home_dir(None)
        report.wall = time.perf_counter() - t0
        _rmtree(run_root)
    return report


def load_reproducer(folder: Path) -> Case:
    """The case a saved reproducer folder holds."""
    meta = json.loads((folder / "case.json").read_text())

    def files(base: Path) -> tuple[tuple[str, bytes], ...]:
        return tuple((str(p.relative_to(base)), p.read_bytes()) for p in sorted(base.rglob("*")) if p.is_file()) if base.is_dir() else ()

    return Case(name=meta["name"], origin=meta["origin"], argv=tuple(meta["argv"]), files=files(folder / "in"),
                outside=files(folder / "outside"), setup=tuple(tuple(a) for a in meta["setup"]),
                expect=tuple(meta["expect"]) if meta.get("expect") else None, note=meta.get("note", ""))


def replay(folder: Path, limits: Limits | None = None) -> tuple[Outcome, list[Finding]]:
    """Run one saved reproducer again (in a fresh worker) and judge it."""
    limits = limits or Limits()
    got: list[Outcome] = []
    run_root = Path(tempfile.mkdtemp(prefix="rgraph-fuzz-replay-"))
    try:
        with Pool(1, limits, run_root, lambda o, root: got.append(o)) as pool:
            pool.submit(load_reproducer(folder))
            pool.drain()
    finally:
        _rmtree(run_root)
    return got[0], check(got[0], limits)
