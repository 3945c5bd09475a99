"""The packages' imports point one way, no module imports itself round a loop, and nothing
shipped imports the tests."""

from __future__ import annotations

import ast
from pathlib import Path

from .conftest import ROOT

PACKAGES = (
    "sumo_runtime",
    "advisors",
    "server",
    "rl_training",
    "client_examples",
    "benchmarks",
    "lalight",
    "testkit",
)


def imported_packages(path: Path) -> set[str]:
    """Top-level names this file imports (at module level or inside functions)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def package_graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {}
    for package in PACKAGES:
        edges: set[str] = set()
        for path in (ROOT / package).rglob("*.py"):
            edges |= imported_packages(path)
        graph[package] = {e for e in edges if e != package and (e in PACKAGES or e == "tests")}
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    found: list[list[str]] = []

    def walk(node: str, path: list[str]) -> None:
        for nxt in sorted(graph.get(node, ())):
            if nxt == path[0]:
                found.append([*path, nxt])
            elif nxt not in path and nxt > path[0]:  # each cycle once, from its least node
                walk(nxt, [*path, nxt])

    for start in sorted(graph):
        walk(start, [start])
    return found


def module_graph() -> dict[str, set[str]]:
    """Every module of the packages and the modules it imports (at module level or inside
    functions; ``from pkg import name`` counts as importing ``pkg.name`` when that is a
    module, else ``pkg``)."""
    files = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            parts = list(path.relative_to(ROOT).with_suffix("").parts)
            files[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    graph: dict[str, set[str]] = {}
    for module, path in files.items():
        here = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
        edges: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(here[: len(here) - node.level + 1] + [base] * bool(base))
                targets = [
                    f"{base}.{a.name}" if f"{base}.{a.name}" in files else base for a in node.names
                ]
            else:
                continue
            for target in targets:
                while target and target not in files:
                    target = target.rpartition(".")[0]
                if target and target != module:
                    edges.add(target)
        graph[module] = edges
    return graph


def test_no_import_cycle_between_modules() -> None:
    graph = module_graph()
    # relative imports resolved, to the module when one is named
    assert "sumo_runtime.event_kinds.kind" in graph["sumo_runtime.event_kinds.roadblocks"]
    assert "sumo_runtime.event_kinds" in graph["sumo_runtime.events"] and len(graph) > 150
    assert cycles(graph) == []


def test_no_import_cycle_between_packages() -> None:
    graph = package_graph()
    assert cycles(graph) == []


def test_nothing_shipped_imports_the_tests() -> None:
    graph = package_graph()
    assert {p for p, edges in graph.items() if "tests" in edges} == set()


def test_layers_point_down() -> None:
    """sumo_runtime <- advisors <- (server, rl_training) <- lalight; the agent client talks
    to the server only through MCP."""
    graph = package_graph()
    assert graph["sumo_runtime"] == set()
    assert graph["advisors"] <= {"sumo_runtime"}
    assert graph["server"] <= {"sumo_runtime", "advisors"}
    assert graph["rl_training"] <= {"sumo_runtime", "advisors"}
    assert graph["client_examples"] == set()
    assert "lalight" not in graph["benchmarks"]
    # the test doubles are for the tests and the benchmarks only
    assert {p for p, edges in graph.items() if "testkit" in edges} <= {"benchmarks"}


def test_the_cycle_finder_finds_a_cycle() -> None:
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]
