"""The notebook example (examples/notebook.ipynb) runs top to bottom in a fresh kernel on this machine's GL
(llvmpipe in CI): render, AOVs, timings, a tweaked param, a comparison, a located error. It ships in the wheel
(``rgraph examples notebook``) and is stored without outputs."""

from __future__ import annotations

import json

import pytest
from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "notebook.ipynb"


def test_the_notebook_is_stored_without_outputs() -> None:
    cells = json.loads(NOTEBOOK.read_text())["cells"]
    code = [c for c in cells if c["cell_type"] == "code"]
    assert code and all(not c["outputs"] and c["execution_count"] is None for c in code)


@pytest.mark.gl
def test_the_notebook_runs_in_a_fresh_kernel(tmp_path) -> None:
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = [c["outputs"] for c in nb.cells if c["cell_type"] == "code"]
    text = "".join(o.get("text", "") for out in outputs for o in out if o.get("output_type") == "stream")
    assert not any(o.get("output_type") == "error" for out in outputs for o in out), text
    images = [o for out in outputs for o in out if "image/png" in o.get("data", {})]
    assert len(images) >= 3  # the frame, the AOV sheet, the tweaked frame
    assert "ms GPU in all" in text and "within tolerance: " in text
    assert "has no param 'ssao.sampels'" in text and "(did you mean 'ssao.samples'?)" in text
