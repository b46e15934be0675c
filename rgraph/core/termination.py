"""SIGTERM as an exception that unwinds the command (every ``finally`` runs, temporary files go), made
robust against code that is not ours.

Raising from a signal handler lands wherever the main thread is. Two places would lose it: an import in
progress (a module left half-initialised, and libraries such as trimesh wrap their optional imports in
``except BaseException``, so the exception vanishes and a later use fails or crashes), and any library
code that catches ``BaseException``. So the handler defers while an import runs, and after raising it
re-delivers every :data:`REDELIVER_S` until the guard has caught it; and an exception that reaches the
guard after a SIGTERM is the termination's doing, not a bug (:func:`terminating`).
"""

from __future__ import annotations

import signal
from types import FrameType

__all__ = ["Terminated", "install_signal_cleanup", "terminating", "stop_redelivery"]

DEFER_S = 0.02  # while an import runs: look again this soon
REDELIVER_S = 0.2  # raised, not yet caught by the guard: raise again (someone swallowed it)
_state = {"terminating": False}


class Terminated(BaseException):
    """SIGTERM arrived: unwinds like KeyboardInterrupt, so every ``finally`` (and temp cleanup) runs."""


def terminating() -> bool:
    """Whether a SIGTERM arrived in this process (what the guard blames a late failure on)."""
    return _state["terminating"]


def _importing(frame: FrameType | None) -> bool:
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib"):
            return True
        frame = frame.f_back
    return False


def _deliver(frame: FrameType | None) -> None:
    if _importing(frame):
        signal.setitimer(signal.ITIMER_REAL, DEFER_S)
        return
    signal.setitimer(signal.ITIMER_REAL, REDELIVER_S)
    raise Terminated()


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    _state["terminating"] = True
    _deliver(frame)


def _on_alarm(signum: int, frame: FrameType | None) -> None:
    if _state["terminating"]:
        _deliver(frame)


def stop_redelivery() -> None:
    """The guard caught it: no more re-raising while it exits."""
    signal.setitimer(signal.ITIMER_REAL, 0)


def install_signal_cleanup() -> None:
    """SIGTERM unwinds the command (removing its temporary files) instead of killing it mid-write."""
    if signal.getsignal(signal.SIGTERM) in (signal.SIG_DFL, None):
        signal.signal(signal.SIGTERM, _on_sigterm)
        if signal.getsignal(signal.SIGALRM) in (signal.SIG_DFL, None):
            signal.signal(signal.SIGALRM, _on_alarm)
