"""Every built-in pass's shaders through the Khronos reference front end (glslangValidator), beside the
driver that runs them: a shader Mesa accepts but the GLSL spec does not (or one NVIDIA would read
differently) fails here on every machine. It also compiles the code llvmpipe never builds: the 64-bit
atomics path of the visibility rasteriser (``RGRAPH_ATOMIC_INT64``, what NVIDIA runs), which glslang
knows as ``GL_EXT_shader_atomic_int64`` from version 450 on (the same functions as NVIDIA's
``GL_NV_shader_atomic_int64``); the test renames the extension and the version for it, nothing else.
Skipped where glslang is not installed (CI installs ``glslang-tools``)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import ROOT

from rgraph import compile_plan, load_pipeline, load_scene

GLSLANG = shutil.which("glslangValidator")
pytestmark = pytest.mark.skipif(GLSLANG is None, reason="glslangValidator (glslang-tools) not installed")
STAGE_SUFFIX = {"vertex": "vert", "fragment": "frag", "compute": "comp"}
PIPELINES = sorted(p.stem for p in (ROOT / "pipelines").glob("*.yaml"))


def _errors(path: Path) -> list[str]:
    assert GLSLANG is not None
    r = subprocess.run([GLSLANG, str(path)], capture_output=True, text=True, timeout=60)
    if r.returncode == 0:
        return []
    return [ln for ln in r.stdout.splitlines() if "ERROR" in ln][:3] or [f"exit {r.returncode}", *(r.stdout + r.stderr).splitlines()[-3:]]


def _sources(pipeline: str, overrides: list[str], tmp: Path) -> list[Path]:
    plan = compile_plan(load_pipeline(ROOT / "pipelines" / f"{pipeline}.yaml"), overrides=overrides,
                        scene=load_scene(ROOT / "scenes" / "default.yaml"), size=(64, 36), aovs="all")
    out = []
    for p in plan.passes:
        for stage, src in p.sources.items():
            path = tmp / f"{p.name}.{STAGE_SUFFIX[stage]}"
            path.write_text(src.text)
            out.append(path)
    return out


@pytest.mark.parametrize("pipeline", PIPELINES)
def test_every_built_in_shader_is_valid_glsl(pipeline: str, tmp_path: Path) -> None:
    bad = {p.name: e for p in _sources(pipeline, [], tmp_path) if (e := _errors(p))}
    assert not bad, bad


def test_the_64_bit_atomics_path_compiles(tmp_path: Path) -> None:
    """What NVIDIA compiles of the visibility rasteriser (llvmpipe has no 64-bit atomics)."""
    paths = [p for p in _sources("visibility", ["visibility.atomics=int64"], tmp_path) if p.stem.startswith("vis_raster")]
    assert {p.stem for p in paths} == {"vis_raster", "vis_raster_tiles"}
    for path in paths:
        text = path.read_text()
        assert "GL_NV_shader_atomic_int64" in text and text.startswith("#version 430")
        text = text.replace("GL_NV_shader_atomic_int64", "GL_EXT_shader_atomic_int64").replace("#version 430", "#version 450", 1)
        path.write_text(text)
        assert not _errors(path), (path.name, _errors(path))
