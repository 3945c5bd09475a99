"""rbi: roadblocks, one at a time, each a few stopped vehicles closing most lanes of an
approach at its stop line. The situation's own ``blocked`` field tells them."""

from __future__ import annotations

import contextlib
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..demand import INCIDENT_TYPE
from ..network_model import NetworkModel
from ..step_report import StepReport
from .kind import EventKind, EventRuntime, PlanInputs, RunContext

RBI_SHARE = 0.10  # roadblocks are active 10% of the simulated time in total
RBI_DURATION = (120.0, 300.0)


@dataclass(frozen=True)
class Incident:
    id: str
    junction: str
    edge: str
    lanes: tuple[str, ...]
    position: float  # metres from the lane start of the blocking vehicle's front (at the stop line)
    start: float
    end: float
    blocked_movements: tuple[str, ...]  # every lane of these is blocked: they cannot discharge
    affected_movements: tuple[str, ...]  # some lanes blocked

    def vehicles(self) -> list[str]:
        """The ids of its blocking vehicles, one per closed lane."""
        return [f"{self.id}_{lane.rsplit('_', 1)[1]}" for lane in self.lanes]


def _durations(rng: np.random.Generator, budget: float) -> list[float]:
    """2-5 minutes each, the last cut to what the budget leaves (a rest under 30 s
    lengthens the one before instead)."""
    durations: list[float] = []
    while (rest := budget - sum(durations)) > 1e-9:
        if durations and rest < 30.0:
            durations[-1] += rest
            break
        durations.append(min(float(rng.uniform(*RBI_DURATION)), rest))
    return durations


class Roadblocks(EventKind):
    def plan(self, inputs: PlanInputs) -> list[Incident]:
        """Non-overlapping incidents, one at a time, covering 10% of the horizon. Approaches
        with several lanes are chosen when the junction has any, so that an accident never
        closes a whole approach."""
        network, horizon = inputs.network, inputs.horizon
        rng = np.random.default_rng([inputs.seed, 2])
        durations = _durations(rng, RBI_SHARE * horizon)
        slot = horizon / max(1, len(durations))
        junctions = [j for j in sorted(network.junctions) if inputs.approaches(j)]
        incidents = []
        for k, dur in enumerate(durations):
            if not junctions:
                break
            start = round(k * slot + float(rng.uniform(0, max(0.0, slot - dur))))
            junction = network.junctions[junctions[int(rng.integers(0, len(junctions)))]]
            approaches = inputs.approaches(junction.id)
            # lanes with signalised links only: a sidewalk or a tram lane is no lane to keep open
            car_lanes = {
                e: [lane for lane in network.edge_lanes[e] if lane in junction.incoming_lanes]
                for e in approaches
            }
            edges = [e for e in approaches if len(car_lanes[e]) > 1] or approaches
            edge = edges[int(rng.integers(0, len(edges)))]
            lanes = car_lanes[edge]
            # an accident closes most of the approach: at least half its lanes, never all
            count = int(rng.integers((len(lanes) + 1) // 2, max(1, len(lanes) - 1) + 1))
            picked = sorted(rng.choice(len(lanes), size=count, replace=False).tolist())
            blocked = tuple(lanes[i] for i in picked)
            length = min(network.lanes[lane].length for lane in blocked)
            movements = [m for m in junction.movements if m.edge == edge]
            incidents.append(
                Incident(
                    id=f"rbi{k}",
                    junction=junction.id,
                    edge=edge,
                    lanes=blocked,
                    position=round(max(length - 1.0, length * 0.5), 2),
                    start=float(start),
                    end=float(start + round(dur)),
                    blocked_movements=tuple(
                        m.id for m in movements if set(m.lanes) <= set(blocked)
                    ),
                    affected_movements=tuple(
                        m.id for m in movements if set(m.lanes) & set(blocked)
                    ),
                )
            )
        return incidents

    def runtime(self, events: Sequence[Incident], context: RunContext) -> EventRuntime | None:
        return RoadblockRuntime(events, context.sumo) if events else None


class RoadblockRuntime(EventRuntime):
    """Puts each incident's stopped vehicles on the road when it starts, removes them when
    it ends."""

    def __init__(self, incidents: Sequence[Incident], sumo: object):
        self._sumo = sumo
        self._pending = sorted(incidents, key=lambda i: i.start)
        self._next = 0
        self._running: list[Incident] = []

    def due(self, time: float, report: StepReport) -> None:
        while self._next < len(self._pending) and self._pending[self._next].start <= time:
            inc = self._pending[self._next]
            self._next += 1
            self._start(inc)
            self._running.append(inc)
            report.started_incidents.append(inc.id)
        for inc in [i for i in self._running if i.end <= time]:
            self._running.remove(inc)
            for vid in inc.vehicles():
                # a blocker still waiting for insertion is gone already or removed from the queue
                with contextlib.suppress(self._sumo.TraCIException):
                    self._sumo.vehicle.remove(vid)
            report.ended_incidents.append(inc.id)

    def _start(self, inc: Incident) -> None:
        vehicle = self._sumo.vehicle
        route = f"route_{inc.id}"
        self._sumo.route.add(route, [inc.edge])
        for vid, lane in zip(inc.vehicles(), inc.lanes, strict=True):
            index = int(lane.rsplit("_", 1)[1])
            vehicle.add(
                vid,
                route,
                typeID=INCIDENT_TYPE,
                depart="now",
                departLane=str(index),
                departPos=f"{inc.position:.2f}",
                departSpeed="0",
            )
            vehicle.setLaneChangeMode(vid, 0)
            vehicle.setStop(
                vid, inc.edge, pos=inc.position, laneIndex=index, duration=inc.end - inc.start + 5
            )


KIND = Roadblocks("rbi", "roadblocks", "incidents", order=2, needs_driven=True)


def roadblocks(
    network: NetworkModel, seed: int, horizon: float, driven: set[str] | None = None
) -> list[Incident]:
    return KIND.plan(PlanInputs(network, seed, horizon, (), driven))
