"""The commands the docs show, found once for the test suite and for the wheel check.

Every line of a ``bash``, ``sh``, ``shell`` or ``console`` block in README.md and docs/*.md that starts with
``rgraph `` or ``python -m rgraph`` (after a ``$ `` prompt, which a ``console`` block requires: its other lines
are output) is a command. A block is marked on the line before it (blank lines between allowed):

    <!-- docs-check: skip (reason) -->   its commands are parsed by the tests but not run
    <!-- docs-check: file NAME -->       (before any block) its text is written to NAME before the page's
                                         commands run

``tests/test_docs_commands.py`` imports :func:`extract` and parses each command against the CLI;
``.ci/wheel_check.sh`` runs them with the installed wheel (standard library only, so any Python runs it)::

    python tests/docs_commands.py --list [--root DIR]
    python tests/docs_commands.py --run --root DIR [--timeout S] [--page README.md]

``--run`` runs each page's commands in order with ``bash -c``, verbatim, in a fresh folder of the page's own
holding the wheel's examples under ``examples/`` and the page's ``file`` blocks, with whatever ``rgraph`` and
``python`` come first on ``PATH``. A command fails on a non-zero exit or a traceback or internal error on
stderr; every failure is printed with its page, line and stderr, and the exit status is 1 if any failed.
"""

from __future__ import annotations

import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

SHELL_LANGS = {"bash", "sh", "shell", "console"}
PREFIXES = ("rgraph ", "python -m rgraph ", "python3 -m rgraph ")
_MARK = re.compile(r"^\s*<!--\s*docs-check:\s*(skip|file)\b\s*(.*?)\s*-->\s*$")
_FENCE = re.compile(r"^(\s*)```(\S*)\s*$")
_OPERATORS = {";", "&&", "||", "|", "&", ">", ">>", "<", "2>", "(", ")"}


@dataclass(frozen=True)
class DocCommand:
    page: str  # relative to the root: README.md, docs/cli.md
    line: int  # 1-based line of the command's first line
    text: str  # the command as the docs show it, continuation lines joined, no prompt
    skip: str | None = None  # the block's skip reason

    @property
    def where(self) -> str:
        return f"{self.page}:{self.line}"

    def argv(self) -> list[str]:
        """The arguments after ``rgraph`` (or ``python -m rgraph``), up to the first shell operator."""
        lex = shlex.shlex(self.text, posix=True, punctuation_chars=";&|<>()")
        lex.whitespace_split = True
        lex.commenters = "#"
        words: list[str] = []
        for tok in lex:
            if tok in _OPERATORS or (tok and set(tok) <= set(";&|<>()")):
                break
            words.append(tok)
        if words and words[-1] == "2" and self.text.find("2>") >= 0:  # `cmd 2>file`: the 2 is the redirection's
            words.pop()
        start = 1 if words[:1] == ["rgraph"] else 3
        return words[start:]


@dataclass
class DocBlock:
    page: str
    line: int  # the opening fence's line
    lang: str
    text: str
    skip: str | None = None
    file: str | None = None
    commands: list[DocCommand] = field(default_factory=list)


def doc_pages(root: Path) -> list[Path]:
    return [root / "README.md", *sorted((root / "docs").glob("*.md"))]


def _logical_lines(lines: list[tuple[int, str]]) -> list[tuple[int, str]]:
    """Join backslash continuations; each result keeps its first line's number."""
    out: list[tuple[int, str]] = []
    pending: tuple[int, str] | None = None
    for n, text in lines:
        if pending is not None:
            text = pending[1] + " " + text.strip()
            n = pending[0]
            pending = None
        if text.rstrip().endswith("\\"):
            pending = (n, text.rstrip()[:-1].rstrip())
            continue
        out.append((n, text))
    if pending is not None:
        out.append(pending)
    return out


def blocks(root: Path, page: Path) -> list[DocBlock]:
    rel = page.relative_to(root).as_posix()
    lines = page.read_text(encoding="utf-8").split("\n")
    found: list[DocBlock] = []
    i = 0
    while i < len(lines):
        m = _FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, lang = m.group(1), m.group(2).lower()
        start = i
        body: list[tuple[int, str]] = []
        i += 1
        while i < len(lines) and not re.match(rf"^{re.escape(indent)}```\s*$", lines[i]):
            line = lines[i][len(indent):] if lines[i].startswith(indent) else lines[i].lstrip()
            body.append((i + 1, line))
            i += 1
        i += 1  # the closing fence
        skip = file = None
        j = start - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        mark = _MARK.match(lines[j]) if j >= 0 else None
        if mark:
            kind, arg = mark.groups()
            if kind == "skip":
                skip = arg.strip("() ") or "marked"
            else:
                file = arg
        block = DocBlock(rel, start + 1, lang, "".join(text + "\n" for _, text in body), skip, file)
        if lang in SHELL_LANGS:
            for n, text in _logical_lines(body):
                s = text.strip()
                if lang == "console":
                    if not s.startswith("$ "):
                        continue
                    s = s[2:].strip()
                elif s.startswith("$ "):
                    s = s[2:].strip()
                if s.startswith(PREFIXES):
                    block.commands.append(DocCommand(rel, n, s, skip))
        found.append(block)
    return found


