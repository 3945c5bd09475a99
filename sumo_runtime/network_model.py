"""A network's structure, for any network with traffic lights: its lights (junctions with
movements and phases), lanes and edges, and what follows from them (fringes, short links
between lights). Pure data, no simulation; ``network_file`` reads it from a .net.xml and
``junction_phases`` derives each light's movements and phases from its program.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .errors import InputError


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
