"""``rgraph lint``: every check the compiler knows, plus the lint-only ones, as diagnostics."""

from __future__ import annotations

from typing import Sequence

from ..core.errors import Diagnostic, RGraphError, YAMLError

__all__ = ["lint_file"]


def lint_file(path: str, overrides: Sequence[str] = ()) -> tuple[list[Diagnostic], bool]:
    """Findings for one pipeline file, and whether the file could not be read at all."""
    from .compile import compile_plan
    from ..lang.loader import load_pipeline

    try:
        lp = load_pipeline(path)
        plan = compile_plan(lp, overrides=overrides, lint=True)
    except YAMLError as exc:
        return exc.diagnostics, True
    except RGraphError as exc:
        return exc.diagnostics, False
    return plan.warnings, False
