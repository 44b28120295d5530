"""The import graph of helicalc/: no cycle, and the solvers taken by one module only.

The imports are read from the source with ast, those inside functions included (an import
cycle that only closes at call time is still a cycle of the design). Each rule is checked on
the package and, so that it is seen to fail, on a small synthetic package that breaks it.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "helicalc"

BEMT_SOLVE = ("helicalc.theory.bemt.solve", "helicalc.theory.bemt", ("solve", "solve_blocks"))
"""The BEMT solve: its module, and the package that re-exports it with the names it does."""
FORWARD_SOLVES = ("helicalc.theory.forward.solve", "helicalc.theory.forward",
                  ("solve_forward", "trim_wind_tunnel", "trim_propulsive", "trim_autorotation"))
"""The forward-flight solves and trims (helicalc.theory.forward.solve; the package re-exports
them). Its helpers (in_blocks, ForwardConditions, ...) are not solves."""

BEMT_SOLVE_CALLERS_TO_REWIRE: set[str] = set()
"""Modules outside helicalc/theory/ that still take the BEMT solve directly besides the seam's
method (helicalc.methods.bemt), each to be moved onto helicalc.methods.solve. Empty it as they
are; the test fails while a module listed here no longer needs to be."""


def modules(root: Path) -> dict[str, Path]:
    """Dotted module name -> file, for every .py file under root (a package directory)."""
    out = {}
    for path in root.rglob("*.py"):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def imports(name: str, path: Path) -> list[tuple[str, str | None]]:
    """Every import of a module, anywhere in it: (module, None) for `import module`,
    (module, name) for `from module import name`, relative imports resolved."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(alias.name, None) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[:len(package.split(".")) - node.level + 1]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            out += [(source, alias.name) for alias in node.names]
    return out


def import_graph(root: Path) -> dict[str, set[str]]:
    """Module -> the modules of the same package it imports (a `from package import name`
    counts as the submodule name when there is one)."""
    known = modules(root)

    def owner(dotted: str) -> str | None:
        while dotted and dotted not in known:
            dotted = dotted.rpartition(".")[0]
        return dotted or None

    graph = {}
    for name, path in known.items():
        targets = set()
        for source, imported in imports(name, path):
            submodule = f"{source}.{imported}"
            target = submodule if imported and submodule in known else owner(source)
            if target and target != name:
                targets.add(target)
        graph[name] = targets
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan's algorithm, iterative)."""
    index, low, on_stack, stack, groups = {}, {}, set(), [], []
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, edges = work[-1]
            for nxt in edges:
                if nxt not in graph:
                    continue
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    group = []
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        group.append(member)
                        if member == node:
                            break
                    if len(group) > 1:
                        groups.append(sorted(group))
    return groups


def takers(root: Path, solver: tuple[str, str, tuple[str, ...]], outside: str) -> set[str]:
    """The modules not under the package `outside` that import the solver itself: its module
    (`import m`, `from package import m`) or one of its names (from m, or from the package
    that re-exports them)."""
    module, package, names = solver
    leaf = module.rpartition(".")[2]
    out = set()
    for name, path in modules(root).items():
        if name == outside or name.startswith(outside + "."):
            continue
        for source, imported in imports(name, path):
            if ((imported is None and (source == module or source.startswith(module + ".")))
                    or (source in (module, package) and imported in names)
                    or (source == package and imported == leaf)):
                out.add(name)
    return out


def test_helicalc_has_no_import_cycle():
    assert cycles(import_graph(PACKAGE)) == []


def test_at_most_one_module_outside_theory_takes_the_bemt_solve():
    found = takers(PACKAGE, BEMT_SOLVE, "helicalc.theory")
    assert found >= BEMT_SOLVE_CALLERS_TO_REWIRE, "rewired: remove them from BEMT_SOLVE_CALLERS_TO_REWIRE"
    assert found - BEMT_SOLVE_CALLERS_TO_REWIRE == {"helicalc.methods.bemt"}


def test_at_most_one_module_outside_theory_takes_the_forward_solves():
    assert takers(PACKAGE, FORWARD_SOLVES, "helicalc.theory") == {"helicalc.methods.bemt"}


# ----------------------------------------------------------------------------- the rules fail


def _package(tmp_path: Path, files: dict[str, str]) -> Path:
    """A synthetic package `helicalc` under tmp_path from {relative path: source}."""
    root = tmp_path / "helicalc"
    for relative, source in files.items():
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(source)
    for directory in [root, *[p for p in root.rglob("*") if p.is_dir()]]:
        (directory / "__init__.py").touch()
    return root


@pytest.mark.parametrize("files, expected", [
    ({"a.py": "from helicalc import b\n", "b.py": "def f():\n    from helicalc.a import x\n"},
     [["helicalc.a", "helicalc.b"]]),  # closed by an import inside a function
    ({"a.py": "from . import b\n", "b.py": "import helicalc.c\n", "c.py": "from .a import y\n"},
     [["helicalc.a", "helicalc.b", "helicalc.c"]]),  # relative imports, three modules
    ({"a.py": "from helicalc import b\n", "b.py": "import json\n"}, []),  # one way only
])
def test_a_cycle_is_found(tmp_path, files, expected):
    assert cycles(import_graph(_package(tmp_path, files))) == expected


@pytest.mark.parametrize("source, takes", [
    ("from helicalc.theory.bemt import solve\n", True),
    ("def f():\n    from helicalc.theory.bemt.solve import solve\n", True),
    ("import helicalc.theory.bemt.solve\n", True),
    ("from helicalc.theory.bemt import solve_blocks as blocks\n", True),
    ("from ..theory.bemt import solve\n", True),
    ("from helicalc.theory.bemt import BemtOptions\n", False),
    ("from helicalc.methods import solve\n", False),
])
def test_a_module_taking_the_bemt_solve_is_found(tmp_path, source, takes):
    root = _package(tmp_path, {"theory/bemt/solve.py": "def solve(): ...\n", "api/axial.py": source,
                               "theory/user.py": "from helicalc.theory.bemt import solve\n"})
    assert takers(root, BEMT_SOLVE, "helicalc.theory") == ({"helicalc.api.axial"} if takes else set())


@pytest.mark.parametrize("source, takes", [
    ("from helicalc.theory.forward import trim_propulsive\n", True),
    ("def f():\n    from helicalc.theory.forward.solve import solve_forward\n", True),
    ("import helicalc.theory.forward.solve\n", True),  # the solve module itself
    ("from helicalc.theory.forward import solve\n", True),
    ("from helicalc.theory.forward.solve import in_blocks\n", False),  # a helper, not a solve
    ("from helicalc.theory.forward import ForwardConditions\n", False),
    ("from helicalc.methods import trim_propulsive\n", False),
])
def test_a_module_taking_a_forward_solve_is_found(tmp_path, source, takes):
    root = _package(tmp_path, {"theory/forward/solve.py": "def solve_forward(): ...\n",
                               "api/forward.py": source})
    assert takers(root, FORWARD_SOLVES, "helicalc.theory") == ({"helicalc.api.forward"} if takes else set())
