"""A network's own demand (the route files a user brings): which vehicles it holds, which of
them become emergency vehicles, and which edges they drive.

An emergency vehicle on such a network is one of its own vehicles, given the emergency vType
when it departs (the simulation does that), its route and departure kept, so it never gets a
trip that ordinary traffic could not make: new random origin-destination pairs on real maps hit
lane permissions, dead ends and lane changes too short to make, and with teleporting off one
such vehicle blocks its lane for good. Converting at departure rather than in the route file
also keeps the insertion of every vehicle, and so SUMO's random streams, as they are in
``normal``. Vehicles that ``<flow>`` elements emit have no id before the run and are not
converted.
"""

from __future__ import annotations

import subprocess
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .demand import EMERGENCY_SHARE
from .errors import InputError
from .network_model import NetworkError, NetworkModel

DEFAULT_VCLASS = "passenger"  # SUMO's class for a vehicle without a vType of its own
CONVERTIBLE = {"passenger", "private", "taxi", "evehicle"}  # classes that drive where cars do
VEHICLE_TAGS = ("vehicle", "trip", "flow")
# characters SUMO writes into its XML outputs as they are (tripinfo), which leaves them unreadable
UNWRITTEN = ("<", "&", '"')
CHECKED_TAGS = ("vType", "person", *VEHICLE_TAGS)  # whose ids and types SUMO writes back


@dataclass(frozen=True)
class DemandVehicle:
    id: str
    depart: float  # absolute simulation time
    vtype: str
    vclass: str
    origin: str
    destination: str
    edges: tuple[str, ...]  # the route, when the file gives one (a trip has none)


def _depart(el: ET.Element) -> float | None:
    try:
        return float(el.get("depart", ""))
    except ValueError:  # "triggered", "containerTriggered", "now", ...
        return None


def _elements(path: Path, events: Sequence[str] = ("end",)) -> Iterator[tuple[str, ET.Element]]:
    """``ET.iterparse`` of a route file; NetworkError names the file when it is not XML."""
    try:
        yield from ET.iterparse(path, events)
    except ET.ParseError as exc:
        raise NetworkError(f"route file {path} is not readable XML: {exc}") from None


def read_vehicles(paths: Iterable[Path]) -> list[DemandVehicle]:
    """Every <vehicle> and <trip> with a numeric departure, in file order."""
    vclass: dict[str, str] = {}
    routes: dict[str, tuple[str, ...]] = {}
    out = []
    for path in paths:
        for _, el in _elements(path):
            if el.tag == "vType":
                vclass[el.get("id", "")] = el.get("vClass", DEFAULT_VCLASS)
            elif el.tag == "route" and el.get("id"):
                routes[el.get("id", "")] = tuple(el.get("edges", "").split())
            elif el.tag in ("vehicle", "trip"):
                depart = _depart(el)
                if depart is None:
                    continue
                child = el.find("route")
                if child is not None:
                    edges = tuple(child.get("edges", "").split())
                else:
                    edges = routes.get(el.get("route", ""), ())
                vtype = el.get("type", "DEFAULT_VEHTYPE")
                out.append(
                    DemandVehicle(
                        id=el.get("id", ""),
                        depart=depart,
                        vtype=vtype,
                        vclass=vclass.get(vtype, DEFAULT_VCLASS),
                        origin=el.get("from") or (edges[0] if edges else ""),
                        destination=el.get("to") or (edges[-1] if edges else ""),
                        edges=edges,
                    )
                )
                el.clear()
    return out


@dataclass
class _DemandRead:
    """What ``check_routes`` gathers from the route files."""

    network: NetworkModel
    vtypes: dict[str, dict[str, str]] = field(default_factory=dict)
    unknown: dict[str, str] = field(default_factory=dict)  # edge -> first vehicle or route
    gaps: dict[str, tuple[str, str, str]] = field(default_factory=dict)  # route -> (user, a, b)
    driven: list[str] = field(default_factory=list)  # routes driven, in file order
    demand: int = 0  # vehicles, trips and flows

    def read(self, path: Path) -> None:
        owner = ""  # the vehicle, trip or flow being read, for a route nested in it
        for event, el in _elements(path, ("start", "end")):
            if event == "end":
                if el.tag in VEHICLE_TAGS:
                    owner = ""
                el.clear()  # attributes are read at the start; keeps big files small
                continue
            if el.tag in CHECKED_TAGS:
                _check_written(path, el)
            if el.tag == "vType":
                self.vtypes.setdefault(el.get("id", ""), dict(el.attrib))
            elif el.tag in VEHICLE_TAGS:
                self.demand += 1
                owner = f"{el.tag} {el.get('id', '')!r}"
                if el.get("route"):
                    self.driven.append(el.get("route", ""))
                edges = [el.get(a, "") for a in ("from", "to")] + el.get("via", "").split()
                self._edges(path, owner, edges)
            elif el.tag == "route":
                self._route(path, el, owner)

    def _edges(self, path: Path, user: str, edges: list[str]) -> None:
        for edge in edges:
            if edge and edge not in self.network.edge_from:
                self.unknown.setdefault(edge, f"{path}: {user}")

    def _route(self, path: Path, el: ET.Element, owner: str) -> None:
        """A route's edges, and the first step between two that no connection joins (a
        trip's route SUMO finds itself)."""
        edges = el.get("edges", "").split()
        user = owner or f"route {el.get('id', '')!r}"
        self._edges(path, user, edges)
        name = f"{path}: {user}"
        key = f"\0{name}" if owner else el.get("id", "")  # nested: driven by its owner
        if owner:
            self.driven.append(key)
        net = self.network
        for a, b in zip(edges, edges[1:], strict=False):
            known = a in net.edge_from and b in net.edge_from
            if known and b not in net.edge_successors.get(a, ()):
                self.gaps.setdefault(key, (name, a, b))
                break

    def refuse(self, paths: Sequence[Path]) -> None:
        """NetworkError for the first problem found, if any."""
        net = self.network
        if self.unknown:
            edge, user = next(iter(self.unknown.items()))
            more = f" ({len(self.unknown)} unknown edges in all)" if len(self.unknown) > 1 else ""
            raise NetworkError(
                f"{user} uses edge {edge!r}, which {net.path.name} does not have{more}"
            )
        if not self.demand:
            names = ", ".join(str(p) for p in paths)
            raise NetworkError(
                f"the demand ({names}) has no <vehicle>, <trip> or <flow>: a run would measure "
                "nothing (every metric 0)"
            )
        gap = next((self.gaps[r] for r in self.driven if r in self.gaps), None)
        if gap is not None:
            user, a, b = gap
            following = ", ".join(sorted(net.edge_successors.get(a, ()))) or "none"
            raise NetworkError(
                f"{user} goes from edge {a!r} to edge {b!r}, which no connection of "
                f"{net.path.name} joins (edges that follow {a!r}: {following})"
            )


