"""The greedy controller of RESCO (Ault & Sharon, "Reinforcement Learning Benchmarks for Traffic
Signal Control", NeurIPS 2021), named MaxWave there: at each decision, green for the phase with
the most vehicles, moving or queued, on the lanes it serves.

As RESCO's, it holds no minimum of its own (the interlock's minimum green still applies) and
looks at no downstream lane. Beside it here:
- The vehicles are those on the detected length of each lane (``--detector-length``, 200 m
  under ``--timing resco`` as in RESCO), not the whole lane.
- A lane shared by k movements (a through+right lane) gives 1/k of its vehicles to each, so a
  phase serving all of them counts its vehicles once (as for MaxPressure).
- Failed readings (-1) count as 0 vehicles, the raw-reading baseline.
"""

from __future__ import annotations

from dataclasses import dataclass

from advisors.base import (
    Decision,
    fmt,
    hold_during_transition,
    lane_shares,
    phase_label,
    reading_or_zero,
)
from sumo_runtime.observation import JunctionObservation


@dataclass
class MaxWave:
    """Stateless greedy advisor; ties keep the current phase, else the lowest index."""

    name = "max_wave"

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition:
            return hold_during_transition(obs)
        waves = phase_waves(obs)
        highest = max(waves)
        best = obs.current_phase if waves[obs.current_phase] == highest else waves.index(highest)
        listing = ", ".join(f"{phase_label(i)} {fmt(w)}" for i, w in enumerate(waves))
        return Decision(
            best, f"{phase_label(best)} serves the most vehicles, {fmt(highest)} ({listing})"
        )

    def reset(self) -> None:
        """Nothing to forget: the greedy controller keeps no state."""


def phase_waves(obs: JunctionObservation) -> list[float]:
    """Per phase, the vehicles on the detected lanes of the movements it serves."""
    share = lane_shares(obs)
    wave = {
        m.movement_id: share[m.movement_id] * reading_or_zero(m.vehicles) for m in obs.movements
    }
    return [sum(wave[mid] for mid in phase) for phase in obs.phases]
