"""``rgraph batch``: a manifest's jobs run on a pool of workers; every EXR is written here, atomically, by
the driver (workers return the bytes), and recorded in the results table as it arrives.

Resumable: jobs whose output exists and verifies are skipped. A job that fails (its pipeline does not
compile, a camera the scene rejects) is recorded as failed, its diagnostic reported once however many jobs
share it, and the others go on.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..core.atomic import atomic_path, check_writable
from ..core.errors import Loc, UsageError
from .jobs import Job, expand
from .pool import MAX_WORKERS, LocalPool, RayPool
from .results import ResultsTable
from .worker import JobResult, WorkerInfo

__all__ = ["run_batch", "BatchSummary"]


@dataclass
class BatchSummary:
    total: int
    skipped: int = 0
    rendered: int = 0
    failed: int = 0
    seconds: float = 0.0  # from the first job sent to the last result
    startup_seconds: float = 0.0  # starting the workers (Ray, GL contexts)
    workers: int = 1
    devices: dict[str, int] = field(default_factory=dict)  # device -> jobs it rendered
    failures: dict[str, int] = field(default_factory=dict)  # diagnostic -> jobs that failed with it
    out_dir: str = ""

    @property
    def jobs_per_second(self) -> float:
        return self.rendered / self.seconds if self.seconds > 0 else math.nan

    def text(self) -> str:
        rate = f"{self.jobs_per_second:.2f} jobs/s" if self.rendered else "no work"
        devices = "; ".join(f"{d} ({n} jobs)" for d, n in self.devices.items()) or "none"
        return (f"batch: {self.total} jobs: {self.rendered} rendered, {self.skipped} already done, {self.failed} failed; "
                f"{self.seconds:.2f} s on {self.workers} worker{'s' * (self.workers != 1)} ({rate}; start-up "
                f"{self.startup_seconds:.2f} s); devices: {devices}; table {self.out_dir}/results.jsonl")


    def failure_text(self) -> str:
        n = len(self.failures)
        return f"batch: {self.failed} jobs failed with {n} distinct error{'s' * (n != 1)} (above); a rerun retries them"


class _Progress:
    """rich progress on a terminal (done / failed / jobs per second / ETA); nothing otherwise."""

    def __init__(self, total: int, enabled: bool, echo: Callable[[str], None]) -> None:
        self.echo = echo
        self.bar: Any = None
        if enabled:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

            self.bar = Progress(TextColumn("batch"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("failed {task.fields[failed]}  {task.fields[rate]} jobs/s  ETA"),
                                TimeRemainingColumn(), console=Console(stderr=True), transient=True)
            self.task = self.bar.add_task("batch", total=total, failed=0, rate="-")
            self.bar.start()

    def update(self, done: int, failed: int, rate: float) -> None:
        if self.bar is not None:
            self.bar.update(self.task, completed=done, failed=failed, rate=f"{rate:.2f}")

    def report(self, text: str) -> None:
        if self.bar is not None:
            self.bar.console.print(text, markup=False, highlight=False, soft_wrap=True)
        else:
            self.echo(text)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


class _Collector:
    """Takes each result: writes the EXR, appends the row, counts, reports a new diagnostic once."""

    def __init__(self, out: Path, table: ResultsTable, summary: BatchSummary, progress: _Progress,
                 on_result: Callable[[dict[str, Any]], None] | None) -> None:
        self.out, self.table, self.summary, self.progress, self.hook = out, table, summary, progress, on_result
        self.seen: set[str] = set()
        self.t0 = time.perf_counter()

    def __call__(self, job: Job, res: JobResult, attempts: int) -> None:
        if job.id in self.seen:  # exactly once, whatever a pool hands back
            return
        self.seen.add(job.id)
        s = self.summary
        row: dict[str, Any] = {"id": job.id, "output": job.output, "params": job.params(), "attempts": attempts,
                               **_worker_fields(res.info)}
        if res.ok:
            with atomic_path(self.out / job.output) as tmp:
                tmp.write_bytes(res.exr)
            row.update(status="ok", sha256=res.sha256, gpu_ms=res.gpu_ms, render_ms=round(res.render_ms, 3))
            s.rendered += 1
            device = row["device"]
            s.devices[device] = s.devices.get(device, 0) + 1
        else:
            row.update(status="failed", diagnostics=res.diagnostics)
            s.failed += 1
            for d in res.diagnostics:
                if d not in s.failures:
                    self.progress.report(d)
                s.failures[d] = s.failures.get(d, 0) + 1
        self.table.append(row)
        s.seconds = time.perf_counter() - self.t0
        self.progress.update(s.rendered + s.failed, s.failed, (s.rendered + s.failed) / max(s.seconds, 1e-9))
        if self.hook is not None:
            self.hook(row)


def _worker_fields(info: WorkerInfo | None) -> dict[str, Any]:
    if info is None:
        return {"device": "unknown", "host": "", "pid": 0, "lp_num_threads": ""}
    return {"device": info.device, "host": info.host, "pid": info.pid, "lp_num_threads": info.threads}


def run_batch(manifest: str | Path, out_dir: str | Path, *, workers: int | None = None, ray_address: str | None = None,
              allow_paths: Sequence[str] = (), progress: bool = False, echo: Callable[[str], None] = print,
              on_result: Callable[[dict[str, Any]], None] | None = None) -> BatchSummary:
    """Run every job of ``manifest`` not already done in ``out_dir``; ``workers`` 1 (and no ``ray_address``)
    runs them in this process, else on Ray actors. ``on_result`` sees each row as it is recorded."""
    if workers is not None and not 1 <= workers <= MAX_WORKERS:
        raise UsageError.at(Loc("--workers", 1, 1), f"--workers must be 1..{MAX_WORKERS}, got {workers}", "bad-count")
    if workers == 1 and ray_address:
        raise UsageError.at(Loc("--workers", 1, 1), "--workers 1 runs in this process: leave out --ray", "usage")
    jobs = expand(manifest)
    out = Path(out_dir)
    check_writable(out / "results.jsonl", "--out")
    try:  # made now, in one line if it cannot be (a folder under /proc passed the permission check)
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError.at(Loc("--out", 1, 1), f"cannot make the folder {out}: {exc.strerror or exc}", "bad-output") from None
    table = ResultsTable(out)
    todo = [j for j in jobs if not table.done(j.id)]
    summary = BatchSummary(total=len(jobs), skipped=len(jobs) - len(todo), out_dir=str(out))
    if not todo:
        return summary
    t0 = time.perf_counter()
    pool: LocalPool | RayPool = (LocalPool(allow_paths) if (workers == 1 and not ray_address)
                                 else RayPool(workers, ray_address, allow_paths))
    bar = _Progress(len(todo), progress, echo)
    try:
        summary.workers = pool.size
        pool.infos()  # every worker up (its GL context made) before the clock starts
        summary.startup_seconds = time.perf_counter() - t0
        pool.run(todo, _Collector(out, table, summary, bar, on_result))
    finally:
        bar.stop()
        pool.close()
        table.compact(j.id for j in jobs)
    return summary
