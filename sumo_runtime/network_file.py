"""Reading a SUMO network file (.net.xml) into a ``NetworkModel``: its lanes, edges,
signalised connections and each light's first program. Pure parsing (ElementTree), no
simulation. A light's junction is derived from its program by ``junction_phases``."""

from __future__ import annotations

import functools
import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from .junction_phases import derive_junction
from .network_model import (
    Junction,
    LaneInfo,
    Link,
    NetworkError,
    NetworkModel,
    NoGreenPhase,
)

log = logging.getLogger("lalight.network")

DIRECTION_NAMES = {"s": "s", "l": "l", "L": "l", "r": "r", "R": "r", "t": "t"}


def _allows_cars(lane: ET.Element) -> bool:
    allow = lane.get("allow")
    if allow is not None:
        return "passenger" in allow.split() or "all" in allow.split()
    disallow = (lane.get("disallow") or "").split()
    return "passenger" not in disallow and "all" not in disallow


def _shape(text: str) -> tuple[tuple[float, float], ...]:
    points = []
    for pair in text.split():
        x, _, y = pair.partition(",")
        try:
            points.append((float(x), float(y.split(",")[0])))
        except ValueError:
            return ()
    return tuple(points)


@dataclass
class _Roads:
    lanes: dict[str, LaneInfo] = field(default_factory=dict)
    edge_lanes: dict[str, tuple[str, ...]] = field(default_factory=dict)
    edge_from: dict[str, str] = field(default_factory=dict)
    edge_to: dict[str, str] = field(default_factory=dict)
    car_lanes: set[str] = field(default_factory=set)


def _read_roads(root: ET.Element) -> _Roads:
    """Every edge but the internal ones, and its lanes."""
    roads = _Roads()
    for edge in root.iter("edge"):
        if edge.get("function") == "internal":
            continue
        eid = edge.get("id", "")
        roads.edge_from[eid] = edge.get("from", "")
        roads.edge_to[eid] = edge.get("to", "")
        ids = []
        for lane in edge.iter("lane"):
            info = LaneInfo(
                id=lane.get("id", ""),
                edge=eid,
                index=int(lane.get("index", "0")),
                length=float(lane.get("length", "0")),
                speed=float(lane.get("speed", "13.9")),
                shape=_shape(lane.get("shape", "")),
            )
            roads.lanes[info.id] = info
            ids.append(info.id)
            if _allows_cars(lane):
                roads.car_lanes.add(info.id)
        roads.edge_lanes[eid] = tuple(ids)
    return roads


@dataclass
class _Connections:
    links_by_tl: dict[str, dict[int, list[Link]]] = field(default_factory=dict)
    predecessors: dict[str, list[str]] = field(default_factory=dict)  # car lanes at unsignalised
    successors: dict[str, set[str]] = field(default_factory=dict)  # edge -> edges after it


def _read_connections(root: ET.Element, car_lanes: set[str]) -> _Connections:
    """One signal index may drive several connections (RESCO's ingolstadt21 has lights whose
    four connections from one approach all share index 0), so every one of them is kept."""
    found = _Connections()
    for c in root.iter("connection"):
        tl = c.get("tl")
        frm = c.get("from", "")
        if frm.startswith(":"):
            continue
        found.successors.setdefault(frm, set()).add(c.get("to", ""))
        from_lane = f"{frm}_{c.get('fromLane')}"
        if from_lane not in car_lanes:
            continue
        to_lane = f"{c.get('to')}_{c.get('toLane')}"
        if tl is None:
            if to_lane in car_lanes and from_lane not in found.predecessors.get(to_lane, ()):
                found.predecessors.setdefault(to_lane, []).append(from_lane)
            continue
        index = int(c.get("linkIndex", "-1"))
        if index >= 0:
            link = Link(index, from_lane, to_lane, DIRECTION_NAMES.get(c.get("dir", "s"), "s"))
            found.links_by_tl.setdefault(tl, {}).setdefault(index, []).append(link)
    return found


def _read_lights(
    root: ET.Element, links_by_tl: dict[str, dict[int, list[Link]]], lanes: dict[str, LaneInfo]
) -> tuple[dict[str, Junction], list[str]]:
    """The junction of every light with links, from its first program; the lights left to
    their own program (it has no green phase to choose: netgenerate's corners)."""
    junctions: dict[str, Junction] = {}
    left: list[str] = []
    programs: dict[str, ET.Element] = {}
    for tl in root.iter("tlLogic"):
        programs.setdefault(tl.get("id", ""), tl)
    for tl_id, logic in programs.items():
        links = links_by_tl.get(tl_id)
        if not links:
            continue
        program = tuple(
            (p.get("state", ""), float(p.get("duration", "0"))) for p in logic.iter("phase")
        )
        try:
            junctions[tl_id] = derive_junction(tl_id, program, links, lanes)
        except NoGreenPhase:
            left.append(tl_id)
    return junctions, left


def _parse(path: Path) -> ET.Element:
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise NetworkError(f"network file not found: {path}") from None
    except (ET.ParseError, IsADirectoryError, PermissionError) as exc:
        raise NetworkError(f"network file {path} is not readable SUMO XML: {exc}") from None
    if root.tag != "net":
        raise NetworkError(f"{path} is not a SUMO network (root element <{root.tag}>, need <net>)")
    return root


def load_network(path: str | Path, name: str | None = None) -> NetworkModel:
    """``name``: the network's name (default: the file's name without .net.xml)."""
    path = Path(path)
    root = _parse(path)
    roads = _read_roads(root)
    found = _read_connections(root, roads.car_lanes)
    junctions, left = _read_lights(root, found.links_by_tl, roads.lanes)
    if left:
        _say_left(str(path), tuple(left))
    if not junctions:
        raise NetworkError(
            f"{path} has no signalised junction (no <tlLogic> controlling car lanes); "
            "LA-Light needs a network with traffic lights"
        )
    return NetworkModel(
        path,
        junctions,
        roads.lanes,
        roads.edge_lanes,
        roads.edge_from,
        roads.edge_to,
        {j.get("id", ""): j.get("type", "") for j in root.iter("junction")},
        {lane: tuple(p) for lane, p in found.predecessors.items()},
        name or path.name.removesuffix(".xml").removesuffix(".net"),
        {tl: found.links_by_tl[tl] for tl in junctions},
        edge_successors={e: frozenset(to) for e, to in found.successors.items()},
        left_to_program=tuple(left),
    )


@functools.cache
def _say_left(path: str, lights: tuple[str, ...]) -> None:
    """Once per network file and process: which lights no controller drives."""
    log.warning(
        "%s: %d light(s) left to their own program, whose programs have no green phase to "
        "choose: %s",
        path,
        len(lights),
        ", ".join(lights),
    )
