"""surge: demand surges. For 10-20 minutes the arrivals on one approach of a light grow 1.5
to 2 times (a match ending, a detour sending traffic this way): each vehicle that departs in
that time and whose route passes the approach brings ``factor - 1`` more on average, copies
of it (same route, same vType) departing with it. The copies arrive with their original, so
the approach's arrivals grow ``factor`` times, a travel time after the demand's own.

One surge per half hour of the horizon, at most one at a time, each at a light and approach
drawn from those the demand drives. The situation of that light lists it under ``events``,
with its movements' demand ``weight`` = the factor.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..demand import INCIDENT_TYPE
from ..network_model import Junction
from ..step_report import StepReport
from .kind import EventFact, EventKind, EventRuntime, PlanInputs, RunContext

SURGE_EVERY = 1800.0  # s of horizon per surge
SURGE_DURATION = (600.0, 1200.0)  # s, uniform
SURGE_FACTOR = (1.5, 2.0)  # arrivals times normal, uniform (to 0.05)


@dataclass(frozen=True)
class DemandSurge:
    id: str
    junction: str
    edge: str  # the approach whose arrivals grow
    movements: tuple[str, ...]  # the junction's movements from that approach
    start: float
    end: float
    factor: float
    draws: int  # the seed of its copies' draws: the same run copies the same vehicles

    def active(self, time: float) -> bool:
        return self.start <= time < self.end


class DemandSurges(EventKind):
    def plan(self, inputs: PlanInputs) -> list[DemandSurge]:
        rng = np.random.default_rng([inputs.seed, 5])
        network, horizon = inputs.network, inputs.horizon
        count = max(1, round(horizon / SURGE_EVERY))
        slot = horizon / count
        junctions = [j for j in sorted(network.junctions) if inputs.approaches(j)]
        surges = []
        for k in range(count if junctions else 0):
            duration = min(float(rng.uniform(*SURGE_DURATION)), slot)
            start = round(k * slot + float(rng.uniform(0, slot - duration)))
            junction = network.junctions[junctions[int(rng.integers(0, len(junctions)))]]
            approaches = inputs.approaches(junction.id)
            edge = approaches[int(rng.integers(0, len(approaches)))]
            factor = round(float(rng.uniform(*SURGE_FACTOR)) * 20) / 20
            surges.append(
                DemandSurge(
                    id=f"surge{k}",
                    junction=junction.id,
                    edge=edge,
                    movements=tuple(m.id for m in junction.movements if m.edge == edge),
                    start=float(start),
                    end=float(start + round(duration)),
                    factor=factor,
                    draws=int(rng.integers(0, 2**31)),
                )
            )
        return surges

    def runtime(self, events: Sequence[DemandSurge], context: RunContext) -> EventRuntime | None:
        return SurgeRuntime(events, context) if events else None

    def facts(
        self, events: Sequence[DemandSurge], junction: Junction, time: float
    ) -> list[EventFact]:
        return [
            EventFact(
                kind=self.name,
                text=f"demand surge on {s.edge}: arrivals x{s.factor:g} until t={s.end:g}",
                movements=s.movements,
                weight=s.factor,
            )
            for s in events
            if s.junction == junction.id and s.active(time)
        ]


class SurgeRuntime(EventRuntime):
    """Copies the vehicles that depart during a surge and pass its approach."""

    def __init__(self, surges: Sequence[DemandSurge], context: RunContext):
        self._surges = list(surges)
        self._sumo: Any = context.sumo
        self._emergency = context.emergency_ids
        self._rng = {s.id: np.random.default_rng(s.draws) for s in surges}
        self._copies = {s.id: 0 for s in surges}
        self._made: set[str] = set()  # the copies: never copied again
        self._told: set[tuple[str, str]] = set()

    def due(self, time: float, report: StepReport) -> None:
        for s in self._surges:
            for what, at in (("began", s.start), ("ended", s.end)):
                if at <= time and (s.id, what) not in self._told:
                    self._told.add((s.id, what))
                    report.notes.append((s.junction, f"demand surge {s.id} {what} on {s.edge}"))

    def after_step(self, time: float, departed: Sequence[str]) -> None:
        # the vehicles ``departed`` left in the second before ``time``
        active = [s for s in self._surges if s.active(time - 1)]
        if not active:
            return
        vehicle = self._sumo.vehicle
        for v in departed:
            if v in self._emergency or v in self._made:
                continue
            vtype = vehicle.getTypeID(v)
            if vtype == INCIDENT_TYPE:
                continue
            route = vehicle.getRoute(v)
            for s in active:
                if s.edge in route:
                    self._copy(s, v, vtype, route)

    def _copy(self, s: DemandSurge, v: str, vtype: str, route: Sequence[str]) -> None:
        extra = s.factor - 1.0
        rng = self._rng[s.id]
        count = int(extra) + int(rng.random() < extra - int(extra))
        for _ in range(count):
            n = self._copies[s.id]
            self._copies[s.id] += 1
            copy = f"{s.id}.{n}"
            self._made.add(copy)
            self._sumo.route.add(f"{copy}.route", list(route))
            self._sumo.vehicle.add(
                copy, f"{copy}.route", typeID=vtype, departLane="best", departSpeed="max"
            )


PROMPT = (
    'A demand surge ("surge" under events) multiplies arrivals on an approach for a while\n'
    "   (its weight): its queues keep growing while it lasts; serve them as they demand."
)
KIND = DemandSurges("surge", "demand surges", "demand_surges", 4, needs_driven=True, prompt=PROMPT)
