"""What a step or a network overview reports beyond the simulation's own events: emergency
vehicles reaching and leaving junctions, and one line per junction that needs attention."""

from __future__ import annotations

from collections.abc import Mapping

from sumo_runtime.simulation import Simulation

from .perception_models import JunctionSituation


class EmergencyWatch:
    """Which emergency vehicles are on which junction's approaches, step to step."""

    def __init__(self) -> None:
        self.seen: set[tuple[str, str]] = set()  # (junction, vehicle)

    def changes(self, sim: Simulation, names: Mapping[str, str]) -> list[str]:
        """Events since the last call: "emv3 approaching J", "emv3 left J"."""
        now = {(jid, p.vehicle) for jid in names for p in sim.emergency_approaching(jid)}
        events = [f"{v} approaching {names[j]}" for j, v in sorted(now - self.seen)]
        events += [f"{v} left {names[j]}" for j, v in sorted(self.seen - now)]
        self.seen = now
        return events


def unusual_line(s: JunctionSituation) -> str:
    """What is unusual at a junction, in one line; empty when nothing is."""
    parts = []
    for e in s.emergency_vehicles:
        way = "held" if e.held_by else "/".join(e.freed_by) or "no phase"
        parts.append(f"EMERGENCY {e.vehicle} on {e.movement or '?'} {e.distance_m:.0f} m ({way})")
    for b in s.blocked_movements:
        parts.append(f"{b.movement} {'BLOCKED' if b.fully_blocked else 'partly blocked'}")
    failed = [m for m, status in s.sensor_status.items() if status != "ok"]
    if failed:
        parts.append(f"sensor failed: {', '.join(failed)}")
    if s.spillback:
        parts.append(f"spillback: {', '.join(s.spillback)}")
    if s.stuck_vehicles:
        parts.append(f"{len(s.stuck_vehicles)} STUCK")
    return "; ".join(parts)
