"""Emergency vehicles followed through the lights of their routes, second by second: each is
"approaching" a light once, WARNING_S of travel at its free speed before its stop line, or
the detection length if that is more (or when it enters the network closer), and has "left"
it once, when it is on the edge after the light, past the junction's last internal lane.
Runs inside ``Simulation``'s lock."""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass, field

from .emergency_route import (
    LIGHTS_AHEAD,
    WARNING_S,
    RouteLight,
    distance_to,
    lights_on_route,
)
from .network_model import NetworkModel

PROGRESS_WINDOW = 15  # s over which an approaching vehicle's progress is measured


@dataclass(frozen=True)
class RouteEvent:
    time: float
    vehicle: str
    light: str
    kind: str  # approaching | left


@dataclass(frozen=True)
class EmergencyApproach:
    """An emergency vehicle whose next light is ``light`` and that is approaching it."""

    vehicle: str
    light: str
    movement: str
    edge: str  # the edge it is on now (a junction's internal lane: the edge before it)
    lane: str
    distance: float  # metres along its route to the stop line
    speed: float
    progress: float | None  # metres it came closer in the last PROGRESS_WINDOW s (None: newer)
    speed_limit: float  # of the lane it is on
    cruise: float  # the speed it drives at there when free (its speed factor included)
    accel: float
    ahead_on_lane: int  # vehicles ahead of it on its lane
    queued: float  # slow or standing vehicles between it and the stop line, on its way
    ahead: tuple[tuple[str, str, float], ...]  # the lights after: (light, movement, metres)


@dataclass
class _Followed:
    route_id: str  # SUMO gives a rerouted vehicle a new one
    route: tuple[str, ...]
    lights: list[RouteLight]
    lengths: list[float]
    next: int = 0  # index into lights of the first one it has not left
    announced: set[int] = field(default_factory=set)  # lights it was said to approach
    trail: deque[float] = field(default_factory=deque)  # distance to the next light, per second

    def progress(self, distance: float) -> float | None:
        """Metres it came closer to its next light in the last PROGRESS_WINDOW seconds."""
        if len(self.trail) < PROGRESS_WINDOW:
            return None
        return self.trail[0] - distance


