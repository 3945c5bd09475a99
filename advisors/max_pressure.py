"""Max-pressure control after Varaiya (2013), "Max pressure control of a network of signalized
junctions".

Pressure of a movement = its queue - the queue on the lanes it feeds; pressure of a phase = sum
over the movements it serves. Each decision picks the phase of highest pressure.

Simplified against the published method:
- Varaiya weights each movement by its saturation flow and turning ratios; here every movement
  weighs 1 and the measured downstream queue of the movement stands in for the turning-ratio sum.
- Varaiya's controller holds each choice for a fixed time slot; here a chosen phase is held for
  at least ``slot`` seconds (default 10 s) and re-evaluated at every decision interval after
  that. Without it, 5 s decisions with 3 s yellows switch so often that lost time dominates
  (measured on four_way: ATT 119.6 s with no slot, 97.7 s with a 10 s slot, seed 1). Where
  decisions are ``slot`` or more apart (RESCO's timing: 10 s) the interval is the slot, as in
  RESCO's MaxPressure: holding one more interval cost grid4x4 (RESCO timing, seed 1) delay
  79.0 s against 54.1 s with the program's phases, 65.4 s against 46.0 s with ``pairs``.
- Failed readings (-1) are used as 0 vehicles, the raw-reading baseline: under sensor outages it
  degrades, it does not repair its inputs.

On real junctions (measured on ingolstadt21, 21 lights, many of them clusters):
- Shared lanes: a lane used by k movements (a through+right lane) counts 1/k towards each, so a
  phase serving all of them counts its vehicles once, not k times. Counting them k times made the
  phases that serve every movement of a shared lane win far too often (ingolstadt21, seed 1:
  ATT 416 s with double counting against 207 s without; arterial4x4: 835 s against 790 s).
- Clusters: a light over several nodes is one junction; its movements are the cluster's incoming
  edges and its exits the edges leaving the cluster, so pressure never looks at lanes inside it.
  Queues come from detection zones that reach 150 m upstream across nodes without a signal
  (``sumo_runtime.detection``); the exit queue is what the exit lanes' own detectors see.
- A phase that greens only some lanes of a movement does not serve it
  (``sumo_runtime.network_model``): credited with the movement's whole queue, ingolstadt21's
  cluster_306484187 kept choosing the phase that greens two of approach 104012170's four lanes,
  and a vehicle on lane 3 stood red for the whole hour in every seed.
- Partial phases (a protected left after the permitted one, a phase serving a subset of
  another's movements) compete on pressure like any other phase: each is a green state of the
  light's own program. A permitted ('g') movement counts in full; counting it at half weight,
  tried, changed nothing (ingolstadt21 seed 1: 208.5 s against 206.6 s).
- Tried and left out: scaling the exit queue by the exit's storage (capacity-aware
  back-pressure), which made short links between lights cancel whole phases and gridlocked
  ingolstadt21 (461.8 s); and giving no pressure to a movement whose exit lanes stand full,
  which gridlocked two of three ingolstadt21 seeds (mean 418.6 s against 249.0 s).
- MaxPressure is not deadlock-free on ingolstadt21: in seed 3 two lights joined by 12 m links
  (243641585 and gneJ257), switched independently, lock each other's junction boxes, where the
  network's coordinated program and UniTSA's program-order cycle do not.
"""

from __future__ import annotations

from dataclasses import dataclass

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from advisors.movement_counts import movement_counts, phase_totals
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
        if obs.interval < self.slot and obs.phase_age < self.slot:
            label = phase_label(obs.current_phase)
            return Decision(
                obs.current_phase,
                f"{label} green for {fmt(obs.phase_age)} s of its "
                f"{fmt(self.slot)} s slot; keeping {label}",
            )
        phase_pressure = phase_pressures(obs)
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


def movement_pressures(obs: JunctionObservation) -> dict[str, float]:
    """Queue minus downstream queue, a shared lane's share split between its users."""
    return movement_counts(
        obs, lambda m: reading_or_zero(m.queue) - reading_or_zero(m.downstream_queue)
    )


def phase_pressures(obs: JunctionObservation) -> list[float]:
    return phase_totals(obs, movement_pressures(obs))
