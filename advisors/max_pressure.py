"""Max-pressure control after Varaiya (2013), "Max pressure control of a network of signalized
junctions".

Pressure of a movement = its queue - the queue on the lanes it feeds (0 where it leaves the
network); pressure of a phase = sum over the movements it serves. Each decision picks the phase of
highest pressure.

Simplified against the published method:
- Varaiya weights each movement by its saturation flow and turning ratios; here every movement
  weighs 1 and the measured downstream queue of the movement stands in for the turning-ratio sum.
- Varaiya's controller holds each choice for a fixed time slot; here a chosen phase is held for
  at least ``slot`` seconds (default 10 s) and re-evaluated at every decision interval after
  that. Without it, 5 s decisions with 3 s yellows switch so often that lost time dominates
  (measured on four_way: ATT 119.6 s with no slot, 97.7 s with a 10 s slot, seed 1).
- Failed readings (-1) are used as 0 vehicles, the raw-reading baseline: under sensor outages it
  degrades, it does not repair its inputs.
"""

from __future__ import annotations

from dataclasses import dataclass

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from sumo_runtime.observation import JunctionObservation


@dataclass
class MaxPressure:
    """Stateless max-pressure advisor; ties keep the current phase, else the lowest index.

    slot: seconds a green is held before pressures are compared again.
    """

    slot: float = 10.0
    name = "max_pressure"

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition:
            return hold_during_transition(obs)
        if obs.phase_age < self.slot:
            label = phase_label(obs.current_phase)
            return Decision(
                obs.current_phase,
                f"{label} green for {fmt(obs.phase_age)} s of its "
                f"{fmt(self.slot)} s slot; keeping {label}",
            )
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
