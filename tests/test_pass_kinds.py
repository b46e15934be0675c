"""The pass-kind registry (rgraph/core/pass_kinds.py) is the one place a kind is declared: its YAML
model and its GL executor are registered against it, and no module compares kind names."""

from __future__ import annotations

import ast
from pathlib import Path

from rgraph.core.pass_kinds import PASS_KINDS
from rgraph.lang.model import PASS_MODELS

ROOT = Path(__file__).resolve().parents[1] / "rgraph"


def test_every_kind_has_a_yaml_model_and_a_gl_executor() -> None:
    from rgraph.gl.passes import KINDS

    assert set(PASS_MODELS) == set(PASS_KINDS)
    assert set(KINDS) == set(PASS_KINDS)
    for name, executor in KINDS.items():
        assert executor.kind == name


def test_each_models_stage_fields_are_the_registrys_stages() -> None:
    """A stage the registry calls required is a required field of the kind's model; every other stage it
    links is an optional field (a default shader or none)."""
    for name, spec in PASS_KINDS.items():
        fields = PASS_MODELS[name].model_fields
        for stage in spec.stages:
            assert stage in fields, (name, stage)
            assert fields[stage].is_required() == (stage in spec.required_stages), (name, stage)
        assert spec.required_stages <= set(spec.stages)
        assert set(spec.default_shaders) <= set(spec.stages) - spec.required_stages
        assert not (spec.dispatch and spec.attachments), name  # a compute dispatch has no framebuffer


def _kind_literals(tree: ast.AST) -> list[ast.Constant]:
    return [n for n in ast.walk(tree) if isinstance(n, ast.Constant) and n.value in PASS_KINDS]


def _kind_tests(tree: ast.AST) -> list[ast.Constant]:
    """Kind names used to tell kinds apart: compared (``==``, ``!=``, ``in``), as a dict's keys, or in a
    tuple, list or set naming several kinds (a table). A lone stage name (``text["compute"]``) is not."""
    out: list[ast.Constant] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Compare):
            out += _kind_literals(ast.Tuple(elts=[node.left, *node.comparators]))
        elif isinstance(node, ast.Dict):
            out += [k for k in node.keys if isinstance(k, ast.Constant) and k.value in PASS_KINDS]
        elif isinstance(node, (ast.Tuple, ast.List, ast.Set)):
            named = [e for e in node.elts if isinstance(e, ast.Constant) and e.value in PASS_KINDS]
            out += named if len(named) > 1 else []
    return out


def test_no_module_tells_kinds_apart_by_name() -> None:
    """Outside the registry no module compares kind names or keeps a table of them: everything asks the
    registry's traits (``p.spec.draws_scene``, ``.attachments``, ``.dispatch`` ...), and the YAML models
    and GL executors are registered by their own ``kind``."""
    found = []
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel != "core/pass_kinds.py":
            tree = ast.parse(path.read_text(), str(path))
            found += [f"{rel}:{c.lineno}: {c.value!r}" for c in _kind_tests(tree)]
    assert not found, "pass kinds told apart by name outside the registry:\n" + "\n".join(found)
