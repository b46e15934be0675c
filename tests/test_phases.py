"""The compiler's phase list (rgraph/compiler/phases.py) is the one numbering: the modules' docstrings
and docs/architecture.md say the same numbers and names, and compile_plan runs exactly that list."""

from __future__ import annotations

import importlib
import re
from pathlib import Path

from rgraph.compiler.phases import PHASES

ROOT = Path(__file__).resolve().parents[1]
_CLAIM = re.compile(r"^Phases? ([0-9]+(?:(?:, | and )[0-9]+)*), (.+?)[:—(]")


def _claims() -> dict[str, tuple[set[int], str]]:
    """module -> (phase numbers its docstring's first line names, the names it gives them)."""
    out = {}
    for path in sorted((ROOT / "rgraph" / "compiler").glob("*.py")):
        mod = f"rgraph.compiler.{path.stem}"
        doc = (importlib.import_module(mod).__doc__ or "").splitlines()[0]
        m = _CLAIM.match(doc)
        if m:
            out[mod] = ({int(n) for n in re.findall(r"[0-9]+", m.group(1))}, m.group(2))
    return out


def test_phases_are_numbered_once_in_order() -> None:
    assert [p.number for p in PHASES] == list(range(1, len(PHASES) + 1))
    assert len({p.name for p in PHASES}) == len(PHASES)


def test_each_phase_module_says_its_number_and_name() -> None:
    claims = _claims()
    by_number = {p.number: p for p in PHASES}
    for phase in PHASES:
        assert phase.module in claims, f"{phase.module} does not say it is phase {phase.number} ({phase.name})"
        numbers, names = claims[phase.module]
        assert phase.number in numbers and phase.name.split()[0] in names, (phase.module, numbers, names)
    for mod, (numbers, names) in claims.items():  # no module claims a number the list does not have
        for n in numbers:
            assert n in by_number and by_number[n].name.split()[0] in names, (mod, n, names)


def test_the_architecture_doc_lists_the_same_phases() -> None:
    text = (ROOT / "docs" / "architecture.md").read_text()
    rows = re.findall(r"^\| ([0-9]+) \| ([a-z ]+) \|", text, re.M)
    assert [(int(n), name) for n, name in rows] == [(p.number, p.name) for p in PHASES]


def test_compile_plan_runs_the_list_and_numbers_nothing_itself() -> None:
    src = (ROOT / "rgraph" / "compiler" / "compile.py").read_text()
    assert "run_phases" in src and not re.search(r"Phase [0-9]|[0-9]\. ", src)
