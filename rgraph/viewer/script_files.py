"""The files a viewer script reads and writes (``edit``, ``write_camera``), bounded and atomic.

A script runs unattended, so what it may do to the disk is bounded: a file it edits is read only when it is a
regular file of at most MAX_FILE_BYTES (a link to ``/dev/zero`` or a huge log is a failed change, not gigabytes
read), an edit may not make a file larger than that, and a script writes at most MAX_SCRIPT_WRITE_BYTES in all
(an ``append`` repeated a thousand times rewrote the growing file each time: a 0.2 MB script wrote 30 MB). Each
write goes to a temporary file renamed onto the target, so the watcher never reloads half a file.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from ..core.atomic import atomic_path
from ..core.errors import Loc, UsageError
from ..core.limits import MAX_FILE_BYTES

__all__ = ["MAX_SCRIPT_WRITE_BYTES", "WriteBudget", "read_bounded", "bounded_replace"]

MAX_SCRIPT_WRITE_BYTES = 64 * 1024 * 1024  # everything one script's edits and write_camera write together


def read_bounded(p: Path, loc: Loc, what: str) -> str:
    """A regular file's text, at most MAX_FILE_BYTES: anything else is a located ``bad-script`` error."""
    try:
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK)  # a named pipe must not block the open: fstat says what it is
        with os.fdopen(fd, "rb") as f:
            if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
                raise UsageError.at(loc, f"{what} {p}: not a regular file", "bad-script")
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise UsageError.at(loc, f"{what} {p}: {exc.strerror or exc}", "bad-script") from None
    if len(data) > MAX_FILE_BYTES:
        raise UsageError.at(loc, f"{what} {p}: larger than {MAX_FILE_BYTES >> 20} MiB, the most a script edits", "bad-script")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        raise UsageError.at(loc, f"{what} {p}: not UTF-8 text", "bad-script") from None


def bounded_replace(text: str, old: str, new: str, p: Path, loc: Loc) -> str:
    """``text.replace(old, new)``, refused before it is made when the result would pass MAX_FILE_BYTES (an
    empty or frequent ``old`` multiplied a 4 MiB file into gigabytes before the size was checked)."""
    if not old:
        raise UsageError.at(loc, f"edit {p}: replace needs a non-empty text to replace", "bad-script")
    grown = len(text) + text.count(old) * (len(new) - len(old))
    if grown > MAX_FILE_BYTES:
        raise UsageError.at(loc, f"edit {p}: the result would be {grown >> 20} MiB, more than the {MAX_FILE_BYTES >> 20} "
                            "MiB a script may write to one file", "bad-script")
    return text.replace(old, new)


class WriteBudget:
    """What one script may still write; :meth:`write` spends it, atomically replacing the target."""

    def __init__(self, total: int = MAX_SCRIPT_WRITE_BYTES) -> None:
        self.left = total

    def write(self, p: Path, text: str, loc: Loc, what: str) -> None:
        data = text.encode("utf-8")
        if len(data) > MAX_FILE_BYTES:
            raise UsageError.at(loc, f"{what} {p}: the result would be {len(data) >> 20} MiB, more than the "
                                f"{MAX_FILE_BYTES >> 20} MiB a script may write to one file", "bad-script")
        if len(data) > self.left:
            raise UsageError.at(loc, f"{what} {p}: the script has written {MAX_SCRIPT_WRITE_BYTES >> 20} MiB, all a "
                                "script may write", "bad-script")
        with atomic_path(p) as tmp:
            tmp.write_bytes(data)
        self.left -= len(data)