def check_routes(
    paths: Sequence[Path], network: NetworkModel, more_demand: Sequence[Path] = ()
) -> dict[str, dict[str, str]]:
    """The vTypes the route files define (id -> attributes, the first definition of each);
    NetworkError names the vehicle and edge when the demand uses an edge ``network`` lacks,
    which SUMO would only report as a failed start, or a route steps between two edges that
    no connection joins, where its vehicles would stand at the dead end for the rest of the
    run (the run ignores route errors, so SUMO would not say so; only routes a vehicle, trip
    or flow drives are checked), or when there is no demand at all in them or in
    ``more_demand`` (additional files, which may hold vehicles too), which would report ATT 0
    as if it were a perfect run."""
    found = _DemandRead(network, demand=sum(_demand_elements(p) for p in more_demand))
    for path in paths:
        found.read(path)
    found.refuse(paths)
    return found.vtypes


def _check_written(path: Path, el: ET.Element) -> None:
    """NetworkError when a vehicle's or vType's id (or a vehicle's type) holds a character
    SUMO's trip records would carry unescaped."""
    for attribute in ("id", "type"):
        value = el.get(attribute, "")
        bad = [c for c in UNWRITTEN if c in value]
        if bad:
            shown = value if len(value) <= 60 else value[:60] + "..."
            raise NetworkError(
                f"{path}: {el.tag} {attribute} {shown!r} holds {' and '.join(map(repr, bad))}, "
                "which SUMO writes unescaped into its trip records (they could not be read); "
                'rename it without < & "'
            )


def _demand_elements(path: Path) -> int:
    """How many vehicles, trips and flows a file holds."""
    count = 0
    for _, el in _elements(path):
        if el.tag in CHECKED_TAGS:
            _check_written(path, el)
        count += el.tag in VEHICLE_TAGS
        el.clear()
    return count


def pick_emergency(
    vehicles: Sequence[DemandVehicle], begin: float, horizon: float, seed: int
) -> list[DemandVehicle]:
    """1% of the vehicles departing within the horizon, spread over it: the hour's vehicles in
    departure order are cut into equal strata and one car-class vehicle is drawn from each."""
    window = sorted(
        (v for v in vehicles if begin <= v.depart < begin + horizon), key=lambda v: (v.depart, v.id)
    )
    count = round(len(window) * EMERGENCY_SHARE)
    if not count:
        return []
    rng = np.random.default_rng([seed, 1])
    bounds = np.linspace(0, len(window), count + 1).round().astype(int)
    chosen = []
    for lo, hi in zip(bounds[:-1], bounds[1:], strict=True):
        cars = [v for v in window[lo:hi] if v.vclass in CONVERTIBLE]
        if cars:
            chosen.append(cars[int(rng.integers(0, len(cars)))])
    return chosen


def driven_edges(
    net_file: Path, paths: Sequence[Path], vehicles: Sequence[DemandVehicle]
) -> set[str]:
    """Edges that the demand drives: given routes, plus free-flow routes of trips computed with
    SUMO's duarouter (the router SUMO itself uses for a trip at insertion)."""
    used = {e for v in vehicles for e in v.edges}
    if all(v.edges for v in vehicles):
        return used
    import sumo  # the eclipse-sumo wheel ships the binaries

    with tempfile.TemporaryDirectory() as tmp:
        routed = Path(tmp) / "routes.xml"
        result = subprocess.run(
            [
                str(Path(sumo.SUMO_HOME) / "bin" / "duarouter"),
                "-n",
                str(net_file),
                "-r",
                ",".join(str(p) for p in paths),
                "-o",
                str(routed),
                "--ignore-errors",
                "--no-warnings",
                "--no-step-log",
            ],
            capture_output=True,
            text=True,
            check=False,
        )
        if result.returncode != 0 or not routed.is_file():
            raise InputError(
                f"could not route the network's trips to place its events: "
                f"{result.stderr.strip().splitlines()[-1:] or 'duarouter failed'}"
            )
        for _, el in ET.iterparse(routed):
            if el.tag == "route":
                used.update(el.get("edges", "").split())
            el.clear()
    return used
