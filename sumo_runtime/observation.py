"""Plain observation types handed from the runtime to advisors and servers.

They carry no SUMO handles, so advisors can be tested on hand-made values.
A reading of -1 means the sensor behind it has failed (sensor outage).
"""

from __future__ import annotations

from dataclasses import dataclass

FAILED = -1.0


STOPPED_SPEED = 1.0  # m/s: slower than this an emergency vehicle is standing, not moving


def free_eta(distance: float, speed: float, speed_limit: float) -> float:
    """Seconds to the stop line at the speed limit (or its own speed when faster): the
    earliest a vehicle can be there once its way is clear, so a green timed by it is never
    late; it shrinks as the vehicle comes closer and does not grow when it stops."""
    return distance / max(speed, speed_limit, 0.1)


@dataclass(frozen=True)
class MovementObservation:
    """Dynamic state of one movement (incoming edge + direction), e.g. ``E1-s``."""

    movement_id: str
    direction: str  # s, l, r or t (u-turn)
    lanes: tuple[str, ...]
    occupancy: float  # percent of the detected length occupied, mean over lanes; -1 if failed
    queue: float  # halting vehicles on the detected lanes; -1 if failed
    flow: float  # arrivals in veh/h over the rolling window; -1 if failed
    downstream_queue: (
        float  # halting vehicles on the lanes it feeds; 0 where they leave the network
    )
    sensor_ok: bool = True
    vehicles: float = 0.0  # vehicles on the detected lanes, moving or halting; -1 if failed


@dataclass(frozen=True)
class EmergencyCall:
    """An emergency vehicle on one of the junction's approaches. Only emergency-aware advisors
    (``advisors.emergency_service``) read it; the paper's advisors see no emergency vehicles."""

    vehicle: str
    movement: str  # the movement it will take
    distance: float  # metres to the stop line
    speed: float
    speed_limit: float  # of the lane it is on
    queued_ahead: int  # vehicles ahead of it on its lane
    exit_full: bool = False  # its exit is backing up: a green would not move it
    via: str | None = None  # the light it waits at first, over a short link to this one

    @property
    def stopped(self) -> bool:
        return self.speed < STOPPED_SPEED


@dataclass(frozen=True)
class JunctionObservation:
    """What an advisor sees of one signalised junction at one decision time."""

    junction_id: str
    time: float
    movements: tuple[MovementObservation, ...]
    phases: tuple[tuple[str, ...], ...]  # movement ids given green by each phase, index = phase id
    current_phase: int  # green phase being shown, or the target while a transition runs
    phase_age: float  # seconds the current green has been shown (0 during a transition)
    in_transition: bool  # yellow or all-red running towards current_phase
    min_green: float = 5.0
    yellow: float = 3.0
    all_red: float = 0.0
    emergencies: tuple[EmergencyCall, ...] = ()  # filled only while one is on the road
    # per phase, the movements it greens only with give-way (Phase.yielding)
    yielding: tuple[tuple[str, ...], ...] = ()
    interval: float = 5.0  # seconds between decisions

    def movement(self, movement_id: str) -> MovementObservation:
        for m in self.movements:
            if m.movement_id == movement_id:
                return m
        raise KeyError(movement_id)

    @property
    def num_phases(self) -> int:
        return len(self.phases)
