"""What is unusual at a junction right now: emergency vehicles, roadblocks, failed sensors,
spillback. Reads the running simulation; used by the server's situation tools."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from .simulation import SUMO_LOCK, Simulation

SPILLBACK_OCCUPANCY = 70.0  # % on a downstream detector: the exit is backing up


@dataclass(frozen=True)
class ApproachingEmergency:
    vehicle: str
    movement: str | None  # None when its next edge is not a movement of this junction
    distance: float  # metres to the stop line
    speed: float
    eta: float  # seconds to the stop line at the current speed (capped for stopped vehicles)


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
        emergency = []
        movement_by = {(m.edge, out): m.id for m in junction.movements for out in m.out_edges}
        for vid, road, nxt, distance, speed in sim.emergency_approaching(junction_id):
            emergency.append(
                ApproachingEmergency(
                    vehicle=vid,
                    movement=movement_by.get((road, nxt)) if nxt else None,
                    distance=round(distance, 1),
                    speed=round(speed, 2),
                    eta=round(min(distance / max(speed, 0.1), 999.0), 1),
                )
            )
        emergency.sort(key=lambda e: e.distance)
        blocked = []
        for inc in sim.schedule.active_incidents(sim.time):
            if inc.junction != junction_id:
                continue
            for mid in inc.affected_movements:
                lanes = junction.movement(mid).lanes
                closed = sum(lane in inc.lanes for lane in lanes)
                full = mid in inc.blocked_movements
                blocked.append(BlockedMovement(mid, inc.id, inc.start, full, closed, len(lanes)))
        failed = [m.id for m in junction.movements if sim.sensor_failed(m.edge)]
        readings = sim.exit_readings()
        spill = []
        for m in junction.movements:
            occ = [readings[lane][0] for lane in m.out_lanes if lane in readings]
            if occ and max(occ) >= SPILLBACK_OCCUPANCY:
                spill.append(m.id)
        stuck = []
        # a vehicle on a lane of one movement is that movement's; upstream or shared: unknown
        users = Counter(lane for m in junction.movements for lane in m.lanes)
        own_lane = {lane: m.id for m in junction.movements for lane in m.lanes if users[lane] == 1}
        for vid, lane, seconds in sim.standing_on(sim.zone_lanes[junction_id]):
            stuck.append(StuckVehicle(vid, own_lane.get(lane), round(seconds)))
        stuck.sort(key=lambda s: -s.seconds)
    return SituationFacts(sim.time, emergency, blocked, failed, spill, stuck)