class EmergencyTracker:
    def __init__(self, network: NetworkModel, sumo: object, warning_floor: float):
        """``warning_floor``: metres before a stop line from which a vehicle is approaching
        whatever its speed (the detection zone's length)."""
        self.network = network
        self.sumo = sumo
        self.warning_floor = warning_floor
        self.movements: Mapping[tuple[str, str], tuple[str, str]] = {
            (m.edge, out): (jid, m.id)
            for jid, j in network.junctions.items()
            for m in j.movements
            for out in m.out_edges
        }
        self.movement_lanes = {
            m.id: m.lanes for j in network.junctions.values() for m in j.movements
        }
        self.followed: dict[str, _Followed] = {}
        self.events: list[RouteEvent] = []  # since the last ``drain``

    def _length(self, edge: str) -> float:
        return self.network.edge_length(edge) if edge in self.network.edge_lanes else 0.0

    def _follow(self, vid: str) -> _Followed:
        route_id = self.sumo.vehicle.getRouteID(vid)
        known = self.followed.get(vid)
        if known is not None and known.route_id == route_id:
            return known  # the usual case: the route is read only when it changes
        route = tuple(self.sumo.vehicle.getRoute(vid))
        lights = lights_on_route(route, self.movements)
        followed = _Followed(route_id, route, lights, [self._length(e) for e in route])
        if known is not None:  # rerouted: what it passed and was told stays said
            done = {(x.light, known.route[x.arrive]) for x in known.lights[: known.next]}
            said = {
                (known.lights[i].light, known.route[known.lights[i].arrive])
                for i in known.announced
            }
            for i, x in enumerate(lights):
                key = (x.light, route[x.arrive])
                if key in done:
                    followed.next = i + 1
                if key in said:
                    followed.announced.add(i)
        self.followed[vid] = followed
        return followed

    def update(self, time: float, active: set[str]) -> None:
        """Follow the vehicles in ``active`` one more second."""
        for vid in [v for v in self.followed if v not in active]:
            del self.followed[vid]
        vehicle = self.sumo.vehicle
        for vid in sorted(active):
            f = self._follow(vid)
            index = vehicle.getRouteIndex(vid)
            while f.next < len(f.lights) and index >= f.lights[f.next].leave:
                if f.next in f.announced:
                    self.events.append(RouteEvent(time, vid, f.lights[f.next].light, "left"))
                f.next += 1
                f.trail.clear()
            if f.next >= len(f.lights):
                continue
            light = f.lights[f.next]
            distance = self._distance(vid, f, light, index)
            if f.next in f.announced:
                f.trail.append(distance)
                if len(f.trail) > PROGRESS_WINDOW:
                    f.trail.popleft()
                continue
            warning = max(self.warning_floor, WARNING_S * vehicle.getAllowedSpeed(vid))
            if distance <= warning:
                f.announced.add(f.next)
                self.events.append(RouteEvent(time, vid, light.light, "approaching"))

    def _distance(self, vid: str, f: _Followed, light: RouteLight, index: int) -> float:
        return distance_to(light, index, self._left_on_lane(vid), f.lengths)

    def _left_on_lane(self, vid: str) -> float:
        lane = self.sumo.vehicle.getLaneID(vid)
        return max(0.0, self.sumo.lane.getLength(lane) - self.sumo.vehicle.getLanePosition(vid))

    def drain(self) -> list[RouteEvent]:
        events, self.events = self.events, []
        return events

    def has_left(self, vid: str, light: str) -> bool:
        """Whether ``vid`` is gone from the network or has no crossing of ``light`` ahead."""
        f = self.followed.get(vid)
        return f is None or all(x.light != light for x in f.lights[f.next :])

    def on_road(self, vid: str) -> bool:
        return vid in self.followed

    def approaching(self, light: str) -> list[EmergencyApproach]:
        """The vehicles approaching ``light`` as their next one, nearest first."""
        out = []
        for vid, f in self.followed.items():
            if f.next >= len(f.lights) or f.next not in f.announced:
                continue
            if f.lights[f.next].light != light:
                continue
            out.append(self._approach(vid, f))
        out.sort(key=lambda a: a.distance)
        return out

    def _approach(self, vid: str, f: _Followed) -> EmergencyApproach:
        vehicle, lane_api = self.sumo.vehicle, self.sumo.lane
        index = vehicle.getRouteIndex(vid)
        light = f.lights[f.next]
        lane = vehicle.getLaneID(vid)
        position = vehicle.getLanePosition(vid)
        left = self._left_on_lane(vid)
        distance = distance_to(light, index, left, f.lengths)
        top = vehicle.getAllowedSpeed(vid)
        others = [o for o in lane_api.getLastStepVehicleIDs(lane) if o != vid]
        ahead = [o for o in others if vehicle.getLanePosition(o) > position]
        slow = top / 2
        queued = float(sum(vehicle.getSpeed(o) < slow for o in ahead))
        for k in range(index + 1, light.arrive + 1):  # the queues on the edges it has yet to take
            queued += self._halting_per_lane(
                f.route[k], light.movement if k == light.arrive else None
            )
        later = tuple(
            (x.light, x.movement, distance_to(x, index, left, f.lengths))
            for x in f.lights[f.next + 1 : f.next + 1 + LIGHTS_AHEAD]
        )
        return EmergencyApproach(
            vehicle=vid,
            light=light.light,
            movement=light.movement,
            edge=f.route[index],
            lane=lane,
            distance=distance,
            speed=vehicle.getSpeed(vid),
            progress=f.progress(distance),
            speed_limit=self.network.lanes[lane].speed if lane in self.network.lanes else top,
            cruise=top,
            accel=vehicle.getAccel(vid),
            ahead_on_lane=len(ahead),
            queued=queued,
            ahead=later,
        )

    def _halting_per_lane(self, edge: str, movement: str | None) -> float:
        """Halting vehicles per lane of ``edge``, or of ``movement``'s lanes on it."""
        lanes = self.movement_lanes[movement] if movement else self.network.edge_lanes.get(edge, ())
        if not lanes:
            return 0.0
        return sum(self.sumo.lane.getLastStepHaltingNumber(x) for x in lanes) / len(lanes)
