"""Seeded event schedules (emergency vehicles, roadblocks, sensor outages).

Computed before a run from the network, the seed and the horizon only, so every
controller meets exactly the same events under the same seed. Pure: no SUMO calls.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .demand import Trip
from .network_model import NetworkModel

EVENT_KINDS = ("emv", "rbi", "so")
SCENARIOS_HELP = "normal, emv, rbi, so, or a combination joined by '+' such as emv+so"
RBI_SHARE = 0.10  # roadblocks are active 10% of the simulated time in total
RBI_DURATION = (120.0, 300.0)
SO_PROBABILITY = 0.10  # stationary probability that an approach's detectors are down
SO_OUTAGE = (15.0, 90.0)  # outage durations, uniform (s)
SO_UP_SHAPE = 4.0  # gamma shape of the working spells: less bursty than exponential


def parse_scenario(text: str) -> frozenset[str]:
    parts = [p.strip() for p in text.lower().split("+") if p.strip()]
    if not parts:
        raise ValueError(f"empty scenario; valid: {SCENARIOS_HELP}")
    kinds = set()
    for p in parts:
        if p == "normal":
            continue
        if p not in EVENT_KINDS:
            raise ValueError(f"unknown scenario part {p!r}; valid: {SCENARIOS_HELP}")
        kinds.add(p)
    return frozenset(kinds)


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


@dataclass(frozen=True)
class SensorOutage:
    junction: str
    edge: str  # the approach whose detectors fail
    start: float
    end: float


@dataclass
class EventSchedule:
    scenario: str
    seed: int
    horizon: float
    emergency_vehicles: list[Trip] = field(default_factory=list)
    incidents: list[Incident] = field(default_factory=list)
    outages: list[SensorOutage] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._outages_by_edge: dict[str, list[SensorOutage]] = {}
        for o in self.outages:
            self._outages_by_edge.setdefault(o.edge, []).append(o)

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

    def to_json(self) -> dict:
        return {
            "scenario": self.scenario,
            "seed": self.seed,
            "horizon": self.horizon,
            # those of the run: the bundled demand is an hour's whatever the horizon
            "emergency_vehicles": [
                asdict(t) for t in self.emergency_vehicles if t.depart < self.horizon
            ],
            "incidents": [asdict(i) for i in self.incidents],
            "sensor_outages": [asdict(o) for o in self.outages],
        }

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
    """``driven``: edges the demand uses (None: all); roadblocks and sensor outages are only
    placed on approaches that traffic drives in the run."""
    kinds = parse_scenario(scenario)
    schedule = EventSchedule(
        scenario=scenario,
        seed=seed,
        horizon=horizon,
        emergency_vehicles=list(emergency or []) if "emv" in kinds else [],
        incidents=roadblocks(network, seed, horizon, driven) if "rbi" in kinds else [],
        outages=sensor_outages(network, seed, horizon, driven) if "so" in kinds else [],
    )
    return schedule


def _approaches(network: NetworkModel, jid: str, driven: set[str] | None) -> list[str]:
    edges = network.junctions[jid].incoming_edges
    return [e for e in edges if driven is None or e in driven]


def roadblocks(
    network: NetworkModel, seed: int, horizon: float, driven: set[str] | None = None
) -> list[Incident]:
    """Non-overlapping incidents, one at a time, covering 10% of the horizon.

    Each lasts 2-5 minutes except the last, which is cut to what the budget leaves (a rest
    under 30 s lengthens the one before instead). Approaches with several lanes are chosen
    when the junction has any, so that an accident never closes a whole approach.
    """
    rng = np.random.default_rng([seed, 2])
    budget = RBI_SHARE * horizon
    durations: list[float] = []
    while (rest := budget - sum(durations)) > 1e-9:
        if durations and rest < 30.0:
            durations[-1] += rest
            break
        durations.append(min(float(rng.uniform(*RBI_DURATION)), rest))
    slot = horizon / max(1, len(durations))
    junctions = [j for j in sorted(network.junctions) if _approaches(network, j, driven)]
    incidents = []
    for k, dur in enumerate(durations):
        if not junctions:
            break
        start = round(k * slot + float(rng.uniform(0, max(0.0, slot - dur))))
        junction = network.junctions[junctions[int(rng.integers(0, len(junctions)))]]
        approaches = _approaches(network, junction.id, driven)
        # lanes with signalised links only: a sidewalk or a tram lane is no lane to keep open
        car_lanes = {
            e: [lane for lane in network.edge_lanes[e] if lane in junction.incoming_lanes]
            for e in approaches
        }
        edges = [e for e in approaches if len(car_lanes[e]) > 1] or approaches
        edge = edges[int(rng.integers(0, len(edges)))]
        lanes = car_lanes[edge]
        # an accident closes most of the approach: at least half its lanes, never all of them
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
                blocked_movements=tuple(m.id for m in movements if set(m.lanes) <= set(blocked)),
                affected_movements=tuple(m.id for m in movements if set(m.lanes) & set(blocked)),
            )
        )
    return incidents


def sensor_outages(
    network: NetworkModel, seed: int, horizon: float, driven: set[str] | None = None
) -> list[SensorOutage]:
    """A two-state (working / failed) process per approach with stationary P(failed) = 0.1."""
    rng = np.random.default_rng([seed, 3])
    mean_down = sum(SO_OUTAGE) / 2
    mean_up = mean_down * (1 - SO_PROBABILITY) / SO_PROBABILITY
    outages = []
    for jid in sorted(network.junctions):
        for edge in _approaches(network, jid, driven):
            failed = rng.random() < SO_PROBABILITY
            # start inside a spell: a uniform fraction of a spell is the stationary residual
            t = rng.uniform(*SO_OUTAGE) if failed else rng.gamma(SO_UP_SHAPE, mean_up / SO_UP_SHAPE)
            t *= rng.random()
            if failed:
                outages.append(SensorOutage(jid, edge, 0.0, float(round(t))))
            while t < horizon:
                if failed:
                    t += rng.gamma(SO_UP_SHAPE, mean_up / SO_UP_SHAPE)
                else:
                    d = rng.uniform(*SO_OUTAGE)
                    outages.append(SensorOutage(jid, edge, float(round(t)), float(round(t + d))))
                    t += d
                failed = not failed
    return [o for o in outages if o.end > o.start and o.start < horizon]
