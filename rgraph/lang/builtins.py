"""Where the built-in pipelines, shaders and scenes live, and how paths are shown in messages."""

from __future__ import annotations

from pathlib import Path

__all__ = ["ROOT", "BUILTIN_PIPELINES", "BUILTIN_SHADERS", "BUILTIN_SCENES", "find_builtin", "display_path"]

ROOT = Path(__file__).resolve().parents[2]
BUILTIN_PIPELINES = ROOT / "pipelines"
BUILTIN_SHADERS = ROOT / "shaders"
BUILTIN_SCENES = ROOT / "scenes"


def find_builtin(name: str, folder: Path) -> Path | None:
    """``name`` as given, or ``folder/name[.yaml]`` for built-in pipelines and scenes."""
    p = Path(name)
    if p.is_file():
        return p
    for cand in (folder / name, folder / f"{name}.yaml"):
        if cand.is_file():
            return cand
    return None


def display_path(p: Path) -> str:
    """A short path for messages: relative to the working directory when inside it."""
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)
