"""The teacher UniTSA imitates before PPO: a max-pressure rule restricted to UniTSA's own
action, "keep the current phase or move to the next one".

Max pressure proper may jump to any phase; the keep/next policy cannot, so cloning it maps a
jump onto several short greens in a row. This rule compares only the current phase with
UniTSA's "next" (``junction_matrix.next_phase``: program order, skipping phases that add
nothing or that nobody waits for) and moves on when the next one's pressure exceeds the
current one's by ``margin`` vehicles (or the current one has none). Measured on four_way
normal, seeds 1-3, mean ATT, before "next" skipped phases nobody waits for: margin 5 ->
99.3 s, 12 -> 97.0 s, 16 -> 96.8 s; max pressure 95.2 s.
"""

from __future__ import annotations

from dataclasses import dataclass

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from advisors.rl.junction_matrix import next_phase
from sumo_runtime.observation import JunctionObservation


def phase_pressures(obs: JunctionObservation) -> list[float]:
    pressure = {
        m.movement_id: reading_or_zero(m.queue) - reading_or_zero(m.downstream_queue)
        for m in obs.movements
    }
    return [sum(pressure[mid] for mid in phase) for phase in obs.phases]


@dataclass
class CyclicPressure:
    """Keep or next by pressure; ``slot`` is the least green before moving on (seconds)."""

    margin: float = 12.0
    slot: float = 5.0
    name = "cyclic_pressure"

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition:
            return hold_during_transition(obs)
        current = obs.current_phase
        if obs.phase_age < self.slot:
            return Decision(current, f"{phase_label(current)} is within its first green")
        pressures = phase_pressures(obs)
        nxt = next_phase(obs)
        here, there = pressures[current], pressures[nxt]
        if there > here + self.margin or here <= 0:
            return Decision(
                nxt, f"{phase_label(nxt)} pressure {fmt(there)} against {fmt(here)}: next"
            )
        return Decision(current, f"{phase_label(current)} pressure {fmt(here)}: keep")

    def reset(self) -> None:
        """Stateless."""
