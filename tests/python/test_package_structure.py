"""The Python package's structure: no import cycle between its modules (every import counted,
also the ones inside functions), and the library (fmu, cosim, ssp, paths) imports and works with
FMPy and numpy alone, the heavy packages of the extras blocked."""

import ast
import subprocess
import sys
import textwrap
from pathlib import Path

import spacerobot_fmu
from conftest import DIST

PACKAGE_DIR = Path(spacerobot_fmu.__file__).resolve().parent
PACKAGE = "spacerobot_fmu"

#: The extras' packages ([plot], [studies], [libcosim]) and what the tests alone need.
HEAVY = ["dask", "distributed", "matplotlib", "pandas", "pyarrow", "scipy", "libcosimpy", "pinocchio", "pytest"]


def module_name(path: Path, package_dir: Path) -> str:
    parts = list(path.relative_to(package_dir.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def import_graph(package_dir: Path = PACKAGE_DIR) -> dict[str, set[str]]:
    """Module -> the package's modules it imports (absolute or relative, at any depth in the
    file); `from X import name` counts as importing X.name when that is a module."""
    files = {module_name(p, package_dir): p for p in package_dir.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        edges = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                edges.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")[: len(package.split(".")) - node.level + 1]
                    source = ".".join(base + ([node.module] if node.module else []))
                else:
                    source = node.module
                for a in node.names:
                    edges.add(f"{source}.{a.name}" if f"{source}.{a.name}" in files else source)
        graph[name] = {e for e in edges if e in files and e != name}
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle (its modules, the first repeated at the end), or None."""
    on_path: list[str] = []
    done: set[str] = set()

    def visit(node: str) -> list[str] | None:
        if node in on_path:
            return on_path[on_path.index(node):] + [node]
        if node in done:
            return None
        on_path.append(node)
        for target in sorted(graph[node]):
            cycle = visit(target)
            if cycle:
                return cycle
        on_path.pop()
        done.add(node)
        return None

    for node in sorted(graph):
        cycle = visit(node)
        if cycle:
            return cycle
    return None


def test_the_cycle_finder_finds_a_cycle_through_a_function_level_import(tmp_path):
    pkg = tmp_path / PACKAGE
    (pkg / "studies").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "studies" / "__init__.py").write_text("")
    (pkg / "studies" / "engine.py").write_text("def run():\n    from . import runner\n")
    (pkg / "studies" / "runner.py").write_text("from .uncertainty import run_samples\n")
    (pkg / "studies" / "uncertainty.py").write_text("from .engine import run\nfrom ..fmu import Slave\n")
    (pkg / "fmu.py").write_text("import numpy\n")
    graph = import_graph(pkg)
    assert graph[f"{PACKAGE}.studies.uncertainty"] == {f"{PACKAGE}.studies.engine", f"{PACKAGE}.fmu"}
    cycle = find_cycle(graph)
    assert cycle is not None and set(cycle) == {f"{PACKAGE}.studies.{m}" for m in ("engine", "runner", "uncertainty")}


def test_the_package_has_no_import_cycle():
    graph = import_graph()
    assert f"{PACKAGE}.studies.kinds" in graph[f"{PACKAGE}.studies.runner"]  # the graph sees the package
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_the_library_never_imports_its_applications():
    graph = import_graph()
    library = [f"{PACKAGE}.{m}" for m in ("fmu", "fmu_file", "fmu_log", "cosim", "ssp", "paths", "plotting")]
    for module in library:
        assert not {m for m in graph[module] if m.startswith((f"{PACKAGE}.paper", f"{PACKAGE}.studies"))}, module


def test_the_library_imports_and_runs_without_the_extras():
    """A fresh interpreter with the extras' packages blocked (`sys.modules[name] = None` makes
    their import fail): fmu, cosim, ssp and paths import, and CoSimulation runs an FMU."""
    code = textwrap.dedent(f"""
        import sys
        for name in {HEAVY!r}:
            sys.modules[name] = None
        import spacerobot_fmu
        from spacerobot_fmu import CoSimulation, Slave, cosim, fmu, fmu_file, fmu_log, paths, ssp
        from spacerobot_fmu.paper import scenario  # the scenario's parameters need no extra either
        with CoSimulation({{"osc": {str(DIST / "Oscillator.fmu")!r}}}, record=["osc.x"]) as sim:
            sim.run(0.1, 1e-2)
            assert len(sim.results()) == 11
        ssp.system_structure({{"osc": {str(DIST / "Oscillator.fmu")!r}}})
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            print("blocked")
        loaded = sorted(m for m in sys.modules if m.split(".")[0] in {HEAVY!r} and sys.modules[m] is not None)
        print("loaded:", loaded)
    """)
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "blocked" in proc.stdout and "loaded: []" in proc.stdout, proc.stdout
