"""The house is one-way: every module's imports (read with ast) respect the layer order, with no circles.

Imports inside functions count; imports under ``if TYPE_CHECKING:`` (annotations only) do not.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "auvbench"

#: The layers, lowest first, each a folder of the package: a module may import its own layer and the layers
#: before it, never a later one. The folder is the layer (only the package's own three files sit at the top).
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    ("core", ("core", "_version", "scenarios")),  # scenarios: the bundled YAML (the top-level scenarios/ folder)
    ("model", ("model",)),
    ("config", ("config",)),
    ("sim", ("sim",)),
    ("runs", ("runs",)),
    ("studies", ("studies",)),
    ("report", ("report",)),
    ("top", ("api", "cli", "gym", "")),  # "" is the package itself (auvbench/__init__.py)
]
MAX_LINES = 500


def module_name(path: Path, root: Path) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def layer_of(module: str, root_name: str = "auvbench") -> int:
    """The index of a module's layer (its first component under the package decides)."""
    rest = module[len(root_name) + 1 :] if module != root_name else ""
    head = rest.split(".")[0]
    for i, (_, members) in enumerate(LAYERS):
        if head in members:
            return i
    raise AssertionError(f"{module} is in no layer: add it to LAYERS in tests/test_layers.py")


def _type_checking_lines(tree: ast.AST) -> set[int]:
    """Line numbers of the bodies of `if TYPE_CHECKING:` blocks."""
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If):
            test = node.test
            name = test.id if isinstance(test, ast.Name) else getattr(test, "attr", None)
            if name == "TYPE_CHECKING":
                for stmt in node.body:
                    lines.update(range(stmt.lineno, (stmt.end_lineno or stmt.lineno) + 1))
    return lines


def imports_of(path: Path, root: Path, modules: set[str]) -> set[str]:
    """The package's modules that a file imports (resolved: `from pkg import sub` names the submodule)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skip = _type_checking_lines(tree)
    me = module_name(path, root)
    package = me if path.name == "__init__.py" else me.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        if getattr(node, "lineno", None) in skip:
            continue
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join([*anchor, base] if base else anchor)
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base for a in node.names]
        else:
            continue
        for target in targets:
            while target and target not in modules:  # `import auvbench.config.schema` -> that module
                target = target.rpartition(".")[0]
            if target and target != me:
                found.add(target)
    return found


def import_graph(root: Path = PACKAGE) -> dict[str, set[str]]:
    files = sorted(root.rglob("*.py"))
    modules = {module_name(p, root) for p in files}
    return {module_name(p, root): imports_of(p, root, modules) for p in files}


def upward_imports(graph: dict[str, set[str]], root_name: str = "auvbench") -> list[str]:
    """Every import of a later layer: 'a (layer) imports b (layer)'."""
    bad = []
    for mod, deps in sorted(graph.items()):
        for dep in sorted(deps):
            if layer_of(dep, root_name) > layer_of(mod, root_name):
                bad.append(
                    f"{mod} ({LAYERS[layer_of(mod, root_name)][0]}) imports {dep} "
                    f"({LAYERS[layer_of(dep, root_name)][0]})"
                )
    return bad


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan's algorithm)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(max(10_000, sys.getrecursionlimit()))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_against_the_layer_order():
    assert upward_imports(import_graph()) == []


def test_no_import_circle():
    assert cycles(import_graph()) == []


def test_every_module_has_a_layer():
    for mod in import_graph():
        layer_of(mod)


def test_the_checker_finds_circles_and_upward_imports():
    graph = {
        "auvbench.core.io": {"auvbench.sim.engine"},
        "auvbench.sim.engine": {"auvbench.core.io"},
        "auvbench.cli.main": set(),
    }
    assert cycles(graph) == [["auvbench.core.io", "auvbench.sim.engine"]]
    assert upward_imports(graph) == ["auvbench.core.io (core) imports auvbench.sim.engine (sim)"]


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_module_over_500_lines(path):
    n = len(path.read_text(encoding="utf-8").splitlines())
    assert n <= MAX_LINES, f"{path.name} has {n} lines: split it along its seams"


def test_reading_results_does_not_load_the_engine():
    code = (
        "import sys, auvbench.runs.results, auvbench.config, auvbench.model.registry; "
        "print('numba' in sys.modules, 'auvbench.sim.engine' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False"]


def test_every_module_lives_in_its_layers_folder():
    top = sorted(p.name for p in PACKAGE.glob("*.py"))
    assert top == ["__init__.py", "_version.py", "api.py"]  # the package, its version and its Python API
    # auvbench.scenarios is the top-level scenarios/ folder, installed under the package (a link in a worktree)
    folders = {p.name for p in PACKAGE.iterdir() if p.is_dir() and (p / "__init__.py").exists()} - {"scenarios"}
    layers = {name for _, heads in LAYERS for name in heads if name and name not in ("_version", "api", "scenarios")}
    assert folders == layers


def test_the_public_api_and_the_old_import_paths_keep_working():
    code = (
        "import auvbench, auvbench.layout, auvbench.core.layout\n"
        "from auvbench.plugins import CompiledLaw\n"
        "from auvbench.model.plugins import CompiledLaw as C2\n"
        "import auvbench.guidance.alos as a, auvbench.model.guidance.alos as b\n"
        "assert auvbench.layout is auvbench.core.layout and CompiledLaw is C2 and a is b\n"
        "assert callable(auvbench.run) and callable(auvbench.load_scenario)\n"
        "print(auvbench.load_scenario('case2').name)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["case2"]
