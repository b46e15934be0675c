"""The shape of the code, checked: layers import only downwards, no import cycle, only the GL layer
imports moderngl, modules and functions stay small, and ``import rgraph`` loads no heavy library."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parent.parent / "rgraph"
# bottom to top: a module may import its own layer and those before it
LAYERS = ["core", "lang", "scene", "compiler", "images", "gl", "renderer", "studies", "viewer", "batch", "guard", "cli",
          "__init__", "__main__"]
MAX_MODULE_LINES = 420
MAX_FUNCTION_LINES = 60


def _modules() -> dict[str, Path]:
    out = {}
    for p in PKG.rglob("*.py"):
        parts = p.relative_to(PKG.parent).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = p
    return out


def _imports(mod: str, path: Path) -> set[str]:
    """Every rgraph module ``mod`` imports, at module level, inside functions or for type checkers only.

    ``from P import N`` is an edge to ``P.N`` when that is a module, else to ``P`` itself (its ``__init__`` when P is
    a package): ``from . import measure`` reaches only the submodule, ``from . import cli`` runs the package's code
    and needs its names. The parent packages Python imports on the way to a submodule are no edge of their own."""
    package = mod if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
    modules = _modules()
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = [f"{target}.{a.name}" for a in node.names]
            found |= {n for n in names if n in modules}
            if any(n not in modules for n in names):
                found.add(target)
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
    return {f for f in found if f == "rgraph" or f.startswith("rgraph.")}


def _layer(mod: str) -> str:
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def test_layers_import_only_downwards() -> None:
    upward = []
    for mod, path in _modules().items():
        for dep in _imports(mod, path):
            if LAYERS.index(_layer(dep)) > LAYERS.index(_layer(mod)):
                upward.append(f"{mod} imports {dep}")
    assert upward == []


# what the GL layer may read: the floor, the compiler's output and images; nothing of lang/, scene/ or the
# compiler's phases (the plan carries the sources, locations and generated data; core.gpu_scene says what of
# a scene the executor reads)
GL_MAY_IMPORT = ("rgraph.core", "rgraph.compiler.plan", "rgraph.images", "rgraph.gl")


def test_the_gl_layer_reads_only_core_the_plan_and_images() -> None:
    wrong = [f"{mod} imports {dep}" for mod, path in _modules().items() if _layer(mod) == "gl"
             for dep in sorted(_imports(mod, path))
             if not any(dep == ok or dep.startswith(ok + ".") for ok in GL_MAY_IMPORT)]
    assert wrong == []


def _import_graph() -> dict[str, set[str]]:
    mods = _modules()
    return {m: {d for d in _imports(m, p) if d in mods and d != m} for m, p in mods.items()}


def _find_cycle(graph: dict[str, set[str]]) -> list[str]:
    """One import cycle of ``graph`` as the modules along it (the first repeated at the end), or [] when none."""
    state: dict[str, int] = {}
    cycle: list[str] = []

    def visit(m: str, path: list[str]) -> bool:
        state[m] = 1
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                cycle.extend(path[path.index(d):] + [d] if d in path else [m, d])
                return True
            if d not in state and visit(d, [*path, d]):
                return True
        state[m] = 2
        return False

    for m in sorted(graph):
        if m not in state and visit(m, [m]):
            break
    return cycle


def test_no_import_cycle() -> None:
    """No cycle among the edges of :func:`_imports`, those from and to packages' ``__init__`` modules included:
    ``rgraph.cli`` importing ``rgraph.cli.measure`` while that took ``cli`` and its options back from ``rgraph.cli``
    went unseen while edges to an ``__init__`` were skipped.

    The rule for ``__init__`` modules: a package's ``__init__`` may import its own submodules (to register or
    re-export what they define), and a submodule may import its siblings; a submodule must not import a name from
    its package's ``__init__`` once that ``__init__`` imports it back, since one of the two then runs half
    initialised. The top package's lazy re-exports (``rgraph/__init__.py``: ``TYPE_CHECKING`` imports for the type
    checker, ``importlib`` on first attribute use) count like any import; they stay acyclic because no module of
    the package imports the public façade ``rgraph`` (:func:`test_no_module_imports_the_public_facade`)."""
    assert _find_cycle(_import_graph()) == []


def test_no_module_imports_the_public_facade() -> None:
    """Inside the package names come from the module that defines them, never through ``rgraph/__init__.py``:
    its lazy ``__getattr__`` imports every layer on first use, which ``_imports`` cannot see (an ``importlib`` call,
    not an import statement), so an import of ``rgraph`` from below would be a cycle this test could not follow."""
    assert sorted(m for m, p in _modules().items() if m != "rgraph" and "rgraph" in _imports(m, p)) == []


def test_the_cycle_that_went_unseen_is_seen(tmp_path: Path) -> None:
    """measure.py as it was (``from . import _allowed, cli, ...``) is an edge to the package ``rgraph.cli``,
    whose ``__init__`` imports measure: a cycle. Importing a sibling, even as ``from . import common``, is not."""
    old = tmp_path / "measure.py"
    old.write_text("from . import _allowed, cli, set_option, size_option\n")
    assert _imports("rgraph.cli.measure", old) == {"rgraph.cli"}
    new = tmp_path / "measure_now.py"
    new.write_text("from . import common\nfrom .common import allowed_paths\n")
    assert _imports("rgraph.cli.measure", new) == {"rgraph.cli.common"}
    graph = _import_graph()
    graph["rgraph.cli.measure"] = _imports("rgraph.cli.measure", old)
    assert "rgraph.cli.measure" in graph["rgraph.cli"]
    assert _find_cycle(graph) == ["rgraph.cli", "rgraph.cli.measure", "rgraph.cli"]


def test_only_the_gl_layer_imports_moderngl() -> None:
    users = []
    for mod, path in _modules().items():
        tree = ast.parse(path.read_text())
        names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        if any(n == "moderngl" or n.startswith("moderngl.") for n in names):
            users.append(mod)
    assert users and all(_layer(m) == "gl" for m in users), users


def _top_imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    names |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module and not n.level}
    return {n.split(".")[0] for n in names}


def test_window_and_ui_libraries_stay_in_their_layers() -> None:
    """The window library (moderngl_window) is GL code: only the GL layer imports it. Dear ImGui's widget calls
    (imgui_bundle) may also be made by the viewer layer, whose panels they are; nothing else imports either."""
    allowed = {"moderngl_window": {"gl"}, "imgui_bundle": {"gl", "viewer"}}
    wrong = [f"{mod} imports {lib}" for mod, path in _modules().items() for lib in _top_imports(path) & set(allowed)
             if _layer(mod) not in allowed[lib]]
    assert wrong == []


def test_modules_and_functions_stay_small() -> None:
    long_modules, long_functions = [], []
    for mod, path in _modules().items():
        text = path.read_text()
        if len(text.splitlines()) > MAX_MODULE_LINES:
            long_modules.append(mod)
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = (node.end_lineno or node.lineno) - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    long_functions.append(f"{mod}.{node.name} ({n} lines)")
    assert long_modules == [] and long_functions == []


@pytest.mark.parametrize("statement", ["import rgraph", "import rgraph.cli", "import rgraph; rgraph.compile_plan"])
def test_startup_loads_no_heavy_library(statement: str) -> None:
    code = (f"{statement}\nimport sys\n"
            "print(sorted(m for m in ('moderngl', 'OpenImageIO', 'trimesh', 'matplotlib', 'PIL', 'embreex', 'ray') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
