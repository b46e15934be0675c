"""Writing files so that a failed or interrupted run leaves nothing half-written.

Every output is written to a temporary file beside its target (``.NAME.rgraph-PID-RANDOM.EXT``) and renamed
onto it only when complete, with the mode a plain ``open`` would give (the umask's), not ``mkstemp``'s 0600.
A group of outputs (an EXR and its PNG preview) is renamed together or not at all. Temporary files are
removed on error, on Ctrl-C and on SIGTERM (:func:`rgraph.core.termination.install_signal_cleanup`), and
a later write to the same target removes those a dead rgraph process left (SIGKILL): their name carries the
writer's PID.
"""

from __future__ import annotations

import errno
import os
import re
import secrets
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from .errors import ImageError, Loc

__all__ = ["atomic_path", "atomic_paths", "check_writable", "unwritable_folder"]

_live: set[Path] = set()  # temporary files of this process not yet renamed or removed
_TEMP = re.compile(r"^\.(?P<name>.+)\.rgraph-(?P<pid>\d+)-[0-9a-f]{8}(?P<suffix>\.[^.]*)?$")


def _fail(target: Path, why: str, flag: str | None = None) -> ImageError:
    name = str(target) if len(str(target)) <= 80 else f"{str(target)[:50]}...{str(target)[-20:]}"
    loc = Loc(flag, 1, 1) if flag else Loc(name)
    return ImageError.at(loc, f"cannot write {name}: {why}" if flag else f"cannot write: {why}", "io")  # type: ignore[return-value]


_PSEUDO_FILESYSTEMS = ("/proc", "/sys")  # root passes os.access there, and creating a file fails


def unwritable_folder(folder: str | os.PathLike[str]) -> str | None:
    """Why ``folder`` (existing or to be made) could not hold new files, or None: a name too long, a
    file where a folder must be, no permission in its nearest existing folder. Nothing is made."""
    d = Path(folder).absolute()
    if any(len(os.fsencode(part)) > 255 for part in d.parts):  # (before any stat: that raised ENAMETOOLONG)
        return "a file or folder name in it is longer than 255 bytes"
    existing = next(p for p in (d, *d.parents) if p.exists())
    if not existing.is_dir():
        return f"{existing} is a file, not a folder"
    if not os.access(existing, os.W_OK | os.X_OK) or str(existing).startswith(_PSEUDO_FILESYSTEMS):
        return f"no permission to write in {existing}"
    return None


def check_writable(target: str | os.PathLike[str], flag: str | None = None) -> Path:
    """Fail now, in one line, if ``target`` cannot be written (a folder, a name too long, no permission)."""
    t = Path(target)
    if any(len(os.fsencode(part)) > 255 for part in t.parts):
        raise _fail(t, "a file or folder name is longer than 255 bytes", flag)
    if t.is_dir():
        raise _fail(t, "it is a folder", flag)
    why = unwritable_folder(t.parent if str(t.parent) else Path("."))
    if why:
        raise _fail(t, why, flag)
    return t


def _remove_stale(parent: Path, target: Path) -> None:
    """Temporary files for ``target`` whose writer process is gone (killed): remove them."""
    try:
        entries = list(parent.iterdir())
    except OSError:
        return
    for p in entries:
        m = _TEMP.match(p.name)
        if not m or m.group("name") != target.stem or (m.group("suffix") or "") != target.suffix:
            continue
        pid = int(m.group("pid"))
        if pid == os.getpid() or _alive(pid):
            continue
        try:
            p.unlink()
        except OSError:
            pass


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _umask_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def _temp_for(target: Path) -> Path:
    parent = target.parent if str(target.parent) else Path(".")
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise _fail(target, f"cannot create folder {parent}: {exc.strerror}") from None
    _remove_stale(parent, target)
    tmp = parent / f".{target.stem}.rgraph-{os.getpid()}-{secrets.token_hex(4)}{target.suffix}"
    try:
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, _umask_mode())
    except OSError as exc:
        why = "the file name is too long" if exc.errno == errno.ENAMETOOLONG else exc.strerror or str(exc)
        raise _fail(target, why) from None
    os.close(fd)
    os.chmod(tmp, _umask_mode())
    _live.add(tmp)
    return tmp


def _discard(tmp: Path) -> None:
    _live.discard(tmp)
    try:
        tmp.unlink()
    except OSError:
        pass


@contextmanager
def atomic_paths(targets: Sequence[str | os.PathLike[str]]) -> Iterator[list[Path]]:
    """Temporary paths beside ``targets``, renamed onto them all when the block succeeds, else removed."""
    paths = [check_writable(t) for t in targets]
    temps: list[Path] = []
    try:
        for t in paths:
            temps.append(_temp_for(t))
        yield temps
        for tmp, t in zip(temps, paths):
            try:
                os.replace(tmp, t)
            except OSError as exc:
                raise _fail(t, exc.strerror or str(exc)) from None
            _live.discard(tmp)
    finally:
        for tmp in temps:
            if tmp in _live:
                _discard(tmp)


@contextmanager
def atomic_path(target: str | os.PathLike[str]) -> Iterator[Path]:
    """A temporary path beside ``target`` (same extension), renamed onto it on success."""
    with atomic_paths([target]) as (tmp,):
        yield tmp


