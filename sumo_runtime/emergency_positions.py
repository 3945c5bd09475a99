"""Where the emergency vehicles are relative to the lights: on a junction's approaches
(its detection zones), or at the light before a short link to it. Runs inside the
simulation's lock."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .emergency_record import EmergencyRecord
from .network_model import Junction, Movement, NetworkModel
from .observation import EmergencyCall
from .sensors import Sensors


@dataclass(frozen=True)
class EmergencyPosition:
    """An emergency vehicle on a junction's approach (``Simulation.emergency_approaching``)."""

    vehicle: str
    edge: str  # the junction's incoming edge it will arrive on
    next_edge: str | None  # the edge after it: which movement it takes
    lane: str  # the lane it is on now
    distance: float  # metres to the stop line
    speed: float
    speed_limit: float  # of the lane it is on
    ahead_on_lane: int  # vehicles ahead of it on its lane
    via: str | None  # the light it passes first, over a short link to this one


class EmergencyWatch:
    def __init__(
        self,
        network: NetworkModel,
        sensors: Sensors,
        record: EmergencyRecord,
        zone_lanes: dict[str, tuple[str, ...]],
        detector_length: float,
    ):
        self.network = network
        self.sensors = sensors
        self.record = record
        self.sumo: Any = None  # set when SUMO has started
        self.detector_length = detector_length
        self.zone_edges = {
            jid: {sensors.lane_edge[lane] for lane in lanes} for jid, lanes in zone_lanes.items()
        }
        self._short_links = network.links_from_lights(detector_length)
        self._by_exit = {  # (incoming edge, edge after it) -> the movement that takes it
            jid: {(m.edge, out): m for m in j.movements for out in m.out_edges}
            for jid, j in network.junctions.items()
        }

    def approaching(self, junction_id: str) -> list[EmergencyPosition]:
        """Emergency vehicles on a junction's approaches, upstream detection zones included
        (on real maps the stop-line edge is often a few metres long), and those on the
        approach of a light that a link no longer than the detectors leads from to this one:
        the queue on that link, which holds them, is this junction's to clear."""
        watched = self.zone_edges[junction_id]
        links = self._short_links[junction_id]
        out = []
        for vid in sorted(self.record.active):
            road = self.sumo.vehicle.getRoadID(vid)
            found = self._position_at(vid, junction_id) if road in watched else None
            for link, light in links.items():
                if found is None and road in self.zone_edges[light]:
                    found = self._position_at(vid, light, then=link)
            if found is not None:
                out.append(found)
        return out

    def _position_at(
        self, vid: str, light: str, then: str | None = None
    ) -> EmergencyPosition | None:
        """A vehicle on ``light``'s detection zone as it approaches that light, or, with
        ``then``, the light the link ``then`` leads to (via ``light``, within the detector
        length); None when its route turns off before."""
        vehicle = self.sumo.vehicle
        route = vehicle.getRoute(vid)
        k = vehicle.getRouteIndex(vid)
        lane = vehicle.getLaneID(vid)
        position = vehicle.getLanePosition(vid)
        distance = max(0.0, self.sumo.lane.getLength(lane) - position)
        incoming = set(self.network.junctions[light].incoming_edges)
        watched = self.zone_edges[light]
        # walk the route down to the junction (each edge in between adds its length)
        while route[k] not in incoming and k + 1 < len(route) and route[k + 1] in watched:
            k += 1
            distance += self.network.edge_length(route[k])
        if route[k] not in incoming:
            return None
        if then is not None:
            if k + 1 >= len(route) or route[k + 1] != then:
                return None
            k += 1
            distance += self.network.edge_length(then)
            if distance > self.detector_length:
                return None
        ahead = sum(
            vehicle.getLanePosition(other) > position
            for other in self.sumo.lane.getLastStepVehicleIDs(lane)
        )
        return EmergencyPosition(
            vehicle=vid,
            edge=route[k],
            next_edge=route[k + 1] if k + 1 < len(route) else None,
            lane=lane,
            distance=distance,
            speed=vehicle.getSpeed(vid),
            speed_limit=self.network.lanes[lane].speed
            if lane in self.network.lanes
            else vehicle.getAllowedSpeed(vid),
            ahead_on_lane=ahead,
            via=None if then is None else light,
        )

    def positions(self) -> list[tuple[str, float, float]]:
        """Every emergency vehicle on the road: (id, x, y) in network coordinates."""
        return [(v, *self.sumo.vehicle.getPosition(v)) for v in sorted(self.record.active)]

    def movement_of(self, junction_id: str, p: EmergencyPosition) -> Movement | None:
        """The movement of ``junction_id`` an approaching vehicle takes (None when its next
        edge is none of the junction's exits)."""
        return self._by_exit[junction_id].get((p.edge, p.next_edge))

    def calls(self, junction: Junction) -> tuple[EmergencyCall, ...]:
        """The emergency vehicles on ``junction``'s approaches, and those via the light
        before a short link to it (``approaching``), that take one of its movements."""
        calls = []
        for p in self.approaching(junction.id):
            movement = self.movement_of(junction.id, p)
            if movement is None:
                continue
            calls.append(
                EmergencyCall(
                    p.vehicle,
                    movement.id,
                    p.distance,
                    p.speed,
                    p.speed_limit,
                    p.ahead_on_lane,
                    self.sensors.backing_up(movement),
                    p.via,
                )
            )
        return tuple(calls)
