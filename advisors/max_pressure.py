"""Max-pressure control after Varaiya (2013), "Max pressure control of a network of signalized
junctions".

Pressure of a movement = its queue - the queue on the lanes it feeds (0 where it leaves the
network); pressure of a phase = sum over the movements it serves. Each decision picks the phase of
highest pressure.

Simplified against the published method:
- Varaiya weights each movement by its saturation flow and turning ratios; here every movement
  weighs 1 and the measured downstream queue of the movement stands in for the turning-ratio sum.
- Decisions are taken every decision interval, not in fixed slots, and minimum green is left to
  the runtime's interlock.
- Failed readings (-1) are used as 0 vehicles, the raw-reading baseline: under sensor outages it
  degrades, it does not repair its inputs.
"""

from __future__ import annotations

from dataclasses import dataclass

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from sumo_runtime.observation import JunctionObservation


@dataclass
class MaxPressure:
    """Stateless max-pressure advisor; ties keep the current phase, else the lowest index."""

    name = "max_pressure"

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition:
            return hold_during_transition(obs)
        pressure = {
            m.movement_id: reading_or_zero(m.queue) - reading_or_zero(m.downstream_queue)
            for m in obs.movements
        }
        phase_pressure = [sum(pressure[mid] for mid in phase) for phase in obs.phases]
        highest = max(phase_pressure)
        if phase_pressure[obs.current_phase] == highest:
            best = obs.current_phase  # no switch (and no lost time) on a tie
        else:
            best = phase_pressure.index(highest)
        listing = ", ".join(f"{phase_label(i)} {fmt(p)}" for i, p in enumerate(phase_pressure))
        return Decision(
            best, f"{phase_label(best)} has the highest pressure {fmt(highest)} ({listing})"
        )

    def reset(self) -> None:
        """Nothing to forget: max pressure keeps no state."""
