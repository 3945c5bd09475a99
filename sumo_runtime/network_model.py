"""Junction structure derived from a SUMO network file, for any network with traffic lights.

Pure parsing (ElementTree), no simulation: a movement is an incoming edge plus the
direction of its connections (``E1-s``), a phase is a green state of the junction's own
signal program. Links that are green in every state of the program (typically permissive
right turns) are kept as permissive movements and do not define phases.
"""

from __future__ import annotations

import functools
import logging
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .errors import InputError

log = logging.getLogger("lalight.network")

DIRECTION_NAMES = {"s": "s", "l": "l", "L": "l", "r": "r", "R": "r", "t": "t"}
GREEN = "Gg"


class NetworkError(InputError):
    """The network file cannot be used (unreadable, malformed, no traffic lights)."""


class NoGreenPhase(NetworkError):
    """A light's program has no green phase to choose: it is left to its program."""


@dataclass(frozen=True)
class Link:
    index: int
    from_lane: str
    to_lane: str
    direction: str


@dataclass(frozen=True)
class Movement:
    id: str  # "<incoming edge>-<direction>", e.g. "E1-s"
    edge: str
    direction: str
    lanes: tuple[str, ...]
    out_lanes: tuple[str, ...]
    out_edges: tuple[str, ...]
    links: tuple[int, ...]


@dataclass(frozen=True)
class Phase:
    index: int  # 0-based; shown to LLMs as P<index+1>
    state: str
    duration: float  # green time in the network's own program
    movements: tuple[str, ...]  # movements given green (permissive ones excluded)
    # movements with only some of their lanes green here, which this phase does not serve
    partly: tuple[str, ...] = ()
    # movements it gives only a give-way green (SUMO's lowercase g): they yield to a
    # conflicting flow, a permitted left turn against oncoming traffic
    yielding: tuple[str, ...] = ()

    @property
    def label(self) -> str:
        return f"P{self.index + 1}"


def serving_phases(
    movement: str | None, phases: Sequence[Phase], standing: bool = False
) -> list[Phase]:
    """The phases that give ``movement`` green; for a vehicle standing, only those where it
    has right of way when there are any: on a give-way green it waits for a gap in the
    conflicting flow. A moving one keeps any of them (a switch to a turn-only phase would
    stop the rest of its approach). Measured under ``emv``, seeds 1-3, max_pressure+emergency:
    ingolstadt21 AEWT 14.5 -> 10.0 s (at gneJ257 a standing emergency vehicle's give-way left
    waited for the oncoming stream), cologne1 4.7 -> 3.9 s; right of way for moving ones too
    cost cologne1 4.5% ATT, and asking first for it from a red 21.3 s on ingolstadt21."""
    movements, yielding = [p.movements for p in phases], [p.yielding for p in phases]
    return [phases[i] for i in serving_indices(movement, movements, yielding, standing)]


def serving_indices(
    movement: str | None,
    movements: Sequence[tuple[str, ...]],
    yielding: Sequence[tuple[str, ...]],
    standing: bool = False,
) -> list[int]:
    """``serving_phases`` on plain per-phase tuples (an observation's), as phase indices."""
    own = [i for i, ms in enumerate(movements) if movement in ms]
    if not standing or not yielding:
        return own
    return [i for i in own if movement not in yielding[i]] or own


@dataclass(frozen=True)
class Junction:
    id: str  # the traffic-light id, which is what phases are set on
    movements: tuple[Movement, ...]
    phases: tuple[Phase, ...]
    permissive: tuple[str, ...]  # movements green in every program state

    @property
    def incoming_edges(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(m.edge for m in self.movements))

    @property
    def incoming_lanes(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(lane for m in self.movements for lane in m.lanes))

    def movement(self, movement_id: str) -> Movement:
        for m in self.movements:
            if m.id == movement_id:
                return m
        raise KeyError(movement_id)


@dataclass(frozen=True)
class LaneInfo:
    id: str
    edge: str
    index: int
    length: float
    speed: float
    shape: tuple[tuple[float, float], ...] = ()  # the lane's centre line, start to end (m)


