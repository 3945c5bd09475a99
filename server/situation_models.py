"""Typed output of get_junction_situation (pydantic, so clients get a schema): emergency
vehicles with what frees them, blocked movements, failed sensors, spillback, stuck vehicles;
with a compact text rendering and a one-line summary for the network overview."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

from pydantic import BaseModel, Field

from sumo_runtime.network_model import Junction
from sumo_runtime.situation import ApproachingEmergency, SituationFacts

from .decision_checks import freeing_phases, serving_phase


class NextLight(BaseModel):
    light: str
    phase_id: str | None = Field(description="a phase that gives its movement there green")
    distance_m: float


class EmergencyInfo(BaseModel):
    vehicle: str
    movement: str | None
    phase_id: str | None = Field(description="a phase that gives its movement green")
    freed_by: list[str] = Field(description="phases whose green lets it move now")
    clears_lane_of: list[str] = Field(
        description="movements sharing its lane that those phases serve (they go first)"
    )
    distance_m: float = Field(description="metres along its route to the stop line")
    edge: str | None = Field(description="the edge it is on now")
    speed: float
    stopped: bool
    queued_ahead: int = Field(description="vehicles ahead of it on its lane")
    held_by: str | None = Field(description="incident closing its lane: no phase frees it")
    eta_s: float | None = Field(
        description="s to the stop line if its green comes as soon as the interlock allows: "
        "its travel at 85% of its free speed, or the queue ahead of it crossing after that "
        "green (2 s, then 2 s per vehicle), whichever is later; null while it barely moves "
        "or its exit is full (no green tells when it goes)"
    )
    clear_s: float = Field(description="s to the stop line at the speed limit, its way clear")
    via: str | None = Field(
        description="light it passes first; the short link from it is this light's to clear"
    )
    via_distance_m: float | None = Field(description="metres to the stop line of via")
    then: list[NextLight] = Field(description="the next lights on its route after this one")
    detected: bool = Field(description="on this light's detectors (the autopilot acts on it)")

    def to_text(self) -> str:
        state = (
            f"stopped behind {self.queued_ahead} veh"
            if self.stopped
            else (f"{self.speed:.0f} m/s, {self.queued_ahead} veh ahead")
        )
        if self.held_by:
            frees = f"held by {self.held_by}: no phase frees it"
        elif self.freed_by:
            frees = f"freed by {'/'.join(self.freed_by)}"
            if self.clears_lane_of:
                frees += f" (clears its lane shared with {', '.join(self.clears_lane_of)})"
        else:
            frees = "no phase needed"
        if self.via:
            where = f" via {self.via} (on {self.edge}, {self.via_distance_m:.0f} m before it)"
        elif self.edge and self.movement and not self.movement.startswith(f"{self.edge}-"):
            where = f" (on {self.edge})"
        else:
            where = ""
        eta = f"ETA {self.eta_s:.0f} s" if self.eta_s is not None else "ETA unknown"
        then = "; then " + ", ".join(
            f"{n.light} {n.phase_id or '-'} {n.distance_m:.0f} m" for n in self.then
        )
        return (
            f"EMERGENCY {self.vehicle} for {self.movement or '?'} {self.distance_m:.0f} m{where}, "
            f"{state}, {eta} ({self.clear_s:.0f} s clear); {frees}" + (then if self.then else "")
        )

    def summary(self) -> str:
        """This vehicle in the network overview's line of its light."""
        way = "held" if self.held_by else "/".join(self.freed_by) or "no phase"
        via = f" via {self.via}" if self.via else ""
        eta = f"ETA {self.eta_s:.0f} s" if self.eta_s is not None else "ETA unknown"
        then = f", then {self.then[0].light}" if self.then else ""
        return (
            f"EMERGENCY {self.vehicle} for {self.movement or '?'} {self.distance_m:.0f} m{via} "
            f"({way}), {eta}{then}"
        )

    @classmethod
    def of(cls, e: ApproachingEmergency, j: Junction, names: Mapping[str, str]) -> EmergencyInfo:
        freed_by, sharers = freeing_phases(e, j)
        return cls(
            vehicle=e.vehicle,
            movement=e.movement,
            phase_id=serving_phase(e.movement, j.phases, e.stopped),
            freed_by=freed_by,
            clears_lane_of=sharers,
            distance_m=e.distance,
            edge=e.edge,
            speed=e.speed,
            stopped=e.stopped,
            queued_ahead=e.queued_ahead,
            held_by=e.held_by,
            eta_s=e.eta,
            clear_s=e.clear,
            via=names[e.via] if e.via else None,
            via_distance_m=e.via_distance if e.via else None,
            then=[
                NextLight(light=names[light], phase_id=phase, distance_m=distance)
                for light, phase, distance in e.ahead
            ],
            detected=e.detected,
        )


