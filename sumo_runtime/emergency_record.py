"""The run's emergency vehicles, second by second: when each wanted to depart, how long it
waited, its emergency vType, and the tracker that follows it through its lights. Its travel
and waiting give AETT and AEWT while the run goes on (``Simulation.live_metrics``)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from .demand import EMERGENCY_TYPE
from .emergency_tracking import EmergencyTracker
from .event_kinds.kind import EventRuntime


class EmergencyRecord(EventRuntime):
    """Runs inside the simulation's lock: the emv kind's part of each second."""

    def __init__(self, ids: Iterable[str], sumo: object, begin: float, tracker: EmergencyTracker):
        self.ids = set(ids)
        self.active: set[str] = set()  # on the road now
        self.route = tracker
        self._sumo = sumo
        self._begin = begin
        self._types: set[str] = set()
        self._start: dict[str, float] = {}
        self._delay: dict[str, float] = {}
        self._wait: dict[str, float] = {}
        self.done: list[tuple[float, float]] = []  # (travel, waiting) of the arrived

    def after_step(self, time: float, departed: Sequence[str]) -> None:
        vehicle = self._sumo.vehicle
        for v in departed:
            if v in self.ids:
                own = vehicle.getTypeID(v)
                if not own.startswith(EMERGENCY_TYPE):
                    vehicle.setType(v, self._emergency_copy(own))
                self.active.add(v)
                delay = vehicle.getDepartDelay(v)
                self._start[v] = vehicle.getDeparture(v) - delay  # wanted depart
                self._delay[v] = delay
        for v in self._sumo.simulation.getArrivedIDList():
            if v in self.active:
                self.active.discard(v)
                travel = self._begin + time - self._start.pop(v)
                self.done.append((travel, self._waited(v, pop=True)))
        for v in self.active:
            self._wait[v] = vehicle.getAccumulatedWaitingTime(v)
        if self.active or self.route.followed:
            self.route.update(time, self.active)

    def so_far(self, now: float) -> list[tuple[float, float]]:
        """(travel, waiting) of every emergency vehicle that has departed, until ``now``
        (seconds on the network's clock) for those still running."""
        running = [(now - self._start[v], self._waited(v)) for v in self.active]
        return [*self.done, *running]

    def _emergency_copy(self, own: str) -> str:
        """The emergency vType for a network's own vehicle of type ``own``: a copy of it with
        vClass emergency. Set once the vehicle has departed, so that its insertion, and with
        it SUMO's random streams, is exactly what it is in `normal`; the copy keeps its length,
        speeds and driver model, so the run differs from `normal` by the signal control only."""
        target = f"{EMERGENCY_TYPE}@{own}"
        if target not in self._types:
            types = self._sumo.vehicletype
            types.copy(own, target)
            types.setVehicleClass(target, "emergency")
            types.setShapeClass(target, "emergency")
            types.setColor(target, (255, 0, 0, 255))
            self._types.add(target)
        return target

    def _waited(self, v: str, pop: bool = False) -> float:
        """Waiting like the final metrics count it: time halted plus insertion delay."""
        if pop:
            return self._wait.pop(v, 0.0) + self._delay.pop(v, 0.0)
        return self._wait.get(v, 0.0) + self._delay.get(v, 0.0)