@dataclass
class NetworkModel:
    path: Path
    junctions: dict[str, Junction]
    lanes: dict[str, LaneInfo]
    edge_lanes: dict[str, tuple[str, ...]]
    edge_from: dict[str, str]  # edge -> from node
    edge_to: dict[str, str]
    node_types: dict[str, str] = field(default_factory=dict)
    # car lane -> car lanes feeding it through a node without a signal (the approach upstream)
    lane_predecessors: dict[str, tuple[str, ...]] = field(default_factory=dict)
    name: str = ""  # a bundled network's name, else its configuration file's stem
    # per light, its signal links by index (what a phase set is derived over)
    signal_links: dict[str, dict[int, list[Link]]] = field(default_factory=dict)
    # per light, signal index -> the indices it conflicts with, when the phases were generated
    # from the conflict matrix (--phases pairs): the interlock checks every green against it
    conflicts: dict[str, dict[int, frozenset[int]]] | None = None
    # edge -> the edges a connection leads to from it (for any vehicle class)
    edge_successors: dict[str, frozenset[str]] = field(default_factory=dict)
    # the timing and phase set it is run under when not the defaults ("resco", "pairs",
    # "resco+pairs"): what ``auto`` finds its calibration by
    regime: str = ""
    # lights whose program has no green phase to choose (all green, or all red): SUMO runs
    # their own program, and no controller, tool or interlock drives them
    left_to_program: tuple[str, ...] = ()

    @property
    def phase_set(self) -> str:
        """ "pairs" when the phases were generated from the conflict matrix, else "program"."""
        return "program" if self.conflicts is None else "pairs"

    def fringe_origins(self) -> list[str]:
        """Edges entering the network from a node that is not a junction of its interior."""
        return [e for e, n in self.edge_from.items() if self._is_fringe(n)]

    def fringe_destinations(self) -> list[str]:
        return [e for e, n in self.edge_to.items() if self._is_fringe(n)]

    def edge_length(self, edge: str) -> float:
        return max(self.lanes[lane].length for lane in self.edge_lanes[edge])

    def links_from_lights(self, within: float) -> dict[str, dict[str, str]]:
        """Per light, its incoming edges that leave another light directly and are at most
        ``within`` metres long: light -> {edge: the light it leaves}. A queue on such a link
        soon reaches back into the light it leaves, which cannot clear it: only the light it
        leads to can."""
        leaves = {
            out: j.id for j in self.junctions.values() for m in j.movements for out in m.out_edges
        }
        return {
            jid: {
                e: leaves[e]
                for e in j.incoming_edges
                if e in leaves and leaves[e] != jid and self.edge_length(e) <= within
            }
            for jid, j in self.junctions.items()
        }

    def lights_fed(self, within: float) -> dict[str, dict[str, tuple[str, ...]]]:
        """Per light, per movement, the lights its vehicles reach next: over its exit edge,
        and on through unsignalised junctions for at most ``within`` metres."""
        incoming = {e: jid for jid, j in self.junctions.items() for e in j.incoming_edges}
        successors: dict[str, set[str]] = {}  # edge -> edges after it at unsignalised nodes
        for lane, before in self.lane_predecessors.items():
            for b in before:
                successors.setdefault(self.lanes[b].edge, set()).add(self.lanes[lane].edge)

        def reached(edge: str) -> set[str]:
            found: set[str] = set()
            frontier, seen = [(edge, 0.0)], {edge}
            while frontier:
                e, gone = frontier.pop()
                if e in incoming:
                    found.add(incoming[e])
                    continue
                gone += self.edge_length(e)
                for nxt in successors.get(e, ()):
                    if nxt not in seen and gone <= within:
                        seen.add(nxt)
                        frontier.append((nxt, gone))
            return found

        return {
            jid: {
                m.id: tuple(sorted({x for out in m.out_edges for x in reached(out)}))
                for m in j.movements
            }
            for jid, j in self.junctions.items()
        }

    def _is_fringe(self, node: str) -> bool:
        incident = sum(1 for n in self.edge_from.values() if n == node)
        incident += sum(1 for n in self.edge_to.values() if n == node)
        return self.node_types.get(node) != "traffic_light" and incident <= 2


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


