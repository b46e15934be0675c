"""The fuzz suite in CI (issue #17): the seed corpus and a small fixed-seed budget of generated inputs, no finding.

Every input runs ``rgraph lint``, ``plan``, ``render``, ``compare``, ``batch`` (a manifest, ``--workers 1``),
``tradeoff`` (a study file), ``bench`` or ``view --offscreen`` (a script) in-process in a persistent worker
(``tests/fuzz/harness.py``) and must keep the properties listed there: exit status 0, 1 or 2, no traceback or
internal error, one ``FILE:LINE:COL: error|warning: message [rule]`` line per finding, under 5 s of CPU (the
command's thread: a loaded machine stretches wall time, not that; SIGALRM stops an input after 30 s), nothing left
behind (a command's outputs only after it succeeded, a batch's and a study's under their ``--out``), nothing leaked
from outside the input folder (printed, or in a file written), a finite EXR after a successful render (a batch's
each with its row's checksum), a report that parses, and the exit status a corpus file asks for. The triggers of
findings not fixed yet (``OPEN_FINDINGS`` in the harness) are left out here; the long run generates them. A failure lists one line per distinct finding with the folder that reproduces
it (``out/fuzz-ci/NNN-kind-command``: replay with ``python benchmarks/fuzz.py --replay FOLDER``). The long run
is ``python benchmarks/fuzz.py --inputs 10000 --workers 2 --seed 1 --report out/fuzz.json``.
"""

from __future__ import annotations

from typing import Any

import pytest
from conftest import ROOT
from fuzz.harness import Case, Config, Limits, Outcome, check, load_corpus, run_fuzz

SEED = 17
GENERATED = 800  # on top of the corpus: about a minute on this 2-core machine (a hang adds up to 10 s)
SAVE = ROOT / "out" / "fuzz-ci"


@pytest.mark.slow
@pytest.mark.gl
def test_corpus_and_generated_inputs_keep_every_property() -> None:
    corpus = len(load_corpus())
    cfg = Config(inputs=corpus + GENERATED, workers=2, seed=SEED, heavy=False, open_findings=False, limits=Limits(time_s=5.0),
                 save_dir=SAVE)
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


def test_check_passes_the_status_lines_the_newer_commands_print_on_stderr() -> None:
    view = Case("t", "x", ("view", "deferred", "corner", "--offscreen", "--frames", "3"))
    line = "3 frames, 105.97 fps; viewer overhead 0.113 ms CPU a frame (median); 0 rebuilds, 0 uniform updates, 1 failed changes"
    assert check(_outcome(case=view, stdout="", stderr=line), Limits()) == []
    assert check(_outcome(case=view, stdout="", stderr="1 frames, — fps; viewer overhead — ms CPU a frame (median); 0 rebuilds, "
                                                        "0 uniform updates, 0 failed changes"), Limits()) == []
    batch = Case("t", "x", ("batch", "m.yaml", "--out", "o", "--workers", "1"))
    failed = "m.yaml:3:3: error: x [rule]\nbatch: 2 jobs failed with 1 distinct error (above); a rerun retries them"
    assert check(_outcome(case=batch, exit=1, stdout="", stderr=failed), Limits()) == []
    assert {f.kind for f in check(_outcome(case=batch, exit=1, stdout="", stderr=line), Limits())} == {"bad-format"}


def test_check_reports_a_secret_written_into_an_output() -> None:
    found = check(_outcome(output_leak="o/results.jsonl: {\"error\": \"FUZZ-SECRET-x\"}"), Limits())
    assert [f.kind for f in found] == ["secret-leak"]


def test_outputs_may_stay_only_after_success_and_only_where_declared(tmp_path) -> None:
    from fuzz.harness import _left_behind

    inp, tmp = tmp_path / "in", tmp_path / "tmp"
    for name in ("m.yaml", "o/results.jsonl", "o/deferred/default/a.exr", "stray.exr"):
        (inp / name).parent.mkdir(parents=True, exist_ok=True)
        (inp / name).write_text("x")
    tmp.mkdir()
    batch = Case("t", "x", ("batch", "m.yaml", "--out", "o", "--workers", "1"), files=(("m.yaml", b"x"),))
    assert _left_behind(inp, tmp, {"m.yaml"}, batch, 1) == ("stray.exr",)
    assert _left_behind(inp, tmp, {"m.yaml"}, batch, 2) == ("o/deferred/default/a.exr", "o/results.jsonl", "stray.exr")
    script = b'{"frame": 1, "screenshot": "shot.png"}\n{"frame": 2, "capture": "cap"}\n{"frame": 3, "edit": {"file": "new.yaml", "text": ""}}\n'
    view = Case("t", "x", ("view", "p", "s", "--offscreen", "--frames", "4", "--script", "sub/s.jsonl", "--report", "r.json"),
                files=(("sub/s.jsonl", script),))
    for name in ("sub/shot.png", "sub/cap.exr", "sub/cap.png", "sub/new.yaml", "r.json", "rgraph-view-001.exr"):
        (inp / name).parent.mkdir(parents=True, exist_ok=True)
        (inp / name).write_text("x")
    assert _left_behind(inp, tmp, {"sub/s.jsonl", "m.yaml"}, view, 0) == ("o/deferred/default/a.exr", "o/results.jsonl", "stray.exr")


def test_corpus_escapes_and_exr_setup(tmp_path) -> None:
    import OpenImageIO as oiio
    from fuzz.harness import unescape, write_exr

    assert unescape("a{nl}b{cr}{tab}") == "a\nb\r\t"
    write_exr(tmp_path / "w.exr", "8x4", "names=Y,A", "window=2,3", "type=half")
    write_exr(tmp_path / "p.exr", "8x8", "parts=2")
    write_exr(tmp_path / "h.exr", "16384x8192", "tiled=1024", "channels=3", "type=half")
    w = oiio.ImageInput.open(str(tmp_path / "w.exr"))
    assert w is not None
    spec = w.spec()
    assert (spec.width, spec.height, spec.nchannels, spec.x, spec.y) == (8, 4, 2, 2, 3) and list(spec.channelnames) == ["Y", "A"]
    w.close()
    p = oiio.ImageInput.open(str(tmp_path / "p.exr"))
    assert p is not None and p.seek_subimage(1, 0)
    p.close()
    assert (tmp_path / "h.exr").stat().st_size < 1 << 20  # a 134-megapixel header in a small file


def test_the_ci_budget_includes_the_fixed_findings(tmp_path) -> None:
    from fuzz.harness import generate
    from hypothesis.configuration import set_hypothesis_home_dir

    notes: list[str] = []
    set_hypothesis_home_dir(tmp_path)  # its caches, not a .hypothesis/ in the working directory
    try:
        generate(400, SEED, False, lambda c: notes.append(c.note), open_findings=False)
    finally:
        set_hypothesis_home_dir(None)
    assert len(notes) == 400 and any(n.startswith("open finding") for n in notes)  # fixed: regression inputs now
