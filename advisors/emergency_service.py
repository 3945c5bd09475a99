"""Emergency service on top of any advisor: ``<advisor>+emergency``.

The inner advisor decides as always (so its own timers and history stay in step); an
emergency vehicle on one of the junction's approaches overrides it, at the least cost that
still lets the vehicle through the signal without stopping:
- a moving one's phase is asked for only when its ETA at the speed limit is within
  ``lead``, the yellow and all-red plus the start-up loss of a new green: as late as spares
  it all but a brief stop; a green that serves it is kept while it is that close, instead of
  switching away; one standing in a queue is served wherever it stands, since the queue ahead
  of it moves only on its green (arterial4x4 ``emv``, seeds 1-3: waiting from entering the
  network 99.3 -> 82.3 s, ATT 800.4 -> 790.7 s);
- once it has crossed the stop line it is off the approach, and the inner advisor has the
  junction back at the next decision;
- a vehicle whose exit is backing up is left alone: a green would not move it, and held
  for it the junction's other approaches fill up behind;
- one standing at the light before a short link to this one (``via``) is served here only
  while the link holds a queue: then this light's red holds it, otherwise that light's;
- a green that in ``FUTILE_AFTER`` s moved it less than ``PROGRESS`` m and let none of the
  vehicles ahead of it leave its lane (an incident, a full exit: what holds it is not this
  signal) is not held for it again until it has moved that far: held again and again, the
  junction's other approaches would fill up behind it (ingolstadt21 ``emv`` seed 1,
  retrying every 60 s: a gridlock of 27 vehicles). Deep in a queue it stands until the
  start of the green reaches it, so the queue ahead shrinking is progress too (arterial4x4,
  seeds 1-3: waiting from entering 82.3 -> 70.8 s, ATT 790.7 -> 784.2 s; ingolstadt21
  10.0 -> 11.8 s, ATT 205.6 -> 209.2 s; requiring five or more ahead for that, or a window
  1.5 s longer per vehicle ahead, did worse on both).
One standing on a give-way green (a permitted left) gets the phase giving it right of way
(``serving_phases``). A vehicle on a permissive turn, which no phase lists, gets the phase
serving a movement that shares its lane. Several at once: the nearest in time goes first, a
kept green before a switch.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from sumo_runtime.network_model import serving_indices
from sumo_runtime.observation import JunctionObservation, free_eta

from .base import Advisor, Decision, decide_each, phase_label

STARTUP = 2.0  # s lost when a green starts
FUTILE_AFTER = 15.0  # s of green held for one vehicle: it must have made progress by then
PROGRESS = 15.0  # m it must move in that window (two standing cars' worth)


@dataclass(frozen=True)
class ServiceTiming:
    yellow: float
    all_red: float

    @property
    def lead(self) -> float:
        """s of ETA from which a vehicle's phase is asked for (or its green kept).

        Measured on four_way ``emv`` (MaxPressure inside, seeds 1-3): asking from one
        decision interval earlier, or from two seconds more per vehicle queued ahead of it,
        cut its waiting to 0.5-1.5 s but cost 3-8% ATT; this timing costs 1% for 2.4 s."""
        return self.yellow + self.all_red + STARTUP


def serving_phases(obs: JunctionObservation, movement: str, standing: bool) -> list[int]:
    """The phases that let a vehicle of ``movement`` go: those that green it, and for one
    standing only those giving it right of way if any do (on a give-way green it waits for a
    gap in the conflicting flow); else (a permissive turn) those that green a movement
    sharing one of its lanes."""
    direct = serving_indices(movement, obs.phases, obs.yielding, standing)
    if direct:
        return direct
    lanes = {lane for m in obs.movements if m.movement_id == movement for lane in m.lanes}
    sharing = {m.movement_id for m in obs.movements if lanes & set(m.lanes)} - {movement}
    return [i for i, ms in enumerate(obs.phases) if sharing & set(ms)]


@dataclass
class ServiceMemory:
    # the vehicle a green is held for, when that green started, its distance and the
    # vehicles ahead of it then
    held: tuple[str, float, float, int] | None = None
    # vehicle a green did not move -> its distance then: left alone until it has moved
    futile: dict[str, float] = field(default_factory=dict)


def emergency_override(
    obs: JunctionObservation, timing: ServiceTiming, memory: ServiceMemory
) -> Decision | None:
    """The phase an emergency vehicle needs now, or None to leave the inner advisor's."""
    where = {c.vehicle: c.distance for c in obs.emergencies}
    memory.futile = {
        v: at for v, at in memory.futile.items() if v in where and at - where[v] < PROGRESS
    }
    wanted = []  # (ETA, whether it needs a switch, the phase, the vehicle)
    for call in obs.emergencies:
        phases = serving_phases(obs, call.movement, call.stopped)
        if not phases or call.exit_full or call.vehicle in memory.futile:
            continue
        if call.via and call.stopped and obs.movement(call.movement).queue < 1:
            continue
        eta = free_eta(call.distance, call.speed, call.speed_limit)
        if eta > timing.lead and not call.stopped:
            continue
        on_green = obs.current_phase in phases
        wanted.append((eta, not on_green, obs.current_phase if on_green else phases[0], call))
    if not wanted:
        memory.held = None
        return None
    eta, switching, phase, call = min(wanted, key=lambda w: (w[0], w[1]))
    if switching or obs.in_transition:
        memory.held = None
    else:
        now = (call.vehicle, obs.time, call.distance, call.queued_ahead)
        if memory.held is None or memory.held[0] != call.vehicle:
            memory.held = now
        _, start, at, ahead = memory.held
        if obs.time - start >= FUTILE_AFTER:
            if at - call.distance < PROGRESS and call.queued_ahead >= ahead:
                memory.held = None
                memory.futile[call.vehicle] = call.distance
                return None
            memory.held = now
    how = f"switching to {phase_label(phase)}" if switching else f"keeping {phase_label(phase)}"
    return Decision(
        phase,
        f"emergency vehicle {call.vehicle} on {call.movement} ({call.distance:.0f} m, ETA "
        f"{eta:.0f} s, {call.queued_ahead} ahead): {how}",
    )


class EmergencyAware:
    """``inner`` with emergency service (see the module); named ``<inner>+emergency``."""

    def __init__(self, inner: Advisor):
        self.inner = inner
        self.name = f"{inner.name}+emergency"
        self.memory = ServiceMemory()

    def decide(self, obs: JunctionObservation) -> Decision:
        return self._override(obs, self.inner.decide(obs))

    @staticmethod
    def decide_all(
        advisors: Sequence[EmergencyAware], observations: Sequence[JunctionObservation]
    ) -> list[Decision]:
        """The inner advisors decide together (the RL advisors' one forward pass)."""
        decisions = decide_each([a.inner for a in advisors], observations)
        together = zip(advisors, observations, decisions, strict=True)
        return [a._override(o, d) for a, o, d in together]

    def _override(self, obs: JunctionObservation, decision: Decision) -> Decision:
        if not obs.emergencies:
            self.memory.held = None
            return decision
        timing = ServiceTiming(obs.yellow, obs.all_red)
        return emergency_override(obs, timing, self.memory) or decision

    def reset(self) -> None:
        self.inner.reset()
        self.memory = ServiceMemory()