def load_network(path: str | Path, name: str | None = None) -> NetworkModel:
    """``name``: the network's name (default: the file's name without .net.xml)."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except FileNotFoundError:
        raise NetworkError(f"network file not found: {path}") from None
    except (ET.ParseError, IsADirectoryError, PermissionError) as exc:
        raise NetworkError(f"network file {path} is not readable SUMO XML: {exc}") from None
    if root.tag != "net":
        raise NetworkError(f"{path} is not a SUMO network (root element <{root.tag}>, need <net>)")

    lanes: dict[str, LaneInfo] = {}
    edge_lanes: dict[str, tuple[str, ...]] = {}
    edge_from: dict[str, str] = {}
    edge_to: dict[str, str] = {}
    car_lanes: set[str] = set()
    for edge in root.iter("edge"):
        if edge.get("function") == "internal":
            continue
        eid = edge.get("id", "")
        edge_from[eid] = edge.get("from", "")
        edge_to[eid] = edge.get("to", "")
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
            lanes[info.id] = info
            ids.append(info.id)
            if _allows_cars(lane):
                car_lanes.add(info.id)
        edge_lanes[eid] = tuple(ids)
    node_types = {j.get("id", ""): j.get("type", "") for j in root.iter("junction")}

    # one signal index may drive several connections (RESCO's ingolstadt21 has lights whose
    # four connections from one approach all share index 0), so keep every one of them
    links_by_tl: dict[str, dict[int, list[Link]]] = {}
    predecessors: dict[str, list[str]] = {}
    successors: dict[str, set[str]] = {}
    for c in root.iter("connection"):
        tl = c.get("tl")
        frm = c.get("from", "")
        if frm.startswith(":"):
            continue
        successors.setdefault(frm, set()).add(c.get("to", ""))
        from_lane = f"{frm}_{c.get('fromLane')}"
        if from_lane not in car_lanes:
            continue
        if tl is None:
            to_lane = f"{c.get('to')}_{c.get('toLane')}"
            if to_lane in car_lanes and from_lane not in predecessors.get(to_lane, ()):
                predecessors.setdefault(to_lane, []).append(from_lane)
            continue
        if c.get("linkIndex") is None:
            continue
        direction = DIRECTION_NAMES.get(c.get("dir", "s"), "s")
        index = int(c.get("linkIndex", "-1"))
        if index >= 0:
            to_lane = f"{c.get('to')}_{c.get('toLane')}"
            link = Link(index, from_lane, to_lane, direction)
            links_by_tl.setdefault(tl, {}).setdefault(index, []).append(link)

    junctions: dict[str, Junction] = {}
    left: list[str] = []  # lights left to their own program
    programs: dict[str, ET.Element] = {}
    for tl in root.iter("tlLogic"):
        programs.setdefault(tl.get("id", ""), tl)  # the first program of each light is used
    for tl_id, logic in programs.items():
        links = links_by_tl.get(tl_id)
        if not links:
            continue
        program = tuple(
            (p.get("state", ""), float(p.get("duration", "0"))) for p in logic.iter("phase")
        )
        try:
            junctions[tl_id] = derive_junction(tl_id, program, links, lanes)
        except NoGreenPhase:  # nothing to choose there (netgenerate's corners): SUMO runs it
            left.append(tl_id)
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
        lanes,
        edge_lanes,
        edge_from,
        edge_to,
        node_types,
        {lane: tuple(p) for lane, p in predecessors.items()},
        name or path.name.removesuffix(".xml").removesuffix(".net"),
        {tl: links_by_tl[tl] for tl in junctions},
        edge_successors={e: frozenset(to) for e, to in successors.items()},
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


def derive_junction(
    tl_id: str,
    program: tuple[tuple[str, float], ...],
    links: dict[int, list[Link]],
    lanes: dict[str, LaneInfo],
) -> Junction:
    """The junction of light ``tl_id`` under ``program``: its (state, duration) phases."""
    num_links = max(len(s) for s, _ in program) if program else 0
    if not program or num_links <= max(links):
        raise NetworkError(f"traffic light {tl_id}: program states are shorter than its links")

    grouped: dict[tuple[str, str], list[Link]] = {}
    for link in sorted((x for group in links.values() for x in group), key=lambda x: x.index):
        edge = lanes[link.from_lane].edge
        grouped.setdefault((edge, link.direction), []).append(link)
    movements = []
    for (edge, direction), group in grouped.items():
        movements.append(
            Movement(
                id=f"{edge}-{direction}",
                edge=edge,
                direction=direction,
                lanes=tuple(sorted({x.from_lane for x in group}, key=lambda s: lanes[s].index)),
                out_lanes=tuple(dict.fromkeys(x.to_lane for x in group)),
                out_edges=tuple(dict.fromkeys(lanes[x.to_lane].edge for x in group)),
                links=tuple(dict.fromkeys(x.index for x in group)),
            )
        )

    def green_links(state: str) -> set[int]:
        return {i for i in links if state[i] in GREEN}

    always = set.intersection(*(green_links(s) for s, _ in program))
    permissive = tuple(m.id for m in movements if set(m.links) <= always)
    greens = [
        (state, duration)
        for state, duration in program
        if not any(ch in "yYu" for ch in state) and green_links(state) - always
    ]
    # a phase serves a movement when it greens all of the movement's links; one that greens
    # only some of its lanes would be credited with the whole queue and starve the others
    # (ingolstadt21: lane 3 of 104012170 stood red for the whole hour under MaxPressure).
    # A movement that no phase greens whole is served wherever any of its links is green.
    whole = {
        m.id for m in movements if any(set(m.links) - always <= green_links(s) for s, _ in greens)
    }
    phases: list[Phase] = []
    seen: set[str] = set()
    for state, duration in greens:
        if state in seen:
            continue
        seen.add(state)
        served = green_links(state) - always
        lit = [m for m in movements if m.id not in permissive and set(m.links) & served]
        given = [m for m in lit if m.id not in whole or set(m.links) - always <= served]
        partly = [m for m in lit if m not in given]
        yielding = [m for m in given if all(state[i] == "g" for i in set(m.links) - always)]
        phases.append(
            Phase(
                index=len(phases),
                state=state,
                duration=duration,
                movements=tuple(m.id for m in given),
                partly=tuple(m.id for m in partly),
                yielding=tuple(m.id for m in yielding),
            )
        )
    if not phases:
        raise NoGreenPhase(f"traffic light {tl_id}: its program has no green phase")
    return Junction(tl_id, tuple(movements), tuple(phases), permissive)
