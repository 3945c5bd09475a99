"""Seeded, time-varying demand: per-minute Poisson counts with a peak inside the hour.

Pure: builds a list of trips from a demand spec and a seed. SUMO routes each trip
(origin edge to destination edge) itself when the vehicle departs.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

# Desired speed ~ N(10, sqrt(3)) m/s on 13.9 m/s roads, expressed as SUMO's speedFactor.
SPEED_LIMIT = 13.9
PASSENGER_SPEED_FACTOR = f"normc({10 / SPEED_LIMIT:.4f},{math.sqrt(3) / SPEED_LIMIT:.4f},0.2,2.0)"
EMERGENCY_SHARE = 0.01
# prefixed ids, so the types never clash with those of a user's own route files
CAR_TYPE = "lalight_car"
EMERGENCY_TYPE = "lalight_emergency"
INCIDENT_TYPE = "lalight_incident"


@dataclass(frozen=True)
class Trip:
    id: str
    depart: int
    origin: str
    destination: str
    vtype: str = CAR_TYPE
    converted_from: str = ""  # the vType of a network's own vehicle made an emergency vehicle


@dataclass(frozen=True)
class DemandSpec:
    """Demand of one network. ``rates`` are mean veh/h per origin edge over the hour."""

    rates: dict[str, float]
    destinations: dict[str, tuple[tuple[str, float], ...]]  # origin -> (destination, weight)
    duration: int = 3600
    peak_minute: float = 35.0
    peak_width: float = 9.0  # minutes
    peak_gain: float = 0.6  # the peak minute carries (1 + gain) times the off-peak rate
    scale: float = 1.0

    def profile(self) -> list[float]:
        """Per-minute multipliers, normalised so the hour's mean equals 1."""
        minutes = max(1, math.ceil(self.duration / 60))
        raw = [
            1.0
            + self.peak_gain * math.exp(-(((m + 0.5 - self.peak_minute) / self.peak_width) ** 2))
            for m in range(minutes)
        ]
        mean = sum(raw) / len(raw)
        return [r / mean for r in raw]


def _rng(seed: int, stream: int) -> np.random.Generator:
    # independent streams: adding emergency vehicles never changes the base demand
    return np.random.default_rng([seed, stream])


def generate_trips(spec: DemandSpec, seed: int) -> list[Trip]:
    rng = _rng(seed, 0)
    trips: list[Trip] = []
    profile = spec.profile()
    for origin in sorted(spec.rates):
        dests = spec.destinations[origin]
        names = [d for d, _ in dests]
        weights = np.array([w for _, w in dests], dtype=float)
        weights /= weights.sum()
        for minute, mult in enumerate(profile):
            lam = spec.rates[origin] * spec.scale * mult / 60.0
            start = minute * 60
            width = min(60, spec.duration - start)
            for _ in range(int(rng.poisson(lam * width / 60))):
                depart = start + int(rng.integers(0, width))
                dest = names[int(rng.choice(len(names), p=weights))]
                trips.append(Trip("", depart, origin, dest))
    trips.sort(key=lambda t: (t.depart, t.origin, t.destination))
    return [Trip(f"veh{i}", t.depart, t.origin, t.destination) for i, t in enumerate(trips)]


def emergency_trips(spec: DemandSpec, base_count: int, seed: int) -> list[Trip]:
    """Emergency vehicles making up 1% of all vehicles, random origin and destination."""
    rng = _rng(seed, 1)
    count = round(base_count * EMERGENCY_SHARE / (1 - EMERGENCY_SHARE))
    origins = sorted(o for o in spec.rates if spec.destinations.get(o))
    out = []
    for i in range(count):
        origin = origins[int(rng.integers(0, len(origins)))]
        dests = [d for d, w in spec.destinations[origin] if w > 0]
        dest = dests[int(rng.integers(0, len(dests)))]
        out.append(
            Trip(f"emv{i}", int(rng.integers(0, spec.duration)), origin, dest, EMERGENCY_TYPE)
        )
    out.sort(key=lambda t: t.depart)
    return out


def _vtypes() -> list[ET.Element]:
    car = ET.Element(
        "vType",
        id=CAR_TYPE,
        vClass="passenger",
        minGap="2.5",
        speedFactor=PASSENGER_SPEED_FACTOR,
        color="yellow",
    )
    # Emergency vehicles obey signals here (no blue-light device): the signal must serve them.
    emergency = ET.Element(
        "vType",
        id=EMERGENCY_TYPE,
        vClass="emergency",
        minGap="2.5",
        speedFactor="normc(1.0,0.05,0.8,1.2)",
        guiShape="emergency",
        color="red",
    )
    incident = ET.Element(
        "vType", id=INCIDENT_TYPE, vClass="passenger", length="5", color="magenta"
    )
    return [car, emergency, incident]


def write_routes(
    path: Path, trips: Sequence[Trip], defined: Mapping[str, Mapping[str, str]] | None = None
) -> None:
    """``defined``: the vTypes the other route files of the run define (id -> attributes).
    One of lalight's own defined there identically (a demand.rou.xml fed back as routes) is
    left out, since SUMO refuses a second definition; a different one is a ValueError."""
    defined = defined or {}
    root = ET.Element("routes")
    for vtype in _vtypes():
        other = defined.get(vtype.get("id", ""))
        if other is None:
            root.append(vtype)
        elif dict(other) != vtype.attrib:
            raise InputError(
                f"the route files define vType {vtype.get('id')!r}, a name lalight keeps for "
                "its own vehicle type, differently: rename it"
            )
    for t in sorted(trips, key=lambda t: (t.depart, t.id)):
        ET.SubElement(
            root,
            "trip",
            id=t.id,
            type=t.vtype,
            depart=str(t.depart),
            attrib={"from": t.origin, "to": t.destination},
            departLane="best",
            departSpeed="max",
        )
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)
