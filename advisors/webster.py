"""Real-time Webster control, the Webster baseline of "LLM-Assisted Light" (Wang et al.).

Webster (1958): optimal cycle C = (1.5 L + 5) / (1 - Y), with L the lost time per cycle and
Y = sum_i y_i the sum of the critical flow ratios y_i = max over phase i's movements of q / s.
The effective green C - L is split between phases in proportion to y_i. "Real-time" means the plan
is recomputed from the measured flows at the start of every cycle and held until the cycle ends.

Simplified against the published method:
- L = n_phases * (yellow + all_red + startup_lost): the whole intergreen counts as lost and no
  clearance time is credited back; startup_lost defaults to 2 s, the usual textbook value.
- q is the runtime's rolling-window arrival flow of each movement (veh/h) and s is
  saturation_flow * lanes, with no lane-width, turning or heavy-vehicle adjustment.
- The formula diverges as Y -> 1, so Y >= saturation_limit (0.95) counts as oversaturated and the
  cycle is max_cycle; otherwise C is clamped to [min_cycle, max_cycle].
- Greens shown = effective greens + startup_lost, so greens plus intergreens add up to C.
- Failed flow readings (-1) are treated as unknown: the movement's last good flow if there is one,
  else the mean of the flows known at this call (0 when none is known).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from statistics import fmean

from advisors.base import Decision, fmt, hold_during_transition, phase_label
from sumo_runtime.errors import InputError
from sumo_runtime.observation import JunctionObservation


@dataclass(frozen=True)
class WebsterPlan:
    """One cycle's plan: cycle length (s), effective green per phase (s), and Y."""

    cycle: float
    greens: tuple[float, ...]
    flow_ratio_sum: float


def lost_time_per_cycle(
    num_phases: int, yellow: float, all_red: float, startup_lost: float = 2.0
) -> float:
    """L = n_phases * (yellow + all_red + startup_lost), in seconds."""
    return num_phases * (yellow + all_red + startup_lost)


@dataclass(frozen=True)
class CycleBounds:
    """Where Webster's cycle may lie: within [min_cycle, max_cycle] (s), and max_cycle once Y
    reaches saturation_limit (the junction counts as oversaturated)."""

    min_cycle: float = 40.0
    max_cycle: float = 120.0
    saturation_limit: float = 0.95


def webster_cycle(
    lost_time: float, flow_ratios: Sequence[float], bounds: CycleBounds = CycleBounds()
) -> float:
    """Webster's cycle C = (1.5 L + 5) / (1 - Y), kept within ``bounds``.

    lost_time: L, lost time per cycle (s). flow_ratios: critical y_i = q / s of each phase.
    """
    if any(y < 0 for y in flow_ratios):
        raise InputError(f"flow ratios must be non-negative, got {list(flow_ratios)}")
    flow_ratio_sum = sum(flow_ratios)
    if flow_ratio_sum >= bounds.saturation_limit:
        return bounds.max_cycle
    cycle = (1.5 * lost_time + 5.0) / (1.0 - flow_ratio_sum)
    return min(max(cycle, bounds.min_cycle), bounds.max_cycle)


def webster_plan(
    lost_time: float,
    flow_ratios: Sequence[float],
    *,
    min_green: float = 5.0,
    bounds: CycleBounds = CycleBounds(),
) -> WebsterPlan:
    """Cycle from ``webster_cycle`` and the effective green C - L split in proportion to y_i.

    min_green: least effective green of a phase (s); phases below it are raised to it and the rest
    re-split among the others. If the minimums do not fit, the plan's cycle grows to hold them.
    """
    cycle = webster_cycle(lost_time, flow_ratios, bounds)
    greens = _split_green(cycle - lost_time, flow_ratios, min_green)
    return WebsterPlan(max(cycle, lost_time + sum(greens)), greens, sum(flow_ratios))


def _split_green(total: float, flow_ratios: Sequence[float], min_green: float) -> tuple[float, ...]:
    greens = [min_green] * len(flow_ratios)
    free = set(range(len(flow_ratios)))
    budget = total
    # Each round pins the phases whose proportional share falls below min_green; at most n rounds.
    while free:
        weight = sum(flow_ratios[i] for i in free)
        shares = {
            i: budget * (flow_ratios[i] / weight if weight > 0 else 1.0 / len(free)) for i in free
        }
        short = {i for i in free if shares[i] < min_green}
        if not short:
            for i in free:
                greens[i] = shares[i]
            break
        free -= short
        budget -= min_green * len(short)
    return tuple(greens)


