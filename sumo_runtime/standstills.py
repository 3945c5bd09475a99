"""Vehicles standing still for long: the run's record of each one's longest standstill and
where it stood, scanned every STUCK_CHECK s, and the stuck fields of the metrics made from it.
Runs inside the simulation's lock."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable
from typing import Any

from .demand import INCIDENT_TYPE
from .lane_lights import LaneLights
from .metrics import STUCK_AFTER

STUCK_CHECK = 10.0  # s between scans for vehicles standing still


class StandstillRecord:
    def __init__(self, lane_lights: LaneLights, emergency_ids: set[str]):
        self._lane_lights = lane_lights
        self._emergency_ids = emergency_ids
        self.sumo: Any = None  # set when SUMO has started
        self.longest: dict[str, float] = {}  # vehicle -> longest standstill seen
        self.lane: dict[str, str] = {}  # vehicle -> the lane of that standstill

    def tick(self, time: float) -> None:
        if time % STUCK_CHECK == 0:
            self.scan()

    def scan(
        self,
        vehicles: Iterable[str] | None = None,
        into: dict[str, float] | None = None,
        lanes: dict[str, str] | None = None,
    ) -> None:
        """Long standstills, and the lane of each, into ``into`` and ``lanes`` (the run's
        record unless given)."""
        stops = self.longest if into is None else into
        places = self.lane if lanes is None else lanes
        vehicle = self.sumo.vehicle
        # a vehicle's waiting time is its current standstill; only long ones are kept
        for v in vehicle.getIDList() if vehicles is None else vehicles:
            waited = vehicle.getWaitingTime(v)
            if waited >= STUCK_AFTER and vehicle.getTypeID(v) != INCIDENT_TYPE:
                if waited >= stops.get(v, 0.0):
                    places[v] = vehicle.getLaneID(v)
                stops[v] = max(stops.get(v, 0.0), waited)

    def with_running(self, running: Iterable[str]) -> tuple[dict[str, float], dict[str, str]]:
        """The record with a scan of ``running`` now, on a copy: a reader asking often
        (get_metrics, the live view) must not add scans to the run's own record, whose 10 s
        rhythm the final figures come from."""
        stops, places = dict(self.longest), dict(self.lane)
        self.scan(running, stops, places)
        return stops, places

    def fields(
        self,
        total_waiting: float,
        stops: dict[str, float] | None = None,
        lanes: dict[str, str] | None = None,
    ) -> dict[str, object]:
        """The metrics' stuck fields, from the run's record unless given."""
        stops = self.longest if stops is None else stops
        places = self.lane if lanes is None else lanes
        lights = Counter(self._lane_lights.light(places.get(v, "")) for v in stops)
        lights.pop(None, None)
        return {
            "stuck_vehicles": len(stops),
            "stuck_emergency": sum(v in self._emergency_ids for v in stops),
            "longest_stop": max(stops.values(), default=0.0),
            "stuck_share": round(min(sum(stops.values()) / total_waiting, 1.0), 3)
            if total_waiting > 0
            else 0.0,
            # most first, ties by name: the same run gives the same summary
            "stuck_at": tuple(sorted(lights.items(), key=lambda kv: (-kv[1], kv[0]))[:3]),
        }

    def standing_on(self, lanes: Iterable[str]) -> list[tuple[str, str, float]]:
        """Vehicles on ``lanes`` that have stood still STUCK_AFTER s or more:
        (vehicle, lane, seconds standing)."""
        out = []
        vehicle = self.sumo.vehicle
        for lane in lanes:
            for v in self.sumo.lane.getLastStepVehicleIDs(lane):
                waited = vehicle.getWaitingTime(v)
                if waited >= STUCK_AFTER and vehicle.getTypeID(v) != INCIDENT_TYPE:
                    out.append((v, lane, waited))
        return out
