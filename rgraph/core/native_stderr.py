"""Native libraries' own stderr lines, held back: libpng prints "libpng error: ..." straight to file
descriptor 2 before OpenImageIO returns the same error, which rgraph then reports as one located line. A
second, unlocated line would break the one-line rule, so what a library writes there during a read is
dropped (its error still reaches the user through the library's error string)."""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["native_stderr_quiet"]


@contextmanager
def native_stderr_quiet() -> Iterator[None]:
    """File descriptor 2 pointed at /dev/null for the block (Python's own sys.stderr is flushed first)."""
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no descriptor 2 to save (an embedded interpreter): nothing to hold back
        yield
        return
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 2)
        os.close(null)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)
