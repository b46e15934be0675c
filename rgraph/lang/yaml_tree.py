"""Safe YAML loading that remembers where every key and value came from.

PyYAML's safe composer gives a node tree with marks; we build plain Python
values from it ourselves so that we can (a) reject duplicate keys, (b) bound
the work an alias bomb can cause, and (c) keep a location for every key and
value. The located containers are ``dict``/``list`` subclasses, so pydantic
validates them like ordinary data, and error ``loc`` tuples can be mapped
back to ``file:line:col`` through :func:`locate`.
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from ..core.errors import Loc, YAMLError
from ..core.limits import MAX_FILE_BYTES, MAX_YAML_DEPTH, MAX_YAML_NODES
from ..core.paths import is_file

__all__ = ["YMap", "YList", "load_yaml", "parse_yaml", "parse_scalar", "locate", "data_tree", "MAX_FILE_BYTES",
           "MAX_NODES"]

MAX_NODES = MAX_YAML_NODES

class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """The safe loader, with numbers as YAML 1.2 reads them: ``1e-3`` and ``2e0`` are floats (YAML 1.1,
    PyYAML's default, wants a dot and reads them as strings)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def parse_scalar(text: str) -> Any:
    """One YAML value (a ``--set`` value, a swept value) read with the same rules and limits as the files
    (an alias bomb in a value is refused as one in a file is, not expanded); mappings and lists plain."""
    return _plain(parse_yaml(text, "--set"))


def _plain(node: Any) -> Any:
    if isinstance(node, dict):
        return {k: _plain(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_plain(v) for v in node]
    return node


_PLAIN_TAGS = {"tag:yaml.org,2002:seq", "tag:yaml.org,2002:map", "tag:yaml.org,2002:omap"}


class YMap(dict[Any, Any]):
    """A mapping that knows the location of itself, its keys and its values."""

    __slots__ = ("loc", "key_locs", "value_locs")

    def __init__(self, loc: Loc) -> None:
        super().__init__()
        self.loc = loc
        self.key_locs: dict[Any, Loc] = {}
        self.value_locs: dict[Any, Loc] = {}


class YList(list[Any]):
    """A sequence that knows the location of itself and of each item."""

    __slots__ = ("loc", "item_locs")

    def __init__(self, loc: Loc) -> None:
        super().__init__()
        self.loc = loc
        self.item_locs: list[Loc] = []


def _mark(file: str, node: yaml.Node) -> Loc:
    m = node.start_mark
    quoted = isinstance(node, yaml.ScalarNode) and node.style in ('"', "'")
    return Loc(file, m.line + 1, m.column + 1 + int(quoted))


class _Builder:
    def __init__(self, file: str, loader: Any) -> None:
        self.file = file
        self.loader = loader
        self.count = 0

    def _scalar(self, node: yaml.ScalarNode) -> Any:
        """A scalar's value; one Python cannot make (an integer of more than 4,300 digits: its str-to-int
        limit) is a located error, not a ValueError."""
        try:
            return self.loader.construct_object(node, deep=True)
        except (ValueError, OverflowError) as exc:
            why = "an integer of too many digits" if "digits" in str(exc) else f"a value YAML cannot make ({exc})"
            raise YAMLError.at(_mark(self.file, node), f"{why}: {str(node.value)[:20]}...", "yaml-value") from None

    def build(self, node: yaml.Node, depth: int = 0) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise YAMLError.at(
                _mark(self.file, node),
                f"document expands to more than {MAX_NODES} nodes (alias bomb?)",
                "yaml-too-large",
            )
        if depth > MAX_YAML_DEPTH:
            raise YAMLError.at(_mark(self.file, node), f"nesting deeper than {MAX_YAML_DEPTH} levels", "yaml-too-deep")
        if isinstance(node, yaml.ScalarNode):
            return self._scalar(node)
        if isinstance(node, (yaml.SequenceNode, yaml.MappingNode)) and node.tag not in _PLAIN_TAGS:
            raise YAMLError.at(_mark(self.file, node), f"unsupported YAML tag {node.tag!r}", "yaml-syntax")
        if isinstance(node, yaml.SequenceNode):
            seq = YList(_mark(self.file, node))
            for item in node.value:
                seq.item_locs.append(_mark(self.file, item))
                seq.append(self.build(item, depth + 1))
            return seq
        if isinstance(node, yaml.MappingNode):
            self.loader.flatten_mapping(node)
            out = YMap(_mark(self.file, node))
            for knode, vnode in node.value:
                if not isinstance(knode, yaml.ScalarNode):
                    raise YAMLError.at(_mark(self.file, knode), "mapping keys must be scalars", "yaml-key")
                key = self._scalar(knode)
                try:
                    hash(key)
                except TypeError:
                    raise YAMLError.at(_mark(self.file, knode), "unhashable mapping key", "yaml-key") from None
                if key in out:
                    first = out.key_locs[key]
                    raise YAMLError.at(
                        _mark(self.file, knode),
                        f"duplicate key {key!r} (first defined at line {first.line})",
                        "duplicate-key",
                    )
                out.key_locs[key] = _mark(self.file, knode)
                out.value_locs[key] = _mark(self.file, vnode)
                out[key] = self.build(vnode, depth + 1)
            return out
        raise YAMLError.at(_mark(self.file, node), "unsupported YAML node", "yaml-syntax")


def _char_at(text: str, line: int, col: int) -> str:
    lines = text.split("\n")
    if 0 <= line < len(lines) and 0 <= col < len(lines[line]):
        return lines[line][col]
    return ""


def parse_yaml(text: str, file: str) -> Any:
    """Parse YAML text into located containers; raise :class:`YAMLError` on any problem."""
    loader = _Loader(text)
    try:
        try:
            node = loader.get_single_node()
        except yaml.MarkedYAMLError as exc:
            mark = exc.problem_mark or exc.context_mark
            problem = exc.problem or exc.context or "malformed YAML"
            loc = Loc(file, mark.line + 1, mark.column + 1) if mark else Loc(file, 1, 1)
            if mark is not None and _char_at(text, mark.line, mark.column) == "\t":
                problem += ": a tab (YAML forbids tabs for indentation)"
            raise YAMLError.at(loc, problem, "yaml-syntax") from None
        except yaml.YAMLError as exc:
            raise YAMLError.at(Loc(file, 1, 1), str(exc).splitlines()[0], "yaml-syntax") from None
        except RecursionError:
            raise YAMLError.at(Loc(file, 1, 1), "nesting too deep to parse", "yaml-too-deep") from None
        if node is None:
            return YMap(Loc(file, 1, 1))
        try:
            return _Builder(file, loader).build(node)
        except yaml.constructor.ConstructorError as exc:
            mark = exc.problem_mark
            loc = Loc(file, mark.line + 1, mark.column + 1) if mark else Loc(file, 1, 1)
            raise YAMLError.at(loc, exc.problem or "cannot construct value", "yaml-syntax") from None
        except RecursionError:
            raise YAMLError.at(Loc(file, 1, 1), "nesting too deep to parse", "yaml-too-deep") from None
    finally:
        loader.dispose()


def load_yaml(path: str | os.PathLike[str], display: str | None = None) -> Any:
    """Read and parse a YAML file with size, encoding and syntax checks."""
    p = Path(path)
    name = display or str(path)
    try:
        size = p.stat().st_size
    except OSError as exc:
        raise YAMLError.at(Loc(name), f"cannot read file: {exc.strerror}", "io") from None
    if not is_file(p):
        raise YAMLError.at(Loc(name), "not a regular file", "io")
    if size > MAX_FILE_BYTES:
        raise YAMLError.at(
            Loc(name, 1, 1),
            f"file is {size / 1e6:.1f} MB; rgraph YAML files are limited to {MAX_FILE_BYTES // (1024 * 1024)} MiB",
            "yaml-too-large",
        )
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise YAMLError.at(Loc(name), f"cannot read file: {exc.strerror}", "io") from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise YAMLError.at(Loc(name, line, 1), "file is not valid UTF-8", "yaml-encoding") from None
    if "\x00" in text:
        raise YAMLError.at(Loc(name, 1, 1), "file contains NUL bytes (binary?)", "yaml-encoding")
    return parse_yaml(text, name)


def locate(tree: Any, path: Sequence[Any], *, key: bool = False) -> Loc | None:
    """The location of ``path`` inside a located tree: the deepest component that exists.

    With ``key=True`` the location of the last key itself (for "unknown key"
    errors) is returned instead of its value. Components that do not exist in
    the data (pydantic union tags, for example) are skipped.
    """
    node = tree
    best: Loc | None = getattr(tree, "loc", None)
    for i, part in enumerate(path):
        last = i == len(path) - 1
        if isinstance(node, YMap):
            # a scalar with parts still to come is not where they are: `compute` in pydantic's
            # passes.x.compute.dispatch is the union branch, not the pass's `compute:` file name
            if part in node and (last or isinstance(node[part], (YMap, YList))):
                best = node.key_locs[part] if (last and key) else node.value_locs[part]
                node = node[part]
                continue
            continue  # a union tag or a missing key: stay at the parent
        if isinstance(node, YList):
            if isinstance(part, int) and 0 <= part < len(node):
                best = node.item_locs[part]
                node = node[part]
                continue
            continue
        break
    return best


def data_tree(data: Any, file: str) -> Any:
    """Data given as a Python mapping (a pipeline, a scene, a camera) as a located tree: read through the
    same loader as a file (its limits and number rules), every location a key path
    (``<pipeline>:passes.blur.repeat.count``), since the user never saw a YAML text to point into."""
    try:
        text = yaml.safe_dump(_python_values(data, 0), sort_keys=False)
    except yaml.YAMLError as exc:  # a value YAML cannot hold (an object, a function): one line, not a traceback
        raise YAMLError.at(Loc(file, 0, 0), f"a value of the mapping cannot be read as data: {str(exc).splitlines()[0]}",
                           "bad-value") from None
    return _located_by_path(parse_yaml(text, file), file)


def _python_values(data: Any, depth: int) -> Any:
    """numpy numbers and arrays, paths and tuples as the plain values a YAML file would give (they were a
    raw RepresenterError); nesting bounded as a file's is."""
    if depth > MAX_YAML_DEPTH:
        raise YAMLError.at(Loc("<data>", 0, 0), f"nesting deeper than {MAX_YAML_DEPTH} levels", "yaml-too-deep")
    if isinstance(data, dict):
        return {(_python_values(k, depth + 1) if not isinstance(k, str) else k): _python_values(v, depth + 1)
                for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [_python_values(v, depth + 1) for v in data]
    if isinstance(data, os.PathLike):
        return os.fspath(data)
    tolist = getattr(data, "tolist", None)  # numpy scalars and arrays, without importing numpy here
    if callable(tolist) and type(data).__module__ == "numpy":
        return _python_values(tolist(), depth + 1)
    return data


def _located_by_path(tree: Any, file: str) -> Any:
    """``tree`` with every location a key path instead of a line and column."""

    def walk(node: Any, path: str) -> None:
        if isinstance(node, YMap):
            node.loc = Loc(file, 0, 0, path)
            for k in node:
                sub = f"{path}.{k}" if path else str(k)
                node.key_locs[k] = node.value_locs[k] = Loc(file, 0, 0, sub)
                walk(node[k], sub)
        elif isinstance(node, YList):
            node.loc = Loc(file, 0, 0, path)
            node.item_locs = [Loc(file, 0, 0, f"{path}[{i}]") for i in range(len(node))]
            for i, item in enumerate(node):
                walk(item, f"{path}[{i}]")

    walk(tree, "")
    return tree
