"""Malformed and hostile YAML: one line, exit 2, never a traceback; safe loading only."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_cli

from rgraph.core.errors import YAMLError
from rgraph.lang.yaml_tree import load_yaml, locate, parse_yaml


def _lint(path: Path):
    res = run_cli("lint", str(path))
    assert "Traceback" not in res.stdout + res.stderr
    return res


def _bomb() -> str:
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    prev = "a"
    for name in "bcdefghi":
        lines.append(f"{name}: &{name} [" + ",".join([f"*{prev}"] * 9) + "]")
        prev = name
    return "\n".join(lines) + "\n"


CASES = {
    "tabs": ("version: 1\nresources:\n\tout: {type: texture}\n", "3:1", "yaml-syntax"),
    "duplicate_keys": ("version: 1\nversion: 1\n", "2:1", "duplicate-key"),
    "truncated": ('version: 1\nname: "unterminated\n', "3:1", "yaml-syntax"),
    "billion_laughs": (_bomb(), None, "yaml-too-large"),
    "deep_nesting": ("a: " + "[" * 200 + "]" * 200 + "\n", None, "yaml-too-deep"),
    "recursive_alias": ("a: &x [*x]\n", None, "yaml-too-deep"),
    "python_tag": ("a: !!python/object/apply:os.system ['echo pwned']\n", "1:4", "yaml-syntax"),
    "not_utf8": (b"version: 1\nname: \xff\xfe\n", "2:1", "yaml-encoding"),
}


@pytest.mark.parametrize("name", list(CASES))
def test_malformed_yaml(tmp_path: Path, name: str) -> None:
    text, pos, rule = CASES[name]
    f = tmp_path / f"{name}.yaml"
    f.write_bytes(text if isinstance(text, bytes) else str(text).encode())
    res = _lint(f)
    assert res.exit_code == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, lines
    assert lines[0].endswith(f"[{rule}]")
    if pos:
        assert f"{name}.yaml:{pos}: error:" in lines[0]


def test_100_megabyte_file_is_refused_without_reading(tmp_path: Path) -> None:
    f = tmp_path / "huge.yaml"
    with f.open("wb") as fh:
        fh.write(b"version: 1\n")
        fh.truncate(100 * 1024 * 1024)
    res = _lint(f)
    assert res.exit_code == 2
    assert res.stderr.strip().endswith("error: file is 104.9 MB; rgraph YAML files are limited to 4 MiB [yaml-too-large]")


def test_python_tags_are_never_constructed(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    f = tmp_path / "evil.yaml"
    f.write_text(f"a: !!python/object/apply:os.system ['touch {marker}']\n")
    with pytest.raises(YAMLError):
        load_yaml(f)
    assert not marker.exists()


def test_locations_of_keys_and_values() -> None:
    tree = parse_yaml("a: 1\nb:\n  c: [1, 2, {d: x}]\n  'e': \"q\"\n", "f.yaml")
    assert str(locate(tree, ["b", "c", 2, "d"])) == "f.yaml:3:17"
    assert str(locate(tree, ["b", "e"], key=True)) == "f.yaml:4:4"  # inside the quotes
    assert str(locate(tree, ["b", "e"])) == "f.yaml:4:9"
    assert str(locate(tree, ["b", "missing", "deeper"])) == "f.yaml:3:3"  # falls back to the deepest existing node


def test_empty_file_is_an_empty_mapping(tmp_path: Path) -> None:
    f = tmp_path / "empty.yaml"
    f.write_text("")
    res = _lint(f)
    assert res.exit_code == 1
    assert "missing required key 'outputs' [missing-key]" in res.stderr
