"""The long fuzz run of issue #17: the seed corpus plus generated and mutated inputs through lint, plan, render, compare,
batch (manifests), tradeoff (study files), bench (frame counts) and view (scripts, off-screen).

    python benchmarks/fuzz.py --inputs 10000 --workers 2 --seed 1 --report out/fuzz.json

prints a summary (inputs by command, exit codes, tracebacks and internal errors, hangs over the time limit, files
left behind, the slowest inputs, one line per distinct finding) and writes the JSON report and, for each distinct
finding, a reproducer folder (``in/`` with the input files, ``command.txt``, what it printed) under ``--save``
(default: the report's name with ``-findings``, e.g. ``out/fuzz-findings/``). Replay one with
``python benchmarks/fuzz.py --replay out/fuzz-findings/001-internal-error-plan``. Exit status: 1 when anything was
found, else 0. The engine is ``tests/fuzz/harness.py``; CI runs a small budget of it (``tests/test_fuzz.py``), without
the triggers of the findings not fixed yet (``OPEN_FINDINGS`` there) that this run generates too (``--no-open``: not).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # before benchmarks/, so that `fuzz` is tests/fuzz, not this file

from fuzz.harness import Config, Limits, replay, run_fuzz  # noqa: E402


def _args(argv: list[str] | None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--inputs", type=int, default=10000, help="inputs in all, the corpus included (default 10000)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--seed", type=int, default=1, help="hypothesis seed of the generated inputs (default 1)")
    ap.add_argument("--report", type=Path, default=ROOT / "out" / "fuzz.json", help="JSON report (default out/fuzz.json)")
    ap.add_argument("--save", type=Path, default=None, help="folder for the reproducers (default: REPORT-findings/)")
    ap.add_argument("--no-corpus", action="store_true", help="generated inputs only")
    ap.add_argument("--light", action="store_true", help="leave out the known-expensive attacks (as CI does)")
    ap.add_argument("--no-open", action="store_true", help="leave out the triggers of findings not fixed yet (as CI does)")
    ap.add_argument("--time-limit", type=float, default=5.0, help="CPU seconds an input's command may take (default 5)")
    ap.add_argument("--alarm", type=float, default=30.0, help="wall seconds before an input is stopped (default 30)")
    ap.add_argument("--hang-limit", type=float, default=45.0, help="seconds before a silent worker is killed (default 45)")
    ap.add_argument("--memory-gib", type=float, default=4.0, help="address-space limit of a worker in GiB (default 4)")
    ap.add_argument("--replay", type=Path, default=None, help="run one saved reproducer folder again and judge it")
    return ap.parse_args(argv)


def _progress(total: int) -> Callable[[int], None]:
    step = max(1, total // 20)

    def report(done: int) -> None:
        if done % step == 0 or done == total:
            print(f"  {done}/{total} inputs", file=sys.stderr, flush=True)

    return report


def _replay(folder: Path, limits: Limits) -> int:
    outcome, findings = replay(folder, limits)
    print(f"{outcome.case.shell()}\nstatus {outcome.status}, exit {outcome.exit}, {outcome.wall:.2f} s")
    for label, text in (("stdout", outcome.stdout), ("stderr", outcome.stderr), ("error", outcome.error),
                        ("crash report", outcome.crash_report)):
        if text.strip():
            print(f"--- {label}\n{text.rstrip()}")
    for f in findings:
        print(f"[{f.kind}] {f.line}" + (f" at {f.where}" if f.where else ""))
    return 1 if findings else 0


def main(argv: list[str] | None = None) -> int:
    a = _args(argv)
    limits = Limits(time_s=a.time_limit, alarm_s=a.alarm, hang_s=max(a.hang_limit, a.alarm + 5), memory_bytes=int(a.memory_gib * (1 << 30)))
    if a.replay is not None:
        return _replay(a.replay, limits)
    save = a.save or a.report.with_name(a.report.stem + "-findings")
    cfg = Config(inputs=a.inputs, workers=a.workers, seed=a.seed, corpus=not a.no_corpus, heavy=not a.light,
                 open_findings=not a.no_open, limits=limits, save_dir=save, progress=_progress(a.inputs))
    report = run_fuzz(cfg)
    print(report.summary())
    a.report.parent.mkdir(parents=True, exist_ok=True)
    a.report.write_text(json.dumps(report.as_json(), indent=2) + "\n")
    print(f"\nwrote {a.report} and {len(report.distinct)} reproducers under {save}/")
    return 1 if report.distinct else 0


if __name__ == "__main__":
    sys.exit(main())
