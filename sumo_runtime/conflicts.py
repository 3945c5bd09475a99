"""The conflict matrix of each traffic light, read from the network file: which of its signal
links cross or merge with which.

Pure parsing (ElementTree), no simulation. SUMO writes, per junction node, one ``<request>``
row per link with a ``foes`` bit string (rightmost bit = link 0 of the node). A node's links
are numbered in the order of its ``incLanes``, each lane's connections as the file lists them
(connections into walking areas are none; pedestrian crossings come after the vehicles' links
and are not read: generated phases keep them red). A light may drive several nodes: links of
different nodes never conflict, nor do links from one incoming edge (SUMO marks lanes of a
double turn that cross each other as foes, and the network's own programs green them
together).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from .network_model import NetworkError


@dataclass(frozen=True)
class ConflictMatrix:
    """Per traffic light, its signal indices -> the indices they conflict with (both ways)."""

    foes: dict[str, dict[int, frozenset[int]]]

    def of(self, tl: str) -> dict[int, frozenset[int]]:
        return self.foes.get(tl, {})


def load_conflicts(path: str | Path) -> ConflictMatrix:
    """The conflict matrix of every traffic light of the network file at ``path``."""
    try:
        root = ET.parse(path).getroot()
    except (FileNotFoundError, ET.ParseError, IsADirectoryError, PermissionError) as exc:
        raise NetworkError(f"network file {path} is not readable SUMO XML: {exc}") from None
    nodes = {j.get("id", ""): j for j in root.iter("junction")}
    edge_to = {
        e.get("id", ""): e.get("to", "")
        for e in root.iter("edge")
        if e.get("function") != "internal"
    }
    # (node, its link number) of each signal index, and the node's foe rows
    by_node: dict[str, list[ET.Element]] = {}
    for c in root.iter("connection"):
        frm = c.get("from", "")
        # a sidewalk's connection into a walking area is no link of the node's matrix
        if not frm.startswith(":") and frm in edge_to and not c.get("to", "").startswith(":"):
            by_node.setdefault(edge_to[frm], []).append(c)
    foes: dict[str, dict[int, set[int]]] = {}
    for node_id, connections in by_node.items():
        node = nodes.get(node_id)
        if node is None:
            continue
        rows = _foe_rows(node)
        numbers = _link_numbers(node, connections)
        signals: dict[int, list[int]] = {}  # node link number -> signal indices
        lights: dict[int, tuple[str, str]] = {}  # node link number -> (light, incoming edge)
        for number, c in numbers:
            tl, index = c.get("tl"), c.get("linkIndex")
            if tl is None or index is None or int(index) < 0:
                continue
            signals.setdefault(number, []).append(int(index))
            lights[number] = (tl, c.get("from", ""))
        for number, indices in signals.items():
            tl, edge = lights[number]
            others = {
                k
                for other in rows.get(number, ())
                if other in lights and lights[other][0] == tl and lights[other][1] != edge
                for k in signals[other]
            }
            for i in indices:
                foes.setdefault(tl, {}).setdefault(i, set()).update(others)
                for k in others:
                    foes[tl].setdefault(k, set()).add(i)
    return ConflictMatrix({tl: {i: frozenset(s) for i, s in m.items()} for tl, m in foes.items()})


def _foe_rows(node: ET.Element) -> dict[int, set[int]]:
    rows: dict[int, set[int]] = {}
    for request in node.iter("request"):
        bits = request.get("foes", "")
        rows[int(request.get("index", "0"))] = {
            k for k, bit in enumerate(reversed(bits)) if bit == "1"
        }
    return rows


def _link_numbers(node: ET.Element, connections: list[ET.Element]) -> list[tuple[int, ET.Element]]:
    """Each connection into ``node`` with its link number at the node: in the order of the
    node's ``incLanes``, each lane's connections in file order (SUMO's own numbering)."""
    order = {lane: k for k, lane in enumerate((node.get("incLanes") or "").split())}
    ranked = sorted(
        (c for c in connections if f"{c.get('from')}_{c.get('fromLane')}" in order),
        key=lambda c: order[f"{c.get('from')}_{c.get('fromLane')}"],
    )  # a stable sort keeps each lane's connections in file order
    rows = sum(1 for _ in node.iter("request"))
    if rows and rows < len(ranked):
        raise NetworkError(
            f"junction {node.get('id')}: {len(ranked)} connections but {rows} rows in its "
            "conflict matrix; the network file is inconsistent (rebuild it with netconvert)"
        )
    return list(enumerate(ranked))
