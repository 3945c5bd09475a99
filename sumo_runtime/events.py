"""Seeded event schedules: the events of every kind in ``event_kinds`` that a scenario names.

Computed before a run from the network, the seed and the horizon only, so every
controller meets exactly the same events under the same seed. Pure: no SUMO calls.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .demand import Trip
from .errors import InputError
from .event_kinds import KINDS, EventFact, EventKind, PlanInputs
from .event_kinds.roadblocks import RBI_SHARE, Incident, roadblocks
from .event_kinds.sensor_outages import SensorOutage, sensor_outages
from .network_model import Junction, NetworkModel

__all__ = [
    "EVENT_KINDS",
    "RBI_SHARE",
    "SCENARIOS_HELP",
    "EventSchedule",
    "Incident",
    "SensorOutage",
    "build_schedule",
    "parse_scenario",
    "roadblocks",
    "sensor_outages",
]

EVENT_KINDS = tuple(KINDS)
SCENARIOS_HELP = (
    f"normal, {', '.join(EVENT_KINDS)} ("
    + "; ".join(f"{k.name}: {k.title}" for k in KINDS.values())
    + "), or a combination joined by '+' such as emv+so"
)


def parse_scenario(text: str) -> frozenset[str]:
    parts = [p.strip() for p in text.lower().split("+") if p.strip()]
    if not parts:
        raise InputError(f"empty scenario; valid: {SCENARIOS_HELP}")
    kinds = set()
    for p in parts:
        if p == "normal":
            continue
        if p not in KINDS:
            raise InputError(f"unknown scenario part {p!r}; valid: {SCENARIOS_HELP}")
        kinds.add(p)
    return frozenset(kinds)


def needs_driven_edges(scenario: str) -> bool:
    """Whether the scenario places events on the approaches the demand drives."""
    return any(KINDS[k].needs_driven for k in parse_scenario(scenario))


@dataclass
class EventSchedule:
    scenario: str
    seed: int
    horizon: float
    # every registered kind's events, by kind name (empty lists for kinds not in the scenario)
    planned: dict[str, list[Any]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name in KINDS:
            self.planned.setdefault(name, [])
        self._outages_by_edge: dict[str, list[SensorOutage]] = {}
        for o in self.outages:
            self._outages_by_edge.setdefault(o.edge, []).append(o)

    def kinds(self) -> list[tuple[EventKind, list[Any]]]:
        """The kinds with events in this run, in their order."""
        return [(k, self.planned[k.name]) for k in KINDS.values() if self.planned[k.name]]

    @property
    def emergency_vehicles(self) -> list[Trip]:
        return self.planned["emv"]

    @property
    def incidents(self) -> list[Incident]:
        return self.planned["rbi"]

    @property
    def outages(self) -> list[SensorOutage]:
        return self.planned["so"]

    def sensor_failed(self, edge: str, time: float) -> bool:
        return any(o.start <= time < o.end for o in self._outages_by_edge.get(edge, ()))

    def active_incidents(self, time: float) -> list[Incident]:
        return [i for i in self.incidents if i.start <= time < i.end]

    def closed_lanes(self, time: float) -> set[str]:
        """The lanes the incidents active at ``time`` close."""
        return {lane for i in self.active_incidents(time) for lane in i.lanes}

    def outage_share(self, approaches: int) -> float:
        """Fraction of approach-time with failed detectors."""
        total = sum(min(o.end, self.horizon) - o.start for o in self.outages)
        return total / (approaches * self.horizon) if approaches and self.horizon else 0.0

    def facts(self, junction: Junction, time: float) -> list[EventFact]:
        """What the kinds without a situation field of their own say about ``junction``."""
        return [f for k, events in self.kinds() for f in k.facts(events, junction, time)]

    def to_json(self) -> dict:
        out: dict[str, Any] = {"scenario": self.scenario, "seed": self.seed}
        out["horizon"] = self.horizon
        for kind in KINDS.values():
            out[kind.json_key] = kind.to_json(self.planned[kind.name], self.horizon)
        return out

    def write(self, path: Path) -> None:
        path.write_text(json.dumps(self.to_json(), indent=1))


def build_schedule(
    network: NetworkModel,
    scenario: str,
    seed: int,
    horizon: float,
    emergency: list[Trip] | None = None,
    driven: set[str] | None = None,
) -> EventSchedule:
    """``driven``: edges the demand uses (None: all); roadblocks, sensor outages and the
    other kinds placed on approaches only go where traffic drives in the run."""
    inputs = PlanInputs(network, seed, horizon, list(emergency or []), driven)
    planned = {name: KINDS[name].plan(inputs) for name in sorted(parse_scenario(scenario))}
    return EventSchedule(scenario=scenario, seed=seed, horizon=horizon, planned=planned)
