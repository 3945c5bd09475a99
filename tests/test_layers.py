"""The packages' imports point one way, and nothing shipped imports the tests."""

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


def test_the_cycle_finder_finds_a_cycle() -> None:
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c", "a"]]
