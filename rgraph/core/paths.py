"""Filesystem questions that never raise: a name over 255 bytes, a FIFO or a folder where a file is
expected are answers (False), not ``OSError`` tracebacks."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from .limits import MAX_NAME_BYTES

__all__ = ["is_file", "is_dir", "too_long", "MAX_NAME_BYTES"]



def too_long(p: str | os.PathLike[str]) -> bool:
    """Does any component of ``p`` exceed what a file system allows?"""
    return any(len(os.fsencode(part)) > MAX_NAME_BYTES for part in Path(p).parts)


def is_file(p: str | os.PathLike[str]) -> bool:
    """A regular file (not a folder, FIFO or device) that exists; False for any name the OS refuses."""
    try:
        return not too_long(p) and stat.S_ISREG(os.stat(p).st_mode)
    except (OSError, ValueError):
        return False


def is_dir(p: str | os.PathLike[str]) -> bool:
    try:
        return not too_long(p) and Path(p).is_dir()
    except (OSError, ValueError):
        return False