def extract(root: Path) -> list[DocCommand]:
    """Every command the docs show, in page order."""
    return [c for page in doc_pages(root) for b in blocks(root, page) for c in b.commands]


# --- running them (the wheel check) ---------------------------------------------------------------------

_BAD_STDERR = re.compile(r"Traceback \(most recent call last\)|internal error")


def _examples_template(work: Path, env: dict[str, str], timeout: float) -> tuple[Path, list[str]]:
    """A folder holding examples/NAME for every example the installed rgraph ships, copied by
    `rgraph examples NAME --to examples` (which the docs tell users to run)."""
    tpl = work / "template"
    (tpl / "examples").mkdir(parents=True)
    problems = []
    listed = subprocess.run(["rgraph", "examples"], cwd=tpl, env=env, capture_output=True, text=True, timeout=timeout)
    if listed.returncode != 0:
        return tpl, [f"`rgraph examples` exited {listed.returncode}: {listed.stderr.strip()}"]
    for name in [ln.split()[0] for ln in listed.stdout.splitlines() if ln.strip()]:
        res = subprocess.run(["rgraph", "examples", name, "--to", "examples"], cwd=tpl, env=env, capture_output=True,
                             text=True, timeout=timeout)
        if res.returncode != 0:
            problems.append(f"`rgraph examples {name} --to examples` exited {res.returncode}: {res.stderr.strip()}")
    return tpl, problems


def run(root: Path, timeout: float = 120.0, pages: list[str] | None = None, verbose: bool = True) -> int:
    work = Path(tempfile.mkdtemp(prefix="rgraph-docs-"))
    env = dict(os.environ)
    env["RGRAPH_CACHE_DIR"] = str(work / "cache")  # the once-pass cache and device profiles: not the user's
    env.pop("DISPLAY", None)
    failures: list[str] = []
    ran = skipped = 0
    t0 = time.monotonic()
    try:
        template, problems = _examples_template(work, env, timeout)
        failures += problems
        for page in doc_pages(root):
            rel = page.relative_to(root).as_posix()
            if pages and rel not in pages:
                continue
            page_blocks = blocks(root, page)
            commands = [c for b in page_blocks for c in b.commands]
            if not commands:
                continue
            folder = work / "pages" / rel.replace("/", "_")
            shutil.copytree(template, folder)
            for b in page_blocks:
                if b.file:
                    target = folder / b.file
                    target.parent.mkdir(parents=True, exist_ok=True)
                    target.write_text(b.text, encoding="utf-8")
            for c in commands:
                if c.skip:
                    skipped += 1
                    if verbose:
                        print(f"skip  {c.where}: {c.text}  ({c.skip})", flush=True)
                    continue
                ran += 1
                started = time.monotonic()
                try:
                    res = subprocess.run(["bash", "-c", c.text], cwd=folder, env=env, capture_output=True, text=True,
                                         timeout=timeout, stdin=subprocess.DEVNULL)
                    code, err = res.returncode, res.stderr
                except subprocess.TimeoutExpired:
                    code, err = -1, f"timed out after {timeout:.0f} s"
                took = time.monotonic() - started
                bad = code != 0 or _BAD_STDERR.search(err)
                if verbose:
                    print(f"{'FAIL' if bad else 'ok  '}  {c.where}: {c.text}  ({took:.1f} s)", flush=True)
                if bad:
                    failures.append(f"{c.where}: `{c.text}` exited {code}\n" + "".join(f"    {ln}\n" for ln in err.splitlines()))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print(f"docs commands: {ran} run, {skipped} skipped, {len(failures)} failed, {time.monotonic() - t0:.0f} s")
    for f in failures:
        print("FAILED " + f, file=sys.stderr)
    return 1 if failures else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", default=str(Path(__file__).resolve().parents[1]), help="the checkout (default: this file's)")
    what = ap.add_mutually_exclusive_group(required=True)
    what.add_argument("--list", action="store_true", help="print every command, where it is and whether it runs")
    what.add_argument("--run", action="store_true", help="run the commands that are not skipped")
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds a command may take (default 120)")
    ap.add_argument("--page", action="append", help="only this page (relative to the root; repeatable)")
    ap.add_argument("-q", "--quiet", action="store_true", help="--run: print only the summary and the failures")
    args = ap.parse_args(argv)
    root = Path(args.root).resolve()
    if args.list:
        try:
            for c in extract(root):
                print(f"{c.where}: {c.text}" + (f"  [skip: {c.skip}]" if c.skip else ""))
        except BrokenPipeError:  # `--list | head`
            sys.stderr.close()
        return 0
    return run(root, args.timeout, args.page, verbose=not args.quiet)


if __name__ == "__main__":
    sys.exit(main())
