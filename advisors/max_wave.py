"""The greedy controller of RESCO (Ault & Sharon, "Reinforcement Learning Benchmarks for Traffic
Signal Control", NeurIPS 2021), named MaxWave there: at each decision, green for the phase with
the most vehicles, moving or queued, on the lanes it serves.

As RESCO's, it holds no minimum of its own (the interlock's minimum green still applies) and
looks at no downstream lane. Beside it here:
- A starvation guard: a movement with vehicles halting on its lanes that has had no green for
  ``max_red`` seconds (default 120) is served next (the longest waiting first, by the phase
  serving it with the most vehicles). Pure greed never serves a movement whose few vehicles
  always count less than a busier phase's: on ingolstadt21 (RESCO timing) it starved one at
  cluster_1863241547_1863241548_1976170214, where vehicles stood up to 45 min (seeds 2 and 3,
  delay 97.2 and 92.1 s). With the guard no vehicle stood that long there (delay 82.2 and
  89.1 s; seed 1 73.2 -> 77.3 s), grid4x4 went 32.5 -> 30.0 s (seed 1) and arterial4x4 581 ->
  648 s (median of seeds 1-3), cologne1 stayed at 17.8 s. Guarding phases instead of
  movements, or after 60 s, served protected-turn phases nobody needed (cologne1 27.7 s).
- The vehicles are those on the detected length of each lane (``--detector-length``, 200 m
  under ``--timing resco`` as in RESCO), not the whole lane.
- A lane shared by k movements (a through+right lane) gives 1/k of its vehicles to each, so a
  phase serving all of them counts its vehicles once (as for MaxPressure).
- Failed readings (-1) count as 0 vehicles, the raw-reading baseline.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from advisors.base import Decision, fmt, hold_during_transition, phase_label, reading_or_zero
from advisors.movement_counts import movement_counts, phase_totals
from sumo_runtime.observation import JunctionObservation


@dataclass
class MaxWave:
    """Greedy advisor with a starvation guard; ties keep the current phase, else the lowest
    index. ``max_red``: seconds without green after which a movement with halting vehicles is
    served next (None: pure greed, as RESCO's)."""

    max_red: float | None = 120.0
    name = "max_wave"
    _last_green: dict[str, float] = field(default_factory=dict, repr=False)

    def decide(self, obs: JunctionObservation) -> Decision:
        for m in obs.movements:
            self._last_green.setdefault(m.movement_id, obs.time)
        if obs.in_transition:
            return hold_during_transition(obs)
        for mid in obs.phases[obs.current_phase]:
            self._last_green[mid] = obs.time
        waves = phase_waves(obs)
        starved = self._starved(obs)
        if starved is not None:
            serving = [k for k, phase in enumerate(obs.phases) if starved in phase]
            best = max(serving, key=lambda k: (waves[k], -k))
            waited = obs.time - self._last_green[starved]
            return Decision(
                best,
                f"{starved} has had vehicles halting and no green for {fmt(waited)} s (at most "
                f"{fmt(self.max_red or 0)} s): {phase_label(best)} serves it",
            )
        highest = max(waves)
        best = obs.current_phase if waves[obs.current_phase] == highest else waves.index(highest)
        listing = ", ".join(f"{phase_label(i)} {fmt(w)}" for i, w in enumerate(waves))
        return Decision(
            best, f"{phase_label(best)} serves the most vehicles, {fmt(highest)} ({listing})"
        )

    def reset(self) -> None:
        """Forget when each movement was last green."""
        self._last_green.clear()

    def _starved(self, obs: JunctionObservation) -> str | None:
        """The movement with halting vehicles longest without green, past ``max_red``."""
        if self.max_red is None:
            return None
        served = {mid for phase in obs.phases for mid in phase}
        waiting = [
            m.movement_id
            for m in obs.movements
            if m.queue > 0
            and m.movement_id in served
            and obs.time - self._last_green[m.movement_id] >= self.max_red
        ]
        return min(waiting, key=lambda mid: (self._last_green[mid], mid)) if waiting else None


def phase_waves(obs: JunctionObservation) -> list[float]:
    """Per phase, the vehicles on the detected lanes of the movements it serves."""
    return phase_totals(obs, movement_counts(obs, lambda m: reading_or_zero(m.vehicles)))
