"""What is unusual at a junction right now: emergency vehicles, roadblocks, failed sensors,
spillback. Reads the running simulation; used by the server's situation tools."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from .emergency_positions import EmergencyPosition
from .emergency_route import arrival_eta
from .emergency_tracking import EmergencyApproach
from .event_kinds import EventFact
from .events import Incident
from .network_model import Junction, serving_phases
from .observation import STOPPED_SPEED, free_eta
from .simulation import SUMO_LOCK, Simulation

MAX_ETA = 999.0
# metres an approaching emergency vehicle must have come closer in the last PROGRESS_WINDOW
# s for its ETA to be told: one held by what its queue and the signals do not show (a
# priority junction, a jam from further down) would get a guess. On ingolstadt21 emv seed 1
# one vehicle held 200 s at a priority junction gave most of the ETAs off by over 10 s.
CRAWLING_M = 15.0


def eta(distance: float, speed: float, speed_limit: float) -> float:
    """``free_eta`` as the situation tools show it (its ``clear_s``): when a green timed for
    the vehicle must show at the latest."""
    return round(min(free_eta(distance, speed, speed_limit), MAX_ETA), 1)


def red_for(sim: Simulation, junction: Junction, movement: str | None, standing: bool) -> float:
    """Seconds until ``movement`` can show green at the soonest (0 while it does, and for a
    movement no phase serves)."""
    il = sim.interlocks[junction.id]
    serving = [p.index for p in serving_phases(movement, junction.phases, standing)]
    if not serving or (il.phase in serving and il.phase_age(sim.time) > 0):
        return 0.0
    return max(0.0, min(il.earliest_green(p, sim.time) for p in serving) - sim.time)


@dataclass(frozen=True)
class ApproachingEmergency:
    vehicle: str
    movement: str | None  # None when its next edge is not a movement of this junction
    distance: float  # metres to the stop line
    speed: float
    eta: float | None  # seconds to the stop line (``arrival_eta``); None: not known
    lane: str | None = None  # the lane it is on now
    queued_ahead: int = 0  # vehicles ahead of it on its lane
    held_by: str | None = None  # an incident closing its lane or its movement: no green helps
    via: str | None = None  # the light it passes first, over a short link to this one
    edge: str | None = None  # the edge it is on now
    via_distance: float = 0.0  # metres to the stop line of ``via``
    clear: float = 0.0  # seconds to the stop line at the speed limit, its way clear (``eta``)
    # the lights after this one: (light, the phase serving it there or None, metres)
    ahead: tuple[tuple[str, str | None, float], ...] = ()
    detected: bool = True  # on the light's detection zone (what +emergency acts on)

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
    # what the event kinds without a field of their own say (``EventKind.facts``)
    events: list[EventFact] = field(default_factory=list)

    @property
    def anomalous(self) -> bool:
        return bool(self.emergency or self.blocked or self.failed_sensors or self.events)


def emergency_facts(
    sim: Simulation, junction: Junction, incidents: list[Incident] | None = None
) -> list[ApproachingEmergency]:
    """The emergency vehicles whose next light is ``junction``, and those waiting at the
    light before a short link to it, nearest first; ``incidents``: those active at it (read
    from the schedule unless given)."""
    with SUMO_LOCK:
        if incidents is None:
            incidents = [
                i for i in sim.schedule.active_incidents(sim.time) if i.junction == junction.id
            ]
        zone = sim.emergency_approaching(junction.id)
        seen = {p.vehicle for p in zone if p.via is None}
        emergency = [
            _approaching(sim, junction, a, incidents, a.vehicle in seen)
            for a in sim.emergency_route.approaching(junction.id)
        ]
        listed = {e.vehicle for e in emergency}
        for p in zone:
            if p.via is not None and p.vehicle not in listed:
                emergency.append(_waiting_via(sim, junction, p, incidents))
    emergency.sort(key=lambda e: e.distance)
    return emergency


def junction_situation(sim: Simulation, junction_id: str) -> SituationFacts:
    junction = sim.network.junctions[junction_id]
    with SUMO_LOCK:
        incidents = [
            i for i in sim.schedule.active_incidents(sim.time) if i.junction == junction_id
        ]
        emergency = emergency_facts(sim, junction, incidents)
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
        events = sim.schedule.facts(junction, sim.time)
    return SituationFacts(sim.time, emergency, blocked, failed, spill, stuck, events)


def _held(incidents: list[Incident], lane: str | None, movement: str | None) -> str | None:
    return next(
        (
            i.id
            for i in incidents
            if lane in i.lanes or (movement and movement in i.blocked_movements)
        ),
        None,
    )


def _approaching(
    sim: Simulation,
    junction: Junction,
    a: EmergencyApproach,
    incidents: list[Incident],
    detected: bool,
) -> ApproachingEmergency:
    """A vehicle whose next light is ``junction``, followed along its route."""
    standing = a.speed < STOPPED_SPEED
    red = red_for(sim, junction, a.movement, standing)
    arrival = arrival_eta(a.distance, a.speed, a.cruise, a.accel, a.queued, red)
    crawling = a.progress is not None and a.progress < CRAWLING_M
    # a green does not move it into a full exit: when it goes depends on the light beyond
    unknown = crawling or sim.backing_up(junction.movement(a.movement))
    return ApproachingEmergency(
        vehicle=a.vehicle,
        movement=a.movement,
        distance=round(a.distance, 1),
        speed=round(a.speed, 2),
        eta=None if unknown else round(min(arrival, MAX_ETA), 1),
        lane=a.lane,
        queued_ahead=a.ahead_on_lane,
        held_by=_held(incidents, a.lane, a.movement),
        edge=a.edge,
        clear=eta(a.distance, a.speed, a.speed_limit),
        ahead=tuple(
            (light, _serving(sim.network.junctions[light], m), round(d)) for light, m, d in a.ahead
        ),
        detected=detected,
    )


def _waiting_via(
    sim: Simulation, junction: Junction, p: EmergencyPosition, incidents: list[Incident]
) -> ApproachingEmergency:
    """A vehicle at the light before a short link to ``junction``: its queue is this one's."""
    taken = sim.movement_of(junction.id, p)
    movement = taken.id if taken is not None else None
    clear = eta(p.distance, p.speed, p.speed_limit)
    return ApproachingEmergency(
        vehicle=p.vehicle,
        movement=movement,
        distance=round(p.distance, 1),
        speed=round(p.speed, 2),
        eta=clear,
        lane=p.lane,
        queued_ahead=p.ahead_on_lane,
        held_by=_held(incidents, p.lane, movement),
        via=p.via,
        edge=sim.sumo.vehicle.getRoadID(p.vehicle),
        via_distance=round(p.distance - sim.network.edge_length(p.edge), 1),
        clear=clear,
    )


def _serving(junction: Junction, movement: str) -> str | None:
    return next((p.label for p in serving_phases(movement, junction.phases)), None)
