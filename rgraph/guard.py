"""The one guard around every ``rgraph`` command: no traceback ever reaches the user.

- an :class:`~rgraph.core.errors.RGraphError` prints its diagnostics, one ``FILE:LINE:COL: error: ... [rule]``
  line each, and exits with its code (2, or 1 for findings);
- Ctrl-C exits 130 and SIGTERM 143, after every temporary file was removed;
- anything else is a bug: one line, exit 3, and a report (command line, traceback, versions and a copy of
  the small input files named on it) saved to a temporary folder whose path the line gives, for the issue.
"""

from __future__ import annotations

import datetime
import os
import platform
import shutil
import sys
import tempfile
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import click

from .core.errors import RGraphError, format_diagnostics
from .core.termination import Terminated, install_signal_cleanup, stop_redelivery, terminating

__all__ = ["GuardedGroup", "run_guarded", "save_crash_report"]

_REPORT_FILE_BYTES = 1 << 20  # inputs larger than this are listed, not copied


def save_crash_report(argv: Sequence[str], exc: BaseException) -> Path | None:
    """A folder with what reproduces an internal error; None when even that fails."""
    try:
        d = Path(tempfile.mkdtemp(prefix="rgraph-crash-"))
        lines = [f"rgraph internal error, {datetime.datetime.now(datetime.UTC).isoformat(timespec='seconds')}",
                 f"command: rgraph {' '.join(argv)}", f"cwd: {os.getcwd()}", f"python: {sys.version.split()[0]}",
                 f"platform: {platform.platform()}", f"rgraph: {_version()}", "", *traceback.format_exception(exc)]
        (d / "report.txt").write_text("\n".join(lines))
        for i, arg in enumerate(argv):
            p = Path(arg)
            try:
                if p.is_file() and p.stat().st_size <= _REPORT_FILE_BYTES:
                    shutil.copy(p, d / f"arg{i}_{p.name[:100]}")
            except OSError:
                continue
        return d
    except Exception:
        return None


def _version() -> str:
    try:
        from .core.version import package_version

        return package_version()
    except Exception:
        return "unknown"


def run_guarded(fn: Callable[[], Any], argv: Sequence[str]) -> Any:
    """Run a command body under the guard (see the module docstring)."""
    install_signal_cleanup()
    try:
        return fn()
    except RGraphError as exc:
        click.echo(format_diagnostics(exc.diagnostics), err=True)
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        click.echo("rgraph: interrupted", err=True)
        sys.exit(130)
    except Terminated:
        _terminated()
    except (click.exceptions.Exit, click.ClickException, click.Abort, SystemExit):
        raise
    except BrokenPipeError:  # the reader went away (`rgraph list | head`): no more to say, and no bug
        _silence_stdout()
        sys.exit(141)  # 128 + SIGPIPE, as a tool killed by it
    except RecursionError as exc:
        _internal(argv, exc, "input nested too deeply")
    except MemoryError as exc:
        _internal(argv, exc, "out of memory")
    except Exception as exc:  # a bug: say so in one line unless debugging
        if terminating():  # code that swallowed the SIGTERM's exception failed for it: no bug of ours
            _terminated()
        _internal(argv, exc)


def _terminated() -> None:
    stop_redelivery()
    click.echo("rgraph: terminated", err=True)
    sys.exit(143)


def _silence_stdout() -> None:
    """Point stdout at /dev/null so that Python's flush at exit does not fail on the closed pipe again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _internal(argv: Sequence[str], exc: BaseException, what: str | None = None) -> None:
    if os.environ.get("RGRAPH_DEBUG"):
        raise exc
    report = save_crash_report(argv, exc)
    where = f"; a report with its inputs is in {report}" if report else ""
    text = what or f"{type(exc).__name__}: {str(exc).splitlines()[0][:300] if str(exc) else ''}"
    click.echo(f"rgraph: internal error: {text} (a bug: please report it{where}; RGRAPH_DEBUG=1 shows a traceback)",
               err=True)
    sys.exit(3)


_NO_ARGS_IS_HELP: Any = getattr(click.exceptions, "NoArgsIsHelpError", ())  # click >= 8.2


class GuardedGroup(click.Group):
    """A command group whose every subcommand runs under :func:`run_guarded`."""

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        ctx.meta["rgraph.argv"] = list(args)  # for a crash report
        return super().parse_args(ctx, args)

    def invoke(self, ctx: click.Context) -> Any:
        return run_guarded(lambda: super(GuardedGroup, self).invoke(ctx), ctx.meta.get("rgraph.argv", []))

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None, complete_var: str | None = None,
             standalone_mode: bool = True, **extra: Any) -> Any:
        """Click's usage errors as one line too (``rgraph render: error: Missing option '-o' ... [usage]``),
        not its four-line usage block."""
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, standalone_mode, **extra)
        try:
            code = super().main(args, prog_name, complete_var, False, **extra)
        except _NO_ARGS_IS_HELP as exc:  # `rgraph` alone: its help, as click shows it
            click.echo(exc.format_message())
            sys.exit(0)
        except click.UsageError as exc:
            cmd = exc.ctx.command_path if exc.ctx is not None else (prog_name or "rgraph")
            message = " ".join(exc.format_message().split())
            click.echo(f"{cmd}: error: {message} (see {cmd} --help) [usage]", err=True)
            sys.exit(exc.exit_code)
        except click.ClickException as exc:
            click.echo(f"{prog_name or 'rgraph'}: error: {' '.join(exc.format_message().split())} [usage]", err=True)
            sys.exit(exc.exit_code)
        except click.Abort:
            click.echo("rgraph: aborted", err=True)
            sys.exit(1)
        sys.exit(code if isinstance(code, int) else 0)
