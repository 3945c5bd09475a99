"""emv: emergency vehicles, drawn from the demand (``demand.emergency_trips`` for the bundled
maps, ``route_demand.pick_emergency`` for a map's own). The simulation's emergency record
follows them each second; their facts are the situation's own ``emergency`` field."""

from __future__ import annotations

from collections.abc import Sequence

from ..demand import Trip
from .kind import EventKind, EventRuntime, PlanInputs, RunContext


class EmergencyVehicles(EventKind):
    def plan(self, inputs: PlanInputs) -> list[Trip]:
        return list(inputs.emergency)

    def to_json(self, events: Sequence[Trip], horizon: float) -> list[dict]:
        # those of the run: the bundled demand is an hour's whatever the horizon
        return super().to_json([t for t in events if t.depart < horizon], horizon)

    def runtime(self, events: Sequence[Trip], context: RunContext) -> EventRuntime | None:
        return context.emergency if events else None


KIND = EmergencyVehicles("emv", "emergency vehicles", "emergency_vehicles", order=1)
