"""Self-organizing traffic lights, sotl-platoon of Cools, Gershenson & D'Hooghe (2008).

Rule: a counter kappa sums, over time, the vehicles waiting at red; kappa is reset when the phase
changes. The green is switched once phase_age >= phi_min and kappa >= theta, except that a platoon
being served on green is not cut: if 0 < (vehicles on the green movements) <= mu the green is kept.

Simplified against the published method:
- The observation has no "vehicles within omega of the stop line" count, so halting vehicles
  (``queue``) stand in for approaching vehicles, both at red and at green.
- kappa grows by (vehicles at red) * (seconds since the last call), sampled at the decision
  interval (5 s) instead of every simulation step; it stays 0 while a transition runs.
- "At red" means movements served by some other phase but not by the current one, so movements
  that no phase lists (e.g. permanently green right turns) never count.
- Cools et al. had two alternating directions; with more phases the next green is the phase with the
  most vehicles waiting on the movements it would release (ties: the next in index order after the
  current phase).
- A max_green bound, absent from the paper, lets a long-served platoon be cut when kappa >= theta.
- Failed readings (-1) count as 0 vehicles.
- A lane shared by k movements (a through+right lane) gives 1/k of its vehicles to each, so
  vehicles are counted once wherever movements share lanes (real junctions, clusters); counting
  them once per movement inflated kappa and the platoon test on such junctions.
- Clusters and partial phases: a light over several nodes is one junction whose movements are
  the cluster's incoming edges, read over detection zones that reach 150 m upstream. A phase that
  only serves a subset of the current phase's movements (a protected left after the permitted
  one) has no vehicles "waiting" that the current green does not already serve, so it is never
  the next green chosen from its superset phase; it is chosen when its own movements wait at red.
  A phase that greens only some lanes of a movement does not serve it
  (``sumo_runtime.network_model``), so the vehicles on its red lanes count as waiting at red.

Defaults for 5 s decisions: theta = 40 veh*s (e.g. 8 vehicles waiting one interval, or 2 waiting
20 s), phi_min = 10 s, mu = 3 vehicles, max_green = 60 s.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from advisors.movement_counts import movement_counts
from sumo_runtime.errors import InputError
from sumo_runtime.observation import JunctionObservation


@dataclass
class SOTL:
    """sotl-platoon for one junction.

    theta: kappa threshold (vehicle-seconds at red) that triggers a switch.
    phi_min: minimum green (s) before any switch. mu: largest platoon (vehicles on green) that is
    not cut. max_green: green age (s) past which a platoon no longer holds the green.
    """

    theta: float = 40.0
    phi_min: float = 10.0
    mu: float = 3.0
    max_green: float = 60.0
    name = "sotl"
    _kappa: float = field(default=0.0, init=False, repr=False)
    _phase: int | None = field(default=None, init=False, repr=False)
    _last_time: float | None = field(default=None, init=False, repr=False)

    def __post_init__(self) -> None:
        if self.theta <= 0 or self.mu < 0:
            raise InputError(f"need theta > 0 and mu >= 0, got {self.theta}, {self.mu}")
        if not 0 <= self.phi_min <= self.max_green:
            raise InputError(
                f"need 0 <= phi_min <= max_green, got {self.phi_min}, {self.max_green}"
            )

    @property
    def kappa(self) -> float:
        """Vehicle-seconds accumulated at red since the current phase began."""
        return self._kappa

    def decide(self, obs: JunctionObservation) -> Decision:
        current = obs.current_phase
        if current != self._phase:
            self._phase = current
            self._kappa = 0.0
        if obs.in_transition:
            # Count from the end of the transition, not across it.
            self._last_time = obs.time
            return hold_during_transition(obs)

        queue = movement_counts(obs, lambda m: reading_or_zero(m.queue))
        # ordered, never a set: a sum of fractional (shared-lane) counts must not depend on
        # string hashing, or the same seed could switch at another time
        served = obs.phases[current]
        at_red = [
            mid for mid in dict.fromkeys(m for p in obs.phases for m in p) if mid not in served
        ]
        elapsed = 0.0 if self._last_time is None else max(obs.time - self._last_time, 0.0)
        self._kappa += sum(queue[mid] for mid in at_red) * elapsed
        self._last_time = obs.time

        label = phase_label(current)
        kappa_text = f"kappa {fmt(self._kappa)} veh*s"
        if obs.phase_age < self.phi_min:
            return Decision(
                current,
                f"{label} green {fmt(obs.phase_age)} s < phi_min {fmt(self.phi_min)} s; "
                f"{kappa_text}",
            )
        if self._kappa < self.theta:
            return Decision(current, f"{kappa_text} < theta {fmt(self.theta)}; keeping {label}")
        on_green = sum(queue[mid] for mid in served)
        if 0 < on_green <= self.mu and obs.phase_age < self.max_green:
            return Decision(
                current,
                f"{kappa_text} >= theta but {label} serves a platoon of {fmt(on_green)} veh "
                f"(<= mu {fmt(self.mu)}); keeping {label}",
            )
        waiting = [sum(queue[mid] for mid in phase if mid not in served) for phase in obs.phases]
        # max keeps the first maximum, so ties go to the next phase in cyclic order.
        order = [(current + k) % obs.num_phases for k in range(1, obs.num_phases)]
        following = max(order, key=lambda p: waiting[p], default=current)
        return Decision(
            following,
            f"{kappa_text} >= theta {fmt(self.theta)}; switching to {phase_label(following)} "
            f"({fmt(waiting[following])} veh waiting)",
        )

    def reset(self) -> None:
        self._kappa = 0.0
        self._phase = None
        self._last_time = None