@dataclass
class Webster:
    """Real-time Webster: phases in index order, plan recomputed at each return to P1.

    saturation_flow: s per lane (veh/h/lane). startup_lost: start-up lost time per phase (s).
    min_cycle, max_cycle: bounds of the cycle (s). saturation_limit: Y treated as oversaturated.
    Yellow, all-red and minimum green are taken from the observation.
    """

    saturation_flow: float = 1800.0
    startup_lost: float = 2.0
    min_cycle: float = 40.0
    max_cycle: float = 120.0
    saturation_limit: float = 0.95
    name = "webster"
    _plan: WebsterPlan | None = field(default=None, init=False, repr=False)
    _last_phase: int | None = field(default=None, init=False, repr=False)
    _last_flow: dict[str, float] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        if self.saturation_flow <= 0:
            raise InputError(f"saturation_flow must be positive, got {self.saturation_flow}")
        if self.startup_lost < 0:
            raise InputError(f"startup_lost must be non-negative, got {self.startup_lost}")
        if not 0 < self.min_cycle <= self.max_cycle:
            raise InputError(
                f"need 0 < min_cycle <= max_cycle, got {self.min_cycle}, {self.max_cycle}"
            )
        if not 0 < self.saturation_limit < 1:
            raise InputError(f"saturation_limit must be in (0, 1), got {self.saturation_limit}")

    @property
    def plan(self) -> WebsterPlan | None:
        """Plan of the running cycle (effective greens), None before the first decision."""
        return self._plan

    def decide(self, obs: JunctionObservation) -> Decision:
        flows = self._flows(obs)  # every call, so the last good flows stay recent
        if obs.in_transition:
            return hold_during_transition(obs)
        current = obs.current_phase
        new_cycle = current == 0 and self._last_phase != 0
        if self._plan is None or new_cycle or len(self._plan.greens) != obs.num_phases:
            self._plan = self._make_plan(obs, flows)
        self._last_phase = current
        plan = self._plan
        green = plan.greens[current] + self.startup_lost
        label = phase_label(current)
        cycle_text = f"Webster cycle {fmt(plan.cycle)} s, Y {plan.flow_ratio_sum:.2f}"
        if plan.flow_ratio_sum >= self.saturation_limit:
            cycle_text += " (oversaturated)"
        if obs.phase_age >= green:
            following = (current + 1) % obs.num_phases
            return Decision(
                following,
                f"{cycle_text}; {label} green of {fmt(green)} s over; "
                f"switching to {phase_label(following)}",
            )
        return Decision(
            current,
            f"{cycle_text}; {label} green of {fmt(green)} s, {fmt(green - obs.phase_age)} s left",
        )

    def reset(self) -> None:
        self._plan = None
        self._last_phase = None
        self._last_flow.clear()

    def _flows(self, obs: JunctionObservation) -> dict[str, float]:
        for m in obs.movements:
            if m.flow >= 0:
                self._last_flow[m.movement_id] = m.flow
        known = [
            self._last_flow[m.movement_id]
            for m in obs.movements
            if m.movement_id in self._last_flow
        ]
        fallback = fmean(known) if known else 0.0
        return {m.movement_id: self._last_flow.get(m.movement_id, fallback) for m in obs.movements}

    def _make_plan(self, obs: JunctionObservation, flows: dict[str, float]) -> WebsterPlan:
        lanes = {m.movement_id: max(len(m.lanes), 1) for m in obs.movements}
        flow_ratios = [
            max(
                (flows[mid] / (self.saturation_flow * lanes[mid]) for mid in phase),
                default=0.0,
            )
            for phase in obs.phases
        ]
        return webster_plan(
            lost_time_per_cycle(obs.num_phases, obs.yellow, obs.all_red, self.startup_lost),
            flow_ratios,
            # obs.min_green bounds the green shown, which is startup_lost longer than the effective
            min_green=max(obs.min_green - self.startup_lost, 0.0),
            bounds=CycleBounds(self.min_cycle, self.max_cycle, self.saturation_limit),
        )
