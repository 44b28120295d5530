"""The import graph of helicalc/: no cycle.

The imports are read from the source with ast, those inside functions included (an import
cycle that only closes at call time is still a cycle of the design). Each rule is checked on
the package and, so that it is seen to fail, on a small synthetic package that breaks it.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "helicalc"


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


def test_helicalc_has_no_import_cycle():
    assert cycles(import_graph(PACKAGE)) == []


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
