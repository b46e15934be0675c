"""Every command the README and docs/ show parses against the real command line: the command exists, every
option it uses exists and takes a value of the right type, its required arguments are there. (They are run
verbatim from the installed wheel by .ci/wheel_check.sh, through the same extractor: tests/docs_commands.py.)"""

from __future__ import annotations

import click
import pytest
from conftest import ROOT
from docs_commands import DocCommand, blocks, doc_pages, extract

from rgraph.cli import cli

COMMANDS = extract(ROOT)


def _parse(argv: list[str]) -> str | None:
    """Why ``rgraph ARGV`` would be refused before it runs, or None. Nothing is invoked."""
    try:
        ctx = cli.make_context("rgraph", list(argv))
    except click.exceptions.Exit:  # --help, --version
        return None
    except click.ClickException as e:
        return e.format_message()
    rest = [*ctx.__dict__.get("_protected_args", ctx.__dict__.get("protected_args", [])), *ctx.args]
    if not rest:
        return "no command"
    try:
        name, command, args = cli.resolve_command(ctx, rest)
        if command is None or name is None:
            return f"no such command {rest[0]!r}"
        command.make_context(name, list(args), parent=ctx)
    except click.exceptions.Exit:
        return None
    except click.ClickException as e:
        return e.format_message()
    return None


def test_the_docs_show_commands_and_most_of_them_run() -> None:
    assert len(COMMANDS) >= 40
    assert sum(c.skip is None for c in COMMANDS) >= 0.6 * len(COMMANDS)
    pages = {c.page for c in COMMANDS}
    assert {"README.md", "docs/cli.md", "docs/writing-a-pass.md"} <= pages


@pytest.mark.parametrize("cmd", COMMANDS, ids=[c.where for c in COMMANDS])
def test_each_command_parses(cmd: DocCommand) -> None:
    problem = _parse(cmd.argv())
    assert problem is None, f"{cmd.where}: `{cmd.text}`: {problem}"


def test_every_command_of_the_cli_is_documented_in_cli_md() -> None:
    shown = {c.argv()[0] for c in COMMANDS if c.page == "docs/cli.md" and c.argv()}
    assert set(cli.commands) <= shown, sorted(set(cli.commands) - shown)


def test_the_parser_refuses_what_the_cli_refuses() -> None:
    assert _parse(["render", "ssao", "corner", "-o", "x.exr"]) is None
    assert _parse(["render", "ssao", "corner"]) is not None  # -o is required
    assert "--no-such" in (_parse(["plan", "ssao", "--no-such"]) or "")
    assert _parse(["nosuch"]) is not None
    assert _parse(["plan", "ssao", "--format", "svg"]) is not None
    assert _parse(["render", "ssao", "corner", "-o", "x.exr", "--frames", "zero"]) is not None
    assert _parse(["--allow-path", "x", "lint", "a.yaml"]) is None


def test_the_extractor_reads_prompts_continuations_and_marks(tmp_path) -> None:
    (tmp_path / "docs").mkdir()
    (tmp_path / "README.md").write_text(
        "```bash\npip install x\nrgraph plan ssao \\\n    --scene corner   # a comment\n```\n\n"
        "<!-- docs-check: skip (needs a GPU) -->\n\n```console\n$ rgraph bench ssao corner\nrgraph output, not a command\n```\n"
        "<!-- docs-check: file a.yaml -->\n```yaml\nversion: 1\n```\n")
    (tmp_path / "docs" / "x.md").write_text("  ```sh\n  $ python -m rgraph lint a.yaml; echo \"exit $?\"\n  ```\n")
    got = extract(tmp_path)
    assert [(c.where, c.text, c.skip) for c in got] == [
        ("README.md:3", "rgraph plan ssao --scene corner   # a comment", None),
        ("README.md:10", "rgraph bench ssao corner", "needs a GPU"),
        ("docs/x.md:2", 'python -m rgraph lint a.yaml; echo "exit $?"', None),
    ]
    assert [c.argv() for c in got] == [["plan", "ssao", "--scene", "corner"], ["bench", "ssao", "corner"], ["lint", "a.yaml"]]
    files = [b for b in blocks(tmp_path, tmp_path / "README.md") if b.file]
    assert [(b.file, b.text) for b in files] == [("a.yaml", "version: 1\n")]
    assert [p.name for p in doc_pages(tmp_path)] == ["README.md", "x.md"]
