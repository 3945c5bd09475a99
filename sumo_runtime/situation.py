"""What is unusual at a junction right now: emergency vehicles, roadblocks, failed sensors,
spillback. Reads the running simulation; used by the server's situation tools."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from .observation import STOPPED_SPEED, free_eta
from .simulation import SUMO_LOCK, Simulation

MAX_ETA = 999.0


def eta(distance: float, speed: float, speed_limit: float) -> float:
    """``free_eta`` as the situation tools show it; ``stopped`` and ``queued_ahead`` say what
    holds the vehicle."""
    return round(min(free_eta(distance, speed, speed_limit), MAX_ETA), 1)


@dataclass(frozen=True)
class ApproachingEmergency:
    vehicle: str
    movement: str | None  # None when its next edge is not a movement of this junction
    distance: float  # metres to the stop line
    speed: float
    eta: float  # seconds to the stop line (see ``eta``)
    lane: str | None = None  # the lane it is on now
    queued_ahead: int = 0  # vehicles ahead of it on its lane
    held_by: str | None = None  # an incident closing its lane or its movement: no green helps
    via: str | None = None  # the light it passes first, over a short link to this one

    @property
    def stopped(self) -> bool:
        return self.speed < STOPPED_SPEED


@dataclass(frozen=True)
class BlockedMovement:
    movement: str
    incident: str
    since: float
    fully_blocked: bool
    lanes_blocked: int
    lanes: int


@dataclass(frozen=True)
class StuckVehicle:
    vehicle: str
    movement: str | None  # the movement of the lane it stands on, None upstream of a split
    seconds: float  # standing still this long


@dataclass(frozen=True)
class SituationFacts:
    """What is unusual at one junction at one time, as plain values (the server shows it as
    get_junction_situation and reasons over it)."""

    time: float
    emergency: list[ApproachingEmergency]
    blocked: list[BlockedMovement]
    failed_sensors: list[str]  # movements whose detectors read -1
    spillback: list[str]  # movements whose exit lanes are backing up
    stuck: list[StuckVehicle]  # vehicles standing still for STUCK_AFTER s on its approaches

    @property
    def anomalous(self) -> bool:
        return bool(self.emergency or self.blocked or self.failed_sensors)


def junction_situation(sim: Simulation, junction_id: str) -> SituationFacts:
    junction = sim.network.junctions[junction_id]
    with SUMO_LOCK:
        incidents = [
            i for i in sim.schedule.active_incidents(sim.time) if i.junction == junction_id
        ]
        emergency = []
        for p in sim.emergency_approaching(junction_id):
            taken = sim.movement_of(junction_id, p)
            movement = taken.id if taken is not None else None
            held = next(
                (
                    i.id
                    for i in incidents
                    if p.lane in i.lanes or (movement and movement in i.blocked_movements)
                ),
                None,
            )
            emergency.append(
                ApproachingEmergency(
                    vehicle=p.vehicle,
                    movement=movement,
                    distance=round(p.distance, 1),
                    speed=round(p.speed, 2),
                    eta=eta(p.distance, p.speed, p.speed_limit),
                    lane=p.lane,
                    queued_ahead=p.ahead_on_lane,
                    held_by=held,
                    via=p.via,
                )
            )
        emergency.sort(key=lambda e: e.distance)
        blocked = []
        for inc in incidents:
            for mid in inc.affected_movements:
                lanes = junction.movement(mid).lanes
                closed = sum(lane in inc.lanes for lane in lanes)
                full = mid in inc.blocked_movements
                blocked.append(BlockedMovement(mid, inc.id, inc.start, full, closed, len(lanes)))
        failed = [m.id for m in junction.movements if sim.sensor_failed(m.edge)]
        spill = [m.id for m in junction.movements if sim.backing_up(m)]
        stuck = []
        # a vehicle on a lane of one movement is that movement's; upstream or shared: unknown
        users = Counter(lane for m in junction.movements for lane in m.lanes)
        own_lane = {lane: m.id for m in junction.movements for lane in m.lanes if users[lane] == 1}
        for vid, lane, seconds in sim.standing_on(sim.zone_lanes[junction_id]):
            stuck.append(StuckVehicle(vid, own_lane.get(lane), round(seconds)))
        stuck.sort(key=lambda s: -s.seconds)
    return SituationFacts(sim.time, emergency, blocked, failed, spill, stuck)
