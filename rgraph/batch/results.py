"""The results table of a batch: ``DIR/results.jsonl``, one JSON object a line per job — its parameters, its
output (relative to DIR), the EXR's sha256, GPU and render milliseconds, and the device, host and process
that rendered it (or ``status: failed`` with the diagnostics).

Rows are appended (flushed and synced) as jobs finish, so a killed run keeps what it did; a torn last line
is ignored. At the end the table is rewritten atomically with one row per job. A job is done when its
last row says ``ok`` and its output exists with that checksum: a rerun skips exactly those.

Several runs may share one ``--out`` (two shells, two machines on one file system): every append and the
final rewrite hold an exclusive lock on ``.results.jsonl.lock``, each append opens the table anew (so it
never writes into a file another run's rewrite replaced), and the rewrite merges what is on disk then —
the other runs' rows included — instead of this run's memory (two runs into one folder lost rows).
"""

from __future__ import annotations

import datetime
import fcntl
import hashlib
import json
import os
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from ..core.atomic import atomic_path
from ..core.paths import inside

__all__ = ["ResultsTable", "sha256_file"]

TABLE = "results.jsonl"


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


class ResultsTable:
    """The rows of ``DIR/results.jsonl``, by job id (the last row of an id wins)."""

    def __init__(self, out_dir: Path) -> None:
        self.dir = out_dir
        self.path = out_dir / TABLE
        self.rows: dict[str, dict[str, Any]] = self._read()

    def _read(self) -> dict[str, dict[str, Any]]:
        rows: dict[str, dict[str, Any]] = {}
        if self.path.is_file():
            with open(self.path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    try:
                        row = json.loads(line)
                    except ValueError:
                        continue  # a line torn by a killed run
                    if isinstance(row, dict) and isinstance(row.get("id"), str):
                        rows[row["id"]] = row
        return rows

    @contextmanager
    def _locked(self) -> Iterator[None]:
        """The table to this run alone for the block (other runs' appends and rewrites wait)."""
        self.dir.mkdir(parents=True, exist_ok=True)
        with open(self.dir / f".{TABLE}.lock", "a") as lock:
            fcntl.flock(lock.fileno(), fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(lock.fileno(), fcntl.LOCK_UN)

    def done(self, job_id: str) -> bool:
        """The job's last row is ``ok`` and its output exists with the recorded checksum."""
        row = self.rows.get(job_id)
        if not row or row.get("status") != "ok" or not isinstance(row.get("output"), str):
            return False
        out = self.dir / row["output"]
        if not inside(out, [self.dir]):  # a row pointing outside --out is not this run's EXR
            return False
        try:
            return out.is_file() and sha256_file(out) == row.get("sha256")
        except OSError:
            return False

    def append(self, row: dict[str, Any]) -> None:
        row = {"time": datetime.datetime.now(datetime.UTC).isoformat(timespec="milliseconds"), **row}
        with self._locked(), open(self.path, "a+b") as f:
            f.seek(0, os.SEEK_END)
            torn = f.tell() > 0 and (f.seek(-1, os.SEEK_END), f.read(1))[1] != b"\n"
            f.write((b"\n" if torn else b"") + (json.dumps(row, sort_keys=True) + "\n").encode("utf-8"))
            f.flush()
            os.fsync(f.fileno())
        self.rows[row["id"]] = row

    def compact(self, order: Iterable[str]) -> None:
        """Rewrite the table atomically: one row per job (what is on disk now: every run's), the manifest's
        jobs first in its order."""
        with self._locked():
            self.rows = {**self.rows, **self._read()}
            if not self.rows:
                return
            ids = [i for i in dict.fromkeys(order) if i in self.rows]
            seen = set(ids)
            ids += [i for i in self.rows if i not in seen]
            with atomic_path(self.path) as tmp:
                tmp.write_text("".join(json.dumps(self.rows[i], sort_keys=True) + "\n" for i in ids), encoding="utf-8")

    def close(self) -> None:
        """Nothing stays open between appends (each opens the table anew)."""
