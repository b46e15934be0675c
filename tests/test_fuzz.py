"""The fuzz suite in CI (issue #17): the seed corpus and a small fixed-seed budget of generated inputs, no finding.

Every input runs ``rgraph lint``, ``plan``, ``render`` or ``compare`` in-process in a persistent worker
(``tests/fuzz/harness.py``) and must keep the properties listed there: exit status 0, 1 or 2, no traceback or
internal error, one ``FILE:LINE:COL: error|warning: message [rule]`` line per finding, under 5 s of CPU (the
command's thread: a loaded machine stretches wall time, not that; SIGALRM stops an input after 30 s), nothing left
behind, nothing leaked from outside the input folder, a finite EXR after a successful render, and the exit
status a corpus file asks for. A failure lists one line per distinct finding with the folder that reproduces
it (``out/fuzz-ci/NNN-kind-command``: replay with ``python benchmarks/fuzz.py --replay FOLDER``). The long run
is ``python benchmarks/fuzz.py --inputs 10000 --workers 2 --seed 1 --report out/fuzz.json``.
"""

from __future__ import annotations

from typing import Any

import pytest
from conftest import ROOT
from fuzz.harness import Case, Config, Limits, Outcome, check, load_corpus, run_fuzz

SEED = 17
GENERATED = 800  # on top of the corpus: about 40 s on this 2-core machine (a hang adds up to 10 s)
SAVE = ROOT / "out" / "fuzz-ci"


@pytest.mark.slow
@pytest.mark.gl
def test_corpus_and_generated_inputs_keep_every_property() -> None:
    corpus = len(load_corpus())
    cfg = Config(inputs=corpus + GENERATED, workers=2, seed=SEED, heavy=False, limits=Limits(time_s=5.0), save_dir=SAVE)
    report = run_fuzz(cfg)
    print(report.summary())
    assert len(report.rows) == cfg.inputs, f"only {len(report.rows)} of {cfg.inputs} inputs ran"
    if report.distinct:
        pytest.fail(f"{len(report.distinct)} distinct fuzz findings (reproducers under {SAVE}):\n" + "\n".join(report.finding_lines()),
                    pytrace=False)


def test_corpus_files_each_name_a_command() -> None:
    names = {c.name.split("#")[0] for c in load_corpus()}
    files = {f"corpus/{p.name}" for p in (ROOT / "tests" / "fuzz" / "corpus").glob("*.yaml")}
    assert names == files, f"corpus files without a '# fuzz:' line: {sorted(files - names)}"


def _outcome(**changes: Any) -> Outcome:
    case = Case("t", "corpus", ("render", "p.yaml", "default", "-o", "out.exr"), expect=(0,))
    fields: dict[str, Any] = {"case": case, "status": "done", "exit": 0, "wall": 0.1, "stdout": "wrote out.exr"}
    fields.update(changes)
    return Outcome(**fields)


BROKEN: dict[str, dict[str, Any]] = {
    "internal-error": {"exit": 3, "stderr": "rgraph: internal error: KeyError: 'x' (a bug: please report it)"},
    "traceback": {"exit": 1, "stderr": 'Traceback (most recent call last):\n  File "x.py", line 1, in f\nKeyError: \'x\''},
    "uncaught-exception": {"status": "exception", "exit": None, "error": "Traceback ...\nKeyError: 'x'"},
    "exit-code": {"exit": 4},
    "bad-format": {"exit": 2, "stderr": "p.yaml: something went wrong"},
    "hang": {"status": "hang", "exit": None, "wall": 10.0},
    "crash": {"status": "crash", "exit": None, "signal": 11},
    "timeout": {"status": "timeout", "exit": None},
    "memory-error": {"status": "memory", "exit": None},
    "slow": {"wall": 60.0, "cpu": 6.0},
    "left-behind": {"exit": 2, "stderr": "p.yaml:1:1: error: x [io]", "left_behind": (".out.rgraph-1-0badf00d.exr",)},
    "outside-changed": {"outside_changed": ("+new.yaml",)},
    "secret-leak": {"exit": 2, "stderr": "p.yaml:3:1: error: unknown key 'api_key' (FUZZ-SECRET-x) [unknown-key]"},
    "unexpected-exit": {"exit": 2, "stderr": "p.yaml:1:1: error: refused [rule]"},
    "bad-output": {"output_problem": "out.exr holds 3 non-finite values (channels R)"},
    "gl-leak": {"gl_leaked": 2},
}


@pytest.mark.parametrize("kind", list(BROKEN))
def test_check_reports_each_broken_property(kind: str) -> None:
    assert kind in {f.kind for f in check(_outcome(**BROKEN[kind]), Limits())}


def test_check_passes_a_good_run() -> None:
    assert check(_outcome(), Limits()) == []
    ok = _outcome(exit=1, stderr="p.yaml:3:5: error: x [cycle]\n--size:1:1: warning: y [bad-size]", case=Case("t", "x", ("lint", "p.yaml")))
    assert check(ok, Limits()) == []
