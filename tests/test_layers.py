"""The layers of the package: the pure core imports without MuJoCo, and the subpackages' imports
form no cycle (issue 14).

Both checks read the whole source: the first imports every module of the pure-NumPy packages in
a fresh interpreter with ``mujoco`` blocked (``sys.modules["mujoco"] = None`` makes any
``import mujoco`` raise); the second parses every module with ``ast`` and collects every
``zmpwalk.*`` import, function-level ones included, so a cycle cannot hide in a function body.
"""

import ast
import subprocess
import sys
from pathlib import Path

import zmpwalk

ROOT = Path(zmpwalk.__file__).parent
#: The pure NumPy core (STYLE/COMMON: only sim/ and rendering import mujoco).
PURE_CORE = ("gait", "robot", "walking", "cpg", "learn", "generalize", "balance")

BLOCKED_IMPORT = """
import importlib, pkgutil, sys
sys.modules["mujoco"] = None
import zmpwalk
failed = []
for pkg in sys.argv[1:]:
    try:
        mod = importlib.import_module(f"zmpwalk.{pkg}")
    except Exception as exc:
        failed.append(f"zmpwalk.{pkg}: {type(exc).__name__}: {exc}")
        continue
    for info in pkgutil.walk_packages(mod.__path__, f"zmpwalk.{pkg}."):
        try:
            importlib.import_module(info.name)
        except Exception as exc:
            failed.append(f"{info.name}: {type(exc).__name__}: {exc}")
print("\\n".join(failed))
sys.exit(1 if failed else 0)
"""


def test_pure_core_imports_with_mujoco_blocked():
    proc = subprocess.run([sys.executable, "-c", BLOCKED_IMPORT, *PURE_CORE],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"modules needing mujoco:\n{proc.stdout}{proc.stderr}"


def _unit(module: str) -> str:
    """The layer unit of a module name: its subpackage, or the top-level module itself."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "zmpwalk"


def import_graph() -> dict[str, dict[str, list[str]]]:
    """``{unit: {imported unit: ["file:line", ...]}}`` over every import in the source tree."""
    graph: dict[str, dict[str, list[str]]] = {}
    for path in sorted(ROOT.rglob("*.py")):
        rel = path.relative_to(ROOT)
        src = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            else:
                continue
            for name in names:
                if not name.startswith("zmpwalk."):
                    continue
                dst = name.split(".")[1]
                if dst != src and ((ROOT / dst).is_dir() or (ROOT / f"{dst}.py").is_file()):
                    graph.setdefault(src, {}).setdefault(dst, []).append(f"{rel}:{node.lineno}")
    return graph


def find_cycle(graph) -> list[str] | None:
    """One cycle of ``graph`` as a list of units (first == last), or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, {})):
            if state.get(v) == 1:
                return stack[stack.index(v):] + [v]
            if v not in state and (c := visit(v)):
                return c
        stack.pop()
        state[u] = 2
        return None

    for u in sorted(graph):
        if u not in state and (c := visit(u)):
            return c
    return None


def test_find_cycle_finds_one():
    assert find_cycle({"a": {"b": []}, "b": {"c": []}, "c": {"a": []}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b": []}, "b": {"c": []}}) is None


def test_no_import_cycle_between_subpackages():
    graph = import_graph()
    cycle = find_cycle(graph)
    where = ([f"{a} -> {b}: {', '.join(graph[a][b][:3])}" for a, b in zip(cycle, cycle[1:], strict=False)]
             if cycle else [])
    assert cycle is None, "import cycle " + " -> ".join(cycle) + "\n" + "\n".join(where)


def test_pipeline_is_the_top():
    graph = import_graph()
    users = sorted(u for u, deps in graph.items() if "pipeline" in deps and u != "cli")
    assert users == [], f"only the CLI may import zmpwalk.pipeline; also: {users}"
    assert {"learn", "generalize", "report"} <= set(graph["pipeline"])