class BlockedInfo(BaseModel):
    movement: str
    incident: str
    since: float
    fully_blocked: bool = Field(description="every lane of the movement is closed")
    lanes_blocked: int
    lanes: int


class StuckInfo(BaseModel):
    vehicle: str
    movement: str | None = Field(description="its movement; null upstream or on a shared lane")
    standing_s: float = Field(description="seconds standing still, at least 300")


class EventInfo(BaseModel):
    kind: str = Field(description="its scenario part")
    text: str
    movements: list[str]
    weight: float = Field(description="demand on those movements, x what their queues show")


class JunctionSituation(BaseModel):
    junction_id: str
    time: float
    emergency_vehicles: list[EmergencyInfo]
    blocked_movements: list[BlockedInfo]
    sensor_status: dict[str, str] = Field(description="movement -> ok | failed")
    spillback: list[str] = Field(description="movements whose exit lanes are backing up")
    stuck_vehicles: list[StuckInfo] = Field(
        default_factory=list, description="vehicles standing still >= 300 s on its approaches"
    )
    events: list[EventInfo] = Field(default_factory=list, description="other unusual events")
    anomaly: bool = Field(
        description="an emergency vehicle, a blocked movement, a failed sensor or another event"
    )

    @classmethod
    def of(cls, j: Junction, s: SituationFacts, names: Mapping[str, str]) -> JunctionSituation:
        """``names``: each light's name in replies, by SUMO id."""
        return cls(
            junction_id=names[j.id],
            time=s.time,
            emergency_vehicles=[EmergencyInfo.of(e, j, names) for e in s.emergency],
            # BlockedInfo has BlockedMovement's fields, as they are
            blocked_movements=[BlockedInfo(**dataclasses.asdict(b)) for b in s.blocked],
            sensor_status={
                mv.id: "failed" if mv.id in s.failed_sensors else "ok" for mv in j.movements
            },
            spillback=s.spillback,
            stuck_vehicles=[
                StuckInfo(vehicle=v.vehicle, movement=v.movement, standing_s=v.seconds)
                for v in s.stuck
            ],
            events=[EventInfo(**dataclasses.asdict(e)) for e in s.events],
            anomaly=s.anomalous,
        )

    @property
    def failed_sensors(self) -> list[str]:
        return [m for m, status in self.sensor_status.items() if status != "ok"]

    def to_text(self) -> str:
        parts = [e.to_text() for e in self.emergency_vehicles]
        for b in self.blocked_movements:
            kind = "BLOCKED" if b.fully_blocked else "partly blocked"
            parts.append(f"{b.movement} {kind} by {b.incident} since t={b.since:g}")
        parts += _listed("sensors failed (read -100%)", self.failed_sensors)
        parts += _listed("spillback at exits of", self.spillback)
        if self.stuck_vehicles:
            longest = self.stuck_vehicles[0]
            parts.append(
                f"STUCK: {len(self.stuck_vehicles)} vehicle(s) standing >= 300 s "
                f"(longest {longest.vehicle} on {longest.movement or 'an approach'}, "
                f"{longest.standing_s:.0f} s): a deadlock, not a queue"
            )
        parts += [e.text for e in self.events]
        return "; ".join(parts) if parts else "normal: no emergency vehicle, block or failure"

    def summary(self) -> str:
        """What is unusual here, in one line (get_network_situation); empty when nothing is."""
        parts = [e.summary() for e in self.emergency_vehicles]
        parts += [
            f"{b.movement} {'BLOCKED' if b.fully_blocked else 'partly blocked'}"
            for b in self.blocked_movements
        ]
        parts += _listed("sensor failed", self.failed_sensors)
        parts += _listed("spillback", self.spillback)
        if self.stuck_vehicles:
            parts.append(f"{len(self.stuck_vehicles)} STUCK")
        parts += [e.text for e in self.events]
        return "; ".join(parts)


def _listed(label: str, items: list[str]) -> list[str]:
    """``label: a, b`` as a part of a situation's line; none when there are no items."""
    return [f"{label}: {', '.join(items)}"] if items else []
