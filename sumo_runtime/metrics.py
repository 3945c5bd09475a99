"""Trip metrics from SUMO's tripinfo output, unfinished and undeparted trips included.

Travel time of a trip = its time on the network + its insertion delay (a vehicle that
could not enter because the approach is jammed is waiting too). Waiting time = time at
speed < 0.1 m/s (SUMO's waitingTime) + insertion delay. Trips still running at the
horizon count with the time they had spent so far, so a gridlock shows as a large ATT
and a large unfinished count rather than disappearing.

``delay`` is RESCO's figure (Ault & Sharon, NeurIPS 2021), for comparing with its published
tables: per finished trip its timeLoss + departDelay, plus every vehicle that never departed
at its whole wait (horizon - wanted departure); trips still under way are left out.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable, Collection, Mapping
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from .demand import EMERGENCY_TYPE, INCIDENT_TYPE

STUCK_AFTER = 300.0  # s standing still at once after which a vehicle counts as stuck
DEADLOCK_SHARE = 0.5  # stuck vehicles' stops this share of all waiting: the run is deadlocked


@dataclass(frozen=True)
class TripRecord:
    id: str
    vtype: str
    travel_time: float
    waiting_time: float
    finished: bool
    time_loss: float = 0.0  # SUMO's timeLoss: time lost against driving at desired speed
    depart_delay: float = 0.0
    departed: bool = True


def _about(default: object, text: str) -> Any:
    """A field with the description clients see (get_metrics' schema)."""
    return field(default=default, metadata={"about": text})


@dataclass(frozen=True)
class Metrics:
    """The one definition of a run's metrics: the summary, get_metrics' reply and the sweep's
    results.csv columns are made from these fields."""

    att: float
    awt: float
    aett: float
    aewt: float
    vehicles: int
    emergency_vehicles: int
    finished: int
    unfinished: int
    # vehicles that stood still STUCK_AFTER s or more at once: a deadlock, not a slow signal
    stuck_vehicles: int = _about(0, "vehicles that stood still >= 300 s at once")
    stuck_emergency: int = 0
    longest_stop: float = 0.0  # s, the longest time any vehicle stood still at once
    # share of all waiting time spent by stuck vehicles in such stops
    stuck_share: float = _about(0.0, "share of all waiting spent in those stops")
    # the lights with the most stuck vehicles on their approaches or inside them, most first
    stuck_at: tuple[tuple[str, int], ...] = _about(
        (), "the (at most 3) lights with the most stuck vehicles: [light, count]"
    )
    # None in a record from before it existed (a resumed sweep's old run): no measurement
    delay: float | None = _about(
        None,
        "RESCO's mean delay (s): finished trips' time loss and departure delay, "
        "never-departed vehicles' wait",
    )

    @property
    def deadlocked(self) -> bool:
        """The metrics measure a gridlock more than the signal control."""
        return self.stuck_share >= DEADLOCK_SHARE

    def as_dict(self) -> dict[str, float | int | list]:
        """The metrics as JSON values (``stuck_at`` as [light, count] lists)."""
        return asdict(self) | {"stuck_at": [[light, n] for light, n in self.stuck_at]}

    @classmethod
    def from_dict(
        cls,
        data: Mapping[str, object],
        number: Callable[[Mapping[str, object], str], float] = lambda data, name: data[name],
    ) -> Metrics:
        """The metrics of an ``as_dict`` record; ``number`` reads (and may check) each numeric
        field. ``stuck_at`` is absent from records before 2026-12-17, ``delay`` from those
        before 2026-12-22 (read as None)."""
        numbers = {
            f.name: number(data, f.name)
            for f in fields(cls)
            if f.name != "stuck_at" and (f.name != "delay" or data.get("delay") is not None)
        }
        places = tuple((str(light), int(n)) for light, n in (data.get("stuck_at") or []))
        return cls(**numbers, stuck_at=places)


def average(total: float, count: int) -> float:
    """Mean from a sum and a count, 0 for no trips, rounded as every metric is."""
    return round(total / count, 3) if count else 0.0


def _mean(values: list[float]) -> float:
    return average(sum(values), len(values))


def compute_metrics(trips: list[TripRecord], emergency: Collection[str] = ()) -> Metrics:
    """``emergency``: ids of emergency vehicles besides those of the emergency vType (a
    network's own vehicle that never departed keeps its own type in tripinfo)."""
    trips = [t for t in trips if t.vtype != INCIDENT_TYPE]
    emv = [t for t in trips if t.vtype == EMERGENCY_TYPE or t.id in emergency]
    return Metrics(
        att=_mean([t.travel_time for t in trips]),
        awt=_mean([t.waiting_time for t in trips]),
        aett=_mean([t.travel_time for t in emv]),
        aewt=_mean([t.waiting_time for t in emv]),
        vehicles=len(trips),
        emergency_vehicles=len(emv),
        finished=sum(t.finished for t in trips),
        unfinished=sum(not t.finished for t in trips),
        delay=resco_delay(trips),
    )


def resco_delay(trips: list[TripRecord]) -> float:
    """RESCO's mean delay: finished trips' timeLoss + departDelay and never-departed
    vehicles' whole wait, over those two groups (trips under way left out)."""
    counted = [t.time_loss + t.depart_delay for t in trips if t.finished]
    counted += [t.depart_delay for t in trips if not t.departed]
    return _mean(counted)


def read_tripinfo(path: Path) -> list[TripRecord]:
    records = []
    for _, el in ET.iterparse(path):
        if el.tag != "tripinfo":
            continue
        delay = max(0.0, float(el.get("departDelay", "0")))
        duration = max(0.0, float(el.get("duration", "0")))
        records.append(
            TripRecord(
                id=el.get("id", ""),
                vtype=el.get("vType", ""),
                travel_time=duration + delay,
                waiting_time=max(0.0, float(el.get("waitingTime", "0"))) + delay,
                finished=float(el.get("arrival", "-1")) >= 0,
                time_loss=max(0.0, float(el.get("timeLoss", "0"))),
                depart_delay=delay,
                departed=float(el.get("depart", "-1")) >= 0,
            )
        )
        el.clear()
    return records
