"""The ``rgraph`` command line: thin wrappers over the library, one-line errors, no tracebacks."""

from __future__ import annotations

import functools
import json
import os
import re
import sys
from pathlib import Path
from typing import Any, Callable, Sequence

import click

from ._errors import Diagnostic, Loc, RGraphError, UsageError, YAMLError, format_diagnostics

__all__ = ["main", "cli", "parse_size"]

_SIZE = re.compile(r"^\s*(\d{1,9})\s*[xX]\s*(\d{1,9})\s*$")


def parse_size(text: str) -> tuple[int, int]:
    """``1920x1080`` -> (1920, 1080); anything else is a usage error."""
    from ._compiler import MAX_TEXTURE_SIZE

    m = _SIZE.match(text)
    if not m:
        raise UsageError.at(Loc("--size", 1, 1), f"expected WIDTHxHEIGHT (e.g. 1280x720), got {text!r}", "bad-size")
    w, h = int(m.group(1)), int(m.group(2))
    if not (1 <= w <= MAX_TEXTURE_SIZE and 1 <= h <= MAX_TEXTURE_SIZE):
        raise UsageError.at(Loc("--size", 1, 1), f"size {w}x{h} is outside 1..{MAX_TEXTURE_SIZE} per side", "bad-size")
    return w, h


def _fail(exc: RGraphError, fmt: str = "text") -> None:
    click.echo(format_diagnostics(exc.diagnostics, fmt), err=True)
    sys.exit(exc.exit_code)


def guarded(fn: Callable[..., Any]) -> Callable[..., Any]:
    """Turn rgraph errors into their diagnostics and exit code; anything else into one line."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return fn(*args, **kwargs)
        except RGraphError as exc:
            _fail(exc)
        except KeyboardInterrupt:
            click.echo("rgraph: interrupted", err=True)
            sys.exit(130)
        except click.exceptions.Exit:
            raise
        except (click.ClickException, click.Abort):
            raise
        except Exception as exc:  # a bug: say so in one line unless debugging
            if os.environ.get("RGRAPH_DEBUG"):
                raise
            click.echo(f"rgraph: internal error: {type(exc).__name__}: {exc} (set RGRAPH_DEBUG=1 for a traceback)", err=True)
            sys.exit(3)

    return wrapper


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="rgraph")
def cli() -> None:
    """rgraph: data-driven render graphs — lint, plan, render, compare and benchmark YAML pipelines."""


set_option = click.option("--set", "overrides", multiple=True, metavar="NAME=VALUE", help="override a pipeline param")
size_option = click.option("--size", default="1280x720", show_default=True, help="output size WxH")


@cli.command()
@click.argument("files", nargs=-1, required=True)
@click.option("--format", "fmt", type=click.Choice(["text", "json", "github"]), default="text", show_default=True)
@set_option
def lint(files: Sequence[str], fmt: str, overrides: Sequence[str]) -> None:
    """Check pipelines: schema, graph, hazards, barriers and depth setups.

    Exit 0 when clean, 1 on findings, 2 on unreadable or malformed files.
    """
    from ._lint import lint_file

    diags: list[Diagnostic] = []
    code = 0
    for f in files:
        found, fatal = lint_file(f, overrides)
        diags.extend(found)
        if fatal:
            code = 2
        elif found and code == 0:
            code = 1
    if diags:
        text = format_diagnostics(diags, fmt)
        click.echo(text, err=(fmt == "text"))
    elif fmt == "json":
        click.echo("[]")
    sys.exit(code)


@cli.command()
@click.argument("pipeline")
@click.option("--scene", default=None, help="scene file or built-in scene name (evaluates when: conditions)")
@size_option
@set_option
@click.option("--aov", "aovs", multiple=True, help="request an AOV (repeat), or 'all'")
@click.option("--format", "fmt", type=click.Choice(["text", "json", "dot"]), default="text", show_default=True)
@guarded
def plan(pipeline: str, scene: str | None, size: str, overrides: Sequence[str], aovs: Sequence[str], fmt: str) -> None:
    """Show the compiled plan: order, culled passes and why, barriers, lifetimes, memory."""
    from ._compiler import compile_plan
    from ._loader import load_pipeline
    from ._planfmt import plan_dot, plan_json, plan_text

    wh = parse_size(size)
    lp = load_pipeline(pipeline)
    features = None
    scene_name = None
    if scene is not None:
        from ._scene import load_scene

        sd = load_scene(scene)
        features, scene_name = sd.features(), sd.path
    pl = compile_plan(lp, overrides=overrides, features=features, size=wh, aovs=_aov_arg(aovs))
    click.echo({"text": lambda: plan_text(pl, scene_name), "json": lambda: plan_json(pl), "dot": lambda: plan_dot(pl)}[fmt]())


def _aov_arg(aovs: Sequence[str]) -> Sequence[str] | str:
    return "all" if "all" in aovs else list(aovs)


@cli.command()
@click.argument("kind", type=click.Choice(["pipeline", "scene"]), default="pipeline")
def schema(kind: str) -> None:
    """Print the JSON Schema of pipeline or scene files (for yaml-language-server)."""
    from ._schema import json_schema

    click.echo(json.dumps(json_schema(kind), indent=2))


def main(argv: Sequence[str] | None = None) -> None:
    """Console entry point."""
    try:
        cli.main(args=list(argv) if argv is not None else None, prog_name="rgraph", standalone_mode=True)
    except SystemExit:
        raise
