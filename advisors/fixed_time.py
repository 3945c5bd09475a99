"""Fixed-time control: phases shown in index order, each for a preset green time.

Simplified against a field fixed-time plan: no offsets or coordination between junctions, and the
green ends at the first decision call with ``phase_age >= green``, so with 5 s decisions the green
actually shown is rounded up to the decision grid. Minimum green is left to the runtime's interlock.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from advisors.base import Decision, fmt, hold_during_transition, phase_label
from sumo_runtime.errors import InputError
from sumo_runtime.observation import JunctionObservation


@dataclass
class FixedTime:
    """Cycles P1, P2, ..., Pn, P1, ...

    green: seconds of green, one value for every phase or a sequence with one value per phase
        (its length must then equal the junction's number of phases).
    """

    green: float | Sequence[float] = 30.0
    name = "fixed_time"

    def __post_init__(self) -> None:
        if not isinstance(self.green, int | float):
            self.green = tuple(float(g) for g in self.green)
        greens = self.green if isinstance(self.green, tuple) else (self.green,)
        if not greens or any(g <= 0 for g in greens):
            raise InputError(f"green times must be positive, got {self.green!r}")

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition:
            return hold_during_transition(obs)
        current = obs.current_phase
        green = self._green_of(current, obs.num_phases)
        label = phase_label(current)
        if obs.phase_age >= green:
            following = (current + 1) % obs.num_phases
            return Decision(
                following,
                f"{label} green of {fmt(green)} s over; switching to {phase_label(following)}",
            )
        left = green - obs.phase_age
        return Decision(current, f"{label} green of {fmt(green)} s, {fmt(left)} s left")

    def reset(self) -> None:
        """Nothing to forget: the plan is read from ``obs.phase_age`` alone."""

    def _green_of(self, phase: int, num_phases: int) -> float:
        if not isinstance(self.green, tuple):
            return float(self.green)
        if len(self.green) != num_phases:
            raise InputError(
                f"{len(self.green)} green times given for a junction with {num_phases} phases"
            )
        return self.green[phase]
