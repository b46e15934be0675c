"""The README and docs/ are a user's guide that stays true: the pipeline language's example pipeline lints clean,
plans as described and renders; the README's Python tour runs; the README stays short and starts with the
commands CI runs; every relative link and anchor resolves; history words stay in the changelog."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import unicodedata

import numpy as np
from conftest import ROOT, run_cli

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _example() -> str:
    text = (ROOT / "docs" / "pipeline-language.md").read_text()
    block = re.search(r"<!-- docs-check: file tiny\.yaml -->\n```yaml\n(.*?)```", text, re.S)
    assert block, "docs/pipeline-language.md has no tiny.yaml block"
    return block.group(1)


def test_the_language_example_lints_plans_and_renders(tmp_path) -> None:
    f = ROOT / "pipelines" / ".readme_example.yaml"
    f.write_text(_example())
    try:
        rel = str(f.relative_to(ROOT))
        res = run_cli("lint", rel)
        assert res.exit_code == 0, res.stderr
        plan = run_cli("plan", rel, "--scene", "default", "--format", "json")
        assert plan.exit_code == 0, plan.stderr
        data = json.loads(plan.stdout)
        assert [p["name"] for p in data["passes"]] == ["gbuffer", "glow", "composition"]
        assert data["passes"][2]["barriers"] == ["texture_fetch"]
        out = tmp_path / "tiny.exr"
        res = run_cli("render", rel, "default", "-o", str(out), "--size", "64x36", "--aov", "depth")
        assert res.exit_code == 0, res.stderr
        from rgraph.images.exr import read_exr

        img = read_exr(out)
        depth = img.group("depth")
        assert np.isfinite(img.pixels).all()
        assert depth.max() == 1.0 and 0.5 < depth.min() < 1.0  # background at the far plane, geometry nearer
    finally:
        f.unlink()


def test_the_readme_python_tour_runs(tmp_path) -> None:
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    res = subprocess.run([sys.executable, "-c", blocks[0]], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert "ssao" in res.stdout and (tmp_path / "corner.exr").stat().st_size > 0


def test_the_readme_is_short_and_starts_with_the_two_commands() -> None:
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, len(lines)
    assert lines[0] == "```bash" and lines[3] == "```"  # .ci/run and CI read these
    assert lines[1].startswith("python3 -m venv .venv && ") and "rgraph render deferred default" in lines[1]
    assert lines[2] == ". .venv/bin/activate && python -m pytest -q"
    assert "a few seconds" not in "\n".join(lines)


def _slug(heading: str) -> str:
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]|\[([^\]]*)\]\([^)]*\)", r"\1", heading.strip()).lower()
    text = "".join(ch for ch in text if ch in " -" or unicodedata.category(ch)[0] in "LN")
    return text.replace(" ", "-")


def _anchors(path) -> set[str]:
    seen: dict[str, int] = {}
    out = set()
    in_code = False
    for line in path.read_text().splitlines():
        if line.lstrip().startswith("```"):
            in_code = not in_code
        m = re.match(r"^#{1,6} (.+)$", line)
        if m and not in_code:
            s = _slug(m.group(1))
            n = seen.get(s, 0)
            seen[s] = n + 1
            out.add(s if n == 0 else f"{s}-{n}")
    return out


def test_every_relative_link_and_anchor_resolves() -> None:
    broken = []
    for page in DOCS:
        text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            if not dest.exists():
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such file)")
            elif anchor and dest.suffix == ".md" and anchor not in _anchors(dest):
                broken.append(f"{page.relative_to(ROOT)}: {target} (no such heading)")
    assert not broken, "\n".join(broken)


# the project's history and the machines it was measured on belong in the changelog, not in the user's guide
_LOGBOOK = re.compile(r"\bissues? [0-9]+|\b#[0-9]{2}\b|\bthe lent\b|\bthis (?:session|machine|branch|work)\b|"
                      r"\b(?:first|second|third|other) sessions?\b|\bsessions of\b|\bthe practice\b|\bbefore \(0\.1\.0\)",
                      re.I)


def test_history_words_stay_in_the_changelog() -> None:
    found = []
    for page in DOCS:
        if page.name == "changelog.md":
            continue
        for n, line in enumerate(page.read_text().splitlines(), 1):
            for m in _LOGBOOK.finditer(line):
                found.append(f"{page.relative_to(ROOT)}:{n}: {m.group(0)!r} in {line.strip()[:100]}")
    assert not found, "\n".join(found)
